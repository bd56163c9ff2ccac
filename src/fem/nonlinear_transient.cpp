#include "fem/nonlinear_transient.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace seiche::fem {

namespace {

// The round-off of a corotational internal force: the elements' local displacements are
// differences of current coordinates (|x| up to X), so a force component carries about
// eps X max K_ii of noise, and a Newton residual below it cannot be reduced (measured: a 1 mm
// steel plate, 6 x 8 shell9, under 1e-3 Pa stalled at 5e-5 of its load, 1.1 eps X max K_ii; the
// thin plate of the dam break at its first contact, at 0.9 of it; there the displacement
// criterion cannot hold either: the corrections are round-off too). 16 times that is Newton's
// residual floor.
double roundoff_force(const Assembler& asmb) {
  double x_max = 0.0;
  for (const Vec3& x : asmb.model().mesh.x) x_max = std::max(x_max, x.cwiseAbs().maxCoeff());
  const SparseMatrix K = asmb.free_block(asmb.stiffness());
  return 16.0 * std::numeric_limits<double>::epsilon() * x_max * K.diagonal().cwiseAbs().maxCoeff();
}

}  // namespace

NonlinearNewmark::NonlinearNewmark(StructureResponse& response, const NewmarkOptions& newmark,
                                   const NewtonOptions& newton, LinearSolver::Type solver)
    : resp_(response),
      asmb_(response.assembler()),
      opt_(newmark),
      newton_(newton),
      solver_(std::in_place, solver, response.symmetric_tangent(), response.assembler().dofs()) {
  if (opt_.alpha < -1.0 / 3.0 - 1e-12 || opt_.alpha > 0.0) {
    throw core::InputError("HHT alpha must lie in [-1/3, 0], got " + std::to_string(opt_.alpha));
  }
  beta_ = 0.25 * (1.0 - opt_.alpha) * (1.0 - opt_.alpha);
  gamma_ = 0.5 - opt_.alpha;
  set_up_mass();
  if (opt_.rayleigh_stiffness != 0.0 && resp_.kinematics() == Kinematics::corotational) {
    throw core::InputError(
        "stiffness-proportional damping (b_K K_0 v, with the initial stiffness) would damp the "
        "rigid rotations of the elements under large rotations: with kinematics = "
        "\"corotational\" use mass-proportional damping only");
  }
  if (opt_.rayleigh_stiffness != 0.0) K0_ = asmb_.stiffness();
  if (resp_.kinematics() == Kinematics::corotational && asmb_.dofs().free > 0) {
    newton_.residual_floor = roundoff_force(asmb_);
  }
  loads_ = ExternalLoads(asmb_, [this](const Eigen::VectorXd& x) { return mass_times(x); });
}

// The inertia mass (with the added mass) and, with an added mass, the structure's own for C;
// lumped under corotational kinematics: the diagonal in the assembler's pattern, for M T (CR12).
void NonlinearNewmark::set_up_mass() {
  own_damping_mass_ = asmb_.has_added_mass() && opt_.rayleigh_mass != 0.0;  // else M_d unused
  if (opt_.lumped_mass) {
    mdiag_ = asmb_.total_lumped_mass();
    if (own_damping_mass_) mddiag_ = asmb_.lumped_mass();
  } else {
    M_ = asmb_.total_consistent_mass();
    if (own_damping_mass_) Md_ = asmb_.consistent_mass();
  }
  if (opt_.lumped_mass && resp_.kinematics() == Kinematics::corotational) {
    const auto in_pattern = [this](const Eigen::VectorXd& m) {
      SparseMatrix D = asmb_.stiffness();
      D.coeffs().setZero();
      for (Eigen::Index i = 0; i < m.size(); ++i) D.coeffRef(i, i) = m[i];
      return D;
    };
    M_ = in_pattern(mdiag_);
    if (own_damping_mass_) Md_ = in_pattern(mddiag_);
  }
}

Eigen::VectorXd NonlinearNewmark::mass_times(const Eigen::VectorXd& x) const {
  return opt_.lumped_mass ? Eigen::VectorXd(mdiag_.cwiseProduct(x)) : Eigen::VectorXd(M_ * x);
}

Eigen::VectorXd NonlinearNewmark::damping_mass_times(const Eigen::VectorXd& x) const {
  if (!own_damping_mass_) return mass_times(x);
  return opt_.lumped_mass ? Eigen::VectorXd(mddiag_.cwiseProduct(x)) : Eigen::VectorXd(Md_ * x);
}

// C x = a_M M_d x + b_K K_0 x (M_d: the structure's own mass).
Eigen::VectorXd NonlinearNewmark::damping_times(const Eigen::VectorXd& x) const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(x.size());
  if (opt_.rayleigh_mass != 0.0) c += opt_.rayleigh_mass * damping_mass_times(x);
  if (opt_.rayleigh_stiffness != 0.0) c += opt_.rayleigh_stiffness * (K0_ * x);
  return c;
}

// u_p(t), v_p and a_p by central differences over +-dt (as fem/transient.cpp).
NonlinearNewmark::Motion NonlinearNewmark::prescribed_motion(double t, double dt) const {
  const Eigen::VectorXd um = asmb_.prescribed(t - dt), up = asmb_.prescribed(t + dt);
  Motion m{asmb_.prescribed(t), {}, {}};
  m.v = (up - um) / (2 * dt);
  m.a = (up - 2 * m.u + um) / (dt * dt);
  return m;
}

DynamicState NonlinearNewmark::initial_state(double t0) {
  const Motion p = prescribed_motion(t0, opt_.dt);
  resp_.follow_prescribed(p.u, true);
  return at_rest(p.u, p, t0);
}

DynamicState NonlinearNewmark::static_state(double t0) {
  const Motion p = prescribed_motion(t0, opt_.dt);
  Eigen::VectorXd u = p.u;
  resp_.follow_prescribed(u, true);
  const Eigen::VectorXd f = loads_.external_load(t0);
  for (int k = 1; k <= static_start_increments; ++k) {
    static_increment(u, f, k, static_start_increments);
  }
  return at_rest(std::move(u), p, t0);
}

// f_int(u) = (k / n) f on the free DOFs (theory §14.3, load control), committed. Not
// NonlinearStatic's load control: that scales the model's loads by its pseudo-time but adds an
// external load (a coupling's fluid load) whole at every increment.
void NonlinearNewmark::static_increment(Eigen::VectorXd& u, const Eigen::VectorXd& f, int k,
                                        int n) {
  const Eigen::VectorXd f_k = asmb_.to_free(f) * (static_cast<double>(k) / n);
  Eigen::VectorXd f_int;
  NewtonProblem problem;
  problem.evaluate = [&](Eigen::VectorXd& r, double& r_ref, SparseMatrix& K) {
    resp_.evaluate(u, Kt_, f_int);
    r = f_k - asmb_.to_free(f_int);
    r_ref = std::max({f_k.norm(), asmb_.to_free(f_int).norm(), 1e-300});
    K = asmb_.free_block(Kt_);
  };
  problem.correct = [&](const Eigen::VectorXd& du) {
    resp_.add_correction(u, asmb_.to_full(du, Eigen::VectorXd::Zero(u.size())));
  };
  const std::string label = fmt::format("static start, load increment {} of {}", k, n);
  try {
    last_ = newton_solve(problem, *solver_, newton_, label);
  } catch (const core::NumericalError& e) {  // singular tangent
    last_ = NewtonResult{.converged = false, .reason = e.what()};
  }
  if (!last_.converged) {
    resp_.revert();
    throw core::NumericalError(fmt::format(
        "structure: the static start under the loads at t = 0 did not converge ({}: {}); the "
        "structure may not carry them statically: start from rest (coupling.initial_load = "
        "\"zero\"), or raise structure.nonlinear.max_iterations",
        label, last_.reason));
  }
  resp_.evaluate(u, Kt_, f_int);  // the history at the converged iterate, committed
  resp_.commit();
}

// a_f = M_ff^-1 (f - f_int(u) - C v - M_fp a_p)_f.
DynamicState NonlinearNewmark::at_rest(Eigen::VectorXd u, const Motion& p, double t0) {
  DynamicState s{.u = std::move(u), .v = p.v, .a = p.a, .t = t0, .f = {}};
  SparseMatrix K;
  resp_.evaluate(s.u, K, f_int_);
  resp_.revert();
  const Eigen::VectorXd r =
      asmb_.to_free(loads_.external_load(t0) - f_int_ - damping_times(s.v) - mass_times(p.a));
  Eigen::VectorXd a;
  if (opt_.lumped_mass) {
    a = r.cwiseQuotient(asmb_.to_free(mdiag_));
  } else {
    LinearSolver mass;
    mass.factor(asmb_.free_block(M_), asmb_.dofs());
    a = mass.solve(r);
  }
  s.a = asmb_.to_full(a, p.a);
  return s;
}

// K_eff = (c0 + (1+al) c1 a_M) M + (1+al) (K_t + c1 b_K K_0) on the free DOFs (theory §14.4);
// corotational: (c0 + (1+al) c1 a_M) M T(d) + (1+al) K_t (theory §15, CR12).
void NonlinearNewmark::effective_tangent(double c0, double c1, const Eigen::VectorXd& d,
                                         SparseMatrix& K) const {
  const double al = opt_.alpha;
  K = asmb_.free_block(SparseMatrix((1 + al) * Kt_));
  if (own_damping_mass_) {
    effective_mass_with_added(c0, c1, d, K);
    return;
  }
  if (resp_.kinematics() == Kinematics::corotational) {
    SparseMatrix MT = M_;
    resp_.apply_increment_jacobian(MT, d);
    K += asmb_.free_block(SparseMatrix((c0 + (1 + al) * c1 * opt_.rayleigh_mass) * MT));
    return;
  }
  if (opt_.lumped_mass) {
    const Eigen::VectorXd m = asmb_.to_free(mdiag_) * (c0 + (1 + al) * c1 * opt_.rayleigh_mass);
    for (Eigen::Index i = 0; i < m.size(); ++i) K.coeffRef(i, i) += m[i];
  } else {
    K += asmb_.free_block(SparseMatrix((c0 + (1 + al) * c1 * opt_.rayleigh_mass) * M_));
  }
  if (opt_.rayleigh_stiffness != 0.0) {
    K += asmb_.free_block(SparseMatrix((1 + al) * c1 * opt_.rayleigh_stiffness * K0_));
  }
}

// With an added mass: c0 M (M T) + (1+al) c1 a_M M_d (M_d T) + (1+al) c1 b_K K_0, M_d the
// structure's own mass (the inertia and damping masses differ).
void NonlinearNewmark::effective_mass_with_added(double c0, double c1, const Eigen::VectorXd& d,
                                                 SparseMatrix& K) const {
  const double cd = (1 + opt_.alpha) * c1 * opt_.rayleigh_mass;
  if (resp_.kinematics() == Kinematics::corotational) {
    SparseMatrix MT = M_, MdT = Md_;
    resp_.apply_increment_jacobian(MT, d);
    resp_.apply_increment_jacobian(MdT, d);
    K += asmb_.free_block(SparseMatrix(c0 * MT + cd * MdT));
    return;
  }
  if (opt_.lumped_mass) {
    const Eigen::VectorXd m = asmb_.to_free(c0 * mdiag_ + cd * mddiag_);
    for (Eigen::Index i = 0; i < m.size(); ++i) K.coeffRef(i, i) += m[i];
  } else {
    K += asmb_.free_block(SparseMatrix(c0 * M_ + cd * Md_));
  }
  if (opt_.rayleigh_stiffness != 0.0) {
    K += asmb_.free_block(SparseMatrix((1 + opt_.alpha) * c1 * opt_.rayleigh_stiffness * K0_));
  }
}

bool NonlinearNewmark::try_step(DynamicState& s, double dt, int& iterations) {
  const double al = opt_.alpha, t1 = s.t + dt;
  const Motion p = prescribed_motion(t1, dt);
  const Eigen::VectorXd f0 = loads_.external_load(s.t), f1 = loads_.external_load(t1);
  const Eigen::VectorXd cv0 = damping_times(s.v);
  const double c0 = 1.0 / (beta_ * dt * dt), c1 = gamma_ / (beta_ * dt);
  DynamicState n = s;  // the iterate
  n.u = asmb_.to_full(asmb_.to_free(s.u), p.u);
  resp_.follow_prescribed(n.u);
  Eigen::VectorXd f_int, d;
  auto kinematics = [&] {           // a, v of the iterate (free DOFs by Newmark, prescribed from p)
    d = resp_.increment(n.u, s.u);  // u_n+1 - u_n; spatial rotation increments (CR11)
    const Eigen::VectorXd a = c0 * (d - dt * s.v) - (0.5 / beta_ - 1.0) * s.a;
    n.a = asmb_.to_full(asmb_.to_free(a), p.a);
    n.v = asmb_.to_full(asmb_.to_free(s.v + dt * ((1.0 - gamma_) * s.a + gamma_ * n.a)), p.v);
  };
  NewtonProblem problem;
  problem.evaluate = [&](Eigen::VectorXd& r, double& r_ref, SparseMatrix& K) {
    kinematics();
    resp_.evaluate(n.u, Kt_, f_int);
    const Eigen::VectorXd inertia = mass_times(n.a), damping = damping_times(n.v);
    r = asmb_.to_free((1 + al) * f1 - al * f0 - inertia - (1 + al) * (damping + f_int) +
                      al * (cv0 + f_int_));
    r_ref = std::max({asmb_.to_free(f1).norm(), asmb_.to_free(f_int).norm(),
                      asmb_.to_free(inertia).norm(), 1e-300});
    effective_tangent(c0, c1, d, K);
  };
  problem.correct = [&](const Eigen::VectorXd& du) {
    resp_.add_correction(n.u, asmb_.to_full(du, Eigen::VectorXd::Zero(n.u.size())));
  };
  try {
    last_ = newton_solve(problem, *solver_, newton_,
                         fmt::format("step {} (t = {:.6g} s)", steps_ + 1, t1));
  } catch (const core::NumericalError& e) {  // singular effective matrix
    last_ = NewtonResult{.converged = false, .reason = e.what()};
  }
  iterations += static_cast<int>(last_.iterations.size());
  if (!last_.converged) {
    resp_.revert();
    return false;
  }
  // f_int and the trial history at the converged iterate (Newton's last evaluation preceded its
  // last correction): one more evaluation per step, for the HHT term and the committed history
  resp_.evaluate(n.u, Kt_, f_int);
  kinematics();
  resp_.commit();
  internal_work_ += 0.5 * (f_int_ + f_int).dot(d);
  external_work_ += 0.5 * (f0 + f1).dot(d);
  f_int_ = f_int;
  n.t = t1;
  s = n;
  return true;
}

bool NonlinearNewmark::advance(DynamicState& s, double dt, int level, NonlinearStepReport& rep) {
  if (try_step(s, dt, rep.iterations)) return true;
  if (level >= newton_.max_cuts) return false;
  spdlog::info("step {} (t = {:.6g} s): {}; bisecting to dt = {:.4g} s", steps_ + 1, s.t + dt,
               last_.reason, dt / 2);
  rep.substeps += 1;
  if (level > 0) return advance(s, dt / 2, level + 1, rep) && advance(s, dt / 2, level + 1, rep);
  // The whole step: when a later substep fails, the converged ones before it are undone (only
  // here, once a bisection is needed, is the committed history copied).
  const DynamicState start = s;
  const NonlinearNewmarkState own = state();
  const StructureResponse::Snapshot committed = resp_.snapshot();
  if (advance(s, dt / 2, 1, rep) && advance(s, dt / 2, 1, rep)) return true;
  s = start;
  f_int_ = own.f_int;
  internal_work_ = own.internal_work;
  external_work_ = own.external_work;
  resp_.restore(committed);
  return false;
}

NonlinearStepReport NonlinearNewmark::step(DynamicState& s, double h) {
  NonlinearStepReport rep;
  const double t0 = s.t;
  if (!advance(s, h, 0, rep)) {
    throw core::NumericalError(fmt::format(
        "structure: Newton-Raphson failed in time step {} (t = {:.6g} s -> {:.6g} s) after {} "
        "bisections of the step: {}. The structure may be collapsing (a dynamic instability), "
        "or the step is too long: shorten [structure.analysis] dt, or raise max_iterations / "
        "max_cuts in [structure.nonlinear]",
        steps_ + 1, t0, t0 + h, newton_.max_cuts, last_.reason));
  }
  ++steps_;
  return rep;
}

int NonlinearNewmark::failed_dof() const {
  return asmb_.dofs().global_of(last_.worst_dof);
}

NonlinearNewmarkState NonlinearNewmark::state() const {
  return {.f_int = f_int_,
          .internal_work = internal_work_,
          .external_work = external_work_,
          .steps = steps_,
          .tangent_solver = solver_->solver().type()};
}

void NonlinearNewmark::set_state(const NonlinearNewmarkState& s) {
  const int n = asmb_.dofs().total;
  if (s.f_int.size() != n) {
    throw core::InputError(fmt::format(
        "the checkpoint's nonlinear Newmark state has {} DOFs where the case has {}; restart "
        "with the case it was written with",
        s.f_int.size(), n));
  }
  f_int_ = s.f_int;
  internal_work_ = s.internal_work;
  external_work_ = s.external_work;
  steps_ = s.steps;
  const bool cholesky =
      s.tangent_solver == LinearSolver::Type::cholmod && resp_.symmetric_tangent();
  const LinearSolver::Type type = cholesky ? s.tangent_solver : LinearSolver::Type::umfpack;
  if (!solver_ || solver_->solver().type() != type) {
    solver_.emplace(s.tangent_solver, cholesky, asmb_.dofs());
  }
}

Eigen::VectorXd NonlinearNewmark::reactions(const DynamicState& s) const {
  const Eigen::VectorXd all =
      f_int_ + damping_times(s.v) + mass_times(s.a) - loads_.external_load(s.t);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(all.size());
  for (int d : asmb_.dofs().prescribed) r[d] = all[d];
  return r;
}

double NonlinearNewmark::kinetic_energy(const DynamicState& s) const {
  return 0.5 * s.v.dot(mass_times(s.v));
}

}  // namespace seiche::fem
