#include "app/run_checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "core/version.hpp"
#include "io/checkpoint_file.hpp"

namespace seiche::app {

namespace {

// The format written; a reader also takes the earlier ones it can read (their fluid part; 2 and
// 3 added structure parts, which the structure now keeps in checkpoints of the one time loop,
// app/checkpoint_envelope.hpp).
constexpr const char* format_name = "seiche checkpoint 3";
constexpr std::array readable_formats = {"seiche checkpoint 1", "seiche checkpoint 2", format_name};

// The SPS stress as a flat array of 6 values per particle, and back.
std::vector<double> flatten(const std::vector<sph::Sym6>& tau) {
  std::vector<double> flat(6 * tau.size());
  if (!tau.empty()) std::memcpy(flat.data(), tau.data(), flat.size() * sizeof(double));
  return flat;
}

std::vector<sph::Sym6> unflatten(const std::vector<double>& flat) {
  std::vector<sph::Sym6> tau(flat.size() / 6);
  if (!tau.empty()) std::memcpy(tau.data(), flat.data(), 6 * tau.size() * sizeof(double));
  return tau;
}

// The real-valued arrays of the particle state and of the integrator history, by name (one
// list for writing and reading; both structs have x y z vx vy vz rho).
template <class State>
auto kinematic_arrays(State& s) {
  return std::array{std::pair{"x", &s.x},    std::pair{"y", &s.y},   std::pair{"z", &s.z},
                    std::pair{"vx", &s.vx},  std::pair{"vy", &s.vy}, std::pair{"vz", &s.vz},
                    std::pair{"rho", &s.rho}};
}

void write_particles(io::CheckpointWriter& w, const sph::ParticleSet& p) {
  const std::string g = "fluid/particles/";
  for (const auto& [name, values] : kinematic_arrays(p)) w.write(g + name, *values);
  w.write(g + "mass", p.mass);
  w.write(g + "kind", std::span(reinterpret_cast<const std::uint8_t*>(p.kind.data()), p.size()));
  w.write(g + "wall", p.wall);
  w.write(g + "id", p.id);
}

sph::ParticleSet read_particles(const io::CheckpointReader& r) {
  const std::string g = "fluid/particles/";
  sph::ParticleSet p;
  for (const auto& [name, values] : kinematic_arrays(p)) *values = r.doubles(g + name);
  p.mass = r.real(g + "mass");
  for (const std::uint8_t k : r.uint8s(g + "kind")) {
    if (k > 1) throw core::InputError(r.path().string() + ": unknown particle kind (damaged?)");
    p.kind.push_back(static_cast<sph::Kind>(k));
  }
  p.wall = r.int32s(g + "wall");
  p.id = r.int64s(g + "id");
  return p;
}

void write_history(io::CheckpointWriter& w, const sph::SavedState& s) {
  for (const auto& [name, values] : kinematic_arrays(s))
    w.write("fluid/history/" + std::string(name), *values);
}

sph::SavedState read_history(const io::CheckpointReader& r) {
  sph::SavedState s;
  for (const auto& [name, values] : kinematic_arrays(s))
    *values = r.doubles("fluid/history/" + std::string(name));
  return s;
}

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

void write_fluid(io::CheckpointWriter& w, const sph::SolverSnapshot& s) {
  write_particles(w, s.particles);
  write_history(w, s.history);
  w.write("fluid/sps_stress", flatten(s.sps_stress));
  w.write("fluid/time", s.t);
  w.write("fluid/step", static_cast<std::int64_t>(s.step));
  w.write("fluid/lost", static_cast<std::int64_t>(s.lost));
}

sph::SolverSnapshot read_fluid(const io::CheckpointReader& r) {
  sph::SolverSnapshot s;
  s.particles = read_particles(r);
  s.history = read_history(r);
  s.sps_stress = unflatten(r.doubles("fluid/sps_stress"));
  s.t = r.real("fluid/time");
  s.step = static_cast<long>(r.integer("fluid/step"));
  s.lost = static_cast<std::size_t>(r.integer("fluid/lost"));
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
  if (c.fluid) write_fluid(w, *c.fluid);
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
  if (r.has("fluid/particles/x")) c.fluid = read_fluid(r);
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
