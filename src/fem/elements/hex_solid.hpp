#pragma once
// Quadratic hexahedra: 20-node serendipity and 27-node Lagrange bricks, 3 DOF per node,
// with full (3x3x3) or reduced (2x2x2) Gauss integration.
//
// K = int B^T D B dV, M = int rho N^T N dV, B the small-strain operator in Voigt order
// xx yy zz xy yz zx (Zienkiewicz, Taylor & Zhu, 7th ed., eqs 6.11, 9.1).
// Limitations: 2x2x2 reduced integration of the 20-node brick has communicable spurious modes
// in some meshes (Bathe, FE Procedures, §5.5.6); prefer full integration unless verified.
#include <Eigen/Core>
#include <array>

#include "core/types.hpp"
#include "fem/materials/element_history.hpp"
#include "fem/materials/material.hpp"
#include "fem/shape_functions.hpp"

namespace seiche::fem {

using HexMatrix = Eigen::Matrix<double, 81, 81>;
using HexVector = Eigen::Matrix<double, 81, 1>;

class HexSolid {
 public:
  using Matrix = HexMatrix;  // element matrices, of which dofs() rows and columns are used
  using Vector = HexVector;
  // nodes = 20 or 27; order = Gauss points per direction (3 full, 2 reduced).
  HexSolid(int nodes, const std::array<Vec3, 27>& x, int order);

  int dofs() const { return 3 * node_count_; }
  void stiffness(const Material& material, HexMatrix& K) const;
  // Internal force f = sum w det J B^T sigma(B u_e) and consistent tangent K = sum w det J
  // B^T D_t B at element displacements u_e (small strains); Gauss point p = (order i + j) order
  // + k keeps its history at history.view(p); points() of them.
  void internal_force(const Material& material, const HexVector& ue, const ElementHistory& history,
                      HexVector& f, HexMatrix& K) const;
  int points() const { return order_ * order_ * order_; }
  void mass(double rho, HexMatrix& M) const;
  // Uniform pressure p on local face `face` (see hex_face_nodes), pushing into the brick.
  void pressure_load(int face, double p, HexVector& f) const;
  // Uniform traction q [Pa] (force per area, global axes) on local face `face`.
  void traction_load(int face, const Vec3& q, HexVector& f) const;
  // Stress (Voigt) at natural point from element DOFs.
  Vec6 stress(const Material& material, const Vec3& natural, const HexVector& ue) const;
  // Volume mean of the Gauss-point stresses with their committed history (nonlinear frames;
  // rewrites the trial history with the values it holds after a commit).
  Vec6 mean_stress(const Material& material, const HexVector& ue,
                   const ElementHistory& history) const;
  double volume() const;

 private:
  Eigen::Matrix<double, 6, 81> B_at(const Shape3& s, double& detJ) const;
  template <class Visit>
  void for_each_point(const Material& material, const HexVector& ue, const ElementHistory& history,
                      Visit&& visit) const;
  int node_count_;          // 20 or 27
  std::array<Vec3, 27> x_;  // node coordinates, the first node_count_ used
  int order_;
};

}  // namespace seiche::fem
