#include "app/run_estimate.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "app/checkpoint_schedule.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/system_info.hpp"
#include "coupling/coupled_case.hpp"
#include "fem/ground_motion_input.hpp"
#include "seismic/ground_motion_input.hpp"

namespace seiche::app {

namespace fs = std::filesystem;

namespace {

// Calibration (bench/RESULTS.md "Run estimates": real runs on the 2-core AMD EPYC VM,
// 2026-12-18, 1 thread, RelWithDebInfo). Peak memory: lines through run_info.json's
// peak_rss_bytes — fluid: dambreak_3d at dp = 40, 20, 15 mm, 18 040 / 93 392 / 194 192
// particles, 26.7 / 49.2 / 79.8 MB: 21.3 MB + 300 bytes/particle (set-up included);
// structure: the 41 334-DOF plate (bench/fem/plate_40k_static.toml), 258.6 MB: 5 740
// bytes/DOF over the same base (assembly and CHOLMOD's factor; the factor's n·log n fill-in
// makes it −3% at 87 846 DOF, and +23% at 2 646 DOF where the base dominates).
constexpr double base_bytes = 21.3e6;
constexpr double fluid_bytes_per_particle = 300.0;
constexpr double structure_bytes_per_dof = 5740.0;
// Output, from the same runs' files: a fluid .vtp frame 73 bytes per particle (fluid and
// boundary alike), a checkpoint 101.5 bytes per particle; a structure .vtu frame 116 bytes per
// node (9-node shells), a checkpoint 234 bytes per node (linear transient), a CSV value about
// 12 bytes (energies.csv: 10.6 on dambreak_3d).
constexpr double vtp_bytes_per_particle = 73.0;
constexpr double checkpoint_bytes_per_particle = 101.5;
constexpr double vtu_bytes_per_node = 116.0;
constexpr double checkpoint_bytes_per_node = 234.0;
// A nonlinear analysis's checkpoint adds the material history: 6.0 KB per element (J2 plate,
// 5 points through the thickness: structure_plate_collapse), 7.7 KB (layered RC slab:
// structure_mcneice_slab).
constexpr double checkpoint_bytes_per_nonlinear_element = 7000.0;
constexpr double csv_bytes_per_value = 12.0;
// Wall time of the fluid: weighted particle-steps (a fluid particle 1, a boundary particle 0.1:
// its density sum only, and most of a tank's walls are dry; bench/RESULTS.md "size scaling")
// at 4.5e5 per second on one thread in 3D and 1.1e6 in 2D (a quarter of the neighbours), the
// threads' speed-up threads^0.8 (1.7x on 2 threads: bench/RESULTS.md). Measured on one thread,
// 2026-12-22 (symplectic, Wendland C2): dambreak_3d to 0.3 s (6 000 fluid, 12 040 boundary,
// 927 steps) 14.7 s, 4.5e5; dambreak_2d to 0.3 s (3 200 + 1 198, 7 967 steps) 24.2 s, 1.09e6;
// the headline's reference resolution (8 192 + 53 780, 16 064 steps, 4 min 33 s on 2 threads,
// 91% fluid) 3.2e5 per thread. A coupled fluid's steps: coupled_fluid_steps. The structure: per
// DOF-step 0.5 µs for a linear transient (17 ms per Newmark step at 41k DOF: bench/RESULTS.md)
// and 66 µs for a static solve or a nonlinear step (2.73 s for the whole 41k-DOF static run; a
// small model's Newton step costs less per DOF: the elastic gate's 378 DOF, 11 µs per DOF-step
// and pass). Within about a factor of 2 on this shared machine.
constexpr double particle_steps_per_second_3d = 4.5e5;
constexpr double particle_steps_per_second_2d = 1.1e6;
constexpr double boundary_particle_weight = 0.1;
// The fluid's CFL step as a coupled run meets it: 95% of the initial one (the short runs' mean
// steps lie 2.5-4.3% under it: bench/RESULTS.md "Run estimates"), so that a coupling step just
// under the initial CFL step counts the two sub-steps it takes once the water moves.
constexpr double cfl_shrink = 0.95;
// Passes of an implicit coupling step (2.7-3.2 on the example cases' summaries).
constexpr double implicit_passes = 3.0;
constexpr double thread_exponent = 0.8;
constexpr double seconds_per_dof_step_linear = 0.5e-6;
constexpr double seconds_per_dof_step_nonlinear = 66e-6;

std::int64_t frames_of(double t_end, double interval) {
  return static_cast<std::int64_t>(std::ceil(t_end / interval - 1e-9)) + 1;  // t = 0 included
}

// Checkpoints on disk at the end: those the schedule writes, at most `keep`.
std::int64_t checkpoints_kept(const CheckpointSettings& c, double t_end, double wall) {
  std::int64_t written = c.at_end ? 1 : 0;
  if (c.interval > 0.0) written += static_cast<std::int64_t>(t_end / c.interval);
  if (c.wall_interval > 0.0) written += static_cast<std::int64_t>(wall / c.wall_interval);
  return std::min<std::int64_t>(written, c.keep);
}

struct RunSettings {
  double t_end, frame_interval, csv_interval;
  bool boundary_frames;
  CheckpointSettings checkpoint;
};

RunSettings run_settings(const config::TableView& root) {
  const config::TableView out = root.table("output");
  return {.t_end = root.table("run").real("t_end"),
          .frame_interval = out.real("frame_interval"),
          .csv_interval = out.real("csv_interval"),
          .boundary_frames = out.boolean("boundary_frames"),
          .checkpoint = checkpoint_settings(root.table("checkpoint"))};
}

double fluid_wall(const RunEstimate& e, int threads) {
  const double per_thread =
      e.fluid->dim == 2 ? particle_steps_per_second_2d : particle_steps_per_second_3d;
  const double rate = per_thread * std::pow(std::max(threads, 1), thread_exponent);
  const double weighted = static_cast<double>(e.fluid->fluid) +
                          boundary_particle_weight * static_cast<double>(e.fluid->boundary);
  return weighted * static_cast<double>(e.fluid_steps) / rate;
}

// A coupled fluid lands on every coupling step dt_s in ceil(dt_s / dt) equal sub-steps
// (coupling/coupler.hpp), an implicit step's passes each again; the note says so.
std::int64_t coupled_fluid_steps(const coupling::CouplingSpec& c, const fem::StructureSpec& st,
                                 double t_end, double dt, std::string& note) {
  const double dt_s = st.analysis.newmark.dt;
  const double coupling_steps = std::ceil(t_end / dt_s - 1e-9);
  const double sub = std::ceil(dt_s / (cfl_shrink * dt) - 1e-9);
  const bool implicit = c.scheme == coupling::Scheme::implicit;
  note = fmt::format(" ({:.0f} coupling steps of {:.0f} sub-step{}{})", coupling_steps, sub,
                     sub > 1.0 ? "s" : "",
                     implicit ? fmt::format(", about {:.0f} passes each", implicit_passes) : "");
  return static_cast<std::int64_t>(coupling_steps * sub * (implicit ? implicit_passes : 1.0));
}

// CSV values per row: energies.csv's 11 columns, and t and a column per probe and gauge.
double fluid_csv_bytes(const sph::FluidSpec& spec, const RunSettings& s) {
  const auto probes = [](std::size_t n) { return n == 0 ? 0.0 : 1.0 + static_cast<double>(n); };
  const double columns =
      11.0 + probes(spec.probes.pressure.size()) + probes(spec.probes.surface.size());
  return static_cast<double>(frames_of(s.t_end, s.csv_interval)) * columns * csv_bytes_per_value;
}

// `steps`: the fluid's steps at its initial dt (coupled_fluid_steps for a coupled fluid).
void add_fluid(const sph::FluidSpec& spec, const RunSettings& s, int threads,
               const std::function<std::int64_t(double dt)>& steps, RunEstimate& e) {
  e.fluid = sph::estimate_fluid(spec);
  const sph::FluidEstimate& f = *e.fluid;
  e.fluid_steps = steps(f.dt);
  e.memory_bytes += fluid_bytes_per_particle * static_cast<double>(f.total());
  e.wall_seconds += fluid_wall(e, threads);
  const double framed = static_cast<double>(s.boundary_frames ? f.total() : f.fluid);
  e.output_bytes +=
      static_cast<double>(frames_of(s.t_end, s.frame_interval)) * framed * vtp_bytes_per_particle +
      fluid_csv_bytes(spec, s) +
      static_cast<double>(checkpoints_kept(s.checkpoint, s.t_end, e.wall_seconds)) *
          checkpoint_bytes_per_particle * static_cast<double>(f.total());
}

// Frames and the checkpoints kept of a structure run (its CSV files left out: a row per step
// of a few nodes' values).
double structure_output(const fem::AnalysisSpec& a, const fem::StructureEstimate& st,
                        const RunSettings& s, double wall) {
  const fem::AnalysisTypeInfo& type = fem::info(a.type);
  std::int64_t frames = 1;
  if (type.time_stepping) frames = frames_of(s.t_end, s.frame_interval);
  if (a.type == fem::AnalysisType::modal) frames = a.modes;
  if (a.type == fem::AnalysisType::nonlinear_static) frames = st.steps / a.frame_every + 1;
  const double kept =
      type.restartable ? static_cast<double>(checkpoints_kept(s.checkpoint, s.t_end, wall)) : 0.0;
  const double history =
      type.nonlinear ? checkpoint_bytes_per_nonlinear_element * st.elements : 0.0;
  const auto nodes = static_cast<double>(st.nodes);
  return nodes * static_cast<double>(frames) * vtu_bytes_per_node +
         kept * (nodes * checkpoint_bytes_per_node + history);
}

void add_structure(const fem::StructureSpec& spec, const RunSettings& s, RunEstimate& e) {
  e.structure = fem::estimate_structure(spec);
  const fem::AnalysisSpec& a = spec.analysis;
  // Static solves and nonlinear steps assemble and factorise; a linear transient substitutes.
  const bool factorises = fem::info(a.type).nonlinear || !fem::info(a.type).time_stepping;
  const auto dofs = static_cast<double>(e.structure->dofs);
  e.memory_bytes += structure_bytes_per_dof * dofs;
  e.wall_seconds += dofs * static_cast<double>(e.structure->steps) *
                    (factorises ? seconds_per_dof_step_nonlinear : seconds_per_dof_step_linear);
  e.output_bytes += structure_output(a, *e.structure, s, e.wall_seconds);
}

}  // namespace

CaseSpecs read_specs(const config::Document& doc) {
  const config::TableView root = doc.root();
  CaseSpecs specs;
  const fs::path dir = fs::path(doc.source()).parent_path();
  if (root.has_table("fluid")) specs.fluid = sph::read_fluid_spec(root);
  fem::refuse_two_ground_motions(root);
  specs.ground =
      seismic::read_ground_motion(root, {.case_dir = dir,
                                         .t_end = root.table("run").real("t_end"),
                                         .dim = specs.fluid ? specs.fluid->params.dim : 3});
  if (specs.fluid) {
    specs.fluid->params.ground = specs.ground;
    sph::check_ground_frame(*specs.fluid);
  }
  if (root.has_table("structure")) {
    specs.structure = fem::read_structure_spec(root, dir);
    if (specs.ground) fem::use_case_ground_motion(*specs.ground, root, *specs.structure);
  }
  if (root.has_table("coupling")) {
    specs.coupling = coupling::read_coupling_spec(root);
    coupling::check_coupling(*specs.coupling, *specs.fluid, *specs.structure);
  }
  if (specs.ground) seismic::log_ground_motion(*specs.ground);
  return specs;
}

RunEstimate estimate_run(const config::Document& doc, const CaseSpecs& specs, int threads) {
  const RunSettings s = run_settings(doc.root());
  RunEstimate e{.memory_bytes = base_bytes};
  if (specs.fluid && specs.coupling) {
    add_fluid(
        coupling::estimated_fluid(*specs.coupling, *specs.fluid), s, threads,
        [&](double dt) {
          return coupled_fluid_steps(*specs.coupling, *specs.structure, s.t_end, dt,
                                     e.fluid_steps_note);
        },
        e);
  } else if (specs.fluid) {
    add_fluid(
        *specs.fluid, s, threads,
        [&](double dt) { return static_cast<std::int64_t>(std::ceil(s.t_end / dt)); }, e);
  }
  if (specs.structure) add_structure(*specs.structure, s, e);
  return e;
}

std::string format_bytes(double bytes) {
  constexpr std::array<const char*, 5> units = {"B", "KiB", "MiB", "GiB", "TiB"};
  std::size_t u = 0;
  while (bytes >= 1024.0 && u + 1 < units.size()) {
    bytes /= 1024.0;
    ++u;
  }
  return fmt::format("{:.3g} {}", bytes, units[u]);
}

std::vector<std::string> describe(const RunEstimate& e) {
  std::vector<std::string> lines;
  if (e.fluid) {
    const sph::FluidEstimate& f = *e.fluid;
    lines.push_back(fmt::format(
        "estimate: {} fluid particles{}, about {} boundary particles ({} layers); dt {:.4g} s, "
        "{} steps{}",
        f.fluid, f.fluid_exact ? "" : " (from the blocks' volume, within about 1%)", f.boundary,
        f.layers, f.dt, e.fluid_steps, e.fluid_steps_note));
  }
  if (e.structure) {
    const fem::StructureEstimate& s = *e.structure;
    lines.push_back(fmt::format(
        "estimate: {}{} nodes, {} elements, {} DOFs, about {:.3g} non-zeros in the factor; {} "
        "steps",
        s.exact ? "" : "about ", s.nodes, s.elements, s.dofs, s.factor_nonzeros, s.steps));
  }
  lines.push_back(fmt::format(
      "estimate: peak memory about {}, output about {}, wall time about {} on this machine",
      format_bytes(e.memory_bytes), format_bytes(e.output_bytes),
      core::format_duration(e.wall_seconds)));
  return lines;
}

namespace {

// Refuses (or with `force` warns about) an estimate over a limit.
void judge(bool over, bool force, const std::string& message) {
  if (!over) return;
  if (!force) throw core::InputError(message + "; --force runs it anyway");
  spdlog::warn("{} (--force: running anyway)", message);
}

// The free space of the disk that will hold `dir` (its nearest existing ancestor); -1: unknown.
double free_space(fs::path dir) {
  std::error_code ec;
  dir = fs::absolute(dir, ec);
  while (!dir.empty() && !fs::exists(dir, ec)) dir = dir.parent_path();
  const fs::space_info info = fs::space(dir, ec);
  return ec ? -1.0 : static_cast<double>(info.available);
}

// The advice for a case over the memory `limit`: the fluid's dp that would fit (particles go
// as dp^-dim), or a coarser mesh.
std::string memory_advice(const RunEstimate& e, double limit) {
  if (!e.fluid) return "use a coarser structure mesh (fewer elements)";
  const double structure = e.structure ? structure_bytes_per_dof * e.structure->dofs : 0.0;
  const double fluid = e.memory_bytes - base_bytes - structure;
  const double room = limit - base_bytes - structure;
  const std::string mesh = e.structure ? ", or a coarser structure mesh" : "";
  if (room <= 0.0) return "use a coarser fluid.dp, a smaller domain or fewer blocks" + mesh;
  return fmt::format(
      "use a coarser fluid.dp (now {:g} m; about {:.2g} m would fit), a smaller domain or fewer "
      "blocks{}",
      e.fluid->dp, e.fluid->dp * std::pow(fluid / room, 1.0 / e.fluid->dim), mesh);
}

}  // namespace

void check_limits(const RunEstimate& e, const fs::path& out_dir, const RunLimits& limits) {
  const bool given = limits.max_memory > 0.0;
  const double memory =
      given ? limits.max_memory : static_cast<double>(core::available_memory_bytes());
  judge(memory > 0.0 && e.memory_bytes > memory, limits.force,
        fmt::format("the case needs about {} of memory (estimated peak), more than {} ({}): {}",
                    format_bytes(e.memory_bytes), given ? "--max-memory" : "the memory available",
                    format_bytes(memory), memory_advice(e, memory)));
  const double space = free_space(out_dir);
  judge(space >= 0.0 && e.output_bytes > space, limits.force,
        fmt::format("the run would write about {} (estimated frames, CSV and checkpoints), more "
                    "than the {} free on the disk of {}: raise [output] frame_interval, set "
                    "boundary_frames = false, lower [checkpoint] keep, use a coarser dp, or "
                    "write elsewhere with -o DIR",
                    format_bytes(e.output_bytes), format_bytes(space), out_dir.string()));
}

}  // namespace seiche::app
