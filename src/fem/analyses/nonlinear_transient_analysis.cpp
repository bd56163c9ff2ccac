#include "fem/analyses/nonlinear_transient_analysis.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "fem/structure_diagnostics.hpp"

namespace seiche::fem {

namespace {

struct Saved final : run::SavedState {
  DynamicCheckpoint newmark;
  NonlinearTransientCheckpoint nonlinear;
};

}  // namespace

NonlinearTransient::NonlinearTransient(const StructureSetup& setup)
    : NewmarkAnalysis(setup,
                      {"kinetic [J]", "internal work [J]", "external work [J]", "reaction Fx [N]",
                       "reaction Fy [N]", "reaction Fz [N]", "reaction Mx [N m]",
                       "reaction My [N m]", "reaction Mz [N m]"},
                      &response_),
      response_(setup.assembler, setup.analysis.kinematics),
      newmark_(response_, setup.analysis.newmark, setup.analysis.nonlinear.newton,
               setup.analysis.solver) {}

void NonlinearTransient::take_step(double h) {
  const NonlinearStepReport report = newmark_.step(state_, h);
  iterations_ += report.iterations;
  substeps_ += report.substeps - 1;
}

std::vector<double> NonlinearTransient::energies() const {
  std::vector<double> row = {newmark_.kinetic_energy(state_), newmark_.internal_work(),
                             newmark_.external_work()};
  append_reaction_resultant(setup_, newmark_.reactions(state_), row);
  return row;
}

void NonlinearTransient::write_solver(io::CheckpointWriter& w, const std::string& group) const {
  write_nonlinear_transient(w, group, {newmark_.state(), response_.snapshot()});
}

// The committed history first: restore() names the sizes when the checkpoint is of another
// model (the case file the same, a mesh file changed).
void NonlinearTransient::read_solver(const io::CheckpointReader& r, const std::string& group) {
  const NonlinearTransientCheckpoint saved = read_nonlinear_transient(r, group);
  response_.restore(saved.response);
  newmark_.set_state(saved.solver);
}

// The step failed after its bisections with everything back at the last converged step (unless
// it left non-finite values: nothing converged to keep).
run::FailureReport NonlinearTransient::failure(const core::NumericalError& /*error*/) {
  if (!state_.u.allFinite()) return {.advice = transient_advice};
  return {
      .state_is_last_good = true,
      .written = write_error_elements(setup_, response_, newmark_.failed_dof(), state_.u, state_.t),
      .state = fmt::format("step {}, t = {:.6g} s", step_count(), state_.t),
      .advice = transient_advice};
}

std::string NonlinearTransient::progress_tail() const {
  return fmt::format(
      "{:.1f} Newton iterations per step",
      static_cast<double>(iterations_) / static_cast<double>(std::max(session_steps(), 1L)));
}

std::unique_ptr<run::SavedState> NonlinearTransient::save() const {
  auto saved = std::make_unique<Saved>();
  saved->newmark = saved_newmark();
  saved->nonlinear = {newmark_.state(), response_.snapshot()};
  return saved;
}

// In memory: the tangent solver keeps its symbolic analysis (NonlinearNewmark::set_state).
void NonlinearTransient::restore(const run::SavedState& state) {
  const Saved& saved = dynamic_cast<const Saved&>(state);
  response_.restore(saved.nonlinear.response);
  newmark_.set_state(saved.nonlinear.solver);
  restore_newmark(saved.newmark);
}

void NonlinearTransient::set_external_load(NodalLoadFunction load) {
  newmark_.set_external_load(std::move(load));
}

void NonlinearTransient::log_summary() const {
  spdlog::info(
      "nonlinear transient: {} steps of {} s to t = {:.6g} s, {} Newton iterations, {} "
      "extra substeps from bisections, {} frames",
      step_count(), setup_.analysis.newmark.dt, state_.t, iterations_, substeps_, frames());
}

}  // namespace seiche::fem
