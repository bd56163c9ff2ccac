// Sparse parallel assembly against a dense serial oracle, thread-count independence, and the
// messages of singular systems.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>

#include "core/error.hpp"
#include "fem/element_kernels.hpp"
#include "fem_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {
// A shell plate sharing nodes with nothing plus a brick box: mixed 6- and 3-DOF nodes.
Model mixed_model() {
  Model m = model_with(2.0e11, 0.3, 7850);
  PatchSpec p = rectangle_patch(1.0, 1.0);
  p.nx = p.ny = 3;
  add_patch(m.mesh, p);
  add_brick_box(m.mesh, Vec3(0, 0, -1), Vec3(1, 1, -0.5), {2, 2, 1}, ElementKind::hex27, 0);
  compute_directors(m.mesh);
  return m;
}

// Dense oracle: element matrices added one by one into a dense global matrix.
Eigen::MatrixXd dense_stiffness(const Model& m, const DofMap& dofs) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs.total, dofs.total);
  for (int e = 0; e < m.mesh.elements(); ++e) {
    ElementMatrix Ke;
    element_stiffness(m, e, Ke);
    const auto nodes = m.mesh.element_nodes(e);
    const int dpn = element_dofs_per_node(m, e);
    for (std::size_t a = 0; a < nodes.size(); ++a)
      for (std::size_t b = 0; b < nodes.size(); ++b)
        for (int i = 0; i < dpn; ++i)
          for (int j = 0; j < dpn; ++j)
            K(dofs.first[nodes[a]] + i, dofs.first[nodes[b]] + j) += Ke(dpn * a + i, dpn * b + j);
  }
  return K;
}
}  // namespace

// Same matrix as the dense oracle to round-off (1e-14 of the largest entry: only the summation
// order differs).
TEST(Assembly, SparseEqualsDenseOracle) {
  const Model m = mixed_model();
  const DofMap dofs = number_dofs(m);
  const Assembler a(m, dofs);
  const Eigen::MatrixXd Ks = Eigen::MatrixXd(a.stiffness());
  const Eigen::MatrixXd Kd = dense_stiffness(m, dofs);
  EXPECT_LT((Ks - Kd).cwiseAbs().maxCoeff(), 1e-14 * Kd.cwiseAbs().maxCoeff());
  EXPECT_GT(a.colours(), 1);
}

// Colouring fixes the summation order per entry: 1 and 2 threads give bitwise equal matrices.
TEST(Assembly, ThreadCountDoesNotChangeTheResult) {
  const Model m = mixed_model();
  const DofMap dofs = number_dofs(m);
  const Assembler a(m, dofs);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const SparseMatrix K1 = a.stiffness();
  omp_set_num_threads(2);
  const SparseMatrix K2 = a.stiffness();
  omp_set_num_threads(saved);
  ASSERT_EQ(K1.nonZeros(), K2.nonZeros());
  for (Eigen::Index k = 0; k < K1.nonZeros(); ++k) ASSERT_EQ(K1.valuePtr()[k], K2.valuePtr()[k]);
}

// The free-free block (full and lower triangle) holds exactly the dense oracle's entries whose
// row and column are both free, in the equation numbering.
TEST(Assembly, FreeBlockFullAndLowerMatchTheOracle) {
  Model m = mixed_model();
  support(m, "xmin", "fixed");
  const DofMap dofs = number_dofs(m);
  ASSERT_LT(dofs.free, dofs.total);
  const Assembler a(m, dofs);
  const SparseMatrix K = a.stiffness();
  const Eigen::MatrixXd Kd = dense_stiffness(m, dofs);
  Eigen::MatrixXd expected(dofs.free, dofs.free);
  for (int i = 0; i < dofs.total; ++i)
    for (int j = 0; j < dofs.total; ++j)
      if (dofs.eq[i] >= 0 && dofs.eq[j] >= 0) expected(dofs.eq[i], dofs.eq[j]) = Kd(i, j);
  const double tol = 1e-14 * Kd.cwiseAbs().maxCoeff();
  EXPECT_LT((Eigen::MatrixXd(a.free_block(K)) - expected).cwiseAbs().maxCoeff(), tol);
  const SparseMatrix L = a.free_block(K, true);
  const Eigen::MatrixXd lower = expected.triangularView<Eigen::Lower>();
  EXPECT_LT((Eigen::MatrixXd(L) - lower).cwiseAbs().maxCoeff(), tol);
  for (int j = 0; j < L.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(L, j); it; ++it) ASSERT_GE(it.row(), j);
}

// An unsupported plate: the error names a DOF where the factorisation broke down.
TEST(Assembly, SingularSystemNamesTheDof) {
  Model m = model_with(2.0e11, 0.3);
  PatchSpec p = rectangle_patch(1.0, 1.0);
  p.nx = p.ny = 2;
  add_patch(m.mesh, p);
  pressure(m, 1.0);
  try {
    solve(m);
    FAIL() << "no error";
  } catch (const core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("node "), std::string::npos) << e.what();
  }
  // A brick node with no element stiffness in a DOF cannot occur; a free node without any
  // element is given no DOF. A zero-stiffness DOF (drilling with drill_factor = 0 on a flat
  // plate) is named in the message.
  Model z = model_with(2.0e11, 0.3);
  z.options.drill_factor = 0.0;
  add_patch(z.mesh, p);
  support(z, "xmin", "fixed");
  try {
    solve(z);
    FAIL() << "no error";
  } catch (const core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("rz"), std::string::npos) << e.what();
  }
}
