// Modal participation factors and effective modal masses: the Euler-Bernoulli cantilever's
// effective-mass ratios and the rigid-body modes of a free structure.
#include <gtest/gtest.h>

#include "fem/mesh_generators.hpp"
#include "fem/modal.hpp"
#include "fem_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {

Model strip(int ny, bool clamped) {
  Model m = model_with(2.1e11, 0.3, 7850);
  PatchSpec p = rectangle_patch(0.1, 1.0);
  p.nx = 1, p.ny = ny, p.thickness = 0.005;
  add_patch(m.mesh, p);
  compute_directors(m.mesh);
  if (clamped) support(m, "ymin", "fixed");
  return m;
}

}  // namespace

// Reference: a uniform cantilever beam's effective modal masses M*_n / (m L) = (int phi_n)^2 /
// (L int phi_n^2) = 0.6131, 0.1883, 0.0647 for the first three bending modes (from the exact
// mode shapes phi = cosh bx - cos bx - s_n (sinh bx - sin bx), beta_n L = 1.8751, 4.6941, 7.8548,
// integrated numerically).
// A steel strip 0.1 x 1 m, 5 mm thick (shell9, 1 x 16), clamped at y = 0, shaken along z: the
// plate's out-of-plane bending modes are the beam's (nu enters the stiffness, not the shapes);
// twisting modes have Gamma = 0, in-plane bending modes participate along x only. Tolerance 1%: the
// mass of the clamped row of nodes (1/64 of the strip with consistent mass, part of the reference's
// m L) does not take part.
TEST(ModalParticipation, CantileverEffectiveMassesMatchBeamTheory) {
  const Model m = strip(16, true);
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  for (const bool lumped : {false, true}) {
    const ModalResult modes = solve_modal(asmb, {.modes = 8, .lumped_mass = lumped});
    const ModalParticipation p = modal_participation(asmb, modes, lumped);
    EXPECT_NEAR(p.total_mass.z(), 7850 * 0.1 * 1.0 * 0.005, 1e-9);
    std::vector<double> bending;
    for (std::size_t n = 0; n < modes.frequency.size(); ++n) {
      const double ratio = p.effective_mass[n].z() / p.total_mass.z();
      if (ratio > 1e-6) {  // out-of-plane bending: no in-plane participation
        bending.push_back(ratio);
        EXPECT_LT(p.effective_mass[n].x() + p.effective_mass[n].y(), 1e-12 * p.total_mass.x());
      }
    }
    ASSERT_GE(bending.size(), 3u);
    EXPECT_NEAR(bending[0], 0.6131, 0.01 * 0.6131) << "lumped " << lumped;
    EXPECT_NEAR(bending[1], 0.1883, 0.01 * 0.1883) << "lumped " << lumped;
    EXPECT_NEAR(bending[2], 0.0647, 0.01 * 0.0647) << "lumped " << lumped;
  }
}

// Reference: rigid-body kinematics. A structure without supports has six rigid-body modes (at
// f ~ 0) spanning the three translations: their effective masses add up to the whole mass in each
// direction, to round-off.
TEST(ModalParticipation, RigidModesOfAFreeStructureCarryTheWholeMass) {
  const Model m = strip(4, false);
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const ModalResult modes = solve_modal(asmb, {.modes = 6});
  const ModalParticipation p = modal_participation(asmb, modes, false);
  Vec3 sum = Vec3::Zero();
  for (const Vec3& e : p.effective_mass) sum += e;
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(sum[d] / p.total_mass[d], 1.0, 1e-8) << "axis " << d;
}
