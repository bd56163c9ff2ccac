#pragma once
// Linear static analysis: K_ff u_f = f_f - K_fp u_p; reactions r = K u - f on prescribed DOFs.
#include <Eigen/Core>

#include "fem/assembly.hpp"
#include "fem/external_loads.hpp"
#include "fem/linear_solver.hpp"

namespace seiche::fem {

struct StaticResult {
  Eigen::VectorXd u;          // all DOFs
  Eigen::VectorXd reactions;  // all DOFs (non-zero on prescribed ones)
  double strain_energy = 0.0;
  double assembly_s = 0.0, factor_s = 0.0, solve_s = 0.0;
};

// `external`: an external nodal load f_x(time) added to the model's loads (fem/external_loads.hpp).
StaticResult solve_static(const Assembler& assembler, double time = 0.0,
                          LinearSolver::Type solver = LinearSolver::Type::cholmod,
                          const NodalLoadFunction& external = {});

}  // namespace seiche::fem
