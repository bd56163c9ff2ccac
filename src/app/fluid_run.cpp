#include "app/fluid_run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "app/fluid_output.hpp"
#include "app/input_files.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/stop_signal.hpp"
#include "core/system_info.hpp"
#include "io/checkpoint_store.hpp"
#include "io/csv_writer.hpp"
#include "sph/diagnostics.hpp"
#include "sph/force_pass.hpp"
#include "sph/probes.hpp"
#include "sph/setup.hpp"

namespace seiche::app {

namespace {

std::vector<std::string> energy_columns() {
  return {"t [s]",
          "kinetic [J]",
          "potential [J]",
          "total [J]",
          "fluid_mass [kg]",
          "max_speed [m/s]",
          "rho_min [kg/m^3]",
          "rho_max [kg/m^3]",
          "fluid_particles [-]",
          "lost_particles [-]",
          "dt [s]"};
}

std::vector<std::string> probe_columns(const std::vector<Vec3>& points) {
  std::vector<std::string> c = {"t [s]"};
  for (std::size_t i = 0; i < points.size(); ++i) {
    c.push_back(fmt::format("p{}@({:g} {:g} {:g}) [Pa]", i + 1, points[i].x(), points[i].y(),
                            points[i].z()));
  }
  return c;
}

std::vector<std::string> gauge_columns(const std::vector<Eigen::Vector2d>& points) {
  std::vector<std::string> c = {"t [s]"};
  for (std::size_t i = 0; i < points.size(); ++i) {
    c.push_back(fmt::format("eta{}@({:g} {:g}) [m]", i + 1, points[i].x(), points[i].y()));
  }
  return c;
}

}  // namespace

struct FluidRun::Impl {
  std::filesystem::path dir;
  double t_end;
  double frame_interval;
  double csv_interval;
  double progress_interval;
  CheckpointSchedule schedule;
  io::CheckpointStore store;
  std::string resolved_case;
  std::string input_files;
  std::unique_ptr<sph::FluidSolver> solver;
  sph::ProbeSpec probes;
  FluidOutput output;
  std::unique_ptr<io::CsvWriter> energies, pressure_csv, surface_csv;
  OutputCounters c;
  std::size_t output_phase = 0;

  Impl(const config::Document& doc, const std::filesystem::path& out, sph::FluidSetup setup,
       const RunCheckpoint* restart)
      : dir(out),
        t_end(doc.root().table("run").real("t_end")),
        frame_interval(doc.root().table("output").real("frame_interval")),
        csv_interval(doc.root().table("output").real("csv_interval")),
        progress_interval(doc.root().table("run").real("progress_interval")),
        schedule(checkpoint_settings(doc.root().table("checkpoint")), restart ? restart->counters.next_checkpoint : -1),
        store(out, schedule.keep()),
        resolved_case(doc.resolved_toml()),
        input_files(input_file_digest(doc)),
        solver(std::make_unique<sph::FluidSolver>(setup.params, std::move(setup.particles),
                                                  std::move(setup.walls))),
        probes(std::move(setup.probes)),
        output(out, doc.root().table("output").boolean("boundary_frames")) {
    if (restart) {
      solver->restore(*restart->fluid);
      c = restart->counters;
      output.resume(c.frame_times);
    }
    energies = open_history(out / "energies.csv", energy_columns(), restart);
    if (!probes.pressure.empty()) {
      pressure_csv =
          open_history(out / "probes_pressure.csv", probe_columns(probes.pressure), restart);
    }
    if (!probes.surface.empty()) {
      surface_csv =
          open_history(out / "probes_surface.csv", gauge_columns(probes.surface), restart);
    }
    output_phase = solver->timers().phase("output");
  }

  void write_rows() {
    const auto& s = *solver;
    const sph::FluidTotals f = sph::fluid_totals(s.particles(), s.params().gravity);
    energies->row({s.time(), f.kinetic, f.potential, f.kinetic + f.potential, f.mass, f.max_speed,
                   f.rho_min, f.rho_max, static_cast<double>(f.fluid_count),
                   static_cast<double>(s.lost()), c.dt});
    if (pressure_csv) {
      std::vector<double> row = {s.time()};
      for (double p : sph::probe_pressures(s, probes.pressure, probes.min_kernel_sum)) {
        row.push_back(p);
      }
      pressure_csv->row(row);
    }
    if (surface_csv) {
      std::vector<double> row = {s.time()};
      for (double h : sph::surface_heights(s, probes.surface)) row.push_back(h);
      surface_csv->row(row);
    }
  }

  // Frames and CSV rows that are due at the solver's current time (`force`: also those not due,
  // unless one was written at this very time).
  void write_due(bool force) {
    core::ScopedPhase timing(solver->timers(), output_phase);
    const double t = solver->time();
    if (t >= c.next_frame || (force && t > c.last_frame)) {
      output.frame(solver->particles(), solver->eos(), t);
      c.last_frame = t;
      c.next_frame = next_multiple(t, frame_interval);
    }
    if (t >= c.next_row || (force && t > c.last_row)) {
      write_rows();
      c.last_row = t;
      c.next_row = next_multiple(t, csv_interval);
    }
  }

  // The first multiple of `interval` after t.
  static double next_multiple(double t, double interval) {
    return (std::floor(t / interval + 1e-9) + 1.0) * interval;
  }

  // Writes a checkpoint of the current state (and of the outputs written so far).
  void checkpoint() {
    core::ScopedPhase timing(solver->timers(), output_phase);
    schedule.written(solver->time());
    c.next_checkpoint = schedule.next();
    c.frame_times = output.frame_times();
    c.csv_rows.clear();
    for (const auto* csv : {energies.get(), pressure_csv.get(), surface_csv.get()}) {
      if (csv) c.csv_rows[csv->path().filename().string()] = static_cast<std::int64_t>(csv->rows());
    }
    const std::filesystem::path path = store.path_for(solver->step_count());
    write_checkpoint(path, {.fluid = solver->snapshot(),
                            .counters = c,
                            .resolved_case = resolved_case,
                            .input_files = input_files});
    store.prune();
    spdlog::info("checkpoint at t = {:.6g} s (step {}): {}", solver->time(), solver->step_count(),
                 path.string());
  }

  std::string progress_tail() const {
    const sph::FluidTotals f = sph::fluid_totals(solver->particles(), solver->params().gravity);
    return fmt::format("dt {:.3e} s  max|v| {:.3g} m/s  rho {:.1f}..{:.1f}  lost {}", c.dt,
                       f.max_speed, f.rho_min, f.rho_max, solver->lost());
  }

  void fail(const core::NumericalError& e) {
    const auto& ps = solver->particles();
    std::vector<std::size_t> bad;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!std::isfinite(ps.x[i] + ps.y[i] + ps.z[i] + ps.vx[i] + ps.vy[i] + ps.vz[i] +
                         ps.rho[i]) ||
          solver->supersonic(i)) {
        bad.push_back(i);
      }
    }
    FluidOutput::write_subset(dir / "error_particles.vtp", ps, solver->eos(), bad, solver->time());
    spdlog::error("{} non-finite or supersonic particles written to {}", bad.size(),
                  (dir / "error_particles.vtp").string());
    const auto saved = io::CheckpointStore::list(dir);
    if (saved.empty()) throw e;
    throw core::NumericalError(std::string(e.what()) + "; the last good checkpoint is " +
                               saved.back().string() +
                               " (continue from it with --restart latest --set "
                               "fluid.time.cfl=<lower>)");
  }
};

FluidRun::FluidRun(const config::Document& doc, const std::filesystem::path& out_dir,
                   const RunCheckpoint* restart)
    : impl_(std::make_unique<Impl>(doc, out_dir, sph::build_fluid(doc.root()), restart)) {}

FluidRun::~FluidRun() = default;

const sph::FluidSolver& FluidRun::solver() const {
  return *impl_->solver;
}

RunTotals FluidRun::run() {
  Impl& m = *impl_;
  core::Progress progress(m.t_end, m.progress_interval);
  RunTotals totals;
  if (m.solver->step_count() == 0) m.write_due(true);
  while (m.solver->time() < m.t_end - 1e-12 && !core::stop_requested()) {
    try {
      const sph::StepInfo info = m.solver->step();
      m.c.dt = info.dt;
      m.c.dt_min = std::min(m.c.dt_min, info.dt);
      m.c.dt_max = std::max(m.c.dt_max, info.dt);
      totals.particle_steps += static_cast<double>(m.solver->particles().size());
      totals.interactions += static_cast<double>(info.interactions);
      ++totals.steps;
    } catch (const core::NumericalError& e) {
      m.fail(e);
    }
    m.write_due(false);
    if (m.schedule.due(m.solver->time())) m.checkpoint();
    if (progress.due())
      progress.report(m.solver->time(), m.solver->step_count(), m.progress_tail());
  }
  progress.done();
  totals.interrupted = core::stop_requested();
  if (m.schedule.at_end() || totals.interrupted) m.checkpoint();
  m.write_due(true);  // the final state is always written (a restart drops it again)
  totals.simulated = m.solver->time();
  totals.wall = progress.elapsed();
  spdlog::info("time step used: min {:.3e} s, max {:.3e} s", m.c.dt_min, m.c.dt_max);
  return totals;
}

std::string describe(const sph::FluidSolver& s) {
  const auto& p = s.params();
  std::size_t fluid = 0;
  for (auto k : s.particles().kind) fluid += k == sph::Kind::fluid ? 1 : 0;
  return fmt::format(
      "fluid: {}D, {} particles ({} fluid, {} boundary in {} walls), dp = {:g} m, h = {:g} m, "
      "kernel {}, c0 = {:.4g} m/s, rho0 = {:g} kg/m^3, integrator {}, CFL {:g}, initial dt "
      "limit {:.3e} s{}, pair loops {}",
      p.dim, s.particles().size(), fluid, s.particles().size() - fluid, s.walls().size(), p.dp, p.h,
      p.kernel, p.c0, p.rho0,
      p.time.integrator == sph::IntegratorType::symplectic            ? "symplectic"
      : p.time.integrator == sph::IntegratorType::predictor_corrector ? "predictor_corrector"
                                                                      : "verlet",
      p.time.cfl, s.initial_dt_limit(),
      p.time.dt_fixed ? fmt::format(", fixed dt {:.3e} s", *p.time.dt_fixed) : std::string(),
      sph::simd_name(sph::best_simd()));
}

}  // namespace seiche::app
