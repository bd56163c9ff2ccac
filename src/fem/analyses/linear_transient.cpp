#include "fem/analyses/linear_transient.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "fem/structure_diagnostics.hpp"

namespace seiche::fem {

namespace {

struct Saved final : run::SavedState {
  DynamicCheckpoint newmark;
};

}  // namespace

LinearTransient::LinearTransient(const StructureSetup& setup)
    : NewmarkAnalysis(
          setup,
          {"kinetic [J]", "strain [J]", "reaction Fx [N]", "reaction Fy [N]", "reaction Fz [N]",
           "reaction Mx [N m]", "reaction My [N m]", "reaction Mz [N m]"},
          nullptr),
      newmark_(setup.assembler, setup.analysis.newmark) {}

std::vector<double> LinearTransient::energies() const {
  std::vector<double> row = {newmark_.kinetic_energy(state_), newmark_.strain_energy(state_)};
  append_reaction_resultant(setup_, newmark_.reactions(state_), row);
  return row;
}

// A linear step fails only with non-finite values: nothing converged to keep.
run::FailureReport LinearTransient::failure(const core::NumericalError& /*error*/) {
  return {.advice = "`--restart latest`"};
}

std::string LinearTransient::progress_tail() const {
  return fmt::format("max |u| {:.3e} m", max_translation(setup_, state_.u));
}

std::unique_ptr<run::SavedState> LinearTransient::save() const {
  auto saved = std::make_unique<Saved>();
  saved->newmark = saved_newmark();
  return saved;
}

void LinearTransient::restore(const run::SavedState& state) {
  restore_newmark(dynamic_cast<const Saved&>(state).newmark);
}

void LinearTransient::set_external_load(NodalLoadFunction load) {
  newmark_.set_external_load(std::move(load));
}

void LinearTransient::log_summary() const {
  spdlog::info("transient: {} steps of {} s to t = {:.6g} s, {} frames", step_count(),
               setup_.analysis.newmark.dt, state_.t, frames());
}

}  // namespace seiche::fem
