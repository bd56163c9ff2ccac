#pragma once
// The size of a structure case from its StructureSpec alone, before the mesh exists: what
// `seiche check` and the start of `seiche run` print, and what the run's memory limit judges
// (app/run_estimate.hpp).
//
// Nodes: exact for the generated meshes, from their element counts: a 9-node shell patch of
// nx × ny elements has (2nx + 1)(2ny + 1) nodes, an 8-node one nx·ny fewer (no centre nodes); a
// box of 27-node bricks (2nx + 1)(2ny + 1)(2nz + 1), of 20-node bricks the corner nodes
// (nx + 1)(ny + 1)(nz + 1) plus one per element edge. A Gmsh file: the node count of its $Nodes
// header, read without the nodes themselves (`exact` false: the reader may drop unused nodes).
// DOFs: nodes × the element's DOF per node (6 shells, 3 bricks; a Gmsh mesh with a shell
// thickness: shells), before supports take any out.
//
// Non-zeros of the Cholesky factor: c·n·log2(n) for n DOFs (nested dissection of a 2D mesh), c
// = 11 fitted on CHOLMOD's own figures for 9-node shell plates (bench/RESULTS.md "Run
// estimates"): 10 086 / 41 334 / 87 846 DOFs, 1.12e6 / 7.05e6 / 1.63e7 non-zeros, estimated
// +31% / −1% / −3% (small meshes are overestimated: 2 646 DOFs +80%). A mesh of bricks fills in
// as n^(4/3) and is underestimated.
//
// Steps: transients ceil(t_end / dt) of analysis dt; a nonlinear static path its `steps`
// increments (load control; arc length may take up to max_steps); static and modal: 1.
#include <cstdint>

#include "fem/structure_spec.hpp"

namespace seiche::fem {

struct StructureEstimate {
  std::int64_t nodes = 0;
  std::int64_t elements = 0;
  std::int64_t dofs = 0;
  double factor_nonzeros = 0.0;  // of the Cholesky factor (estimated)
  bool exact = true;    // false: counted from a Gmsh file's header
  double dt = 0.0;      // transients: analysis dt [s]; else 0
  std::int64_t steps = 1;
};

StructureEstimate estimate_structure(const StructureSpec& spec);

// The node and element counts in the $Nodes and $Elements headers of a Gmsh .msh file (format
// 2 or 4), reading its lines without parsing the nodes; 0 for a file it cannot read (the mesh
// reader reports it).
struct GmshCounts {
  std::int64_t nodes = 0;
  std::int64_t elements = 0;
};
GmshCounts gmsh_header_counts(const std::filesystem::path& file);

}  // namespace seiche::fem
