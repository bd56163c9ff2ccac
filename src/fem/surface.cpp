#include "fem/surface.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "fem/corotational.hpp"
#include "fem/shape_functions.hpp"

namespace seiche::fem {

namespace {

Vec3 current_director(const Model& m, const DofMap& dofs, const Eigen::VectorXd& u, int n) {
  return rotation_exp(u.segment<3>(dofs.first[n] + 3)) * m.mesh.director[n];
}

// Mid-surface and directors (shells): x = sum N_a (x_a + u_a + zeta h/2 d_a) with the current
// director d_a = R_a V_a, R_a = exp([theta_a]x) (CR10; theory eq. 1' is its linearisation
// V_a + theta_a x V_a), velocity sum N_a (v_a + zeta h/2 w_a x d_a) (w_a: v's rotation entries).
template <class Director>
SurfacePoint mid_surface_point(const Model& m, const DofMap& dofs, int e, const Vec3& q,
                               const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                               Director&& director) {
  const auto nodes = m.mesh.element_nodes(e);
  const Shape2 s = quad_shape(static_cast<int>(nodes.size()), q.x(), q.y());
  const double hz = 0.5 * m.mesh.thickness[e] * q.z();
  SurfacePoint p;
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const int n = nodes[a], f = dofs.first[n];
    const Vec3 d = director(n);
    p.x += s.N[a] * (m.mesh.x[n] + Vec3(u.segment<3>(f)) + hz * d);
    p.velocity += s.N[a] * (Vec3(v.segment<3>(f)) + hz * Vec3(v.segment<3>(f + 3)).cross(d));
    p.normal += s.N[a] * d;
  }
  p.normal.normalize();
  return p;
}

// Solid (bricks): x = sum N_a (x_a + u_a); the outward normal of the deformed face at |xi_d| = 1.
SurfacePoint solid_point(const Model& m, const DofMap& dofs, int e, const Vec3& q,
                         const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  const auto nodes = m.mesh.element_nodes(e);
  const Shape3 s = hex_shape(static_cast<int>(nodes.size()), q.x(), q.y(), q.z());
  SurfacePoint p;
  Mat3 J = Mat3::Zero();  // deformed dx/dxi
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const int n = nodes[a], f = dofs.first[n];
    const Vec3 x = m.mesh.x[n] + Vec3(u.segment<3>(f));
    p.x += s.N[a] * x;
    p.velocity += s.N[a] * Vec3(v.segment<3>(f));
    for (int d = 0; d < 3; ++d) J.col(d) += s.dN[d][a] * x;
  }
  for (int d = 0; d < 3; ++d) {
    if (std::abs(std::abs(q[d]) - 1.0) > 1e-12) continue;
    const Vec3 n = J.col((d + 1) % 3).cross(J.col((d + 2) % 3));  // along +xi_d
    p.normal = (q[d] > 0 ? n : Vec3(-n)).normalized();
    break;
  }
  return p;
}

}  // namespace

SurfacePoint element_point(const Model& m, const DofMap& dofs, int e, const Vec3& natural,
                           const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  if (!element_traits(m.mesh.kind[e]).mid_surface) return solid_point(m, dofs, e, natural, u, v);
  return mid_surface_point(m, dofs, e, natural, u, v,
                           [&](int n) { return current_director(m, dofs, u, n); });
}

SurfacePoint element_point(const Model& m, const DofMap& dofs, int e, const Vec3& natural,
                           const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                           const std::vector<Vec3>& directors) {
  if (!element_traits(m.mesh.kind[e]).mid_surface) return solid_point(m, dofs, e, natural, u, v);
  return mid_surface_point(m, dofs, e, natural, u, v,
                           [&](int n) { return directors[static_cast<std::size_t>(n)]; });
}

std::vector<Vec3> current_directors(const Model& m, const DofMap& dofs, const Eigen::VectorXd& u) {
  std::vector<Vec3> d(static_cast<std::size_t>(m.mesh.nodes()), Vec3::Zero());
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    const auto k = static_cast<std::size_t>(n);
    if (dofs.count[k] == 6) d[k] = current_director(m, dofs, u, n);
  }
  return d;
}

}  // namespace seiche::fem
