#include "fem/structure_diagnostics.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "fem/material_state.hpp"
#include "fem/output.hpp"
#include "io/csv_writer.hpp"

namespace seiche::fem {

std::vector<std::string> probe_columns(const StructureSetup& setup) {
  std::vector<std::string> cols = {"t [s]"};
  if (setup.analysis.probe_set.empty()) return cols;
  for (int n : node_set(setup.model.mesh, setup.analysis.probe_set)) {
    for (const char* d : {"ux", "uy", "uz"}) cols.push_back(fmt::format("{}_{} [m]", d, n));
  }
  return cols;
}

std::vector<double> probe_row(const StructureSetup& setup, double t, const Eigen::VectorXd& u) {
  std::vector<double> row = {t};
  if (setup.analysis.probe_set.empty()) return row;
  const DofMap& dofs = setup.dofs;
  for (int n : node_set(setup.model.mesh, setup.analysis.probe_set)) {
    for (int d = 0; d < 3; ++d) row.push_back(dofs.count[n] ? u[dofs.first[n] + d] : 0.0);
  }
  return row;
}

std::array<double, 6> total_reaction(const StructureSetup& setup,
                                     const Eigen::VectorXd& reactions) {
  std::array<double, 6> total{};
  const DofMap& dofs = setup.dofs;
  for (int n = 0; n < setup.model.mesh.nodes(); ++n) {
    for (int d = 0; d < dofs.count[n]; ++d) total[d] += reactions[dofs.first[n] + d];
  }
  return total;
}

void append_reaction_resultant(const StructureSetup& setup, const Eigen::VectorXd& reactions,
                               std::vector<double>& row) {
  const auto force = total_reaction(setup, reactions);
  Vec3 moment = Vec3::Zero();
  const DofMap& dofs = setup.dofs;
  for (int n = 0; n < setup.model.mesh.nodes(); ++n) {
    if (dofs.count[n] < 3) continue;
    const Vec3 f = reactions.segment<3>(dofs.first[n]);
    moment += setup.model.mesh.x[n].cross(f);  // M = X x F (+ the nodal moment below)
    if (dofs.count[n] >= 6) moment += reactions.segment<3>(dofs.first[n] + 3);
  }
  row.insert(row.end(), {force[0], force[1], force[2], moment.x(), moment.y(), moment.z()});
}

void write_reactions(const StructureSetup& setup, const Eigen::VectorXd& reactions) {
  io::CsvWriter csv(setup.out_dir / "structure_reactions.csv",
                    {"support", "Fx [N]", "Fy [N]", "Fz [N]", "Mx [N m]", "My [N m]", "Mz [N m]"});
  const DofMap& dofs = setup.dofs;
  for (std::size_t s = 0; s < setup.model.supports.size(); ++s) {
    const Support& support = setup.model.supports[s];
    std::vector<double> row = {static_cast<double>(s), 0, 0, 0, 0, 0, 0};
    for (int n : support.nodes) {
      for (int d = 0; d < dofs.count[n]; ++d) {
        if (support.dofs[d]) row[1 + d] += reactions[dofs.first[n] + d];
      }
    }
    csv.row(row);
  }
  std::vector<double> total = {-1};
  for (double component : total_reaction(setup, reactions)) total.push_back(component);
  csv.row(total);
}

double max_translation(const StructureSetup& setup, const Eigen::VectorXd& u) {
  double largest = 0.0;
  const DofMap& dofs = setup.dofs;
  for (int n = 0; n < setup.model.mesh.nodes(); ++n) {
    for (int d = 0; d < std::min(3, dofs.count[n]); ++d) {
      largest = std::max(largest, std::abs(u[dofs.first[n] + d]));
    }
  }
  return largest;
}

std::string write_error_elements(const StructureSetup& setup, StructureResponse& response, int dof,
                                 const Eigen::VectorXd& u, double time) {
  if (dof < 0 || u.size() != setup.dofs.total) return "";
  const int node = setup.dofs.node_of(dof);
  io::UnstructuredGrid grid = structure_grid(setup.model, setup.dofs, u, time, &response);
  for (io::DataArray& d : material_state_arrays(response)) grid.cell_data.push_back(std::move(d));
  const std::vector<int> cells = elements_of_node(setup.model.mesh, node);
  const std::filesystem::path path = setup.out_dir / "error_elements.vtu";
  io::write_vtu(path, subset_cells(grid, cells));
  return fmt::format("; the {} elements around node {} at the last converged state: {}",
                     cells.size(), node, path.string());
}

}  // namespace seiche::fem
