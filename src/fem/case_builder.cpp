#include "fem/case_builder.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "fem/added_mass.hpp"
#include "fem/dof_map.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/hydrostatic_load.hpp"
#include "fem/mesh_generators.hpp"

namespace seiche::fem {

namespace {

// Adds the elements of one mesh shape, all of `material`.
struct AddMesh {
  Mesh& mesh;
  int material;
  void operator()(PatchSpec patch) const {
    patch.material = material;
    add_patch(mesh, patch);
  }
  void operator()(const BrickBoxSpec& box) const {
    add_brick_box(mesh, box.min, box.max, box.n, box.element, material);
  }
  void operator()(const GmshSpec& gmsh) const {
    read_gmsh(gmsh.file, gmsh.thickness, material, mesh);
  }
};

// Every element added from `first` on gets the mesh's section; a layered section needs shells
// whose thickness holds its bars.
void assign_section(const StructureSpec& spec, int first, Model& m) {
  m.element_section.resize(static_cast<std::size_t>(m.mesh.elements()), -1);
  const int section = spec.mesh.section;
  if (section < 0) return;
  const SectionSpec& ss = spec.sections[static_cast<std::size_t>(section)];
  for (int e = first; e < m.mesh.elements(); ++e) {
    if (!element_traits(m.mesh.kind[e]).through_thickness_section) {
      spec.mesh.material_origin.fail("the layered section \"" + ss.section.name +
                                     "\" needs shell elements, not bricks");
    }
    for (const LayeredSection::Bar& bar : ss.section.bars) {
      if (!(std::abs(bar.z) < 0.5 * m.mesh.thickness[e])) {
        ss.rebar_origin.fail(
            fmt::format("a bar layer at z = {:g} m lies outside the shell of element "
                        "{} (thickness {:g} m: |z| < h/2 needed)",
                        bar.z, e, m.mesh.thickness[e]));
      }
    }
    m.element_section[static_cast<std::size_t>(e)] = section;
  }
}

void build_mesh(const StructureSpec& spec, Model& m) {
  const int first = m.mesh.elements();
  std::visit(AddMesh{m.mesh, spec.mesh.material}, spec.mesh.shape);
  compute_directors(m.mesh);
  assign_section(spec, first, m);
}

// The node nearest to p (the first of equal distances).
int nearest_node(const Mesh& mesh, const Vec3& p) {
  int best = 0;
  for (int i = 1; i < mesh.nodes(); ++i) {
    if ((mesh.x[i] - p).squaredNorm() < (mesh.x[best] - p).squaredNorm()) best = i;
  }
  return best;
}

// The nodes nearest to the set's points, each within its tolerance (0: any distance).
std::vector<int> nodes_nearest(const NodeSetSpec& set, const Mesh& mesh) {
  std::vector<int> nodes;
  for (const Vec3& p : set.points) {
    const int n = nearest_node(mesh, p);
    const double d = (mesh.x[n] - p).norm();
    if (set.tolerance > 0.0 && d > set.tolerance) {
      set.points_origin.fail(
          fmt::format("the node nearest to ({}, {}, {}) is {:.4g} m away (node {}), "
                      "more than tolerance = {:.4g} m: check the point's units and "
                      "coordinates",
                      p.x(), p.y(), p.z(), d, n, set.tolerance));
    }
    nodes.push_back(n);
  }
  return nodes;
}

// The nodes inside the set's box (with a slack of 1e-9 of its diagonal); at least one.
std::vector<int> nodes_inside(const NodeSetSpec& set, const Mesh& mesh) {
  const Vec3 &lo = (*set.box)[0], &hi = (*set.box)[1];
  const double slack = 1e-9 * std::max(1.0, (hi - lo).norm());
  std::vector<int> nodes;
  for (int i = 0; i < mesh.nodes(); ++i) {
    const Vec3& x = mesh.x[i];
    if ((x.array() >= lo.array() - slack).all() && (x.array() <= hi.array() + slack).all()) {
      nodes.push_back(i);
    }
  }
  if (nodes.empty()) set.box_origin.fail("no node of the mesh lies inside the box");
  return nodes;
}

// A [[structure.node_sets]] entry: its nodes sorted, each once.
void add_node_set(const NodeSetSpec& set, Mesh& mesh) {
  if (mesh.node_sets.count(set.name)) {
    set.name_origin.fail("a node set \"" + set.name +
                         "\" exists already (from the mesh); choose another name");
  }
  std::vector<int> nodes = nodes_nearest(set, mesh);
  if (set.box) {
    const std::vector<int> inside = nodes_inside(set, mesh);
    nodes.insert(nodes.end(), inside.begin(), inside.end());
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  mesh.node_sets[set.name] = std::move(nodes);
}

// The supports and loads on the sets of the mesh.
void add_supports_and_loads(const StructureSpec& spec, Model& m) {
  for (const OnSet<Support>& s : spec.supports) {
    m.supports.push_back(s.item);
    m.supports.back().nodes = node_set(m.mesh, s.set.name);
  }
  for (const OnSet<NodalLoad>& l : spec.nodal_loads) {
    m.nodal_loads.push_back(l.item);
    m.nodal_loads.back().nodes = node_set(m.mesh, l.set.name);
  }
  for (const OnSet<PressureLoad>& l : spec.pressure_loads) {
    m.pressure_loads.push_back(l.item);
    m.pressure_loads.back().faces = face_set(m.mesh, l.set.name);
  }
  for (const OnSet<TractionLoad>& l : spec.traction_loads) {
    m.traction_loads.push_back(l.item);
    m.traction_loads.back().faces = face_set(m.mesh, l.set.name);
  }
  for (const HydrostaticSpec& l : spec.hydrostatic_loads) {
    m.hydrostatic_loads.push_back(l.on.item);
    m.hydrostatic_loads.back().faces = face_set(m.mesh, l.on.set.name);
  }
  m.body_loads = spec.body_loads;
}

// A hydrostatic load's set must reach below its level (else it is dry: almost surely a mistake).
void check_hydrostatic_levels(const StructureSpec& spec, const Model& m) {
  if (spec.hydrostatic_loads.empty()) return;
  const DofMap dofs = number_dofs(m);
  for (std::size_t i = 0; i < spec.hydrostatic_loads.size(); ++i) {
    const HydrostaticSpec& l = spec.hydrostatic_loads[i];
    const auto [lo, hi] = faces_z_range(m, dofs, m.hydrostatic_loads[i].faces);
    if (lo < l.on.item.level) continue;
    l.level_origin.fail(fmt::format(
        "the face set \"{}\" lies entirely above the still-water level {:g} m (z from {:g} to "
        "{:g} m): the hydrostatic load would be zero; set level above {:g} m",
        l.on.set.name, l.on.item.level, lo, hi, lo));
  }
}

// The total added mass of a set and its resultant's height (theory-fem.md §18: 7/12 rho H^2 b
// at 0.4 H for a vertical face of width b reaching the bottom).
void log_added_mass(const Model& m, const DofMap& dofs, const AddedMass& added) {
  const AddedMassSummary s = summarize_added_mass(m, dofs, added);
  const double H = added.level - added.bottom;
  spdlog::info(
      "structure: Westergaard added mass on \"{}\": {:.6g} kg (x/y/z {:.6g}/{:.6g}/{:.6g} kg) "
      "over {:.6g} m^2 wet, water level {:g} m, bottom {:g} m (H = {:g} m); resultant at "
      "{:.6g} m above the bottom ({:.4f} H)",
      added.name, s.mass, s.normal_mass.x(), s.normal_mass.y(), s.normal_mass.z(), s.wet_area,
      added.level, added.bottom, H, s.centroid - added.bottom,
      s.mass > 0.0 ? (s.centroid - added.bottom) / H : 0.0);
}

// The [[structure.added_mass]] entries on their face sets, the bottom defaulting to the set's
// lowest point; a set all above the water (or all below a given bottom) is warned of: it has
// no added mass. Logs each set's total and the height of its resultant.
void add_added_masses(const StructureSpec& spec, Model& m) {
  if (spec.added_masses.empty()) return;
  const DofMap dofs = number_dofs(m);
  for (const AddedMassSpec& a : spec.added_masses) {
    AddedMass added = a.on.item;
    added.faces = a.on.set.origin.prefix_errors([&] { return face_set(m.mesh, a.on.set.name); });
    const auto [lo, hi] = faces_z_range(m, dofs, added.faces);
    if (!a.bottom_given) added.bottom = std::min(lo, added.level);
    if (lo >= added.level || hi <= added.bottom) {
      spdlog::warn(
          "{} the face set \"{}\" (z from {:g} to {:g} m) lies entirely outside the water "
          "between the bottom {:g} m and the water level {:g} m: it gets no added mass",
          a.level_origin.where(), added.name, lo, hi, added.bottom, added.level);
    }
    m.added_masses.push_back(std::move(added));
    log_added_mass(m, dofs, m.added_masses.back());
  }
}

// Nonlinear analyses take every law; the shell-layer laws (concrete, rebar) need shells.
void check_nonlinear_materials(const StructureSpec& spec, const Model& m) {
  for (int e = 0; e < m.mesh.elements(); ++e) {
    const auto k = static_cast<std::size_t>(m.mesh.material[e]);
    if (element_traits(m.mesh.kind[e]).through_thickness_section || !is_lamina_only(m.materials[k]))
      continue;
    spec.materials[k].type_origin.fail(
        material_type_name(m.materials[k]) +
        " is a law for shell layers (plane stress) only, and the mesh has bricks "
        "made of it; use j2_plasticity or linear_elastic for bricks");
  }
}

// A follower pressure acts on shell faces only.
void check_follower_pressure(const StructureSpec& spec, const Model& m) {
  if (!m.options.follower_pressure) return;
  for (const PressureLoad& l : m.pressure_loads) {
    for (const Face& f : l.faces) {
      if (!element_traits(m.mesh.kind[f.element]).follower_pressure) {
        spec.follower_pressure_origin.fail(
            "follower pressure acts on shell faces only, and a pressure "
            "load is on brick faces");
      }
    }
  }
}

// The control node: the one node of control_set, or the node nearest to control_point; -1.
int control_node(const ControlNodeSpec& control, const Mesh& mesh) {
  if (control.point) return nearest_node(mesh, *control.point);
  if (control.set.name.empty()) return -1;
  const std::vector<int>& nodes = node_set(mesh, control.set.name);
  if (nodes.size() != 1) {
    control.set.origin.fail("the control set \"" + control.set.name + "\" has " +
                            std::to_string(nodes.size()) +
                            " nodes; give a set of exactly one node (or control_point)");
  }
  return nodes.front();
}

// Linear analyses: a nonlinear material is refused at its `type` key, or replaced by its
// elastic part when [structure.analysis] elastic_materials = true; layered sections are refused.
void linear_materials(const StructureSpec& spec, Model& m) {
  if (!m.sections.empty() && std::any_of(m.element_section.begin(), m.element_section.end(),
                                         [](int i) { return i >= 0; })) {
    spec.mesh.material_origin.fail(
        fmt::format("a layered section needs a nonlinear analysis: "
                    "set [structure.analysis] type = \"{}\"",
                    name(AnalysisType::nonlinear_static)));
  }
  for (const int i : m.mesh.material) {
    const auto k = static_cast<std::size_t>(i);
    if (!is_nonlinear(m.materials[k])) continue;
    if (spec.analysis.elastic_materials) {
      m.materials[k] = elastic_part(m.materials[k]);
      continue;
    }
    spec.materials[k].type_origin.fail(
        material_type_name(m.materials[k]) +
        fmt::format(" is nonlinear and this analysis is linear: set [structure.analysis] "
                    "type = \"{}\", use type = \"linear_elastic\", or set "
                    "[structure.analysis] elastic_materials = true to run it with its "
                    "elastic constants E, nu only",
                    name(AnalysisType::nonlinear_static)));
  }
}

}  // namespace

StructureCase build_structure(const StructureSpec& spec) {
  StructureCase c{.model = {}, .analysis = spec.analysis};
  Model& m = c.model;
  for (const MaterialSpec& material : spec.materials) {
    m.material_names.push_back(material.name);
    m.materials.push_back(material.law);
  }
  m.options = spec.options;
  for (const SectionSpec& section : spec.sections) m.sections.push_back(section.section);
  build_mesh(spec, m);
  for (const NodeSetSpec& set : spec.node_sets) add_node_set(set, m.mesh);
  add_supports_and_loads(spec, m);
  check_hydrostatic_levels(spec, m);
  add_added_masses(spec, m);
  m.ground_motions = spec.ground_motions;
  if (info(c.analysis.type).nonlinear) {
    check_nonlinear_materials(spec, m);
    check_follower_pressure(spec, m);
    c.analysis.control_node = control_node(spec.control, m.mesh);
  } else {
    linear_materials(spec, m);
  }
  if (!c.analysis.probe_set.empty()) node_set(m.mesh, c.analysis.probe_set);  // exists?
  return c;
}

}  // namespace seiche::fem
