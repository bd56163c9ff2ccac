#include "fem/structure_estimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "fem/elements/element_kind.hpp"

namespace seiche::fem {

namespace {

// The fits of structure_estimate.hpp: the factor's fill (c of c·n·log2(n) for shells, of c·n^1.5
// for bricks) and a stiffness matrix row's entries, by element kind.
constexpr double shell_factor_fill = 11.0;
constexpr double hex20_factor_fill = 3.45;
constexpr double hex27_factor_fill = 2.68;

double row_entries(ElementKind kind) {
  switch (kind) {
    case ElementKind::shell8:
      return 92.0;
    case ElementKind::shell9:
      return 95.0;
    case ElementKind::hex20:
      return 165.0;
    case ElementKind::hex27:
      return 182.0;
  }
  return 95.0;
}

double factor_nonzeros(ElementKind kind, std::int64_t dofs) {
  const auto n = static_cast<double>(std::max<std::int64_t>(dofs, 2));
  switch (kind) {
    case ElementKind::hex20:
      return hex20_factor_fill * std::pow(n, 1.5);
    case ElementKind::hex27:
      return hex27_factor_fill * std::pow(n, 1.5);
    default:
      return shell_factor_fill * n * std::log2(n);
  }
}

StructureEstimate count(const PatchSpec& p) {
  const std::int64_t full = std::int64_t{2 * p.nx + 1} * (2 * p.ny + 1);
  const std::int64_t centres = p.kind == ElementKind::shell8 ? std::int64_t{p.nx} * p.ny : 0;
  const std::int64_t nodes = full - centres;
  return {.nodes = nodes,
          .elements = std::int64_t{p.nx} * p.ny,
          .dofs = nodes * element_traits(p.kind).dofs_per_node,
          .nodes_per_element = p.kind == ElementKind::shell8 ? 8 : 9};
}

// Nodes of a 20-node (or, `full`, 27-node) brick mesh's a × b face of elements.
std::int64_t face_nodes(std::int64_t a, std::int64_t b, bool full) {
  if (full) return (2 * a + 1) * (2 * b + 1);
  return (a + 1) * (b + 1) + a * (b + 1) + (a + 1) * b;
}

StructureEstimate count(const BrickBoxSpec& b) {
  const std::int64_t nx = b.n[0], ny = b.n[1], nz = b.n[2];
  std::int64_t nodes = (2 * nx + 1) * (2 * ny + 1) * (2 * nz + 1);
  if (b.element == ElementKind::hex20) {
    const std::int64_t corners = (nx + 1) * (ny + 1) * (nz + 1);
    const std::int64_t edges =
        nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz;
    nodes = corners + edges;
  }
  return {.nodes = nodes,
          .elements = nx * ny * nz,
          .dofs = nodes * element_traits(b.element).dofs_per_node,
          .nodes_per_element = b.element == ElementKind::hex20 ? 20 : 27};
}

StructureEstimate count(const GmshSpec& g) {
  const GmshCounts c = gmsh_header_counts(g.file);
  const int per_node = g.thickness > 0.0 ? 6 : 3;
  return {.nodes = c.nodes,
          .elements = c.elements,
          .dofs = c.nodes * per_node,
          .nodes_per_element = c.nodes_per_element > 0 ? c.nodes_per_element : 9,
          .exact = false};
}

ElementKind kind_of(int nodes_per_element) {
  switch (nodes_per_element) {
    case 8:
      return ElementKind::shell8;
    case 20:
      return ElementKind::hex20;
    case 27:
      return ElementKind::hex27;
    default:
      return ElementKind::shell9;
  }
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

// Elements per Gmsh type in the $Elements section `in` is at (after its "$Elements" line):
// format 4 from its block headers ("dim entity type count", the count's lines skipped), format
// 2 from the second field of every element line.
std::map<int, std::int64_t> element_types(std::istream& in, bool format4) {
  std::map<int, std::int64_t> types;
  std::string line;
  if (!std::getline(in, line)) return types;
  std::int64_t first = 0;
  std::istringstream(line) >> first;  // format 4: blocks; 2: elements
  for (std::int64_t k = 0; k < first && std::getline(in, line); ++k) {
    std::istringstream fields(line);
    std::int64_t a = 0, b = 0, type = 0, count = 0;
    if (format4) {
      fields >> a >> b >> type >> count;
      types[static_cast<int>(type)] += count;
      for (std::int64_t i = 0; i < count; ++i) {
        in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      }
    } else {
      fields >> a >> type;
      ++types[static_cast<int>(type)];
    }
  }
  return types;
}

// The nodes of the set `name` (the probe set): see structure_estimate.hpp.
std::int64_t set_nodes(const StructureSpec& spec, const StructureEstimate& e,
                       const std::string& name) {
  if (name.empty()) return 0;
  if (name == "all") return e.nodes;
  for (const NodeSetSpec& n : spec.node_sets) {
    if (n.name == name && !n.box) return static_cast<std::int64_t>(n.points.size());
  }
  const auto fallback = static_cast<std::int64_t>(std::sqrt(static_cast<double>(e.nodes)));
  if (const auto* p = std::get_if<PatchSpec>(&spec.mesh.shape)) {
    if (name == p->edges[0] || name == p->edges[1]) return 2 * std::int64_t{p->ny} + 1;
    if (name == p->edges[2] || name == p->edges[3]) return 2 * std::int64_t{p->nx} + 1;
  } else if (const auto* b = std::get_if<BrickBoxSpec>(&spec.mesh.shape)) {
    const std::array<const char*, 6> faces = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    for (int f = 0; f < 6; ++f) {
      if (name != faces[f]) continue;
      const int d = f / 2;
      return face_nodes(b->n[(d + 1) % 3], b->n[(d + 2) % 3], b->element == ElementKind::hex27);
    }
  }
  return fallback;
}

// The values in the structure's CSV files at the end of the run (structure_estimate.hpp).
double csv_values(const StructureSpec& spec, const StructureEstimate& e) {
  const AnalysisSpec& a = spec.analysis;
  const double probes = 1.0 + 3.0 * static_cast<double>(e.probe_nodes);
  const auto supports = static_cast<double>(spec.supports.size());
  const auto steps = static_cast<double>(e.steps);
  switch (a.type) {
    case AnalysisType::linear_static:
      return 7.0 * (supports + 1.0) + probes;
    case AnalysisType::modal:
      return 12.0 * a.modes;
    case AnalysisType::nonlinear_static: {
      const bool control = spec.control.point.has_value() || !spec.control.set.name.empty();
      return (steps + 1.0) * (6.0 + (control ? 1.0 : 0.0) + 3.0 * supports + probes);
    }
    case AnalysisType::linear_transient:
    case AnalysisType::nonlinear_transient:
      break;
  }
  const double energy = a.type == AnalysisType::nonlinear_transient ? 10.0 : 9.0;
  const double ground = spec.ground_motions.empty() ? 0.0 : 3.0;
  const std::int64_t every = std::max<long>(a.row_every, 1);
  const auto rows = static_cast<double>(e.steps / every + 1 + (e.steps % every != 0 ? 1 : 0));
  return rows * (energy + ground + probes);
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
  while (std::getline(in, line) && line.rfind("$Elements", 0) != 0) {
  }
  const std::map<int, std::int64_t> types = element_types(in, format4);
  const auto of = [&](int type) {
    const auto it = types.find(type);
    return it == types.end() ? std::int64_t{0} : it->second;
  };
  // Gmsh types (gmsh_reader.cpp): 17 hex20, 12 hex27; 16 quad8, 10 quad9.
  const bool bricks = of(17) + of(12) > 0;
  const std::int64_t first = bricks ? of(17) : of(16), second = bricks ? of(12) : of(10);
  c.elements = first + second;
  if (c.elements > 0)
    c.nodes_per_element = bricks ? (first >= second ? 20 : 27) : (first >= second ? 8 : 9);
  return c;
}

StructureEstimate estimate_structure(const StructureSpec& spec) {
  StructureEstimate e = std::visit([](const auto& shape) { return count(shape); }, spec.mesh.shape);
  const ElementKind kind = kind_of(e.nodes_per_element);
  e.matrix_nonzeros = row_entries(kind) * static_cast<double>(e.dofs);
  e.factor_nonzeros = factor_nonzeros(kind, e.dofs);  // see structure_estimate.hpp
  const AnalysisSpec& a = spec.analysis;
  if (info(a.type).time_stepping) {
    e.dt = a.newmark.dt;
    e.steps = static_cast<std::int64_t>(std::ceil(a.end_time / a.newmark.dt - 1e-9));
  } else if (a.type == AnalysisType::nonlinear_static) {
    e.steps = a.nonlinear.steps;
  }
  e.probe_nodes = set_nodes(spec, e, a.probe_set);
  e.csv_values = csv_values(spec, e);
  return e;
}

}  // namespace seiche::fem
