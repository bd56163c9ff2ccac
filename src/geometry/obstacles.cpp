#include "geometry/obstacles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace seiche::geometry {

namespace {

// Positions along a face of length len: (i + 1/2)·h, h = len / round(len/dp), and their
// midpoints for the shifted (odd) layers of a staggered wall.
struct Positions {
  std::vector<double> even, odd;
};

Positions positions(double len, double dp) {
  const int n = std::max(1, static_cast<int>(std::lround(len / dp)));
  const double h = len / n;
  Positions p;
  for (int i = 0; i < n; ++i) p.even.push_back((i + 0.5) * h);
  for (int i = 0; i + 1 < n; ++i) p.odd.push_back(i * h + h);
  if (p.odd.empty()) p.odd = p.even;  // one point across: nothing to shift to
  return p;
}

const std::vector<double>& layer_of(const Positions& p, WallLayers layers, int k) {
  return layers.staggered && k % 2 == 1 ? p.odd : p.even;
}

void check_layers(WallLayers layers) {
  if (layers.layers < 1) {
    throw core::InputError(
        fmt::format("walls need at least 1 particle layer, not {}", layers.layers));
  }
}

// The layers inside the faces of a box with faces[2a + side] set (a: axis, side 0: min face, 1:
// max face); layer k of a face at depth (k + 1/2)·dp, points strictly inside the box only.
std::vector<Vec3> solid_box_faces(const Box& b, double dp, int dim, WallLayers layers,
                                  const std::array<bool, 6>& faces) {
  const std::vector<int> axes = dim == 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 2};
  std::array<Positions, 3> along;
  for (int a : axes) along[a] = positions(b.max[a] - b.min[a], dp);
  along[1] = dim == 3 ? along[1] : Positions{{0.0}, {0.0}};
  const Vec3 min(b.min.x(), dim == 3 ? b.min.y() : 0.0, b.min.z());
  std::vector<Vec3> points;
  for (int a : axes) {
    const int p = dim == 3 ? (a + 1) % 3 : 2 - a;  // in-plane axes (2D: the other of x and z)
    const int q = dim == 3 ? (a + 2) % 3 : 1;      // 2D: y, a single position 0
    for (int side = 0; side < 2; ++side) {
      if (!faces[2 * a + side]) continue;
      for (int k = 0; k < layers.layers; ++k) {
        const double depth = (k + 0.5) * dp;
        for (double tq : layer_of(along[q], layers, k)) {
          for (double tp : layer_of(along[p], layers, k)) {
            Vec3 x = min;
            x[a] = side == 0 ? b.min[a] + depth : b.max[a] - depth;
            x[p] += tp;
            x[q] += tq;
            if (inside(SolidBox{b}, x, dim)) points.push_back(x);
          }
        }
      }
    }
  }
  return merged(std::move(points), dp, layers);
}

// The layers of a cap (disc) of a solid cylinder at height z_face, layers going down (top) or up.
void add_cap(const Cylinder& c, double z_face, double down, double dp, WallLayers layers,
             std::vector<Vec3>& out) {
  Positions r = positions(c.radius, dp);
  r.odd.insert(r.odd.begin(), 0.0);  // the shifted rings start with the centre point
  const Vec3 centre(c.base.x(), c.base.y(), z_face);
  for (int k = 0; k < layers.layers; ++k) {
    const bool half = layers.staggered && k % 2 == 1;
    const Vec3 layer_centre = centre - down * (k + 0.5) * dp * Vec3::UnitZ();
    for (double ri : layer_of(r, layers, k)) add_ring(layer_centre, ri, dp, half, out);
  }
}

// The side of a solid cylinder: rings at R - (k + 1/2)·dp over [z_lo, z_hi] (between the caps).
void add_side(const Cylinder& c, double z_lo, double z_hi, double dp, WallLayers layers,
              std::vector<Vec3>& out) {
  if (z_hi - z_lo < 0.5 * dp) return;  // the caps' layers fill the whole height
  const Positions z = positions(z_hi - z_lo, dp);
  for (int k = 0; k < layers.layers; ++k) {
    const double r = c.radius - (k + 0.5) * dp;
    if (r < 0.0) break;
    const bool half = layers.staggered && k % 2 == 1;
    for (double zi : layer_of(z, layers, k)) {
      add_ring(Vec3(c.base.x(), c.base.y(), z_lo + zi), r, dp, half, out);
    }
  }
}

}  // namespace

bool inside(const SolidBox& solid, const Vec3& p, int dim) {
  const Box& b = solid.box;
  const bool in_y = dim == 2 || (p.y() > b.min.y() && p.y() < b.max.y());
  return p.x() > b.min.x() && p.x() < b.max.x() && p.z() > b.min.z() && p.z() < b.max.z() && in_y;
}

bool inside(const SolidCylinder& solid, const Vec3& p, int dim) {
  const Cylinder& c = solid.cylinder;
  const double dx = p.x() - c.base.x(), dy = dim == 2 ? 0.0 : p.y() - c.base.y();
  const double z0 = c.base.z(), z1 = c.base.z() + c.height;
  return dx * dx + dy * dy < c.radius * c.radius && p.z() > z0 && p.z() < z1;
}

std::vector<Vec3> solid_box_walls(const SolidBox& solid, double dp, int dim, WallLayers layers) {
  validate(solid.box, dp, dim);
  check_layers(layers);
  return solid_box_faces(solid.box, dp, dim, layers, {true, true, true, true, true, true});
}

std::vector<Vec3> solid_cylinder_walls(const SolidCylinder& solid, double dp, int dim,
                                       WallLayers layers) {
  const Cylinder& c = solid.cylinder;
  validate(c, dp, dim);
  check_layers(layers);
  if (dim == 2) {
    const Vec3 half(c.radius, 0.0, 0.0);
    const Box section{c.base - half, c.base + half + Vec3(0.0, 0.0, c.height)};
    return solid_box_faces(section, dp, dim, layers,
                           {true, true, false, false, solid.bottom, solid.top});
  }
  std::vector<Vec3> points;
  const double z0 = c.base.z(), z1 = c.base.z() + c.height, skin = layers.layers * dp;
  if (solid.top) add_cap(c, z1, 1.0, dp, layers, points);
  if (solid.bottom) add_cap(c, z0, -1.0, dp, layers, points);
  add_side(c, solid.bottom ? z0 + skin : z0, solid.top ? z1 - skin : z1, dp, layers, points);
  std::erase_if(points, [&](const Vec3& p) { return !inside(solid, p, dim); });
  return merged(std::move(points), dp, layers);
}

}  // namespace seiche::geometry
