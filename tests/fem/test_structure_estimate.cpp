// fem/structure_estimate: node, element and DOF counts of mesh specs against the meshes the
// generators build, and a Gmsh file's header counts against the reader.
// Reference: fem::add_patch, fem::add_brick_box and fem::read_gmsh on the same specs; exact.
#include <gtest/gtest.h>

#include "fem/elements/element_kind.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/mesh.hpp"
#include "fem/mesh_generators.hpp"
#include "fem/structure_estimate.hpp"

namespace seiche::fem {
namespace {

StructureSpec with_mesh(MeshSpec mesh) {
  StructureSpec spec;
  spec.mesh = std::move(mesh);
  return spec;
}

TEST(StructureEstimate, ShellPatchesCountedExactly) {
  for (const ElementKind kind : {ElementKind::shell8, ElementKind::shell9}) {
    for (const auto& [nx, ny] : {std::pair{1, 1}, {3, 5}, {8, 2}}) {
      PatchSpec p = rectangle_patch(1.0, 0.7);
      p.nx = nx;
      p.ny = ny;
      p.kind = kind;
      Mesh mesh;
      add_patch(mesh, p);
      const StructureEstimate e = estimate_structure(with_mesh({.shape = p}));
      EXPECT_EQ(e.nodes, mesh.nodes());
      EXPECT_EQ(e.elements, mesh.elements());
      EXPECT_EQ(e.dofs, 6 * mesh.nodes());
    }
  }
}

TEST(StructureEstimate, BrickBoxesCountedExactly) {
  for (const ElementKind kind : {ElementKind::hex20, ElementKind::hex27}) {
    const BrickBoxSpec b{.min = Vec3::Zero(), .max = Vec3(2, 1, 1), .n = {4, 2, 3}, .element = kind};
    Mesh mesh;
    add_brick_box(mesh, b.min, b.max, b.n, b.element, 0);
    const StructureEstimate e = estimate_structure(with_mesh({.shape = b}));
    EXPECT_EQ(e.nodes, mesh.nodes());
    EXPECT_EQ(e.elements, mesh.elements());
    EXPECT_EQ(e.dofs, 3 * mesh.nodes());
  }
}

TEST(StructureEstimate, GmshHeaderGivesTheNodeCount) {
  const std::filesystem::path file =
      std::filesystem::path(SEICHE_SOURCE_DIR) / "cases/structure_mcneice_slab/quarter.msh";
  Mesh mesh;
  read_gmsh(file, 0.04445, 0, mesh);
  const StructureEstimate e = estimate_structure(with_mesh({.shape = GmshSpec{file, 0.04445}}));
  EXPECT_FALSE(e.exact);
  EXPECT_EQ(e.nodes, mesh.nodes());
  EXPECT_GE(e.elements, mesh.elements());  // the header counts point and line elements too
}

}  // namespace
}  // namespace seiche::fem
