#include "fem/schema.hpp"

#include <fmt/format.h>

#include "fem/analysis_type.hpp"
#include "fem/case_names.hpp"
#include "fem/elements/element_kind.hpp"
#include "fem/materials/material.hpp"
#include "fem/model.hpp"
#include "seismic/schema.hpp"

namespace seiche::fem {

namespace {

using namespace seiche::config;

Section structure_section() {
  return {.path = "structure",
          .doc =
              "Structural FEM model: degenerated assumed-strain shells (shell8, shell9) and "
              "quadratic bricks (hex20, hex27).",
          .keys =
              {
                  at_most(at_least(int_key("thickness_points", "2",
                                           "shell Gauss points through the thickness (2 exact for "
                                           "linear elastic; 5 for plasticity)"),
                                   1),
                          5),
                  at_least(real_key("drill_factor", "1.0e-3", "",
                                    "drilling stiffness k_d = drill_factor * G * h"),
                           0.0),
                  name_key("brick_integration", "full", brick_integrations().names(),
                           "brick Gauss rule: full 3x3x3 or reduced 2x2x2 (hex20 only)"),
                  name_key("linear_solver", "cholmod", linear_solvers().names(),
                           "sparse direct solver: CHOLMOD (SPD) or UMFPACK (general)"),
              },
          .optional = true};
}

Key element_key(std::vector<std::string> names, const std::string& def) {
  return name_key("element", def, std::move(names), "element type");
}

std::vector<Key> shell_keys() {
  return {element_key({"shell8", "shell9"}, "shell9"),
          required(above(real_key("thickness", "", "m", "shell thickness"), 0.0)),
          required(string_key("material", "",
                              "name of a [structure.materials.NAME], or of a layered "
                              "[structure.sections.NAME]")),
          at_least(int_key("nx", "8", "elements along the first direction"), 1),
          at_least(int_key("ny", "8", "elements along the second direction"), 1)};
}

std::vector<Key> with(std::vector<Key> a, const std::vector<Key>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Section mesh_section() {
  return {.path = "structure.mesh",
          .doc =
              "The mesh: a built-in generator or a Gmsh .msh 4 ASCII file. Generated meshes name "
              "their edge node sets (listed per generator) and the face sets top/bottom "
              "(shells) or xmin..zmax (boxes); node set \"all\".",
          .keys = {required(name_key("type", "", mesh_types().names(), "mesh generator"))},
          .discriminator = "type",
          .variants = {
              {mesh_types().name(MeshType::rectangle),
               "Flat plate [0, lx] x [0, ly] (+ origin) in the plane `plane`, optionally "
               "skewed. Edge sets named after the plane's axes: xmin, xmax, ymin, ymax (xy); "
               "ymin, ymax, zmin, zmax (yz); zmin, zmax, xmin, xmax (zx). The top face is on "
               "the side of the normal: +z (xy), +x (yz), +y (zx).",
               with(shell_keys(),
                    {name_key("plane", "xy", rectangle_planes().names(),
                              "plane of the plate: its first axis (lx) and second axis (ly)"),
                     required(above(
                         real_key("lx", "", "m", "length along the first axis (x in the xy plane)"),
                         0.0)),
                     required(above(real_key("ly", "", "m",
                                             "length along the second axis (y in the xy plane)"),
                                    0.0)),
                     real_key("skew", "0.0", "deg", "lean of the y edges from the y axis"),
                     vec3_key("origin", "[0.0, 0.0, 0.0]", "m", "corner of the plate")})},
              {mesh_types().name(MeshType::cylinder),
               "Cylindrical patch about an axis parallel to y through `origin`; angles "
               "from +z towards +x. Edge sets theta0, theta1, y0, y1.",
               with(shell_keys(),
                    {required(above(real_key("radius", "", "m", "radius"), 0.0)),
                     required(above(real_key("length", "", "m", "axial length"), 0.0)),
                     real_key("angle0", "0.0", "deg", "first angle"),
                     required(real_key("angle1", "", "deg", "second angle")),
                     vec3_key("origin", "[0.0, 0.0, 0.0]", "m", "point on the axis at y0")})},
              {mesh_types().name(MeshType::sphere),
               "Spherical patch; polar angle from +z, azimuth from +x. Edge sets phi0, "
               "phi1, azimuth0, azimuth1.",
               with(shell_keys(), {required(above(real_key("radius", "", "m", "radius"), 0.0)),
                                   real_key("polar0", "0.0", "deg", "first polar angle"),
                                   required(real_key("polar1", "", "deg", "second polar angle")),
                                   real_key("azimuth0", "0.0", "deg", "first azimuth"),
                                   required(real_key("azimuth1", "", "deg", "second azimuth")),
                                   vec3_key("centre", "[0.0, 0.0, 0.0]", "m", "centre")})},
              {mesh_types().name(MeshType::box),
               "Box of quadratic bricks. Node and face sets xmin, xmax, ymin, ymax, zmin, zmax.",
               {element_key({"hex20", "hex27"}, "hex20"),
                required(string_key("material", "",
                                    "name of a [structure.materials.NAME], or of a layered "
                                    "[structure.sections.NAME]")),
                required(vec3_key("min", "", "m", "lower corner")),
                required(vec3_key("max", "", "m", "upper corner")),
                at_least(int_key("nx", "4", "bricks along x"), 1),
                at_least(int_key("ny", "4", "bricks along y"), 1),
                at_least(int_key("nz", "4", "bricks along z"), 1)}},
              {mesh_types().name(MeshType::gmsh),
               "Gmsh .msh 4.1 ASCII: 8/9-node quadrangles become shells, 20/27-node "
               "hexahedra bricks; physical groups become node and element sets (and face "
               "sets for quadrangles on bricks).",
               {required(string_key("file", "", "path, relative to the case file")),
                optional(above(real_key("thickness", "", "m", "shell thickness"), 0.0)),
                required(string_key("material", "", "material of all elements"))}},
          }};
}

Section materials_section() {
  return {.path = "structure.materials.*",
          .doc =
              "A material, named by its table (referenced by the mesh): linear_elastic; "
              "j2_plasticity (von Mises steel with isotropic / kinematic hardening); concrete "
              "(Figueiras & Owen layered-shell concrete: Kupfer yield surface with hardening "
              "and crushing, fixed smeared cracks with tension stiffening and shear "
              "retention; shell layers only); rebar (uniaxial bilinear smeared steel along "
              "`angle`; shell layers only). Keys marked with a law apply to it only. The "
              "linear analyses refuse the nonlinear laws unless [structure.analysis] "
              "elastic_materials = true.",
          .keys = {name_key("type", "linear_elastic", material_types().names(), "material law"),
                   required(above(real_key("E", "", "Pa", "Young's modulus (rebar: E_s)"), 0.0)),
                   optional(below(at_least(real_key("nu", "", "",
                                                    "Poisson's ratio: required for "
                                                    "linear_elastic and j2_plasticity; concrete "
                                                    "default 0.2; not for rebar"),
                                           0.0),
                                  0.5)),
                   at_least(real_key("rho", "0.0", "kg/m^3", "density"), 0.0),
                   optional(above(real_key("fy", "", "Pa",
                                           "j2_plasticity, rebar (required): initial yield "
                                           "stress f_y (uniaxial; von Mises for j2)"),
                                  0.0)),
                   optional(at_least(real_key("hardening_modulus", "", "Pa",
                                              "j2_plasticity, rebar: linear plastic modulus H "
                                              "= d(stress)/d(eps_p), uniaxial; default 0 "
                                              "(perfectly plastic)"),
                                     0.0)),
                   optional(at_least(real_key("tangent_modulus", "", "Pa",
                                              "j2_plasticity, rebar: instead of "
                                              "hardening_modulus, the bilinear tangent E_t < E "
                                              "(H = E E_t / (E - E_t))"),
                                     0.0)),
                   optional(at_most(at_least(real_key("kinematic_fraction", "", "",
                                                      "j2_plasticity: share of the linear "
                                                      "hardening that is kinematic (0 isotropic, "
                                                      "1 kinematic); default 0"),
                                             0.0),
                                    1.0)),
                   optional(typed(real_key("hardening_curve", "", "-, Pa",
                                           "j2_plasticity: multilinear isotropic hardening "
                                           "[[eps_p, stress], ...] after (0, fy), eps_p "
                                           "increasing, up to f_u; flat beyond the last point"),
                                  Type::vec2_list)),
                   optional(above(real_key("fc", "", "Pa",
                                           "concrete (required): uniaxial compressive strength, "
                                           "positive"),
                                  0.0)),
                   optional(above(real_key("ft", "", "Pa",
                                           "concrete: tensile strength (cracking stress); "
                                           "default fib Model Code 2010 fctm = 0.3 (fc - 8 "
                                           "MPa)^(2/3), 2.12 ln(1 + fc/10 MPa) above C50"),
                                  0.0)),
                   optional(below(above(real_key("elastic_limit", "", "",
                                                 "concrete: initial yield in compression as a "
                                                 "fraction of fc; default 0.3"),
                                        0.0),
                                  1.0)),
                   optional(above(real_key("crushing_strain", "", "",
                                           "concrete: ultimate compressive strain e_u (the "
                                           "point crushes: no stress, no stiffness); default "
                                           "0.0035"),
                                  0.0)),
                   optional(at_most(at_least(real_key("tension_stiffening", "", "",
                                                      "concrete: alpha, crack-normal stress "
                                                      "alpha ft just after cracking, falling "
                                                      "linearly to 0; default 0.6"),
                                             0.0),
                                    1.0)),
                   optional(above(real_key("tension_stiffening_strain", "", "",
                                           "concrete: eps_m, crack-normal strain where the "
                                           "tension-stiffening stress reaches 0; default 0.002"),
                                  0.0)),
                   optional(at_most(at_least(real_key("shear_retention", "", "",
                                                      "concrete: beta, cracked shear modulus "
                                                      "beta G (constant); default 0.5"),
                                             0.0),
                                    1.0)),
                   optional(real_key("angle", "", "deg",
                                     "rebar: bar direction from the shell's local e1 axis; "
                                     "default 0"))},
          .optional = true};
}

Key history_key() {
  return optional(typed(vec3_key("history", "", "",
                                 "[[t, factor], ...]: piecewise-linear factor of time (default 1)"),
                        Type::vec2_list));
}

Section sections_section() {
  return {
      .path = "structure.sections.*",
      .doc =
          "A layered shell section (reinforced concrete), named by its table and used "
          "as the mesh's `material`: `layers` equal layers of `material` through the "
          "element's thickness (midpoint rule) plus smeared bar layers (Hinton & Owen "
          "1984). Nonlinear analyses only.",
      .keys = {required(string_key("material", "",
                                   "matrix material across the thickness (e.g. concrete)")),
               at_most(at_least(int_key("layers", "10", "matrix layers through the thickness"), 1),
                       50),
               string_key("rebar_material", "", "the rebar law of the bar layers"),
               optional(typed(vec3_key("rebar", "", "m, m^2/m, deg",
                                       "bar layers [[z, area, angle], ...]: position from the "
                                       "mid-surface (negative: towards the bottom face), bar "
                                       "area per unit width, bar direction from the lamina "
                                       "e1 axis"),
                              Type::vec3_list))},
      .optional = true};
}

Section nonlinear_section() {
  return {
      .path = "structure.nonlinear",
      .doc =
          "Nonlinear analyses: Newton-Raphson with the consistent tangent per increment, "
          "convergence on the residual and on the displacement increment or the energy, "
          "bisection of an increment that fails (theory §14).",
      .keys = {
          name_key("kinematics", "small", kinematics_types().names(),
                   "small: small displacements and rotations; corotational: large "
                   "displacements and rotations with small strains (element-independent "
                   "co-rotational formulation, theory §15; nodal moments fixed in space, "
                   "pressure on the reference surface unless follower_pressure; in "
                   "nonlinear_transient Newmark on spatial rotation increments, with "
                   "mass-proportional damping only; alpha < 0 advised)"),
          bool_key("follower_pressure", false,
                   "shell pressure loads act on the deformed surface (normal and area follow "
                   "the deformation, with their load stiffness); needs kinematics = "
                   "\"corotational\" and control = \"load\" (nonlinear_static)"),
          name_key("control", "load", path_controls().names(),
                   "path control: load (pseudo-time 0..end_time, loads scaled by their "
                   "histories or linearly), displacement (control DOF to control_value, load "
                   "factor unknown), arc_length (Crisfield, passes limit points)"),
          at_least(int_key("steps", "10",
                           "increments (arc_length: the first arc is the linear "
                           "response to max_load_factor / steps)"),
                   1),
          on_restart(at_least(int_key("max_steps", "1000", "arc_length: most increments"), 1)),
          on_restart(
              at_least(int_key("max_iterations", "20", "Newton iterations per increment"), 1)),
          above(
              real_key("residual_tolerance", "1.0e-6", "", "||r|| / force scale of the increment"),
              0.0),
          above(real_key("displacement_tolerance", "1.0e-6", "", "||du|| / ||increment so far||"),
                0.0),
          above(real_key("energy_tolerance", "1.0e-12", "", "|du.r| / |du_0.r_0|"), 0.0),
          on_restart(at_most(at_least(int_key("max_cuts", "8",
                                              "bisections of a failing increment before "
                                              "the run stops (exit 3)"),
                                      0),
                             30)),
          at_least(int_key("desired_iterations", "6",
                           "iterations an increment should take: step growth and arc "
                           "adaptation aim at it"),
                   1),
          bool_key("monitor", true, "a log line per Newton iteration (false: debug level)"),
          string_key("control_set", "",
                     "node set of one node: the control DOF (displacement control), the "
                     "displacement limit (arc length) and the load-displacement CSV column"),
          optional(vec3_key("control_point", "", "m",
                            "instead of control_set: the control node is the node nearest to "
                            "this point")),
          name_key("control_dof", "uz", dof_names().names(), "the control node's DOF"),
          real_key("control_value", "0.0", "m or rad",
                   "displacement control: final value of the control DOF; arc_length: stop "
                   "once |u_c| reaches it (0: no limit)"),
          above(real_key("max_load_factor", "1.0", "",
                         "arc_length: stop once the load factor reaches it"),
                0.0)}};
}

Section node_sets_section() {
  return {.path = "structure.node_sets",
          .doc =
              "Extra node sets on any mesh, e.g. one node of a generated mesh to load, probe or "
              "control: the node nearest to each of `points`, and/or every node inside the box "
              "`box_min`..`box_max`. Defined after the mesh, before supports and loads.",
          .keys = {required(string_key("name", "", "name of the new set")),
                   optional(typed(vec3_key("points", "", "m", "the node nearest to each point"),
                                  Type::vec3_list)),
                   optional(vec3_key("box_min", "", "m", "with box_max: the nodes inside the box")),
                   optional(vec3_key("box_max", "", "m", "with box_min: the nodes inside the box")),
                   at_least(real_key("tolerance", "0.0", "m",
                                     "largest distance from a point to its node (0: any)"),
                            0.0)},
          .array = true};
}

Section supports_section() {
  return {.path = "structure.supports",
          .doc = "Supports on node sets: fixed, pinned, symmetry planes, or prescribed DOFs.",
          .keys = {required(string_key("set", "", "node set")),
                   name_key("type", "fixed", with_dofs(support_types()), "kind of support"),
                   string_key("dofs", "", "type = dofs: space-separated ux uy uz rx ry rz"),
                   optional(typed(real_key("value", "", "m or rad",
                                           "type = dofs: prescribed values, one per listed DOF"),
                                  Type::real_list)),
                   history_key()},
          .array = true};
}

Section loads_section() {
  return {
      .path = "structure.loads",
      .doc = "Loads, each scaled by its history.",
      .keys = {required(name_key("type", "", load_types().names(), "kind of load")), history_key()},
      .array = true,
      .discriminator = "type",
      .variants = {
          {load_types().name(LoadType::nodal_force),
           "Force (and moment) on every node of a set.",
           {required(string_key("set", "", "node set")),
            vec3_key("force", "[0.0, 0.0, 0.0]", "N", "force per node"),
            vec3_key("moment", "[0.0, 0.0, 0.0]", "N m", "moment per node (shell nodes)")}},
          {load_types().name(LoadType::pressure),
           "Uniform pressure on a face set, pushing into the faces.",
           {string_key("set", "top", "face set (shells: top / bottom)"),
            required(real_key("pressure", "", "Pa", "pressure"))}},
          {load_types().name(LoadType::traction),
           "Uniform traction (force per area, global axes) on a face set.",
           {required(string_key("set", "", "face set")),
            required(vec3_key("traction", "", "Pa", "traction vector"))}},
          {load_types().name(LoadType::hydrostatic),
           "Still-water pressure rho g (level - z) on a face set below `level`, 0 above, pushing "
           "into the faces from the wet side the set names (shells: the top or bottom face; "
           "bricks: into the brick); gravity along -z. A dead load on the reference geometry "
           "(theory-fem.md §17). The set must reach below the level.",
           {required(string_key("set", "", "face set on the wet side (shells: top / bottom)")),
            required(real_key("level", "", "m", "still-water level z_s")),
            above(real_key("density", "1000.0", "kg/m^3", "water density rho"), 0.0),
            above(real_key("gravity", "9.81", "m/s^2", "gravitational acceleration g, along -z"),
                  0.0)}},
          {load_types().name(LoadType::gravity),
           "Self weight rho * g on all elements (or a base acceleration with a "
           "history: use -a_g).",
           {vec3_key("acceleration", "[0.0, 0.0, -9.81]", "m/s^2", "acceleration field")}},
      }};
}

Section added_mass_section() {
  return {
      .path = "structure.added_mass",
      .doc =
          "Westergaard added mass on a wet face set, for structure-only seismic analyses (no "
          "fluid model): m_a = 7/8 density sqrt(H (water_level - z)) per unit area of the faces "
          "between bottom and water_level (H = water_level - bottom), lumped (HRZ) on the face "
          "nodes' translations along the face normal (an n n^T block: a vertical face gets "
          "horizontal mass only). In the inertia and the ground-motion load -M iota a_g of the "
          "modal, transient and nonlinear_transient analyses, not in the weight nor in the "
          "mass-proportional damping (theory-fem.md §18). Incompressible water, rigid vertical "
          "face, infinite reservoir. A static analysis refuses it; a set entirely above the water "
          "is warned of. A [coupling] refuses it on its wet faces (the fluid carries the water's "
          "inertia there).",
      .keys = {name_key("type", "westergaard", added_mass_types().names(), "added-mass model"),
               required(string_key("faces", "",
                                   "face set of the wet side (shells: top / bottom; bricks: e.g. "
                                   "xmin)")),
               required(real_key("water_level", "", "m", "z of the free surface z_w")),
               optional(real_key("bottom", "", "m",
                                 "z of the reservoir bottom (default: the lowest point of the "
                                 "face set); no added mass below it")),
               above(real_key("density", "1000.0", "kg/m^3", "water density rho"), 0.0)},
      .array = true};
}

// The record's file keys (seismic/schema.hpp), its direction and start time.
std::vector<Key> record_keys() {
  std::vector<Key> keys = seismic::record_file_keys();
  keys.insert(keys.end(),
              {vec3_key("direction", "[1.0, 0.0, 0.0]", "",
                        "direction of the ground acceleration (normalised)"),
               real_key("start_time", "0.0", "s", "analysis time of the record's first sample")});
  return keys;
}

Section ground_motion_section() {
  return {.path = "structure.ground_motion",
          .doc =
              "Base excitation by a recorded ground acceleration (transient analyses): the "
              "structure is solved relative to the ground, loaded by -M iota a_g(t) with iota the "
              "unit direction on every translational DOF (supports move with the ground). One "
              "table per component (e.g. two horizontal and one vertical); theory §16. The "
              "structure-only form: the top-level [[ground_motion]] (type = \"record\", the same "
              "keys) drives every participant of a case and excludes this one.",
          .keys = record_keys(),
          .array = true};
}

// A nonlinear static path's pseudo-time is a load parameter, not time: it keeps its own end and
// frame cadence here, while the transients end at [run] t_end and write every [output]
// frame_interval / csv_interval as the fluid does (fem/structure_spec.cpp).
std::string path_end_time_doc() {
  return fmt::format(
      "{}: the pseudo-time of the full loads under load control (histories read at it; "
      "default {:.1f}); transient analyses end at [run] t_end",
      name(AnalysisType::nonlinear_static), default_path_end_time);
}

std::string path_output_every_doc() {
  return fmt::format(
      "{}: increments between frames (default {}); transient analyses write frames every "
      "[output] frame_interval and CSV rows every csv_interval",
      name(AnalysisType::nonlinear_static), default_path_output_every);
}

Section analysis_section() {
  return {.path = "structure.analysis",
          .doc =
              "Analysis: linear static, modal, linear transient (Newmark / HHT-alpha), "
              "nonlinear static or nonlinear transient (material nonlinearity, Newton-Raphson "
              "per increment or time step; [structure.nonlinear]).",
          .keys = {name_key("type", std::string(name(AnalysisType::linear_static)),
                            analysis_type_names(), "analysis type"),
                   at_least(int_key("modes", "6", "modal: number of modes"), 1),
                   bool_key("lumped_mass", false, "HRZ lumped instead of consistent mass"),
                   above(real_key("dt", "1.0e-3", "s", "transient, nonlinear_transient: time step"),
                         0.0),
                   optional(above(real_key("end_time", "", "s", path_end_time_doc()), 0.0)),
                   at_most(at_least(real_key("alpha", "0.0", "",
                                             "HHT alpha in [-1/3, 0]; 0: average acceleration"),
                                    -1.0 / 3.0),
                           0.0),
                   optional(at_least(int_key("output_every", "", path_output_every_doc()), 1)),
                   bool_key("elastic_materials", false,
                            "linear analyses: run nonlinear materials with their elastic E, "
                            "nu only; false: a linear analysis refuses them")}};
}

Section damping_section() {
  return {.path = "structure.damping",
          .doc = "Rayleigh damping C = mass * M + stiffness * K.",
          .keys = {at_least(real_key("mass", "0.0", "1/s", "mass-proportional coefficient"), 0.0),
                   at_least(real_key("stiffness", "0.0", "s",
                                     "stiffness-proportional coefficient (with the initial "
                                     "stiffness; not with kinematics = \"corotational\" in "
                                     "nonlinear_transient)"),
                            0.0)}};
}

Section output_section() {
  return {.path = "structure.output",
          .doc = "Structural output: structure.pvd frames; CSV histories, reactions, energies.",
          .keys = {string_key("probe_set", "",
                              "node set whose displacements go to structure_nodes.csv")}};
}

}  // namespace

std::vector<std::string> with_dofs(std::vector<std::string> names) {
  names.push_back("dofs");
  return names;
}

config::Schema structure_schema() {
  config::Schema s;
  for (auto section : {structure_section(), mesh_section(), materials_section(), sections_section(),
                       node_sets_section(), supports_section(), loads_section(),
                       added_mass_section(), ground_motion_section(), analysis_section(),
                       nonlinear_section(), damping_section(), output_section()}) {
    s.add(std::move(section));
  }
  return s;
}

}  // namespace seiche::fem
