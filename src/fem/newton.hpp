#pragma once
// Full Newton-Raphson iteration on the free DOFs for one increment of a nonlinear analysis,
// shared by the static path following and the Newmark steps (theory §14.2).
//
// Iteration k: r_k = residual at the iterate, K_k its tangent, du_k = K_k^-1 r_k, x += du_k.
// Converged at iterate k when
//   residual      ||r_k|| <= tol_r * r_ref             (r_ref: the force scale of the step)
//   and either
//   displacement  ||du_k|| <= tol_u * ||x - x_0||       (the increment of the step so far)
//   or energy     |du_k . r_k| <= tol_e * |du_0 . r_0|  (Bathe, FE Procedures, §8.4.4)
// (du_k is applied as well); or at once, with no correction, when the residual of the starting
// iterate (the predictor) already meets tol_r (plain Newton only, not path following). Failure:
// max_iterations without convergence, a non-finite residual, or a residual above `divergence` times
// the force scale r_ref; the caller then cuts the step.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/linear_solver.hpp"

namespace seiche::fem {

struct NewtonOptions {
  int max_iterations = 20;
  double residual_tolerance = 1.0e-6;
  double displacement_tolerance = 1.0e-6;
  double energy_tolerance = 1.0e-12;
  double divergence = 1.0e3;  // ||r|| / r_ref that counts as divergence
  int max_cuts = 8;           // step bisections before the analysis gives up
  bool monitor = true;        // a log line per iteration (info; else debug)
  // A residual norm at or below it is round-off: the iterate is converged whatever the
  // displacement and energy criteria say (0: only an exact zero; nonlinear_transient sets it
  // under corotational kinematics).
  double residual_floor = 0.0;
};

struct NewtonIteration {
  double residual = 0.0;      // ||r_k|| / r_ref
  double displacement = 0.0;  // ||du_k|| / ||x - x_0||
  double energy = 0.0;        // |du_k . r_k| / |du_0 . r_0|
};

struct NewtonResult {
  bool converged = false;
  std::string reason;  // which criteria held, or why it failed
  std::vector<NewtonIteration> iterations;
  int worst_dof = -1;  // free equation with the largest residual at the last iterate
};

// The problem of one increment, on the free DOFs.
struct NewtonProblem {
  // Residual r (free DOFs), its force scale r_ref and the tangent (free-free) at the iterate.
  std::function<void(Eigen::VectorXd& r, double& r_ref, SparseMatrix& K)> evaluate;
  // Adds the correction du (free DOFs) to the iterate.
  std::function<void(const Eigen::VectorXd& du)> correct;
  // Correction from the factorised tangent and residual: du = K^-1 r by default; path-following
  // controls (displacement, arc length) replace it with their bordered solution.
  std::function<Eigen::VectorXd(const LinearSolver& K, const Eigen::VectorXd& r, int k)> solve;
};

// The tangent solver of an analysis: Cholesky while the tangent is SPD; LU when the materials
// have unsymmetric tangents, or from the first tangent that is not positive definite (a limit
// point, softening), with one log line.
class TangentSolver {
 public:
  TangentSolver(LinearSolver::Type type, bool symmetric, const DofMap& dofs);
  void factor(const SparseMatrix& K);
  const LinearSolver& solver() const { return solver_; }

 private:
  LinearSolver solver_;
  const DofMap& dofs_;
};

NewtonResult newton_solve(const NewtonProblem& problem, TangentSolver& solver,
                          const NewtonOptions& options, const std::string& label);

}  // namespace seiche::fem
