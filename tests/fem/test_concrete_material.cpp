// Concrete (Figueiras & Owen smeared-crack layers, fem/materials/concrete_smeared_crack.hpp) and
// rebar (bilinear kinematic smeared steel, fem/materials/rebar_layer.hpp) at the material point:
// uniaxial compression against the closed-form curve (12.4-12.5), the biaxial envelope against
// Kupfer, Hilsdorf & Rusch (1969), cracking, tension stiffening, crack closing / reopening, a
// second crack and shear retention (12.6-12.8), consistent tangents against central differences,
// cyclic rebar against the closed-form bilinear curve (13.1-13.3), trial/commit/revert, and the
// registry refusing bad input. Each test states its reference and tolerance.
//
// The references below are written out again from the equations (docs/theory-fem.md §12, §13),
// not taken from the law: the Kupfer-type function, the curve, the crack rotation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "config/document.hpp"
#include "core/error.hpp"
#include "fem/material_reader.hpp"
#include "fem/materials/material.hpp"
#include "fem/schema.hpp"
#include "material_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;

namespace {

// Measured deviations go into the test XML (--gtest_output=xml) in scientific notation.
void record(const std::string& key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  ::testing::Test::RecordProperty(key, text);
}

// A C30-like concrete: E = 30 GPa, nu = 0.2, fc = 30 MPa, ft = 3 MPa; the law's defaults for the
// rest (elastic limit 0.3, e_u = 0.0035, alpha = 0.6, eps_m = 0.002, beta = 0.5).
constexpr double E = 30.0e9, nu = 0.2, fc = 30.0e6, ft = 3.0e6;
constexpr double G = E / (2.0 * (1.0 + nu));
constexpr double e_cr = ft / E;  // cracking strain, 1e-4
constexpr double c0 = 0.3, e_u = 0.0035, alpha = 0.6, eps_m = 0.002, beta = 0.5;
constexpr double e0 = 2.0 * fc / E;  // peak strain of the Madrid parabola, 0.002

ConcreteSmearedCrack concrete() {
  return {.E = E, .nu = nu, .rho = 2400.0, .fc = fc, .ft = ft};
}

constexpr int state_index = ConcreteLayout::state;

struct Point {
  MaterialHistory history;
  explicit Point(int size = ConcreteSmearedCrack::history_size) { history.add_point(size); }
  HistoryView view() { return history.view(0); }
  double trial_state() const { return history.trial[state_index]; }
};

// ---- references written out from the equations ------------------------------------------------

// Figueiras & Owen's two-parameter fit of Kupfer's envelope (12.2): s_e = [a I1 + sqrt(a^2 I1^2
// + 4 b 3J2)] / 2 with a = 0.355, b = 1.355 (b = 1 + a makes s_e = fc in uniaxial compression).
constexpr double kupfer_a = 0.355, kupfer_b = 1.355;
double kupfer(double x11, double x22, double x12) {
  const double p = x11 + x22, q = x11 * x11 + x22 * x22 - x11 * x22 + 3.0 * x12 * x12;
  return 0.5 * (kupfer_a * p + std::sqrt(kupfer_a * kupfer_a * p * p + 4.0 * kupfer_b * q));
}

// k0 = e0 (1 - sqrt(1 - c0))^2 / 2: the parabola's plastic strain at stress c0 fc (12.4).
double parabola_offset() {
  const double r = 1.0 - std::sqrt(1.0 - c0);
  return 0.5 * e0 * r * r;
}

// Uniaxial compression (12.4): stress magnitude and slope at compressive strain x: E x to
// c0 fc, then the Madrid parabola E (y - y^2 / (2 e0)) of the shifted strain y = x + k0 up to its
// peak fc (at y = e0, x = e0 - k0), then fc (perfectly plastic) until crushing.
struct Curve {
  double stress;
  double slope;
};
Curve compression_reference(double x) {
  if (x <= c0 * fc / E) return {E * x, E};
  const double y = x + parabola_offset();
  if (y >= e0) return {fc, 0.0};
  return {E * (y - 0.5 * y * y / e0), E * (1.0 - y / e0)};
}

// Tension-stiffening envelope (12.6), Hinton & Owen 1984 ch. 9: alpha ft (1 - e / eps_m) for
// e_cr < e < eps_m, 0 beyond.
double stiffening(double e) {
  return e >= eps_m ? 0.0 : alpha * ft * (1.0 - e / eps_m);
}

// Engineering strain rotation into the frame (n at `angle` from e1, t): [e_n e_t g_nt] = T e.
Eigen::Matrix3d rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d T;
  T << c * c, s * s, c * s, s * s, c * c, -c * s, -2.0 * c * s, 2.0 * c * s, c * c - s * s;
  return T;
}

// Lamina strain from in-plane [e11 e22 g12] and transverse shears.
Vec5 lamina(const Eigen::Vector3d& in_plane, double g13 = 0.0, double g23 = 0.0) {
  Vec5 e;
  e << in_plane[0], in_plane[1], in_plane[2], g13, g23;
  return e;
}

// ---- drivers -----------------------------------------------------------------------------------

struct Response {
  Vec5 stress = Vec5::Zero();
  Mat5 tangent = Mat5::Zero();
  int iterations = 0;
};

// Lamina strain [e11, e22, 0, 0, 0] with e22 found by Newton on the law's tangent so that
// sigma22 = ratio * sigma11 (ratio 0: uniaxial stress). Stops at |residual| <= 1e-11 fc or when
// the point has no stiffness left (crushed). `e22` is the starting guess and the answer.
Response drive(const ConcreteSmearedCrack& m, Point& p, double e11, double ratio, double& e22) {
  Response r;
  Vec5 strain = Vec5::Zero();
  strain[0] = e11;
  for (r.iterations = 1; r.iterations <= 60; ++r.iterations) {
    strain[1] = e22;
    m.lamina_update(strain, p.view(), r.stress, r.tangent);
    const double residual = r.stress[1] - ratio * r.stress[0];
    const double slope = r.tangent(1, 1) - ratio * r.tangent(0, 1);
    if (std::abs(residual) <= 1.0e-11 * fc || slope == 0.0) break;
    e22 -= residual / slope;
  }
  return r;
}

// d sigma11 / d e11 at sigma22 = 0 (static condensation of e22).
double condensed(const Mat5& D) {
  return D(0, 0) - D(0, 1) * D(1, 0) / D(1, 1);
}

// Applies each strain of `path` in turn and commits it.
void walk(const Material& m, Point& p, const std::vector<Vec5>& path) {
  Vec5 s;
  Mat5 D;
  for (const Vec5& e : path) {
    lamina_update(m, e, p.view(), s, D);
    p.history.commit();
  }
}

}  // namespace

// ---- 1. uniaxial compression -------------------------------------------------------------------

// Reference: the closed-form uniaxial curve (12.4) — in uniaxial stress the stress path is
// radial, the flow direction n = ds_e/dsigma is constant along it, n11 = -1, so k = |eps_p11| and
// the backward-Euler return is exact: eps11 = -(s/E + k), s = s_0(k). Also the lateral strain
// eps22 = nu s / E + n22 k with n22 = [a + (2b - a^2) / sqrt(a^2 + 4b)] / 2 = 0.726 (associative
// dilatancy of the fitted surface), and crushing where the equivalent strain (12.5) of the total
// strain [eps11, eps22, 0] reaches e_u — with that lateral strain, at |eps11| = 0.685 e_u (a
// property of the published strain criterion, see the header's limitations).
// Tolerance: 1e-9 fc on stress (the return converges to 1e-12 fc, the lateral Newton to 1e-11 fc;
// 1e-9 leaves rounding over 160 committed steps a margin), 1e-6 E on the condensed tangent (the
// consistent tangent is the exact derivative here; 1e-6 is rounding of the condensation), 1e-9 e0
// on eps22.
TEST(ConcreteUniaxial, CompressionFollowsTheParabolaThenCrushes) {
  const ConcreteSmearedCrack m = concrete();
  const double k0 = parabola_offset(), x_el = c0 * fc / E, x_peak = e0 - k0;
  const double n22 = 0.5 * (kupfer_a + (2.0 * kupfer_b - kupfer_a * kupfer_a) /
                                           std::sqrt(kupfer_a * kupfer_a + 4.0 * kupfer_b));
  // Crushing on the plateau: kupfer(-x, eps22(x), 0) = e_u with s = fc, k = x - fc / E.
  const auto lateral = [&](double x, double s) { return nu * s / E + n22 * (x - s / E); };
  double lo = x_peak, hi = e_u;
  ASSERT_LT(kupfer(-lo, lateral(lo, fc), 0.0), e_u);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (kupfer(-mid, lateral(mid, fc), 0.0) < e_u ? lo : hi) = mid;
  }
  const double x_crush = 0.5 * (lo + hi);
  record("uniaxial crushing |eps11| / e_u", x_crush / e_u);

  Point p;
  double e22 = 0.0, worst_stress = 0.0, worst_slope = 0.0, worst_lateral = 0.0, peak = 0.0;
  int crushed_steps = 0, plastic_steps = 0;
  const double dx = 1.7e-5;  // 160 steps to 2.72e-3; no step within 1e-7 of a kink
  for (int k = 1; k <= 160; ++k) {
    const double x = dx * k;
    ASSERT_GT(std::min({std::abs(x - x_el), std::abs(x - x_peak), std::abs(x - x_crush)}), 1e-7);
    const Response r = drive(m, p, -x, 0.0, e22);
    ASSERT_LE(r.iterations, 60) << "lateral Newton did not converge at eps11 = " << -x;
    p.history.commit();
    if (x > x_crush) {  // (12.5): no stress, no stiffness, for good
      ++crushed_steps;
      EXPECT_EQ(p.history.committed[state_index], 3.0) << "eps11 = " << -x;
      EXPECT_EQ(r.stress.cwiseAbs().maxCoeff(), 0.0) << "eps11 = " << -x;
      EXPECT_EQ(r.tangent.cwiseAbs().maxCoeff(), 0.0) << "eps11 = " << -x;
      continue;
    }
    const Curve ref = compression_reference(x);
    EXPECT_EQ(p.history.committed[state_index], 0.0) << "eps11 = " << -x;
    EXPECT_NEAR(-r.stress[0], ref.stress, 1.0e-9 * fc) << "eps11 = " << -x;
    EXPECT_NEAR(condensed(r.tangent), ref.slope, 1.0e-6 * E) << "eps11 = " << -x;
    EXPECT_NEAR(e22, lateral(x, ref.stress), 1.0e-9 * e0) << "eps11 = " << -x;
    worst_stress = std::max(worst_stress, std::abs(-r.stress[0] - ref.stress));
    worst_slope = std::max(worst_slope, std::abs(condensed(r.tangent) - ref.slope));
    worst_lateral = std::max(worst_lateral, std::abs(e22 - lateral(x, ref.stress)));
    peak = std::max(peak, -r.stress[0]);
    if (x > x_el) ++plastic_steps;
  }
  EXPECT_GT(plastic_steps, 100);
  EXPECT_GT(crushed_steps, 5);
  EXPECT_NEAR(peak, fc, 1.0e-9 * fc);
  record("max |sigma - closed form| / fc", worst_stress / fc);
  record("max |E_t - closed form| / E", worst_slope / E);
  record("max |eps22 - closed form| / e0", worst_lateral / e0);

  // Named points of the curve on a fresh point, each reached in 40 and in 1 step (backward Euler
  // on a radial path is exact for any step): half the elastic limit (E x), the parabola at
  // x = 1e-3 and 1.5e-3, its peak fc at x = e0 - k0. In one step the elastic trial stress has a
  // lateral tension of (n22 - nu) E dk / (1 - nu^2) = 0.55 E dk (up to 16 MPa > ft) that the
  // dilatant return removes: the point must not crack. Then a crushed point stays crushed when
  // unloaded.
  for (const int n : {40, 1}) {
    for (const double x : {0.5 * x_el, 1.0e-3, 1.5e-3, x_peak}) {
      Point q;
      double lat = 0.0;
      Response r;
      for (int k = 1; k <= n; ++k) {
        r = drive(m, q, -x * k / n, 0.0, lat);
        q.history.commit();
      }
      EXPECT_EQ(q.history.committed[state_index], 0.0) << "x = " << x << ", " << n << " steps";
      EXPECT_NEAR(-r.stress[0], compression_reference(x).stress, 1.0e-9 * fc)
          << "x = " << x << ", " << n << " steps";
    }
  }
  EXPECT_NEAR(compression_reference(x_peak).stress, fc, 1.0e-12 * fc);  // the parabola's peak
  Response back = drive(m, p, -1.0e-3, 0.0, e22);
  EXPECT_EQ(back.stress.cwiseAbs().maxCoeff(), 0.0);
}

// ---- 2. biaxial compression envelope -----------------------------------------------------------

namespace {

struct Envelope {
  double peak = 0.0;         // max |sigma11| along the path
  double ratio_error = 0.0;  // max |sigma22 - ratio sigma11| / fc
  int plateau_steps = 0;     // steps at the peak (perfectly plastic, before crushing)
};

// Proportional stress path sigma22 = ratio sigma11 (sigma12 = 0), eps11 decreasing in steps of
// 2e-5 until the point crushes (or eps11 = -4e-3).
Envelope biaxial(const ConcreteSmearedCrack& m, double ratio) {
  Point p;
  Envelope env;
  double e22 = 0.0;
  std::vector<double> stresses;
  for (int k = 1; k <= 200; ++k) {
    const Response r = drive(m, p, -2.0e-5 * k, ratio, e22);
    EXPECT_LE(r.iterations, 60);
    p.history.commit();
    if (p.history.committed[state_index] != 0.0) break;
    env.peak = std::max(env.peak, -r.stress[0]);
    env.ratio_error = std::max(env.ratio_error, std::abs(r.stress[1] - ratio * r.stress[0]) / fc);
    stresses.push_back(-r.stress[0]);
  }
  env.plateau_steps = static_cast<int>(std::count_if(
      stresses.begin(), stresses.end(), [&](double s) { return s > env.peak * (1.0 - 1e-9); }));
  return env;
}

}  // namespace

// References: (a) the fitted surface (12.2) closed form: on a radial path sigma = -s (1, r) the
// peak is fc / s_e(-1, -r, 0) = 1.1601 fc (r = 1) and 1.2880 fc (r = 0.5), reached when s_0 = fc,
// to 1e-9 (return tolerance 1e-12 fc); (b) Kupfer, Hilsdorf & Rusch (1969), ACI Journal 66(8),
// 656-666: the biaxial strength is about 1.16 fc at equal biaxial compression and about 1.25 fc
// at sigma2/sigma1 = 0.5 (their fig. 6; the +25 % at ratio 0.5 and +16 % at 1 as usually quoted).
// Tolerance against the test data: 1 % at r = 1 (the calibration point of the fit: b = 1 + a and
// a rounded to 3 digits), 5 % at r = 0.5 (a prediction of the two-parameter surface; Kupfer's
// strengths scatter by a few per cent between their three concretes). Uniaxial (r = 0): fc.
TEST(ConcreteBiaxial, EnvelopeMatchesKupfer) {
  const ConcreteSmearedCrack m = concrete();
  struct Case {
    double ratio, kupfer, tolerance;
  };
  for (const Case c : {Case{0.0, 1.0, 1.0e-9}, Case{0.5, 1.25, 0.05}, Case{1.0, 1.16, 0.01}}) {
    const Envelope env = biaxial(m, c.ratio);
    const double surface = fc / kupfer(-1.0, -c.ratio, 0.0);
    EXPECT_NEAR(env.peak / surface, 1.0, 1.0e-9) << "ratio " << c.ratio;
    EXPECT_NEAR(env.peak / fc, c.kupfer, c.tolerance * c.kupfer) << "ratio " << c.ratio;
    EXPECT_LT(env.ratio_error, 1.0e-10) << "ratio " << c.ratio;
    EXPECT_GT(env.plateau_steps, 3) << "ratio " << c.ratio;  // the peak is a plateau, not a spike
    record("peak / fc at sigma2/sigma1 = " + std::to_string(c.ratio), env.peak / fc);
  }
}

// ---- 3. tension: cracking, tension stiffening, closing, second crack, shear retention ---------

// Reference: the crack criterion of (12.6): a crack forms when the major principal stress of the
// intact point exceeds ft, normal to it. Uniaxial stress along 30 deg, pure shear (principal
// direction 45 deg, sigma1 = tau) and uniaxial stress along e1, at 0.999 ft (still intact, stress
// exactly elastic) and 1.001 ft (cracked at the principal angle). Tolerances: the angle to 1e-12
// rad (atan2 of exactly proportional stresses: rounding), stresses to 1e-9 ft.
TEST(ConcreteTension, CracksAtTensileStrengthNormalToPrincipalStress) {
  const ConcreteSmearedCrack m = concrete();
  Eigen::Matrix3d S;  // plane-stress compliance: [e11 e22 g12] = S [s11 s22 s12]
  S << 1.0 / E, -nu / E, 0.0, -nu / E, 1.0 / E, 0.0, 0.0, 0.0, 1.0 / G;
  const double theta = std::numbers::pi / 6.0;
  const double c = std::cos(theta), s = std::sin(theta);
  struct Case {
    const char* what;
    Eigen::Vector3d unit_stress;  // stress per unit major principal stress
    double angle;
  };
  const Case cases[] = {{"uniaxial along 30 deg", {c * c, s * s, c * s}, theta},
                        {"pure shear", {0.0, 0.0, 1.0}, std::numbers::pi / 4.0},
                        {"uniaxial along e1", {1.0, 0.0, 0.0}, 0.0}};
  for (const Case& k : cases) {
    for (const double factor : {0.999, 1.001}) {
      Point p;
      Vec5 stress;
      Mat5 D;
      const Eigen::Vector3d eps = S * k.unit_stress * (factor * ft);
      m.lamina_update(lamina(eps), p.view(), stress, D);
      if (factor < 1.0) {
        EXPECT_EQ(p.trial_state(), 0.0) << k.what;
        EXPECT_LT((stress.head<3>() - factor * ft * k.unit_stress).cwiseAbs().maxCoeff(),
                  1.0e-9 * ft)
            << k.what;
        continue;
      }
      EXPECT_EQ(p.trial_state(), 1.0) << k.what;
      EXPECT_NEAR(p.history.trial[ConcreteLayout::crack_angle], k.angle, 1.0e-12) << k.what;
      // The cracked stress in the crack frame: sigma_n on the stiffening envelope, sigma_t
      // elastic (no Poisson coupling once cracked), tau_nt = beta G g_nt.
      const Eigen::Matrix3d T = rotation(k.angle);
      const Eigen::Vector3d el = T * eps;
      const double sigma_t = el[1] >= 0.0 ? E * el[1] : -compression_reference(-el[1]).stress;
      const Eigen::Vector3d local(stiffening(el[0]), sigma_t, beta * G * el[2]);
      EXPECT_LT((stress.head<3>() - T.transpose() * local).cwiseAbs().maxCoeff(), 1.0e-9 * ft)
          << k.what;
    }
  }
}

// Reference: the crack-normal law (12.6-12.7) under a cyclic strain history across one crack
// normal to e1 (uniaxial stress, eps22 iterated to sigma22 = 0): elastic to ft; just after
// cracking alpha ft (1 - e / eps_m) (Hinton & Owen's linear tension stiffening, alpha ft at the
// crack's opening extrapolated to e = 0); unloading on the secant to the origin, slope
// sigma(e_max) / e_max; compression across the closed crack on the compression curve (12.4: E x
// below c0 fc, the parabola beyond); reopening on the same secant; the envelope again beyond
// e_max; zero beyond eps_m. Tolerance 1e-9 ft on stress and 1e-9 of the slope on the condensed
// tangent (the cracked law is explicit: rounding only, plus the lateral Newton's 1e-11 fc).
TEST(ConcreteTension, StiffeningSecantClosingAndReopening) {
  const ConcreteSmearedCrack m = concrete();
  const double e_a = 1.0e-3;  // largest opening before the first unloading
  const double secant = stiffening(e_a) / e_a;
  struct Step {
    double e11;
    double stress;  // expected sigma11
    double slope;   // expected d sigma11 / d eps11 at sigma22 = 0
    double state;
  };
  const Curve closed = compression_reference(8.0e-4);  // on the parabola (x > c0 fc / E)
  const Step steps[] = {
      {0.999 * e_cr, 0.999 * ft, E, 0.0},                              // intact, elastic
      {1.5 * e_cr, stiffening(1.5 * e_cr), -alpha * ft / eps_m, 1.0},  // cracks
      {e_a, stiffening(e_a), -alpha * ft / eps_m, 1.0},                // descending envelope
      {0.5 * e_a, secant * 0.5 * e_a, secant, 1.0},                    // secant unloading
      {1.0e-12, secant * 1.0e-12, secant, 1.0},                        // back at the origin
      {-2.0e-4, -E * 2.0e-4, E, 1.0},                                  // closed crack, elastic part
      {-8.0e-4, -closed.stress, closed.slope, 1.0},                    // closed crack, parabola
      {0.5 * e_a, secant * 0.5 * e_a, secant, 1.0},                    // reopening on the secant
      {1.5 * e_a, stiffening(1.5 * e_a), -alpha * ft / eps_m, 1.0},    // envelope beyond e_a
      {2.5e-3, 0.0, 0.0, 1.0},                                         // beyond eps_m: no stress
      {1.0e-3, 0.0, 0.0, 1.0},  // secant of a zero stress: zero (the crack carries nothing)
  };
  Point p;
  double e22 = 0.0, worst = 0.0;
  for (const Step& st : steps) {
    if (p.history.committed[state_index] == 0.0) e22 = -nu * st.e11;  // intact: elastic guess
    const Response r = drive(m, p, st.e11, 0.0, e22);
    ASSERT_LE(r.iterations, 60);
    p.history.commit();
    EXPECT_EQ(p.history.committed[state_index], st.state) << "e11 = " << st.e11;
    EXPECT_NEAR(r.stress[0], st.stress, 1.0e-9 * ft) << "e11 = " << st.e11;
    EXPECT_NEAR(condensed(r.tangent), st.slope, 1.0e-9 * std::max(std::abs(st.slope), E * 1e-3))
        << "e11 = " << st.e11;
    worst = std::max(worst, std::abs(r.stress[0] - st.stress));
  }
  EXPECT_EQ(p.history.committed[ConcreteLayout::crack_angle], 0.0);
  EXPECT_NEAR(p.history.committed[ConcreteLayout::max_strain], 2.5e-3, 1e-18);
  record("max |sigma - closed form| / ft, cyclic crack", worst / ft);
}

// Reference: (12.3) and (12.6-12.7) for a point compressed plastically, then pulled apart: the
// plastic strain of the uniaxial return (eps_p11 = -k, eps_p22 = n22 k, k = x - s(x) / E from the
// closed-form curve at x = 1.5e-3) is frozen when the crack forms, and the crack law acts on the
// elastic strain eps - eps_p: elastic unloading sigma11 = E (eps11 - eps_p11) up to ft, the
// crack at eps11 = eps_p11 + ft / E, then alpha ft (1 - e / eps_m) with e = eps11 - eps_p11, the
// closed crack in compression at e < 0. Tolerances: 1e-9 ft on stress, 1e-9 e0 on the plastic
// strains (the return converges to 1e-12 fc), bitwise for the frozen plastic strain.
TEST(ConcreteTension, PlasticStrainFrozenAtCracking) {
  const ConcreteSmearedCrack m = concrete();
  const double x = 1.5e-3,
               n22 = 0.5 * (kupfer_a + (2.0 * kupfer_b - kupfer_a * kupfer_a) /
                                           std::sqrt(kupfer_a * kupfer_a + 4.0 * kupfer_b));
  Point p;
  double e22 = 0.0;
  for (int k = 1; k <= 30; ++k) {
    drive(m, p, -x * k / 30.0, 0.0, e22);
    p.history.commit();
  }
  const double k_p = x - compression_reference(x).stress / E;
  const double ep11 = p.history.committed[ConcreteLayout::plastic_strain];
  const double ep22 = p.history.committed[ConcreteLayout::plastic_strain + 1];
  EXPECT_NEAR(ep11, -k_p, 1.0e-9 * e0);
  EXPECT_NEAR(ep22, n22 * k_p, 1.0e-9 * e0);
  struct Step {
    double e;  // eps11 - eps_p11
    double stress, state;
  };
  const Step steps[] = {{0.0, 0.0, 0.0},
                        {0.999 * e_cr, 0.999 * ft, 0.0},
                        {1.5 * e_cr, stiffening(1.5 * e_cr), 1.0},
                        {5.0e-4, stiffening(5.0e-4), 1.0},
                        {2.5e-4, 0.5 * stiffening(5.0e-4), 1.0},
                        {-2.0e-4, -E * 2.0e-4, 1.0}};
  for (const Step& st : steps) {
    e22 = p.history.committed[state_index] == 0.0 ? ep22 - nu * st.e : ep22;  // exact guesses
    const Response r = drive(m, p, ep11 + st.e, 0.0, e22);
    p.history.commit();
    EXPECT_EQ(p.history.committed[state_index], st.state) << "e = " << st.e;
    EXPECT_NEAR(r.stress[0], st.stress, 1.0e-9 * ft) << "e = " << st.e;
    EXPECT_EQ(p.history.committed[ConcreteLayout::plastic_strain], ep11) << "e = " << st.e;
    EXPECT_EQ(p.history.committed[ConcreteLayout::plastic_strain + 1], ep22) << "e = " << st.e;
  }
}

// Reference: (12.6-12.7) for a second crack: with crack 1 normal to e1 held open at 5e-4, the
// stress along t is elastic E e22 (no Poisson coupling) up to ft; beyond, a second crack normal
// to e2 with its own envelope and secant; crack 1 keeps its stress alpha ft (1 - 5e-4 / eps_m).
// Tolerance 1e-9 ft (explicit law, rounding only).
TEST(ConcreteTension, SecondCrackOrthogonalToTheFirst) {
  const ConcreteSmearedCrack m = concrete();
  const Material law = m;
  Point p;
  const double e1 = 5.0e-4;
  walk(law, p, {lamina({1.5 * e_cr, 0.0, 0.0}), lamina({e1, 0.0, 0.0})});
  ASSERT_EQ(p.history.committed[state_index], 1.0);
  struct Step {
    double e22, stress22, state;
  };
  const double e_b = 8.0e-4;
  const Step steps[] = {{0.999 * e_cr, 0.999 * ft, 1.0},
                        {1.001 * e_cr, stiffening(1.001 * e_cr), 2.0},
                        {e_b, stiffening(e_b), 2.0},
                        {0.5 * e_b, 0.5 * stiffening(e_b), 2.0},
                        {-2.5e-4, -compression_reference(2.5e-4).stress, 2.0}};
  for (const Step& st : steps) {
    Vec5 s;
    Mat5 D;
    m.lamina_update(lamina({e1, st.e22, 0.0}), p.view(), s, D);
    p.history.commit();
    EXPECT_EQ(p.history.committed[state_index], st.state) << "e22 = " << st.e22;
    EXPECT_NEAR(s[1], st.stress22, 1.0e-9 * ft) << "e22 = " << st.e22;
    EXPECT_NEAR(s[0], stiffening(e1), 1.0e-9 * ft) << "e22 = " << st.e22;
    EXPECT_EQ(s[2], 0.0);
    EXPECT_EQ(D(0, 1), 0.0);  // the two crack directions are uncoupled
  }
  EXPECT_EQ(p.history.committed[ConcreteLayout::crack_angle], 0.0);
  EXPECT_NEAR(p.history.committed[ConcreteLayout::max_strain + 1], e_b, 1e-18);
}

// Reference: (12.8) shear retention: across a crack normal to e1, tau12 = beta G gamma12 with
// tangent beta G, whatever the crack opening; transverse shear stays kappa G gamma (not cracked).
// Tolerance 1e-12 relative (one product: rounding).
TEST(ConcreteTension, ShearRetentionAfterCracking) {
  const ConcreteSmearedCrack m = concrete();
  Point p;
  walk(m, p, {lamina({1.5 * e_cr, 0.0, 0.0}), lamina({5.0e-4, 0.0, 0.0})});
  ASSERT_EQ(p.history.committed[state_index], 1.0);
  for (const double gamma : {2.0e-4, -3.0e-4, 1.0e-3}) {
    Vec5 s;
    Mat5 D;
    m.lamina_update(lamina({5.0e-4, 0.0, gamma}, 1.0e-4, -2.0e-4), p.view(), s, D);
    EXPECT_NEAR(s[2] / (beta * G * gamma), 1.0, 1.0e-12) << "gamma = " << gamma;
    EXPECT_NEAR(D(2, 2) / (beta * G), 1.0, 1.0e-12);
    EXPECT_NEAR(s[0], stiffening(5.0e-4), 1.0e-9 * ft);
    EXPECT_NEAR(s[3] / (m.kappa * G * 1.0e-4), 1.0, 1.0e-12);
    EXPECT_NEAR(s[4] / (m.kappa * G * -2.0e-4), 1.0, 1.0e-12);
  }
}

// Reference: cracking (12.6) precedes plastic flow in tension: a virgin point stretched in one step
// to 6e-4 cracks exactly as in small steps (sigma_n = alpha ft (1 - e / eps_m), 1e-9 ft; plastic
// strain and k exactly 0). (12.5) is the crushing criterion of compressed concrete (Figueiras &
// Owen's crushing of the compression zone), but its strain function is large in tension too (1.355
// eps11 at uniaxial strain), so cracking takes precedence: a virgin point stretched in one step to
// eps11 = 3e-3 (equivalent strain 4.07e-3 > e_u) cracks normal to e1, carries no crack-normal
// stress (beyond eps_m) and keeps E along the crack and beta G in shear (exact values: the law
// is explicit there); compressed in one step to eps11 = -5e-3 it crushes (no stress, no
// stiffness, for good). A cracked point crushes when it is compressed beyond e_u across or along
// the crack.
TEST(ConcreteTension, LargeTensionCracksRatherThanCrushes) {
  const ConcreteSmearedCrack m = concrete();
  ASSERT_GT(kupfer(3.0e-3, 0.0, 0.0), e_u);
  Vec5 s;
  Mat5 D;
  // One step to 6e-4 (elastic trial 18.75 MPa, outside the yield surface s_e = 1.355 sigma >
  // c0 fc): the same crack as in small steps, no plastic strain.
  Point one;
  m.lamina_update(lamina({6.0e-4, 0.0, 0.0}), one.view(), s, D);
  EXPECT_EQ(one.trial_state(), 1.0);
  EXPECT_NEAR(s[0], stiffening(6.0e-4), 1.0e-9 * ft);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(one.history.trial[i], 0.0) << "plastic history " << i;
  Point p;
  m.lamina_update(lamina({3.0e-3, 0.0, 0.0}), p.view(), s, D);
  EXPECT_EQ(p.trial_state(), 1.0);
  EXPECT_EQ(p.history.trial[ConcreteLayout::crack_angle], 0.0);
  EXPECT_EQ(s.head<3>().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(D(0, 0), 0.0);
  EXPECT_EQ(D(1, 1), E);
  p.history.commit();
  m.lamina_update(lamina({3.0e-3, 0.0, 1.0e-4}), p.view(), s, D);
  EXPECT_NEAR(s[2] / (beta * G * 1.0e-4), 1.0, 1.0e-12);
  // Closed and compressed across the crack: fc on the plateau of the curve just below e_u,
  // crushed beyond (the cracked point's criterion: |e_n| or |e_t| >= e_u, (12.7)).
  m.lamina_update(lamina({-0.99 * e_u, 0.0, 0.0}), p.view(), s, D);
  EXPECT_EQ(p.trial_state(), 1.0);
  EXPECT_NEAR(s[0], -fc, 1.0e-9 * fc);
  m.lamina_update(lamina({-1.01 * e_u, 0.0, 0.0}), p.view(), s, D);
  EXPECT_EQ(p.trial_state(), 3.0);
  EXPECT_EQ(s.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(D.cwiseAbs().maxCoeff(), 0.0);
  m.lamina_update(lamina({3.0e-3, -1.01 * e_u, 0.0}), p.view(), s, D);
  EXPECT_EQ(p.trial_state(), 3.0);
  Point q;
  m.lamina_update(lamina({-5.0e-3, 0.0, 0.0}), q.view(), s, D);
  EXPECT_EQ(q.trial_state(), 3.0);
  EXPECT_EQ(s.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(D.cwiseAbs().maxCoeff(), 0.0);
  q.history.commit();
  m.lamina_update(lamina({1.0e-4, 0.0, 0.0}), q.view(), s, D);
  EXPECT_EQ(q.trial_state(), 3.0);
  EXPECT_EQ(s.cwiseAbs().maxCoeff(), 0.0);
}

// ---- 4. consistent tangents --------------------------------------------------------------------

namespace {

// max |C - C_fd| / max |C| with central differences of the trial update (step h = 1e-8 on each
// strain component, strains ~1e-3): truncation ~h^2 |sigma'''| (zero on the piecewise-quadratic
// branches), rounding ~eps |sigma| / h ~ 1e-10 |C|; the return's 1e-12 fc tolerance adds
// ~1e-12 fc / h / |C| ~ 1e-7.
template <class Update>
double tangent_error(const Vec5& strain, const Update& update) {
  return test::tangent_error<Vec5, Mat5>(strain, update);
}

// In-plane strain with crack-frame components `local` for a crack at `angle`.
Vec5 from_crack_frame(double angle, const Eigen::Vector3d& local, double g13 = 2.0e-5,
                      double g23 = -1.0e-5) {
  return lamina(rotation(angle).inverse() * local, g13, g23);
}

struct TangentCase {
  const char* what;
  std::vector<Vec5> committed;  // path walked and committed first
  Vec5 strain;                  // where the tangent is checked
  double state;                 // the trial state there
  // Crack-frame slopes (n, t) expected at a cracked point (NaN: not checked).
  double slope_n = std::nan(""), slope_t = std::nan("");
};

}  // namespace

// Reference: central differences of the stress update (above) at intact elastic, intact plastic
// (hardening, from a virgin and from a committed plastic point; perfectly plastic on the plateau)
// and cracked points (descending envelope, secant, closed crack and compression along t on the
// parabola, two cracks, beyond eps_m), not on the steps where a crack forms or the point crushes
// (there the stress jumps). The crack at 30 deg exercises the rotation. Tolerance 1e-5 of max |C|
// (the brief's bound, ~100x the estimate above; a continuum instead of the consistent plastic
// tangent is off by O(1e-1) here). At cracked points the crack-frame tangent T^-T D T^-1 is also
// checked against the closed-form slopes of (12.6-12.8): -alpha ft / eps_m, the secant, E, the
// parabola's slope, beta G on the shear, to 1e-9 (explicit law).
TEST(ConcreteTangent, MatchesCentralDifferences) {
  const ConcreteSmearedCrack m = concrete();
  const double th = std::numbers::pi / 6.0;
  // The crack at 30 deg: uniaxial stress 1.2 ft along 30 deg, one step from a virgin point.
  Eigen::Matrix3d S;
  S << 1.0 / E, -nu / E, 0.0, -nu / E, 1.0 / E, 0.0, 0.0, 0.0, 1.0 / G;
  const double c = std::cos(th), s = std::sin(th);
  const Vec5 crack = lamina(S * Eigen::Vector3d(c * c, s * s, c * s) * (1.2 * ft));
  const Vec5 open = from_crack_frame(th, {8.0e-4, 0.0, 0.0});
  const Vec5 plastic = lamina({-1.2e-3, -0.5e-3, 3.0e-4}, 1.0e-5, 2.0e-5);
  const double descending = -alpha * ft / eps_m, secant = stiffening(8.0e-4) / 8.0e-4;
  const std::vector<TangentCase> cases{
      {"intact elastic", {}, lamina({-2.0e-4, -1.0e-4, 5.0e-5}, 1.0e-5, -2.0e-5), 0.0},
      {"intact plastic, one step from virgin", {}, plastic, 0.0},
      {"intact plastic, from a committed plastic point", {0.75 * plastic}, plastic, 0.0},
      {"intact perfectly plastic (plateau)",
       {0.75 * plastic, plastic, 1.5 * plastic, 1.75 * plastic},
       1.9 * plastic,
       0.0},
      {"cracked, descending envelope",
       {crack},
       from_crack_frame(th, {6.0e-4, 5.0e-5, 2.0e-4}),
       1.0,
       descending,
       E},
      {"cracked, secant unloading",
       {crack, open},
       from_crack_frame(th, {3.0e-4, 5.0e-5, -1.0e-4}),
       1.0,
       secant,
       E},
      {"closed crack, t on the parabola",
       {crack, open},
       from_crack_frame(th, {-2.0e-4, -1.0e-3, 1.0e-4}),
       1.0,
       E,
       compression_reference(1.0e-3).slope},
      {"closed crack on the parabola",
       {crack, open},
       from_crack_frame(th, {-1.2e-3, -1.0e-4, 1.0e-4}),
       1.0,
       compression_reference(1.2e-3).slope,
       E},
      {"two cracks, n descending, t secant",
       {crack, open, from_crack_frame(th, {8.0e-4, 6.0e-4, 0.0})},
       from_crack_frame(th, {1.0e-3, 3.0e-4, 1.0e-4}),
       2.0,
       descending,
       stiffening(6.0e-4) / 6.0e-4},
      {"cracked, beyond eps_m",
       {crack, open},
       from_crack_frame(th, {2.5e-3, -1.0e-4, 1.0e-4}),
       1.0,
       0.0,
       E},
  };
  for (const TangentCase& k : cases) {
    Point p;
    walk(m, p, k.committed);
    Vec5 s0;
    Mat5 D;
    m.lamina_update(k.strain, p.view(), s0, D);
    EXPECT_EQ(p.trial_state(), k.state) << k.what;
    const double kp = p.history.trial[ConcreteLayout::equivalent_plastic_strain];
    if (std::string(k.what).starts_with("intact plastic")) {
      EXPECT_GT(kp, p.history.committed[ConcreteLayout::equivalent_plastic_strain]) << k.what;
      EXPECT_LT(kp + parabola_offset(), 0.5 * e0) << k.what;  // on the hardening parabola
    }
    if (std::string(k.what).starts_with("intact perfectly")) {
      EXPECT_GT(kp + parabola_offset(), 0.5 * e0) << k.what;  // s_0 = fc
    }
    const double err = tangent_error(
        k.strain, [&](const Vec5& e, Vec5& out, Mat5& C) { m.lamina_update(e, p.view(), out, C); });
    EXPECT_LT(err, 1.0e-5) << k.what;
    record(std::string("tangent ") + k.what, err);
    EXPECT_LT((D - D.transpose()).cwiseAbs().maxCoeff(), 1.0e-12 * D.cwiseAbs().maxCoeff())
        << k.what << ": the law declares a symmetric tangent";
    if (!std::isnan(k.slope_n)) {
      const Eigen::Matrix3d T = rotation(th), Ti = T.inverse();
      const Eigen::Matrix3d local = Ti.transpose() * D.topLeftCorner<3, 3>() * Ti;
      Eigen::Matrix3d expected = Eigen::Vector3d(k.slope_n, k.slope_t, beta * G).asDiagonal();
      EXPECT_LT((local - expected).cwiseAbs().maxCoeff(), 1.0e-9 * E) << k.what;
    }
  }
}

// ---- 5. rebar ----------------------------------------------------------------------------------

namespace {

constexpr double Es = 200.0e9, fy = 400.0e6, Hs = 2.0e9;  // steel, H = E / 100

RebarLayer bar(double angle_deg) {
  return {.E = Es, .rho = 7850.0, .fy = fy, .H = Hs, .angle = angle_deg * std::numbers::pi / 180.0};
}

// Closed-form uniaxial bilinear kinematic steel (linear: the 1D return is exact): backstress
// X = H e_p, |s - X| <= fy, elastic slope E, plastic slope E H / (E + H).
struct Bilinear {
  double ep = 0.0, e = 0.0;
  double stress() const { return Es * (e - ep); }
  void go(double strain) {
    e = strain;
    const double trial = Es * (e - ep), over = std::abs(trial - Hs * ep) - fy;
    if (over > 0.0) ep += std::copysign(over / (Es + Hs), trial - Hs * ep);
  }
};

}  // namespace

// Reference: closed-form bilinear kinematic curve (13.2) over tension to 0.01, compression to
// -0.01, tension to 0.01 (8 committed increments per segment), for bars at 0, 90 and 45 deg
// driven by lamina strains whose bar strain (13.1) is the target: [e, 0, 0], [0, e, 0] and
// [2e/3, 2e/3, 2e/3] (m / |m|^2 e, so that m . eps = e). The lamina stress is s m (13.3). Tolerance
// 1e-12 relative (explicit 1D return: rounding). Reverse yield at sigma1 - 2 fy (Bauschinger shift
// of kinematic hardening): just above it the bar is elastic (tangent E), just below plastic (E H /
// (E + H)).
TEST(Rebar, CyclicBilinearKinematic) {
  const double Et = Es * Hs / (Es + Hs);
  struct Case {
    double angle;
    Eigen::Vector3d m;                           // direction (13.1)
    Eigen::Vector3d unit = m / m.squaredNorm();  // lamina strain per unit bar strain
  };
  const double h = 0.5;
  for (const Case& k :
       {Case{0.0, {1.0, 0.0, 0.0}}, Case{90.0, {0.0, 1.0, 0.0}}, Case{45.0, {h, h, h}}}) {
    const RebarLayer r = bar(k.angle);
    EXPECT_LT((r.direction() - k.m).cwiseAbs().maxCoeff(), 1.0e-15) << k.angle;
    Point p(RebarLayer::history_size);
    Bilinear ref;
    double e = 0.0, worst = 0.0;
    for (const double target : {0.01, -0.01, 0.01}) {
      const double start = e;
      for (int i = 1; i <= 8; ++i) {
        e = start + (target - start) * i / 8.0;
        ref.go(e);
        Vec5 s;
        Mat5 D;
        r.lamina_update(lamina(k.unit * e), p.view(), s, D);
        p.history.commit();
        EXPECT_LT((s.head<3>() - ref.stress() * k.m).cwiseAbs().maxCoeff(),
                  1.0e-12 * std::max(std::abs(ref.stress()), fy))
            << "angle " << k.angle << " e " << e;
        EXPECT_EQ(s[3], 0.0);  // bars carry no transverse shear
        EXPECT_EQ(s[4], 0.0);
        worst = std::max(worst, std::abs(s.head<3>().dot(k.m) / k.m.squaredNorm() - ref.stress()));
      }
    }
    record("rebar max |s - closed form| / fy, angle " + std::to_string(k.angle), worst / fy);
    // Reverse yield on a fresh bar after the first peak at 0.01.
    Point q(RebarLayer::history_size);
    Vec5 s;
    Mat5 D;
    r.lamina_update(lamina(k.unit * 0.01), q.view(), s, D);
    q.history.commit();
    const double sigma1 = fy + Et * (0.01 - fy / Es);
    EXPECT_NEAR(s.head<3>().dot(k.m) / k.m.squaredNorm() / sigma1, 1.0, 1.0e-12);
    const double reverse = sigma1 - 2.0 * fy, e_rev = 0.01 - 2.0 * fy / Es;
    r.lamina_update(lamina(k.unit * (e_rev + 1.0e-6)), q.view(), s, D);
    const double m2 = k.m.squaredNorm();
    EXPECT_NEAR(s.head<3>().dot(k.m) / m2 / (reverse + Es * 1.0e-6), 1.0, 1.0e-10);
    EXPECT_NEAR(k.m.dot(D.topLeftCorner<3, 3>() * k.m) / (m2 * m2) / Es, 1.0, 1.0e-12);
    r.lamina_update(lamina(k.unit * (e_rev - 1.0e-6)), q.view(), s, D);
    EXPECT_NEAR(s.head<3>().dot(k.m) / m2 / (reverse - Et * 1.0e-6), 1.0, 1.0e-10);
    EXPECT_NEAR(k.m.dot(D.topLeftCorner<3, 3>() * k.m) / (m2 * m2) / Et, 1.0, 1.0e-10);
  }
}

// Reference: (13.1) for a bar at 45 deg: bar strain (e11 + e22 + g12) / 2 and stress s [1/2, 1/2,
// 1/2]; a bar at 90 deg carries e22 only (e11 and g12 give no stress). Elastic, so s = E e
// exactly (1e-14 relative, rounding of cos/sin at 45 deg; the cos(90 deg) ~ 6e-17 residue of m
// allows |sigma11| up to 1e-15 fy).
TEST(Rebar, AngleMapping) {
  const Vec5 strain = lamina({1.0e-4, 3.0e-4, -2.0e-4}, 5.0e-4, 5.0e-4);
  Vec5 s;
  Mat5 D;
  Point p(RebarLayer::history_size);
  bar(45.0).lamina_update(strain, p.view(), s, D);
  const double s45 = Es * (1.0e-4 + 3.0e-4 - 2.0e-4) / 2.0;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i] / (0.5 * s45), 1.0, 1.0e-14) << i;
  bar(90.0).lamina_update(strain, p.view(), s, D);
  EXPECT_NEAR(s[1] / (Es * 3.0e-4), 1.0, 1.0e-14);
  EXPECT_LT(std::abs(s[0]), 1.0e-15 * fy);
  EXPECT_LT(std::abs(s[2]), 1.0e-15 * fy);
  bar(90.0).lamina_update(lamina({5.0e-3, 0.0, 4.0e-3}), p.view(), s, D);
  EXPECT_LT(s.cwiseAbs().maxCoeff(), 1.0e-12 * fy);  // e11 and g12 alone: nothing
  EXPECT_EQ(D.row(3).cwiseAbs().maxCoeff() + D.row(4).cwiseAbs().maxCoeff(), 0.0);
}

// Reference: central differences (tangent_error above; 1e-5 of max |C|, the bilinear law is
// piecewise linear so FD is exact up to rounding ~1e-8) at an elastic, a plastic (virgin, one
// step) and a reverse-plastic point of a bar at 30 deg.
TEST(Rebar, TangentMatchesCentralDifferences) {
  const RebarLayer r = bar(30.0);
  const Eigen::Vector3d m = r.direction();
  const Vec5 unit = lamina(m / m.squaredNorm(), 1.0e-3, -1.0e-3);  // bar strain 1 per unit
  struct Case {
    const char* what;
    std::vector<Vec5> committed;
    Vec5 strain;
  };
  for (const Case& k : {Case{"elastic", {}, 1.0e-3 * unit}, Case{"plastic", {}, 5.0e-3 * unit},
                        Case{"reverse plastic", {5.0e-3 * unit}, -2.0e-3 * unit}}) {
    Point p(RebarLayer::history_size);
    walk(r, p, k.committed);
    const double err = tangent_error(
        k.strain, [&](const Vec5& e, Vec5& out, Mat5& C) { r.lamina_update(e, p.view(), out, C); });
    EXPECT_LT(err, 1.0e-5) << k.what;
    record(std::string("rebar tangent ") + k.what, err);
  }
}

// ---- 6. trial / commit / revert ----------------------------------------------------------------

namespace {

// Loads to `loaded` and commits; evaluating there again gives the same answer bitwise; a trial
// at `further` (which changes the state: plastic flow, a crack) changes only the trial history;
// revert discards it and the point answers as before, bitwise.
void check_trial_commit_revert(const Material& m, const Vec5& loaded, const Vec5& further) {
  Point p(history_size(m));
  Vec5 s1, s2, s;
  Mat5 D1, D2, D;
  lamina_update(m, loaded, p.view(), s1, D1);
  p.history.commit();
  const std::vector<double> committed = p.history.committed;
  lamina_update(m, loaded, p.view(), s1, D1);
  const std::vector<double> trial1 = p.history.trial;
  lamina_update(m, loaded, p.view(), s2, D2);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(D1, D2);
  EXPECT_EQ(p.history.trial, trial1);
  lamina_update(m, further, p.view(), s, D);
  test::expect_trial_only_then_revert(p.history, committed);
  lamina_update(m, loaded, p.view(), s2, D2);
  EXPECT_EQ(s2, s1);
  EXPECT_EQ(D2, D1);
}

}  // namespace

// Reference: docs/architecture.md trial/commit/revert (exact, bitwise). Concrete: a plastic point
// whose trial cracks (revert must un-crack it) and a cracked point whose trial opens the crack
// further and forms a second one; rebar: elastic-plastic. An empty history view is a virgin point
// and nothing is written.
TEST(ConcreteHistory, TrialCommitRevert) {
  const Material c = concrete();
  check_trial_commit_revert(c, lamina({-1.2e-3, -0.5e-3, 3.0e-4}),
                            lamina({-1.2e-3, 2.0e-3, 3.0e-4}));
  check_trial_commit_revert(c, lamina({5.0e-4, 0.0, 0.0}), lamina({9.0e-4, 5.0e-4, 1.0e-4}));
  check_trial_commit_revert(bar(30.0), lamina({3.0e-3, 0.0, 0.0}), lamina({6.0e-3, 0.0, 0.0}));

  // The crack formed in a reverted trial is gone: the intact answer again.
  Point p;
  Vec5 s, s_virgin;
  Mat5 D, D_virgin;
  lamina_update(c, lamina({2.0e-4, 0.0, 0.0}), p.view(), s, D);
  ASSERT_EQ(p.trial_state(), 1.0);
  p.history.revert();
  lamina_update(c, lamina({5.0e-5, 0.0, 0.0}), p.view(), s, D);
  EXPECT_EQ(p.trial_state(), 0.0);
  EXPECT_EQ(D, concrete().elastic_lamina_tangent());

  // Empty view = virgin: same answer as a fresh point's first update.
  for (const Vec5& e : {lamina({5.0e-5, 0.0, 0.0}), lamina({-1.2e-3, -0.5e-3, 3.0e-4}),
                        lamina({3.0e-4, 0.0, 1.0e-4})}) {
    Point fresh;
    lamina_update(c, e, fresh.view(), s, D);
    lamina_update(c, e, {}, s_virgin, D_virgin);
    EXPECT_EQ(s_virgin, s);
    EXPECT_EQ(D_virgin, D);
  }
}

// Through the Material variant: history sizes, densities, lamina-only laws, the names, the
// elastic part (concrete) and its refusal (rebar), solids refused.
TEST(ConcreteHistory, VariantProperties) {
  const Material c = concrete(), r = bar(0.0);
  EXPECT_EQ(history_size(c), 8);
  EXPECT_EQ(history_size(r), 2);
  EXPECT_EQ(density(c), 2400.0);
  EXPECT_EQ(density(r), 7850.0);
  EXPECT_TRUE(is_nonlinear(c) && is_nonlinear(r));
  EXPECT_TRUE(is_lamina_only(c) && is_lamina_only(r));
  EXPECT_TRUE(has_symmetric_tangent(c) && has_symmetric_tangent(r));
  EXPECT_EQ(material_type_name(c), "concrete");
  EXPECT_EQ(material_type_name(r), "rebar");
  EXPECT_EQ(elastic_part(c).E, E);
  EXPECT_EQ(elastic_part(c).nu, nu);
  EXPECT_THROW(elastic_part(r), core::InputError);
  Vec6 s;
  Mat6 D;
  EXPECT_THROW(solid_update(c, Vec6::Zero(), {}, s, D), core::InputError);
  EXPECT_THROW(solid_update(r, Vec6::Zero(), {}, s, D), core::InputError);
}

// ---- 7. bad input through the registry ---------------------------------------------------------

namespace {

Material material_from(const std::string& body) {
  const std::string text = "[structure.materials.m]\n" + body + R"(
[structure.mesh]
type = "rectangle"
element = "shell9"
lx = 1.0
ly = 1.0
nx = 1
ny = 1
thickness = 0.1
material = "m"
)";
  const config::Document doc = config::Document::parse(text, "concrete.toml", structure_schema());
  return read_material(doc.root().table("structure").table("materials").table("m"));
}

// read_material(body) throws InputError whose message names `key` (as the table's key path).
void expect_refused(const std::string& body, const std::string& key) {
  try {
    material_from(body);
    ADD_FAILURE() << "accepted:\n" << body;
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(key), std::string::npos) << what;
  }
}

}  // namespace

// Reference: registry.cpp's documented checks; each refusal names the key (the message carries
// the key path [structure.materials.m.KEY], or for a missing key, the key's name).
TEST(ConcreteCase, RegistryRefusesBadInput) {
  const std::string base = "type = \"concrete\"\nE = 3.0e10\n";
  expect_refused(base, "fc");  // no fc
  expect_refused(base + "fc = 3.0e7\nft = 3.0e7\n", "structure.materials.m.ft");
  expect_refused(base + "fc = 3.0e7\nft = 4.0e7\n", "structure.materials.m.ft");
  // Peak strain 2 fc / E = 0.002 > 0.0015.
  expect_refused(base + "fc = 3.0e7\ncrushing_strain = 0.0015\n",
                 "structure.materials.m.crushing_strain");
  expect_refused(base + "fc = 3.0e7\ntension_stiffening_strain = 5.0e-5\n",
                 "structure.materials.m.tension_stiffening_strain");
  expect_refused(base + "fc = 5.0e6\n", "structure.materials.m.fc");  // MC2010 ft undefined
  expect_refused("type = \"rebar\"\nE = 2.0e11\nfy = 4.0e8\nnu = 0.3\n",
                 "structure.materials.m.nu");
  expect_refused("type = \"rebar\"\nE = 2.0e11\n", "fy");
  expect_refused("type = \"j2_plasticity\"\nE = 2.0e11\nnu = 0.3\nfy = 2.4e8\nfc = 3.0e7\n",
                 "structure.materials.m.fc");
  expect_refused("type = \"j2_plasticity\"\nE = 2.0e11\nnu = 0.3\nfy = 2.4e8\nangle = 30.0\n",
                 "structure.materials.m.angle");
}

// Reference: fib Model Code 2010 eq. (5.1-3a) fctm = 0.3 fck^(2/3) (fck = fcm - 8 MPa): for
// fcm = 38 MPa (C30) 2.90 MPa, as in its Table 5.1-2 (given to 0.1 MPa, so 0.05 MPa tolerance)
// and to 1e-12 of the formula; rebar angle in degrees; the concrete defaults (header).
TEST(ConcreteCase, RegistryBuildsTheLaws) {
  const Material c = material_from("type = \"concrete\"\nE = 3.3e10\nfc = 3.8e7\n");
  const auto& cc = std::get<ConcreteSmearedCrack>(c);
  EXPECT_NEAR(cc.ft / (0.3 * std::pow(30.0, 2.0 / 3.0) * 1.0e6), 1.0, 1.0e-12);
  EXPECT_NEAR(cc.ft, 2.9e6, 0.05e6);
  EXPECT_EQ(cc.nu, 0.2);
  EXPECT_EQ(cc.elastic_limit, 0.3);
  EXPECT_EQ(cc.crushing_strain, 0.0035);
  EXPECT_EQ(cc.tension_stiffening, 0.6);
  EXPECT_EQ(cc.tension_strain, 0.002);
  EXPECT_EQ(cc.shear_retention, 0.5);
  const Material r = material_from(
      "type = \"rebar\"\nE = 2.0e11\nfy = 5.0e8\ntangent_modulus = 2.0e9\nangle = 30.0\n");
  const auto& rb = std::get<RebarLayer>(r);
  EXPECT_NEAR(rb.angle, std::numbers::pi / 6.0, 1.0e-15);
  EXPECT_NEAR(rb.H / (2.0e11 * 2.0e9 / (2.0e11 - 2.0e9)), 1.0, 1.0e-14);
  EXPECT_EQ(rb.fy, 5.0e8);
}
