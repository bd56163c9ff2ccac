#include "fem/structure_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fem/elements/element_kind.hpp"

namespace seiche::fem {

namespace {

constexpr double factor_fill = 11.0;  // c of c·n·log2(n) (structure_estimate.hpp)

StructureEstimate count(const PatchSpec& p) {
  const std::int64_t full = std::int64_t{2 * p.nx + 1} * (2 * p.ny + 1);
  const std::int64_t centres = p.kind == ElementKind::shell8 ? std::int64_t{p.nx} * p.ny : 0;
  const std::int64_t nodes = full - centres;
  return {.nodes = nodes,
          .elements = std::int64_t{p.nx} * p.ny,
          .dofs = nodes * element_traits(p.kind).dofs_per_node};
}

StructureEstimate count(const BrickBoxSpec& b) {
  const std::int64_t nx = b.n[0], ny = b.n[1], nz = b.n[2];
  std::int64_t nodes = (2 * nx + 1) * (2 * ny + 1) * (2 * nz + 1);
  if (b.element == ElementKind::hex20) {
    const std::int64_t corners = (nx + 1) * (ny + 1) * (nz + 1);
    const std::int64_t edges = nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) +
                               (nx + 1) * (ny + 1) * nz;
    nodes = corners + edges;
  }
  return {.nodes = nodes,
          .elements = nx * ny * nz,
          .dofs = nodes * element_traits(b.element).dofs_per_node};
}

StructureEstimate count(const GmshSpec& g) {
  const GmshCounts c = gmsh_header_counts(g.file);
  const int per_node = g.thickness > 0.0 ? 6 : 3;
  return {.nodes = c.nodes, .elements = c.elements, .dofs = c.nodes * per_node, .exact = false};
}

// The first number of the line after `section` (format 4: "blocks count ..."; 2: "count").
std::int64_t header_count(std::istream& in, const std::string& section, bool format4) {
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(section, 0) != 0) continue;
    if (!std::getline(in, line)) break;
    std::istringstream fields(line);
    std::int64_t first = 0, second = 0;
    fields >> first >> second;
    return format4 ? second : first;
  }
  return 0;
}

}  // namespace

GmshCounts gmsh_header_counts(const std::filesystem::path& file) {
  std::ifstream in(file);  // unreadable: no counts (reading the mesh reports it)
  std::string line;
  double version = 0.0;
  while (std::getline(in, line)) {
    if (line.rfind("$MeshFormat", 0) != 0) continue;
    in >> version;
    break;
  }
  const bool format4 = version >= 4.0;
  GmshCounts c;
  c.nodes = header_count(in, "$Nodes", format4);
  c.elements = header_count(in, "$Elements", format4);  // includes point and line elements
  return c;
}

StructureEstimate estimate_structure(const StructureSpec& spec) {
  StructureEstimate e = std::visit([](const auto& shape) { return count(shape); }, spec.mesh.shape);
  const auto n = static_cast<double>(std::max<std::int64_t>(e.dofs, 2));
  e.factor_nonzeros = factor_fill * n * std::log2(n);  // see structure_estimate.hpp
  const AnalysisSpec& a = spec.analysis;
  if (info(a.type).time_stepping) {
    e.dt = a.newmark.dt;
    e.steps = static_cast<std::int64_t>(std::ceil(a.end_time / a.newmark.dt - 1e-9));
  } else if (a.type == AnalysisType::nonlinear_static) {
    e.steps = a.nonlinear.steps;
  }
  return e;
}

}  // namespace seiche::fem
