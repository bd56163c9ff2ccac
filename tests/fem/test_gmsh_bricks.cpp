// Gmsh .msh 4 import of 20- and 27-node hexahedra (types 17, 12): node order against Gmsh's
// documented ordering (Gmsh reference manual, section "Node ordering"). The files in data/ are
// written by hand in that ordering, with node i at x = A u_i + b (u_i its natural coordinates
// in the manual's drawing, A a general affine map), so any error in the reader's Gmsh -> VTK map
// puts some node away from A hex_node(a) + b and breaks the constant-strain energy.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "fem/element_family.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {

Mat3 affine_map() {
  Mat3 A;
  A << 1, 0.25, 0, 0.125, 0.75, 0, 0, 0.25, 0.5;
  return A;
}
const Vec3 offset(3, -1, 2);

Model read_brick(const char* file) {
  Model m = model_with(2.0e5, 0.3);
  read_gmsh(std::string(SEICHE_SOURCE_DIR) + "/tests/fem/data/" + file, 0.0, 0, m.mesh);
  return m;
}

}  // namespace

class GmshBrick : public ::testing::TestWithParam<int> {};

// Every node lands at A hex_node(a) + b in seiche's (VTK) order: exact (all values are dyadic
// rationals, printed exactly in the file).
TEST_P(GmshBrick, NodesMatchDocumentedOrdering) {
  const int n = GetParam();
  const Model m = read_brick(n == 20 ? "hex20_gmsh_order.msh" : "hex27_gmsh_order.msh");
  ASSERT_EQ(m.mesh.elements(), 1);
  EXPECT_EQ(m.mesh.kind[0], n == 20 ? ElementKind::hex20 : ElementKind::hex27);
  const auto nodes = m.mesh.element_nodes(0);
  ASSERT_EQ(static_cast<int>(nodes.size()), n);
  for (int a = 0; a < n; ++a) {
    const auto u = hex_node(a);
    const Vec3 expected = affine_map() * Vec3(u[0], u[1], u[2]) + offset;
    EXPECT_EQ((m.mesh.x[nodes[a]] - expected).norm(), 0.0) << "VTK node " << a;
  }
  EXPECT_EQ(m.mesh.node_sets.at("solid").size(), static_cast<std::size_t>(n));
}

// Volume 8 det A = 2.875, and the strain energy of a linear displacement u = G x equals
// 1/2 V eps : D : eps (constant strain, exact for an affine brick with 3x3x3 points). Tolerance
// 1e-12 relative (round-off of 27-point sums). A permuted node makes the map non-affine: the
// volume and the energy change.
TEST_P(GmshBrick, ConstantStrainEnergyIsExact) {
  const int n = GetParam();
  const Model m = read_brick(n == 20 ? "hex20_gmsh_order.msh" : "hex27_gmsh_order.msh");
  const double V = 8 * affine_map().determinant();
  EXPECT_NEAR(make_hex(m, 0).volume(), V, 1e-12 * V);
  Mat3 G;
  G << 1e-3, 2e-4, -3e-4, 5e-4, -7e-4, 1e-4, 0, 3e-4, 6e-4;
  ElementMatrix K;
  element_stiffness(m, 0, K);
  ElementVector u(3 * n);
  const auto nodes = m.mesh.element_nodes(0);
  for (int a = 0; a < n; ++a) u.segment<3>(3 * a) = G * m.mesh.x[nodes[a]];
  const Mat3 eps = 0.5 * (G + G.transpose());
  const double E = 2.0e5, nu = 0.3, lam = E * nu / ((1 + nu) * (1 - 2 * nu)),
               mu = E / (2 * (1 + nu));
  const double energy =
      0.5 * V * (lam * eps.trace() * eps.trace() + 2 * mu * (eps.array() * eps.array()).sum());
  EXPECT_NEAR(0.5 * u.dot(K * u), energy, 1e-12 * energy);
}

INSTANTIATE_TEST_SUITE_P(Fem, GmshBrick, ::testing::Values(20, 27));
