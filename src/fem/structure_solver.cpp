#include "fem/structure_solver.hpp"

#include <spdlog/spdlog.h>

#include "fem/analyses/linear_transient.hpp"
#include "fem/analyses/nonlinear_transient_analysis.hpp"
#include "fem/analyses/one_shot_analyses.hpp"
#include "fem/analyses/static_path.hpp"
#include "fem/assembly.hpp"
#include "fem/dof_map.hpp"
#include "fem/structure_setup.hpp"

namespace seiche::fem {

struct StructureSolver::Parts {
  explicit Parts(StructureCase c)
      : structure_case(std::move(c)),
        dofs(number_dofs(structure_case.model)),
        assembler(structure_case.model, dofs) {}
  StructureCase structure_case;
  DofMap dofs;
  Assembler assembler;
};

namespace {

// The driver of the setup's analysis.
std::unique_ptr<StructureAnalysis> make_analysis(const StructureSetup& setup) {
  switch (setup.analysis.type) {
    case AnalysisType::linear_static:
      return std::make_unique<LinearStatic>(setup);
    case AnalysisType::modal:
      return std::make_unique<Modal>(setup);
    case AnalysisType::linear_transient:
      return std::make_unique<LinearTransient>(setup);
    case AnalysisType::nonlinear_transient:
      return std::make_unique<NonlinearTransient>(setup);
    case AnalysisType::nonlinear_static:
      return std::make_unique<StaticPath>(setup);
  }
  throw std::logic_error("fem::make_analysis: an AnalysisType without a driver");
}

}  // namespace

StructureSolver::StructureSolver(StructureCase structure_case, std::filesystem::path out_dir)
    : parts_(std::make_unique<Parts>(std::move(structure_case))) {
  const Model& model = parts_->structure_case.model;
  spdlog::info("structure: {} nodes, {} elements, {} DOFs ({} free), {} assembly colours",
               model.mesh.nodes(), model.mesh.elements(), parts_->dofs.total, parts_->dofs.free,
               parts_->assembler.colours());
  setup_ =
      std::make_unique<StructureSetup>(StructureSetup{.model = model,
                                                      .analysis = parts_->structure_case.analysis,
                                                      .dofs = parts_->dofs,
                                                      .assembler = parts_->assembler,
                                                      .out_dir = std::move(out_dir)});
  analysis_ = make_analysis(*setup_);
}

StructureSolver::~StructureSolver() = default;

AnalysisType StructureSolver::analysis_type() const {
  return parts_->structure_case.analysis.type;
}
const StructureCase& StructureSolver::structure_case() const {
  return parts_->structure_case;
}
int StructureSolver::dof_count() const {
  return parts_->dofs.total;
}
const DofMap& StructureSolver::dofs() const {
  return parts_->dofs;
}
const DynamicState* StructureSolver::dynamic_state() const {
  return analysis_->dynamic_state();
}
void StructureSolver::set_static_start() {
  analysis_->set_static_start();
}
void StructureSolver::set_frame_cells(FrameCellData cells) {
  setup_->frame_cells = std::move(cells);
}
int StructureSolver::set_substep_level(int level) {
  return analysis_->set_substep_level(level);
}
int StructureSolver::substep_level() const {
  return analysis_->substep_level();
}
bool StructureSolver::at_whole_step() const {
  return analysis_->at_whole_step();
}
void StructureSolver::set_external_load(NodalLoadFunction load) {
  analysis_->set_external_load(std::move(load));
}

std::string StructureSolver::name() const {
  return analysis_->name();
}
double StructureSolver::time() const {
  return analysis_->time();
}
long StructureSolver::step_count() const {
  return analysis_->step_count();
}
double StructureSolver::end_time() const {
  return analysis_->end_time();
}
bool StructureSolver::finished() const {
  return analysis_->finished();
}
double StructureSolver::max_step() const {
  return analysis_->max_step();
}
bool StructureSolver::restartable() const {
  return analysis_->restartable();
}
void StructureSolver::start() {
  analysis_->start();
}
run::StepReport StructureSolver::advance(double target) {
  return analysis_->advance(target);
}
void StructureSolver::write_outputs(bool force) {
  analysis_->write_outputs(force);
}
void StructureSolver::finish() {
  analysis_->finish();
}
run::FailureReport StructureSolver::failure(const core::NumericalError& error) {
  return analysis_->failure(error);
}
std::string StructureSolver::progress_tail() const {
  return analysis_->progress_tail();
}
run::ProgressPoint StructureSolver::progress() const {
  return analysis_->progress();
}
std::unique_ptr<run::SavedState> StructureSolver::save() const {
  return analysis_->save();
}
void StructureSolver::restore(const run::SavedState& state) {
  analysis_->restore(state);
}
void StructureSolver::write_checkpoint(io::CheckpointWriter& w, const std::string& group) const {
  analysis_->write_checkpoint(w, group);
}
void StructureSolver::read_checkpoint(const io::CheckpointReader& r, const std::string& group) {
  analysis_->read_checkpoint(r, group);
}

}  // namespace seiche::fem
