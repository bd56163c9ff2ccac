#include "seismic/ground_motion_input.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "seismic/baseline.hpp"
#include "seismic/record_reader.hpp"

namespace seiche::seismic {

ReadOptions read_options(const config::TableView& t) {
  ReadOptions o;
  o.format = t.string("format");
  o.units = t.has("units") ? t.string("units") : "";
  o.time_column = t.string("time_column");
  o.column = t.string("column");
  o.dt = t.real("dt");
  o.scale = t.real("scale");
  return o;
}

namespace {

using config::TableView;

Vec3 read_direction(const TableView& t, int dim) {
  const Vec3 d = t.vec3("direction");
  if (!(d.norm() > 0.0)) t.fail("direction", "the direction must not be the zero vector");
  if (dim == 2 && d.y() != 0.0) {
    t.fail("direction",
           fmt::format("a 2D case lies in the x-z plane: it has no y axis for the component "
                       "({:g}, {:g}, {:g}); set direction = [1.0, 0.0, 0.0] (horizontal) or "
                       "[0.0, 0.0, 1.0] (vertical)",
                       d.x(), d.y(), d.z()));
  }
  return d.normalized();
}

void check_ramp(const TableView& t, const MotionContext& c, bool analytic) {
  const double ramp = t.real("ramp");
  if (ramp > c.t_end) {
    t.fail("ramp", fmt::format("the ramp ({:g} s) is longer than the run ([run] t_end = {:g} s): "
                               "shorten the ramp or run longer",
                               ramp, c.t_end));
  }
  if (analytic && !(ramp > 0.0)) {
    t.fail("ramp",
           "an analytic motion needs a ramp > 0 so that the ground starts at rest (with the "
           "fluid at rest and hydrostatic); e.g. ramp = two periods of the motion");
  }
}

// A harmonic or sweep of finite duration holds its ramp up and its ramp down.
void check_duration(const TableView& t, double duration) {
  const double ramp = t.real("ramp");
  if (duration < 2.0 * ramp) {
    t.fail("duration", fmt::format("the motion ({:g} s) is shorter than its ramps up and down "
                                   "(2 x ramp = {:g} s): lengthen it or shorten the ramp",
                                   duration, 2.0 * ramp));
  }
}

AnalyticMotion read_analytic(const TableView& t, const std::string& type) {
  AnalyticMotion m;
  m.envelope.ramp = t.real("ramp");
  if (type == "harmonic") {
    m.shape = Harmonic{t.real("amplitude"), t.real("frequency")};
    if (t.has("duration")) {
      m.envelope.duration = t.real("duration");
      check_duration(t, m.envelope.duration);
    }
  } else if (type == "sine_sweep") {
    m.shape =
        SineSweep{t.real("amplitude"), t.real("f_start"), t.real("f_end"), t.real("duration")};
    m.envelope.duration = t.real("duration");
    check_duration(t, m.envelope.duration);
  } else {
    m.shape = Ricker{t.real("amplitude"), t.real("frequency"), t.real("peak_time")};
  }
  return m;
}

Record read_file(const TableView& t, const std::filesystem::path& dir) {
  try {
    Record r = read_record(dir / t.string("file"), read_options(t));
    correct_baseline(r, baseline_degree(t.string("baseline")));
    return r;
  } catch (const core::InputError& e) {
    t.fail("file", e.what());
  }
}

SampledMotion read_sampled(const TableView& t, const MotionContext& c, std::string& summary) {
  const Record r = read_file(t, c.case_dir);
  SampledMotion m(r, t.real("start_time"), t.real("ramp"));
  if (m.end_time() < c.t_end) {
    if (t.string("after_end") == "refuse") {
      t.fail("file", fmt::format("the record ends at t = {:g} s, before the run ([run] t_end = "
                                 "{:g} s); shorten the run, or set after_end = \"zero\" (no "
                                 "ground acceleration after the record)",
                                 m.end_time(), c.t_end));
    }
    summary += fmt::format(
        "; it ends at t = {:g} s, before t_end = {:g} s: no ground "
        "acceleration after it (after_end = \"zero\")",
        m.end_time(), c.t_end);
  }
  const double h = r.min_step();
  if (h > coarse_record_step * (1.0 + 1e-9)) {
    spdlog::warn(
        "{}: the record {} is sampled every {:g} s, coarser than {:g} s: it resolves "
        "the ground motion only below {:.3g} Hz (Nyquist, 1 / (2 dt)) and its peaks "
        "between samples are lost; use a record sampled at 0.005-0.02 s",
        t.where("file"), r.source, h, coarse_record_step, 0.5 / h);
  }
  const RecordSummary s = summarise(r);
  summary = fmt::format(
                "{} samples, {:.4g} s from t = {:g} s, baseline {}: PGA {:.4g} m/s^2 "
                "({:.3g} g), PGV {:.3g} m/s, PGD {:.3g} m",
                r.t.size(), r.duration(), t.real("start_time"), t.string("baseline"), s.pga,
                s.pga / standard_gravity, s.pgv, s.pgd) +
            summary;
  return m;
}

Component read_component(const TableView& t, const MotionContext& c) {
  const std::string type = t.string("type");
  Component k;
  k.direction = read_direction(t, c.dim);
  check_ramp(t, c, type != "record");
  if (type == "record") {
    k.motion = read_sampled(t, c, k.summary);
    k.name = t.string("file");
  } else {
    k.motion = read_analytic(t, type);
    k.name = type;
    k.summary = fmt::format("ramp {:g} s", t.real("ramp"));
  }
  return k;
}

}  // namespace

std::shared_ptr<const GroundMotion> read_ground_motion(const TableView& root,
                                                       const MotionContext& c) {
  const auto tables = root.tables("ground_motion");
  if (tables.empty()) return nullptr;
  if (tables.size() > 3) {
    tables[3].fail("type", "at most three ground-motion components (two horizontal, one vertical)");
  }
  auto g = std::make_shared<GroundMotion>();
  for (const TableView& t : tables) g->add(read_component(t, c));
  return g;
}

void log_ground_motion(const GroundMotion& g) {
  for (const Component& k : g.components()) {
    spdlog::info("ground motion: {} along ({:.3g}, {:.3g}, {:.3g}), {}", k.name, k.direction.x(),
                 k.direction.y(), k.direction.z(), k.summary);
  }
}

void write_ground_motion_history(const std::filesystem::path& path, const GroundMotion& g,
                                 double t_end, double interval) {
  std::vector<std::string> columns{"t [s]"};
  for (std::size_t k = 1; k <= g.components().size(); ++k) {
    columns.push_back(fmt::format("a{} [m/s^2]", k));
    columns.push_back(fmt::format("v{} [m/s]", k));
    columns.push_back(fmt::format("d{} [m]", k));
  }
  io::CsvWriter csv(path, columns);
  const auto rows = static_cast<long>(std::floor(t_end / interval * (1.0 + 1e-12)));
  std::vector<double> values;
  for (long i = 0; i <= rows + 1; ++i) {
    const double t = i <= rows ? static_cast<double>(i) * interval : t_end;
    if (i == rows + 1 && t <= static_cast<double>(rows) * interval) break;
    values.assign(1, t);
    for (const Component& k : g.components()) {
      const Scalar3 s = k.at(t);
      values.insert(values.end(), {s.ddf, s.df, s.f});
    }
    csv.row(values);
  }
}

}  // namespace seiche::seismic
