#pragma once
// Nonlinear static analysis: the equilibrium path f_int(u) = f_ext traced in increments, each
// solved by Newton-Raphson (fem/newton.hpp), with automatic bisection of an increment whose
// iteration fails (theory §14.3). Three path controls:
//
//   load          pseudo-time t from 0 to end_time; loads and prescribed displacements without
//                 a history grow linearly (factor t / end_time), the others follow theirs;
//   displacement  one free DOF u_c goes from 0 to `control_value` in equal increments; the load
//                 factor lambda of the reference loads f_ref is an unknown (Batoz & Dhatt 1979);
//   arc_length    ||du||^2 = dl^2 per increment (Crisfield 1981, cylindrical), lambda unknown;
//                 the root nearest the previous direction; dl adapted to the iterations taken
//                 (dl *= sqrt(desired / iterations)); passes limit points and snap-backs in u.
//
// The bordered solve of the two path-following controls: du = du_r + dlambda du_f with
// du_r = K^-1 r, du_f = K^-1 f_ref, and dlambda from the constraint.
#include <Eigen/Core>
#include <functional>
#include <optional>

#include "fem/external_loads.hpp"
#include "fem/newton.hpp"
#include "fem/structure_response.hpp"

namespace seiche::fem {

enum class PathControl { load, displacement, arc_length };

struct NonlinearStaticOptions {
  PathControl control = PathControl::load;
  int steps = 10;                // increments (arc length: the first arc is 1/steps of the load)
  int max_steps = 1000;          // arc length: most increments
  double end_time = 1.0;         // load control: pseudo-time of the full loads
  double max_load_factor = 1.0;  // arc length: stops once lambda reaches it
  int control_dof = -1;          // global DOF of the displacement control / arc-length stop
  double control_value = 0.0;    // final u_c (displacement); |u_c| stop (arc length, 0: none)
  int desired_iterations = 6;    // step growth / arc adaptation target
  NewtonOptions newton;
  LinearSolver::Type solver = LinearSolver::Type::cholmod;
};

struct StaticState {
  Eigen::VectorXd u;         // all DOFs
  double time = 0.0;         // pseudo-time (load control)
  double load_factor = 0.0;  // lambda: t / end_time under load control
  long step = 0;             // converged increments
  // The path controller, so that a restart continues the same path: the nominal and the next
  // increment size (pseudo-time, u_c or arc length; 0 before the first increment) and the last
  // converged increment on the free DOFs (the arc-length direction; empty before the first).
  double nominal = 0.0, size = 0.0;
  Eigen::VectorXd previous;
  LinearSolver::Type tangent_solver = LinearSolver::Type::cholmod;  // in use (set by step())
};

struct StaticIncrement {
  int iterations = 0;
  int cuts = 0;  // bisections before this increment converged
  std::string reason;
  Eigen::VectorXd reactions;  // f_int - f_ext on the prescribed DOFs (0 on free ones)
  NewtonResult newton;        // the converged iteration's history
};

class NonlinearStatic {
 public:
  NonlinearStatic(StructureResponse& response, const NonlinearStaticOptions& options);
  StaticState initial_state() const;
  // One converged increment from `state` (the initial state, or one a step left: a restart or a
  // restore continues its path exactly), with its bisections; the state is committed (the
  // response's history too) and the path controller's sizes updated. The tangent solver is of
  // the type the state names: kept (with its symbolic analysis) when it is, else made afresh.
  // Throws core::NumericalError after max_cuts bisections, with `state` the last converged one
  // (its next size cut max_cuts times) and the response's history reverted to it.
  StaticIncrement step(StaticState& state);
  // Whether the path has reached its end (load: end_time; displacement: control_value; arc
  // length: max_load_factor, max_steps or the displacement limit).
  bool path_done(const StaticState& state) const;
  // Traces the path from `state` by step() until path_done(); on_step after every increment;
  // stops early when `stop` returns true.
  void run(StaticState& state,
           const std::function<void(const StaticState&, const StaticIncrement&)>& on_step,
           const std::function<bool()>& stop);
  // After a failure: the global DOF with the largest residual at the last iterate (-1: none).
  int failed_dof() const;
  // An external nodal load f_x(t) over all DOFs (fem/external_loads.hpp) added to f_ext at the
  // pseudo-time of each iterate; load control only (InputError under the path-following
  // controls, whose load factor scales a fixed reference load).
  void set_external_load(NodalLoadFunction load);

 private:
  // The tangent solver of the state's type and the nominal increment (first step of a path).
  void prepare(StaticState& s);
  // The next increment's size within what is left of the path (load, displacement control).
  void clamp_size(StaticState& s) const;
  // Commits the converged increment `trial` of `s` (cut `cuts` times before it converged).
  void accept(StaticState& s, StaticState& trial, StaticIncrement& inc, int cuts);
  // f_ext at the iterate (all DOFs), without the follower pressure.
  Eigen::VectorXd external_force(const StaticState& s) const;
  double nominal_size(const StaticState& s);
  double next_size(double size, double nominal, int iterations) const;
  // One increment of size `size` (pseudo-time, u_c, or arc length); false if Newton failed.
  bool increment(StaticState& s, double size, StaticIncrement& inc);
  NewtonProblem problem(StaticState& s, double size);
  void predict_prescribed(StaticState& s, const Eigen::VectorXd& up);
  Eigen::VectorXd bordered(const LinearSolver& K, const Eigen::VectorXd& r, int k, double size,
                           StaticState& s);
  double first_arc_length(const StaticState& s);
  double control_displacement(const StaticState& s) const { return s.u[opt_.control_dof]; }
  [[noreturn]] void fail(const StaticState& s, double size, const NewtonResult& r) const;

  StructureResponse& resp_;
  const Assembler& asmb_;
  NonlinearStaticOptions opt_;
  std::optional<TangentSolver> solver_;
  Eigen::VectorXd f_ref_;     // reference loads (path controls), all DOFs
  SparseMatrix K_;            // last tangent, all DOFs
  Eigen::VectorXd f_int_;     // internal force at the last iterate, all DOFs
  Eigen::VectorXd f_ext_;     // external force at the last iterate (follower pressure too)
  Eigen::VectorXd step_du_;   // increment of the current step so far, free DOFs
  double force_floor_ = 0.0;  // ||K du_p|| of the increment's prescribed motion (force scale)
  NewtonResult last_;
  NodalLoadFunction external_;  // f_x (load control), empty: none
};

}  // namespace seiche::fem
