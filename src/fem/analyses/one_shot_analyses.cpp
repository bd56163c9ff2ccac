#include "fem/analyses/one_shot_analyses.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "core/error.hpp"
#include "fem/output.hpp"
#include "fem/structure_diagnostics.hpp"
#include "io/csv_writer.hpp"

namespace seiche::fem {

namespace {

struct SavedStatic final : run::SavedState {
  std::optional<StaticResult> result;
};

template <class Solution>
struct SavedSolution final : run::SavedState {
  std::optional<Solution> solution;
};

}  // namespace

void OneShotAnalysis::write_checkpoint(io::CheckpointWriter&, const std::string&) const {
  throw std::logic_error("a linear static or modal analysis writes no checkpoints");
}

void OneShotAnalysis::read_checkpoint(const io::CheckpointReader&, const std::string&) {
  throw core::InputError(
      "--restart: a linear static or modal analysis writes no checkpoints (only transient and "
      "nonlinear runs do); rerun the case instead");
}

run::StepReport LinearStatic::advance(double /*target*/) {
  result_ = solve_static(setup_.assembler, 0.0, setup_.analysis.solver, external_);
  const StaticResult& s = *result_;
  spdlog::info(
      "static: assembly {:.3f} s, factorisation {:.3f} s, solve {:.3f} s; max |u| = {:.6g} m, "
      "strain energy {:.6g} J",
      s.assembly_s, s.factor_s, s.solve_s, max_translation(setup_, s.u), s.strain_energy);
  return {};
}

// The frame, structure_reactions.csv and the probe row, once solved.
void LinearStatic::write_outputs(bool /*force*/) {
  if (!result_ || written_) return;
  StructureWriter writer(setup_.out_dir);
  writer.write(setup_.model, setup_.dofs, result_->u, 0.0);
  write_reactions(setup_, result_->reactions);
  io::CsvWriter nodes(setup_.out_dir / "structure_nodes.csv", probe_columns(setup_));
  nodes.row(probe_row(setup_, 0.0, result_->u));
  written_ = true;
}

std::unique_ptr<run::SavedState> LinearStatic::save() const {
  auto saved = std::make_unique<SavedStatic>();
  saved->result = result_;
  return saved;
}

void LinearStatic::restore(const run::SavedState& state) {
  result_ = dynamic_cast<const SavedStatic&>(state).result;
}

run::StepReport Modal::advance(double /*target*/) {
  const bool lumped = setup_.analysis.lumped_mass;
  ModalResult modes =
      solve_modal(setup_.assembler, {.modes = setup_.analysis.modes, .lumped_mass = lumped});
  ModalParticipation participation = modal_participation(setup_.assembler, modes, lumped);
  solution_ = Solution{std::move(modes), std::move(participation)};
  return {};
}

// structure_modes.csv and a frame per mode, with a log line per mode and one of the sums.
void Modal::write_outputs(bool /*force*/) {
  if (!solution_ || written_) return;
  const ModalResult& m = solution_->modes;
  const ModalParticipation& p = solution_->participation;
  io::CsvWriter csv(setup_.out_dir / "structure_modes.csv",
                    {"mode", "frequency [Hz]", "period [s]", "gamma_x [kg^0.5]", "gamma_y [kg^0.5]",
                     "gamma_z [kg^0.5]", "mass ratio x [-]", "mass ratio y [-]", "mass ratio z [-]",
                     "sum ratio x [-]", "sum ratio y [-]", "sum ratio z [-]"});
  StructureWriter writer(setup_.out_dir);
  const auto ratio = [&](const Vec3& mass) {
    Vec3 q = Vec3::Zero();
    for (int d = 0; d < 3; ++d) q[d] = p.total_mass[d] > 0.0 ? mass[d] / p.total_mass[d] : 0.0;
    return q;
  };
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < m.frequency.size(); ++i) {
    const Vec3 q = ratio(p.effective_mass[i]);
    sum += q;
    spdlog::info(
        "mode {}: f = {:.6g} Hz (T = {:.4g} s), effective mass x/y/z {:.1f}/{:.1f}/{:.1f} %", i + 1,
        m.frequency[i], 1.0 / m.frequency[i], 100 * q.x(), 100 * q.y(), 100 * q.z());
    const Vec3& g = p.gamma[i];
    csv.row({static_cast<double>(i + 1), m.frequency[i], 1.0 / m.frequency[i], g.x(), g.y(), g.z(),
             q.x(), q.y(), q.z(), sum.x(), sum.y(), sum.z()});
    const Eigen::VectorXd phi = m.modes.col(static_cast<Eigen::Index>(i));
    writer.write(setup_.model, setup_.dofs, phi / std::max(phi.cwiseAbs().maxCoeff(), 1e-300),
                 static_cast<double>(i + 1));  // "time" = mode number; shapes scaled to max 1
  }
  spdlog::info(
      "the {} modes hold {:.1f}/{:.1f}/{:.1f} % of the mass in x/y/z ({:.6g} kg; 90% is the "
      "usual aim of a modal superposition: add modes for a direction below it)",
      m.frequency.size(), 100 * sum.x(), 100 * sum.y(), 100 * sum.z(), p.total_mass.x());
  written_ = true;
}

std::unique_ptr<run::SavedState> Modal::save() const {
  auto saved = std::make_unique<SavedSolution<Solution>>();
  saved->solution = solution_;
  return saved;
}

void Modal::restore(const run::SavedState& state) {
  solution_ = dynamic_cast<const SavedSolution<Solution>&>(state).solution;
}

void Modal::set_external_load(NodalLoadFunction load) {
  if (load) {
    throw core::InputError("a modal analysis takes no external loads (it solves for the modes)");
  }
}

}  // namespace seiche::fem
