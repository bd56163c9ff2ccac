#include "fem/added_mass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "fem/elements/element_kind.hpp"
#include "fem/face_piece.hpp"
#include "fem/face_quadrature.hpp"
#include "fem/shape_functions.hpp"

namespace seiche::fem {

namespace {

// Gauss points per direction on a face or a piece of it: N_a^2 J is of degree 4 per direction
// on a flat quadratic face, which 4 points integrate exactly when m_a is constant; the sqrt
// profile is analytic away from the surface, where 4 points leave ~1e-7 (measured).
constexpr int order = 4;
// Bisections of a piece the water level touches. Each leaf next to the surface keeps the
// sqrt(z_w - z) endpoint behaviour: 4-point Gauss on int_0^1 sqrt(x) dx errs by 1.2e-3 of it,
// and that leaf holds a share (2^-depth)^1.5 of its face column's mass, so the error is about
// 1.2e-3 * 2^-9 = 2.3e-6 of a face column's added mass at depth 6 (test_added_mass.cpp).
constexpr int max_depth = 6;

// The shape functions of the face's element at a point of the face and the point on the
// reference geometry (shells: on the top or bottom surface, eq. 1' of theory-fem.md).
struct FaceShape {
  std::array<double, 27> N{};
  Vec3 x = Vec3::Zero();
};

FaceShape face_shape(const Model& m, const Face& face, const Vec3& q) {
  const auto nodes = m.mesh.element_nodes(face.element);
  const int n = static_cast<int>(nodes.size());
  FaceShape out;
  if (element_traits(m.mesh.kind[face.element]).mid_surface) {
    const Shape2 s = quad_shape(n, q.x(), q.y());
    const double hz = 0.5 * m.mesh.thickness[face.element] * q.z();
    for (int a = 0; a < n; ++a) {
      out.N[a] = s.N[a];
      out.x += s.N[a] * (m.mesh.x[nodes[a]] + hz * m.mesh.director[nodes[a]]);
    }
    return out;
  }
  const Shape3 s = hex_shape(n, q.x(), q.y(), q.z());
  for (int a = 0; a < n; ++a) {
    out.N[a] = s.N[a];
    out.x += s.N[a] * m.mesh.x[nodes[a]];
  }
  return out;
}

// What the quadrature of one face gathers: per element node int N_a^2 m_a dA and
// int N_a^2 m_a n n^T dA (the HRZ diagonal), and the face's totals.
struct FaceSums {
  std::array<double, 27> weight{};
  std::array<Mat3, 27> block;
  AddedMassSummary total;
  double first_moment = 0.0;  // int m_a z dA
  FaceSums() { block.fill(Mat3::Zero()); }
};

class FaceIntegrator {
 public:
  FaceIntegrator(const Model& m, const AddedMass& added) : m_(m), added_(added) {}

  FaceSums integrate(const Face& face) const {
    FaceSums sums;
    piece(face, FacePiece{}, 0, sums);
    return sums;
  }

 private:
  // The z range of a piece (FacePiece::z_range) on the reference geometry.
  std::pair<double, double> z_range(const Face& face, const FacePiece& p) const {
    return p.z_range([&](double s, double t) {
      return face_shape(m_, face, face_natural(m_, face, s, t)).x.z();
    });
  }
  // Bisected while the level is within the piece's height above its top or the bottom
  // crosses it (up to max_depth); pieces all dry or all below the bottom hold nothing.
  void piece(const Face& face, const FacePiece& p, int depth, FaceSums& sums) const {
    const auto [lo, hi] = z_range(face, p);
    if (lo >= added_.level || hi <= added_.bottom) return;
    const bool near_level = added_.level - hi <= hi - lo;
    const bool crosses_bottom = lo < added_.bottom && added_.bottom < hi;
    const double h = 0.5 * p.size;
    if (depth < max_depth && (near_level || crosses_bottom)) {
      for (const FacePiece& c : p.quarters()) piece(face, c, depth + 1, sums);
      return;
    }
    const GaussRule r = gauss_legendre(order);
    for (int i = 0; i < r.n; ++i) {
      for (int j = 0; j < r.n; ++j) {
        const Vec3 q = face_natural(m_, face, p.s0 + h * (1.0 + r.x[i]), p.t0 + h * (1.0 + r.x[j]));
        add_point(face, q, r.w[i] * r.w[j] * h * h * face_jacobian(m_, face, q), sums);
      }
    }
  }
  // A Gauss point's m_a dA into the face's sums.
  void add_point(const Face& face, const Vec3& q, double area, FaceSums& sums) const {
    const FaceShape shape = face_shape(m_, face, q);
    const double mass = westergaard_mass_per_area(added_, shape.x.z()) * area;
    if (mass == 0.0) return;
    const Vec3 n = face_normal(m_, face, q);
    const Mat3 nn = n * n.transpose();
    sums.total.mass += mass;
    sums.total.wet_area += area;
    sums.total.normal_mass += mass * n.cwiseAbs2();
    sums.first_moment += mass * shape.x.z();
    const int nodes = static_cast<int>(m_.mesh.element_nodes(face.element).size());
    for (int a = 0; a < nodes; ++a) {
      const double w = shape.N[a] * shape.N[a] * mass;
      sums.weight[a] += w;
      sums.block[a] += w * nn;
    }
  }

  const Model& m_;
  const AddedMass& added_;
};

}  // namespace

// Westergaard 1933, eq. 36: p = 7/8 rho a sqrt(H y), y = z_w - z the depth below the surface.
double westergaard_mass_per_area(const AddedMass& added, double z) {
  if (z >= added.level || z < added.bottom) return 0.0;
  const double H = added.level - added.bottom;
  return 0.875 * added.density * std::sqrt(H * (added.level - z));
}

AddedMassSummary summarize_added_mass(const Model& model, const DofMap& /*dofs*/,
                                      const AddedMass& added) {
  const FaceIntegrator integrator(model, added);
  AddedMassSummary s;
  double first_moment = 0.0;
  for (const Face& face : added.faces) {
    const FaceSums f = integrator.integrate(face);
    s.mass += f.total.mass;
    s.wet_area += f.total.wet_area;
    s.normal_mass += f.total.normal_mass;
    first_moment += f.first_moment;
  }
  s.centroid = s.mass > 0.0 ? first_moment / s.mass : 0.0;
  return s;
}

// HRZ lumping per face (Hinton, Rock & Zienkiewicz 1976): node a takes the block
// int N_a^2 m_a n n^T dA scaled by int m_a dA / sum_b int N_b^2 m_a dA.
std::vector<NodalAddedMass> added_mass_blocks(const Model& model, const DofMap& /*dofs*/) {
  std::vector<Mat3> blocks(static_cast<std::size_t>(model.mesh.nodes()), Mat3::Zero());
  std::vector<char> wet(blocks.size(), 0);
  for (const AddedMass& added : model.added_masses) {
    const FaceIntegrator integrator(model, added);
    for (const Face& face : added.faces) {
      const FaceSums f = integrator.integrate(face);
      double weights = 0.0;
      for (const double w : f.weight) weights += w;
      if (!(weights > 0.0)) continue;
      const double scale = f.total.mass / weights;
      const auto nodes = model.mesh.element_nodes(face.element);
      for (std::size_t a = 0; a < nodes.size(); ++a) {
        if (f.weight[a] == 0.0) continue;
        const auto k = static_cast<std::size_t>(nodes[a]);
        blocks[k] += scale * f.block[a];
        wet[k] = 1;
      }
    }
  }
  std::vector<NodalAddedMass> out;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (wet[k]) out.push_back({static_cast<int>(k), 0.5 * (blocks[k] + blocks[k].transpose())});
  }
  return out;
}

}  // namespace seiche::fem
