// Modal and transient verification: Leissa's plate frequencies, energy conservation of the
// average-acceleration Newmark method, Rayleigh damping ratio, step-load response.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "fem/modal.hpp"
#include "fem/transient.hpp"
#include "fem_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {

constexpr double E = 2.1e11, nu = 0.3, rho = 7850, a = 1.0, t = 0.01;

// Square steel plate a = 1, a/t = 100, 8x8 9-node shells, clamped on the given edges.
Model plate(const std::vector<std::string>& clamped, int n = 8) {
  Model m = model_with(E, nu, rho);
  PatchSpec p = rectangle_patch(a, a);
  p.nx = p.ny = n;
  p.thickness = t;
  add_patch(m.mesh, p);
  for (const auto& e : clamped) support(m, e, "fixed");
  compute_directors(m.mesh);
  return m;
}

// Leissa's frequency parameter lambda = omega a^2 sqrt(rho h / D).
double lambda_of(double f_hz) {
  const double D = E * t * t * t / (12 * (1 - nu * nu));
  return 2 * M_PI * f_hz * a * a * std::sqrt(rho * t / D);
}

}  // namespace

// Cantilever square plate (C-F-F-F), Leissa, Vibration of Plates (NASA SP-160, 1969), table
// 4.53 (nu = 0.3): 3.4917, 8.5246, 21.429. Within 1% (Mindlin/rotary-inertia effects at
// a/t = 100 are below 0.3% for these modes).
TEST(Modal, CantileverPlateMatchesLeissa) {
  Model m = plate({"xmin"});
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const ModalResult r = solve_modal(asmb, {.modes = 4});
  const double ref[3] = {3.4917, 8.5246, 21.429};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lambda_of(r.frequency[i]) / ref[i], 1.0, 0.01) << i;
  // Lumped (HRZ) mass: the fundamental within 1% too.
  const ModalResult rl = solve_modal(asmb, {.modes = 2, .lumped_mass = true});
  EXPECT_NEAR(lambda_of(rl.frequency[0]) / ref[0], 1.0, 0.01);
}

// Square plate clamped on three edges, free on the fourth (C-C-C-F), Leissa 1969 table 4.33
// (nu = 0.3): 24.020, 40.039, 63.493. Within 1%.
TEST(Modal, ThreeEdgesClampedPlateMatchesLeissa) {
  Model m = plate({"xmin", "ymin", "ymax"});
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const ModalResult r = solve_modal(asmb, {.modes = 4});
  const double ref[3] = {24.020, 40.039, 63.493};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lambda_of(r.frequency[i]) / ref[i], 1.0, 0.01) << i;
}

// Undamped free vibration with average acceleration (alpha = 0) conserves E = T + U exactly in
// exact arithmetic (Hughes, The Finite Element Method, §9.3); 1e-8 relative over 1000 steps.
TEST(Newmark, AverageAccelerationConservesEnergy) {
  Model m = plate({"xmin"}, 4);
  point_load(m, nearest_node(m.mesh, Vec3(1, 1, 0)), Vec3(0, 0, 100.0));
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const StaticResult st = solve_static(asmb);
  m.nodal_loads.clear();
  const Assembler free_asmb(m, dofs);
  const double f1 = solve_modal(free_asmb, {.modes = 1}).frequency[0];
  const Newmark nm(free_asmb, {.dt = 1.0 / f1 / 20});
  DynamicState s = nm.initial_state();
  s.u = st.u;
  nm.equilibrate(s);
  const double e0 = nm.kinetic_energy(s) + nm.strain_energy(s);
  for (int k = 0; k < 1000; ++k) nm.step(s);
  const double e1 = nm.kinetic_energy(s) + nm.strain_energy(s);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-8);
  EXPECT_GT(nm.kinetic_energy(s), 1e-6 * e0);  // it does move
}

// HHT alpha = -0.1 dissipates (Hilber et al. 1977): energy strictly decreases over 200 steps.
TEST(Newmark, HhtAlphaDissipates) {
  Model m = plate({"xmin"}, 4);
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const ModalResult modes = solve_modal(asmb, {.modes = 1});
  const Newmark nm(asmb, {.dt = 1.0 / modes.frequency[0] / 4, .alpha = -0.1});
  DynamicState s = nm.initial_state();
  s.u = modes.modes.col(0);
  nm.equilibrate(s);
  const double e0 = nm.kinetic_energy(s) + nm.strain_energy(s);
  for (int k = 0; k < 200; ++k) nm.step(s);
  EXPECT_LT(nm.kinetic_energy(s) + nm.strain_energy(s), 0.9 * e0);
}

namespace {
// Positive peaks of a sampled signal (parabolic refinement of the time).
std::vector<std::pair<double, double>> peaks(const std::vector<double>& t,
                                             const std::vector<double>& x) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    if (x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0) {
      const double d = 0.5 * (x[i - 1] - x[i + 1]) / (x[i - 1] - 2 * x[i] + x[i + 1]);
      out.emplace_back(t[i] + d * (t[1] - t[0]), x[i]);
    }
  }
  return out;
}
}  // namespace

// Mass-proportional Rayleigh damping a_M = 2 zeta omega_1 gives mode 1 the ratio zeta = 0.05
// (Chopra, Dynamics of Structures, eq. 11.4.1); the logarithmic decrement of the free decay of
// mode 1 matches it within 2% (dt = T1/200: period error of the trapezoidal rule 0.01%).
TEST(Newmark, RayleighDampedDecayMatchesDampingRatio) {
  Model m = plate({"xmin"}, 4);
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const ModalResult modes = solve_modal(asmb, {.modes = 1});
  const double w1 = 2 * M_PI * modes.frequency[0], zeta = 0.05;
  const Newmark nm(asmb, {.dt = 2 * M_PI / w1 / 200, .rayleigh_mass = 2 * zeta * w1});
  DynamicState s = nm.initial_state();
  s.u = modes.modes.col(0);
  nm.equilibrate(s);
  Eigen::Index probe = 0;
  s.u.cwiseAbs().maxCoeff(&probe);
  const double sign = s.u[probe] > 0 ? 1.0 : -1.0;
  std::vector<double> ts, xs;
  for (int k = 0; k < 200 * 4; ++k) {
    ts.push_back(s.t);
    xs.push_back(sign * s.u[probe]);
    nm.step(s);
  }
  const auto p = peaks(ts, xs);
  ASSERT_GE(p.size(), 3u);
  const double delta = std::log(p[0].second / p[2].second) / 2;
  const double measured = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  EXPECT_NEAR(measured / zeta, 1.0, 0.02);
}

// A suddenly applied uniform pressure on a clamped plate: the centre oscillates about its
// static deflection with the first natural period (single-degree-of-freedom step response,
// Chopra §4.3). Checks: mean over two periods = w_static within 2% (higher modes carry ~2% of
// the response), spacing of the first two peaks = T1 within 2% (measured 1.4%: higher modes
// shift the peaks), first peak = 2 w_static within 5%.
TEST(Newmark, StepPressureOscillatesAboutStaticDeflection) {
  Model m = plate({"xmin", "xmax", "ymin", "ymax"}, 8);
  pressure(m, 1000.0);
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const int centre = nearest_node(m.mesh, Vec3(0.5, 0.5, 0));
  const double w_static = solve_static(asmb).u[dofs.first[centre] + 2];
  const double T1 = 1.0 / solve_modal(asmb, {.modes = 1}).frequency[0];
  const Newmark nm(asmb, {.dt = T1 / 200});
  DynamicState s = nm.initial_state();
  std::vector<double> ts, ws;
  double mean = 0;
  for (int k = 0; k < 400; ++k) {
    nm.step(s);
    ts.push_back(s.t);
    ws.push_back(s.u[dofs.first[centre] + 2] / w_static);
    mean += ws.back() / 400;
  }
  EXPECT_NEAR(mean, 1.0, 0.02);
  const auto p = peaks(ts, ws);
  ASSERT_FALSE(p.empty());
  ASSERT_GE(p.size(), 2u);
  EXPECT_NEAR((p[1].first - p[0].first) / T1, 1.0, 0.02);
  EXPECT_NEAR(p[0].second / 2.0, 1.0, 0.05);  // dynamic amplification 2 of a step load
}

// Reference: statics. A pressure ramped on over 20 periods and held, with heavy damping (30% of
// critical at f1 by the mass term), leaves a quasi-static state whose support reactions carry
// the whole load: sum R_z = p A (the square plate, clamped on all edges). Tolerance 0.5%: the
// residual dynamic response after 10 periods of hold at 30% damping is below 1e-6 of it; what is
// left is the round-off of 400 steps. Consistent and lumped mass.
TEST(Newmark, QuasiStaticReactionsCarryTheLoad) {
  for (const bool lumped : {false, true}) {
    Model m = plate({"xmin", "xmax", "ymin", "ymax"}, 4);
    pressure(m, 1000.0);
    const DofMap dofs = number_dofs(m);
    const Assembler asmb(m, dofs);
    const double T1 = 1.0 / solve_modal(asmb, {.modes = 1}).frequency[0];
    m.pressure_loads[0].history = {{0.0, 20 * T1, 100 * T1}, {0.0, 1.0, 1.0}};
    const double w1 = 2 * M_PI / T1;
    const Newmark nm(asmb, {.dt = T1 / 20, .lumped_mass = lumped, .rayleigh_mass = 2 * 0.3 * w1});
    DynamicState s = nm.initial_state();
    for (int k = 0; k < 600; ++k) nm.step(s);
    const Eigen::VectorXd r = nm.reactions(s);
    double rz = 0.0, free_rows = 0.0;
    for (int n = 0; n < m.mesh.nodes(); ++n) {
      rz += r[dofs.first[n] + 2];
      for (int d = 0; d < 6; ++d) {
        if (dofs.eq[dofs.first[n] + d] >= 0) free_rows += std::abs(r[dofs.first[n] + d]);
      }
    }
    EXPECT_NEAR(std::abs(rz), 1000.0 * a * a, 0.005 * 1000.0 * a * a) << "lumped " << lumped;
    EXPECT_EQ(free_rows, 0.0);
  }
}

namespace {

// Axial rod (hex20, nu = 0: exactly one-dimensional) [0, L] x [0, 1]^2 of `n` elements, end
// x = 0 moved as u_g = U sin(Omega t) (history sampled beyond [0, 2T] so that the central
// differences of v_p, a_p hold at the ends), lateral translations fixed.
constexpr double Eb = 1.0e7, rhob = 1.0e3, L = 10.0, U = 1e-3, c_rod = 100.0;  // c = sqrt(E/rho)
constexpr double Omega = c_rod / L, T_rod = 2 * M_PI / Omega;                  // k L = 1

Model driven_rod(int n) {
  Model m = model_with(Eb, 0.0, rhob);
  add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(L, 1, 1), {n, 1, 1}, ElementKind::hex20, 0);
  support_dofs(m, node_set(m.mesh, "all"), {false, true, true, false, false, false});
  Support base;
  base.nodes = node_set(m.mesh, "xmin");
  base.dofs = {true, false, false, false, false, false};
  base.value[0] = U;
  for (int i = -100; i <= 4100; ++i) {
    base.history.t.push_back(i * 2 * T_rod / 4000);
    base.history.f.push_back(std::sin(Omega * base.history.t.back()));
  }
  m.supports.push_back(base);
  return m;
}

// Runs two periods from the steady state u = Im(u_hat e^{i Omega t}) (u_hat(x) on the free
// axial DOFs) and returns the largest error of u_x against it at node `probe`, relative to
// |u_hat(probe)|.
template <class Shape>
double steady_state_error(const Model& m, const NewmarkOptions& opt, Shape u_hat, int probe) {
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const Newmark nm(asmb, opt);
  DynamicState s = nm.initial_state();
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    const int d = dofs.first[n];
    if (dofs.eq[d] < 0) continue;
    s.u[d] = u_hat(n).imag();
    s.v[d] = Omega * u_hat(n).real();
  }
  nm.equilibrate(s);
  double err = 0;
  for (int k = 0; k < 800; ++k) {
    nm.step(s);
    const std::complex<double> e = std::exp(std::complex<double>(0, Omega * s.t));
    err = std::max(err, std::abs(s.u[dofs.first[probe]] - (u_hat(probe) * e).imag()));
  }
  return err / std::abs(u_hat(probe));
}

}  // namespace

// Prescribed support motion drives the free DOFs through -M_fp a_p - C_fp v_p - K_fp u_p.
// Reference: steady state of the forced rod (Graff, Wave Motion in Elastic Solids, §1.3),
// u(x, t) = Im[U cos(k (L - x)) / cos(k L) e^{i Omega t}], with Kelvin-Voigt (stiffness-
// proportional) damping E* = E (1 + i Omega b_K), k = Omega sqrt(rho / E*); k L = 1 undamped
// (tip 1.85 U). Starting on the steady state, the motion stays on it. Tolerance 2e-3 of the tip
// amplitude: the time errors of the trapezoidal rule and of the central-difference v_p, a_p
// are (Omega dt)^2 / 12 = 2e-5 at dt = T/400, the history sampling 1e-5, the dispersion of
// 10 quadratic elements (k h = 0.1) below 1e-5 (measured 6.8e-5 undamped, 4.4e-5 damped).
// Without the damping coupling C_fp v_p the damped case is 25% off. Lumped (HRZ) mass: 5e-3
// (measured 3.4e-3, independent of h and dt: the lumping moves mass between corner and mid-edge
// nodes of a section, so the 1-element cross-section warps).
TEST(Newmark, PrescribedSupportMotionMatchesRodSteadyState) {
  const Model m = driven_rod(10);
  const int tip = nearest_node(m.mesh, Vec3(L, 0.5, 0.5));
  for (double loss : {0.0, 0.2}) {  // Omega b_K
    const std::complex<double> k = Omega / c_rod / std::sqrt(std::complex<double>(1.0, loss));
    auto u_hat = [&](int n) { return U * std::cos(k * (L - m.mesh.x[n].x())) / std::cos(k * L); };
    const double e =
        steady_state_error(m, {.dt = T_rod / 400, .rayleigh_stiffness = loss / Omega}, u_hat, tip);
    EXPECT_LT(e, 2e-3) << "Omega b_K = " << loss;
    if (loss == 0.0) {
      const double el = steady_state_error(m, {.dt = T_rod / 400, .lumped_mass = true}, u_hat, tip);
      EXPECT_LT(el, 5e-3) << "lumped";
    }
  }
}

// Inertial coupling M_fp a_p, small against K_fp u_p (O((k h)^2)), so checked against the exact
// steady state of the same discrete system on a coarse rod (2 elements, k h = 0.5): a dense
// solve (K_ff - Omega^2 M_ff) u_f = -(K_fp - Omega^2 M_fp) u_p (Bathe 1996 §9.2.4, the
// equations being integrated). Tolerance 2.5e-4: the trapezoidal phase error over two periods,
// 4 pi (Omega dt)^2 / 12 = 2.6e-4 at most (measured 6.8e-5); without M_fp a_p it is 8.5e-4.
TEST(Newmark, PrescribedMotionInertiaCouplingMatchesDiscreteSteadyState) {
  const Model m = driven_rod(2);
  const DofMap dofs = number_dofs(m);
  const Assembler asmb(m, dofs);
  const Eigen::MatrixXd K = asmb.stiffness(), M = asmb.consistent_mass();
  const Eigen::VectorXd up =
      asmb.prescribed(T_rod / 4) / std::sin(Omega * T_rod / 4);  // U on x = 0
  const Eigen::MatrixXd D = K - Omega * Omega * M;
  std::vector<int> fr;
  for (int g = 0; g < dofs.total; ++g) {
    if (dofs.eq[g] >= 0) fr.push_back(g);
  }
  Eigen::MatrixXd Dff(fr.size(), fr.size());
  Eigen::VectorXd rhs(fr.size());
  const Eigen::VectorXd Dup = D * up;
  for (std::size_t i = 0; i < fr.size(); ++i) {
    rhs[i] = -Dup[fr[i]];
    for (std::size_t j = 0; j < fr.size(); ++j) Dff(i, j) = D(fr[i], fr[j]);
  }
  const Eigen::VectorXd uf = Dff.lu().solve(rhs);
  Eigen::VectorXd full = up;
  for (std::size_t i = 0; i < fr.size(); ++i) full[fr[i]] = uf[i];
  auto u_hat = [&](int n) { return std::complex<double>(full[dofs.first[n]], 0.0); };
  const int tip = nearest_node(m.mesh, Vec3(L, 0.5, 0.5));
  EXPECT_LT(steady_state_error(m, {.dt = T_rod / 400}, u_hat, tip), 2.5e-4);
}
