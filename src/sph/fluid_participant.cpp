#include "sph/fluid_participant.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "core/error.hpp"
#include "core/time_grid.hpp"
#include "sph/diagnostics.hpp"
#include "sph/fluid_summary.hpp"

namespace seiche::sph {

namespace {

// What save() keeps: the solver's state and the step statistics (not the output counters: what
// was written stays written).
struct FluidSaved final : run::SavedState {
  SolverSnapshot snapshot;
  double dt = 0.0, dt_min = 0.0, dt_max = 0.0;
};

// The particles with a non-finite value or faster than c0.
std::vector<std::size_t> offending_particles(const FluidSolver& solver) {
  const ParticleSet& ps = solver.particles();
  std::vector<std::size_t> bad;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!std::isfinite(ps.x[i] + ps.y[i] + ps.z[i] + ps.vx[i] + ps.vy[i] + ps.vz[i] + ps.rho[i]) ||
        solver.supersonic(i)) {
      bad.push_back(i);
    }
  }
  return bad;
}

}  // namespace

FluidParticipant::FluidParticipant(FluidSetup setup, const FluidRunSpec& spec,
                                   std::filesystem::path out_dir)
    : solver_(std::make_unique<FluidSolver>(setup.params, std::move(setup.particles),
                                            std::move(setup.walls))),
      probes_(std::move(setup.probes)),
      spec_(spec),
      dir_(std::move(out_dir)),
      output_phase_(solver_->timers().phase("output")) {}

// The outputs, new or continued after `resume`, and the fluid's line of the run header.
void FluidParticipant::open_outputs(const run::OutputRecord* resume) {
  histories_ = std::make_unique<FluidHistories>(dir_, probes_, spec_.csv_interval, resume);
  frames_ = std::make_unique<FluidOutput>(dir_, spec_.boundary_frames);
  if (resume) frames_->resume(resume->frame_times);
  started_ = std::chrono::steady_clock::now();
  spdlog::info("{}", describe(*solver_));
}

void FluidParticipant::start() {
  open_outputs(nullptr);
  solver_->sort_by_cell();  // the grids for the initial state's probes
  write_outputs(true);
}

run::StepReport FluidParticipant::advance(double target) {
  const StepInfo info = solver_->step(target);
  counters_.dt = info.dt;
  counters_.dt_min = std::min(counters_.dt_min, info.dt_cfl);
  counters_.dt_max = std::max(counters_.dt_max, info.dt_cfl);
  const auto particles = static_cast<double>(solver_->particles().size());
  const auto interactions = static_cast<double>(info.interactions);
  particle_steps_ += particles;
  interactions_ += interactions;
  return {.dt = info.dt, .particle_steps = particles, .interactions = interactions};
}

void FluidParticipant::write_outputs(bool force) {
  core::ScopedPhase timing(solver_->timers(), output_phase_);
  const double t = solver_->time();
  FluidCounters& c = counters_;
  if (t >= c.next_frame || (force && t > c.last_frame)) {
    frames_->frame(solver_->particles(), solver_->eos(), t);
    c.last_frame = t;
    c.next_frame = core::next_multiple(t, spec_.frame_interval);
  }
  histories_->sample_probes(*solver_);
  if (t >= c.next_row || (force && t > c.last_row)) {
    histories_->energy_row(*solver_, c.dt);
    c.last_row = t;
    c.next_row = core::next_multiple(t, spec_.csv_interval);
  }
}

void FluidParticipant::finish() {
  write_outputs(true);  // the final state is always written (a restart drops it again)
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  log_summary(*solver_, {.dt_min = counters_.dt_min,
                         .dt_max = counters_.dt_max,
                         .particle_steps = particle_steps_,
                         .interactions = interactions_,
                         .wall = wall});
}

run::FailureReport FluidParticipant::failure(const core::NumericalError& /*error*/) {
  const std::vector<std::size_t> bad = offending_particles(*solver_);
  const std::filesystem::path path = dir_ / "error_particles.vtp";
  FluidOutput::write_subset(path, solver_->particles(), solver_->eos(), bad, solver_->time());
  return {.state_is_last_good = false,
          .written = fmt::format("; {} non-finite or supersonic particles written to {}",
                                 bad.size(), path.string()),
          .state = "",
          .advice = "--restart latest --set fluid.time.cfl=<lower>"};
}

std::string FluidParticipant::progress_tail() const {
  const FluidTotals f = fluid_totals(solver_->particles(), solver_->params().gravity);
  return fmt::format("dt {:.3e} s  max|v| {:.3g} m/s  rho {:.1f}..{:.1f}  lost {}", counters_.dt,
                     f.max_speed, f.rho_min, f.rho_max, solver_->lost());
}

std::unique_ptr<run::SavedState> FluidParticipant::save() const {
  auto saved = std::make_unique<FluidSaved>();
  saved->snapshot = solver_->snapshot();
  saved->dt = counters_.dt;
  saved->dt_min = counters_.dt_min;
  saved->dt_max = counters_.dt_max;
  return saved;
}

void FluidParticipant::restore(const run::SavedState& state) {
  const auto* saved = dynamic_cast<const FluidSaved*>(&state);
  if (!saved) throw std::invalid_argument("FluidParticipant::restore: not a fluid's saved state");
  solver_->restore(saved->snapshot);
  counters_.dt = saved->dt;
  counters_.dt_min = saved->dt_min;
  counters_.dt_max = saved->dt_max;
}

void FluidParticipant::write_checkpoint(io::CheckpointWriter& w, const std::string& group) const {
  if (!frames_) throw std::logic_error("FluidParticipant: a checkpoint before start()");
  core::ScopedPhase timing(solver_->timers(), output_phase_);
  write_snapshot(w, group, solver_->snapshot());
  run::OutputRecord record{.frame_times = frames_->frame_times(), .csv_rows = {}};
  histories_->count(record);
  write_counters(w, group + "outputs/", counters_);
  record.write(w, group + "outputs/");
  histories_->write_state(w, group + "outputs/probes/");
}

void FluidParticipant::read_checkpoint(const io::CheckpointReader& r, const std::string& group) {
  if (!r.has(group + "particles/x")) {
    throw core::InputError(r.path().string() + ": no " + group + " group: it holds no fluid state");
  }
  SolverSnapshot snapshot = read_snapshot(r, group);
  const FluidCounters counters = read_counters(r, group + "outputs/");
  const run::OutputRecord record = run::OutputRecord::read(r, group + "outputs/");
  solver_->restore(std::move(snapshot));  // throws InputError where it does not fit the case
  counters_ = counters;
  open_outputs(&record);
  histories_->read_state(r, group + "outputs/probes/");
}

}  // namespace seiche::sph
