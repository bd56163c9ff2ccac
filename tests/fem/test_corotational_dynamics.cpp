// Large rotations in time (fem/nonlinear_transient.hpp with Kinematics::corotational, theory §15
// "Time integration"): Newmark's relations on spatial rotation increments, angular velocities and
// accelerations. References and tolerances are stated above each test:
// - a free plate spinning about a principal axis: the average-acceleration rule's exact discrete
//   solution (a rigid rotation by 2 atan(w dt / 2) per step);
// - large-amplitude free vibration of a cantilever strip: the discrete work balance the solver
//   tracks, and the kinetic plus the true strain energy (average acceleration; HHT at coarse
//   steps, where average acceleration is unstable);
// - a slowly applied end shear: the nonlinear static solution (and Sze, Liu & Lo 2004);
// - tiny amplitudes: the small-kinematics transient;
// - the step's increment and its derivative (Newton's tangent) against finite differences;
// - restart bitwise, and what stays refused.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "fem/corotational.hpp"
#include "fem/element_kernels.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem_test_util.hpp"

namespace seiche::fem {
namespace {

// A free 2 x 1 m steel plate, 50 mm thick, on nx x ny nine-node shells.
Model steel_plate(int nx, int ny) {
  Model m = test::model_with(2.1e11, 0.3, 7850.0);
  PatchSpec p = rectangle_patch(2.0, 1.0);
  p.nx = nx;
  p.ny = ny;
  p.thickness = 0.05;
  add_patch(m.mesh, p);
  compute_directors(m.mesh);
  return m;
}

using test::Strip;
using test::strip;
using test::tip_load;
constexpr double pi = std::numbers::pi;

// Residual tolerance 1e-7: the co-rotational residual of a thin shell has a round-off floor near
// E h eps |X| (theory §15), 1e-9 to 1e-8 of the force scale in these tests.
NewtonOptions quiet(double residual_tolerance = 1e-7) {
  NewtonOptions o;
  o.monitor = false;
  o.residual_tolerance = residual_tolerance;
  return o;
}

// The cantilever strip of test_large_rotation.cpp (L = 10, b = 1, h = 0.1, E = 1.2e6, nu = 0,
// EI = 100), 16 shell9, with rho = 10 (1 kg/m): first bending period T1 = 2 pi / (1.8751^2
// sqrt(EI / (rho A L^4))) = 17.87 s.
constexpr double strip_T1 = 2 * pi / (1.8751 * 1.8751 * 0.1);
Strip dynamic_strip(int nx = 16) {
  const Material m = LinearElastic{.E = 1.2e6, .nu = 0.0, .rho = 10.0};
  return strip(ElementKind::shell9, nx, 10.0, 1.0, 0.1, 1.2e6, &m);
}

// Tip (mid-side node) position and rotation vector of the current state.
Vec3 tip_position(const Strip& s, const DofMap& dofs, const Eigen::VectorXd& u) {
  const int g = dofs.first[static_cast<std::size_t>(s.tip_mid)];
  return s.m.mesh.x[static_cast<std::size_t>(s.tip_mid)] + Vec3(u.segment<3>(g));
}

// Strain energy sum_e 1/2 u_d^T K_e u_d of an elastic model from the deformational displacements
// (CR2): the corotational elements' local response is linear in u_d.
double strain_energy(const Model& m, const StructureResponse& resp, const Eigen::VectorXd& u) {
  double U = 0.0;
  for (int e = 0; e < m.mesh.elements(); ++e) {
    ElementVector ud;
    ElementMatrix K;
    resp.local_displacements(e, u, ud);
    element_stiffness(m, e, K);
    U += 0.5 * ud.dot(K * ud);
  }
  return U;
}

// Sets the velocity of the free strip to the end-shear deflection shape s(xi) = xi^2 (3 - xi)/2
// (tip speed v0 along z) with the rotation rates of its slope, w_y = -v0 s'(x).
void shape_velocity(const Strip& s, const DofMap& dofs, double v0, DynamicState& st) {
  for (int n = 0; n < s.m.mesh.nodes(); ++n) {
    const int g = dofs.first[static_cast<std::size_t>(n)];
    const double xi = s.m.mesh.x[static_cast<std::size_t>(n)].x() / s.L;
    if (dofs.eq[g + 2] >= 0) st.v[g + 2] = v0 * xi * xi * (3 - xi) / 2;
    if (dofs.eq[g + 4] >= 0) st.v[g + 4] = -v0 * 3 * xi * (2 - xi) / (2 * s.L);
  }
}

// --- a free plate spinning about a principal axis ---

// A free steel plate 2 x 1 (h = 0.05, 4 x 2 shell9, E = 210 GPa, nu = 0.3, rho = 7850) spinning
// at w = 2 pi rad/s about its long axis (the axis of least inertia: stable) through its centroid
// c, 3 revolutions in 64 steps each (w dt = 0.098), HHT alpha = -0.05, consistent mass. Started
// with the rigid velocities v = w e x (X - c), a = -w^2 (X - c)_perp on the translations and the
// spin w' = phi / dt on the rotations, phi = 2 atan(w dt / 2) (the average-acceleration rule's
// rotation per step of a point on a circle with speed w r: x_n+1 - x_n = dt/2 (v_n + v_n+1) gives
// tan(phi/2) = w dt / 2). References and tolerances: (a) the plate stays rigid: every nodal
// rotation R_a equals the best-fit rotation Q of the node cloud (CR1) within 1e-6 rad, every node
// lies within 1e-6 m of c + Q (X - c), and the strain energy stays below 1e-5 E_kin (the
// centrifugal stretch rho w^2 r^2 / E = 4e-7, r = 0.5 m, is the physical part: measured 7e-8 m,
// 4e-8 rad, 1.6e-7): a rotation update inconsistent with the translations, or a rotary inertia
// with a gyroscopic error, would make R_a lag Q and bend the plate; (b) the angle stays within
// 3e-2 rad of n phi after 3 revolutions and E_kin within 5e-3 of its start (HHT's phase error and
// its slight dissipation of the spin: measured 1.45e-2 rad and 1.7e-3; the exact w t is 1.5e-2
// rad ahead of n phi). The nodal rotations pass through pi 6 times (u shows log R, wrapped).
// With alpha = 0 the same spin is unstable: the rotating stiffness pumps the stiff, unresolved
// modes (energy doubling every 8 steps here; a plate 1000 times softer still grows in its drilling
// modes): the trapezoidal rule conserves energy for linear systems only (theory §15).
TEST(CorotationalDynamics, FreePlateSpinsRigidly) {
  const Model m = steel_plate(4, 2);
  const DofMap dofs = number_dofs(m);
  const Assembler a(m, dofs);
  StructureResponse resp(a, Kinematics::corotational);
  const int per_rev = 64, steps = 3 * per_rev;
  const double w = 2 * pi, dt = 1.0 / per_rev, phi = 2 * std::atan(w * dt / 2);
  NonlinearNewmark nl(resp, {.dt = dt, .alpha = -0.05}, quiet(1e-6),
                      LinearSolver::Type::umfpack);  // floor 1e-8
  DynamicState s = nl.initial_state();
  const Vec3 e(1, 0, 0), c(1.0, 0.5, 0.0);
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    const int g = dofs.first[static_cast<std::size_t>(n)];
    const Vec3 r = m.mesh.x[static_cast<std::size_t>(n)] - c, perp = r - r.dot(e) * e;
    s.v.segment<3>(g) = w * e.cross(r);
    s.a.segment<3>(g) = -w * w * perp;
    s.v.segment<3>(g + 3) = phi / dt * e;
  }
  const double E0 = nl.kinetic_energy(s);
  double ex = 0.0, eR = 0.0, eE = 0.0, eU = 0.0, angle = 0.0;
  int iterations = 0;
  for (int k = 1; k <= steps; ++k) {
    iterations += nl.step(s).iterations;
    Mat3 A = Mat3::Zero();  // (CR1) best-fit rotation of the node cloud about c
    for (int n = 0; n < m.mesh.nodes(); ++n) {
      const int g = dofs.first[static_cast<std::size_t>(n)];
      const Vec3& X = m.mesh.x[static_cast<std::size_t>(n)];
      A += (X + s.u.segment<3>(g) - c) * (X - c).transpose();
    }
    const Mat3 Q = best_fit_rotation(A);
    for (int n = 0; n < m.mesh.nodes(); ++n) {
      const int g = dofs.first[static_cast<std::size_t>(n)];
      const Vec3& X = m.mesh.x[static_cast<std::size_t>(n)];
      ex = std::max(ex, (X + s.u.segment<3>(g) - c - Q * (X - c)).norm());
      eR = std::max(eR, rotation_log(resp.rotation(n) * Q.transpose()).norm());
    }
    angle = rotation_log(Q * rotation_exp(-k * phi * e)).norm();  // against n phi
    eE = std::max(eE, std::abs(nl.kinetic_energy(s) / E0 - 1));
    eU = std::max(eU, strain_energy(m, resp, s.u) / E0);
  }
  std::printf(
      "spinning plate, %d steps (3 revolutions): nodes off the rigid rotation %.2e m, nodal "
      "rotations off it %.2e rad, strain energy %.2e E_kin, E_kin drift %.2e, angle against n phi "
      "%.2e rad (exact w t ahead of n phi by %.3e rad), %.2f Newton iterations per step\n",
      steps, ex, eR, eU, eE, angle, w * steps * dt - steps * phi,
      static_cast<double>(iterations) / steps);
  EXPECT_LT(eR, 1e-6);
  EXPECT_LT(ex, 1e-6);
  EXPECT_LT(eU, 1e-5);
  EXPECT_LT(angle, 3e-2);
  EXPECT_LT(eE, 5e-3);
}

// --- large-amplitude free vibration: energy ---

// The strip swinging freely from its straight position with the end-shear shape as velocity (tip
// speed v0), undamped, consistent mass, for `periods` linear periods T1 in `per_period` steps each.
struct FreeVibration {
  double E0 = 0.0;        // E_kin(0) [J]
  double rotation = 0.0;  // largest tip rotation [rad]
  double balance = 0.0;   // max |E_kin + W_int - W_ext - E0| / E0: the discrete balance tracked
  double drift = 0.0;     // max |E_kin + U - E0| / E0, U the true strain energy
  double growth = 0.0;    // max (E_kin + U - E0) / E0
};
FreeVibration free_vibration(int nx, double v0, int per_period, double periods, double alpha) {
  Strip s = dynamic_strip(nx);
  const DofMap dofs = number_dofs(s.m);
  const Assembler a(s.m, dofs);
  StructureResponse resp(a, Kinematics::corotational);
  NonlinearNewmark nl(resp, {.dt = strip_T1 / per_period, .alpha = alpha}, quiet(),
                      LinearSolver::Type::umfpack);
  DynamicState st = nl.initial_state();
  shape_velocity(s, dofs, v0, st);
  FreeVibration r;
  r.E0 = nl.kinetic_energy(st);
  for (int k = 0; k < std::lround(periods * per_period); ++k) {
    nl.step(st);
    const double Ek = nl.kinetic_energy(st), E = Ek + strain_energy(s.m, resp, st.u);
    r.balance =
        std::max(r.balance, std::abs(Ek + nl.internal_work() - nl.external_work() - r.E0) / r.E0);
    r.drift = std::max(r.drift, std::abs(E / r.E0 - 1));
    r.growth = std::max(r.growth, E / r.E0 - 1);
    r.rotation = std::max(r.rotation, rotation_log(resp.rotation(s.tip_mid)).norm());
  }
  std::printf(
      "free vibration (%d elements, v0 = %.1f m/s, %d steps per T1, alpha %.2f): E0 = %.3f J, "
      "max tip rotation %.3f rad, balance %.2e, E_kin + U drift %.2e\n",
      nx, v0, per_period, alpha, r.E0, r.rotation, r.balance, r.drift);
  return r;
}

// The strip (8 shell9) swinging with v0 = 3.5 m/s (E_kin 14.4 J; the linear amplitude v0 / w1 =
// 10 m would equal the length), average acceleration (alpha = 0, beta = 1/4, gamma = 1/2),
// 1.5 periods in 160 and in 320 steps per T1. The tip rotation exceeds 1 rad (asserted; 1.37).
// What the solver reports (structure_energy.csv): E_kin = 1/2 v^T M v (with the angular
// velocities) and the works W_int = sum 1/2 (f_int,n + f_int,n+1) . d, W_ext likewise, d the
// step's increments (spatial on the rotations). References:
// (a) the discrete balance of the rule, W_ext - W_int - E_kin = sum r . d = 0 up to the Newton
//     residuals (theory §14.4): E_kin + W_int - W_ext = E_kin(0) within 1e-10 (measured 2e-14);
// (b) the mechanical energy E_kin + U with the true strain energy U = sum 1/2 u_d^T K_e u_d (CR2):
//     the trapezoidal rule conserves it only to O(dt^2) in a nonlinear problem (W_int is the
//     trapezoidal rule's integral of f_int over the step), so within 4e-3 at 160 steps per T1
//     (measured 1.6e-3) and at least 3 times closer at 320 (measured 4.3e-4: order 1.9).
// At 80 steps per T1 the same swing drifts by 16%, and with v0 = 5 m/s (tip rotation 2 rad) it
// blows up within one period: the average-acceleration rule is not stable in the large-rotation
// regime once the rotation per step is large (its energy conservation holds for linear systems;
// Simo & Tarnow 1992); see HhtKeepsCoarseLargeRotationStepsStable.
TEST(CorotationalDynamics, LargeFreeVibrationConservesEnergy) {
  const FreeVibration coarse = free_vibration(8, 3.5, 160, 1.5, 0.0);
  const FreeVibration fine = free_vibration(8, 3.5, 320, 1.5, 0.0);
  ASSERT_GT(coarse.rotation, 1.0);
  EXPECT_LT(coarse.balance, 1e-10);
  EXPECT_LT(fine.balance, 1e-10);
  EXPECT_LT(coarse.drift, 4e-3);
  EXPECT_LT(fine.drift, coarse.drift / 3);
}

// The swing with v0 = 5 m/s (16 shell9, E_kin 29.5 J, tip rotation 2 rad) at 80 steps per T1,
// where the average-acceleration rule blows up within a period: with HHT alpha = -0.05 (spectral
// radius 0.90 at the unresolved frequencies) it stays stable over 1.5 periods. Reference: the
// mechanical energy E_kin + U must not grow (at most 2e-3 above E0, measured: never above) and
// may fall by at most 3% (measured 1.4%, nearly all in the first step, where the tip moves 11% of
// L along a straight line).
TEST(CorotationalDynamics, HhtKeepsCoarseLargeRotationStepsStable) {
  const FreeVibration r = free_vibration(16, 5.0, 80, 1.5, -0.05);
  ASSERT_GT(r.rotation, 1.5);
  EXPECT_LT(r.growth, 2e-3);
  EXPECT_LT(r.drift, 3e-2);
}

// --- a slowly applied end shear: the static solution ---

// The end-shear cantilever of Sze, Liu & Lo (2004) (P_max = 4, P L^2 / EI = 4; tip rotation about
// 1.3 rad), with mass: the load ramped linearly over 5 T1 and held for 3 T1 more, 40 steps per T1,
// mass-proportional damping a_M = 2 zeta w1 with zeta = 0.3 (it leaves the static solution
// unchanged), HRZ lumped mass, HHT alpha = -0.05. Reference: the nonlinear static solution of the
// same mesh (NonlinearStatic, 20 increments; itself within 0.2% of Sze's S4R table,
// test_large_rotation.cpp). What the dynamics leave at the end: the ramp excites an oscillation of
// at most ~T1 / (pi t_r) = 6% of the static deflection, decayed by exp(-zeta w1 3 T1) = 4e-3
// after the ramp (the damping ratio of the large-deflection state differs, w rises with the
// stiffening), i.e. about 2e-4: tolerance 1e-3 of the tip deflection on both tip coordinates.
TEST(CorotationalDynamics, SlowlyAppliedEndShearReachesTheStaticSolution) {
  Strip ref = dynamic_strip();
  tip_load(ref, Vec3(0, 0, 4.0), Vec3::Zero());
  const DofMap dofs = number_dofs(ref.m);
  Vec3 static_tip;
  {
    const Assembler a(ref.m, dofs);
    StructureResponse resp(a, Kinematics::corotational);
    NonlinearStaticOptions o;
    o.steps = 20;
    o.newton = quiet();
    NonlinearStatic ns(resp, o);
    StaticState st = ns.initial_state();
    ns.run(
        st, [](const StaticState&, const StaticIncrement&) {}, [] { return false; });
    static_tip = tip_position(ref, dofs, st.u);
  }
  Strip s = dynamic_strip();
  tip_load(s, Vec3(0, 0, 4.0), Vec3::Zero());
  const double ramp = 5 * strip_T1, w1 = 2 * pi / strip_T1;
  for (NodalLoad& l : s.m.nodal_loads) l.history = {{0.0, ramp, 1e9}, {0.0, 1.0, 1.0}};
  const Assembler a(s.m, dofs);
  StructureResponse resp(a, Kinematics::corotational);
  const NewmarkOptions nm{
      .dt = strip_T1 / 40, .alpha = -0.05, .lumped_mass = true, .rayleigh_mass = 2 * 0.3 * w1};
  NonlinearNewmark nl(resp, nm, quiet(), LinearSolver::Type::umfpack);
  DynamicState st = nl.initial_state();
  int iterations = 0;
  for (int k = 0; k < 8 * 40; ++k) iterations += nl.step(st).iterations;
  const Vec3 tip = tip_position(s, dofs, st.u), L(s.L, s.b / 2, 0);
  const double rotation = rotation_log(resp.rotation(s.tip_mid)).norm();
  std::printf(
      "slow end shear: tip -u %.5f, w %.5f (static %.5f, %.5f; Sze 3.286, 6.698), tip rotation "
      "%.3f rad, %.2f Newton iterations per step\n",
      L.x() - tip.x(), tip.z(), L.x() - static_tip.x(), static_tip.z(), rotation,
      iterations / 320.0);
  const double scale = static_tip.z();
  EXPECT_NEAR(tip.x(), static_tip.x(), 1e-3 * scale);
  EXPECT_NEAR(tip.z(), static_tip.z(), 1e-3 * scale);
  EXPECT_GT(rotation, 1.0);
}

// --- tiny amplitudes: the small-kinematics transient ---

// The strip (8 shell9) under a sudden end shear P = 1e-2 and 1e-3 P_max (linear static tip
// rotation theta = P L^2 / (2 EI) = 2e-3, 2e-4; the dynamic peak is twice that), undamped, over
// one period in 40 steps: consistent mass with alpha = 0, and lumped mass with HHT alpha = -0.1
// and mass-proportional damping. Reference: the same NonlinearNewmark with Kinematics::small.
// The co-rotational response differs at first order in the rotation (the axial shortening
// w^2 / L, as in statics: test_large_rotation.cpp SmallLoadStepMatchesTheLinearSolution), so the
// tolerance on max_t |u_cr - u_small| / max_t |u_small| at the tip is 2 theta_peak, and the
// difference must shrink with the load (asked: by 5 for a factor 10). Residual tolerance 1e-6:
// the thin strip's round-off floor (E h eps |X| against loads of 4e-3) lies near 1e-7 here.
TEST(CorotationalDynamics, TinyAmplitudesMatchSmallKinematics) {
  for (const bool lumped : {false, true}) {
    std::vector<double> errors;
    for (const double scale : {1e-2, 1e-3}) {
      Strip s = dynamic_strip(8);
      tip_load(s, Vec3(0, 0, 4.0 * scale), Vec3::Zero());
      const DofMap dofs = number_dofs(s.m);
      const Assembler a(s.m, dofs);
      const NewmarkOptions nm{.dt = strip_T1 / 40,
                              .alpha = lumped ? -0.1 : 0.0,
                              .lumped_mass = lumped,
                              .rayleigh_mass = lumped ? 0.02 : 0.0};
      StructureResponse small(a), large(a, Kinematics::corotational);
      NonlinearNewmark ns(small, nm, quiet(1e-6), LinearSolver::Type::umfpack),
          nc(large, nm, quiet(1e-6), LinearSolver::Type::umfpack);
      DynamicState ss = ns.initial_state(), sc = nc.initial_state();
      double diff = 0.0, peak = 0.0;
      const Vec3 X = s.m.mesh.x[static_cast<std::size_t>(s.tip_mid)];
      for (int k = 0; k < 40; ++k) {
        ns.step(ss);
        nc.step(sc);
        const Vec3 us = tip_position(s, dofs, ss.u) - X, uc = tip_position(s, dofs, sc.u) - X;
        diff = std::max(diff, (uc - us).norm());
        peak = std::max(peak, us.norm());
      }
      const double theta = 2 * 4.0 * scale * s.L * s.L / (2 * s.EI), e = diff / peak;
      std::printf("%s, P = %.0e P_max: tip |u_cr - u_small| / |u_small| = %.2e (theta %.1e)\n",
                  lumped ? "lumped, HHT" : "consistent", scale, e, theta);
      EXPECT_LT(e, 2 * theta);
      errors.push_back(e);
    }
    EXPECT_LT(errors[1], errors[0] / 5) << (lumped ? "lumped" : "consistent");
  }
}

// A structure at rest under a load far below its stiffness scale (a coupled run's first contact:
// micronewtons on the dam break's thin plate): the co-rotational residual has a round-off floor
// near eps |X| max K_ii (4e-10 here, from the coordinates |X| <= 10 m), and a residual tolerance
// of 1e-6 of the load (P = 4e-6 at the tip, 1e-6 P_max: 4e-12) lies below it, so that Newton
// stalled and bisected to failure. NonlinearNewmark takes a residual below 16 eps |X| max K_ii
// as converged: every step converges without bisection, within 1% of the small-kinematics
// response at the tip over the period (measured 1.5e-6).
TEST(CorotationalDynamics, LoadBelowTheRoundOffScaleConverges) {
  Strip s = dynamic_strip(8);
  tip_load(s, Vec3(0, 0, 4e-6), Vec3::Zero());
  const DofMap dofs = number_dofs(s.m);
  const Assembler a(s.m, dofs);
  const NewmarkOptions nm{.dt = strip_T1 / 40, .alpha = -0.05};
  StructureResponse small(a), large(a, Kinematics::corotational);
  NonlinearNewmark ns(small, nm, quiet(1e-6), LinearSolver::Type::umfpack),
      nc(large, nm, quiet(1e-6), LinearSolver::Type::umfpack);
  DynamicState ss = ns.initial_state(), sc = nc.initial_state();
  double diff = 0.0, peak = 0.0;
  int bisections = 0;
  const Vec3 X = s.m.mesh.x[static_cast<std::size_t>(s.tip_mid)];
  for (int k = 0; k < 40; ++k) {
    ns.step(ss);
    bisections += nc.step(sc).substeps - 1;
    const Vec3 us = tip_position(s, dofs, ss.u) - X, uc = tip_position(s, dofs, sc.u) - X;
    diff = std::max(diff, (uc - us).norm());
    peak = std::max(peak, us.norm());
  }
  std::printf("P = 1e-6 P_max: tip |u_cr - u_small| / |u_small| = %.2e, %d bisections\n",
              diff / peak, bisections);
  EXPECT_EQ(bisections, 0);
  EXPECT_LT(diff / peak, 1e-2);
}

// --- the increment and its derivative ---

// StructureResponse::increment (CR11) and apply_increment_jacobian (CR12) on a plate (2 x 2
// shell9) whose nodes were turned by up to 1.2 rad in the committed state and by up to 0.8 rad
// more in the step: the step's rotation increments are log(R R_c^T) (checked against the
// rotations applied, to round-off), and A T(d) delta, for A = K_0 (any matrix of the assembler's
// pattern), equals A (d(u (+) h delta) - d(u (+) -h delta)) / 2h, (+) add_correction, h = 1e-6
// (truncation O(h^2); tolerance 1e-8 of |A| |delta| against the round-off of the differences,
// eps / h = 2e-10; measured 8e-12). With T = I instead the difference is O(|dtheta|) = 0.1-1.
TEST(CorotationalDynamics, IncrementAndItsJacobian) {
  const Model m = steel_plate(2, 2);
  const DofMap dofs = number_dofs(m);
  const Assembler a(m, dofs);
  StructureResponse resp(a, Kinematics::corotational);
  const auto field = [&](double scale, int seed) {
    Eigen::VectorXd v(dofs.total);
    for (int i = 0; i < dofs.total; ++i) v[i] = scale * std::sin(1.7 * i + 0.3 * seed);
    return v;
  };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.total);
  resp.add_correction(u, field(0.7, 1));
  resp.commit();
  const Eigen::VectorXd u0 = u, du = field(0.45, 2);
  resp.add_correction(u, du);
  const Eigen::VectorXd d = resp.increment(u, u0);
  double e_inc = 0.0;
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    const int g = dofs.first[static_cast<std::size_t>(n)];
    e_inc = std::max(e_inc, (d.segment<3>(g + 3) - du.segment<3>(g + 3)).norm());
    e_inc = std::max(e_inc, (d.segment<3>(g) - du.segment<3>(g)).norm());
  }
  const SparseMatrix K0 = a.stiffness();
  SparseMatrix AT = K0;
  resp.apply_increment_jacobian(AT, d);
  const Eigen::VectorXd delta = field(1.0, 3);
  const double h = 1e-6;
  const auto increment_after = [&](double s) {
    StructureResponse r = resp;
    Eigen::VectorXd v = u;
    r.add_correction(v, s * delta);
    return Eigen::VectorXd(r.increment(v, u0));
  };
  const Eigen::VectorXd fd = K0 * ((increment_after(h) - increment_after(-h)) / (2 * h));
  const double e_T = (AT * delta - fd).norm() / (K0.norm() * delta.norm());
  std::printf("increment: %.2e off the applied increments; A T delta vs differences %.2e\n", e_inc,
              e_T);
  EXPECT_LT(e_inc, 1e-12);
  EXPECT_LT(e_T, 1e-8);
}

// --- restart, refusals ---

// Restart with large rotations: N steps of the free vibration (HHT alpha = -0.05, light mass
// damping, so that f_int of the last step and the damping enter), the solver's state and the
// response's snapshot (material history and nodal rotations) into a fresh response and solver,
// N more steps. Reference: the uninterrupted 2N steps, bitwise (as for small kinematics,
// test_nonlinear_transient.cpp; the angular velocities live in the DynamicState).
TEST(CorotationalDynamics, ContinuesBitwiseFromItsState) {
  Strip s = dynamic_strip(8);
  const DofMap dofs = number_dofs(s.m);
  const Assembler a(s.m, dofs);
  const NewmarkOptions nm{.dt = strip_T1 / 80, .alpha = -0.05, .rayleigh_mass = 0.01};
  const int n = 12;
  const auto start = [&](NonlinearNewmark& nl) {
    DynamicState st = nl.initial_state();
    shape_velocity(s, dofs, 3.5, st);
    return st;
  };
  StructureResponse whole_resp(a, Kinematics::corotational);
  NonlinearNewmark whole(whole_resp, nm, quiet(), LinearSolver::Type::umfpack);
  DynamicState w = start(whole);
  for (int k = 0; k < 2 * n; ++k) whole.step(w);
  DynamicState st;
  NonlinearNewmarkState own;
  StructureResponse::Snapshot committed;
  {
    StructureResponse resp(a, Kinematics::corotational);
    NonlinearNewmark first(resp, nm, quiet(), LinearSolver::Type::umfpack);
    st = start(first);
    for (int k = 0; k < n; ++k) first.step(st);
    own = first.state();
    committed = resp.snapshot();
  }
  StructureResponse resp(a, Kinematics::corotational);
  NonlinearNewmark second(resp, nm, quiet(), LinearSolver::Type::umfpack);
  resp.restore(committed);
  second.set_state(own);
  for (int k = 0; k < n; ++k) second.step(st);
  EXPECT_GT(rotation_log(resp.rotation(s.tip_mid)).norm(), 0.3) << "rotations too small to test";
  EXPECT_TRUE(st.u == w.u && st.v == w.v && st.a == w.a) << "the state differs";
  EXPECT_EQ(second.internal_work(), whole.internal_work());
  EXPECT_TRUE(resp.snapshot().rotations == whole_resp.snapshot().rotations);
}

// Stiffness-proportional damping stays refused with large rotations: b_K K_0 v, with the initial
// stiffness, does not vanish on a rigid rotation of a rotated element (K_0 (w x x) != 0 for
// x != X), so it would damp rigid motion. The message names what is possible.
TEST(CorotationalDynamics, StiffnessProportionalDampingIsRefused) {
  Strip s = dynamic_strip(4);
  const DofMap dofs = number_dofs(s.m);
  const Assembler a(s.m, dofs);
  StructureResponse resp(a, Kinematics::corotational);
  try {
    NonlinearNewmark nl(resp, {.dt = 0.1, .rayleigh_stiffness = 1e-3}, quiet(),
                        LinearSolver::Type::umfpack);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mass-proportional damping only"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace seiche::fem
