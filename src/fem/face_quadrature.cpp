#include "fem/face_quadrature.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "fem/elements/element_kind.hpp"
#include "fem/shape_functions.hpp"

namespace seiche::fem {

namespace {

// The two tangents dx/ds, dx/dt of the face at `natural` on the reference geometry (shells:
// s, t = xi, eta at zeta; bricks: the two natural coordinates after the face's fixed one, in
// cyclic order, so that ds x dt points along +xi_d).
std::pair<Vec3, Vec3> face_tangents(const Model& m, const Face& face, const Vec3& q) {
  const auto nodes = m.mesh.element_nodes(face.element);
  const int n = static_cast<int>(nodes.size());
  Vec3 gs = Vec3::Zero(), gt = Vec3::Zero();
  if (element_traits(m.mesh.kind[face.element]).mid_surface) {
    const Shape2 s = quad_shape(n, q.x(), q.y());
    const double hz = 0.5 * m.mesh.thickness[face.element] * q.z();
    for (int a = 0; a < n; ++a) {
      const Vec3 x = m.mesh.x[nodes[a]] + hz * m.mesh.director[nodes[a]];
      gs += s.dxi[a] * x;
      gt += s.deta[a] * x;
    }
    return {gs, gt};
  }
  const int d = face.side / 2, ds = (d + 1) % 3, dt = (d + 2) % 3;
  const Shape3 s = hex_shape(n, q.x(), q.y(), q.z());
  for (int a = 0; a < n; ++a) {
    gs += s.dN[ds][a] * m.mesh.x[nodes[a]];
    gt += s.dN[dt][a] * m.mesh.x[nodes[a]];
  }
  return {gs, gt};
}

}  // namespace

Vec3 face_natural(const Model& m, const Face& face, double s, double t) {
  if (element_traits(m.mesh.kind[face.element]).mid_surface) return {s, t, double(face.side)};
  const int d = face.side / 2;
  Vec3 q;
  q[d] = face.side % 2 == 0 ? -1.0 : 1.0;
  q[(d + 1) % 3] = s;
  q[(d + 2) % 3] = t;
  return q;
}

double face_jacobian(const Model& m, const Face& face, const Vec3& natural) {
  const auto [gs, gt] = face_tangents(m, face, natural);
  return gs.cross(gt).norm();
}

std::vector<FacePoint> face_points(const Model& m, const Face& face, int order) {
  const GaussRule r = gauss_legendre(order);
  std::vector<FacePoint> points;
  points.reserve(static_cast<std::size_t>(r.n * r.n));
  for (int i = 0; i < r.n; ++i) {
    for (int j = 0; j < r.n; ++j) {
      const Vec3 q = face_natural(m, face, r.x[i], r.x[j]);
      points.push_back({face.element, q, r.w[i] * r.w[j] * face_jacobian(m, face, q)});
    }
  }
  return points;
}

Vec3 face_normal(const Model& m, const Face& face, const Vec3& natural) {
  const auto [gs, gt] = face_tangents(m, face, natural);
  const Vec3 n = gs.cross(gt).normalized();
  if (!element_traits(m.mesh.kind[face.element]).mid_surface) {
    return face.side % 2 == 0 ? Vec3(-n) : n;  // ds x dt is along +xi_d
  }
  // Along the director at +1 (ds x dt of a shell follows its node order; the director decides).
  const auto nodes = m.mesh.element_nodes(face.element);
  const Shape2 s = quad_shape(static_cast<int>(nodes.size()), natural.x(), natural.y());
  Vec3 V = Vec3::Zero();
  for (std::size_t a = 0; a < nodes.size(); ++a) V += s.N[a] * m.mesh.director[nodes[a]];
  return (n.dot(V) >= 0.0 ? n : Vec3(-n)) * double(face.side);
}

void add_point_force(const Model& m, const DofMap& dofs, int e, const Vec3& q, const Vec3& F,
                     Eigen::VectorXd& f, const std::vector<Vec3>* directors) {
  const auto nodes = m.mesh.element_nodes(e);
  const int n = static_cast<int>(nodes.size());
  if (element_traits(m.mesh.kind[e]).mid_surface) {
    const Shape2 s = quad_shape(n, q.x(), q.y());
    const double hz = 0.5 * m.mesh.thickness[e] * q.z();
    for (int a = 0; a < n; ++a) {
      const int first = dofs.first[nodes[a]];
      f.segment<3>(first) += s.N[a] * F;
      const auto node = static_cast<std::size_t>(nodes[a]);
      const Vec3& d = directors ? (*directors)[node] : m.mesh.director[node];
      f.segment<3>(first + 3) += s.N[a] * (hz * d).cross(F);
    }
    return;
  }
  const Shape3 s = hex_shape(n, q.x(), q.y(), q.z());
  for (int a = 0; a < n; ++a) f.segment<3>(dofs.first[nodes[a]]) += s.N[a] * F;
}

}  // namespace seiche::fem
