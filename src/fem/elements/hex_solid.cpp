#include "fem/elements/hex_solid.hpp"

#include <Eigen/Dense>

#include "core/error.hpp"

namespace seiche::fem {

HexSolid::HexSolid(int nodes, const std::array<Vec3, 27>& x, int order)
    : node_count_(nodes), x_(x), order_(order) {}

// Small-strain B in Voigt order xx yy zz xy yz zx (ZTZ eq. 6.11).
Eigen::Matrix<double, 6, 81> HexSolid::B_at(const Shape3& s, double& detJ) const {
  Mat3 J = Mat3::Zero();  // J(i, d) = dx_i / dxi_d
  for (int a = 0; a < node_count_; ++a) {
    for (int d = 0; d < 3; ++d) J.col(d) += s.dN[d][a] * x_[a];
  }
  detJ = J.determinant();
  if (!(detJ > 0.0))
    throw core::NumericalError(
        "brick element with det J <= 0 (inverted or "
        "badly distorted; check the node order)");
  const Mat3 Jinv = J.inverse();
  Eigen::Matrix<double, 6, 81> B = Eigen::Matrix<double, 6, 81>::Zero();
  for (int a = 0; a < node_count_; ++a) {
    const Vec3 dn(s.dN[0][a], s.dN[1][a], s.dN[2][a]);
    const Vec3 g = Jinv.transpose() * dn;  // dN_a/dx
    const int c = 3 * a;
    B(0, c) = g.x();
    B(1, c + 1) = g.y();
    B(2, c + 2) = g.z();
    B(3, c) = g.y(), B(3, c + 1) = g.x();
    B(4, c + 1) = g.z(), B(4, c + 2) = g.y();
    B(5, c) = g.z(), B(5, c + 2) = g.x();
  }
  return B;
}

// K = sum w det J B^T D B (ZTZ eq. 9.1).
void HexSolid::stiffness(const Material& material, HexMatrix& K) const {
  K.setZero();
  const GaussRule r = gauss_legendre(order_);
  Vec6 sig;
  Mat6 D;
  solid_update(material, Vec6::Zero(), {}, sig, D);
  for (int i = 0; i < r.n; ++i) {
    for (int j = 0; j < r.n; ++j) {
      for (int k = 0; k < r.n; ++k) {
        double detJ = 0.0;
        const auto B = B_at(hex_shape(node_count_, r.x[i], r.x[j], r.x[k]), detJ);
        K.noalias() += (r.w[i] * r.w[j] * r.w[k] * detJ) * B.transpose() * (D * B);
      }
    }
  }
}

// Calls visit(sigma, D, B, w) at every Gauss point p = (n i + j) n + k of the element's rule with
// the material's stress and tangent at B u_e from the point's history, w = w_i w_j w_k det J.
template <class Visit>
void HexSolid::for_each_point(const Material& material, const HexVector& ue,
                              const ElementHistory& history, Visit&& visit) const {
  const GaussRule r = gauss_legendre(order_);
  for (int i = 0; i < r.n; ++i) {
    for (int j = 0; j < r.n; ++j) {
      for (int k = 0; k < r.n; ++k) {
        double detJ = 0.0;
        const auto B = B_at(hex_shape(node_count_, r.x[i], r.x[j], r.x[k]), detJ);
        Vec6 sig;
        Mat6 D;
        solid_update(material, B * ue, history.view((r.n * i + j) * r.n + k), sig, D);
        visit(sig, D, B, r.w[i] * r.w[j] * r.w[k] * detJ);
      }
    }
  }
}

// f = sum w det J B^T sigma, K = sum w det J B^T D_t B (ZTZ eq. 9.1 with the material tangent).
void HexSolid::internal_force(const Material& material, const HexVector& ue,
                              const ElementHistory& history, HexVector& f, HexMatrix& K) const {
  f.setZero();
  K.setZero();
  for_each_point(material, ue, history,
                 [&](const Vec6& sig, const Mat6& D, const auto& B, double w) {
                   f.noalias() += (w * B.transpose()) * sig;
                   K.noalias() += (w * B.transpose()) * (D * B);
                 });
}

// M = sum w det J rho N^T N, always 3x3x3 (exact for affine bricks).
void HexSolid::mass(double rho, HexMatrix& M) const {
  M.setZero();
  const GaussRule r = gauss_legendre(3);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        const Shape3 s = hex_shape(node_count_, r.x[i], r.x[j], r.x[k]);
        double detJ = 0.0;
        B_at(s, detJ);
        const double w = r.w[i] * r.w[j] * r.w[k] * detJ * rho;
        for (int a = 0; a < node_count_; ++a) {
          for (int b = 0; b < node_count_; ++b) {
            const double m = w * s.N[a] * s.N[b];
            for (int d = 0; d < 3; ++d) M(3 * a + d, 3 * b + d) += m;
          }
        }
      }
    }
  }
}

namespace {

// f_a = int N_a t(n dA) over face `face` by 3x3 Gauss, where `load` maps the outward area vector
// n dA at a face point to the force on that area element.
template <class Load>
void face_load(int n, const std::array<Vec3, 27>& x, int face, Load&& load, HexVector& f) {
  f.setZero();
  const int fixed = face / 2, u = (fixed + 1) % 3, v = (fixed + 2) % 3;
  const double c = (face % 2 == 0) ? -1.0 : 1.0;
  const GaussRule r = gauss_legendre(3);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double q[3];
      q[fixed] = c, q[u] = r.x[i], q[v] = r.x[j];
      const Shape3 s = hex_shape(n, q[0], q[1], q[2]);
      Vec3 tu = Vec3::Zero(), tv = Vec3::Zero();
      for (int a = 0; a < n; ++a) tu += s.dN[u][a] * x[a], tv += s.dN[v][a] * x[a];
      const Vec3 nda = c * tu.cross(tv) * (r.w[i] * r.w[j]);  // outward: (u, v, fixed) is cyclic
      const Vec3 force = load(nda);
      for (int a = 0; a < n; ++a) f.segment<3>(3 * a) += s.N[a] * force;
    }
  }
}

}  // namespace

// f_a = int N_a q dA over the face (3x3 Gauss on the face).
void HexSolid::traction_load(int face, const Vec3& q_load, HexVector& f) const {
  face_load(
      node_count_, x_, face, [&](const Vec3& nda) -> Vec3 { return nda.norm() * q_load; }, f);
}

// f_a = -p int N_a n dA over the face (outward n), 3x3 Gauss on the face.
void HexSolid::pressure_load(int face, double p, HexVector& f) const {
  face_load(
      node_count_, x_, face, [&](const Vec3& nda) -> Vec3 { return -p * nda; }, f);
}

Vec6 HexSolid::stress(const Material& material, const Vec3& q, const HexVector& ue) const {
  double detJ = 0.0;
  const auto B = B_at(hex_shape(node_count_, q.x(), q.y(), q.z()), detJ);
  Vec6 sig;
  Mat6 D;
  solid_update(material, B * ue, {}, sig, D);
  return sig;
}

Vec6 HexSolid::mean_stress(const Material& material, const HexVector& ue,
                           const ElementHistory& history) const {
  Vec6 mean = Vec6::Zero();
  double volume = 0.0;
  for_each_point(material, ue, history, [&](const Vec6& sig, const Mat6&, const auto&, double w) {
    mean += w * sig;
    volume += w;
  });
  return mean / volume;
}

double HexSolid::volume() const {
  const GaussRule r = gauss_legendre(3);
  double V = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        double detJ = 0.0;
        B_at(hex_shape(node_count_, r.x[i], r.x[j], r.x[k]), detJ);
        V += r.w[i] * r.w[j] * r.w[k] * detJ;
      }
  return V;
}

}  // namespace seiche::fem
