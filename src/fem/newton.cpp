#include "fem/newton.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "core/error.hpp"

namespace seiche::fem {

TangentSolver::TangentSolver(LinearSolver::Type type, bool symmetric, const DofMap& dofs)
    : solver_(symmetric ? type : LinearSolver::Type::umfpack), dofs_(dofs) {}

void TangentSolver::factor(const SparseMatrix& K) {
  try {
    solver_.refactor(K, dofs_);
  } catch (const core::NumericalError& e) {
    if (solver_.type() != LinearSolver::Type::cholmod) throw;
    spdlog::info("tangent stiffness not positive definite ({}); continuing with UMFPACK LU",
                 e.what());
    solver_ = LinearSolver(LinearSolver::Type::umfpack);
    solver_.factor(K, dofs_);
  }
}

namespace {

int largest_entry(const Eigen::VectorXd& r) {
  Eigen::Index i = 0;
  if (r.size() > 0) r.cwiseAbs().maxCoeff(&i);
  return static_cast<int>(i);
}

void log_iteration(const std::string& label, int k, const NewtonIteration& it, bool info) {
  const auto level = info ? spdlog::level::info : spdlog::level::debug;
  spdlog::log(level, "{} newton {:2d}: residual {:.3e}, displacement {:.3e}, energy {:.3e}", label,
              k, it.residual, it.displacement, it.energy);
}

}  // namespace

NewtonResult newton_solve(const NewtonProblem& p, TangentSolver& solver, const NewtonOptions& o,
                          const std::string& label) {
  NewtonResult out;
  Eigen::VectorXd r, step_increment;
  SparseMatrix K;
  double r_ref = 0.0, energy0 = 0.0;
  for (int k = 0; k <= o.max_iterations; ++k) {
    p.evaluate(r, r_ref, K);
    const double rn = r.norm();
    if (!std::isfinite(rn)) {
      out.reason = "non-finite residual";
      return out;
    }
    if (k > 0 && rn > o.divergence * r_ref) {
      out.reason = fmt::format("diverging (residual {:.2e} times the force scale)", rn / r_ref);
      out.worst_dof = largest_entry(r);
      return out;
    }
    // (not under path following: its first bordered solve is what takes the step)
    const bool at_floor = rn <= o.residual_floor;  // round-off (or an exact zero)
    if (k == 0 && !p.solve && (rn <= o.residual_tolerance * r_ref || at_floor)) {
      out.converged = true;
      out.reason = fmt::format("converged at the predictor: residual {:.2e} <= {:g}",
                               rn / std::max(r_ref, 1e-300), o.residual_tolerance);
      return out;
    }
    if (k == o.max_iterations) break;
    solver.factor(K);
    const Eigen::VectorXd du = p.solve ? p.solve(solver.solver(), r, k) : solver.solver().solve(r);
    if (k == 0) {
      step_increment = Eigen::VectorXd::Zero(du.size());
      energy0 = std::abs(du.dot(r));
    }
    step_increment += du;
    NewtonIteration it;
    it.residual = rn / std::max(r_ref, 1e-300);
    it.displacement = du.norm() / std::max(step_increment.norm(), 1e-300);
    it.energy = std::abs(du.dot(r)) / std::max(energy0, 1e-300);
    out.iterations.push_back(it);
    if (o.monitor || spdlog::should_log(spdlog::level::debug))
      log_iteration(label, k, it, o.monitor);
    p.correct(du);
    const bool residual_ok = it.residual <= o.residual_tolerance || at_floor;
    const bool disp_ok = k > 0 && it.displacement <= o.displacement_tolerance;
    const bool energy_ok = k > 0 && it.energy <= o.energy_tolerance;
    if (k > 0 && residual_ok && (disp_ok || energy_ok || at_floor)) {
      out.converged = true;
      out.reason = fmt::format(
          "converged in {} iterations: residual {:.2e} <= {:g} and {}", k + 1, it.residual,
          o.residual_tolerance,
          disp_ok ? fmt::format("displacement {:.2e} <= {:g}", it.displacement,
                                o.displacement_tolerance)
                  : fmt::format("energy {:.2e} <= {:g}", it.energy, o.energy_tolerance));
      return out;
    }
  }
  out.reason = fmt::format("no convergence in {} iterations (residual {:.2e})", o.max_iterations,
                           out.iterations.empty() ? 0.0 : out.iterations.back().residual);
  out.worst_dof = largest_entry(r);
  return out;
}

}  // namespace seiche::fem
