// The coupling queries: a rigid motion u = c + w x X, theta = w (velocity likewise) moves every
// element point by exactly c + w x X (linearised kinematics), for shells at any zeta and for
// bricks; the normal is the rotated director / face normal.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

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
  const Vec3 c(1e-3, -2e-3, 5e-4), w(2e-4, -1e-4, 3e-4);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.total);
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    u.segment<3>(dofs.first[n]) = c + w.cross(m.mesh.x[n]);
    if (dofs.count[n] == 6) u.segment<3>(dofs.first[n] + 3) = w;
  }
  for (int e = 0; e < m.mesh.elements(); ++e) {
    const Vec3 q(0.3, -0.6, element_traits(m.mesh.kind[e]).mid_surface ? 0.8 : 1.0);
    const SurfacePoint p0 = element_point(m, dofs, e, q, Eigen::VectorXd::Zero(dofs.total), u);
    const SurfacePoint p1 = element_point(m, dofs, e, q, u, u);
    const Vec3 expected = p0.x + c + w.cross(p0.x);
    EXPECT_LT((p1.x - expected).norm(), 1e-14 * 10) << e;
    EXPECT_LT((p1.velocity - (c + w.cross(p0.x))).norm(), 1e-15 * 10) << e;
    // normal rotated by w to first order: error O(|w|^2) = 1e-7
    EXPECT_LT((p1.normal - (p0.normal + w.cross(p0.normal))).norm(), 1e-7) << e;
  }
}
