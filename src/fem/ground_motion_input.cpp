#include "fem/ground_motion_input.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/analysis_type.hpp"
#include "seismic/baseline.hpp"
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
  seismic::ReadOptions o;
  o.format = t.string("format");
  o.units = t.has("units") ? t.string("units") : "";
  o.time_column = t.string("time_column");
  o.column = t.string("column");
  o.dt = t.real("dt");
  o.scale = t.real("scale");
  seismic::Record r;
  try {
    r = seismic::read_record(dir / t.string("file"), o);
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

}  // namespace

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
