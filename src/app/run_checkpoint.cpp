#include "app/run_checkpoint.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "core/version.hpp"
#include "io/checkpoint_file.hpp"

namespace seiche::app {

namespace {

// The format written; a reader also takes the earlier ones it can read. 2 added
// "structure/nonlinear/" (optional: format 1 files are fluid and linear transient checkpoints),
// 3 "structure/static/" (optional too).
constexpr const char* format_name = "seiche checkpoint 3";
constexpr std::array readable_formats = {"seiche checkpoint 1", "seiche checkpoint 2", format_name};

void write_counters(io::CheckpointWriter& w, const OutputCounters& c) {
  w.write("run/next_frame", c.next_frame);
  w.write("run/next_row", c.next_row);
  w.write("run/last_frame", c.last_frame);
  w.write("run/last_row", c.last_row);
  w.write("run/next_checkpoint", c.next_checkpoint);
  w.write("run/dt", c.dt);
  w.write("run/dt_min", c.dt_min);
  w.write("run/dt_max", c.dt_max);
  w.write("run/frame_times", c.frame_times);
  std::vector<std::string> names;
  std::vector<std::int64_t> rows;
  for (const auto& [name, n] : c.csv_rows) names.push_back(name), rows.push_back(n);
  w.attribute("csv_files", core::join(names, "\n"));
  w.write("run/csv_rows", rows);
}

std::map<std::string, std::int64_t> read_csv_rows(const io::CheckpointReader& r) {
  const std::vector<std::string> names = core::split(r.text("csv_files"), '\n');
  const std::vector<std::int64_t> rows = r.int64s("run/csv_rows");
  if (names.size() != rows.size()) {
    throw core::InputError(r.path().string() + ": CSV row counts do not match (damaged?)");
  }
  std::map<std::string, std::int64_t> out;
  for (std::size_t i = 0; i < names.size(); ++i) out[names[i]] = rows[i];
  return out;
}

std::vector<double> to_vector(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Nodal rotations as 9 values per node (column-major), and back.
std::vector<double> flatten(const std::vector<Mat3>& rotations) {
  std::vector<double> flat;
  flat.reserve(9 * rotations.size());
  for (const Mat3& R : rotations) flat.insert(flat.end(), R.data(), R.data() + 9);
  return flat;
}

std::vector<Mat3> unflatten_rotations(const io::CheckpointReader& r, const std::string& name) {
  const std::vector<double> flat = r.doubles(name);
  if (flat.size() % 9 != 0) {
    throw core::InputError(r.path().string() + ": " + name +
                           " is not 9 values per node (damaged?)");
  }
  std::vector<Mat3> rotations(flat.size() / 9);
  for (std::size_t n = 0; n < rotations.size(); ++n) {
    rotations[n] = Eigen::Map<const Mat3>(flat.data() + 9 * n);
  }
  return rotations;
}

// The tangent solver type as a number: 0 CHOLMOD, 1 UMFPACK.
std::int64_t solver_code(fem::LinearSolver::Type t) {
  return t == fem::LinearSolver::Type::umfpack ? 1 : 0;
}

fem::LinearSolver::Type read_solver_code(const io::CheckpointReader& r, const std::string& name) {
  const std::int64_t code = r.integer(name);
  if (code != 0 && code != 1) {
    throw core::InputError(r.path().string() + ": unknown tangent solver (damaged?)");
  }
  return code == 1 ? fem::LinearSolver::Type::umfpack : fem::LinearSolver::Type::cholmod;
}

void write_nonlinear(io::CheckpointWriter& w, const NonlinearStructureSnapshot& s) {
  const std::string g = "structure/nonlinear/";
  w.write(g + "f_int", to_vector(s.solver.f_int));
  w.write(g + "internal_work", s.solver.internal_work);
  w.write(g + "external_work", s.solver.external_work);
  w.write(g + "steps", static_cast<std::int64_t>(s.solver.steps));
  w.write(g + "tangent_solver", solver_code(s.solver.tangent_solver));
  w.write(g + "history", s.response.history);
  w.write(g + "rotations", flatten(s.response.rotations));
}

NonlinearStructureSnapshot read_nonlinear(const io::CheckpointReader& r) {
  const std::string g = "structure/nonlinear/";
  NonlinearStructureSnapshot s;
  s.solver.f_int = to_eigen(r.doubles(g + "f_int"));
  s.solver.internal_work = r.real(g + "internal_work");
  s.solver.external_work = r.real(g + "external_work");
  s.solver.steps = static_cast<long>(r.integer(g + "steps"));
  s.solver.tangent_solver = read_solver_code(r, g + "tangent_solver");
  s.response.history = r.doubles(g + "history");
  s.response.rotations = unflatten_rotations(r, g + "rotations");
  return s;
}

void write_static(io::CheckpointWriter& w, const StaticPathSnapshot& s) {
  const std::string g = "structure/static/";
  w.write(g + "time", s.state.time);
  w.write(g + "load_factor", s.state.load_factor);
  w.write(g + "step", static_cast<std::int64_t>(s.state.step));
  w.write(g + "nominal", s.state.nominal);
  w.write(g + "size", s.state.size);
  w.write(g + "previous", to_vector(s.state.previous));
  w.write(g + "tangent_solver", solver_code(s.state.tangent_solver));
  w.write(g + "reactions", to_vector(s.reactions));
  w.write(g + "history", s.response.history);
  w.write(g + "rotations", flatten(s.response.rotations));
}

StaticPathSnapshot read_static(const io::CheckpointReader& r, const Eigen::VectorXd& u) {
  const std::string g = "structure/static/";
  StaticPathSnapshot s;
  s.state.u = u;
  s.state.time = r.real(g + "time");
  s.state.load_factor = r.real(g + "load_factor");
  s.state.step = static_cast<long>(r.integer(g + "step"));
  s.state.nominal = r.real(g + "nominal");
  s.state.size = r.real(g + "size");
  s.state.previous = to_eigen(r.doubles(g + "previous"));
  s.state.tangent_solver = read_solver_code(r, g + "tangent_solver");
  s.reactions = to_eigen(r.doubles(g + "reactions"));
  s.response.history = r.doubles(g + "history");
  s.response.rotations = unflatten_rotations(r, g + "rotations");
  return s;
}

void write_structure(io::CheckpointWriter& w, const StructureSnapshot& s) {
  w.write("structure/u", to_vector(s.state.u));
  w.write("structure/v", to_vector(s.state.v));
  w.write("structure/a", to_vector(s.state.a));
  w.write("structure/f", to_vector(s.state.f));
  w.write("structure/time", s.state.t);
  w.write("structure/step", static_cast<std::int64_t>(s.step));
  if (s.nonlinear) write_nonlinear(w, *s.nonlinear);
  if (s.static_path) write_static(w, *s.static_path);
}

StructureSnapshot read_structure(const io::CheckpointReader& r) {
  StructureSnapshot s;
  s.state.u = to_eigen(r.doubles("structure/u"));
  s.state.v = to_eigen(r.doubles("structure/v"));
  s.state.a = to_eigen(r.doubles("structure/a"));
  s.state.f = to_eigen(r.doubles("structure/f"));
  s.state.t = r.real("structure/time");
  s.step = static_cast<long>(r.integer("structure/step"));
  if (r.has("structure/nonlinear/f_int")) s.nonlinear = read_nonlinear(r);
  if (r.has("structure/static/load_factor")) s.static_path = read_static(r, s.state.u);
  return s;
}

OutputCounters read_counters(const io::CheckpointReader& r) {
  return {.next_frame = r.real("run/next_frame"),
          .next_row = r.real("run/next_row"),
          .last_frame = r.real("run/last_frame"),
          .last_row = r.real("run/last_row"),
          .next_checkpoint = r.real("run/next_checkpoint"),
          .dt = r.real("run/dt"),
          .dt_min = r.real("run/dt_min"),
          .dt_max = r.real("run/dt_max"),
          .frame_times = r.doubles("run/frame_times"),
          .csv_rows = read_csv_rows(r)};
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& c) {
  io::CheckpointWriter w(path);
  w.attribute("format", format_name);
  w.attribute("seiche_version", code_version());
  w.attribute("case", c.resolved_case);
  w.attribute("input_files", c.input_files);
  if (c.structure) write_structure(w, *c.structure);
  write_counters(w, c.counters);
  w.commit();
}

RunCheckpoint read_checkpoint(const std::filesystem::path& path) {
  const io::CheckpointReader r(path);
  const std::string format = r.text("format");
  if (std::find(readable_formats.begin(), readable_formats.end(), format) ==
      readable_formats.end()) {
    throw core::InputError("checkpoint " + path.string() + " has format \"" + format +
                           "\"; this seiche reads \"" + readable_formats.front() + "\" to \"" +
                           format_name + "\"");
  }
  RunCheckpoint c;
  if (r.has("structure/u")) c.structure = read_structure(r);
  c.counters = read_counters(r);
  c.resolved_case = r.text("case");
  if (r.has_text("input_files")) c.input_files = r.text("input_files");
  c.version = r.text("seiche_version");
  return c;
}

CheckpointSettings checkpoint_settings(const config::TableView& t) {
  return {.interval = t.real("interval"),
          .wall_interval = t.real("wall_interval"),
          .keep = static_cast<int>(t.integer("keep")),
          .at_end = t.boolean("at_end")};
}

std::unique_ptr<io::CsvWriter> open_history(const std::filesystem::path& path,
                                            const std::vector<std::string>& columns,
                                            const RunCheckpoint* restart) {
  if (!restart) return std::make_unique<io::CsvWriter>(path, columns);
  const auto it = restart->counters.csv_rows.find(path.filename().string());
  if (it == restart->counters.csv_rows.end()) {
    throw core::InputError("the checkpoint has no record of " + path.filename().string() +
                           " (written by another kind of run?)");
  }
  return std::make_unique<io::CsvWriter>(path, columns, static_cast<std::size_t>(it->second));
}

}  // namespace seiche::app
