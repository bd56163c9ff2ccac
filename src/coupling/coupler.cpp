#include "coupling/coupler.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "fem/surface.hpp"
#include "sph/fluid_solver.hpp"

namespace seiche::coupling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Warnings of the displacement check before they are only counted.
constexpr long kMaxWarnings = 5;

// The largest displacement of an interface particle from `from` to `to`, and its index.
std::pair<double, std::size_t> largest_move(const InterfaceState& from, const InterfaceState& to) {
  std::pair<double, std::size_t> worst{0.0, 0};
  for (std::size_t i = 0; i < from.x.size(); ++i) {
    const double d = (to.x[i] - from.x[i]).norm();
    if (d > worst.first) worst = {d, i};
  }
  return worst;
}

}  // namespace

Coupler::Coupler(const CouplingSpec& spec, Interface interface,
                 std::unique_ptr<sph::FluidParticipant> fluid,
                 std::unique_ptr<fem::StructureSolver> structure, double csv_interval,
                 std::filesystem::path out_dir)
    : spec_(spec),
      interface_(std::move(interface)),
      fluid_(std::move(fluid)),
      structure_(std::move(structure)),
      rows_every_(std::max(1L, std::lround(csv_interval / structure_->max_step()))),
      dir_(std::move(out_dir)) {
  const int n = structure_->dof_count();
  s_.step_load = s_.load_sum = s_.u_start = Eigen::VectorXd::Zero(n);
  std::vector<double> offsets;
  for (const Binding& b : interface_.particles) offsets.push_back(b.offset);
  auto motion = std::make_unique<InterfaceMotion>(interface_state(s_.u_start), std::move(offsets));
  motion_ = motion.get();
  fluid_->solver().set_wall_motion(spec_.fluid_wall, std::move(motion));
  for (const sph::Wall& w : fluid_->solver().walls()) {
    if (w.name == spec_.fluid_wall) wall_ = &w;
  }
  structure_->set_external_load([this](double) { return s_.step_load; });
  structure_->set_frame_cells([this] {
    const int elements = structure_->structure_case().model.mesh.elements();
    return std::vector<io::DataArray>{
        {"fluid_pressure", 1, element_pressures(interface_, last_load_, elements)}};
  });
}

std::vector<std::string> Coupler::history_columns() {
  return {"t [s]",
          "Fx [N]",
          "Fy [N]",
          "Fz [N]",
          "work [J]",
          "step_displacement [m]",
          "step_displacement/dp",
          "wetted_area [m2]",
          "peak_pressure [Pa]",
          "iterations",
          "coupling_steps"};
}

InterfaceState Coupler::interface_state(const Eigen::VectorXd& u) const {
  const fem::Model& model = structure_->structure_case().model;
  InterfaceState s;
  s.x.reserve(interface_.particles.size());
  s.normal.reserve(interface_.particles.size());
  const std::vector<Vec3> directors = fem::current_directors(model, structure_->dofs(), u);
  for (const Binding& b : interface_.particles) {
    const Placed p = place(model, structure_->dofs(), interface_, b, u, directors);
    s.x.push_back(p.x);
    s.normal.push_back(p.normal);
  }
  return s;
}

InterfaceLoad Coupler::interface_load(const Eigen::VectorXd& u) const {
  const fem::Model& model = structure_->structure_case().model;
  if (spec_.loads != LoadTransfer::particle_forces) {
    const PressureSampling sampling = spec_.loads == LoadTransfer::shepard_pressure
                                          ? PressureSampling::shepard
                                          : PressureSampling::ghost;
    return pressure_load(fluid_->solver(), model, structure_->dofs(), interface_, u, sampling);
  }
  return particle_force_load(fluid_->solver(), *wall_, model, structure_->dofs(), interface_, u,
                             motion_->end().normal);
}

const Eigen::VectorXd& Coupler::displacement() const {
  return structure_->dynamic_state()->u;
}

void Coupler::start() {
  fluid_->start();
  // The fluid's load on the undeformed structure: with an equilibrium start it holds the
  // structure in static equilibrium at t = 0 and acts over the first coupling step (the
  // interface starts where the deflected face is); either way, water against the wet face at
  // t = 0 is the first contact.
  last_load_ = interface_load(s_.u_start);
  if (last_load_.wetted_area > 0.0) s_.first_contact = 0.0;
  if (spec_.initial == InitialLoad::equilibrium) {
    s_.step_load = last_load_.nodal;
    structure_->set_static_start();
  }
  structure_->start();
  const InterfaceState at_start = interface_state(displacement());
  motion_->set_step(0.0, 0.0, at_start, at_start);
  history_.emplace(dir_ / "coupling.csv", history_columns());
  history_->row({0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
}

// Steps 1 and 4 of the scheme (coupler.hpp): the structure to t1 (in a shorter sub-step where
// reduced), the interface's motion.
void Coupler::open_step() {
  s_.t0 = fluid_->time();
  s_.u_start = displacement();
  const std::unique_ptr<run::SavedState> at_t0 =
      spec_.check == DisplacementCheck::reduce ? structure_->save() : nullptr;
  InterfaceState to;
  do {
    step_structure(nullptr);
    const auto placing = Clock::now();
    to = interface_state(displacement());
    wall_coupling_ += seconds_since(placing);
  } while (at_t0 && refine_step(largest_move(motion_->end(), to).first, *at_t0));
  s_.work +=
      s_.step_load.dot(displacement() - s_.u_start);  // W += f . du (f constant over the step)
  check_displacement(motion_->end(), to);
  begin_pass(motion_->end(), std::move(to));
  s_.open = true;
}

double Coupler::displacement_limit() const {
  return spec_.max_displacement * fluid_->solver().params().dp;
}

bool Coupler::refine_step(double moved, const run::SavedState& at_t0) {
  const int level = structure_->substep_level();
  if (moved <= displacement_limit() || level == fem::max_substep_level) return false;
  const int finer = level + std::max(1, int(std::ceil(std::log2(moved / displacement_limit()))));
  structure_->restore(at_t0);
  s_.finest_level = std::max(s_.finest_level, structure_->set_substep_level(finer));
  return true;
}

void Coupler::coarsen_step() {
  const int level = structure_->substep_level();
  if (spec_.check == DisplacementCheck::reduce && level > 0 &&
      s_.step_displacement < 0.25 * displacement_limit()) {
    structure_->set_substep_level(level - 1);
  }
}

void Coupler::check_displacement(const InterfaceState& from, const InterfaceState& to) {
  const auto [moved, worst] = largest_move(from, to);
  s_.step_displacement = moved;
  s_.max_displacement = std::max(s_.max_displacement, s_.step_displacement);
  const double limit = displacement_limit();
  if (s_.step_displacement <= limit) return;
  const Vec3& x = to.x[worst];
  const int element =
      interface_.faces[static_cast<std::size_t>(interface_.particles[worst].face)].element;
  const std::string message = fmt::format(
      "coupling step t = {:.6g} to {:.6g} s: the interface moved {:.3g} m at element {} "
      "({:.4g}, {:.4g}, {:.4g}), more than coupling.max_displacement * dp = {:g} m; {}",
      s_.t0, s_.t1, s_.step_displacement, element, x.x(), x.y(), x.z(), limit,
      spec_.check == DisplacementCheck::reduce
          ? fmt::format("already in the shortest sub-step (structure.analysis.dt / {})",
                        1L << fem::max_substep_level)
          : "shorten the coupling step (structure.analysis.dt), or let it be reduced "
            "(coupling.displacement_check = \"reduce\")");
  if (spec_.check == DisplacementCheck::stop) throw core::NumericalError(message);
  if (++s_.warnings <= kMaxWarnings) {
    spdlog::warn(
        "{}{}", message,
        s_.warnings == kMaxWarnings ? " (further warnings are counted in the summary)" : "");
  }
}

run::StepReport Coupler::advance(double target) {
  return spec_.scheme == Scheme::implicit ? advance_implicit(target) : advance_explicit(target);
}

// The fluid's load at its current time, the structure between its states at t0 and d (as the
// interface particles are: x(t) linear), added to the step's sums with weight dt.
void Coupler::sample_load(double dt, const Eigen::VectorXd& d) {
  const auto start = Clock::now();
  const double s = (fluid_->time() - s_.t0) / (s_.t1 - s_.t0);
  const Eigen::VectorXd u = s_.u_start + s * (d - s_.u_start);
  last_load_ = interface_load(u);
  s_.load_sum += dt * last_load_.nodal;
  s_.force_sum += dt * last_load_.force;
  if (s_.first_contact < 0.0 && last_load_.wetted_area > 0.0) s_.first_contact = fluid_->time();
  if (last_load_.force.norm() > s_.peak_force.norm()) {
    s_.peak_force = last_load_.force;
    s_.peak_force_time = fluid_->time();
  }
  wall_coupling_ += seconds_since(start);
}

double Coupler::sub_target(double end) const {
  const double left = end - fluid_->time();
  const double n = std::ceil(left / fluid_->max_step() - 1e-9);
  return n <= 1.0 ? end : fluid_->time() + left / n;
}

run::StepReport Coupler::advance_explicit(double target) {
  if (!s_.open) open_step();
  const auto start = Clock::now();
  const run::StepReport step = fluid_->advance(sub_target(std::min(target, s_.t1)));
  wall_fluid_ += seconds_since(start);
  sample_load(step.dt, displacement());
  // (at t_end the fluid lands on [run] t_end, which the structure's sum of steps may pass by
  // round-off)
  if (fluid_->time() >= s_.t1 || fluid_->finished()) close_step();
  return step;
}

const Eigen::VectorXd& Coupler::step_structure(const run::SavedState* at_t0) {
  const auto start = Clock::now();
  if (at_t0) structure_->restore(*at_t0);
  structure_failed_ = true;
  structure_->advance(structure_->end_time());
  structure_failed_ = false;
  s_.t1 = structure_->time();
  wall_structure_ += seconds_since(start);
  return displacement();
}

void Coupler::begin_pass(const InterfaceState& from, InterfaceState to) {
  motion_->set_step(s_.t0, s_.t1, from, std::move(to));
  s_.load_sum.setZero();
  s_.force_sum.setZero();
}

run::StepReport Coupler::fluid_pass(double target, const InterfaceState& from,
                                    const Eigen::VectorXd& d) {
  begin_pass(from, interface_state(d));
  run::StepReport total;
  const double end = std::min(target, s_.t1);
  while (fluid_->time() < end) {
    const auto start = Clock::now();
    const run::StepReport step = fluid_->advance(sub_target(end));
    wall_fluid_ += seconds_since(start);
    sample_load(step.dt, d);
    total.dt += step.dt;
    total.particle_steps += step.particle_steps;
    total.interactions += step.interactions;
  }
  return total;
}

// One whole coupling step, iterated (coupler.hpp); taken again from t0 as a shorter sub-step
// where its predictor or its result moves the interface too far (reduce).
run::StepReport Coupler::advance_implicit(double target) {
  s_.t0 = fluid_->time();
  s_.u_start = displacement();
  const InterfaceState from = motion_->end();
  const std::unique_ptr<run::SavedState> fluid_t0 = fluid_->save();
  std::unique_ptr<run::SavedState> structure_t0 = structure_->save();
  const bool reduce = spec_.check == DisplacementCheck::reduce;
  run::StepReport report;
  for (;;) {
    const Eigen::VectorXd predicted = step_structure(nullptr);  // d~_1: under the last load
    if (!reduce ||
        !refine_step(largest_move(from, interface_state(predicted)).first, *structure_t0)) {
      report = iterate_step(target, from, predicted, *fluid_t0, *structure_t0);
      if (!reduce || !refine_step(largest_move(from, motion_->end()).first, *structure_t0)) break;
      fluid_->restore(*fluid_t0);
    }
    structure_t0 = structure_->save();  // at t0 with the finer sub-step
  }
  s_.work += s_.step_load.dot(displacement() - s_.u_start);
  check_displacement(from, motion_->end());
  close_step();
  return report;
}

// The passes of a coupling step from the states at t0, starting from d~_1 = relaxed.
run::StepReport Coupler::iterate_step(double target, const InterfaceState& from,
                                      Eigen::VectorXd relaxed, const run::SavedState& fluid_t0,
                                      const run::SavedState& structure_t0) {
  Eigen::VectorXd r_prev;
  double omega = spec_.relaxation;
  run::StepReport report;
  bool converged = false;
  for (s_.iterations = 1; s_.iterations <= spec_.max_iterations; ++s_.iterations) {
    if (s_.iterations > 1) fluid_->restore(fluid_t0);
    const run::StepReport pass = fluid_pass(target, from, relaxed);
    report.particle_steps += pass.particle_steps;
    report.interactions += pass.interactions;
    report.dt = pass.dt;
    s_.step_load = spec_.implicit_load == ImplicitLoad::end
                       ? last_load_.nodal
                       : Eigen::VectorXd(s_.load_sum / (fluid_->time() - s_.t0));
    const Eigen::VectorXd d = step_structure(&structure_t0);
    const Eigen::VectorXd r = d - relaxed;
    if (r.norm() <= spec_.tolerance * std::max((d - s_.u_start).norm(), 1e-300)) {
      converged = true;
      break;
    }
    if (s_.iterations > 1) {
      const Eigen::VectorXd dr = r - r_prev;
      omega = -omega * r_prev.dot(dr) / std::max(dr.squaredNorm(), 1e-300);  // Aitken
    }
    relaxed += omega * r;
    r_prev = r;
  }
  s_.iterations = std::min(s_.iterations, spec_.max_iterations);
  s_.total_iterations += s_.iterations;
  if (!converged && ++s_.unconverged <= kMaxWarnings) {
    spdlog::warn(
        "coupling step t = {:.6g} to {:.6g} s: not converged in {} passes "
        "(coupling.max_iterations); going on with the last one",
        s_.t0, s_.t1, spec_.max_iterations);
  }
  return report;
}

// Step 3 of the explicit scheme: the average load of the step is the next step's load (the
// implicit one keeps its converged load as the next predictor's); a row of coupling.csv at the
// structure's whole steps (row_every_ of them).
void Coupler::close_step() {
  const double dt = fluid_->time() - s_.t0;
  if (spec_.scheme == Scheme::explicit_staggered) s_.step_load = s_.load_sum / dt;
  s_.open = false;
  ++s_.steps;
  s_.whole_force_sum += s_.force_sum;
  s_.whole_time += dt;
  s_.whole_displacement = std::max(s_.whole_displacement, s_.step_displacement);
  ++s_.pieces;
  coarsen_step();
  if (!structure_->at_whole_step()) return;
  if (s_.pieces > 1) ++s_.reduced_steps;
  if (structure_->step_count() % rows_every_ == 0) {
    const Vec3 f = s_.whole_force_sum / s_.whole_time;
    const double dp = fluid_->solver().params().dp;
    history_->row({s_.t1, f.x(), f.y(), f.z(), s_.work, s_.whole_displacement,
                   s_.whole_displacement / dp, last_load_.wetted_area, last_load_.peak_pressure,
                   double(s_.iterations), double(s_.pieces)});
  }
  s_.whole_force_sum.setZero();
  s_.whole_time = s_.whole_displacement = 0.0;
  s_.pieces = 0;
}

void Coupler::write_outputs(bool force) {
  fluid_->write_outputs(force);
  structure_->write_outputs(force);
}

void Coupler::finish() {
  fluid_->finish();
  structure_->finish();
  const double dp = fluid_->solver().params().dp;
  const double wall = std::max(wall_fluid_ + wall_structure_ + wall_coupling_, 1e-12);
  spdlog::info(
      "coupling: {} steps of {:g} s; largest interface displacement in one step {:.3g} m = "
      "{:.3g} dp (limit {:g} dp{}); work of the fluid on the structure {:.4g} J",
      s_.steps, structure_->max_step(), s_.max_displacement, s_.max_displacement / dp,
      spec_.max_displacement,
      s_.warnings > 0 ? fmt::format(", exceeded in {} steps", s_.warnings) : std::string(),
      s_.work);
  if (s_.reduced_steps > 0) {
    spdlog::info(
        "coupling: {} of the structure's {} steps taken in sub-steps to keep the interface "
        "within the limit (the shortest {:g} s = dt / {})",
        s_.reduced_steps, structure_->step_count(),
        std::ldexp(structure_->max_step(), -s_.finest_level), 1L << s_.finest_level);
  }
  if (s_.first_contact >= 0.0) {
    spdlog::info(
        "coupling: first contact of the fluid with the structure at t = {:.4f} s; peak "
        "total force ({:.4g}, {:.4g}, {:.4g}) N at t = {:.4f} s",
        s_.first_contact, s_.peak_force.x(), s_.peak_force.y(), s_.peak_force.z(),
        s_.peak_force_time);
  } else {
    spdlog::info("coupling: the fluid never touched the structure");
  }
  if (spec_.scheme == Scheme::implicit) {
    spdlog::info("coupling: implicit, {:.2f} passes per step on average{}",
                 static_cast<double>(s_.total_iterations) / std::max(1L, s_.steps),
                 s_.unconverged > 0 ? fmt::format(", {} steps not converged", s_.unconverged) : "");
  }
  spdlog::info("coupling: wall time {:.1f} s: fluid {:.0f}%, structure {:.0f}%, coupling {:.0f}%",
               wall, 100.0 * wall_fluid_ / wall, 100.0 * wall_structure_ / wall,
               100.0 * wall_coupling_ / wall);
}

run::FailureReport Coupler::failure(const core::NumericalError& error) {
  run::FailureReport r = structure_failed_ ? structure_->failure(error) : fluid_->failure(error);
  r.state_is_last_good = false;  // the other participant has moved on: no coupled state to keep
  return r;
}

std::string Coupler::progress_tail() const {
  const Vec3& f = last_load_.force;
  return fmt::format("{} | structure: {} | F ({:.3g}, {:.3g}, {:.3g}) N", fluid_->progress_tail(),
                     structure_->progress_tail(), f.x(), f.y(), f.z());
}

struct Coupler::Saved final : run::SavedState {
  std::unique_ptr<run::SavedState> fluid, structure;
  InterfaceMotion::Step motion;
  StepState state;
};

std::unique_ptr<run::SavedState> Coupler::save() const {
  auto s = std::make_unique<Saved>();
  s->fluid = fluid_->save();
  s->structure = structure_->save();
  s->motion = motion_->step();
  s->state = s_;
  return s;
}

void Coupler::restore(const run::SavedState& state) {
  const auto& s = dynamic_cast<const Saved&>(state);
  fluid_->restore(*s.fluid);
  structure_->restore(*s.structure);
  motion_->set_step(s.motion);
  s_ = s.state;
}

namespace {

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

std::vector<Vec3> unflatten(const std::vector<double>& d, std::size_t n,
                            const io::CheckpointReader& r, const std::string& name) {
  if (d.size() != 3 * n) {
    throw core::InputError(r.path().string() + ": " + name + " has " + std::to_string(d.size()) +
                           " values where this case's interface needs " + std::to_string(3 * n));
  }
  std::vector<Vec3> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return v;
}

Eigen::VectorXd dof_vector(const io::CheckpointReader& r, const std::string& name, int n) {
  const std::vector<double> d = r.doubles(name);
  if (static_cast<int>(d.size()) != n) {
    throw core::InputError(r.path().string() + ": " + name + " has " + std::to_string(d.size()) +
                           " values where this structure has " + std::to_string(n) + " DOFs");
  }
  return Eigen::Map<const Eigen::VectorXd>(d.data(), n);
}

std::span<const double> span_of(const Eigen::VectorXd& v) {
  return {v.data(), std::size_t(v.size())};
}

}  // namespace

// The structure's current step so far (a reduced step's coupling steps): absent from
// checkpoints written before sub-steps existed, where the structure's steps were whole.
void Coupler::read_whole_step(const io::CheckpointReader& r, const std::string& s) {
  if (!r.has(s + "whole_step")) return;
  const std::vector<double> x = r.doubles(s + "whole_step");
  const std::vector<std::int64_t> c = r.int64s(s + "reduction");
  if (x.size() != 5 || c.size() != 3) {
    throw core::InputError(r.path().string() + ": " + s +
                           " is not a coupling state of this seiche");
  }
  s_.whole_force_sum = Vec3(x[0], x[1], x[2]);
  s_.whole_time = x[3], s_.whole_displacement = x[4];
  s_.pieces = c[0], s_.reduced_steps = c[1], s_.finest_level = static_cast<int>(c[2]);
}

// The coupling's state in g + "state/", the fluid's and the structure's in their own subgroups.
void Coupler::write_checkpoint(io::CheckpointWriter& w, const std::string& g) const {
  fluid_->write_checkpoint(w, g + "fluid/");
  structure_->write_checkpoint(w, g + "structure/");
  const std::string s = g + "state/";
  const InterfaceMotion::Step m = motion_->step();
  w.write(s + "motion_t", std::vector<double>{m.t0, m.t1});
  w.write(s + "motion_from_x", flatten(m.from.x));
  w.write(s + "motion_from_normal", flatten(m.from.normal));
  w.write(s + "motion_to_x", flatten(m.to.x));
  w.write(s + "motion_to_normal", flatten(m.to.normal));
  w.write(s + "step_load", span_of(s_.step_load));
  w.write(s + "load_sum", span_of(s_.load_sum));
  w.write(s + "u_start", span_of(s_.u_start));
  w.write(s + "reals",
          std::vector<double>{s_.t0, s_.t1, s_.work, s_.step_displacement, s_.max_displacement,
                              s_.first_contact, s_.peak_force_time, s_.force_sum.x(),
                              s_.force_sum.y(), s_.force_sum.z(), s_.peak_force.x(),
                              s_.peak_force.y(), s_.peak_force.z()});
  w.write(s + "counts",
          std::vector<std::int64_t>{s_.open ? 1 : 0, s_.steps, s_.warnings, s_.iterations,
                                    s_.total_iterations, s_.unconverged,
                                    static_cast<std::int64_t>(history_->rows())});
  w.write(s + "whole_step",
          std::vector<double>{s_.whole_force_sum.x(), s_.whole_force_sum.y(),
                              s_.whole_force_sum.z(), s_.whole_time, s_.whole_displacement});
  w.write(s + "reduction", std::vector<std::int64_t>{s_.pieces, s_.reduced_steps, s_.finest_level});
}

void Coupler::read_checkpoint(const io::CheckpointReader& r, const std::string& g) {
  const std::string s = g + "state/";
  const std::size_t n = interface_.particles.size();
  const std::vector<double> mt = r.doubles(s + "motion_t");
  InterfaceMotion::Step m{.t0 = mt.at(0), .t1 = mt.at(1)};
  m.from = {unflatten(r.doubles(s + "motion_from_x"), n, r, s + "motion_from_x"),
            unflatten(r.doubles(s + "motion_from_normal"), n, r, s + "motion_from_normal")};
  m.to = {unflatten(r.doubles(s + "motion_to_x"), n, r, s + "motion_to_x"),
          unflatten(r.doubles(s + "motion_to_normal"), n, r, s + "motion_to_normal")};
  motion_->set_step(m);  // before the fluid: mDBC orients the interface from it
  fluid_->read_checkpoint(r, g + "fluid/");
  structure_->read_checkpoint(r, g + "structure/");
  const int dofs = structure_->dof_count();
  s_.step_load = dof_vector(r, s + "step_load", dofs);
  s_.load_sum = dof_vector(r, s + "load_sum", dofs);
  s_.u_start = dof_vector(r, s + "u_start", dofs);
  const std::vector<double> x = r.doubles(s + "reals");
  const std::vector<std::int64_t> c = r.int64s(s + "counts");
  if (x.size() != 13 || c.size() != 7) {
    throw core::InputError(r.path().string() + ": " + s +
                           " is not a coupling state of this seiche");
  }
  s_.t0 = x[0], s_.t1 = x[1], s_.work = x[2], s_.step_displacement = x[3],
  s_.max_displacement = x[4];
  s_.first_contact = x[5], s_.peak_force_time = x[6];
  s_.force_sum = Vec3(x[7], x[8], x[9]);
  s_.peak_force = Vec3(x[10], x[11], x[12]);
  s_.open = c[0] != 0, s_.steps = c[1], s_.warnings = c[2], s_.iterations = static_cast<int>(c[3]);
  s_.total_iterations = c[4], s_.unconverged = c[5];
  read_whole_step(r, s);
  history_.emplace(dir_ / "coupling.csv", history_columns(), static_cast<std::size_t>(c[6]));
}

}  // namespace seiche::coupling
