#pragma once
// The interface of the drivers of the structural analyses behind fem::StructureSolver: the
// participant interface of the one time loop (run/participant.hpp) and the external nodal load
// of a coupling. One driver per analysis (AnalysisType): one_shot_analyses.hpp (linear static,
// modal), linear_transient.hpp, nonlinear_transient_analysis.hpp, static_path.hpp.
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "fem/external_loads.hpp"
#include "fem/transient.hpp"
#include "run/participant.hpp"

namespace seiche::fem {

class StructureAnalysis : public run::Participant {
 public:
  std::string name() const final { return "structure"; }
  // f_x(t) over all DOFs, added to the model's loads (fem/external_loads.hpp); set before
  // start() or read_checkpoint(). Throws core::InputError where the analysis takes none.
  virtual void set_external_load(NodalLoadFunction load) = 0;
  // The current displacements and velocities over all DOFs (time-stepping analyses; the
  // coupler's view of the structure's motion), or null where the analysis has none.
  virtual const DynamicState* dynamic_state() const { return nullptr; }
  // Start at rest in static equilibrium under the loads at t = 0 (Newmark::static_state,
  // NonlinearNewmark::static_state) instead of undeformed; before start(). Throws
  // core::InputError where the analysis cannot.
  // Sub-steps (a coupling's automatic reduction of its step, coupling/coupler.hpp): the next
  // advance() steps dt / 2^level instead of dt (0 <= level <= max_substep_level), never past the
  // end of the current step of dt; step_count(), finished() and the outputs count whole steps.
  // Returns the level set: `level`, or finer where the sub-steps taken so far in the current step
  // end between two sub-steps of dt / 2^level. Time-stepping analyses only (std::logic_error).
  virtual int set_substep_level(int /*level*/) {
    throw std::logic_error("fem: sub-steps of an analysis that does not step in time");
  }
  virtual int substep_level() const { return 0; }
  // Whether it stands at a whole step (no sub-step of the current step taken yet).
  virtual bool at_whole_step() const { return true; }
  virtual void set_static_start() {
    throw core::InputError(
        "a static start under the initial loads needs a transient analysis (type = "
        "\"transient\" or \"nonlinear_transient\")");
  }
};

// How to continue after a nonlinear step or increment that failed after its bisections
// (FailureReport::advice, after "continue from it with ").
inline constexpr const char* transient_advice =
    "`--restart latest --set structure.nonlinear.max_cuts=<more>` (a restart may change max_cuts "
    "and max_iterations of [structure.nonlinear]; a shorter dt needs a new run)";
inline constexpr const char* static_path_advice =
    "`--restart latest` and another max_cuts or max_iterations of [structure.nonlinear] (--set "
    "structure.nonlinear.max_cuts=<more>)";

}  // namespace seiche::fem
