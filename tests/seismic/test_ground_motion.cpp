// The ground motion of a case (seismic/ground_motion.hpp): analytic motions against their closed
// forms, the start at rest that the ramp gives, and a sampled record's integrals against the
// exact integrals of the function it samples.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "seismic/ground_motion.hpp"

using namespace seiche;
using namespace seiche::seismic;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = std::numbers::pi;

AnalyticMotion harmonic(double A, double f, double ramp, double duration = INFINITY) {
  return {Harmonic{A, f}, Envelope{ramp, duration}};
}

// Reference: d(t) = -(A / w^2) sin(w t), v = -(A / w) cos(w t), a = A sin(w t) once the ramp is
// over (harmonic.hpp, by differentiation). Tolerance: a few eps times the amplitude (the same
// formulas evaluated in another order).
TEST(GroundMotion, HarmonicIsASineAfterItsRamp) {
  const double A = 0.3, f = 1.7, w = 2.0 * pi * f;
  const AnalyticMotion m = harmonic(A, f, 1.0);
  for (double t : {1.0, 1.3, 2.71, 9.9}) {
    const Scalar3 s = m.at(t);
    EXPECT_NEAR(s.ddf, A * std::sin(w * t), 8 * eps * A) << t;
    EXPECT_NEAR(s.df, -A / w * std::cos(w * t), 8 * eps * A / w) << t;
    EXPECT_NEAR(s.f, -A / (w * w) * std::sin(w * t), 8 * eps * A / (w * w)) << t;
  }
}

// Reference: the cosine ramp r = (1 - cos(pi t / T)) / 2 has r(0) = r'(0) = 0 and D(0) = 0, so
// d = v = a = 0 at t = 0 exactly (envelope.hpp); a motion of finite duration ends at rest.
TEST(GroundMotion, RampedMotionsStartAndEndAtRest) {
  const AnalyticMotion m = harmonic(0.5, 2.0, 0.75, 4.0);
  for (double t : {0.0, 4.0, 5.0}) {
    const Scalar3 s = m.at(t);
    EXPECT_EQ(s.f, 0.0) << t;
    EXPECT_EQ(s.df, 0.0) << t;
    EXPECT_EQ(s.ddf, 0.0) << t;
  }
  // Near t = 0: d = O(t^3), v = O(t^2) (r ~ (pi t / 2T)^2, D ~ -(A / w) t).
  const Scalar3 early = m.at(1e-4);
  EXPECT_LT(std::abs(early.df), 1e-6);
}

// Reference: v = d', a = v' (calculus): a central difference of step k has an error k^2 f''' / 6;
// with k = 1e-5 s and |f'''| <= (2 pi f)^3 A / w^2 the tolerance 1e-7 A is generous, and far below
// any error of a wrong product-rule term (order A k^0).
TEST(GroundMotion, AnalyticDerivativesAreConsistent) {
  const Envelope e{0.8, 6.0};
  const AnalyticMotion motions[] = {{Harmonic{0.4, 1.1}, e},
                                    {SineSweep{0.4, 0.5, 2.0, 6.0}, e},
                                    {Ricker{0.4, 1.5, 2.0}, Envelope{0.8}}};
  const double k = 1e-5;
  for (const AnalyticMotion& m : motions) {
    for (double t : {0.3, 0.79, 1.7, 3.2, 5.5}) {
      const Scalar3 lo = m.at(t - k), mid = m.at(t), hi = m.at(t + k);
      EXPECT_NEAR((hi.f - lo.f) / (2 * k), mid.df, 1e-7 * 0.4) << t;
      EXPECT_NEAR((hi.df - lo.df) / (2 * k), mid.ddf, 1e-6 * 0.4) << t;
    }
  }
}

// Reference: Ricker (1943): a(t0) = A, zero crossings at u = +-1/sqrt(2), i.e. t0 +- 1 / (pi f
// sqrt(2)), and a minimum -2 A exp(-3/2) at u = +-sqrt(3/2). Tolerance: a few eps times A.
TEST(GroundMotion, RickerWavelet) {
  const double A = 2.0, f = 3.0, t0 = 1.0;
  const AnalyticMotion m{Ricker{A, f, t0}, Envelope{0.2}};
  EXPECT_NEAR(m.at(t0).ddf, A, 4 * eps * A);
  const double zero = 1.0 / (pi * f * std::sqrt(2.0));
  EXPECT_NEAR(m.at(t0 + zero).ddf, 0.0, 8 * eps * A);
  EXPECT_NEAR(m.at(t0 - zero).ddf, 0.0, 8 * eps * A);
  EXPECT_NEAR(m.at(t0 + std::sqrt(1.5) / (pi * f)).ddf, -2 * A * std::exp(-1.5), 8 * eps * A);
}

// Reference: a linear sweep has phase phi(t) = 2 pi (f0 t + (f1 - f0) t^2 / (2 T)); a(t) =
// A sin(phi) up to terms of relative size |phi''| / w^2 (sine_sweep.hpp): with f from 0.5 to
// 1.5 Hz over 20 s, phi'' / w^2 <= 2 pi 0.05 / (2 pi 0.5)^2 = 0.032; tolerance 3 of those terms
// (the two of D'' and their product with the slow amplitude change).
TEST(GroundMotion, SineSweepFollowsItsPhase) {
  const double A = 1.0, f0 = 0.5, f1 = 1.5, T = 20.0;
  const AnalyticMotion m{SineSweep{A, f0, f1, T}, Envelope{2.0, T}};
  for (double t : {3.0, 7.7, 12.1, 17.9}) {
    const double phi = 2 * pi * (f0 * t + (f1 - f0) * t * t / (2 * T));
    const double w = 2 * pi * (f0 + (f1 - f0) * t / T);
    const double bound = 3.0 * 2 * pi * (f1 - f0) / T / (w * w) * A;
    EXPECT_NEAR(m.at(t).ddf, A * std::sin(phi), bound) << t;
  }
}

// Reference: the exact integrals of a(t) = A sin(w t) from rest, v = (A / w)(1 - cos w t),
// d = (A / w)(t - sin(w t) / w). The record samples a every h and is linear in between: the
// integrals of the interpolant differ from the exact ones by at most (h^2 / 12) max|a''| t for
// v (trapezoid rule) and the same times t for d; with h = 1e-3 s, w = 2 pi: 4e-5 A t / 12 w^2.
TEST(GroundMotion, RecordIntegratesToVelocityAndDisplacement) {
  const double A = 1.5, w = 2 * pi, h = 1e-3;
  Record r;
  for (int i = 0; i <= 3000; ++i) {
    r.t.push_back(i * h);
    r.a.push_back(A * std::sin(w * i * h));
  }
  const SampledMotion m(r, 0.0, 0.0);
  for (double t : {0.5, 1.2345, 2.9}) {
    const Scalar3 s = m.at(t);
    const double bound = h * h / 12.0 * A * w * w * t;
    EXPECT_NEAR(s.ddf, A * std::sin(w * t), h * h / 8.0 * A * w * w) << t;
    EXPECT_NEAR(s.df, A / w * (1 - std::cos(w * t)), bound) << t;
    EXPECT_NEAR(s.f, A / w * (t - std::sin(w * t) / w), bound * t) << t;
  }
  // After the record (after_end = "zero"): no acceleration, the last velocity kept.
  const Scalar3 end = m.at(3.0), later = m.at(4.0);
  EXPECT_EQ(later.ddf, 0.0);
  EXPECT_DOUBLE_EQ(later.df, end.df);
  EXPECT_NEAR(later.f, end.f + end.df, 1e-12);
}

// Reference: components add as vectors (the ground is one rigid body).
TEST(GroundMotion, ComponentsAddAlongTheirDirections) {
  GroundMotion g;
  g.add({Vec3::UnitX(), harmonic(1.0, 1.0, 0.5), "x"});
  g.add({Vec3::UnitZ(), harmonic(0.5, 2.0, 0.5), "z"});
  const double t = 1.37;
  const Kinematics k = g.at(t);
  EXPECT_NEAR(k.a.x(), std::sin(2 * pi * t), 8 * eps);
  EXPECT_EQ(k.a.y(), 0.0);
  EXPECT_NEAR(k.a.z(), 0.5 * std::sin(4 * pi * t), 8 * eps);
  EXPECT_EQ(g.acceleration(t), k.a);
}

}  // namespace
