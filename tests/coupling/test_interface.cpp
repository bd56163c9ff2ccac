// The interface particles (coupling/interface.hpp) and their motion over a coupling step
// (coupling/interface_motion.hpp).
//
// References: the layout of a rigid wall's dynamic boundary (first layer dp/2 behind the
// surface, layers dp apart, one particle per dp x dp of face: exact counts); a rigid-body motion
// of the structure, of any size, moves every particle by exactly that motion (consistent
// mapping; round-off only); the motion over a step lands on the structure's positions
// at both ends and its velocity integrates to the step's displacement (exact).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "coupling/interface.hpp"
#include "coupling/interface_motion.hpp"
#include "fem/mesh_generators.hpp"
#include "geometry/proximity.hpp"

using namespace seiche;
using namespace seiche::coupling;

namespace {

// A 1.2 x 1.5 m plate in the yz plane at x = 1.2 (normal +x), 4 x 5 nine-node shells, 12 mm.
fem::Model vertical_plate(int nx = 4, int ny = 5) {
  fem::Model m;
  m.materials = {fem::LinearElastic{.E = 2e11, .nu = 0.3, .rho = 7850.0}};
  fem::PatchSpec p = fem::rectangle_patch(1.2, 1.5, 0.0, fem::RectanglePlane::yz);
  p.nx = nx;
  p.ny = ny;
  p.thickness = 0.012;
  auto base = p.map;
  p.map = [base](double s, double t) { return Vec3(base(s, t) + Vec3(1.2, 0.0, 0.0)); };
  fem::add_patch(m.mesh, p);
  fem::compute_directors(m.mesh);
  return m;
}

// u = c + (R - I) X on every node (and theta = log R on the shells' rotations): every particle
// of `in` moves to c + R x and its normal to R n, to `tolerance`.
void expect_rigid_motion_moves_particles(const fem::Model& m, const Interface& in, const Vec3& c,
                                         const Vec3& theta, double tolerance) {
  const fem::DofMap dofs = fem::number_dofs(m);
  const Mat3 R = Eigen::AngleAxisd(theta.norm(), theta.normalized()).toRotationMatrix();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.total);
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    u.segment<3>(dofs.first[n]) = c + (R - Mat3::Identity()) * m.mesh.x[n];
    if (dofs.count[n] == 6) u.segment<3>(dofs.first[n] + 3) = theta;
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  for (const Binding& b : in.particles) {
    const Placed p0 = place(m, dofs, in, b, zero);
    const Placed p1 = place(m, dofs, in, b, u);
    EXPECT_LT((p1.x - (c + R * p0.x)).norm(), tolerance);
    EXPECT_LT((p1.normal - R * p0.normal).norm(), tolerance);
  }
}

}  // namespace

// The wet bottom face (fluid at x < 1.2): 1.2/0.05 x 1.5/0.05 = 24 x 30 particles per layer, the
// layers at x = 1.2 - 0.006 + (k + 1/2) 0.05 behind the wet face x = 1.194, normals -x.
TEST(Interface, LayersLieBehindTheWetFaceLikeADynamicBoundary) {
  const fem::Model m = vertical_plate();
  const double dp = 0.05;
  const Interface in = make_interface(m, m.mesh.face_sets.at("bottom"), "bottom", dp, {3}, 3);
  ASSERT_EQ(in.particles.size(), 3u * 24u * 30u);
  EXPECT_EQ(in.points.size(), 20u * 9u);
  const fem::DofMap dofs = fem::number_dofs(m);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  const geometry::SampledSurface s = sampled_surface(m, dofs, in, "plate");
  for (std::size_t i = 0; i < in.particles.size(); ++i) {
    const double k = in.particles[i].offset / dp - 0.5;
    EXPECT_NEAR(k, std::round(k), 1e-12);
    EXPECT_NEAR(s.particles[i].x(), 1.2 - 0.006 + in.particles[i].offset, 1e-12);
    EXPECT_NEAR(s.foot[i].x(), 1.194, 1e-12);
    EXPECT_LT((s.normal[i] + Vec3::UnitX()).norm(), 1e-12);
  }
  // The closest point of the sampled surface to a particle is its own foot point.
  EXPECT_LT(
      (geometry::closest_point(geometry::WallSurface(s), s.particles[100], 3) - s.foot[100]).norm(),
      1e-12);
}

// Staggered layers: layer 1 at the cell corners, half a spacing on along y and z (the faces'
// shifted cells end on their +1 edges, which the next face does not repeat): 24 x 30 per layer
// (the corner row at y = 0 and the column at z = 0 are the ones a staggered layer lacks), layers
// 0 and 2 at the cell centres, no two particles closer than dp.
TEST(Interface, StaggeredLayersSitAtTheCellCorners) {
  const fem::Model m = vertical_plate();
  const double dp = 0.05;
  const Interface in = make_interface(m, m.mesh.face_sets.at("bottom"), "bottom", dp, {3, true}, 3);
  ASSERT_EQ(in.particles.size(), 3u * 24u * 30u);
  const fem::DofMap dofs = fem::number_dofs(m);
  const geometry::SampledSurface s = sampled_surface(m, dofs, in, "plate");
  std::vector<Vec3> layer1;
  for (std::size_t i = 0; i < in.particles.size(); ++i) {
    const int layer = static_cast<int>(std::lround(in.particles[i].offset / dp - 0.5));
    const double corner = layer == 1 ? 0.0 : 0.5;  // y / dp - corner, z / dp - corner: whole
    for (double c : {s.particles[i].y(), s.particles[i].z()}) {
      EXPECT_NEAR(c / dp - corner, std::round(c / dp - corner), 1e-9) << "layer " << layer;
    }
    if (layer == 1) layer1.push_back(s.particles[i]);
  }
  EXPECT_EQ(layer1.size(), 24u * 30u);
  EXPECT_EQ(geometry::remove_duplicates(s.particles, 0.99 * dp).size(), s.particles.size());
}

// u = c + (R - I) X, theta = log R (|theta| = 1.65 rad: the total rotation vector that
// corotational analyses keep): every particle moves to c + R x and its normal to R n, exactly.
TEST(Interface, RigidMotionMovesEveryParticleByThatMotion) {
  const fem::Model m = vertical_plate(2, 2);
  const Interface in = make_interface(m, m.mesh.face_sets.at("top"), "top", 0.1, {3}, 3);
  expect_rigid_motion_moves_particles(m, in, Vec3(0.1, -0.2, 0.05), Vec3(1.2, -0.7, 0.9), 1e-14);
}

// 2D: a floor strip along x, 0.2 m wide in y, one element across: one row of particles per
// layer at y = 0 along x (1.0 / 0.02 = 50 per layer); two elements across y are refused.
TEST(Interface, TwoDimensionalStripGivesOneRowPerLayer) {
  fem::Model m;
  m.materials = {fem::LinearElastic{.E = 7e10, .nu = 0.0, .rho = 2700.0}};
  fem::PatchSpec p = fem::rectangle_patch(1.0, 0.2);
  p.nx = 5;
  p.ny = 1;
  auto base = p.map;
  p.map = [base](double s, double t) { return Vec3(base(s, t) - Vec3(0.0, 0.1, 0.0)); };
  fem::add_patch(m.mesh, p);
  fem::compute_directors(m.mesh);
  const Interface in = make_interface(m, m.mesh.face_sets.at("top"), "top", 0.02, {2}, 2);
  ASSERT_EQ(in.particles.size(), 2u * 50u);
  const fem::DofMap dofs = fem::number_dofs(m);
  const geometry::SampledSurface s = sampled_surface(m, dofs, in, "floor");
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_EQ(s.particles[i].y(), 0.0);
    EXPECT_NEAR(s.foot[i].z(), 0.005, 1e-12);  // top face of the 10 mm default thickness
  }
  fem::Model two = m;
  two.mesh = fem::Mesh{};
  p.ny = 2;
  fem::add_patch(two.mesh, p);
  fem::compute_directors(two.mesh);
  EXPECT_THROW(make_interface(two, two.mesh.face_sets.at("top"), "top", 0.02, {2}, 2),
               core::InputError);
}

// Brick faces: a 0.4 x 0.3 x 0.1 m box of 2 x 2 x 1 hex20 with its xmax faces (x = 0.4) wet:
// 0.3 / 0.05 x 0.1 / 0.05 = 6 x 2 particles per layer, at x = 0.4 - (k + 1/2) 0.05 behind the
// face, inside the bricks (as a rigid wall's, and without a thickness to add: the face is the
// surface), normals +x into the fluid; a rigid-body motion (the bricks' nodes carry translations
// only) moves them by that motion, exactly.
TEST(Interface, BrickFacesCarryLayersBehindTheFace) {
  fem::Model m;
  m.materials = {fem::LinearElastic{.E = 3e10, .nu = 0.2, .rho = 2400.0}};
  fem::add_brick_box(m.mesh, Vec3(0.0, 0.0, 0.0), Vec3(0.4, 0.3, 0.1), {2, 2, 1},
                     fem::ElementKind::hex20, 0);
  const double dp = 0.05;
  const Interface in = make_interface(m, m.mesh.face_sets.at("xmax"), "xmax", dp, {2}, 3);
  ASSERT_EQ(in.particles.size(), 2u * 6u * 2u);
  EXPECT_EQ(in.points.size(), 2u * 9u);
  const fem::DofMap dofs = fem::number_dofs(m);
  const geometry::SampledSurface s = sampled_surface(m, dofs, in, "block");
  for (std::size_t i = 0; i < in.particles.size(); ++i) {
    EXPECT_NEAR(s.particles[i].x(), 0.4 - in.particles[i].offset, 1e-12);
    EXPECT_NEAR(s.foot[i].x(), 0.4, 1e-12);
    EXPECT_LT((s.normal[i] - Vec3::UnitX()).norm(), 1e-12);
  }
  expect_rigid_motion_moves_particles(m, in, Vec3(0.02, -0.01, 0.03), Vec3(0.3, 0.5, -0.4), 1e-13);
}

// Over [t0, t1] a particle moves on the line from x0 to x1 with v = (x1 - x0)/(t1 - t0).
TEST(InterfaceMotion, LandsOnBothEndsWithTheStepsMeanVelocity) {
  InterfaceState a{{Vec3(0, 0, 0), Vec3(1, 0, 0)}, {Vec3::UnitX(), Vec3::UnitX()}};
  InterfaceState b{{Vec3(0, 0, 1e-3), Vec3(1, 2e-3, 0)}, {Vec3::UnitX(), Vec3::UnitY()}};
  InterfaceMotion motion(a, {0.01, 0.03});
  motion.set_step(0.5, 0.6, a, b);
  std::vector<Vec3> x(2), v(2), n(2);
  std::vector<double> d(2);
  for (const double t : {0.5, 0.55, 0.6}) {
    motion.place(t, {}, x, v);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LT((x[i] - (a.x[i] + (t - 0.5) / 0.1 * (b.x[i] - a.x[i]))).norm(), 1e-15);
      EXPECT_LT((v[i] - (b.x[i] - a.x[i]) / 0.1).norm(), 1e-14);
    }
  }
  motion.orient(0.6, {}, {}, n, d);
  EXPECT_LT((n[1] - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_EQ(d[1], 0.03);
}
