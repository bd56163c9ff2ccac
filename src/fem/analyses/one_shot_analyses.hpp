#pragma once
// The analyses solved at once (advance() solves, finished() after; no checkpoints):
//   LinearStatic  K u = f (fem/static_analysis.hpp) at t = 0: a frame, structure_reactions.csv
//                 and the probe row of structure_nodes.csv;
//   Modal         the lowest modes (fem/modal.hpp): structure_modes.csv (frequency, period,
//                 participation factors and effective-mass ratios per mode and summed along x,
//                 y, z) and a frame per mode shape (scaled to max 1, its "time" the mode number).
// Their outputs are written by write_outputs() once solved (finish() writes them if not yet).
#include <memory>
#include <optional>

#include "fem/analyses/structure_analysis.hpp"
#include "fem/modal.hpp"
#include "fem/static_analysis.hpp"
#include "fem/structure_setup.hpp"

namespace seiche::fem {

// What the one-shot analyses share: time 0, one step, no checkpoints, no failure to keep.
class OneShotAnalysis : public StructureAnalysis {
 public:
  double time() const override { return 0.0; }
  long step_count() const override { return solved() ? 1 : 0; }
  double end_time() const override { return 0.0; }
  bool finished() const override { return solved(); }
  double max_step() const override { return run::no_step_limit; }
  bool restartable() const override { return false; }
  void start() override {}
  void finish() override { write_outputs(true); }
  run::FailureReport failure(const core::NumericalError&) override { return {}; }
  std::string progress_tail() const override { return ""; }
  // Throws std::logic_error: the analysis has no checkpoints (restartable() is false).
  void write_checkpoint(io::CheckpointWriter& w, const std::string& group) const override;
  // Throws core::InputError (a restart of a linear static or modal analysis).
  void read_checkpoint(const io::CheckpointReader& r, const std::string& group) override;

 protected:
  virtual bool solved() const = 0;
};

class LinearStatic final : public OneShotAnalysis {
 public:
  explicit LinearStatic(const StructureSetup& setup) : setup_(setup) {}
  run::StepReport advance(double target) override;
  void write_outputs(bool force) override;
  std::unique_ptr<run::SavedState> save() const override;
  void restore(const run::SavedState& state) override;
  void set_external_load(NodalLoadFunction load) override { external_ = std::move(load); }

 private:
  bool solved() const override { return result_.has_value(); }
  const StructureSetup& setup_;
  NodalLoadFunction external_;
  std::optional<StaticResult> result_;
  bool written_ = false;
};

class Modal final : public OneShotAnalysis {
 public:
  explicit Modal(const StructureSetup& setup) : setup_(setup) {}
  run::StepReport advance(double target) override;
  void write_outputs(bool force) override;
  std::unique_ptr<run::SavedState> save() const override;
  void restore(const run::SavedState& state) override;
  // Throws core::InputError: the modes take no loads.
  void set_external_load(NodalLoadFunction load) override;

 private:
  struct Solution {
    ModalResult modes;
    ModalParticipation participation;
  };
  bool solved() const override { return solution_.has_value(); }
  const StructureSetup& setup_;
  std::optional<Solution> solution_;
  bool written_ = false;
};

}  // namespace seiche::fem
