#include "fem/hydrostatic_load.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "fem/face_piece.hpp"
#include "fem/face_quadrature.hpp"
#include "fem/shape_functions.hpp"
#include "fem/surface.hpp"

namespace seiche::fem {

namespace {

// Gauss points per direction on a face or a piece of it: exact for p N_a J on a flat face below
// the level (degree 3 per direction), as the whole faces of fem::face_points are.
constexpr int order = 3;
// Bisections of a piece the level crosses. A leaf the level still crosses keeps the kink of p:
// 3-point Gauss on max(0, -x) over [-1, 1] gives 0.430 for 0.5 (14% of that leaf's load), and
// the crossed leaves of a face carry a share 4^-depth of its load, so the error is at most
// about 0.14 * 4^-6 = 3.4e-5 of the crossed face's load (measured: 8e-6, and 3.3e-2 without
// bisection; test_hydrostatic_load.cpp); about 200 pieces (1 ms) per crossed face.
constexpr int max_depth = 6;

// Positions on the faces of the reference geometry: element_point with zero displacements.
class ReferenceFaces {
 public:
  ReferenceFaces(const Model& m, const DofMap& dofs)
      : m_(m), dofs_(dofs), zero_(Eigen::VectorXd::Zero(dofs.total)) {}

  Vec3 x(const Face& face, const Vec3& natural) const {
    return element_point(m_, dofs_, face.element, natural, zero_, zero_).x;
  }
  Vec3 x(const Face& face, double s, double t) const {
    return x(face, face_natural(m_, face, s, t));
  }
  double jacobian(const Face& face, double s, double t) const {
    return face_jacobian(m_, face, face_natural(m_, face, s, t));
  }
  // The z range of a piece (FacePiece::z_range) on the reference geometry.
  std::pair<double, double> z_range(const Face& face, const FacePiece& p) const {
    return p.z_range([&](double s, double t) { return x(face, s, t).z(); });
  }
  const Model& model() const { return m_; }
  const DofMap& dofs() const { return dofs_; }

 private:
  const Model& m_;
  const DofMap& dofs_;
  Eigen::VectorXd zero_;
};

// Integrates one load's pressure over faces into f.
class Integrator {
 public:
  Integrator(const ReferenceFaces& ref, const HydrostaticLoad& load, Eigen::VectorXd& f)
      : ref_(ref), load_(load), f_(f) {}

  // A face the level crosses in pieces, any other whole (fem::face_points).
  void face(const Face& face) {
    if (crossed(face, FacePiece{})) {
      piece(face, FacePiece{}, 0);
      return;
    }
    for (const FacePoint& q : face_points(ref_.model(), face, order)) add(face, q.natural, q.area);
  }

 private:
  // p(z) = rho g (z_s - z) below the level, 0 above (17.1).
  double pressure(double z) const {
    return z < load_.level ? load_.density * load_.gravity * (load_.level - z) : 0.0;
  }
  bool crossed(const Face& face, const FacePiece& p) const {
    const auto [lo, hi] = ref_.z_range(face, p);
    return lo < load_.level && load_.level < hi;
  }
  // The force -p n A of a face point (17.2).
  void add(const Face& face, const Vec3& natural, double area) {
    const double p = pressure(ref_.x(face, natural).z());
    if (p == 0.0) return;
    const Model& m = ref_.model();
    add_point_force(m, ref_.dofs(), face.element, natural,
                    -p * area * face_normal(m, face, natural), f_);
  }
  // Bisected while the level crosses it (up to max_depth), else order x order Gauss points.
  void piece(const Face& face, const FacePiece& p, int depth) {
    const double h = 0.5 * p.size;
    if (depth < max_depth && crossed(face, p)) {
      for (const FacePiece& c : p.quarters()) piece(face, c, depth + 1);
      return;
    }
    const GaussRule r = gauss_legendre(order);
    for (int i = 0; i < r.n; ++i) {
      for (int j = 0; j < r.n; ++j) {
        const double s = p.s0 + h * (1.0 + r.x[i]), t = p.t0 + h * (1.0 + r.x[j]);
        const double area = r.w[i] * r.w[j] * h * h * ref_.jacobian(face, s, t);
        add(face, face_natural(ref_.model(), face, s, t), area);
      }
    }
  }

  const ReferenceFaces& ref_;
  const HydrostaticLoad& load_;
  Eigen::VectorXd& f_;
};

}  // namespace

void add_hydrostatic_load(const Model& model, const DofMap& dofs, const HydrostaticLoad& load,
                          Eigen::VectorXd& f) {
  const ReferenceFaces ref(model, dofs);
  Integrator integrator(ref, load, f);
  for (const Face& face : load.faces) integrator.face(face);
}

std::pair<double, double> faces_z_range(const Model& model, const DofMap& dofs,
                                        const std::vector<Face>& faces) {
  const ReferenceFaces ref(model, dofs);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Face& face : faces) {
    const auto [a, b] = ref.z_range(face, FacePiece{});
    lo = std::min(lo, a), hi = std::max(hi, b);
  }
  return {lo, hi};
}

}  // namespace seiche::fem
