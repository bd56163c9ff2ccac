#include "fem/structure_spec.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/case_names.hpp"
#include "fem/ground_motion_input.hpp"
#include "fem/material_reader.hpp"

namespace seiche::fem {

namespace {

constexpr double deg = M_PI / 180.0;

TimeFunction read_history(const config::TableView& t) {
  TimeFunction f;
  if (!t.has("history")) return f;
  for (const auto& p : t.vec2s("history")) f.t.push_back(p.x()), f.f.push_back(p.y());
  for (std::size_t i = 1; i < f.t.size(); ++i) {
    if (!(f.t[i] > f.t[i - 1])) t.fail("history", "times must increase");
  }
  return f;
}

std::vector<MaterialSpec> read_materials(const config::TableView& s) {
  std::vector<MaterialSpec> materials;
  if (!s.has_table("materials")) return materials;
  const config::TableView tables = s.table("materials");
  for (const std::string& name : tables.table_names()) {
    const config::TableView t = tables.table(name);
    materials.push_back({name, read_material(t), t.origin("type")});
  }
  return materials;
}

// The index of the material `name`, or -1.
int find_material(const std::vector<MaterialSpec>& materials, const std::string& name) {
  for (std::size_t i = 0; i < materials.size(); ++i) {
    if (materials[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// The material named by `material` of `t`; refused at the key when there is none of that name.
int material_index(const std::vector<MaterialSpec>& materials, const config::TableView& t) {
  const std::string name = t.string("material");
  const int i = find_material(materials, name);
  if (i >= 0) return i;
  std::vector<std::string> names;
  for (const MaterialSpec& m : materials) names.push_back(m.name);
  std::string msg = "unknown material \"" + name +
                    "\"; defined: " + (names.empty() ? std::string("(none)") : core::join(names));
  const std::string near = core::nearest(name, names);
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  t.fail("material", msg);
}

// The bar layers of a section, each with the section's rebar law at its own angle.
std::vector<LayeredSection::Bar> read_bars(const config::TableView& t,
                                           const std::vector<MaterialSpec>& materials) {
  const std::string steel = t.string("rebar_material");
  if (steel.empty()) t.fail("rebar", "bar layers need rebar_material = \"NAME\" (a rebar law)");
  const int law = find_material(materials, steel);
  if (law < 0 ||
      !std::holds_alternative<RebarLayer>(materials[static_cast<std::size_t>(law)].law)) {
    t.fail("rebar_material",
           "\"" + steel + "\" is not a [structure.materials.NAME] with type = \"rebar\"");
  }
  std::vector<LayeredSection::Bar> bars;
  for (const Vec3& b : t.vec3s("rebar")) {
    if (!(b.y() > 0.0)) t.fail("rebar", "the bar area per unit width must be positive [m^2/m]");
    RebarLayer bar_law = std::get<RebarLayer>(materials[static_cast<std::size_t>(law)].law);
    bar_law.angle = b.z() * deg;
    bars.push_back({.z = b.x(), .area = b.y(), .law = bar_law});
  }
  return bars;
}

// [structure.sections.NAME]: matrix layers and bar layers (fem/model.hpp LayeredSection).
SectionSpec read_section(const std::string& name, const config::TableView& t,
                         const std::vector<MaterialSpec>& materials) {
  SectionSpec spec{.section = {}, .rebar_origin = t.origin("rebar")};
  LayeredSection& ls = spec.section;
  ls.name = name;
  ls.matrix = material_index(materials, t);
  ls.layers = static_cast<int>(t.integer("layers"));
  if (std::holds_alternative<RebarLayer>(materials[static_cast<std::size_t>(ls.matrix)].law)) {
    t.fail("material", "the matrix of a section cannot be a rebar law (it is uniaxial)");
  }
  if (t.has("rebar")) ls.bars = read_bars(t, materials);
  return spec;
}

std::vector<SectionSpec> read_sections(const config::TableView& s,
                                       const std::vector<MaterialSpec>& materials) {
  std::vector<SectionSpec> sections;
  if (!s.has_table("sections")) return sections;
  const config::TableView tables = s.table("sections");
  for (const std::string& name : tables.table_names()) {
    sections.push_back(read_section(name, tables.table(name), materials));
  }
  return sections;
}

ElementOptions read_element_options(const config::TableView& s) {
  ElementOptions o;
  o.shell_thickness_points = static_cast<int>(s.integer("thickness_points"));
  o.drill_factor = s.real("drill_factor");
  o.brick_order = brick_integrations().value(s.string("brick_integration"));
  return o;
}

// A flat rectangle (or parallelogram) patch at `origin`; angles are in degrees in the case file.
PatchSpec rectangle_surface(const config::TableView& t) {
  PatchSpec p = rectangle_patch(t.real("lx"), t.real("ly"), t.real("skew") * deg,
                                rectangle_planes().value(t.string("plane")));
  const Vec3 o = t.vec3("origin");
  auto base = p.map;
  p.map = [base, o](double s, double u) { return Vec3(base(s, u) + o); };
  return p;
}

// The shells of a patch on `surface`.
PatchSpec read_patch(const config::TableView& t, PatchSpec surface) {
  surface.nx = static_cast<int>(t.integer("nx"));
  surface.ny = static_cast<int>(t.integer("ny"));
  surface.kind = element_kind(t.string("element"));
  surface.thickness = t.real("thickness");
  return surface;
}

BrickBoxSpec read_brick_box(const config::TableView& t) {
  return {.min = t.vec3("min"),
          .max = t.vec3("max"),
          .n = {static_cast<int>(t.integer("nx")), static_cast<int>(t.integer("ny")),
                static_cast<int>(t.integer("nz"))},
          .element = element_kind(t.string("element"))};
}

decltype(MeshSpec::shape) read_mesh_shape(const config::TableView& t,
                                          const std::filesystem::path& dir) {
  switch (mesh_types().value(t.string("type"))) {
    case MeshType::box:
      return read_brick_box(t);
    case MeshType::gmsh:
      return GmshSpec{.file = dir / t.string("file"),
                      .thickness = t.has("thickness") ? t.real("thickness") : 0.0};
    case MeshType::rectangle:
      return read_patch(t, rectangle_surface(t));
    case MeshType::cylinder:
      return read_patch(t,
                        cylinder_patch(t.vec3("origin"), t.real("radius"), t.real("angle0") * deg,
                                       t.real("angle1") * deg, t.real("length")));
    case MeshType::sphere:
      return read_patch(t, sphere_patch(t.vec3("centre"), t.real("radius"), t.real("polar0") * deg,
                                        t.real("polar1") * deg, t.real("azimuth0") * deg,
                                        t.real("azimuth1") * deg));
  }
  throw std::logic_error("fem::read_mesh_shape: a MeshType without a reader");
}

// [structure.mesh]; its `material` is a layered section or a material.
MeshSpec read_mesh(const config::TableView& t, const std::filesystem::path& dir,
                   const std::vector<MaterialSpec>& materials,
                   const std::vector<SectionSpec>& sections) {
  MeshSpec mesh{.shape = {}, .material = 0, .section = -1, .material_origin = t.origin("material")};
  const std::string name = t.string("material");
  for (std::size_t i = 0; i < sections.size() && mesh.section < 0; ++i) {
    if (sections[i].section.name == name) {
      mesh.material = sections[i].section.matrix;
      mesh.section = static_cast<int>(i);
    }
  }
  if (mesh.section < 0) mesh.material = material_index(materials, t);
  mesh.shape = read_mesh_shape(t, dir);
  return mesh;
}

// A [[structure.node_sets]] entry: points, or a box, or both.
NodeSetSpec read_node_set(const config::TableView& t) {
  NodeSetSpec set{.name = t.string("name"),
                  .name_origin = t.origin("name"),
                  .points = {},
                  .points_origin = t.origin("points"),
                  .tolerance = t.real("tolerance"),
                  .box = std::nullopt,
                  .box_origin = t.origin("box_min")};
  if (!t.has("points") && !t.has("box_min") && !t.has("box_max")) {
    t.fail("name", "node set \"" + set.name + "\" needs points, or box_min and box_max");
  }
  if (t.has("box_min") != t.has("box_max")) {
    t.fail(t.has("box_min") ? "box_min" : "box_max", "give both box_min and box_max");
  }
  if (t.has("points")) set.points = t.vec3s("points");
  if (t.has("box_min")) set.box = std::array<Vec3, 2>{t.vec3("box_min"), t.vec3("box_max")};
  return set;
}

SetName read_set_name(const config::TableView& t, const std::string& key) {
  return {t.string(key), t.origin(key)};
}

// type = "dofs": the listed DOFs and their prescribed values (default 0).
void read_prescribed_dofs(const config::TableView& t, Support& s) {
  std::istringstream in(t.string("dofs"));
  std::vector<int> listed;
  for (std::string d; in >> d;) {
    try {
      listed.push_back(static_cast<int>(dof_names().value(d)));
    } catch (const std::invalid_argument& e) {
      t.fail("dofs", e.what());
    }
  }
  if (listed.empty()) t.fail("dofs", "type = \"dofs\" needs a list such as dofs = \"ux uz\"");
  const std::vector<double> v =
      t.has("value") ? t.reals("value") : std::vector<double>(listed.size(), 0.0);
  if (v.size() != listed.size()) t.fail("value", "give one value per listed DOF");
  for (std::size_t i = 0; i < listed.size(); ++i) {
    s.dofs[listed[i]] = true, s.value[listed[i]] = v[i];
  }
}

OnSet<Support> read_support(const config::TableView& t) {
  OnSet<Support> s{read_set_name(t, "set"), {}};
  s.item.history = read_history(t);
  const std::string type = t.string("type");
  if (type == "dofs") {
    read_prescribed_dofs(t, s.item);
  } else {
    s.item.dofs = support_mask(type);
  }
  return s;
}

// type = "hydrostatic": its level, density and gravity (defaults in fem/schema.cpp).
HydrostaticLoad read_hydrostatic(const config::TableView& t) {
  return {.faces = {},
          .level = t.real("level"),
          .density = t.real("density"),
          .gravity = t.real("gravity"),
          .history = read_history(t)};
}

void read_load(const config::TableView& t, StructureSpec& spec) {
  switch (load_types().value(t.string("type"))) {
    case LoadType::nodal_force:
      spec.nodal_loads.push_back(
          {read_set_name(t, "set"), {{}, t.vec3("force"), t.vec3("moment"), read_history(t)}});
      return;
    case LoadType::pressure:
      spec.pressure_loads.push_back(
          {read_set_name(t, "set"), {{}, t.real("pressure"), read_history(t)}});
      return;
    case LoadType::traction:
      spec.traction_loads.push_back(
          {read_set_name(t, "set"), {{}, t.vec3("traction"), read_history(t)}});
      return;
    case LoadType::hydrostatic:
      spec.hydrostatic_loads.push_back(
          {{read_set_name(t, "set"), read_hydrostatic(t)}, t.origin("level")});
      return;
    case LoadType::gravity:
      spec.body_loads.push_back({t.vec3("acceleration"), read_history(t)});
      return;
  }
}

// The analyses with a mass matrix (the added mass acts in them only).
bool has_inertia(AnalysisType type) {
  return type == AnalysisType::modal || info(type).time_stepping;
}

// A [[structure.added_mass]] entry (fem/added_mass.hpp); refused in a static analysis (it has
// no mass: the entry would do nothing) and with a water level at or below a given bottom.
AddedMassSpec read_added_mass(const config::TableView& t, AnalysisType analysis) {
  if (!has_inertia(analysis)) {
    t.fail(
        "faces",
        fmt::format("an added mass acts through the inertia of a dynamic analysis, and a {} "
                    "analysis has none: set [structure.analysis] type = \"{}\", \"{}\" or "
                    "\"{}\", or remove the [[structure.added_mass]] entry",
                    name(analysis), name(AnalysisType::modal), name(AnalysisType::linear_transient),
                    name(AnalysisType::nonlinear_transient)));
  }
  added_mass_types().value(t.string("type"));  // one model so far: westergaard
  AddedMassSpec spec{.on = {read_set_name(t, "faces"), {}},
                     .bottom_given = t.has("bottom"),
                     .level_origin = t.origin("water_level")};
  AddedMass& a = spec.on.item;
  a.name = spec.on.set.name;
  a.level = t.real("water_level");
  a.density = t.real("density");
  if (spec.bottom_given) {
    a.bottom = t.real("bottom");
    if (!(a.level > a.bottom)) {
      t.fail("water_level",
             fmt::format("the water level {:g} m is not above the reservoir bottom {:g} m (the "
                         "depth H = water_level - bottom must be positive)",
                         a.level, a.bottom));
    }
  }
  return spec;
}

// A transient's output interval `key` of [output] as a whole number of steps of dt (within a
// relative 1e-9); refused naming the nearest intervals that are.
long steps_of(const config::TableView& output, const std::string& key, double dt) {
  const double interval = output.real(key);
  const double steps = std::round(interval / dt);
  if (steps >= 1.0 && std::abs(steps * dt - interval) <= 1e-9 * interval) {
    return static_cast<long>(steps);
  }
  const double below = std::floor(interval / dt);
  const std::string nearest =
      below >= 1.0 ? fmt::format("{:.10g} s or {:.10g} s", below * dt, (below + 1.0) * dt)
                   : fmt::format("{:.10g} s", dt);
  output.fail(key, fmt::format("{:.10g} s is not a whole multiple of [structure.analysis] dt = "
                               "{:.10g} s (a structural transient writes its outputs every so "
                               "many steps): use {}",
                               interval, dt, nearest));
}

// The keys a transient took its end and frames from before [run] t_end and [output]
// frame_interval: refused with the key to use.
void refuse_path_keys(const config::TableView& a, double dt) {
  if (a.has("end_time")) {
    a.fail("end_time",
           fmt::format("structure.analysis.end_time is now [run] t_end for transient analyses: "
                       "set t_end = {:.10g} in [run] and remove end_time from [structure.analysis] "
                       "(it is the pseudo-time of a {} path only)",
                       a.real("end_time"), name(AnalysisType::nonlinear_static)));
  }
  if (a.has("output_every")) {
    const long every = a.integer("output_every");
    a.fail("output_every",
           fmt::format("structure.analysis.output_every is now [output] frame_interval for "
                       "transient analyses: set frame_interval = {:.10g} in [output] ({} steps "
                       "of dt = {:.10g} s) and remove output_every from [structure.analysis]; "
                       "CSV rows follow [output] csv_interval (csv_interval = {:.10g} for a row "
                       "every step, as before)",
                       static_cast<double>(every) * dt, every, dt, dt));
  }
}

// A transient ends at [run] t_end and writes every [output] frame_interval / csv_interval.
void read_transient_times(const config::TableView& root, const config::TableView& a,
                          AnalysisSpec& spec) {
  const double dt = spec.newmark.dt;
  refuse_path_keys(a, dt);
  spec.end_time = root.table("run").real("t_end");
  if (dt > spec.end_time) a.fail("dt", "the time step is longer than [run] t_end");
  const config::TableView output = root.table("output");
  spec.frame_every = steps_of(output, "frame_interval", dt);
  spec.row_every = steps_of(output, "csv_interval", dt);
}

// [structure.analysis], [structure.damping] and, for a transient, [run] and [output].
AnalysisSpec read_analysis(const config::TableView& root, const config::TableView& s) {
  const config::TableView a = s.table("analysis"), d = s.table("damping");
  AnalysisSpec spec;
  spec.type = parse_analysis_type(a.string("type"));
  spec.modes = static_cast<int>(a.integer("modes"));
  spec.lumped_mass = a.boolean("lumped_mass");
  spec.newmark = {.dt = a.real("dt"),
                  .alpha = a.real("alpha"),
                  .lumped_mass = spec.lumped_mass,
                  .rayleigh_mass = d.real("mass"),
                  .rayleigh_stiffness = d.real("stiffness")};
  spec.solver = linear_solvers().value(s.string("linear_solver"));
  spec.probe_set = s.table("output").string("probe_set");
  spec.elastic_materials = a.boolean("elastic_materials");
  if (info(spec.type).time_stepping) {
    read_transient_times(root, a, spec);
  } else {
    if (a.has("end_time")) spec.end_time = a.real("end_time");
    if (a.has("output_every")) spec.frame_every = a.integer("output_every");
  }
  return spec;
}

// The path control and the Newton settings of [structure.nonlinear].
void read_path_options(const config::TableView& n, AnalysisSpec& spec) {
  NonlinearStaticOptions& o = spec.nonlinear;
  o.control = path_controls().value(n.string("control"));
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

// Large rotations: a follower pressure needs them and load control (nonlinear_static).
void read_kinematics(const config::TableView& n, AnalysisSpec& spec) {
  spec.kinematics = kinematics_types().value(n.string("kinematics"));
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

// Large rotations in a time integration (theory §15, time integration): the initial stiffness
// K_0 of b_K K_0 v would damp the rigid rotations of the elements (refused), and the
// average-acceleration rule (alpha = 0) can be unstable (warned).
void check_large_rotation_dynamics(const config::TableView& d, const AnalysisSpec& spec) {
  if (spec.type != AnalysisType::nonlinear_transient ||
      spec.kinematics != Kinematics::corotational) {
    return;
  }
  if (spec.newmark.rayleigh_stiffness != 0.0) {
    d.fail("stiffness",
           "stiffness-proportional damping acts with the initial stiffness, which would damp the "
           "rigid rotations of the elements under large rotations: with kinematics = "
           "\"corotational\" use mass-proportional damping ([structure.damping] mass) only, or "
           "kinematics = \"small\"");
  }
  if (spec.newmark.alpha == 0.0) {
    spdlog::warn(
        "structure: kinematics = \"corotational\" with alpha = 0: the average-acceleration rule "
        "can become unstable under large rotations (its energy grows once the rotation per step "
        "is large); [structure.analysis] alpha = -0.05 damps the unresolved modes");
  }
}

// The control DOF's component, and what displacement control needs.
void read_control_dof(const config::TableView& n, AnalysisSpec& spec) {
  spec.control_component = static_cast<int>(dof_names().value(n.string("control_dof")));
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

// The control node: the one node of control_set, or the node nearest to control_point.
ControlNodeSpec read_control_node(const config::TableView& n) {
  ControlNodeSpec control{read_set_name(n, "control_set"), std::nullopt};
  if (!control.set.name.empty() && n.has("control_point")) {
    n.fail("control_point", "give either control_set or control_point, not both");
  }
  if (n.has("control_point")) control.point = n.vec3("control_point");
  return control;
}

// [structure.nonlinear], read for the nonlinear analyses only.
void read_nonlinear(const config::TableView& s, StructureSpec& spec) {
  const config::TableView n = s.table("nonlinear");
  read_path_options(n, spec.analysis);
  read_kinematics(n, spec.analysis);
  check_large_rotation_dynamics(s.table("damping"), spec.analysis);
  read_control_dof(n, spec.analysis);
  spec.options.follower_pressure = n.boolean("follower_pressure");
  spec.follower_pressure_origin = n.origin("follower_pressure");
  spec.control = read_control_node(n);
}

}  // namespace

StructureSpec read_structure_spec(const config::TableView& root, const std::filesystem::path& dir) {
  if (!root.has_table("structure")) throw core::InputError("the case has no [structure] section");
  const config::TableView s = root.table("structure");
  StructureSpec spec;
  spec.materials = read_materials(s);
  spec.options = read_element_options(s);
  spec.sections = read_sections(s, spec.materials);
  spec.mesh = read_mesh(s.table("mesh"), dir, spec.materials, spec.sections);
  for (const auto& t : s.tables("node_sets")) spec.node_sets.push_back(read_node_set(t));
  for (const auto& t : s.tables("supports")) spec.supports.push_back(read_support(t));
  for (const auto& t : s.tables("loads")) read_load(t, spec);
  spec.analysis = read_analysis(root, s);
  for (const auto& t : s.tables("added_mass")) {
    spec.added_masses.push_back(read_added_mass(t, spec.analysis.type));
  }
  spec.ground_motions = read_ground_motions(s, dir, info(spec.analysis.type).time_stepping);
  warn_coarse_steps(spec.analysis.newmark.dt, spec.ground_motions);
  if (info(spec.analysis.type).nonlinear) read_nonlinear(s, spec);
  return spec;
}

AnalysisType read_analysis_type(const config::TableView& root) {
  return parse_analysis_type(root.table("structure").table("analysis").string("type"));
}

}  // namespace seiche::fem
