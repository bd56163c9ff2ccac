#include "fem/nonlinear_static.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace seiche::fem {

NonlinearStatic::NonlinearStatic(StructureResponse& response, const NonlinearStaticOptions& o)
    : resp_(response), asmb_(response.assembler()), opt_(o) {
  if (opt_.control == PathControl::load) return;
  if (asmb_.model().options.follower_pressure) {
    throw core::InputError(
        "follower pressure is available under control = \"load\" only (the load factor of "
        "displacement and arc-length control scales dead reference loads)");
  }
  if (asmb_.has_histories()) {
    throw core::InputError(
        "displacement and arc-length control scale the loads by the load factor: remove the "
        "load and support histories, or use control = \"load\"");
  }
  f_ref_ = asmb_.load(0.0, 1.0);
  if (asmb_.prescribed(0.0, 1.0).cwiseAbs().maxCoeff() > 0.0) {
    throw core::InputError(
        "displacement and arc-length control need supports with zero values (the load factor "
        "scales the loads only); prescribe the motion with control = \"load\" instead");
  }
  const bool has_dof = opt_.control_dof >= 0 && opt_.control_dof < asmb_.dofs().total;
  if (opt_.control == PathControl::displacement &&
      (!has_dof || asmb_.dofs().eq[opt_.control_dof] < 0)) {
    throw core::InputError("displacement control needs a free control DOF (not a supported one)");
  }
  if (opt_.control == PathControl::arc_length && opt_.control_value != 0.0 && !has_dof) {
    throw core::InputError("arc length: the displacement limit needs a control DOF");
  }
}

StaticState NonlinearStatic::initial_state() const {
  StaticState s;
  s.u = asmb_.prescribed(0.0, 0.0);
  s.tangent_solver = opt_.solver;
  return s;
}

bool NonlinearStatic::path_done(const StaticState& s) const {
  switch (opt_.control) {
    case PathControl::load:
      return s.time >= opt_.end_time * (1.0 - 1e-12);
    case PathControl::displacement:
      return std::abs(control_displacement(s)) >= std::abs(opt_.control_value) * (1.0 - 1e-12);
    case PathControl::arc_length:
      return s.load_factor >= opt_.max_load_factor || s.step >= opt_.max_steps ||
             (opt_.control_value != 0.0 &&
              std::abs(control_displacement(s)) >= std::abs(opt_.control_value));
  }
  return true;
}

// Arc of the first increment: the linear response to max_load_factor / steps of the loads.
double NonlinearStatic::first_arc_length(const StaticState& s) {
  resp_.evaluate(s.u, K_, f_int_);
  resp_.revert();
  solver_->factor(asmb_.free_block(K_));
  return solver_->solver().solve(asmb_.to_free(f_ref_)).norm() * opt_.max_load_factor / opt_.steps;
}

void NonlinearStatic::prepare(StaticState& s) {
  const bool cholesky =
      s.tangent_solver == LinearSolver::Type::cholmod && resp_.symmetric_tangent();
  const LinearSolver::Type type = cholesky ? s.tangent_solver : LinearSolver::Type::umfpack;
  if (!solver_ || solver_->solver().type() != type) {
    solver_.emplace(s.tangent_solver, cholesky, asmb_.dofs());
  }
  if (s.nominal == 0.0) s.size = s.nominal = nominal_size(s);
}

void NonlinearStatic::clamp_size(StaticState& s) const {
  if (opt_.control == PathControl::load) s.size = std::min(s.size, opt_.end_time - s.time);
  if (opt_.control == PathControl::displacement) {
    const double left = opt_.control_value - control_displacement(s);
    s.size = std::abs(s.size) < std::abs(left) ? s.size : left;
  }
}

StaticIncrement NonlinearStatic::step(StaticState& s) {
  prepare(s);
  for (int cuts = 0;;) {
    clamp_size(s);
    StaticState trial = s;
    StaticIncrement inc;
    if (increment(trial, s.size, inc)) {
      accept(s, trial, inc, cuts);
      return inc;
    }
    resp_.revert();
    if (++cuts > opt_.newton.max_cuts) fail(s, s.size, last_);
    spdlog::info("increment {}: {}; cutting it to {:.4g} (cut {} of {})", s.step + 1, last_.reason,
                 s.size / 2, cuts, opt_.newton.max_cuts);
    s.size /= 2;
  }
}

void NonlinearStatic::accept(StaticState& s, StaticState& trial, StaticIncrement& inc, int cuts) {
  resp_.commit();
  inc.cuts = cuts;
  Eigen::VectorXd du = asmb_.to_free(trial.u - s.u);
  s = std::move(trial);
  s.previous = std::move(du);
  ++s.step;
  s.size = next_size(s.size, s.nominal, inc.iterations);
  s.tangent_solver = solver_->solver().type();
}

void NonlinearStatic::run(
    StaticState& s, const std::function<void(const StaticState&, const StaticIncrement&)>& on_step,
    const std::function<bool()>& stop) {
  while (!path_done(s) && !stop()) {
    const StaticIncrement inc = step(s);
    on_step(s, inc);
  }
}

void NonlinearStatic::set_external_load(NodalLoadFunction load) {
  if (load && opt_.control != PathControl::load) {
    throw core::InputError(
        "an external nodal load needs control = \"load\" in a nonlinear static analysis (the "
        "load factor of displacement and arc-length control scales the reference loads only)");
  }
  external_ = std::move(load);
}

Eigen::VectorXd NonlinearStatic::external_force(const StaticState& s) const {
  if (opt_.control != PathControl::load) return s.load_factor * f_ref_;
  Eigen::VectorXd f = asmb_.load(s.time, s.load_factor);
  add_nodal_load(external_, s.time, f);
  return f;
}

double NonlinearStatic::nominal_size(const StaticState& s) {
  switch (opt_.control) {
    case PathControl::load:
      return opt_.end_time / opt_.steps;
    case PathControl::displacement:
      return opt_.control_value / opt_.steps;
    case PathControl::arc_length:
      return first_arc_length(s);
  }
  return 0.0;
}

// The size after a converged increment of `size` that took `iterations` Newton iterations:
// arcs adapt to the desired iterations (within x0.5..x2, at most 10 nominal arcs); cut load and
// displacement increments grow back to the nominal size.
double NonlinearStatic::next_size(double size, double nominal, int iterations) const {
  const double grow =
      std::sqrt(static_cast<double>(opt_.desired_iterations) / std::max(iterations, 1));
  if (opt_.control == PathControl::arc_length)
    return std::min(size * std::clamp(grow, 0.5, 2.0), 10.0 * nominal);
  if (std::abs(size) < std::abs(nominal) && iterations <= opt_.desired_iterations)
    return std::abs(2.0 * size) < std::abs(nominal) ? 2.0 * size : nominal;
  return size;
}

bool NonlinearStatic::increment(StaticState& s, double size, StaticIncrement& inc) {
  try {
    last_ = newton_solve(problem(s, size), *solver_, opt_.newton,
                         fmt::format("increment {}", s.step + 1));
  } catch (const core::NumericalError& e) {  // singular tangent, no arc-length root
    last_ = NewtonResult{.converged = false, .reason = e.what()};
  }
  if (!last_.converged) return false;
  inc.iterations = static_cast<int>(last_.iterations.size());
  inc.reason = last_.reason;
  inc.newton = last_;
  inc.reactions = f_int_ - f_ext_;  // at the last evaluated iterate
  for (int g = 0; g < asmb_.dofs().total; ++g) {
    if (asmb_.dofs().eq[g] >= 0) inc.reactions[g] = 0.0;
  }
  return true;
}

NewtonProblem NonlinearStatic::problem(StaticState& s, double size) {
  step_du_ = Eigen::VectorXd::Zero(asmb_.dofs().free);
  force_floor_ = 0.0;
  NewtonProblem p;
  if (opt_.control == PathControl::load) {
    s.time += size;
    s.load_factor = s.time / opt_.end_time;
    predict_prescribed(s, asmb_.prescribed(s.time, s.load_factor));
  }
  p.evaluate = [this, &s](Eigen::VectorXd& r, double& r_ref, SparseMatrix& K) {
    resp_.evaluate(s.u, K_, f_int_);
    f_ext_ = external_force(s);
    asmb_.add_follower_pressure(s.u, s.time, s.load_factor, f_ext_, K_);
    const Eigen::VectorXd f_ext_free = asmb_.to_free(f_ext_);
    r = f_ext_free - asmb_.to_free(f_int_);
    r_ref = std::max({f_ext_free.norm(), f_int_.norm(), force_floor_});
    K = asmb_.free_block(K_);
  };
  p.correct = [this, &s](const Eigen::VectorXd& du) {
    step_du_ += du;
    resp_.add_correction(s.u, asmb_.to_full(du, Eigen::VectorXd::Zero(s.u.size())));
  };
  if (opt_.control != PathControl::load) {
    p.solve = [this, &s, size](const LinearSolver& K, const Eigen::VectorXd& r, int k) {
      return bordered(K, r, k, size, s);
    };
  }
  return p;
}

// Moves the prescribed DOFs to `up` and the free ones by the linearised response at the last
// converged state, K_ff du_f = f_ext - f_int - K_fp du_p: starting Newton from u_n with only the
// supports moved puts the whole increment into the elements next to them (spurious yielding,
// a Newton that cycles on a bilinear law).
void NonlinearStatic::predict_prescribed(StaticState& s, const Eigen::VectorXd& up) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(asmb_.dofs().free);
  const Eigen::VectorXd du_p = asmb_.to_full(zero, up) - asmb_.to_full(zero, s.u);
  if (du_p.cwiseAbs().maxCoeff() == 0.0) return;
  resp_.evaluate(s.u, K_, f_int_);
  resp_.revert();
  Eigen::VectorXd f_ext = external_force(s);
  asmb_.add_follower_pressure(s.u, s.time, s.load_factor, f_ext, K_);
  force_floor_ = (K_ * du_p).norm();  // a support-driven (e.g. rigid) motion has no loads
  const Eigen::VectorXd r = asmb_.to_free(f_ext - f_int_ - K_ * du_p);
  solver_->factor(asmb_.free_block(K_));
  resp_.add_correction(
      s.u, du_p + asmb_.to_full(solver_->solver().solve(r), Eigen::VectorXd::Zero(du_p.size())));
}

// du = du_r + dlambda du_f with dlambda from the control's constraint (theory §14.3).
Eigen::VectorXd NonlinearStatic::bordered(const LinearSolver& K, const Eigen::VectorXd& r, int k,
                                          double size, StaticState& s) {
  const Eigen::VectorXd du_r = K.solve(r), du_f = K.solve(asmb_.to_free(f_ref_));
  double dl = 0.0;
  if (opt_.control == PathControl::displacement) {
    const int c = asmb_.dofs().eq[opt_.control_dof];
    if (std::abs(du_f[c]) < 1e-300)
      throw core::NumericalError("the loads do not move the control DOF");
    dl = ((k == 0 ? size : 0.0) - du_r[c]) / du_f[c];
  } else if (k == 0) {
    const double sign = s.previous.size() && s.previous.dot(du_f) < 0.0 ? -1.0 : 1.0;
    dl = sign * size / du_f.norm();
  } else {  // ||step_du + du_r + dl du_f||^2 = size^2 (Crisfield 1981, eq. 14)
    const Eigen::VectorXd a0 = step_du_ + du_r;
    const double a = du_f.squaredNorm(), b = 2.0 * du_f.dot(a0), c = a0.squaredNorm() - size * size;
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) throw core::NumericalError("arc length: the constraint has no real root");
    const double q = std::sqrt(disc), l1 = (-b + q) / (2.0 * a), l2 = (-b - q) / (2.0 * a);
    // the root whose new increment points most along the current one (Crisfield's angle test)
    dl = (a0 + l1 * du_f).dot(step_du_) >= (a0 + l2 * du_f).dot(step_du_) ? l1 : l2;
  }
  s.load_factor += dl;
  return du_r + dl * du_f;
}

int NonlinearStatic::failed_dof() const {
  return asmb_.dofs().global_of(last_.worst_dof);
}

void NonlinearStatic::fail(const StaticState& s, double size, const NewtonResult& r) const {
  const int g = failed_dof();
  const std::string where = g >= 0 ? "; largest residual at " + asmb_.dofs().describe(g) : "";
  throw core::NumericalError(fmt::format(
      "structure: Newton-Raphson failed in increment {} (from load factor {:.6g}, t = {:.6g}) "
      "after "
      "{} bisections of the increment (last {:.4g}): {}{}. The load may exceed the structure's "
      "capacity (a limit point): trace past it with [structure.nonlinear] control = "
      "\"arc_length\" or \"displacement\", or raise max_iterations / max_cuts",
      s.step + 1, s.load_factor, s.time, opt_.newton.max_cuts, size, r.reason, where));
}

}  // namespace seiche::fem
