#pragma once
// The linear transient analysis (Newmark / HHT-alpha, fem/transient.hpp) as a participant:
// structure_energy.csv with kinetic and strain energy and the total support reaction
// (t, kinetic [J], strain [J], reaction Fx Fy Fz [N], Mx My Mz [N m] about the origin); the rest as NewmarkAnalysis.
#include "fem/analyses/newmark_analysis.hpp"
#include "fem/transient.hpp"

namespace seiche::fem {

class LinearTransient final : public NewmarkAnalysis {
 public:
  explicit LinearTransient(const StructureSetup& setup);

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
  void take_step(double h) override { newmark_.step(state_, h); }
  std::vector<double> energies() const override;
  void write_solver(io::CheckpointWriter&, const std::string&) const override {}
  void read_solver(const io::CheckpointReader&, const std::string&) override {}
  void log_summary() const override;

  Newmark newmark_;
  bool static_start_ = false;
};

}  // namespace seiche::fem
