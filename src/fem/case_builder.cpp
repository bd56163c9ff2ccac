#include "fem/case_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/ground_motion_input.hpp"
#include "fem/mesh_generators.hpp"
#include "fem/schema.hpp"

namespace seiche::fem {

namespace {

constexpr double deg = M_PI / 180.0;

TimeFunction history(const config::TableView& t) {
  TimeFunction f;
  if (!t.has("history")) return f;
  for (const auto& p : t.vec2s("history")) f.t.push_back(p.x()), f.f.push_back(p.y());
  for (std::size_t i = 1; i < f.t.size(); ++i) {
    if (!(f.t[i] > f.t[i - 1])) t.fail("history", "times must increase");
  }
  return f;
}

int material_index(const Model& m, const config::TableView& t) {
  const std::string name = t.string("material");
  for (std::size_t i = 0; i < m.material_names.size(); ++i) {
    if (m.material_names[i] == name) return static_cast<int>(i);
  }
  std::string msg =
      "unknown material \"" + name + "\"; defined: " +
      (m.material_names.empty() ? std::string("(none)") : core::join(m.material_names));
  const std::string near = core::nearest(name, m.material_names);
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  t.fail("material", msg);
}

PatchSpec shell_patch(const config::TableView& t) {
  const std::string type = t.string("type");
  PatchSpec p;
  if (type == "rectangle") {
    p = rectangle_patch(t.real("lx"), t.real("ly"), t.real("skew") * deg);
    const Vec3 o = t.vec3("origin");
    auto base = p.map;
    p.map = [base, o](double s, double u) { return Vec3(base(s, u) + o); };
  } else if (type == "cylinder") {
    p = cylinder_patch(t.vec3("origin"), t.real("radius"), t.real("angle0") * deg,
                       t.real("angle1") * deg, t.real("length"));
  } else {
    p = sphere_patch(t.vec3("centre"), t.real("radius"), t.real("polar0") * deg,
                     t.real("polar1") * deg, t.real("azimuth0") * deg, t.real("azimuth1") * deg);
  }
  p.nx = static_cast<int>(t.integer("nx"));
  p.ny = static_cast<int>(t.integer("ny"));
  p.kind = element_kind(t.string("element"));
  p.thickness = t.real("thickness");
  return p;
}

// The mesh's `material`: a material (section -1) or a layered section (its matrix material).
struct MeshMaterial {
  int material = 0;
  int section = -1;
};

MeshMaterial mesh_material(const Model& m, const config::TableView& t) {
  const std::string name = t.string("material");
  for (std::size_t i = 0; i < m.sections.size(); ++i) {
    if (m.sections[i].name == name) return {m.sections[i].matrix, static_cast<int>(i)};
  }
  return {material_index(m, t), -1};
}

// Every element added from `first` on gets `section`; a layered section needs shells whose
// thickness holds its bars.
void assign_section(const config::TableView& t, const config::TableView& structure, int first,
                    int section, Model& m) {
  m.element_section.resize(static_cast<std::size_t>(m.mesh.elements()), -1);
  if (section < 0) return;
  const LayeredSection& ls = m.sections[static_cast<std::size_t>(section)];
  for (int e = first; e < m.mesh.elements(); ++e) {
    if (!is_shell(m.mesh.kind[e])) {
      t.fail("material",
             "the layered section "
             " + ls.name + "
             " needs shell elements, not bricks");
    }
    for (const LayeredSection::Bar& bar : ls.bars) {
      if (!(std::abs(bar.z) < 0.5 * m.mesh.thickness[e])) {
        structure.table("sections")
            .table(ls.name)
            .fail("rebar",
                  fmt::format("a bar layer at z = {:g} m lies outside the shell of element "
                              "{} (thickness {:g} m: |z| < h/2 needed)",
                              bar.z, e, m.mesh.thickness[e]));
      }
    }
    m.element_section[static_cast<std::size_t>(e)] = section;
  }
}

void build_mesh(const config::TableView& t, const std::filesystem::path& dir,
                const config::TableView& structure, Model& m) {
  const std::string type = t.string("type");
  const MeshMaterial mm = mesh_material(m, t);
  const int mat = mm.material, first = m.mesh.elements();
  if (type == "box") {
    add_brick_box(m.mesh, t.vec3("min"), t.vec3("max"),
                  {static_cast<int>(t.integer("nx")), static_cast<int>(t.integer("ny")),
                   static_cast<int>(t.integer("nz"))},
                  element_kind(t.string("element")), mat);
  } else if (type == "gmsh") {
    read_gmsh(dir / t.string("file"), t.has("thickness") ? t.real("thickness") : 0.0, mat, m.mesh);
  } else {
    PatchSpec p = shell_patch(t);
    p.material = mat;
    add_patch(m.mesh, p);
  }
  compute_directors(m.mesh);
  assign_section(t, structure, first, mm.section, m);
}

// [structure.sections.NAME]: matrix layers and bar layers (fem/model.hpp LayeredSection).
LayeredSection layered_section(const std::string& name, const config::TableView& t,
                               const Model& m) {
  LayeredSection ls;
  ls.name = name;
  ls.matrix = material_index(m, t);
  ls.layers = static_cast<int>(t.integer("layers"));
  if (is_nonlinear(m.materials[static_cast<std::size_t>(ls.matrix)]) &&
      std::holds_alternative<RebarLayer>(m.materials[static_cast<std::size_t>(ls.matrix)])) {
    t.fail("material", "the matrix of a section cannot be a rebar law (it is uniaxial)");
  }
  if (!t.has("rebar")) return ls;
  const std::string steel = t.string("rebar_material");
  if (steel.empty()) t.fail("rebar", "bar layers need rebar_material = \"NAME\" (a rebar law)");
  int bar_law = -1;
  for (std::size_t i = 0; i < m.material_names.size(); ++i) {
    if (m.material_names[i] == steel) bar_law = static_cast<int>(i);
  }
  if (bar_law < 0 ||
      !std::holds_alternative<RebarLayer>(m.materials[static_cast<std::size_t>(bar_law)])) {
    t.fail("rebar_material",
           "\"" + steel + "\" is not a [structure.materials.NAME] with type = \"rebar\"");
  }
  for (const Vec3& b : t.vec3s("rebar")) {
    if (!(b.y() > 0.0)) t.fail("rebar", "the bar area per unit width must be positive [m^2/m]");
    RebarLayer law = std::get<RebarLayer>(m.materials[static_cast<std::size_t>(bar_law)]);
    law.angle = b.z() * deg;
    ls.bars.push_back({.z = b.x(), .area = b.y(), .law = law});
  }
  return ls;
}

void add_support(const config::TableView& t, Model& m) {
  Support s;
  s.nodes = node_set(m.mesh, t.string("set"));
  s.history = history(t);
  const std::string type = t.string("type");
  if (type != "dofs") {
    s.dofs = support_mask(type);
    m.supports.push_back(s);
    return;
  }
  static const std::vector<std::string> names = {"ux", "uy", "uz", "rx", "ry", "rz"};
  std::istringstream in(t.string("dofs"));
  std::vector<int> listed;
  for (std::string d; in >> d;) {
    const auto it = std::find(names.begin(), names.end(), d);
    if (it == names.end()) t.fail("dofs", "unknown DOF \"" + d + "\"; valid: " + core::join(names));
    listed.push_back(static_cast<int>(it - names.begin()));
  }
  if (listed.empty()) t.fail("dofs", "type = \"dofs\" needs a list such as dofs = \"ux uz\"");
  const std::vector<double> v =
      t.has("value") ? t.reals("value") : std::vector<double>(listed.size(), 0.0);
  if (v.size() != listed.size()) t.fail("value", "give one value per listed DOF");
  for (std::size_t i = 0; i < listed.size(); ++i)
    s.dofs[listed[i]] = true, s.value[listed[i]] = v[i];
  m.supports.push_back(s);
}

void add_load(const config::TableView& t, Model& m) {
  const std::string type = t.string("type");
  if (type == "nodal_force") {
    m.nodal_loads.push_back(
        {node_set(m.mesh, t.string("set")), t.vec3("force"), t.vec3("moment"), history(t)});
  } else if (type == "pressure") {
    m.pressure_loads.push_back({face_set(m.mesh, t.string("set")), t.real("pressure"), history(t)});
  } else if (type == "traction") {
    m.traction_loads.push_back({face_set(m.mesh, t.string("set")), t.vec3("traction"), history(t)});
  } else {
    m.body_loads.push_back({t.vec3("acceleration"), history(t)});
  }
}

AnalysisSpec analysis(const config::TableView& s) {
  const config::TableView a = s.table("analysis"), d = s.table("damping");
  AnalysisSpec spec;
  spec.type = parse_analysis_type(a.string("type"));
  spec.modes = static_cast<int>(a.integer("modes"));
  spec.lumped_mass = a.boolean("lumped_mass");
  spec.end_time = a.real("end_time");
  spec.output_every = static_cast<int>(a.integer("output_every"));
  spec.newmark = {.dt = a.real("dt"),
                  .alpha = a.real("alpha"),
                  .lumped_mass = spec.lumped_mass,
                  .rayleigh_mass = d.real("mass"),
                  .rayleigh_stiffness = d.real("stiffness")};
  spec.solver = s.string("linear_solver") == "umfpack" ? LinearSolver::Type::umfpack
                                                       : LinearSolver::Type::cholmod;
  spec.probe_set = s.table("output").string("probe_set");
  if (info(spec.type).time_stepping && spec.newmark.dt > spec.end_time) {
    a.fail("dt", "the time step is longer than end_time");
  }
  return spec;
}

// Nonlinear analyses take every law; the shell-layer laws (concrete, rebar) need shells.
void check_nonlinear_materials(const config::TableView& s, const Model& m) {
  for (int e = 0; e < m.mesh.elements(); ++e) {
    const auto k = static_cast<std::size_t>(m.mesh.material[e]);
    if (is_shell(m.mesh.kind[e]) || !is_lamina_only(m.materials[k])) continue;
    s.table("materials")
        .table(m.material_names[k])
        .fail("type", material_type_name(m.materials[k]) +
                          " is a law for shell layers (plane stress) only, and the mesh has bricks "
                          "made of it; use j2_plasticity or linear_elastic for bricks");
  }
}

// The path control and the Newton settings of [structure.nonlinear].
void path_options(const config::TableView& n, AnalysisSpec& spec) {
  NonlinearStaticOptions& o = spec.nonlinear;
  const std::string control = n.string("control");
  o.control = control == "load"           ? PathControl::load
              : control == "displacement" ? PathControl::displacement
                                          : PathControl::arc_length;
  o.steps = static_cast<int>(n.integer("steps"));
  o.max_steps = static_cast<int>(n.integer("max_steps"));
  o.end_time = spec.end_time;
  o.max_load_factor = n.real("max_load_factor");
  o.control_value = n.real("control_value");
  o.desired_iterations = static_cast<int>(n.integer("desired_iterations"));
  o.newton = {.max_iterations = static_cast<int>(n.integer("max_iterations")),
              .residual_tolerance = n.real("residual_tolerance"),
              .displacement_tolerance = n.real("displacement_tolerance"),
              .energy_tolerance = n.real("energy_tolerance"),
              .max_cuts = static_cast<int>(n.integer("max_cuts")),
              .monitor = n.boolean("monitor")};
  o.solver = spec.solver;
}

// Large rotations: static paths only; a follower pressure needs them and load control.
void kinematics_options(const config::TableView& n, AnalysisSpec& spec) {
  spec.kinematics =
      n.string("kinematics") == "corotational" ? Kinematics::corotational : Kinematics::small;
  if (spec.type == AnalysisType::nonlinear_transient &&
      spec.kinematics == Kinematics::corotational) {
    n.fail("kinematics", fmt::format("large rotations in a time integration need a "
                                     "rotation-consistent Newmark update (Simo & Vu-Quoc 1988), "
                                     "which is not implemented: use kinematics = \"small\" for "
                                     "{}, or {}",
                                     name(AnalysisType::nonlinear_transient),
                                     name(AnalysisType::nonlinear_static)));
  }
  if (!n.boolean("follower_pressure")) return;
  if (spec.kinematics != Kinematics::corotational) {
    n.fail("follower_pressure",
           "a follower pressure needs large displacements: set "
           "kinematics = \"corotational\"");
  }
  if (spec.type != AnalysisType::nonlinear_static || spec.nonlinear.control != PathControl::load) {
    n.fail("follower_pressure",
           fmt::format("follower pressure is available in {} with control = \"load\" only, "
                       "for now",
                       name(AnalysisType::nonlinear_static)));
  }
}

// The control DOF's component, and what displacement control needs.
void control_options(const config::TableView& n, AnalysisSpec& spec) {
  static const std::vector<std::string> dofs = {"ux", "uy", "uz", "rx", "ry", "rz"};
  spec.control_component =
      static_cast<int>(std::find(dofs.begin(), dofs.end(), n.string("control_dof")) - dofs.begin());
  if (spec.nonlinear.control != PathControl::displacement) return;
  if (n.string("control_set").empty() && !n.has("control_point")) {
    n.fail("control",
           "displacement control needs control_set (a node set of one node) or "
           "control_point, and control_value");
  }
  if (spec.nonlinear.control_value == 0.0) {
    n.fail("control_value",
           "displacement control needs a non-zero "
           "final value of the control DOF");
  }
}

void nonlinear_options(const config::TableView& s, AnalysisSpec& spec) {
  const config::TableView n = s.table("nonlinear");
  path_options(n, spec);
  kinematics_options(n, spec);
  control_options(n, spec);
}

// The node nearest to p (the first of equal distances).
int nearest_node(const Mesh& mesh, const Vec3& p) {
  int best = 0;
  for (int i = 1; i < mesh.nodes(); ++i) {
    if ((mesh.x[i] - p).squaredNorm() < (mesh.x[best] - p).squaredNorm()) best = i;
  }
  return best;
}

// A [[structure.node_sets]] entry: the nodes nearest to its points and those inside its box,
// sorted, each once.
void add_node_set(const config::TableView& t, Mesh& mesh) {
  const std::string name = t.string("name");
  if (mesh.node_sets.count(name)) {
    t.fail("name",
           "a node set \"" + name + "\" exists already (from the mesh); choose another name");
  }
  if (!t.has("points") && !t.has("box_min") && !t.has("box_max")) {
    t.fail("name", "node set \"" + name + "\" needs points, or box_min and box_max");
  }
  if (t.has("box_min") != t.has("box_max")) {
    t.fail(t.has("box_min") ? "box_min" : "box_max", "give both box_min and box_max");
  }
  std::vector<int> nodes;
  const double tolerance = t.real("tolerance");
  for (const Vec3& p : t.has("points") ? t.vec3s("points") : std::vector<Vec3>{}) {
    const int n = nearest_node(mesh, p);
    const double d = (mesh.x[n] - p).norm();
    if (tolerance > 0.0 && d > tolerance) {
      t.fail("points", fmt::format("the node nearest to ({}, {}, {}) is {:.4g} m away (node {}), "
                                   "more than tolerance = {:.4g} m: check the point's units and "
                                   "coordinates",
                                   p.x(), p.y(), p.z(), d, n, tolerance));
    }
    nodes.push_back(n);
  }
  if (t.has("box_min")) {
    const Vec3 lo = t.vec3("box_min"), hi = t.vec3("box_max");
    const double slack = 1e-9 * std::max(1.0, (hi - lo).norm());
    std::size_t inside = 0;
    for (int i = 0; i < mesh.nodes(); ++i) {
      const Vec3& x = mesh.x[i];
      if ((x.array() >= lo.array() - slack).all() && (x.array() <= hi.array() + slack).all())
        nodes.push_back(i), ++inside;
    }
    if (inside == 0) t.fail("box_min", "no node of the mesh lies inside the box");
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  mesh.node_sets[name] = std::move(nodes);
}

// The control node: the one node of control_set, or the node nearest to control_point; -1.
int control_node(const config::TableView& n, const Mesh& mesh) {
  const std::string set = n.string("control_set");
  if (!set.empty() && n.has("control_point")) {
    n.fail("control_point", "give either control_set or control_point, not both");
  }
  if (n.has("control_point")) return nearest_node(mesh, n.vec3("control_point"));
  if (set.empty()) return -1;
  const std::vector<int>& nodes = node_set(mesh, set);
  if (nodes.size() != 1) {
    n.fail("control_set", "the control set \"" + set + "\" has " + std::to_string(nodes.size()) +
                              " nodes; give a set of exactly one node (or control_point)");
  }
  return nodes.front();
}

// Linear analyses: a nonlinear material is refused at its `type` key, or replaced by its
// elastic part when [structure.analysis] elastic_materials = true; layered sections are refused.
void linear_materials(const config::TableView& s, Model& m) {
  if (!m.sections.empty() && std::any_of(m.element_section.begin(), m.element_section.end(),
                                         [](int i) { return i >= 0; })) {
    s.table("mesh").fail("material", fmt::format("a layered section needs a nonlinear analysis: "
                                                 "set [structure.analysis] type = \"{}\"",
                                                 name(AnalysisType::nonlinear_static)));
  }
  const bool elastic = s.table("analysis").boolean("elastic_materials");
  for (const int i : m.mesh.material) {
    const auto k = static_cast<std::size_t>(i);
    if (!is_nonlinear(m.materials[k])) continue;
    if (elastic) {
      m.materials[k] = elastic_part(m.materials[k]);
      continue;
    }
    s.table("materials")
        .table(m.material_names[k])
        .fail("type",
              material_type_name(m.materials[k]) +
                  fmt::format(" is nonlinear and this analysis is linear: set [structure.analysis] "
                              "type = \"{}\", use type = \"linear_elastic\", or set "
                              "[structure.analysis] elastic_materials = true to run it with its "
                              "elastic constants E, nu only",
                              name(AnalysisType::nonlinear_static)));
  }
}

// The nonlinear analyses' settings, materials and follower pressure, and the control node.
void nonlinear_setup(const config::TableView& s, StructureCase& c) {
  Model& m = c.model;
  check_nonlinear_materials(s, m);
  nonlinear_options(s, c.analysis);
  m.options.follower_pressure = s.table("nonlinear").boolean("follower_pressure");
  for (const PressureLoad& l : m.pressure_loads) {
    for (const Face& f : l.faces) {
      if (m.options.follower_pressure && !is_shell(m.mesh.kind[f.element])) {
        s.table("nonlinear")
            .fail("follower_pressure",
                  "follower pressure acts on shell faces only, and a pressure "
                  "load is on brick faces");
      }
    }
  }
  c.analysis.control_node = control_node(s.table("nonlinear"), m.mesh);
}

}  // namespace

StructureCase build_structure(const config::TableView& root, const std::filesystem::path& dir) {
  if (!root.has_table("structure")) throw core::InputError("the case has no [structure] section");
  const config::TableView s = root.table("structure");
  StructureCase c;
  Model& m = c.model;
  if (s.has_table("materials")) {
    const config::TableView mats = s.table("materials");
    for (const std::string& name : mats.table_names()) {
      m.material_names.push_back(name);
      m.materials.push_back(make_material(mats.table(name)));
    }
  }
  m.options.shell_thickness_points = static_cast<int>(s.integer("thickness_points"));
  m.options.drill_factor = s.real("drill_factor");
  m.options.brick_order = s.string("brick_integration") == "reduced" ? 2 : 3;
  if (s.has_table("sections")) {
    const config::TableView sections = s.table("sections");
    for (const std::string& name : sections.table_names()) {
      m.sections.push_back(layered_section(name, sections.table(name), m));
    }
  }
  build_mesh(s.table("mesh"), dir, s, m);
  for (const auto& t : s.tables("node_sets")) add_node_set(t, m.mesh);
  for (const auto& t : s.tables("supports")) add_support(t, m);
  for (const auto& t : s.tables("loads")) add_load(t, m);
  c.analysis = analysis(s);
  add_ground_motions(s, dir, info(c.analysis.type).time_stepping, m);
  warn_coarse_steps(c.analysis.newmark.dt, m);
  if (info(c.analysis.type).nonlinear) {
    nonlinear_setup(s, c);
  } else {
    linear_materials(s, m);
  }
  if (!c.analysis.probe_set.empty()) node_set(m.mesh, c.analysis.probe_set);  // exists?
  return c;
}

AnalysisType analysis_type(const config::TableView& root) {
  return parse_analysis_type(root.table("structure").table("analysis").string("type"));
}

}  // namespace seiche::fem
