// Base excitation by ground motion (relative coordinates, -M iota a_g): a structure free of
// supports follows the ground exactly; a clamped cantilever under El Centro matches modal
// superposition of exact SDOF responses (and the nonlinear Newmark matches the linear one).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>

#include "core/memory_policy.hpp"
#include "fem/external_loads.hpp"
#include "fem/mesh_generators.hpp"
#include "fem/modal.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/transient.hpp"
#include "fem_test_util.hpp"
#include "seismic/record_reader.hpp"
#include "seismic/sdof.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {

constexpr double E = 2.1e11, nu = 0.3, rho = 7850;

GroundMotion sampled(const Vec3& direction, double h, double end, double (*a)(double)) {
  GroundMotion g{direction.normalized(), {}, "test"};
  for (int i = 0; i * h <= end + 1e-12; ++i) {
    g.acceleration.t.push_back(i * h);
    g.acceleration.f.push_back(a(i * h));
  }
  return g;
}

constexpr double A = 2.0, W = 2 * M_PI / 0.2;  // a_g = A sin(W t)
double harmonic(double t) {
  return A * std::sin(W * t);
}
// Ground displacement from rest: u_g = A (t / W - sin(W t) / W^2).
double ground_displacement(double t) {
  return A * (t / W - std::sin(W * t) / (W * W));
}

}  // namespace

// Reference: rigid-body kinematics. Without supports, M (u'' + iota a_g) = 0 has the solution
// u = -iota u_g (no deformation, K iota = 0), with any mass matrix — which holds only if the
// load uses the analysis's own mass (lumped or consistent). Average-acceleration Newmark
// integrates u'' = -a_g by the trapezoidal rule: error (W dt)^2 / 12 = 8e-5 of u_g; tolerance
// 5e-4 of the peak. Shells (rotations must stay 0 to round-off: 1e-7 rad per metre of peak
// ground displacement) and bricks.
TEST(GroundMotion, UnsupportedStructureFollowsTheGroundRigidly) {
  for (const bool bricks : {false, true}) {
    for (const bool lumped : {false, true}) {
      Model m = model_with(E, nu, rho);
      if (bricks) {
        add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(1, 0.3, 0.2), {3, 1, 1}, ElementKind::hex20, 0);
      } else {
        PatchSpec p = rectangle_patch(1.0, 0.5);
        p.nx = 3, p.ny = 2, p.thickness = 0.01;
        add_patch(m.mesh, p);
        compute_directors(m.mesh);
      }
      const Vec3 d = Vec3(0.6, 0.0, 0.8);
      m.ground_motions.push_back(sampled(d, 1e-3, 0.5, harmonic));
      const DofMap dofs = number_dofs(m);
      const Assembler asmb(m, dofs);
      const Newmark nm(asmb, {.dt = 1e-3, .lumped_mass = lumped});
      DynamicState s = nm.initial_state();
      double err = 0.0, rot = 0.0, peak = 0.0;
      for (int k = 0; k < 400; ++k) {
        nm.step(s);
        const double ug = ground_displacement(s.t);
        peak = std::max(peak, std::abs(ug));
        for (int n = 0; n < m.mesh.nodes(); ++n) {
          const int f = dofs.first[n];
          err = std::max(err, (s.u.segment<3>(f) + d * ug).norm());
          if (dofs.count[n] == 6) rot = std::max(rot, s.u.segment<3>(f + 3).norm());
        }
      }
      EXPECT_LT(err, 5e-4 * peak) << "bricks " << bricks << ", lumped " << lumped;
      EXPECT_LT(rot, 1e-7 * peak / 1.0) << "bricks " << bricks << ", lumped " << lumped;
    }
  }
}

namespace {

// A steel cantilever strip 0.2 m wide, 1 m long, 5 mm thick (shell9, 2 x 8), clamped at y = 0,
// shaken normal to its plane by El Centro N-S (the first 4 s); Rayleigh damping 2% in modes 1
// and 3.
struct Cantilever {
  Model m;
  int tip = 0;
};

Cantilever cantilever() {
  Cantilever c{model_with(E, nu, rho), 0};
  PatchSpec p = rectangle_patch(0.2, 1.0);
  p.nx = 2, p.ny = 8, p.thickness = 0.005;
  add_patch(c.m.mesh, p);
  compute_directors(c.m.mesh);
  support(c.m, "ymin", "fixed");
  seismic::ReadOptions o;
  o.units = "g";
  o.column = "ag_g";
  const seismic::Record r = seismic::read_record(
      std::filesystem::path(SEICHE_SOURCE_DIR) / "tests/data/elcentro1940_ns.csv", o);
  GroundMotion g{Vec3::UnitZ(), {}, "El Centro"};
  for (std::size_t i = 0; i < r.t.size() && r.t[i] <= 4.0 + 1e-9; ++i) {
    g.acceleration.t.push_back(r.t[i]);
    g.acceleration.f.push_back(r.a[i]);
  }
  c.m.ground_motions.push_back(g);
  c.tip = nearest_node(c.m.mesh, Vec3(0.1, 1.0, 0.0));
  return c;
}

// Rayleigh coefficients for damping ratio zeta at circular frequencies w1, w2.
std::pair<double, double> rayleigh(double zeta, double w1, double w2) {
  return {2 * zeta * w1 * w2 / (w1 + w2), 2 * zeta / (w1 + w2)};
}

// The tip's u_z by modal superposition (Chopra 2012 §13.1): u = sum_n Gamma_n phi_n D_n(t),
// Gamma_n = phi_n^T M iota (M-orthonormal modes), D_n the exact SDOF response to a_g with
// T_n and zeta_n = a_M / (2 w_n) + b_K w_n / 2, at the record's samples.
std::vector<double> modal_tip_history(const Cantilever& c, const Assembler& asmb,
                                      const ModalResult& modes, double aM, double bK) {
  const Eigen::VectorXd Mi = asmb.consistent_mass() * influence_vector(asmb, Vec3::UnitZ());
  seismic::Record rec;
  rec.t = c.m.ground_motions[0].acceleration.t;
  rec.a = c.m.ground_motions[0].acceleration.f;
  std::vector<double> u(rec.t.size(), 0.0);
  const int dof = asmb.dofs().first[c.tip] + 2;
  for (std::size_t n = 0; n < modes.frequency.size(); ++n) {
    const double w = 2 * M_PI * modes.frequency[n];
    const double gamma = modes.modes.col(static_cast<Eigen::Index>(n)).dot(Mi);
    const double zeta = aM / (2 * w) + bK * w / 2;
    const auto D = seismic::sdof_displacement(rec, 1.0 / modes.frequency[n], zeta);
    for (std::size_t i = 0; i < u.size(); ++i) {
      u[i] += gamma * modes.modes(dof, static_cast<Eigen::Index>(n)) * D[i];
    }
  }
  return u;
}

}  // namespace

// Reference: modal superposition of exact piecewise-linear SDOF responses (seismic/sdof, itself
// checked against Chopra's El Centro spectrum) over 20 modes (the out-of-plane bending modes
// carry all of the z mass that moves the tip; the rest have Gamma = 0). Tolerance 0.2% of the
// peak tip displacement: dt = 5e-4 s gives a period error (w dt)^2 / 12 below 1e-4 in the
// modes that respond, and the truncated modes' static share of the tip displacement is smaller
// (measured: 0.04% of the peak, 18.90 mm).
TEST(GroundMotion, CantileverUnderElCentroMatchesModalSuperposition) {
  const Cantilever c = cantilever();
  const DofMap dofs = number_dofs(c.m);
  const Assembler asmb(c.m, dofs);
  const ModalResult modes = solve_modal(asmb, {.modes = 20});
  const auto [aM, bK] =
      rayleigh(0.02, 2 * M_PI * modes.frequency[0], 2 * M_PI * 6.27 * modes.frequency[0]);
  const std::vector<double> reference = modal_tip_history(c, asmb, modes, aM, bK);
  double peak = 0.0;
  for (double u : reference) peak = std::max(peak, std::abs(u));
  const double dt = 5e-4;
  const NewmarkOptions opt{.dt = dt, .rayleigh_mass = aM, .rayleigh_stiffness = bK};
  const int every = static_cast<int>(std::lround(0.02 / dt)), dof = dofs.first[c.tip] + 2;

  const Newmark nm(asmb, opt);
  DynamicState s = nm.initial_state();
  double err = 0.0, fem_peak = 0.0;
  for (std::size_t i = 1; i < reference.size(); ++i) {
    for (int k = 0; k < every; ++k) nm.step(s);
    err = std::max(err, std::abs(s.u[dof] - reference[i]));
    fem_peak = std::max(fem_peak, std::abs(s.u[dof]));
  }
  std::printf("f1 = %.3f Hz, peak tip u_z %.4f mm (modal %.4f mm), worst difference %.2e mm\n",
              modes.frequency[0], 1e3 * fem_peak, 1e3 * peak, 1e3 * err);
  EXPECT_LT(err, 0.002 * peak);

  // Newton's second law for the whole strip: with no other load, the supports' force is the
  // total absolute inertia plus the mass-proportional damping force, sum_z R = iota_z^T M (a +
  // iota a_g + a_M v) (K iota = 0 removes the elastic and stiffness-damping terms).
  {
    const Eigen::VectorXd iota = influence_vector(asmb, Vec3::UnitZ());
    const SparseMatrix M = asmb.consistent_mass();
    const double ag = c.m.ground_motions[0].acceleration(s.t);
    const double inertia = iota.dot(M * Eigen::VectorXd(s.a + ag * iota + opt.rayleigh_mass * s.v));
    const Eigen::VectorXd r = nm.reactions(s);
    EXPECT_NEAR(iota.dot(r), inertia, 1e-9 * std::abs(inertia) + 1e-12);
    std::printf("t = %.2f s: base force %.6g N (total inertia %.6g N)\n", s.t, iota.dot(r),
                inertia);
  }

  // The nonlinear Newmark (elastic, small displacements) loads the same way: the first 0.3 s at
  // dt = 1e-3 s against the linear Newmark, to the Newton tolerance (1e-6 of the force scale;
  // tolerance 1e-5 of the peak over that time). As `seiche` does, keep freed memory mapped: the
  // loop reallocates its matrices every iteration.
  core::keep_freed_memory_mapped();
  const NewmarkOptions coarse{.dt = 1e-3, .rayleigh_mass = aM, .rayleigh_stiffness = bK};
  const Newmark lin(asmb, coarse);
  StructureResponse resp(asmb);
  NewtonOptions newton;
  newton.monitor = false;
  NonlinearNewmark nl(resp, coarse, newton, LinearSolver::Type::cholmod);
  DynamicState p = lin.initial_state(), q = nl.initial_state();
  double nl_err = 0.0, lin_peak = 0.0;
  for (int k = 0; k < 300; ++k) {
    lin.step(p);
    nl.step(q);
    nl_err = std::max(nl_err, std::abs(q.u[dof] - p.u[dof]));
    lin_peak = std::max(lin_peak, std::abs(p.u[dof]));
  }
  EXPECT_LT(nl_err, 1e-5 * lin_peak) << "peak over 0.3 s: " << lin_peak;
}
