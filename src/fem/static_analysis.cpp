#include "fem/static_analysis.hpp"

#include <chrono>

namespace seiche::fem {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

// K_ff u_f = f_f - K_fp u_p (Bathe, FE Procedures, 2nd ed., §3.3.2 eq. 3.32 partitioned).
StaticResult solve_static(const Assembler& asmb, double time, LinearSolver::Type type,
                          const NodalLoadFunction& external) {
  const Model& model = asmb.model();
  require_linear_materials(model.materials, model.material_names, model.mesh.material,
                           "linear static analysis");
  StaticResult out;
  auto t0 = std::chrono::steady_clock::now();
  const SparseMatrix K = asmb.stiffness();
  const SparseMatrix Kff = asmb.free_block(K, type == LinearSolver::Type::cholmod);
  out.assembly_s = since(t0);
  Eigen::VectorXd f = asmb.load(time);
  add_nodal_load(external, time, f);
  const Eigen::VectorXd up = asmb.prescribed(time);
  const Eigen::VectorXd rhs = asmb.to_free(f - K * up);
  t0 = std::chrono::steady_clock::now();
  LinearSolver solver(type);
  solver.factor(Kff, asmb.dofs());
  out.factor_s = since(t0);
  t0 = std::chrono::steady_clock::now();
  out.u = asmb.to_full(solver.solve(rhs), up);
  out.solve_s = since(t0);
  out.reactions = K * out.u - f;
  for (int g = 0; g < asmb.dofs().total; ++g) {
    if (asmb.dofs().eq[g] >= 0) out.reactions[g] = 0.0;
  }
  out.strain_energy = 0.5 * out.u.dot(K * out.u);
  return out;
}

}  // namespace seiche::fem
