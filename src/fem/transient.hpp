#pragma once
// Linear transient analysis with the Newmark family in the HHT-alpha form (Hilber, Hughes &
// Taylor 1977, Earthq. Eng. Struct. Dyn. 5, eq. 2.3):
//   M a_{n+1} + (1+alpha)(C v_{n+1} + K u_{n+1}) - alpha (C v_n + K u_n)
//       = (1+alpha) f_{n+1} - alpha f_n,
//   u_{n+1} = u_n + dt v_n + dt^2 ((1/2 - beta) a_n + beta a_{n+1}),
//   v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1}),
// alpha in [-1/3, 0], beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha (alpha = 0: average
// acceleration, unconditionally stable, no numerical damping). Rayleigh damping C = a_M M + b_K K.
// With a Westergaard added mass M_a (fem/added_mass.hpp) the inertia and the ground-motion load
// take M + M_a and the damping C = a_M M + b_K K the structure's own M only (theory-fem.md §18:
// the added mass stands for the water's inertia, which dissipates nothing).
// The effective matrix M + (1+alpha)(gamma dt C + beta dt^2 K) is factorised once (CHOLMOD);
// a step of another length h (the sub-steps of a coupling's reduced step) factorises its own
// once and keeps it.
//
// State (u, v, a, t) is plain data apart from the algorithm (docs/architecture.md), so a checkpoint
// is a copy of it.
//
// Prescribed (time-dependent) displacements u_p(t) drive the free DOFs through the effective load
// f_f - M_fp a_p - C_fp v_p - K_fp u_p (Bathe 1996 §9.2.4 / Clough & Penzien §26-2), with
// v_p, a_p the central differences of u_p(t) over +-dt (error (Omega dt)^2 / 12 relative for a
// harmonic motion; a kink in a piecewise-linear history becomes an impulse spread over 2 dt).
// The state carries u, v, a on the prescribed DOFs too. The model's ground motions load it in
// relative coordinates by -M iota a_g(t) with this analysis's mass, and an external nodal load
// f_x(t) (a coupling's) adds to f (fem/external_loads.hpp).
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/external_loads.hpp"
#include "fem/linear_solver.hpp"

namespace seiche::fem {

struct DynamicState {
  Eigen::VectorXd u, v, a;  // all DOFs
  double t = 0.0;
  Eigen::VectorXd f;  // effective load on the free DOFs at t (set by equilibrate/step)
};

struct NewmarkOptions {
  double dt = 1e-3;
  double alpha = 0.0;  // HHT alpha in [-1/3, 0]
  bool lumped_mass = false;
  double rayleigh_mass = 0.0;       // a_M [1/s]
  double rayleigh_stiffness = 0.0;  // b_K [s]
};

// The shortest sub-step a Newmark analysis divides its step into: dt / 2^max_substep_level (a
// coupling's reduced step, fem/analyses/newmark_analysis.hpp).
inline constexpr int max_substep_level = 10;

class Newmark {
 public:
  Newmark(const Assembler& assembler, const NewmarkOptions& options);
  // Initial state at t0: free DOFs at rest at u = 0, prescribed DOFs moving as u_p(t0), v_p(t0),
  // a_p(t0); free accelerations from equilibrium.
  DynamicState initial_state(double t0 = 0.0) const;
  // At rest in static equilibrium at t0 under the loads f(t0) (a coupling's initial fluid load):
  // K_ff u_f = f_f - K_fp u_p - C_fp v_p, v_f = 0, a_f from equilibrium (0 without prescribed
  // motion), so that a load present at t = 0 is not a step load.
  DynamicState static_state(double t0 = 0.0) const;
  // Sets the free accelerations from equilibrium at the state's u, v, t and the prescribed
  // motion: a_f = M_ff^-1 (f - K u - C v - M_fp a_p)_f.
  void equilibrate(DynamicState& state) const;
  // Advances `state` by one step dt, or by h (a sub-step; its effective matrix factorised on
  // first use and kept).
  void step(DynamicState& state) const { step(state, opt_.dt); }
  void step(DynamicState& state, double h) const;
  // An external nodal load f_x(t) over all DOFs added to the model's loads and ground motion
  // (fem/external_loads.hpp); set it before initial_state().
  void set_external_load(NodalLoadFunction load) { loads_.set_external(std::move(load)); }
  // 1/2 v^T M v over all DOFs (prescribed ones included).
  double kinetic_energy(const DynamicState& s) const;
  double strain_energy(const DynamicState& s) const;
  const SparseMatrix& stiffness() const { return K_; }
  // The support reactions at state s (all DOFs, 0 on the free ones): K u + C v + M a - f on the
  // prescribed DOFs, f with the ground-motion forces: the force of the supports on the structure.
  Eigen::VectorXd reactions(const DynamicState& s) const;

 private:
  struct Motion {
    Eigen::VectorXd u, v, a;  // prescribed displacement, velocity, acceleration (full, 0 on free)
  };
  Motion prescribed_motion(double t) const;
  Eigen::VectorXd mass_times(const Eigen::VectorXd& x) const;       // free DOFs
  Eigen::VectorXd full_mass_times(const Eigen::VectorXd& x) const;  // all DOFs
  // The mass of C = a_M M + b_K K: the structure's own (the inertia mass without added mass).
  Eigen::VectorXd damping_mass_times(const Eigen::VectorXd& x) const;       // free DOFs
  Eigen::VectorXd full_damping_mass_times(const Eigen::VectorXd& x) const;  // all DOFs
  void set_up_mass(const Assembler& asmb);
  // f - K_fp u_p - C_fp v_p on the free DOFs (the HHT-weighted part of the effective load).
  Eigen::VectorXd free_load(double t, const Motion& p) const;
  // M + (1+alpha)(gamma h C + beta h^2 K) on the free DOFs, factorised (HHT 1977, eq. 2.3).
  LinearSolver factor_effective(double h) const;
  // The factorised effective matrix of a step of h.
  const LinearSolver& effective(double h) const;
  const Assembler& asmb_;
  NewmarkOptions opt_;
  double beta_, gamma_;
  SparseMatrix K_, M_, Kff_, Mff_;      // M_, Mff_ empty when lumped
  SparseMatrix Kp_, Mp_;                // the prescribed rows of K and M (Mp_ empty when lumped)
  Eigen::VectorXd mdiag_, mdiag_full_;  // lumped mass on the free / all DOFs
  SparseMatrix Mlumped_ff_;  // the lumped free mass as a diagonal matrix (empty when consistent)
  // With an added mass and a_M != 0: the structure's own mass for the damping (consistent: all
  // DOFs, free block, prescribed rows; lumped: free and all DOFs); else the inertia mass serves.
  bool own_damping_mass_ = false;
  SparseMatrix Md_, Mdff_, Mdp_;
  Eigen::VectorXd mddiag_, mddiag_full_;
  LinearSolver effective_, mass_solver_;
  // The effective matrices of the sub-step lengths met so far (a handful: powers of two of dt).
  mutable std::vector<std::pair<double, LinearSolver>> substep_effective_;
  ExternalLoads loads_;
};

}  // namespace seiche::fem
