#include "geometry/lattice.hpp"

#include <cmath>

#include "core/stop_signal.hpp"

namespace seiche::geometry {

Lattice lattice_over(const Vec3& min, const Vec3& max, double dp, int dim) {
  check_dim(dim);
  check_dp(dp);
  Lattice lat{.origin = min, .n = {1, 1, 1}, .dp = dp, .dim = dim};
  for (int a = 0; a < 3; ++a) lat.n[a] = static_cast<int>(std::lround((max[a] - min[a]) / dp));
  if (dim == 2) {
    lat.origin.y() = 0.0;
    lat.n[1] = 1;
  }
  return lat;
}

std::vector<Vec3> lattice_points(const Lattice& lat,
                                 const std::function<bool(const Vec3&)>& inside) {
  std::vector<Vec3> points;
  const double y_offset = lat.dim == 2 ? 0.0 : 0.5;  // 2D: the single layer lies on y = 0
  for (int k = 0; k < lat.n[2]; ++k) {
    core::stop_point();  // a layer at a time: SIGTERM honoured during a long set-up
    for (int j = 0; j < lat.n[1]; ++j) {
      for (int i = 0; i < lat.n[0]; ++i) {
        const Vec3 p = lat.origin + lat.dp * Vec3(i + 0.5, j + y_offset, k + 0.5);
        if (inside(p)) points.push_back(p);
      }
    }
  }
  return points;
}

std::vector<Vec3> fill_box(const Box& box, double dp, int dim) {
  validate(box, dp, dim);
  return lattice_points(lattice_over(box.min, box.max, dp, dim), [](const Vec3&) { return true; });
}

std::vector<Vec3> fill_cylinder(const Cylinder& c, double dp, int dim) {
  validate(c, dp, dim);
  const Vec3 half(c.radius, c.radius, 0.0);
  const Vec3 top(0.0, 0.0, c.height);
  if (dim == 2) return fill_box({c.base - half, c.base + half + top}, dp, dim);
  // Relative tolerance so that lattice points on the circle count as inside.
  const double r2 = c.radius * c.radius * (1.0 + 1e-12);
  return lattice_points(lattice_over(c.base - half, c.base + half + top, dp, dim),
                        [&](const Vec3& p) { return (p - c.base).head<2>().squaredNorm() <= r2; });
}

std::vector<Vec3> fill_polygon(const Polygon& poly, double dp, int dim) {
  validate(poly, dp, dim);
  Vec2 lo = poly.vertices.front(), hi = lo;
  for (const Vec2& v : poly.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 min(lo.x(), poly.y_min, lo.y());
  const Vec3 max(hi.x(), poly.y_max, hi.y());
  return lattice_points(lattice_over(min, max, dp, dim),
                        [&](const Vec3& p) { return contains(poly.vertices, Vec2(p.x(), p.z())); });
}

}  // namespace seiche::geometry
