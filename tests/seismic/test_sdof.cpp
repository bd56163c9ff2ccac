// The exact SDOF solution and response spectra: Chopra's El Centro spectral displacements, the
// analytic step response, baseline correction of offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "seismic/baseline.hpp"
#include "seismic/record_reader.hpp"
#include "seismic/sdof.hpp"

using namespace seiche::seismic;

namespace {

Record el_centro() {
  ReadOptions o;
  o.units = "g";
  o.column = "ag_g";
  o.time_column = "t_s";
  return read_record(std::filesystem::path(SEICHE_SOURCE_DIR) / "tests/data/elcentro1940_ns.csv",
                     o);
}

Record constant(double a, double end, double h) {
  Record r;
  for (int i = 0; i * h <= end + 1e-12; ++i) r.t.push_back(i * h), r.a.push_back(a);
  return r;
}

}  // namespace

// Reference: Chopra, Dynamics of Structures (4th ed. 2012), §6.4 and Fig. 6.4.1: the El Centro
// N-S record of Appendix 6, zeta = 2%, D = 2.67 in (Tn = 0.5 s), 5.97 in (1 s), 7.47 in (2 s),
// computed by the same exact piecewise-linear method. Tolerance 0.5%: the values are given to 3
// digits (0.2% at 2.67 in) and Chopra's g = 386 in/s^2 differs from 9.80665 m/s^2 by 0.02%.
TEST(ResponseSpectrum, ElCentroSpectralDisplacementsMatchChopra) {
  const Record r = el_centro();
  const double inch = 0.0254;
  const struct { double period, D_inch; } refs[] = {{0.5, 2.67}, {1.0, 5.97}, {2.0, 7.47}};
  for (const auto& ref : refs) {
    const SpectralOrdinate s = spectral_ordinate(r, ref.period, 0.02);
    EXPECT_NEAR(s.displacement / inch, ref.D_inch, 0.005 * ref.D_inch) << "Tn = " << ref.period;
    std::printf("Tn = %.1f s: D = %.4f in (Chopra %.2f in), peak at %.2f s\n", ref.period,
                s.displacement / inch, ref.D_inch, s.time);
    const double w = 2 * M_PI / ref.period;
    EXPECT_DOUBLE_EQ(s.pseudo_acceleration, w * w * s.displacement);
  }
}

// Reference: the step response of a damped oscillator, u = (p/k) [1 - e^(-zeta w t) (cos wd t +
// zeta / sqrt(1 - zeta^2) sin wd t)] (Chopra eq. 4.7.9), for a_g = -p constant. The recurrence
// is exact for loads linear over each step: agreement to round-off (accumulated over up to 5000
// steps: 1e-10 of the static deflection) for any step size.
TEST(SdofResponse, StepLoadIsExactAtAnyStepSize) {
  const double period = 0.7, zeta = 0.05, p = 2.5, w = 2 * M_PI / period;
  const double wd = w * std::sqrt(1 - zeta * zeta);
  for (double h : {0.001, 0.05, 0.3}) {
    const Record r = constant(-p, 5.0, h);
    const auto u = sdof_displacement(r, period, zeta);
    for (std::size_t i = 0; i < u.size(); ++i) {
      const double t = r.t[i];
      const double exact =
          p / (w * w) *
          (1 - std::exp(-zeta * w * t) *
                   (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
      ASSERT_NEAR(u[i], exact, 1e-10 * p / (w * w)) << "h = " << h << ", t = " << t;
    }
  }
}

// Reference: the undamped response to a harmonic ground acceleration a_g = A sin(W t) from rest,
// u = -A / (w^2 - W^2) (sin W t - (W / w) sin w t) (Chopra eq. 3.1.6). The record samples the
// sine at h = T/400, so the linear interpolation errs by (W h)^2 / 8 ~ 3e-5 relative.
TEST(SdofResponse, HarmonicGroundMotionMatchesTheClosedForm) {
  const double period = 1.0, w = 2 * M_PI / period, W = 0.6 * w, A = 3.0, h = period / 400;
  Record r;
  for (int i = 0; i <= 4000; ++i) r.t.push_back(i * h), r.a.push_back(A * std::sin(W * i * h));
  const auto u = sdof_displacement(r, period, 0.0);
  double peak = 0.0, err = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double t = r.t[i];
    const double exact = -A / (w * w - W * W) * (std::sin(W * t) - W / w * std::sin(w * t));
    peak = std::max(peak, std::abs(exact));
    err = std::max(err, std::abs(u[i] - exact));
  }
  EXPECT_LT(err, 1e-4 * peak);
}

// Reference: the definition of the correction (Boore & Bommer 2005 §4): an offset that is a
// polynomial of the correction's degree integrates exactly over linear segments and is removed
// to round-off.
TEST(Baseline, RemovesConstantAndLinearOffsetsExactly) {
  Record c = constant(0.37, 10.0, 0.01);
  correct_baseline(c, baseline_degree("constant"));
  for (double a : c.a) ASSERT_NEAR(a, 0.0, 1e-12);

  Record l = constant(0.0, 10.0, 0.01);
  for (std::size_t i = 0; i < l.t.size(); ++i) l.a[i] = 0.2 - 0.05 * l.t[i];
  correct_baseline(l, baseline_degree("linear"));
  for (double a : l.a) ASSERT_NEAR(a, 0.0, 1e-12);
}

// An offset of 0.005 g added to El Centro (a velocity drift of 1.5 m/s by its end) is removed:
// the corrected velocity ends near that of the processed record, and the accelerations differ
// from it by the small trend the fit takes from the record itself.
TEST(Baseline, RemovesAnOffsetAddedToElCentro) {
  const Record clean = el_centro();
  Record r = clean;
  for (double& a : r.a) a += 0.005 * standard_gravity;
  EXPECT_GT(std::abs(summarise(r).end_velocity), 1.0);
  correct_baseline(r, baseline_degree("constant"));
  EXPECT_LT(std::abs(summarise(r).end_velocity), 0.02);
  for (std::size_t i = 0; i < r.a.size(); ++i) {
    ASSERT_NEAR(r.a[i], clean.a[i], 0.001 * standard_gravity) << "t = " << r.t[i];
  }
  EXPECT_EQ(baseline_degree("none"), -1);
  EXPECT_THROW(baseline_degree("cubic"), seiche::core::InputError);
}
