#pragma once
// The structural solver as a participant of the one time loop (run/participant.hpp): builds the
// DOF numbering and the assembler of a StructureCase and the driver of its analysis, picked by
// its AnalysisType (fem/analysis_type.hpp):
//   linear_static, modal   one-shot: advance() solves, finished() after; not restartable
//                          (fem/analyses/one_shot_analyses.hpp);
//   linear_transient       Newmark / HHT-alpha, one fixed step dt per advance()
//                          (fem/analyses/linear_transient.hpp);
//   nonlinear_transient    Newton-Raphson per HHT-alpha step with bisection
//                          (fem/analyses/nonlinear_transient_analysis.hpp);
//   nonlinear_static       one increment of the equilibrium path per advance()
//                          (fem/analyses/static_path.hpp).
// It writes its outputs into the output folder (structure.pvd and frames, the analysis's CSV
// files) and its state into its group of a checkpoint (fem/structure_checkpoint.hpp); save() and
// restore() copy the whole state in memory (the tangent solver's symbolic analysis is kept).
// An external nodal load over all DOFs as a function of time (a coupling's) adds to the model's
// loads (set_external_load; fem/external_loads.hpp).
#include <filesystem>
#include <memory>
#include <string>

#include "fem/case_builder.hpp"
#include "fem/dof_map.hpp"
#include "fem/external_loads.hpp"
#include "fem/structure_setup.hpp"
#include "fem/transient.hpp"
#include "run/participant.hpp"

namespace seiche::fem {

class StructureAnalysis;

class StructureSolver final : public run::Participant {
 public:
  // Logs the model's size. Throws core::InputError (a control DOF the node does not have).
  StructureSolver(StructureCase structure_case, std::filesystem::path out_dir);
  ~StructureSolver() override;
  StructureSolver(const StructureSolver&) = delete;
  StructureSolver& operator=(const StructureSolver&) = delete;

  AnalysisType analysis_type() const;
  const StructureCase& structure_case() const;
  int dof_count() const;
  const DofMap& dofs() const;
  // The current displacements u and velocities v over all DOFs (a coupling's view of the
  // structure's motion); null for analyses that do not step in time (static, modal).
  const DynamicState* dynamic_state() const;
  // f_x(t) over all dof_count() DOFs; before start() or read_checkpoint(). Throws
  // core::InputError where the analysis takes none (modal; path-following static controls).
  void set_external_load(NodalLoadFunction load);
  // Start in static equilibrium under the loads at t = 0 (transients); before start().
  void set_static_start();
  // Further cell data of every frame (fem/structure_setup.hpp); before start().
  void set_frame_cells(FrameCellData cells);
  // Sub-steps of dt / 2^level (time-stepping analyses; fem/analyses/structure_analysis.hpp):
  // the level set (finer than asked where the current step's sub-steps do not align with it).
  int set_substep_level(int level);
  int substep_level() const;
  bool at_whole_step() const;

  std::string name() const override;
  double time() const override;
  long step_count() const override;
  double end_time() const override;
  bool finished() const override;
  double max_step() const override;
  bool restartable() const override;
  void start() override;
  run::StepReport advance(double target) override;
  void write_outputs(bool force) override;
  void finish() override;
  run::FailureReport failure(const core::NumericalError& error) override;
  std::string progress_tail() const override;
  run::ProgressPoint progress() const override;
  std::unique_ptr<run::SavedState> save() const override;
  void restore(const run::SavedState& state) override;
  void write_checkpoint(io::CheckpointWriter& w, const std::string& group) const override;
  void read_checkpoint(const io::CheckpointReader& r, const std::string& group) override;

 private:
  struct Parts;  // the case, its DOF numbering and assembler (fixed addresses)
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<StructureSetup> setup_;
  std::unique_ptr<StructureAnalysis> analysis_;
};

}  // namespace seiche::fem
