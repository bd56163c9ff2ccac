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
#include "fem/materials/material.hpp"
#include "seismic/ground_motion_input.hpp"

namespace seiche::app {

namespace fs = std::filesystem;

namespace {

// Calibration (bench/RESULTS.md "Run estimates": real runs on the 2-core AMD EPYC VM,
// 2026-12-18, 1 thread, RelWithDebInfo). Peak memory: lines through run_info.json's
// peak_rss_bytes — fluid: dambreak_3d at dp = 40, 20, 15 mm, 18 040 / 93 392 / 194 192
// particles, 26.7 / 49.2 / 79.8 MB: 21.3 MB + 300 bytes/particle (set-up included).
constexpr double base_bytes = 21.3e6;
constexpr double fluid_bytes_per_particle = 300.0;
// The structure (2026-12-22, the same VM, 1 thread): the copies of the stiffness matrix alive
// at the peak (12 bytes a stored non-zero: its value and row index) and the Cholesky factors
// (8 bytes a non-zero, times CHOLMOD's supernodal padding, indices and workspace), both counted
// as fem/structure_estimate.hpp estimates them, fitted by analysis on shell9 plates and hex20 /
// hex27 boxes (bench/RESULTS.md "Run estimates": within 17% from 2 646 to 109 626 DOF):
//   static solve: 3.0 stiffness matrices (K, its free block, CHOLMOD's permuted copy) and 1.6
//     factors' values (hex20 4 347 / 13 143 / 29 427 DOF: +10 / +1 / +6%; hex27 7 803 /
//     24 375: +3 / 0%; shell9 2 646 / 10 086 / 41 334 / 87 846: +17 / +9 / −3 / −3%);
//   linear transient: 7.7 matrices (K, M, their free blocks, the effective matrix, the
//     permuted copies) and 2.7 (two factors: the mass and the effective matrix; hex20 4 347 /
//     13 143 / 29 427: +5 / −2 / +3%; shell9 28 182 / 109 626: 0 / −1%); with a lumped mass 5.5
//     and 1.6 (one factor; shell9 28 182: fit);
//   modal: 4.3 and 1.6 (shell9 28 182: fit); nonlinear static: 4.7 and 1.6 (the J2 plate at
//     14 406 DOF: fit); nonlinear transient: 9.0 and 2.7 (hex20 13 143: +8%, the J2 plate at
//     14 406: −9%), with a lumped mass (not measured) 6.8 and 1.6.
constexpr double bytes_per_matrix_nonzero = 12.0;
constexpr double bytes_per_factor_nonzero = 8.0;
struct StructureMemory {
  double matrices, factors;
};
StructureMemory structure_memory(const fem::AnalysisSpec& a) {
  const bool lumped = a.lumped_mass;
  switch (a.type) {
    case fem::AnalysisType::linear_static:
      return {3.0, 1.6};
    case fem::AnalysisType::modal:
      return {4.3, 1.6};
    case fem::AnalysisType::nonlinear_static:
      return {4.7, 1.6};
    case fem::AnalysisType::linear_transient:
      return lumped ? StructureMemory{5.5, 1.6} : StructureMemory{7.7, 2.7};
    case fem::AnalysisType::nonlinear_transient:
      return lumped ? StructureMemory{6.8, 1.6} : StructureMemory{9.0, 2.7};
  }
  return {9.0, 2.7};
}
// Output, from the same runs' files: a fluid .vtp frame 73 bytes per particle (fluid and
// boundary alike), a checkpoint 101.5 bytes per particle. A structure .vtu frame as the writer
// lays it out (fem/output.cpp, io/vtk_xml.cpp): 72 bytes a node (coordinates, displacement,
// rotation), 105 + 8 per node a cell (connectivity, offset, type and eight cell fields), 40 more
// a cell for a nonlinear analysis's material state and 8 for a coupled structure's fluid
// pressure, and 2 KiB of XML (10 978 B for cantilever_elcentro's 85 nodes and 16 shell9: 0.2%
// under; 1 251 024 B for 9 809 nodes and 2 048 hex20: fit); its line in structure.pvd 74 bytes;
// a structure checkpoint 32 bytes per DOF and 16 KiB (u, v, a and the load, the record of the
// outputs: 903 408 B at 28 182 DOF, 933 320 B at 29 427) plus, for a nonlinear analysis of
// materials with history, 4 900 bytes per element of J2 shells (5 points through the thickness:
// the J2 plate at 24 × 24 shell9, 4.98 KB in a transient's checkpoint, 4.8 in a static path's)
// and 7 200 of layered reinforced concrete (structure_mcneice_slab: 7.7 KB with the file's
// overhead over its 36 elements); bricks not measured (27 points each, against 45). A CSV
// value about 12 bytes (energies.csv: 10.6 on dambreak_3d; a structure's 6.5-7.8 with its zeros
// on cantilever_elcentro: overestimated there).
constexpr double vtp_bytes_per_particle = 73.0;
constexpr double checkpoint_bytes_per_particle = 101.5;
constexpr double vtu_bytes_per_node = 72.0;
constexpr double vtu_bytes_per_cell = 105.0, vtu_bytes_per_cell_node = 8.0;
constexpr double vtu_nonlinear_bytes_per_cell = 40.0, vtu_coupled_bytes_per_cell = 8.0;
constexpr double vtu_header_bytes = 2048.0;
constexpr double pvd_bytes_per_frame = 74.0;
constexpr double checkpoint_bytes_per_dof = 32.0, checkpoint_header_bytes = 16384.0;
constexpr double checkpoint_bytes_per_j2_element = 4900.0;
constexpr double checkpoint_bytes_per_concrete_element = 7200.0;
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

// The material history a nonlinear analysis's checkpoint holds per element: none for elastic
// laws, the layered concrete's where a concrete or rebar law is used, else J2's.
double history_bytes_per_element(const fem::StructureSpec& spec) {
  double bytes = 0.0;
  for (const fem::MaterialSpec& m : spec.materials) {
    if (std::holds_alternative<fem::J2Plasticity>(m.law)) {
      bytes = std::max(bytes, checkpoint_bytes_per_j2_element);
    } else if (fem::is_nonlinear(m.law)) {
      bytes = std::max(bytes, checkpoint_bytes_per_concrete_element);
    }
  }
  return bytes;
}

// The bytes of one of the structure's frames (a .vtu and its .pvd line).
double structure_frame_bytes(const fem::StructureEstimate& st, bool nonlinear, bool coupled) {
  const double cell = vtu_bytes_per_cell + vtu_bytes_per_cell_node * st.nodes_per_element +
                      (nonlinear ? vtu_nonlinear_bytes_per_cell : 0.0) +
                      (coupled ? vtu_coupled_bytes_per_cell : 0.0);
  return vtu_bytes_per_node * static_cast<double>(st.nodes) +
         cell * static_cast<double>(st.elements) + vtu_header_bytes + pvd_bytes_per_frame;
}

// Frames, CSV files and the checkpoints kept of a structure run.
double structure_output(const fem::StructureSpec& spec, const fem::StructureEstimate& st,
                        const RunSettings& s, double wall, bool coupled) {
  const fem::AnalysisSpec& a = spec.analysis;
  const fem::AnalysisTypeInfo& type = fem::info(a.type);
  std::int64_t frames = 1;
  if (type.time_stepping) frames = frames_of(s.t_end, s.frame_interval);
  if (a.type == fem::AnalysisType::modal) frames = a.modes;
  if (a.type == fem::AnalysisType::nonlinear_static) frames = st.steps / a.frame_every + 1;
  const double kept =
      type.restartable ? static_cast<double>(checkpoints_kept(s.checkpoint, s.t_end, wall)) : 0.0;
  const double checkpoint =
      checkpoint_bytes_per_dof * static_cast<double>(st.dofs) + checkpoint_header_bytes +
      (type.nonlinear ? history_bytes_per_element(spec) : 0.0) * static_cast<double>(st.elements);
  return static_cast<double>(frames) * structure_frame_bytes(st, type.nonlinear, coupled) +
         st.csv_values * csv_bytes_per_value + kept * checkpoint;
}

void add_structure(const fem::StructureSpec& spec, const RunSettings& s, bool coupled,
                   RunEstimate& e) {
  e.structure = fem::estimate_structure(spec);
  const fem::AnalysisSpec& a = spec.analysis;
  // Static solves and nonlinear steps assemble and factorise; a linear transient substitutes.
  const bool factorises = fem::info(a.type).nonlinear || !fem::info(a.type).time_stepping;
  const auto dofs = static_cast<double>(e.structure->dofs);
  const StructureMemory m = structure_memory(a);
  e.structure_memory_bytes = m.matrices * bytes_per_matrix_nonzero * e.structure->matrix_nonzeros +
                             m.factors * bytes_per_factor_nonzero * e.structure->factor_nonzeros;
  e.memory_bytes += e.structure_memory_bytes;
  e.wall_seconds += dofs * static_cast<double>(e.structure->steps) *
                    (factorises ? seconds_per_dof_step_nonlinear : seconds_per_dof_step_linear);
  e.output_bytes += structure_output(spec, *e.structure, s, e.wall_seconds, coupled);
}

// The CSV files of the run itself: ground_motion.csv (t and a, v, d of each component, at the
// CSV interval) and a coupled case's coupling.csv (11 columns, a row per CSV interval).
double run_csv_bytes(const CaseSpecs& specs, const RunSettings& s) {
  const auto rows = static_cast<double>(frames_of(s.t_end, s.csv_interval));
  double values = 0.0;
  if (specs.ground)
    values += rows * (1.0 + 3.0 * static_cast<double>(specs.ground->components().size()));
  if (specs.coupling) values += rows * 11.0;
  return values * csv_bytes_per_value;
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
    if (root.has_table("coupling"))
      coupling::refuse_absolute_ground_frame(root.table("fluid"), *specs.fluid);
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
  if (specs.structure) add_structure(*specs.structure, s, specs.coupling.has_value(), e);
  e.output_bytes += run_csv_bytes(specs, s);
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
  const double structure = e.structure_memory_bytes;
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
