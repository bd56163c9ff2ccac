#pragma once
// Small vocabulary shared by the materials: strain/stress vectors of the lamina (5 components:
// eps11 eps22 gamma12 gamma13 gamma23 in the shell's local frame) and of solids (6, Voigt
// xx yy zz xy yz zx with engineering shears), and a view on one point's history.
#include <span>

#include <Eigen/Core>

namespace seiche::fem {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// One integration point's history: `committed` is read-only during a step; `trial` is written by
// the material's update (trial/commit/revert as OpenSees' UniaxialMaterial; docs/architecture.md).
struct HistoryView {
  std::span<const double> committed;
  std::span<double> trial;
};

}  // namespace seiche::fem
