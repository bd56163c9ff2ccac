#pragma once
// Nonlinear transient analysis: the HHT-alpha / Newmark step of fem/transient.hpp with the
// internal force f_int(u) of the materials (and the co-rotational kinematics when the response
// has them), solved by Newton-Raphson per step (theory §14.4):
//
//   r(u) = (1+al) f_{n+1} - al f_n - M a_{n+1} - (1+al)(C v_{n+1} + f_int(u)) + al (C v_n +
//   f_int,n) a_{n+1} = (u - u_n - dt v_n) / (beta dt^2) - (1/(2 beta) - 1) a_n v_{n+1} = v_n + dt
//   ((1 - gamma) a_n + gamma a_{n+1}) K_eff = M / (beta dt^2) + (1+al) (gamma / (beta dt) C + K_t),
//
// C = a_M M + b_K K_0 (K_0: the initial elastic stiffness; Rayleigh damping on the tangent would
// make damping grow with stiffness loss the wrong way round and is not offered). A Westergaard
// added mass (fem/added_mass.hpp) is in the inertia M a and the ground-motion load, not in C's
// a_M M (the structure's own mass there; theory-fem.md §18). Prescribed DOFs
// follow u_p(t) with central-difference v_p, a_p as in the linear Newmark. A step whose Newton
// iteration fails is bisected into two half steps (recursively, at most max_cuts levels); the
// caller still sees one step of dt. Energies: kinetic 1/2 v^T M v and the work of the internal
// forces W_int = sum 1/2 (f_int,n + f_int,n+1) . (u_n+1 - u_n) (stored + dissipated), so that
// W_ext - W_damp - W_int - E_kin checks the balance.
//
// Large rotations (Kinematics::corotational; theory §15, "Time integration", CR11-CR12): the
// rotation entries of v and a are the spatial angular velocity w and acceleration dw/dt (global
// axes), u's are log R_a (output only), and u_{n+1} - u_n above is the step's increment d
// (StructureResponse::increment): the spatial rotation vector dtheta with R_{n+1} =
// exp([dtheta]x) R_n on the rotations. This is the incremental rotation update of Simo & Vu-Quoc
// (1988, CMAME 66) with Newmark's relations on vectors of fixed axes (added without transport),
// consistent to second order: exp([dt w + dt^2/2 dw/dt]x) R(t) = R(t + dt) + O(dt^3). The mass
// matrix stays the reference one: exact for the translations (additive vectors); a flat shell's
// nodal rotary inertia is isotropic (rho h^3/12 I, the drilling inertia included), so it is
// invariant under rotation and has no gyroscopic term; neglected: the rotation of the skew
// inter-node coupling [V_a x V_b]x of curved shells' consistent mass (O(h_e/R) of the rotary
// inertia, itself O(h^2/L^2) of the translational). Newton's tangent has M T(d), T = dd/d(du)
// (H(dtheta) on the rotations), and the works are summed over d, so the discrete balance holds
// as with small kinematics. Stiffness-proportional damping is refused (K_0 v damps rigid
// rotations of the elements); prescribed rotations: central differences of u_p (the spatial
// angular velocity for a fixed axis).
//
// Restart: state() / set_state() carry what the solver holds besides the DynamicState and the
// response's committed history (StructureResponse::snapshot()): f_int at the last converged
// state, the work sums, the step count and the tangent solver in use (CHOLMOD, or UMFPACK once a
// tangent was not positive definite). Restored with the DynamicState and the response snapshot
// of the same step, the continuation is bitwise that of an uninterrupted run (same thread count),
// from a checkpoint file as from a copy in memory.
#include <Eigen/Core>
#include <optional>

#include "fem/external_loads.hpp"
#include "fem/newton.hpp"
#include "fem/structure_response.hpp"
#include "fem/transient.hpp"

namespace seiche::fem {

// Load increments of the static start (static_state).
inline constexpr int static_start_increments = 10;

struct NonlinearStepReport {
  int iterations = 0;  // Newton iterations over all substeps
  int substeps = 1;    // 1, or more after bisections
};

// The solver's own part of a checkpoint (see above).
struct NonlinearNewmarkState {
  Eigen::VectorXd f_int;  // internal force at the last converged state (all DOFs)
  double internal_work = 0.0, external_work = 0.0;
  long steps = 0;
  LinearSolver::Type tangent_solver = LinearSolver::Type::cholmod;
};

class NonlinearNewmark {
 public:
  NonlinearNewmark(StructureResponse& response, const NewmarkOptions& newmark,
                   const NewtonOptions& newton, LinearSolver::Type solver);
  // At rest (free DOFs) at t0, prescribed DOFs moving as u_p(t0); a_0 from equilibrium.
  DynamicState initial_state(double t0 = 0.0);
  // At rest in static equilibrium under the loads f(t0) (a coupling's initial fluid load): the
  // nonlinear static problem f_int(u) = lambda f(t0) solved by Newton for lambda = k / n, k = 1..n
  // (n = static_start_increments: a proportional load path, the material history committed after
  // each increment; the prescribed DOFs at u_p(t0) throughout); then v = v_p and a_0 from
  // equilibrium, as initial_state. The works count from this state. Throws core::NumericalError
  // naming the increment where Newton fails.
  DynamicState static_state(double t0 = 0.0);
  // One step of dt (committing the material history); throws core::NumericalError naming the
  // step and time after max_cuts bisections, with the state, the response's history and the
  // energies left at the start of the step (the last converged step; none of its substeps).
  NonlinearStepReport step(DynamicState& state) { return step(state, opt_.dt); }
  // The same with a step of h (a sub-step of a coupling's reduced step).
  NonlinearStepReport step(DynamicState& state, double h);
  // An external nodal load f_x(t) over all DOFs added to the model's loads and ground motion
  // (fem/external_loads.hpp), evaluated at the times of every (sub)step; set it before
  // initial_state().
  void set_external_load(NodalLoadFunction load) { loads_.set_external(std::move(load)); }
  double kinetic_energy(const DynamicState& s) const;
  // The support reactions at the last converged state s (all DOFs, 0 on the free ones):
  // f_int + C v + M a - f on the prescribed DOFs (as Newmark::reactions).
  Eigen::VectorXd reactions(const DynamicState& s) const;
  double internal_work() const { return internal_work_; }
  double external_work() const { return external_work_; }
  long steps() const { return steps_; }
  // After a failed step: the global DOF with the largest residual at its last iterate (-1: none).
  int failed_dof() const;

  NonlinearNewmarkState state() const;
  // Continues from `s` (instead of initial_state(), or back to a saved state); throws
  // core::InputError when f_int does not fit the model. The tangent solver keeps its symbolic
  // analysis when it is of the type `s` names (a restore in memory is cheap), else starts afresh
  // of that type.
  void set_state(const NonlinearNewmarkState& s);

 private:
  struct Motion {
    Eigen::VectorXd u, v, a;
  };
  Motion prescribed_motion(double t, double dt) const;
  // At rest at u (prescribed DOFs moving as p) at t0, a from equilibrium; f_int_ at u.
  DynamicState at_rest(Eigen::VectorXd u, const Motion& p, double t0);
  // One load increment of static_state: Newton on f_int(u) = lambda f to convergence.
  void static_increment(Eigen::VectorXd& u, const Eigen::VectorXd& f, int k, int n);
  Eigen::VectorXd mass_times(const Eigen::VectorXd& x) const;  // all DOFs
  Eigen::VectorXd damping_times(const Eigen::VectorXd& x) const;
  // The effective tangent of the Newton iteration from K_t (Kt_) with c0 = 1/(beta dt^2), c1 =
  // gamma/(beta dt), at the step's increment d (StructureResponse::increment).
  void effective_tangent(double c0, double c1, const Eigen::VectorXd& d, SparseMatrix& K) const;
  void effective_mass_with_added(double c0, double c1, const Eigen::VectorXd& d,
                                 SparseMatrix& K) const;
  // Tries one (sub)step of size dt from `s`; false (state untouched) when Newton failed.
  bool try_step(DynamicState& s, double dt, int& iterations);
  // (Sub)step `level` of the bisection; false when it failed after max_cuts levels (level 0,
  // the whole step: with everything back at its start).
  bool advance(DynamicState& s, double dt, int level, NonlinearStepReport& report);

  StructureResponse& resp_;
  const Assembler& asmb_;
  NewmarkOptions opt_;
  NewtonOptions newton_;
  double beta_, gamma_;
  SparseMatrix M_, K0_, Kt_;  // M_ empty when lumped (corotational: the lumped diagonal)
  Eigen::VectorXd mdiag_;     // lumped mass (all DOFs)
  // With an added mass and a_M != 0: the structure's own mass for C (as M_ and mdiag_); else
  // M_ serves.
  bool own_damping_mass_ = false;
  SparseMatrix Md_;
  Eigen::VectorXd mddiag_;
  // The damping's mass times x (all DOFs).
  Eigen::VectorXd damping_mass_times(const Eigen::VectorXd& x) const;
  void set_up_mass();
  ExternalLoads loads_;
  // (optional: set_state() replaces it)
  std::optional<TangentSolver> solver_;
  Eigen::VectorXd f_int_;  // at the last converged state
  double internal_work_ = 0.0, external_work_ = 0.0;
  long steps_ = 0;
  NewtonResult last_;
};

}  // namespace seiche::fem
