// Property tests over every smoothing kernel, in 2D and 3D (docs/architecture.md): normalisation by
// radial quadrature and by lattice sums, zero gradient sum in the interior of a lattice, compact
// support, symmetry, f(r) = (1/r) dW/dr against a central difference of w, and the normalisation
// constants against the published ones.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "sph/kernel.hpp"

namespace {

using seiche::sph::CubicSpline;
using seiche::sph::Gaussian;
using seiche::sph::WendlandC2;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

template <class K, int D>
struct Case {
  using Kernel = K;
  static constexpr int dim = D;
};

template <class C>
class KernelTest : public ::testing::Test {};

using Cases = ::testing::Types<Case<WendlandC2, 2>, Case<WendlandC2, 3>, Case<CubicSpline, 2>,
                               Case<CubicSpline, 3>, Case<Gaussian, 2>, Case<Gaussian, 3>>;

struct CaseNames {
  template <class C>
  static std::string GetName(int) {
    const std::string d = std::to_string(C::dim) + "D";
    if (std::is_same_v<typename C::Kernel, WendlandC2>) return "WendlandC2_" + d;
    if (std::is_same_v<typename C::Kernel, CubicSpline>) return "CubicSpline_" + d;
    return "Gaussian_" + d;
  }
};
TYPED_TEST_SUITE(KernelTest, Cases, CaseNames);

// Smoothing lengths of different binary expansions (h = sqrt(3) * 8.5 mm is the benchmark's);
// for the last three, q = 2h * (1/h) rounds to 2 - 2^-52 (a kernel testing q >= 2 fails there).
const std::array<double, 8> kLengths = {1.0,
                                        0.0147224318643355,
                                        0.37,
                                        3.0e-3 * kPi,
                                        12.5,
                                        0.051232016027704323,
                                        0.0075092053618499074,
                                        0.17659253645544282};

// Surface of the unit sphere in d dimensions (2 pi, 4 pi): dV = S_d r^(d-1) dr.
double sphere_surface(int dim) {
  return dim == 2 ? 2.0 * kPi : 4.0 * kPi;
}

// Composite 8-point Gauss-Legendre quadrature of W(r) S_d r^(d-1) over [0, support] on `panels`
// panels (Abramowitz & Stegun 25.4.29): exact up to rounding for piecewise polynomials of degree
// <= 15 whose breakpoints fall on panel ends.
template <class K>
double radial_integral(const K& k, int dim, int panels) {
  static constexpr std::array<double, 4> x = {0.1834346424956498, 0.5255324099163290,
                                              0.7966664774136267, 0.9602898564975363};
  static constexpr std::array<double, 4> wt = {0.3626837833783620, 0.3137066458778873,
                                               0.2223810344533745, 0.1012285362903763};
  const double len = k.support() / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * len;
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (const double s : {-1.0, 1.0}) {
        const double r = mid + s * x[i] * 0.5 * len;
        sum += wt[i] * 0.5 * len * k.w(r) * std::pow(r, dim - 1);
      }
    }
  }
  return sum * sphere_surface(dim);
}

// Lattice sums at the point `at` (in units of dp) over a square/cubic lattice of spacing dp:
// S = sum_b W(|r_a - r_b|) dp^d and G = sum_b (r_a - r_b) f(r_ab) dp^d, with g_abs the sum of
// |(r_a - r_b) f| dp^d over the lattice (the scale of the rounding in G).
struct LatticeSums {
  double s = 0.0;
  std::array<double, 3> g = {0.0, 0.0, 0.0};
  double g_abs = 0.0;
};

// Sums of W and grad W over a lattice (SPH summation A = sum_b V_b A_b W_ab, Monaghan 1992).
template <class K>
LatticeSums lattice_sums(const K& k, int dim, double dp, std::array<double, 3> at) {
  LatticeSums out;
  const int n = static_cast<int>(std::ceil(k.support() / dp)) + 1;
  const double vol = std::pow(dp, dim);
  const int ny = dim == 3 ? n : 0;
  for (int i = -n; i <= n; ++i) {
    for (int j = -ny; j <= ny; ++j) {
      for (int l = -n; l <= n; ++l) {
        const std::array<double, 3> d = {(at[0] - i) * dp, (at[1] - j) * dp, (at[2] - l) * dp};
        const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        out.s += k.w(r) * vol;
        const double fr = k.f(r) * vol;
        for (int a = 0; a < 3; ++a) out.g[a] += d[a] * fr;
        out.g_abs += r * std::abs(fr);
      }
    }
  }
  return out;
}

// Int W dV = 1 by radial quadrature. Reference: the normalisation itself. Tolerance 64 eps:
// 64 panels x 8 points is exact for the polynomial pieces (degree <= 7 with r^2, breakpoints at
// q = 1 and the support fall on panel ends), and its truncation error for the smooth Gaussian
// (panel width 3h/64) is below 1e-20; what remains is the rounding of ~500 positive terms.
TYPED_TEST(KernelTest, RadialQuadratureIntegratesToOne) {
  constexpr int dim = TypeParam::dim;
  for (const double h : kLengths) {
    const typename TypeParam::Kernel k(dim, h);
    EXPECT_NEAR(radial_integral(k, dim, 64), 1.0, 64 * kEps) << "h = " << h;
  }
}

// sum_b W_ab V_b ~ 1 at a lattice point and half-way between lattice points, h/dp in [1.2, 2].
// Reference: 1. The deviation is the lattice (aliasing) error sum_{k != 0} W^(2 pi k / dp) of
// the Poisson summation formula, not rounding: measured up to 1.8% (Wendland C2 at h/dp = 1.2,
// the kernel's known bias, Dehnen & Aly 2012 sec. 4) and below 0.55% for h/dp >= 1.5; tolerances
// 2.5% and 0.75% leave room above that and still catch a wrong constant or a wrong branch.
TYPED_TEST(KernelTest, LatticeSumIsNearOne) {
  constexpr int dim = TypeParam::dim;
  const double h = 0.0147224318643355;
  for (const double ratio : {1.2, 1.5, std::sqrt(3.0), 2.0}) {
    const typename TypeParam::Kernel k(dim, h);
    const double tol = ratio < 1.5 ? 0.025 : 0.0075;
    for (const double off : {0.0, 0.5}) {
      const auto sums = lattice_sums(k, dim, h / ratio, {off, dim == 3 ? off : 0.0, off});
      EXPECT_NEAR(sums.s, 1.0, tol) << "h/dp = " << ratio << ", offset " << off;
    }
  }
}

// The lattice sum converges to 1 as the lattice is refined (h/dp = 6). Reference: 1. Tolerance:
// the aliasing error decays fast for the C2 polynomial kernels (measured <= 5e-6, tolerance 2e-5)
// but more slowly for the Gaussian, whose slope jumps at 3h (tolerance 2e-3).
TYPED_TEST(KernelTest, LatticeSumConvergesOnFineLattice) {
  constexpr int dim = TypeParam::dim;
  const typename TypeParam::Kernel k(dim, 0.5);
  const bool gaussian = std::is_same_v<typename TypeParam::Kernel, Gaussian>;
  const auto sums = lattice_sums(k, dim, 0.5 / 6.0, {0.0, 0.0, 0.0});
  EXPECT_NEAR(sums.s, 1.0, gaussian ? 2e-3 : 2e-5);
}

// sum_b grad_a W_ab V_b = 0 at an interior lattice point: the terms cancel in +- pairs by
// symmetry. Reference: 0. Tolerance 16 eps times the sum of |terms| (rounding of the partial
// sums; the cancellation itself is exact).
TYPED_TEST(KernelTest, GradientSumVanishesInInterior) {
  constexpr int dim = TypeParam::dim;
  for (const double ratio : {1.2, 1.5, std::sqrt(3.0), 2.0}) {
    const double h = 0.0147224318643355;
    const typename TypeParam::Kernel k(dim, h);
    const auto sums = lattice_sums(k, dim, h / ratio, {0.0, 0.0, 0.0});
    ASSERT_GT(sums.g_abs, 0.0);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(sums.g[a], 0.0, 16 * kEps * sums.g_abs) << "axis " << a << ", h/dp " << ratio;
    }
  }
}

// Compact support: W and f are exactly 0 at support() and beyond, and W > 0 just inside.
TYPED_TEST(KernelTest, CompactSupportIsExact) {
  constexpr int dim = TypeParam::dim;
  const double inf = std::numeric_limits<double>::infinity();
  for (const double h : kLengths) {
    const typename TypeParam::Kernel k(dim, h);
    const double s = k.support();
    for (const double r : {s, std::nextafter(s, inf), s * (1.0 + 4 * kEps), 1.5 * s, 1e3 * s}) {
      EXPECT_EQ(k.w(r), 0.0) << "h = " << h << ", r/support - 1 = " << r / s - 1.0;
      EXPECT_EQ(k.f(r), 0.0) << "h = " << h << ", r/support - 1 = " << r / s - 1.0;
    }
    EXPECT_GT(k.w(s * (1.0 - 1e-4)), 0.0) << "h = " << h;
    EXPECT_LT(k.f(s * (1.0 - 1e-4)), 0.0) << "h = " << h;
  }
}

// Symmetry: W(r_ab) = W(r_ba) and grad_a W_ab = -grad_b W_ba, bitwise (the kernel sees |r|,
// and negating a difference is exact).
TYPED_TEST(KernelTest, PairSymmetry) {
  constexpr int dim = TypeParam::dim;
  const typename TypeParam::Kernel k(dim, 0.37);
  const std::array<double, 3> a = {0.11, 0.2, -0.05};
  for (int t = 0; t < 50; ++t) {
    const std::array<double, 3> b = {0.11 + 0.013 * t, 0.2 - 0.007 * t, -0.05 + 0.011 * t};
    std::array<double, 3> dab{}, dba{};
    for (int c = 0; c < 3; ++c) dab[c] = a[c] - b[c], dba[c] = b[c] - a[c];
    const double rab = std::sqrt(dab[0] * dab[0] + dab[1] * dab[1] + dab[2] * dab[2]);
    const double rba = std::sqrt(dba[0] * dba[0] + dba[1] * dba[1] + dba[2] * dba[2]);
    EXPECT_EQ(k.w(rab), k.w(rba));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(dab[c] * k.f(rab), -(dba[c] * k.f(rba)));
  }
}

// f(r) r = dW/dr against the central difference (w(r + d) - w(r - d)) / 2d, d = 1e-5 h, at
// q in (0, support/h). Reference: the difference quotient. Tolerance 1e-8 W(0)/h: truncation
// d^2/6 |W'''| ~ 2e-11 W(0)/h plus rounding eps W(0)/d ~ 2e-11 W(0)/h, with a wide margin; a
// wrong factor or sign is O(W(0)/h). Points within d of the support are skipped.
TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  constexpr int dim = TypeParam::dim;
  for (const double h : kLengths) {
    const typename TypeParam::Kernel k(dim, h);
    const double d = 1e-5 * h;
    const double scale = k.w(0.0) / h;
    for (int i = 1; i < 200; ++i) {
      const double r = k.support() * i / 200.0;
      if (r + d >= k.support()) continue;
      const double fd = (k.w(r + d) - k.w(r - d)) / (2.0 * d);
      EXPECT_NEAR(k.f(r) * r, fd, 1e-8 * scale) << "h = " << h << ", q = " << r / h;
    }
  }
}

// The peak W(0) against the published normalisation constants:
//  cubic spline: 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D (Monaghan & Lattanzio 1985, eq. 2.6);
//  Wendland C2 with support H = 2h: 7 / (pi H^2) in 2D, 21 / (2 pi H^3) in 3D (Wendland 1995;
//    Dehnen & Aly 2012, table 1);
//  Gaussian exp(-(r/hL)^2) / (pi^(d/2) hL^d) (Liu & Liu 2003, eq. 3.5) with hL = sqrt(2) h, i.e.
//    (2 pi h^2)^(-d/2), shifted by its value at 3h, divided by the shifted kernel's mass inside
//    3h: the Gaussian's mass there, 1 - exp(-9/2) (2D, Rayleigh distribution) or
//    erf(3/sqrt 2) - 3 sqrt(2/pi) exp(-9/2) (3D, Maxwell distribution), less the shift times the
//    disc's or ball's measure.
// Tolerance 8 eps relative (a few roundings in each expression).
double published_peak(const WendlandC2&, int dim, double h) {
  const double big_h = 2.0 * h;
  return dim == 2 ? 7.0 / (kPi * big_h * big_h) : 21.0 / (2.0 * kPi * big_h * big_h * big_h);
}
double published_peak(const CubicSpline&, int dim, double h) {
  return dim == 2 ? 10.0 / (7.0 * kPi * h * h) : 1.0 / (kPi * h * h * h);
}
double published_peak(const Gaussian&, int dim, double h) {
  // Liu & Liu's Gaussian with hL = sqrt(2) h, minus its value at 3h, divided by the mass of that
  // shifted kernel inside 3h (mass of the Gaussian inside the ball minus c times its measure).
  const double hl = std::sqrt(2.0) * h;
  const double c = std::exp(-4.5);
  const double gaussian_mass =
      dim == 2 ? 1.0 - c : std::erf(3.0 / std::sqrt(2.0)) - 3.0 * std::sqrt(2.0 / kPi) * c;
  const double peak = 1.0 / (std::pow(kPi, dim / 2.0) * std::pow(hl, dim));
  const double ball = dim == 2 ? kPi * 9.0 * h * h : 4.0 / 3.0 * kPi * 27.0 * h * h * h;
  return peak * (1.0 - c) / (gaussian_mass - peak * c * ball);
}

TYPED_TEST(KernelTest, PeakMatchesPublishedConstant) {
  constexpr int dim = TypeParam::dim;
  for (const double h : kLengths) {
    const typename TypeParam::Kernel k(dim, h);
    const double ref = published_peak(k, dim, h);
    EXPECT_NEAR(k.w(0.0), ref, 8 * kEps * ref) << "h = " << h;
  }
}

}  // namespace
