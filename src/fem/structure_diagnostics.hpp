#pragma once
// The structure's diagnostics written beside its frames: the probe-node displacements
// (structure_nodes.csv columns and rows), support reactions (structure_reactions.csv), the
// largest nodal translation, and error_elements.vtu of a failed nonlinear step.
//
// structure_reactions.csv: one row per support with the sums of the reactions on the DOFs it
// prescribes (a DOF shared by two supports appears in both) and a last row, support = -1, with
// every prescribed DOF counted once (the total reaction): Fx Fy Fz [N], Mx My Mz [N m].
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "fem/structure_response.hpp"
#include "fem/structure_setup.hpp"

namespace seiche::fem {

// "t [s]", then "ux_12 [m]", "uy_12 [m]", "uz_12 [m]" ... for the nodes of the probe set.
std::vector<std::string> probe_columns(const StructureSetup& setup);
// t and the probe nodes' translations of u (0 for a node without DOFs).
std::vector<double> probe_row(const StructureSetup& setup, double t, const Eigen::VectorXd& u);

// The sum of the reactions (all DOFs) over every node: force and moment components.
std::array<double, 6> total_reaction(const StructureSetup& setup, const Eigen::VectorXd& reactions);
// The supports' total force (total_reaction's first three) and their moment about the origin,
// sum over nodes of X_n x F_n + M_n (X_n the reference position: the overturning moment of the
// base reactions): Fx, Fy, Fz [N], Mx, My, Mz [N m], appended to `row`.
void append_reaction_resultant(const StructureSetup& setup, const Eigen::VectorXd& reactions,
                               std::vector<double>& row);
// structure_reactions.csv (see above) in the output folder.
void write_reactions(const StructureSetup& setup, const Eigen::VectorXd& reactions);

// Largest nodal translation |u_i| (rotations excluded) [m].
double max_translation(const StructureSetup& setup, const Eigen::VectorXd& u);

// error_elements.vtu of a failed nonlinear step: the elements around the node of the global DOF
// `dof` (the largest residual) at the last converged state u (frame time `time`), with the
// stresses and material state of the response's committed history. Returns the sentence naming
// it for the error ("; the 4 elements around node 12 at the last converged state: PATH"), or ""
// when no DOF is known (nothing written).
std::string write_error_elements(const StructureSetup& setup, StructureResponse& response, int dof,
                                 const Eigen::VectorXd& u, double time);

}  // namespace seiche::fem
