#include "geometry/walls.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/stop_signal.hpp"
#include "geometry/proximity.hpp"

namespace seiche::geometry {

namespace {

// Coordinates along one wall direction: `even` for the even layers, `odd` for the odd layers of
// a staggered wall (the midpoints of `even`, plus the edge itself at an end that is not extended,
// so that the shifted layer reaches the wall's open edge too).
struct Axis {
  std::vector<double> even, odd;
};

const Axis kSingle{{0.0}, {0.0}};  // the missing second direction of a 2D wall

// Half-cell coordinates along a wall direction of length len: `before` points at spacing dp below
// 0, n = round(len/dp) points at spacing len/n in [0, len], `after` points at spacing dp past len.
Axis wall_axis(double len, double dp, int before, int after) {
  const int n = std::max(1, static_cast<int>(std::lround(len / dp)));
  const double h = len / n;
  Axis c;
  for (int k = before - 1; k >= 0; --k) c.even.push_back(-(k + 0.5) * dp);
  for (int i = 0; i < n; ++i) c.even.push_back((i + 0.5) * h);
  for (int k = 0; k < after; ++k) c.even.push_back(len + (k + 0.5) * dp);
  if (before == 0) c.odd.push_back(0.0);
  for (std::size_t i = 0; i + 1 < c.even.size(); ++i) {
    c.odd.push_back(0.5 * (c.even[i] + c.even[i + 1]));
  }
  if (after == 0) c.odd.push_back(len);
  return c;
}

// Whether layer k of a wall is shifted (the odd layers of a staggered wall).
bool shifted(WallLayers layers, int k) {
  return layers.staggered && k % 2 == 1;
}

// A flat wall: points origin + s·e1 + t·e2 − depth·normal (normal: unit, towards the fluid).
struct Sheet {
  Vec3 origin, e1, e2, normal;
  Axis s, t;
};

// Appends the L layers of a sheet, layer k at depth (k + 1/2)·dp, odd layers staggered if asked.
void add_layers(const Sheet& w, double dp, WallLayers layers, std::vector<Vec3>& out) {
  for (int k = 0; k < layers.layers; ++k) {
    const std::vector<double>& s = shifted(layers, k) ? w.s.odd : w.s.even;
    const std::vector<double>& t = shifted(layers, k) ? w.t.odd : w.t.even;
    const Vec3 base = w.origin - (k + 0.5) * dp * w.normal;
    for (double tj : t) {
      core::stop_point();  // a row at a time: SIGTERM honoured during a long set-up
      for (double si : s) out.push_back(base + si * w.e1 + tj * w.e2);
    }
  }
}

void check_layers(WallLayers layers) {
  if (layers.layers < 1) {
    throw core::InputError(
        fmt::format("walls need at least 1 particle layer, not {}", layers.layers));
  }
}

Vec3 unit(int axis) {
  return Vec3::Unit(axis);
}

// Walls on the faces of a box with faces[2a + side] set (a: axis, side 0: min face, 1: max face).
std::vector<Vec3> box_faces(const Box& b, double dp, int dim, WallLayers layers,
                            const std::array<bool, 6>& faces) {
  std::array<Axis, 3> axis{kSingle, kSingle, kSingle};
  const std::vector<int> axes = dim == 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 2};
  for (int a : axes) {
    const int before = faces[2 * a] ? layers.layers : 0,
              after = faces[2 * a + 1] ? layers.layers : 0;
    axis[a] = wall_axis(b.max[a] - b.min[a], dp, before, after);
  }
  Vec3 min = b.min, max = b.max;
  if (dim == 2) min.y() = max.y() = 0.0;
  std::vector<Vec3> points;
  for (int a : axes) {
    const int p = dim == 3 ? (a + 1) % 3 : 2 - a;  // in-plane axes (2D: the other of x and z)
    const int q = (a + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      if (!faces[2 * a + side]) continue;
      Vec3 origin = min;
      origin[a] = side == 0 ? min[a] : max[a];
      const Sheet sheet{origin,
                        unit(p),
                        dim == 3 ? unit(q) : Vec3::Zero(),
                        side == 0 ? unit(a) : Vec3(-unit(a)),
                        axis[p],
                        dim == 3 ? axis[q] : kSingle};
      add_layers(sheet, dp, layers, points);
    }
  }
  return merged(std::move(points), dp, layers);
}

// The unit normal of a 3D plane wall, towards the fluid. Throws for a degenerate plane.
Vec3 plane_normal_3d(const Plane& w, double dp) {
  if (!w.origin.allFinite() || !w.u.allFinite() || !w.v.allFinite() || !w.normal.allFinite()) {
    throw core::InputError("plane: origin, u, v and normal must be finite");
  }
  if (w.u.norm() < dp || w.v.norm() < dp) {
    throw core::InputError(
        fmt::format("plane: the edges u ({} m) and v ({} m) must be at least "
                    "dp = {} m long",
                    w.u.norm(), w.v.norm(), dp));
  }
  const Vec3 n = w.u.cross(w.v);
  if (n.norm() <= 1e-9 * w.u.norm() * w.v.norm()) {
    throw core::InputError("plane: u and v are parallel; they must span the plane");
  }
  if (w.normal.isZero(0.0)) return n.normalized();
  const double side = w.normal.dot(n);
  if (std::abs(side) <= 1e-9 * w.normal.norm() * n.norm()) {
    throw core::InputError("plane: `normal` lies in the plane; it must point to the fluid's side");
  }
  return side > 0.0 ? n.normalized() : Vec3(-n.normalized());
}

// The 2D (x–z) segment wall of a plane: direction and unit normal towards the fluid.
Sheet plane_sheet_2d(const Plane& w, double dp, int extend) {
  if (!w.origin.allFinite() || !w.u.allFinite() || !w.normal.allFinite()) {
    throw core::InputError("plane: origin, u and normal must be finite");
  }
  const Vec3 u(w.u.x(), 0.0, w.u.z());
  if (!w.v.isZero(0.0)) {
    throw core::InputError("plane: in 2D a plane is the segment origin + s*u; leave v at zero");
  }
  if (u.norm() < dp) {
    throw core::InputError(
        fmt::format("plane: the segment u ({} m) must be at least dp = {} m long", u.norm(), dp));
  }
  const Vec3 e1 = u.normalized();
  Vec3 n(w.normal.x(), 0.0, w.normal.z());
  n -= n.dot(e1) * e1;
  if (n.norm() <= 1e-9 * w.normal.norm() || w.normal.isZero(0.0)) {
    throw core::InputError("plane: in 2D `normal` must give the fluid's side, across the segment");
  }
  return Sheet{Vec3(w.origin.x(), 0.0, w.origin.z()),   e1,     Vec3::Zero(), n.normalized(),
               wall_axis(u.norm(), dp, extend, extend), kSingle};
}

// The curved wall of a cylindrical tank: layer k of rings at radius R + (k + 1/2)·dp.
void add_cylinder_side(const Cylinder& c, double dp, WallLayers layers, std::vector<Vec3>& out) {
  const Axis z = wall_axis(c.height, dp, 0, 0);
  for (int k = 0; k < layers.layers; ++k) {
    const bool half = shifted(layers, k);
    for (double zi : half ? z.odd : z.even) {
      add_ring(c.base + Vec3(0.0, 0.0, zi), c.radius + (k + 0.5) * dp, dp, half, out);
    }
  }
}

// The bottom disc of a cylindrical tank: layer k at depth (k + 1/2)·dp, rings out to the side
// layers' radii (staggered layers: the mid radii, the first being the centre point).
void add_cylinder_bottom(const Cylinder& c, double dp, WallLayers layers, std::vector<Vec3>& out) {
  const Axis r = wall_axis(c.radius, dp, 0, layers.layers);
  for (int k = 0; k < layers.layers; ++k) {
    const bool half = shifted(layers, k);
    const Vec3 centre = c.base - Vec3(0.0, 0.0, (k + 0.5) * dp);
    for (double ri : half ? r.odd : r.even) add_ring(centre, ri, dp, half, out);
  }
}

// Whether a polyline turns left from direction d1 to d2 (x right, z up).
bool turns_left(const Vec2& d1, const Vec2& d2) {
  return d1.x() * d2.y() - d1.y() * d2.x() > 1e-9 * d1.norm() * d2.norm();
}

// Throws for a polyline with too few vertices or a segment shorter than dp.
void validate_polyline(const Polyline& p, double dp, int dim) {
  check_dp(dp);
  if (dim != 2) throw core::InputError("polyline walls are 2D only (x-z plane); use planes in 3D");
  const std::size_t need = p.closed ? 3 : 2;
  if (p.vertices.size() < need) {
    throw core::InputError(fmt::format("polyline: {} vertices given, a{} polyline needs {}",
                                       p.vertices.size(), p.closed ? " closed" : "n open", need));
  }
  const std::size_t segments = p.closed ? p.vertices.size() : p.vertices.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2& a = p.vertices[i];
    const Vec2& b = p.vertices[(i + 1) % p.vertices.size()];
    if (!a.allFinite() || !b.allFinite()) {
      throw core::InputError(fmt::format("polyline: vertex {} or {} is not a finite point", i + 1,
                                         (i + 1) % p.vertices.size() + 1));
    }
    if (!((b - a).norm() >= dp)) {
      throw core::InputError(
          fmt::format("polyline: segment {} from ({}, {}) to ({}, {}) is shorter "
                      "than dp = {} m; merge the vertices or reduce dp",
                      i + 1, a.x(), a.y(), b.x(), b.y(), dp));
    }
  }
}

}  // namespace

double merge_tolerance(double dp, WallLayers layers) {
  return (layers.staggered ? 0.7 : 0.5) * dp;
}

std::vector<Vec3> merged(std::vector<Vec3> points, double dp, WallLayers layers) {
  const auto key = [q = 1e-6 * dp](const Vec3& p) {
    return std::array<long long, 3>{std::llround(p.z() / q), std::llround(p.y() / q),
                                    std::llround(p.x() / q)};
  };
  std::sort(points.begin(), points.end(),
            [&](const Vec3& a, const Vec3& b) { return key(a) < key(b); });
  return remove_duplicates(std::move(points), merge_tolerance(dp, layers));
}

void add_ring(const Vec3& centre, double r, double dp, bool half, std::vector<Vec3>& out) {
  if (r <= 1e-9 * dp) {
    out.push_back(centre);
    return;
  }
  const double ratio = std::min(1.0, dp / (2.0 * r));
  const int n =
      std::max(2, static_cast<int>(std::floor(std::numbers::pi / std::asin(ratio) + 1e-9)));
  for (int j = 0; j < n; ++j) {
    const double phi = 2.0 * std::numbers::pi * (j + (half ? 0.5 : 0.0)) / n;
    out.push_back(centre + r * Vec3(std::cos(phi), std::sin(phi), 0.0));
  }
}

std::vector<Vec3> box_walls(const Box& box, double dp, int dim, WallLayers layers, bool open_top) {
  validate(box, dp, dim);
  check_layers(layers);
  return box_faces(box, dp, dim, layers, {true, true, true, true, true, !open_top});
}

std::vector<Vec3> plane_wall(const Plane& plane, double dp, int dim, WallLayers layers) {
  check_dim(dim);
  check_dp(dp);
  check_layers(layers);
  const int extend = plane.extend_edges ? layers.layers : 0;
  std::vector<Vec3> points;
  if (dim == 2) {
    add_layers(plane_sheet_2d(plane, dp, extend), dp, layers, points);
    return points;
  }
  const Vec3 n = plane_normal_3d(plane, dp);
  const Sheet sheet{plane.origin,
                    plane.u.normalized(),
                    plane.v.normalized(),
                    n,
                    wall_axis(plane.u.norm(), dp, extend, extend),
                    wall_axis(plane.v.norm(), dp, extend, extend)};
  add_layers(sheet, dp, layers, points);
  return points;
}

std::vector<Vec3> cylinder_walls(const Cylinder& cylinder, double dp, int dim, WallLayers layers,
                                 bool bottom) {
  validate(cylinder, dp, dim);
  check_layers(layers);
  if (dim == 2) {
    const Vec3 half(cylinder.radius, 0.0, 0.0);
    const Box section{cylinder.base - half, cylinder.base + half + Vec3(0.0, 0.0, cylinder.height)};
    return box_faces(section, dp, dim, layers, {true, true, false, false, bottom, false});
  }
  std::vector<Vec3> points;
  add_cylinder_side(cylinder, dp, layers, points);
  if (bottom) add_cylinder_bottom(cylinder, dp, layers, points);
  return points;
}

std::vector<Vec3> polyline_walls(const Polyline& polyline, double dp, int dim, WallLayers layers) {
  validate_polyline(polyline, dp, dim);
  check_layers(layers);
  const std::vector<Vec2>& v = polyline.vertices;
  const std::size_t nv = v.size(), segments = polyline.closed ? nv : nv - 1;
  const auto dir = [&](std::size_t i) { return Vec2(v[(i + 1) % nv] - v[i % nv]); };
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2 d = dir(i);
    const bool has_prev = polyline.closed || i > 0, has_next = polyline.closed || i + 1 < segments;
    const int before =
        has_prev && turns_left(dir(i == 0 ? segments - 1 : i - 1), d) ? layers.layers : 0;
    const int after = has_next && turns_left(d, dir(i + 1)) ? layers.layers : 0;
    const Vec3 e1 = Vec3(d.x(), 0.0, d.y()).normalized();
    const Sheet sheet{
        Vec3(v[i].x(), 0.0, v[i].y()),          e1,     Vec3::Zero(), Vec3(-e1.z(), 0.0, e1.x()),
        wall_axis(d.norm(), dp, before, after), kSingle};
    add_layers(sheet, dp, layers, points);
  }
  return merged(std::move(points), dp, layers);
}

}  // namespace seiche::geometry
