#include "fem/analyses/static_path.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/error.hpp"
#include "fem/structure_checkpoint.hpp"
#include "fem/structure_diagnostics.hpp"

namespace seiche::fem {

namespace {

struct Saved final : run::SavedState {
  StaticPathCheckpoint path;
  StaticIncrement increment;
};

// The path options with the control DOF numbered.
NonlinearStaticOptions path_options(const StructureSetup& setup) {
  NonlinearStaticOptions o = setup.analysis.nonlinear;
  const int node = setup.analysis.control_node, component = setup.analysis.control_component;
  if (node < 0) return o;
  if (component >= setup.dofs.count[node]) {
    throw core::InputError(fmt::format(
        "[structure.nonlinear] control_dof: node {} of control_set has no rotation DOFs "
        "(a brick node); use ux, uy or uz",
        node));
  }
  o.control_dof = setup.dofs.first[node] + component;
  return o;
}

}  // namespace

StaticPath::StaticPath(const StructureSetup& setup)
    : setup_(setup),
      response_(setup.assembler, setup.analysis.kinematics),
      options_(path_options(setup)),
      path_(response_, options_) {}

double StaticPath::frame_time() const {
  return options_.control == PathControl::load ? state_.time : static_cast<double>(state_.step);
}

double StaticPath::end_time() const {
  switch (options_.control) {
    case PathControl::load:
      return options_.end_time;
    case PathControl::displacement:
      return options_.steps;
    case PathControl::arc_length:
      return options_.max_steps;
  }
  return 0.0;
}

// The next increment's frame-time step: its pseudo-time under load control, else one increment.
double StaticPath::max_step() const {
  if (options_.control != PathControl::load) return 1.0;
  const double size = state_.nominal > 0.0 ? state_.size : options_.end_time / options_.steps;
  return std::min(size, options_.end_time - state_.time);
}

// Share of the path done, for the progress line.
double StaticPath::fraction() const {
  switch (options_.control) {
    case PathControl::load:
      return state_.time / options_.end_time;
    case PathControl::displacement:
      return state_.u[options_.control_dof] / options_.control_value;
    case PathControl::arc_length:
      return std::max(state_.load_factor / options_.max_load_factor,
                      static_cast<double>(state_.step) / options_.max_steps);
  }
  return 0.0;
}

std::vector<std::string> StaticPath::path_columns() const {
  std::vector<std::string> cols = {"step", "t [s]", "load factor", "max |u| [m]"};
  if (options_.control_dof >= 0) cols.push_back("u_control [m or rad]");
  for (std::size_t k = 0; k < setup_.model.supports.size(); ++k) {
    for (const char* d : {"Fx", "Fy", "Fz"}) cols.push_back(fmt::format("support{} {} [N]", k, d));
  }
  cols.insert(cols.end(), {"iterations", "bisections"});
  return cols;
}

void StaticPath::open_outputs(const run::OutputRecord* resume) {
  outputs_ = std::make_unique<StructureOutputs>(setup_, "structure_load_displacement.csv",
                                                path_columns(), &response_, resume);
}

// The initial state with its row and frame.
void StaticPath::start() {
  state_ = path_.initial_state();
  increment_ = StaticIncrement{};
  increment_.reactions = Eigen::VectorXd::Zero(setup_.dofs.total);
  open_outputs(nullptr);
  write_outputs(false);
}

run::StepReport StaticPath::advance(double /*target*/) {
  const double before = frame_time();
  increment_ = path_.step(state_);
  iterations_ += increment_.iterations;
  cuts_ += increment_.cuts;
  reactions_ = increment_.reactions;
  log_increment(increment_);
  return {.dt = frame_time() - before};
}

void StaticPath::log_increment(const StaticIncrement& inc) const {
  const int control = options_.control_dof;
  spdlog::info("increment {}: load factor {:.6g}{}, {}{}", state_.step, state_.load_factor,
               control >= 0 ? fmt::format(", u_control {:.6g}", state_.u[control]) : std::string(),
               inc.reason, inc.cuts ? fmt::format(" (after {} bisections)", inc.cuts) : "");
}

void StaticPath::write_row() {
  std::vector<double> row = {static_cast<double>(state_.step), state_.time, state_.load_factor,
                             max_translation(setup_, state_.u)};
  if (options_.control_dof >= 0) row.push_back(state_.u[options_.control_dof]);
  const Eigen::VectorXd& reactions = increment_.reactions;
  for (const Support& support : setup_.model.supports) {
    double f[3] = {0, 0, 0};
    for (int n : support.nodes) {
      for (int d = 0; d < 3 && d < setup_.dofs.count[n]; ++d) {
        if (support.dofs[d]) f[d] += reactions[setup_.dofs.first[n] + d];
      }
    }
    row.insert(row.end(), {f[0], f[1], f[2]});
  }
  row.insert(row.end(),
             {static_cast<double>(increment_.iterations), static_cast<double>(increment_.cuts)});
  outputs_->rows(row, frame_time(), state_.u);
}

// The row of every increment (once) with its frame every output_every increments; forced: the
// frame of the state now unless its increment had one.
void StaticPath::write_outputs(bool force) {
  if (rows_step_ != state_.step) {
    if (state_.step % setup_.analysis.frame_every == 0) {
      outputs_->frame(state_.u, frame_time());
      framed_step_ = state_.step;
    }
    write_row();
    rows_step_ = state_.step;
  }
  if (force && state_.step > framed_step_) {
    outputs_->frame(state_.u, frame_time());
    framed_step_ = state_.step;
  }
}

void StaticPath::finish() {
  write_outputs(true);
  write_reactions(setup_,
                  reactions_.size() ? reactions_ : Eigen::VectorXd::Zero(setup_.dofs.total));
  spdlog::info(
      "nonlinear static: {} increments, {} Newton iterations, {} bisections; load factor "
      "{:.6g}, max |u| = {:.6g} m; {} frames",
      state_.step, iterations_, cuts_, state_.load_factor, max_translation(setup_, state_.u),
      outputs_->frames());
}

// An increment failed after its bisections: the state is the last converged one (unless it
// has non-finite values), the elements around the worst DOF go to error_elements.vtu.
run::FailureReport StaticPath::failure(const core::NumericalError& /*error*/) {
  if (!state_.u.allFinite()) return {.advice = static_path_advice};
  return {.state_is_last_good = true,
          .written =
              write_error_elements(setup_, response_, path_.failed_dof(), state_.u, frame_time()),
          .state = fmt::format("increment {}, load factor {:.6g}", state_.step, state_.load_factor),
          .advice = static_path_advice};
}

std::string StaticPath::progress_tail() const {
  return fmt::format("load factor {:.4g}", state_.load_factor);
}

std::unique_ptr<run::SavedState> StaticPath::save() const {
  auto saved = std::make_unique<Saved>();
  saved->path = {state_, response_.snapshot(), reactions_};
  saved->increment = increment_;
  return saved;
}

// In memory: the tangent solver keeps its symbolic analysis (NonlinearStatic::step).
void StaticPath::restore(const run::SavedState& state) {
  const Saved& saved = dynamic_cast<const Saved&>(state);
  response_.restore(saved.path.response);
  state_ = saved.path.state;
  reactions_ = saved.path.reactions;
  increment_ = saved.increment;
}

// u and the frame time as the dynamic part (v = a = 0), the path in static/.
void StaticPath::write_checkpoint(io::CheckpointWriter& w, const std::string& group) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(state_.u.size());
  write_dynamic(
      w, group,
      {.state = {.u = state_.u, .v = zero, .a = zero, .t = frame_time()}, .step = state_.step});
  write_static_path(w, group, {state_, response_.snapshot(), reactions_});
  write_output_record(w, group, outputs_->record());
}

// Read and checked before the outputs are opened.
void StaticPath::read_checkpoint(const io::CheckpointReader& r, const std::string& group) {
  const DynamicCheckpoint dynamic = read_dynamic(r, group);
  StaticPathCheckpoint saved = read_static_path(r, group, dynamic.state.u);
  if (saved.state.u.size() != setup_.dofs.total) {
    throw core::InputError(fmt::format(
        "the checkpoint does not fit this case: {} structural DOFs where the case has {}; "
        "restart with the case the checkpoint was written with",
        saved.state.u.size(), setup_.dofs.total));
  }
  const run::OutputRecord record = read_output_record(r, group);
  response_.restore(saved.response);
  state_ = std::move(saved.state);
  reactions_ = std::move(saved.reactions);
  increment_ = StaticIncrement{};
  framed_step_ = rows_step_ = state_.step;  // its row (and any frame) are in the record
  open_outputs(&record);
}

void StaticPath::set_external_load(NodalLoadFunction load) {
  path_.set_external_load(std::move(load));
}

}  // namespace seiche::fem
