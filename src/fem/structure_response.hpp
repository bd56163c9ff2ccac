#pragma once
// The structure's internal force and tangent in a nonlinear analysis: the element responses
// with the material history of every integration point (trial/commit/revert, docs/architecture.md),
// assembled over all DOFs.
//
//   f_int(u) = A_e int B^T sigma(eps(u_e), history) dV,   K_t = d f_int / d u     (theory §14)
//
// Kinematics::small      small strains and rotations: u is additive, f_int and K as above.
// Kinematics::corotational
//                        large displacements and rotations with small strains (theory §15): each
//                        element's small-strain response (with its material history) on the
//                        reference geometry is wrapped by the element-independent co-rotational
//                        formulation (fem/corotational.hpp). The response keeps the total
//                        rotation matrix R_a of every 6-DOF node (trial and committed, with the
//                        material history); a correction du updates the translations additively
//                        and the rotations multiplicatively with spatial increments,
//                          x_a <- x_a + du_a,   R_a <- exp([dtheta_a]x) R_a,              (CR10)
//                        and writes the rotation vector log(R_a) (|.| <= pi) into u's rotation
//                        entries for output. The tangent is w.r.t. these spatial increments and
//                        unsymmetric (LU). A node whose three rotation DOFs are all prescribed
//                        takes R_a = exp(theta_a) of the prescribed total rotation vector instead
//                        (exact for any axis; partially prescribed rotations are increments).
//
// Limitations (corotational): small strains; element deformational rotations moderate (the local
// response is linear in them); nodal moments are fixed-axis (conservative only for rotations
// about a fixed axis), pressure and follower loads are not updated with the geometry; evaluate()
// reads R_a from the response, not from u's rotation entries (u and the response must be driven
// together, through add_correction).
#include <Eigen/Core>
#include <vector>

#include "core/types.hpp"
#include "fem/assembly.hpp"
#include "fem/corotational.hpp"
#include "fem/materials/material.hpp"

namespace seiche::fem {

enum class Kinematics { small, corotational };

class StructureResponse {
 public:
  explicit StructureResponse(const Assembler& assembler, Kinematics kinematics = Kinematics::small);

  // Tangent (all DOFs, the assembler's pattern) and internal force at the full displacement
  // vector u; writes the trial history only (the nodal rotations are read, not written).
  void evaluate(const Eigen::VectorXd& u, SparseMatrix& K, Eigen::VectorXd& f);
  // u += du for a correction du over all DOFs; under large rotations the rotation DOFs are
  // updated multiplicatively (CR10). The nonlinear solvers never add to u directly.
  void add_correction(Eigen::VectorXd& u, const Eigen::VectorXd& du);
  // Fully prescribed nodal rotations take R_a = exp(theta_a) of u's rotation entries (CR10), as
  // add_correction does, for a u whose prescribed DOFs were set directly (a time step's u_p(t));
  // `committed`: in the committed state too (the start of an analysis). No-op under small
  // kinematics.
  void follow_prescribed(const Eigen::VectorXd& u, bool committed = false);
  // The increment from the committed state (displacements u0) to u that Newmark's relations and
  // the works are written in: u - u0, and under corotational kinematics on the rotations of 6-DOF
  // nodes the spatial rotation vector dtheta_a = log(R_a R_a,committed^T) (CR11).
  Eigen::VectorXd increment(const Eigen::VectorXd& u, const Eigen::VectorXd& u0) const;
  // A <- A T with T = d increment / d du (du: add_correction's correction) at the increment d:
  // the identity, with H(dtheta_a) on the rotations of 6-DOF nodes (CR12). A over all DOFs in the
  // assembler's pattern; corotational kinematics.
  void apply_increment_jacobian(SparseMatrix& A, const Eigen::VectorXd& d) const;
  void commit();  // the step converged: material history and nodal rotations
  void revert();  // back to the last converged step
  // Whether the tangent is symmetric (Cholesky): no unsymmetric material and small kinematics.
  bool symmetric_tangent() const { return symmetric_ && kinematics_ == Kinematics::small; }
  Kinematics kinematics() const { return kinematics_; }
  // Current (trial) total rotation of node n (identity under small kinematics and for 3-DOF
  // nodes).
  const Mat3& rotation(int node) const { return rotation_[static_cast<std::size_t>(node)]; }

  // The committed state a checkpoint carries (material history, nodal rotations), and its
  // restoration (trial = committed); restore() throws InputError when the sizes do not fit.
  struct Snapshot {
    std::vector<double> history;
    std::vector<Mat3> rotations;
  };
  Snapshot snapshot() const { return {history_.committed, rotation_committed_}; }
  void restore(const Snapshot& s);

  // Element e's displacements for its small-strain response: u_e itself, or (corotational) the
  // deformational displacements in the co-rotated frame (CR2) — what stresses and resultants of
  // the element are computed from.
  void local_displacements(int e, const Eigen::VectorXd& u, ElementVector& ud) const;

  const MaterialHistory& history() const { return history_; }
  MaterialHistory& history() { return history_; }
  // First history point of element e (its points follow contiguously).
  std::size_t first_point(int e) const { return first_[static_cast<std::size_t>(e)]; }
  const Assembler& assembler() const { return asmb_; }

 private:
  void cache_linear_stiffness();
  void element_corotational(int e, const Eigen::VectorXd& u, ElementVector& fe, ElementMatrix& Ke);
  void corotational_element(int e, const Eigen::VectorXd& u, CorotationalElement& ce) const;
  // visit(n, g) for every 6-DOF node n, g its first global DOF.
  template <class Visit>
  void for_each_rotation_node(Visit&& visit) const;

  const Assembler& asmb_;
  Kinematics kinematics_;
  MaterialHistory history_;
  std::vector<std::size_t> first_;
  bool symmetric_ = true;
  std::vector<Mat3> rotation_, rotation_committed_;  // per node (corotational)
  // Corotational: the constant small-strain stiffness of each element whose local response is
  // linear (linear elastic material, no layered section), so that its response is f_d = K_d u_d
  // without integrating the material points again (measured: the structure 44% -> 26% of the
  // coupled gate run's wall time); empty for the others. Memory (dofs of the element)^2 doubles:
  // 23 KB for a 9-node shell, about 1 KB per DOF of a shell mesh.
  std::vector<Eigen::MatrixXd> linear_stiffness_;
};

}  // namespace seiche::fem
