#include "fem/ground_motion_input.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/analysis_type.hpp"
#include "seismic/baseline.hpp"
#include "seismic/ground_motion_input.hpp"
#include "seismic/record_reader.hpp"

namespace seiche::fem {

namespace {

// a_g(t) of a record starting at `start`, with the ground at rest before and after it: a ramp
// to 0 over one sample interval at an end whose acceleration is not 0.
TimeFunction record_history(const seismic::Record& r, double start) {
  TimeFunction f;
  const double h = r.min_step();
  if (r.a.front() != 0.0) f.t.push_back(start - h), f.f.push_back(0.0);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    f.t.push_back(start + r.t[i] - r.t.front());
    f.f.push_back(r.a[i]);
  }
  if (r.a.back() != 0.0) f.t.push_back(f.t.back() + h), f.f.push_back(0.0);
  return f;
}

void log_record(const seismic::Record& r, const Vec3& d, const std::string& baseline,
                double start) {
  const seismic::RecordSummary s = seismic::summarise(r);
  spdlog::info(
      "ground motion {}: {} samples, {:.4g} s from t = {:g} s, direction ({:.3g}, {:.3g}, "
      "{:.3g}), baseline {}: PGA {:.4g} m/s^2 ({:.3g} g) at {:.4g} s, PGV {:.3g} m/s, PGD "
      "{:.3g} m, end velocity {:.3g} m/s",
      r.source, r.t.size(), r.duration(), start, d.x(), d.y(), d.z(), baseline, s.pga,
      s.pga / seismic::standard_gravity, start + s.pga_time - r.t.front(), s.pgv, s.pgd,
      s.end_velocity);
}

GroundMotion read_ground_motion(const config::TableView& t, const std::filesystem::path& dir) {
  seismic::Record r;
  try {
    r = seismic::read_record(dir / t.string("file"), seismic::read_options(t));
  } catch (const core::InputError& e) {
    t.fail("file", e.what());
  }
  const Vec3 d = t.vec3("direction");
  if (!(d.norm() > 0.0)) t.fail("direction", "the direction must not be the zero vector");
  seismic::correct_baseline(r, seismic::baseline_degree(t.string("baseline")));
  const double start = t.real("start_time");
  log_record(r, d.normalized(), t.string("baseline"), start);
  return {d.normalized(), record_history(r, start), r.source};
}

// The highest frequency of an analytic motion [Hz] (a Ricker wavelet's spectrum: negligible
// beyond 3 f_p).
double highest_frequency(const seismic::Shape& shape) {
  if (const auto* h = std::get_if<seismic::Harmonic>(&shape)) return h->frequency;
  if (const auto* s = std::get_if<seismic::SineSweep>(&shape))
    return std::max(s->f_start, s->f_end);
  return 3.0 * std::get<seismic::Ricker>(shape).frequency;
}

TimeFunction sampled_history(const seismic::Component& c, double dt, double t_end,
                             const std::string& where) {
  TimeFunction f;
  if (const auto* r = std::get_if<seismic::SampledMotion>(&c.motion)) {
    f.t = r->times();
    f.f = r->accelerations();
    if (f.f.back() != 0.0) f.t.push_back(f.t.back() + r->min_step()), f.f.push_back(0.0);
    return f;
  }
  const double f_max = highest_frequency(std::get<seismic::AnalyticMotion>(c.motion).shape);
  if (dt > 1.0 / (20.0 * f_max)) {
    spdlog::warn(
        "{}: the structure's dt = {:g} s resolves the {} ground motion ({:g} Hz) with "
        "fewer than 20 steps per period; use dt <= {:g} s",
        where, dt, c.name, f_max, 1.0 / (20.0 * f_max));
  }
  const double h = std::min(0.5 * dt, 0.01 / f_max);
  const auto n = static_cast<std::size_t>(std::ceil((t_end + dt) / h));
  for (std::size_t i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * h;
    f.t.push_back(t);
    f.f.push_back(c.at(t).ddf);
  }
  return f;
}

}  // namespace

void refuse_two_ground_motions(const config::TableView& root) {
  if (!root.has_table("structure") || root.tables("ground_motion").empty()) return;
  const auto own = root.table("structure").tables("ground_motion");
  if (!own.empty()) {
    own.front().fail("file",
                     "the case has a top-level [[ground_motion]] too: one excitation drives every "
                     "participant; move this record into [[ground_motion]] (type = \"record\", "
                     "the same keys) and remove [[structure.ground_motion]]");
  }
}

void use_case_ground_motion(const seismic::GroundMotion& ground, const config::TableView& root,
                            StructureSpec& spec) {
  const auto top = root.tables("ground_motion");
  if (!info(spec.analysis.type).time_stepping) {
    top.front().fail("type",
                     "a ground motion needs a transient structural analysis: set "
                     "[structure.analysis] type = \"transient\" or "
                     "\"nonlinear_transient\"");
  }
  const double dt = spec.analysis.newmark.dt, t_end = spec.analysis.end_time;
  std::vector<GroundMotion> records;  // an analytic motion's samples are finer than dt
  for (std::size_t k = 0; k < ground.components().size(); ++k) {
    const seismic::Component& c = ground.components()[k];
    spec.ground_motions.push_back(
        {c.direction, sampled_history(c, dt, t_end, top[k].where("type")), c.name});
    if (std::holds_alternative<seismic::SampledMotion>(c.motion)) {
      records.push_back(spec.ground_motions.back());
    }
  }
  warn_coarse_steps(dt, records);
  spdlog::info(
      "ground motion: the structure's displacements, velocities and accelerations are relative "
      "to the ground (the supports move with it)");
}

// Ground motions load transient analyses only (checked before any record is read).
std::vector<GroundMotion> read_ground_motions(const config::TableView& s,
                                              const std::filesystem::path& dir,
                                              bool time_stepping) {
  std::vector<GroundMotion> motions;
  const auto tables = s.tables("ground_motion");
  if (tables.empty()) return motions;
  if (!time_stepping) {
    std::vector<std::string> transients;
    for (const AnalysisTypeInfo& i : analysis_types) {
      if (i.time_stepping) transients.push_back("\"" + std::string(i.name) + "\"");
    }
    tables.front().fail("file",
                        "a ground motion needs a transient analysis: set "
                        "[structure.analysis] type = " +
                            core::join(transients, " or "));
  }
  for (const auto& t : tables) motions.push_back(read_ground_motion(t, dir));
  spdlog::info(
      "ground motion: displacements, velocities and accelerations of the results are "
      "relative to the ground (the supports move with it)");
  return motions;
}

// A time step longer than a record's samples skips its peaks (warned).
void warn_coarse_steps(double dt, const std::vector<GroundMotion>& motions) {
  for (const GroundMotion& g : motions) {
    double h = 1e300;
    for (std::size_t i = 1; i < g.acceleration.t.size(); ++i) {
      h = std::min(h, g.acceleration.t[i] - g.acceleration.t[i - 1]);
    }
    if (dt > h * (1.0 + 1e-9)) {
      spdlog::warn(
          "the time step dt = {:g} s is longer than the samples of {} ({:g} s): the "
          "steps read the record at their own times and miss the peaks between them; "
          "use dt <= {:g} s",
          dt, g.name, h, h);
    }
  }
}

}  // namespace seiche::fem
