#pragma once
// Sparse assembly with the pattern built once (node graph expanded to DOFs, CSC, full storage)
// and element colouring: elements of one colour share no node, so each colour is assembled in
// parallel (OpenMP) without atomics or locks, and the sum order per entry is fixed: results are
// bitwise independent of the thread count.
#include <Eigen/SparseCore>
#include <functional>
#include <vector>

#include "fem/added_mass.hpp"
#include "fem/dof_map.hpp"
#include "fem/element_kernels.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class Assembler {
 public:
  Assembler(const Model& model, const DofMap& dofs);

  // Global matrices over all DOFs (free and prescribed).
  SparseMatrix stiffness() const;
  SparseMatrix consistent_mass() const;
  Eigen::VectorXd lumped_mass() const;  // diagonal
  // The Westergaard added mass of the model's wet faces (fem/added_mass.hpp), over all DOFs in
  // the matrices' pattern: each wet node's 3 x 3 block on its translations (computed once).
  bool has_added_mass() const { return !added_.empty(); }
  SparseMatrix added_mass() const;
  // The mass of the inertia forces of the dynamic analyses: the structure's own mass plus the
  // added mass (consistent_mass() and lumped_mass() stay the structure's own: its weight, its
  // mass-proportional damping). The lumped form needs diagonal blocks (faces normal to an
  // axis): core::InputError otherwise.
  SparseMatrix total_consistent_mass() const;
  Eigen::VectorXd total_lumped_mass() const;
  // Internal force f_e and tangent K_e of element e, filled by the callee; called concurrently
  // for the elements of one colour (which share no node), so it may write per-element state.
  using ElementResponse = std::function<void(int e, ElementVector& fe, ElementMatrix& Ke)>;
  // Global tangent and internal force over all DOFs from the element responses (the pattern and
  // colours of the linear matrices; one std::function call per element, not per point).
  void assemble_response(const ElementResponse& response, SparseMatrix& K,
                         Eigen::VectorXd& f) const;
  // Element DOF values of a full vector, in element order (node by node).
  void gather(int e, const Eigen::VectorXd& u, ElementVector& ue) const;
  // Adds an element vector (element order) into the full vector f: gather's transpose.
  void scatter_vector(int e, const Eigen::Ref<const Eigen::VectorXd>& fe, Eigen::VectorXd& f) const;

  // External load vector over all DOFs at time t (nodal, pressure, traction, hydrostatic, body
  // loads x histories).
  Eigen::VectorXd load(double t) const { return load(t, 1.0); }
  // As load(t), with the loads that have no history scaled by `ramp` (nonlinear static: they
  // grow linearly over the pseudo-time, as in a static step of Abaqus).
  Eigen::VectorXd load(double t, double ramp) const;
  // With ElementOptions::follower_pressure the pressure loads are not in load(): they act on
  // the current geometry x = X + u (translations of u), added here to f_ext, and their load
  // stiffness dF/du is subtracted from K (Newton's matrix K_t - dF/du; unsymmetric). Shell
  // faces only.
  void add_follower_pressure(const Eigen::VectorXd& u, double t, double ramp,
                             Eigen::VectorXd& f_ext, SparseMatrix& K) const;
  // Prescribed displacement values at time t over all DOFs (0 on free DOFs).
  Eigen::VectorXd prescribed(double t) const { return prescribed(t, 1.0); }
  Eigen::VectorXd prescribed(double t, double ramp) const;
  // Whether some load or prescribed displacement has a time history.
  bool has_histories() const;

  // Free-free block of a global matrix (pattern mapping built once); `lower_only` keeps the lower
  // triangle, all that CHOLMOD reads (half the memory to touch).
  SparseMatrix free_block(const SparseMatrix& A, bool lower_only = false) const;
  Eigen::VectorXd to_free(const Eigen::VectorXd& full) const;
  // Full vector from free values and the prescribed values `fixed` (full size).
  Eigen::VectorXd to_full(const Eigen::VectorXd& free, const Eigen::VectorXd& fixed) const;

  int colours() const { return static_cast<int>(colour_start_.size()) - 1; }
  const DofMap& dofs() const { return dofs_; }
  const Model& model() const { return model_; }

 private:
  enum class Kind { stiffness, mass };
  void build_pattern();
  void build_colours();
  void build_loads();
  void build_added_mass();
  SparseMatrix empty_matrix() const;
  SparseMatrix assemble(Kind kind) const;
  template <class Work>
  void for_each_element(Work&& work) const;
  void scatter_matrix(int e, const ElementMatrix& Ke, double* values) const;

  const Model& model_;
  const DofMap& dofs_;
  std::vector<int> outer_, inner_;  // CSC pattern over all DOFs
  std::vector<int> elem_off_;       // element e: pair offsets at elem_off_[e]..
  std::vector<int> pair_offset_;    // (a, b) -> row offset of node a in columns of node b
  std::vector<int> colour_start_, colour_elems_;
  std::vector<int> ff_outer_, ff_inner_, ff_src_;  // free-free block and its source positions
  std::vector<Eigen::VectorXd> load_vectors_;      // one per load (unit history)
  std::vector<const TimeFunction*> load_histories_;
  std::vector<NodalAddedMass> added_;  // wet nodes' blocks
};

}  // namespace seiche::fem
