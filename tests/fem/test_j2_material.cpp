// J2 (von Mises) plasticity at the material point (fem/materials/j2_plasticity.hpp): uniaxial
// cyclic response against the closed-form bilinear curve, plane-stress yield points and a
// non-proportional path against the 3D return with sigma33 iterated to zero, consistent
// tangents against central differences, trial/commit/revert, and the linear analyses refusing
// the law. Each test states its reference and tolerance.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>

#include "config/document.hpp"
#include "core/error.hpp"
#include "fem/case_builder.hpp"
#include "fem/material_reader.hpp"
#include "fem/materials/material.hpp"
#include "fem/schema.hpp"
#include "material_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Measured deviations go into the test XML (--gtest_output=xml) in scientific notation.
void record(const std::string& key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  ::testing::Test::RecordProperty(key, text);
}
constexpr double E = 200.0e9, nu = 0.3, fy = 240.0e6, H = 2.0e9;  // steel, H = E / 100

J2Plasticity steel(double kinematic_fraction, double h = H) {
  return {.E = E,
          .nu = nu,
          .rho = 7850.0,
          .fy = fy,
          .H_iso = (1.0 - kinematic_fraction) * h,
          .H_kin = kinematic_fraction * h};
}

J2Plasticity multilinear_steel() {
  J2Plasticity m = steel(0.0, 0.0);
  m.curve = {{0.002, 300.0e6}, {0.01, 360.0e6}, {0.05, 370.0e6}};
  return m;
}

// One integration point with its committed / trial history.
struct Point {
  MaterialHistory history;
  Point() { history.add_point(J2Plasticity::history_size); }
  HistoryView view() { return history.view(0); }
};

// Lamina: eps11 given, gamma13 = gamma23 = gamma12 = 0, eps22 by Newton so that sigma22 = 0
// (uniaxial stress). Returns sigma11 and the uniaxial tangent d sigma11 / d eps11.
struct Uniaxial {
  double stress = 0.0;
  double tangent = 0.0;
};

Uniaxial lamina_uniaxial(const J2Plasticity& m, Point& p, double e11, double& e22) {
  Vec5 strain = Vec5::Zero(), s;
  Mat5 D;
  strain[0] = e11;
  for (int it = 0; it < 50; ++it) {
    strain[1] = e22;
    m.lamina_update(strain, p.view(), s, D);
    if (std::abs(s[1]) <= 1.0e-14 * fy) break;
    e22 -= s[1] / D(1, 1);
  }
  return {s[0], D(0, 0) - D(0, 1) * D(1, 0) / D(1, 1)};
}

// Solid: eps11 given, shears zero, eps22 and eps33 by Newton on sigma22 = sigma33 = 0.
Uniaxial solid_uniaxial(const J2Plasticity& m, Point& p, double e11, Eigen::Vector2d& lateral) {
  Vec6 strain = Vec6::Zero(), s;
  Mat6 D;
  strain[0] = e11;
  for (int it = 0; it < 50; ++it) {
    strain.segment<2>(1) = lateral;
    m.solid_update(strain, p.view(), s, D);
    if (s.segment<2>(1).norm() <= 1.0e-14 * fy) break;
    lateral -= D.block<2, 2>(1, 1).inverse() * s.segment<2>(1);
  }
  const Eigen::Matrix2d Dll_inv = D.block<2, 2>(1, 1).inverse();
  return {s[0], D(0, 0) - (D.block<1, 2>(0, 1) * Dll_inv * D.block<2, 1>(1, 0))(0, 0)};
}

// Closed-form uniaxial bilinear response with mixed hardening (linear: the 1D return is exact):
// centre X = H_kin eps_p, radius R = fy + H_iso a, elastic slope E, plastic slope
// E_t = E H / (E + H).
struct Bilinear {
  double H_iso, H_kin;
  double ep = 0.0, a = 0.0, eps_total = 0.0;

  double stress() const { return E * (eps_total - ep); }
  // Moves to strain e; returns the stress where plastic flow starts if it does (NaN otherwise).
  double go(double e) {
    const double trial = E * (e - ep), X = H_kin * ep, R = fy + H_iso * a;
    const double overstress = std::abs(trial - X) - R;
    const double onset = trial > X ? X + R : X - R;
    eps_total = e;
    if (overstress <= 0.0) return std::nan("");
    const double dep = overstress / (E + H_iso + H_kin) * (trial > X ? 1.0 : -1.0);
    ep += dep;
    a += std::abs(dep);
    return onset;
  }
};

using Driver = std::function<Uniaxial(const J2Plasticity&, Point&, double)>;

// Tension to 0.01, compression to -0.01, tension to 0.01, in 8 increments per segment, each
// committed; checks sigma at every increment against the closed form to 1e-10 relative
// (backward Euler of a uniaxial-stress path with linear hardening is exact; the lateral Newton
// stops at |sigma_lateral| <= 1e-14 fy; 1e-10 leaves rounding of ~100 updates a margin).
void cyclic(const J2Plasticity& m, const Driver& drive, double expected_reverse_yield,
            const std::string& what) {
  Point p;
  Bilinear ref{.H_iso = m.H_iso, .H_kin = m.H_kin};
  const double targets[] = {0.01, -0.01, 0.01};
  double e = 0.0, reverse_yield = std::nan(""), worst = 0.0;
  for (int seg = 0; seg < 3; ++seg) {
    const double start = e;
    for (int k = 1; k <= 8; ++k) {
      e = start + (targets[seg] - start) * k / 8.0;
      const double onset = ref.go(e);
      if (seg == 1 && std::isnan(reverse_yield) && !std::isnan(onset)) reverse_yield = onset;
      const Uniaxial u = drive(m, p, e);
      EXPECT_NEAR(u.stress / ref.stress(), 1.0, 1.0e-10) << "segment " << seg << " step " << k;
      worst = std::max(worst, std::abs(u.stress / ref.stress() - 1.0));
      p.history.commit();
    }
  }
  record(what + " max relative stress error", worst);
  EXPECT_NEAR(reverse_yield / expected_reverse_yield, 1.0, 1.0e-12);
  // Elastic just before reverse yield, plastic (slope E_t) just after: the J2 point reverses
  // where the closed form does. Fresh point replayed to the first peak (sigma_max = sigma1).
  Point q;
  Bilinear r2{.H_iso = m.H_iso, .H_kin = m.H_kin};
  r2.go(0.01);
  drive(m, q, 0.01);
  q.history.commit();
  const double sigma1 = r2.stress(), e_rev = 0.01 - (sigma1 - expected_reverse_yield) / E;
  const double Et = E * (m.H_iso + m.H_kin) / (E + m.H_iso + m.H_kin);
  const Uniaxial before = drive(m, q, e_rev + 1.0e-6), after = drive(m, q, e_rev - 1.0e-6);
  EXPECT_NEAR(before.stress / (expected_reverse_yield + E * 1.0e-6), 1.0, 1.0e-10);
  EXPECT_NEAR(after.stress / (expected_reverse_yield - Et * 1.0e-6), 1.0, 1.0e-10);
  EXPECT_NEAR(before.tangent / E, 1.0, 1.0e-12);
  EXPECT_NEAR(after.tangent / Et, 1.0, 1.0e-9);
}

Driver lamina_driver() {
  return [e22 = 0.0](const J2Plasticity& m, Point& p, double e) mutable {
    return lamina_uniaxial(m, p, e, e22);
  };
}
Driver solid_driver() {
  return [lateral = Eigen::Vector2d::Zero().eval()](const J2Plasticity& m, Point& p,
                                                    double e) mutable {
    return solid_uniaxial(m, p, e, lateral);
  };
}

// sigma at the first peak eps = 0.01: fy + E_t (0.01 - fy / E) (bilinear, any mix).
double first_peak() {
  const double Et = E * H / (E + H);
  return fy + Et * (0.01 - fy / E);
}

}  // namespace

// Reference: closed-form bilinear curve; reverse yield at sigma1 - 2 fy (kinematic), -sigma1
// (isotropic), sigma1 - 2 (fy + H_iso eps_p1) (mixed, half and half).
TEST(J2Uniaxial, CyclicKinematic) {
  cyclic(steel(1.0), lamina_driver(), first_peak() - 2.0 * fy, "lamina");
  cyclic(steel(1.0), solid_driver(), first_peak() - 2.0 * fy, "solid");
}

TEST(J2Uniaxial, CyclicIsotropic) {
  cyclic(steel(0.0), lamina_driver(), -first_peak(), "lamina");
  cyclic(steel(0.0), solid_driver(), -first_peak(), "solid");
}

TEST(J2Uniaxial, CyclicMixed) {
  const double ep1 = (first_peak() - fy) / H;  // plastic strain at the first peak
  const double reverse = first_peak() - 2.0 * (fy + 0.5 * H * ep1);
  cyclic(steel(0.5), lamina_driver(), reverse, "lamina");
  cyclic(steel(0.5), solid_driver(), reverse, "solid");
}

namespace {

double von_mises(const Vec5& s) {
  return std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3.0 * s[2] * s[2]);
}

// Proportional lamina strain path eps = t * direction, t = 0 .. t_end in n committed steps.
Vec5 proportional(const J2Plasticity& m, const Vec5& direction, double t_end, int n) {
  Point p;
  Vec5 s;
  Mat5 D;
  for (int k = 1; k <= n; ++k) {
    m.lamina_update(direction * (t_end * k / n), p.view(), s, D);
    p.history.commit();
  }
  return s;
}

}  // namespace

// Plane stress, perfectly plastic: equibiaxial strain yields at eps = fy (1 - nu) / E with
// sigma11 = sigma22 = fy; pure shear at gamma = fy / (sqrt(3) G) with tau = fy / sqrt(3)
// (von Mises ellipse, analytic). Just below: elastic, exactly D eps (1e-14 relative, rounding);
// beyond (2x and 5x the yield strain): on the ellipse and at the analytic point to 1e-12.
TEST(J2PlaneStress, ProportionalPathsHitTheEllipse) {
  const J2Plasticity m = steel(0.0, 0.0);
  const double G = m.shear_modulus();
  Vec5 biaxial = Vec5::Zero(), shear = Vec5::Zero();
  biaxial << 1.0, 1.0, 0.0, 0.0, 0.0;
  shear << 0.0, 0.0, 1.0, 0.0, 0.0;
  const double e_bi = fy * (1.0 - nu) / E, g_y = fy / (std::sqrt(3.0) * G);
  const Vec5 below_bi = proportional(m, biaxial, 0.999 * e_bi, 1);
  EXPECT_NEAR(below_bi[0] / (0.999 * fy), 1.0, 1e-14);
  const Vec5 below_sh = proportional(m, shear, 0.999 * g_y, 1);
  EXPECT_NEAR(below_sh[2] / (0.999 * fy / std::sqrt(3.0)), 1.0, 1e-14);
  for (const double factor : {2.0, 5.0}) {
    const Vec5 bi = proportional(m, biaxial, factor * e_bi, 4);
    EXPECT_NEAR(bi[0] / fy, 1.0, 1e-12);
    EXPECT_NEAR(bi[1] / fy, 1.0, 1e-12);
    const Vec5 sh = proportional(m, shear, factor * g_y, 4);
    EXPECT_NEAR(sh[2] / (fy / std::sqrt(3.0)), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(sh[0]) + std::abs(sh[1]), 0.0, 1e-12 * fy);
    EXPECT_NEAR(von_mises(bi) / fy, 1.0, 1e-12);
    EXPECT_NEAR(von_mises(sh) / fy, 1.0, 1e-12);
  }
  // Uniaxial stress (eps22 free): yields at eps11 = fy / E with sigma11 = fy.
  Point p;
  double e22 = 0.0;
  EXPECT_NEAR(lamina_uniaxial(m, p, 0.999 * fy / E, e22).stress / (0.999 * fy), 1.0, 1e-12);
  p.history.commit();
  EXPECT_NEAR(lamina_uniaxial(m, p, 3.0 * fy / E, e22).stress / fy, 1.0, 1e-12);
}

namespace {

// 3D return with sigma33 = 0 by Newton on eps33 (shears 13, 23 zero): the independent reference
// for the plane-stress return (both are backward Euler of the same J2 model under sigma33 = 0).
Vec6 solid_plane_stress(const J2Plasticity& m, Point& p, const Vec3& in_plane, double& e33) {
  Vec6 strain = Vec6::Zero(), s;
  Mat6 D;
  strain << in_plane[0], in_plane[1], e33, in_plane[2], 0.0, 0.0;
  for (int it = 0; it < 50; ++it) {
    strain[2] = e33;
    m.solid_update(strain, p.view(), s, D);
    if (std::abs(s[2]) <= 1.0e-15 * fy) break;
    e33 -= s[2] / D(2, 2);
  }
  return s;
}

void tension_then_shear(const J2Plasticity& m, const std::string& what) {
  Point lamina, solid;
  double e33 = 0.0;
  const double ey = fy / E, gy = fy / (std::sqrt(3.0) * m.shear_modulus());
  double worst = 0.0;
  for (int k = 1; k <= 30; ++k) {
    // 10 steps of eps11 to 2 ey, then 20 of gamma12 to 4 gy with eps11 held.
    const Vec3 e = k <= 10 ? Vec3(2.0 * ey * k / 10.0, 0.0, 0.0)
                           : Vec3(2.0 * ey, 0.0, 4.0 * gy * (k - 10) / 20.0);
    Vec5 strain = Vec5::Zero(), s;
    strain.head<3>() = e;
    Mat5 D;
    m.lamina_update(strain, lamina.view(), s, D);
    const Vec6 ref = solid_plane_stress(m, solid, e, e33);
    EXPECT_NEAR(s[0], ref[0], 1.0e-9 * fy) << "step " << k;
    EXPECT_NEAR(s[1], ref[1], 1.0e-9 * fy) << "step " << k;
    EXPECT_NEAR(s[2], ref[3], 1.0e-9 * fy) << "step " << k;
    worst = std::max(
        {worst, std::abs(s[0] - ref[0]), std::abs(s[1] - ref[1]), std::abs(s[2] - ref[3])});
    for (int i = 0; i < J2Plasticity::history_size; ++i) {
      const double scale = i >= HistoryLayout::backstress && i < 12 ? fy : ey;
      EXPECT_NEAR(lamina.history.trial[i], solid.history.trial[i], 1.0e-9 * scale)
          << "step " << k << " history " << i;
    }
    lamina.history.commit();
    solid.history.commit();
  }
  EXPECT_GT(lamina.history.committed[HistoryLayout::equivalent_plastic_strain], 2.0 * ey);
  record(what + " max |sigma - sigma_3D| / fy", worst / fy);
}

}  // namespace

// Non-proportional path (tension past yield, then shear at fixed eps11): plane-stress return vs
// the 3D radial return with sigma33 iterated to 0 (|sigma33| <= 1e-15 fy). Same discrete
// equations, so agreement to 1e-9 fy (stress, backstress) and 1e-9 ey (strains) leaves only
// rounding and the two Newton tolerances.
TEST(J2PlaneStress, TensionThenShearMatches3DReturn) {
  tension_then_shear(steel(0.5), "mixed");
  tension_then_shear(steel(0.0, 0.0), "perfectly plastic");
  tension_then_shear(multilinear_steel(), "multilinear");
}

namespace {

// Independent of the return mapping: forward Euler on the plane-stress rate equations (11.7)
// with the continuum consistency condition, gamma = n^T C de / (n^T C n + (2/3) H_kin fbar^2 +
// (4/9) K' K^2), n = P eta, in fine substeps.
struct RateState {
  Vec3 sigma = Vec3::Zero(), b = Vec3::Zero();
  double a = 0.0;
};

void rate_substep(const J2Plasticity& m, RateState& st, const Vec3& de) {
  const Eigen::Matrix3d C = m.elastic_lamina_tangent().topLeftCorner<3, 3>();
  Eigen::Matrix3d P;
  P << 2.0, -1.0, 0.0, -1.0, 2.0, 0.0, 0.0, 0.0, 6.0;
  P /= 3.0;
  const Vec3 trial = st.sigma + C * de, eta_trial = trial - st.b;
  const FlowStress k = m.flow(st.a);
  if (std::sqrt(eta_trial.dot(P * eta_trial)) <= std::sqrt(2.0 / 3.0) * k.stress) {
    st.sigma = trial;
    return;
  }
  const Vec3 eta = st.sigma - st.b, n = P * eta;
  const double f2 = eta.dot(n);
  const double gamma = n.dot(C * de) / (n.dot(C * n) + 2.0 / 3.0 * m.H_kin * f2 +
                                        4.0 / 9.0 * k.slope * k.stress * k.stress);
  st.sigma += C * (de - gamma * n);
  st.b += 2.0 / 3.0 * m.H_kin * gamma * eta;
  st.a += std::sqrt(2.0 / 3.0) * gamma * std::sqrt(f2);
}

// The tension-then-shear path of tension_then_shear, as a strain at path parameter u in [0, 3].
Vec3 path_strain(const J2Plasticity& m, double u) {
  const double ey = fy / E, gy = fy / (std::sqrt(3.0) * m.shear_modulus());
  return u <= 1.0 ? Vec3(2.0 * ey * u, 0.0, 0.0) : Vec3(2.0 * ey, 0.0, 2.0 * gy * (u - 1.0));
}

// Lamina stress after the path in `steps` return-mapping steps, relative to the reference.
double gap_to_rate_integration(const J2Plasticity& m, const RateState& reference, int steps) {
  Point p;
  Vec5 strain = Vec5::Zero(), s;
  Mat5 D;
  for (int k = 1; k <= steps; ++k) {
    strain.head<3>() = path_strain(m, 3.0 * k / steps);
    m.lamina_update(strain, p.view(), s, D);
    p.history.commit();
  }
  EXPECT_NEAR(p.history.committed[HistoryLayout::equivalent_plastic_strain], reference.a,
              1.0e-3 * reference.a);
  return (s.head<3>() - reference.sigma).cwiseAbs().maxCoeff() / fy;
}

}  // namespace

// Reference: forward Euler on the rate equations, 60 000 substeps (changes by < 5e-6 fy at
// 300 000). The return mapping is first order in the step on a non-proportional path: its gap to
// the reference must shrink tenfold from 600 to 6000 steps (ratio 7 .. 13 asked; measured ~10)
// and be below 2e-4 fy at 6000 steps (measured 8e-5 mixed, 1.1e-4 multilinear). A wrong flow
// direction, hardening law or backstress evolution leaves an O(0.1 fy) gap that does not shrink.
TEST(J2PlaneStress, TensionThenShearConvergesToRateIntegration) {
  for (const J2Plasticity& m : {steel(0.5), multilinear_steel()}) {
    RateState reference;
    const int substeps = 60000;
    for (int k = 1; k <= substeps; ++k) {
      rate_substep(m, reference,
                   path_strain(m, 3.0 * k / substeps) - path_strain(m, 3.0 * (k - 1) / substeps));
    }
    const double coarse = gap_to_rate_integration(m, reference, 600);
    const double fine = gap_to_rate_integration(m, reference, 6000);
    EXPECT_LT(fine, 2.0e-4);
    EXPECT_GT(coarse / fine, 7.0);
    EXPECT_LT(coarse / fine, 13.0);
    const std::string what = m.curve.empty() ? "mixed" : "multilinear";
    record(what + ": max |sigma - sigma_rate| / fy, 600 steps", coarse);
    record(what + ": max |sigma - sigma_rate| / fy, 6000 steps", fine);
  }
}

namespace {

using test::tangent_error;

struct TangentCase {
  const char* what;
  J2Plasticity material;
  Vec6 committed_strain;  // loaded (and committed) first, in one step
  Vec6 strain;            // where the tangent is checked
};

double solid_case(const TangentCase& c) {
  Point p;
  Vec6 s;
  Mat6 D;
  c.material.solid_update(c.committed_strain, p.view(), s, D);
  p.history.commit();
  return tangent_error<Vec6, Mat6>(c.strain, [&](const Vec6& e, Vec6& out, Mat6& C) {
    c.material.solid_update(e, p.view(), out, C);
  });
}

// The lamina strain [e11 e22 g12 g13 g23] from the Voigt vector's xx, yy, xy, zx, yz.
Vec5 lamina_part(const Vec6& e) {
  return (Vec5() << e[0], e[1], e[3], e[5], e[4]).finished();
}

double lamina_case(const TangentCase& c) {
  Point p;
  Vec5 s;
  Mat5 D;
  c.material.lamina_update(lamina_part(c.committed_strain), p.view(), s, D);
  p.history.commit();
  return tangent_error<Vec5, Mat5>(lamina_part(c.strain), [&](const Vec5& e, Vec5& out, Mat5& C) {
    c.material.lamina_update(e, p.view(), out, C);
  });
}

Vec6 direction() {
  return (Vec6() << 1.0, -0.3, 0.2, 0.7, -0.4, 0.5).finished();
}

// Scale s of `direction` at which a one-step update from a virgin point ends at equivalent
// plastic strain `target` (bisection on the monotone a(s)), for points near the curve's kinks.
template <class Update>
double scale_for_alpha(double target, const Update& a_of) {
  double lo = 0.0, hi = 1.0;
  while (a_of(hi) < target) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (a_of(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<TangentCase> tangent_cases(bool lamina) {
  const double ey = fy / E;
  const Vec6 d = direction();
  std::vector<TangentCase> cases{
      {"elastic", steel(0.5), Vec6::Zero(), 0.5 * ey * d},
      {"plastic loading, committed plastic", steel(0.5), 3.0 * ey * d, 4.0 * ey * d},
      {"plastic in one large step, isotropic", steel(0.0), Vec6::Zero(), 10.0 * ey * d},
      {"plastic in one large step, kinematic", steel(1.0), Vec6::Zero(), 10.0 * ey * d},
      {"non-proportional, mixed", steel(0.5), 3.0 * ey * d,
       3.0 * ey * d + 2.0 * ey * (Vec6() << -0.2, 0.8, 0.1, -0.5, 0.6, 0.3).finished()},
      {"perfectly plastic", steel(0.0, 0.0), 2.0 * ey * d, 3.0 * ey * d}};
  // Near the kinks at a = 0.002 and 0.01 of the multilinear curve, on both sides (1e-5 away:
  // the FD steps change a by ~1e-8 and never cross).
  const J2Plasticity ml = multilinear_steel();
  for (const double kink : {0.002, 0.01}) {
    for (const double side : {-1.0e-5, 1.0e-5}) {
      const double s = scale_for_alpha(kink + side, [&](double x) {
        Point p;
        Vec6 sig;
        Mat6 C;
        Vec5 sig5;
        Mat5 C5;
        if (lamina) {
          ml.lamina_update(lamina_part(x * d), p.view(), sig5, C5);
        } else {
          ml.solid_update(x * d, p.view(), sig, C);
        }
        return p.history.trial[HistoryLayout::equivalent_plastic_strain];
      });
      cases.push_back({side < 0 ? (kink < 0.005 ? "multilinear, just below a = 0.002"
                                                : "multilinear, just below a = 0.01")
                                : (kink < 0.005 ? "multilinear, just above a = 0.002"
                                                : "multilinear, just above a = 0.01"),
                       ml, Vec6::Zero(), s * d});
    }
  }
  return cases;
}

}  // namespace

// Consistent tangent vs central differences of the stress update: 1e-6 relative to max |C|
// (the FD error estimate above is ~1e-11; 1e-6 is the brief's bound and catches any
// non-consistent (e.g. continuum) tangent, which differs by O(dg) ~ 1e-2 here).
TEST(J2Tangent, SolidMatchesCentralDifferences) {
  for (const TangentCase& c : tangent_cases(false)) {
    const double err = solid_case(c);
    EXPECT_LT(err, 1.0e-6) << c.what;
    record(std::string("solid ") + c.what, err);
  }
}

TEST(J2Tangent, LaminaMatchesCentralDifferences) {
  for (const TangentCase& c : tangent_cases(true)) {
    const double err = lamina_case(c);
    EXPECT_LT(err, 1.0e-6) << c.what;
    record(std::string("lamina ") + c.what, err);
  }
}

namespace {

template <class Vec, class Mat, class Update>
void check_trial_commit_revert(const Vec& loaded, const Vec& further, const Vec& unloaded,
                               const Mat& elastic, const Update& update) {
  Point p;
  Vec s;
  Mat D;
  update(loaded, p.view(), s, D);
  p.history.commit();
  const std::vector<double> committed = p.history.committed;
  Vec s_loaded;
  update(loaded, p.view(), s_loaded, D);
  // A plastic trial step changes the trial history but not the committed one (bitwise).
  update(further, p.view(), s, D);
  test::expect_trial_only_then_revert(p.history, committed);
  Vec s_again;
  update(loaded, p.view(), s_again, D);
  EXPECT_EQ(s_again, s_loaded);  // the reverted point answers as before, bitwise
  // Elastic unloading inside the surface: the elastic tangent exactly, no history change.
  update(unloaded, p.view(), s, D);
  EXPECT_EQ(D, elastic);
  EXPECT_EQ(p.history.trial, p.history.committed);
}

}  // namespace

// Reference: docs/architecture.md trial/commit/revert semantics (exact, bitwise).
TEST(J2History, TrialCommitRevert) {
  const J2Plasticity m = steel(0.5);
  const double ey = fy / E;
  const Vec6 d = direction();
  check_trial_commit_revert<Vec6, Mat6>(
      3.0 * ey * d, 5.0 * ey * d, 2.5 * ey * d, m.elastic_solid_tangent(),
      [&](const Vec6& e, HistoryView h, Vec6& s, Mat6& C) { m.solid_update(e, h, s, C); });
  check_trial_commit_revert<Vec5, Mat5>(
      lamina_part(3.0 * ey * d), lamina_part(5.0 * ey * d), lamina_part(2.5 * ey * d),
      m.elastic_lamina_tangent(),
      [&](const Vec5& e, HistoryView h, Vec5& s, Mat5& C) { m.lamina_update(e, h, s, C); });
}

// Through the Material variant: density, history size, and an empty history view standing for
// a virgin point (what the linear elements pass): elastic tangent at zero strain.
TEST(J2History, VariantAndEmptyView) {
  const Material m = steel(0.5);
  EXPECT_EQ(history_size(m), 13);
  EXPECT_EQ(density(m), 7850.0);
  EXPECT_TRUE(is_nonlinear(m));
  Vec6 s;
  Mat6 D;
  solid_update(m, Vec6::Zero(), {}, s, D);
  EXPECT_EQ(D, steel(0.5).elastic_solid_tangent());
  EXPECT_EQ(D, elastic_part(m).solid_tangent());
}

namespace {

std::string plate_case(const std::string& material, const std::string& analysis) {
  return R"(
[structure.materials.steel]
)" + material +
         R"(
[structure.mesh]
type = "rectangle"
element = "shell9"
lx = 1.0
ly = 1.0
nx = 2
ny = 2
thickness = 0.012
material = "steel"

[[structure.supports]]
set = "xmin"
type = "fixed"

[structure.analysis]
)" + analysis +
         "\n";
}

StructureCase build(const std::string& text) {
  const config::Document doc = config::Document::parse(text, "j2.toml", structure_schema());
  return build_structure(read_structure_spec(doc.root(), "."));
}

}  // namespace

// The linear analyses refuse the nonlinear law by name, unless elastic use is asked for.
TEST(J2Case, LinearAnalysesRefuseUnlessElasticAsked) {
  const std::string j2 =
      "type = \"j2_plasticity\"\nE = 2.0e11\nnu = 0.3\nfy = 2.4e8\n"
      "tangent_modulus = 2.0e9\nkinematic_fraction = 0.5";
  try {
    build(plate_case(j2, "type = \"static\""));
    ADD_FAILURE() << "a j2_plasticity material in a linear analysis was accepted";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("structure.materials.steel"), std::string::npos) << what;
    EXPECT_NE(what.find("nonlinear_static"), std::string::npos) << what;
  }
  const StructureCase c = build(plate_case(j2, "type = \"static\"\nelastic_materials = true"));
  ASSERT_TRUE(std::holds_alternative<LinearElastic>(c.model.materials[0]));
  EXPECT_EQ(std::get<LinearElastic>(c.model.materials[0]).E, 2.0e11);
  // Programmatic models reach the analyses' own check.
  EXPECT_THROW(require_linear_materials({steel(0.0)}, {"steel"}, {0}, "linear static analysis"),
               core::InputError);
  // Bad hardening curves (decreasing eps_p) and J2 keys on a linear_elastic material.
  const std::string ml =
      "type = \"j2_plasticity\"\nE = 2.0e11\nnu = 0.3\nfy = 2.4e8\n"
      "hardening_curve = [[0.01, 3.0e8], [0.005, 3.7e8]]";
  EXPECT_THROW(build(plate_case(ml, "elastic_materials = true")), core::InputError);
  EXPECT_THROW(build(plate_case("E = 2.0e11\nnu = 0.3\nfy = 2.4e8", "")), core::InputError);
}

// make_material: tangent_modulus and kinematic_fraction give H_iso, H_kin (closed form).
TEST(J2Case, HardeningParameters) {
  const config::Document doc = config::Document::parse(
      plate_case("type = \"j2_plasticity\"\nE = 2.0e11\nnu = 0.3\nfy = 2.4e8\n"
                 "tangent_modulus = 2.0e9\nkinematic_fraction = 0.25",
                 "elastic_materials = true"),
      "j2.toml", structure_schema());
  const Material m = read_material(doc.root().table("structure").table("materials").table("steel"));
  const auto& j2 = std::get<J2Plasticity>(m);
  const double Hm = 2.0e11 * 2.0e9 / (2.0e11 - 2.0e9);
  EXPECT_NEAR(j2.H_iso / (0.75 * Hm), 1.0, 1e-15);
  EXPECT_NEAR(j2.H_kin / (0.25 * Hm), 1.0, 1e-15);
  EXPECT_EQ(j2.fy, 2.4e8);
}
