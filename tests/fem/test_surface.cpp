// The coupling queries: a rigid motion of any size, u = c + (R - I) X with theta = log R on the
// rotations (the total rotation vector corotational analyses keep), velocity w x R X (w on the
// rotations), moves every element point by exactly x = c + R X with velocity w x (x - c), for
// shells at any zeta and for bricks; the normal is R n (exact up to round-off).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "fem/corotational.hpp"
#include "fem/shape_functions.hpp"
#include "fem/surface.hpp"
#include "fem_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

TEST(SurfacePoint, RigidMotionIsReproducedExactly) {
  Model m = model_with(1e9, 0.3);
  PatchSpec p = cylinder_patch(Vec3(0, 0, 0), 2.0, -0.3, 0.4, 1.0);
  p.nx = p.ny = 2;
  p.thickness = 0.1;
  add_patch(m.mesh, p);
  add_brick_box(m.mesh, Vec3(0, 0, -3), Vec3(1, 1, -2), {1, 1, 1}, ElementKind::hex27, 0);
  compute_directors(m.mesh);
  const DofMap dofs = number_dofs(m);
  const Vec3 c(1e-1, -2e-1, 5e-2), theta(1.2, -0.7, 0.9), w(2.0, 1.0, -3.0);  // |theta| 1.65 rad
  const Mat3 R = rotation_exp(theta);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.total), v = u;
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    u.segment<3>(dofs.first[n]) = c + (R - Mat3::Identity()) * m.mesh.x[n];
    v.segment<3>(dofs.first[n]) = w.cross(R * m.mesh.x[n]);
    if (dofs.count[n] == 6) u.segment<3>(dofs.first[n] + 3) = theta;
    if (dofs.count[n] == 6) v.segment<3>(dofs.first[n] + 3) = w;
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  for (int e = 0; e < m.mesh.elements(); ++e) {
    const Vec3 q(0.3, -0.6, element_traits(m.mesh.kind[e]).mid_surface ? 0.8 : 1.0);
    const SurfacePoint p0 = element_point(m, dofs, e, q, zero, zero);
    const SurfacePoint p1 = element_point(m, dofs, e, q, u, v);
    EXPECT_LT((p1.x - (c + R * p0.x)).norm(), 1e-14) << e;  // round-off of O(1) coordinates
    EXPECT_LT((p1.velocity - w.cross(p1.x - c)).norm(), 1e-13) << e;
    EXPECT_LT((p1.normal - R * p0.normal).norm(), 1e-14) << e;
  }
}
