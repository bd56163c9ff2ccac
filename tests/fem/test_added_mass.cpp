// Westergaard's added mass (fem/added_mass.hpp, theory-fem.md §18): m_a(z) = 7/8 rho
// sqrt(H (z_w - z)) per unit area of a wet face, HRZ-lumped on the face nodes along the normal.
// References and tolerances per test (measured values printed by the tests):
// - total and centroid on a vertical wall of width b, depth H (Westergaard 1933, eq. 36,
//   integrated): int_0^H 7/8 rho sqrt(H (H - z)) dz b = 7/12 rho H^2 b, centroid 0.4 H above the
//   bottom. The quadrature's error is that of the leaves next to the surface (sqrt endpoint
//   behaviour, bisected 6 times: about 2e-6 of a face column's mass, added_mass.cpp; measured
//   4e-7 with the level at the crest, 1.1e-5 with it inside an element, where the leaf it
//   crosses also has the cut-off); tolerance 2e-5 relative, shells and bricks;
// - the lumped blocks keep the total exactly (HRZ, 1e-12) and act along the normal only; the
//   lumped first moment converges with the mesh (measured 0.4% / 1.3% on 4 elements over the
//   height, 0.03% on 16: tolerances 2% and 0.1%);
// - a rigid (E x 1000) wall clamped at its base under a smooth ground acceleration a_g(t)
//   (2 Hz, far below the wall's kHz modes): support reaction - own inertia m_s a_g = 7/12 rho
//   H^2 b a_g(t). Quasi-static amplification (f/f_1)^2 < 1e-6 and the quadrature 4e-7
//   (measured 6e-7 of the peak, consistent and lumped mass, with and without mass-proportional
//   damping): tolerance 1e-5 of the peak;
// - a flexible cantilever wall (shell, nu = 0: beam bending, EI = E b t^3 / 12) with the added
//   mass: first frequency against an independent Rayleigh-Ritz solution of the Euler-Bernoulli
//   beam with the mass per length m_s + b m_a(z) (5 dry cantilever modes as the basis,
//   computed here, converged to < 1e-5 between 4 and 5 modes); tolerance 2e-3 (16 shell9 over
//   the height: the HRZ lumping of the added mass and the shells' shear deformation; measured
//   -6e-4 wet to the crest and to 0.7 of the height, where the added mass lowers the dry
//   16.71 Hz to 9.28 and 14.37 Hz);
// - the case file: unknown face set, water level at or below the bottom, negative density and a
//   static analysis are refused at the key; a set entirely above the water gets no mass.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "fem/added_mass.hpp"
#include "fem/external_loads.hpp"
#include "fem/modal.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/structure_response.hpp"
#include "fem/transient.hpp"
#include "fem_test_util.hpp"
#include "structure_text.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {

constexpr double rho_w = 1000.0;

// 7/12 rho H^2 b: the integral of Westergaard's m_a over a vertical face of width b.
double westergaard_total(double H, double b) {
  return 7.0 / 12.0 * rho_w * H * H * b;
}

// A vertical shell wall x in [0, b], y = 0, z in [0, L] of nx x nz shell9, normal along y; edge
// sets left, right, foot (z = 0), crest (z = L).
Model shell_wall(double b, double L, int nx, int nz, double E, double rho, double t) {
  Model m = model_with(E, 0.0, rho);
  PatchSpec p;
  p.nx = nx, p.ny = nz;
  p.thickness = t;
  p.map = [b, L](double s, double u) { return Vec3(b * s, 0.0, L * u); };
  p.edges = {"left", "right", "foot", "crest"};
  add_patch(m.mesh, p);
  compute_directors(m.mesh);
  return m;
}

void westergaard(Model& m, const std::string& set, double level, double bottom = 0.0) {
  m.added_masses.push_back({face_set(m.mesh, set), set, level, bottom, rho_w});
}

// The lumped blocks' total along each axis and their first moment sum m_i z_i along `axis`.
struct Lumped {
  Mat3 total = Mat3::Zero();
  double moment = 0.0;
};
Lumped lumped(const Model& m, const DofMap& dofs, int axis) {
  Lumped l;
  for (const NodalAddedMass& a : added_mass_blocks(m, dofs)) {
    l.total += a.block;
    l.moment += a.block(axis, axis) * m.mesh.x[a.node].z();
  }
  return l;
}

}  // namespace

TEST(AddedMass, VerticalWallTotalAndCentroid) {
  const double b = 0.2, L = 0.5;
  for (const double level : {0.5, 0.3}) {  // at the crest; inside the third of 4 elements
    Model m = shell_wall(b, L, 2, 4, 2.1e11, 7850, 0.01);
    westergaard(m, "top", level);
    const DofMap dofs = number_dofs(m);
    const AddedMassSummary s = summarize_added_mass(m, dofs, m.added_masses[0]);
    const double exact = westergaard_total(level, b);
    EXPECT_NEAR(s.mass / exact, 1.0, 2e-5) << "level " << level;
    EXPECT_NEAR(s.centroid / (0.4 * level), 1.0, 2e-5) << "level " << level;
    // Exact with the level on an element edge; else within the leaves the level crosses (Gauss
    // points counted wet or dry: a fraction of one leaf row, b h_e / 2^6).
    EXPECT_NEAR(s.wet_area, b * level, b * (L / 4) / 64);
    EXPECT_NEAR(s.normal_mass.y() / s.mass, 1.0, 1e-12);
    const Lumped l = lumped(m, dofs, 1);
    std::printf("level %g: mass %.3e, centroid %.3e, lumped moment %.3e (relative errors)\n", level,
                s.mass / exact - 1, s.centroid / (0.4 * level) - 1,
                l.moment / l.total(1, 1) / (0.4 * level) - 1);
    EXPECT_NEAR(l.total(1, 1) / s.mass, 1.0, 1e-12);
    EXPECT_NEAR(l.total(0, 0) + l.total(2, 2), 0.0, 1e-12 * s.mass);
    EXPECT_NEAR(l.moment / l.total(1, 1) / (0.4 * level), 1.0, 0.02) << "level " << level;
  }
}

TEST(AddedMass, LumpedFirstMomentConvergesWithTheMesh) {
  const double b = 0.2, L = 0.5;
  Model m = shell_wall(b, L, 1, 16, 2.1e11, 7850, 0.01);
  westergaard(m, "top", L);
  const DofMap dofs = number_dofs(m);
  const Lumped l = lumped(m, dofs, 1);
  std::printf("16 elements: lumped moment %.3e (relative error)\n",
              l.moment / l.total(1, 1) / (0.4 * L) - 1);
  EXPECT_NEAR(l.total(1, 1) / westergaard_total(L, b), 1.0, 2e-5);
  EXPECT_NEAR(l.moment / l.total(1, 1) / (0.4 * L), 1.0, 1e-3);
}

TEST(AddedMass, BrickFaceTotalAndDirection) {
  const double b = 0.3, H = 0.5;
  Model m = model_with(3e10, 0.2, 2400);
  add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(0.1, b, H), {1, 2, 3}, ElementKind::hex20, 0);
  westergaard(m, "xmin", 0.4);  // inside the last brick layer
  const DofMap dofs = number_dofs(m);
  const AddedMassSummary s = summarize_added_mass(m, dofs, m.added_masses[0]);
  EXPECT_NEAR(s.mass / westergaard_total(0.4, b), 1.0, 2e-5);
  EXPECT_NEAR(s.centroid / (0.4 * 0.4), 1.0, 2e-5);
  const Lumped l = lumped(m, dofs, 0);
  EXPECT_NEAR(l.total(0, 0) / s.mass, 1.0, 1e-12);
  EXPECT_NEAR(l.total(1, 1) + l.total(2, 2), 0.0, 1e-12 * s.mass);
  for (const NodalAddedMass& a : added_mass_blocks(m, dofs)) {  // HRZ: no negative corner
    EXPECT_GE(a.block(0, 0), 0.0) << "node " << a.node;
  }
}

// A rigid brick column b x 0.1 x H clamped at z = 0, wet on xmin to the crest, under
// a_g = A sin(w t) sin(w t / 4) along x, w = 2 pi f: a_g and its rate start at 0, so that the
// start excites the stiff modes by the jump of d2a_g/dt2 only (relative accelerations
// ~ A (w / w_1)^2, 1e-7 of A), where a_g = A sin(w t) would give ~ A w / w_1 = 4e-4 of A.
TEST(AddedMass, RigidWallBaseShearIsWestergaardsForce) {
  const double b = 0.2, H = 0.5, rho_s = 2400, A = 1.5, f = 2.0;
  for (const auto& [lumped_mass, aM] :
       {std::pair{false, 0.0}, std::pair{true, 0.0}, std::pair{false, 0.5}, std::pair{true, 0.5}}) {
    Model m = model_with(3e13, 0.2, rho_s);  // concrete's E x 1000
    add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(0.1, b, H), {1, 1, 4}, ElementKind::hex20, 0);
    support(m, "zmin", "fixed");
    westergaard(m, "xmin", H);
    GroundMotion g{Vec3::UnitX(), {}, "harmonic"};
    for (int i = 0; i <= 1000; ++i) {
      g.acceleration.t.push_back(i * 1e-3);
      const double wt = 2 * M_PI * f * i * 1e-3;
      g.acceleration.f.push_back(A * std::sin(wt) * std::sin(wt / 4));
    }
    m.ground_motions.push_back(g);
    const DofMap dofs = number_dofs(m);
    const Assembler asmb(m, dofs);
    const Newmark nm(asmb, {.dt = 1e-3, .lumped_mass = lumped_mass, .rayleigh_mass = aM});
    DynamicState s = nm.initial_state();
    const double own = rho_s * 0.1 * b * H, added = westergaard_total(H, b);
    double err = 0.0;
    for (int k = 0; k < 500; ++k) {
      nm.step(s);
      const Eigen::VectorXd r = nm.reactions(s);
      double base = 0.0;
      for (int n = 0; n < m.mesh.nodes(); ++n) base += r[dofs.first[n]];
      const double ag = ground_acceleration(m, s.t).x();
      err = std::max(err, std::abs(base - own * ag - added * ag));
    }
    std::printf(
        "%s, a_M = %g: max |reaction - own inertia - 7/12 rho H^2 b a_g| = %.3e of 7/12 rho H^2 b "
        "A\n",
        lumped_mass ? "lumped" : "consistent", aM, err / (added * A));
    EXPECT_LT(err, 1e-5 * added * A) << (lumped_mass ? "lumped" : "consistent") << ", a_M " << aM;
  }
}

// The damping C = a_M M + b_K K takes the structure's own mass M, not M + M_a (theory-fem.md
// §18): an unsupported column moving rigidly at v = iota along the wet face's normal feels the
// damping force a_M m_s (its own mass m_s), which decelerates it and its water together:
// iota^T (M + M_a) a = -a_M m_s (exact to the mass solve's round-off, 1e-10), not
// -a_M (m_s + M_a). Consistent and lumped mass.
TEST(AddedMass, MassProportionalDampingUsesTheStructuresOwnMass) {
  const double b = 0.2, H = 0.5, rho_s = 2400, aM = 3.0;
  for (const bool lumped_mass : {false, true}) {
    Model m = model_with(3e10, 0.2, rho_s);
    add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(0.1, b, H), {1, 1, 2}, ElementKind::hex20, 0);
    westergaard(m, "xmin", H);
    const DofMap dofs = number_dofs(m);
    const Assembler asmb(m, dofs);
    const Newmark nm(asmb, {.dt = 1e-3, .lumped_mass = lumped_mass, .rayleigh_mass = aM});
    const Eigen::VectorXd iota = influence_vector(asmb, Vec3::UnitX());
    DynamicState s = nm.initial_state();
    s.v = iota;
    nm.equilibrate(s);
    const Eigen::VectorXd Ma = lumped_mass
                                   ? Eigen::VectorXd(asmb.total_lumped_mass().cwiseProduct(s.a))
                                   : Eigen::VectorXd(asmb.total_consistent_mass() * s.a);
    const double own = rho_s * 0.1 * b * H;
    EXPECT_NEAR(iota.dot(Ma) / (-aM * own), 1.0, 1e-10) << (lumped_mass ? "lumped" : "consistent");
  }
}

// The nonlinear Newmark (elastic; small and corotational kinematics) carries the added mass as
// the linear one does: the same inertia M + M_a, ground-motion load and damping a_M M (+ b_K K_0)
// with the structure's own M. Reference: the linear Newmark (whose split of M + M_a and M is
// checked above); a flexible cantilever wall wet to 0.7 of its height under a_g = A sin(w t)
// sin(w t / 4), 0.15 s at dt = 1e-3 s. Tip displacement and base shear within 1e-8 of their
// peaks for small kinematics (a linear problem: one Newton iteration to round-off; measured
// 5e-11), 1e-5 for corotational ones (mass damping only; the geometric nonlinearity of a tip
// motion of 1e-4 L and the Newton tolerance: measured 1.2e-7).
TEST(AddedMass, NonlinearNewmarkMatchesTheLinearOne) {
  const double b = 0.2, L = 1.0, t = 0.02;
  for (const Kinematics kin : {Kinematics::small, Kinematics::corotational}) {
    for (const bool lumped_mass : {false, true}) {
      Model m = shell_wall(b, L, 1, 8, 2.1e11, 7850, t);
      support(m, "foot", "fixed");
      westergaard(m, "top", 0.7);
      GroundMotion g{Vec3::UnitY(), {}, "harmonic"};
      for (int i = 0; i <= 300; ++i) {
        const double wt = 2 * M_PI * 5.0 * i * 1e-3;
        g.acceleration.t.push_back(i * 1e-3);
        g.acceleration.f.push_back(2.0 * std::sin(wt) * std::sin(wt / 4));
      }
      m.ground_motions.push_back(g);
      const DofMap dofs = number_dofs(m);
      const Assembler asmb(m, dofs);
      const bool small = kin == Kinematics::small;
      const NewmarkOptions opt{.dt = 1e-3,
                               .lumped_mass = lumped_mass,
                               .rayleigh_mass = 2.0,
                               .rayleigh_stiffness = small ? 1e-4 : 0.0};
      const Newmark lin(asmb, opt);
      StructureResponse resp(asmb, kin);
      NewtonOptions newton;
      newton.monitor = false;
      NonlinearNewmark nl(resp, opt, newton, LinearSolver::Type::cholmod);
      DynamicState p = lin.initial_state(), q = nl.initial_state();
      const int tip = dofs.first[nearest_node(m.mesh, Vec3(0.5 * b, 0.0, L))] + 1;
      double err = 0.0, peak = 0.0, shear_err = 0.0, shear_peak = 0.0;
      for (int k = 0; k < 150; ++k) {
        lin.step(p);
        nl.step(q);
        err = std::max(err, std::abs(q.u[tip] - p.u[tip]));
        peak = std::max(peak, std::abs(p.u[tip]));
        const Eigen::VectorXd iota = influence_vector(asmb, Vec3::UnitY());
        const double shear = iota.dot(lin.reactions(p));
        shear_err = std::max(shear_err, std::abs(iota.dot(nl.reactions(q)) - shear));
        shear_peak = std::max(shear_peak, std::abs(shear));
      }
      const double tol = small ? 1e-8 : 1e-5;
      std::printf("%s, lumped %d: tip %.2e, base shear %.2e of the peak\n",
                  small ? "small" : "corotational", lumped_mass, err / peak,
                  shear_err / shear_peak);
      EXPECT_LT(err, tol * peak) << (small ? "small" : "corotational") << ", lumped " << lumped_mass
                                 << ": peak " << peak << " m";
      EXPECT_LT(shear_err, tol * shear_peak) << "base shear, peak " << shear_peak << " N";
    }
  }
}

namespace {

// The dry cantilever's mode k (Euler-Bernoulli, clamped at z = 0, free at L): beta_k L from
// cos(bL) cosh(bL) = -1 (Blevins 1979, Formulas for natural frequency, table 8-1).
constexpr double beta_L[5] = {1.87510407, 4.69409113, 7.85475744, 10.99554073, 14.13716839};
struct CantileverMode {
  double beta, sigma;
  explicit CantileverMode(double bL, double L) : beta(bL / L) {
    sigma = (std::cosh(bL) + std::cos(bL)) / (std::sinh(bL) + std::sin(bL));
  }
  double phi(double z) const {
    const double x = beta * z;
    return std::cosh(x) - std::cos(x) - sigma * (std::sinh(x) - std::sin(x));
  }
  double curvature(double z) const {
    const double x = beta * z;
    return beta * beta * (std::cosh(x) + std::cos(x) - sigma * (std::sinh(x) + std::sin(x)));
  }
};

// int_a^b f by 64 x 5-point Gauss-Legendre.
template <class F>
double integrate(F&& f, double a, double b) {
  const double x[5] = {-0.906179845938664, -0.538469310105683, 0.0, 0.538469310105683,
                       0.906179845938664};
  const double w[5] = {0.236926885056189, 0.478628670499366, 0.568888888888889, 0.478628670499366,
                       0.236926885056189};
  const int n = 64;
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 5; ++j) sum += 0.5 * h * w[j] * f(a + h * (i + 0.5 + 0.5 * x[j]));
  }
  return sum;
}

// Rayleigh-Ritz on `modes` dry modes of the beam EI, m_s per length, with the added mass
// b m_a(z) of a reservoir of depth H from z = 0 (z_w = H <= L): the first frequency [Hz]. The
// added mass's integral in s = sqrt(z_w - z) (dz = -2 s ds): m_a = 7/8 rho sqrt(H) s is smooth
// in s.
double ritz_first_frequency(double EI, double ms, double b, double L, double H, int modes) {
  std::vector<CantileverMode> phi;
  for (int k = 0; k < modes; ++k) phi.emplace_back(beta_L[k], L);
  Eigen::MatrixXd K(modes, modes), M(modes, modes);
  for (int k = 0; k < modes; ++k) {
    for (int l = 0; l < modes; ++l) {
      K(k, l) = EI * integrate([&](double z) { return phi[k].curvature(z) * phi[l].curvature(z); },
                               0.0, L);
      const double own =
          ms * integrate([&](double z) { return phi[k].phi(z) * phi[l].phi(z); }, 0.0, L);
      const double added = integrate(
          [&](double s) {
            const double z = H - s * s;
            return 0.875 * rho_w * std::sqrt(H) * s * b * phi[k].phi(z) * phi[l].phi(z) * 2 * s;
          },
          0.0, std::sqrt(H));
      M(k, l) = own + added;
    }
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
  return std::sqrt(eig.eigenvalues()[0]) / (2 * M_PI);
}

}  // namespace

TEST(AddedMass, CantileverWallFirstFrequencyMatchesRayleighRitz) {
  const double b = 0.2, L = 1.0, t = 0.02, E = 2.1e11, rho_s = 7850;
  const double EI = E * b * t * t * t / 12.0, ms = rho_s * b * t;
  for (const double H : {1.0, 0.7}) {
    const double ref4 = ritz_first_frequency(EI, ms, b, L, H, 4);
    const double ref = ritz_first_frequency(EI, ms, b, L, H, 5);
    ASSERT_NEAR(ref4 / ref, 1.0, 1e-5) << "the Ritz reference has not converged";
    Model m = shell_wall(b, L, 1, 16, E, rho_s, t);
    support(m, "foot", "fixed");
    westergaard(m, "top", H);
    const DofMap dofs = number_dofs(m);
    const Assembler asmb(m, dofs);
    const ModalResult modes = solve_modal(asmb, {.modes = 3});
    // The dry beam's frequency, 3.516 / (2 pi L^2) sqrt(EI / m_s), for scale in the message.
    const double dry = 3.5160 / (2 * M_PI * L * L) * std::sqrt(EI / ms);
    std::printf(
        "H = %g: FE %.6g Hz, Ritz %.6g Hz (4 modes %.6g), dry %.6g Hz: FE / Ritz - 1 = %.3e\n", H,
        modes.frequency[0], ref, ref4, dry, modes.frequency[0] / ref - 1);
    EXPECT_NEAR(modes.frequency[0] / ref, 1.0, 2e-3)
        << "H = " << H << ": FE " << modes.frequency[0] << " Hz, Ritz " << ref << " Hz, dry " << dry
        << " Hz";
  }
}

namespace {

std::string wall_case(const std::string& analysis, const std::string& added) {
  return R"([structure.materials.steel]
E = 2.0e11
nu = 0.3
rho = 7850.0

[structure.mesh]
type = "rectangle"
plane = "zx"
lx = 0.5
ly = 0.2
nx = 4
ny = 1
thickness = 0.01
material = "steel"

[[structure.supports]]
set = "zmin"

[structure.analysis]
type = ")" +
         analysis +
         R"("

)" + added;
}

}  // namespace

TEST(AddedMass, CaseFileEntryAndItsErrors) {
  const std::string ok = "[[structure.added_mass]]\nfaces = \"top\"\nwater_level = 0.5\n";
  const StructureCase c = structure_from_text(wall_case("modal", ok), "wall.toml");
  ASSERT_EQ(c.model.added_masses.size(), 1u);
  EXPECT_DOUBLE_EQ(c.model.added_masses[0].bottom, 0.0);  // the set's lowest point
  EXPECT_DOUBLE_EQ(c.model.added_masses[0].density, 1000.0);
  const auto error = [](const std::string& analysis, const std::string& added) {
    return input_error_of([&] { structure_from_text(wall_case(analysis, added), "wall.toml"); });
  };
  EXPECT_NE(error("modal", "[[structure.added_mass]]\nfaces = \"wet\"\nwater_level = 0.5\n")
                .find("wall.toml:23:9: [structure.added_mass[0].faces] unknown face set \"wet\""),
            std::string::npos);
  EXPECT_NE(
      error("modal", "[[structure.added_mass]]\nfaces = \"top\"\nwater_level = 0.2\nbottom = 0.3\n")
          .find("[structure.added_mass[0].water_level] the water level 0.2 m is not above "
                "the reservoir bottom 0.3 m"),
      std::string::npos);
  EXPECT_NE(error("modal",
                  "[[structure.added_mass]]\nfaces = \"top\"\nwater_level = 0.5\ndensity = -1.0\n")
                .find("wall.toml:25:11: [structure.added_mass.density] -1 is out of range"),
            std::string::npos);
  EXPECT_NE(error("static", ok)
                .find("[structure.added_mass[0].faces] an added mass acts through "
                      "the inertia of a dynamic analysis"),
            std::string::npos);
  const StructureCase dry = structure_from_text(
      wall_case("modal", "[[structure.added_mass]]\nfaces = \"top\"\nwater_level = -0.5\n"),
      "wall.toml");  // warned of
  const DofMap dofs = number_dofs(dry.model);
  EXPECT_EQ(summarize_added_mass(dry.model, dofs, dry.model.added_masses[0]).mass, 0.0);
  EXPECT_TRUE(added_mass_blocks(dry.model, dofs).empty());
}
