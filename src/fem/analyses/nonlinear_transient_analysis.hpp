#pragma once
// The nonlinear transient analysis (Newton-Raphson per HHT-alpha step with bisection,
// fem/nonlinear_transient.hpp) as a participant: structure_energy.csv with the kinetic energy,
// the work of the internal and external forces and the total support reaction (t, kinetic [J],
// internal work [J], external work [J], reaction Fx Fy Fz [N], Mx My Mz [N m] about the origin);
// frames with the material state;
// the checkpoint group adds the solver's state and the committed material history
// (structure/nonlinear/). A step that fails after its bisections leaves the last converged
// state (failure(): state_is_last_good, error_elements.vtu).
#include "fem/analyses/newmark_analysis.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/structure_response.hpp"

namespace seiche::fem {

class NonlinearTransient final : public NewmarkAnalysis {
 public:
  explicit NonlinearTransient(const StructureSetup& setup);

  run::FailureReport failure(const core::NumericalError& error) override;
  std::string progress_tail() const override;
  std::unique_ptr<run::SavedState> save() const override;
  void restore(const run::SavedState& state) override;
  void set_external_load(NodalLoadFunction load) override;
  void set_static_start() override { static_start_ = true; }

 private:
  DynamicState initial_state() override {
    return static_start_ ? newmark_.static_state(0.0) : newmark_.initial_state(0.0);
  }
  void take_step(double h) override;
  std::vector<double> energies() const override;
  void write_solver(io::CheckpointWriter& w, const std::string& group) const override;
  void read_solver(const io::CheckpointReader& r, const std::string& group) override;
  void log_summary() const override;

  StructureResponse response_;
  NonlinearNewmark newmark_;
  long iterations_ = 0, substeps_ = 0;  // Newton iterations, extra substeps (this session)
  bool static_start_ = false;
};

}  // namespace seiche::fem
