#pragma once
// The [structure...] sections of a case file read once into plain values: a StructureSpec, from
// which fem/case_builder.hpp builds the Model without the case file. Read here: the materials
// (their laws made), the layered sections, the mesh's generator or Gmsh file, the node sets,
// supports and loads with their time histories, the ground-motion records (read, scaled and
// baseline-corrected) and the analysis settings; defaults live in fem/schema.cpp. What only the
// built mesh can refuse (a set it does not have, a law its elements cannot take, a control node)
// keeps where it came from (config::Origin), so that the build reports with the key's position.
//
// A structural transient ends at [run] t_end and writes a frame every [output] frame_interval
// and a CSV row every csv_interval (casefile/case_schema.cpp: the run's keys, shared with the
// fluid), as whole numbers of steps of dt; a nonlinear static path keeps its pseudo-time
// end_time and output_every in [structure.analysis] (its pseudo-time is a load parameter).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "config/origin.hpp"
#include "config/table_view.hpp"
#include "fem/analysis_type.hpp"
#include "fem/linear_solver.hpp"
#include "fem/mesh_generators.hpp"
#include "fem/model.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/schema.hpp"
#include "fem/transient.hpp"

namespace seiche::fem {

struct AnalysisSpec {
  AnalysisType type = AnalysisType::linear_static;
  int modes = 6;
  bool lumped_mass = false;
  // Transients: [run] t_end; a nonlinear static path: its pseudo-time end_time.
  double end_time = default_path_end_time;
  // Steps (a static path: increments) between frames; transients: steps between CSV rows.
  long frame_every = default_path_output_every;
  long row_every = 1;
  NewmarkOptions newmark;
  LinearSolver::Type solver = LinearSolver::Type::cholmod;
  std::string probe_set;
  // Linear analyses: run the nonlinear laws with their elastic constants (else refused).
  bool elastic_materials = false;
  // nonlinear_static: the path control and Newton settings (nonlinear_transient: the Newton
  // settings); the control DOF is the node of control_set (control_node, -1: none) and its
  // component (0..5), numbered by the structure solver.
  NonlinearStaticOptions nonlinear;
  Kinematics kinematics = Kinematics::small;
  int control_node = -1;
  int control_component = 2;
};

// A name the build looks up in the mesh (a node or face set), with the key that gave it.
struct SetName {
  std::string name;
  config::Origin origin;
};

// A support or load on a set: `item` has its nodes or faces once the build has found `set`.
template <class Item>
struct OnSet {
  SetName set;
  Item item;
};

// [structure.materials.NAME]: its law, and where its `type` is (a law the analysis or the
// elements refuse).
struct MaterialSpec {
  std::string name;
  Material law;
  config::Origin type_origin;
};

// [structure.sections.NAME] (its materials resolved), and where its bar layers are (a bar
// outside an element's thickness).
struct SectionSpec {
  LayeredSection section;
  config::Origin rebar_origin;
};

struct BrickBoxSpec {
  Vec3 min = Vec3::Zero(), max = Vec3::Ones();
  std::array<int, 3> n{4, 4, 4};
  ElementKind element = ElementKind::hex20;
};

struct GmshSpec {
  std::filesystem::path file;  // resolved against the case folder
  double thickness = 0.0;      // of the shells; 0: not given
};

// [structure.mesh]: a shell patch (its material set by the build), a box of bricks or a Gmsh
// file; its `material` is a material (section -1) or a layered section (with its matrix
// material).
struct MeshSpec {
  std::variant<PatchSpec, BrickBoxSpec, GmshSpec> shape;
  int material = 0;
  int section = -1;
  config::Origin material_origin;
};

// [[structure.node_sets]]: the nodes nearest to `points` (within `tolerance`, 0: any) and those
// inside the box.
struct NodeSetSpec {
  std::string name;
  config::Origin name_origin;
  std::vector<Vec3> points;
  config::Origin points_origin;
  double tolerance = 0.0;
  std::optional<std::array<Vec3, 2>> box;  // box_min, box_max
  config::Origin box_origin;
};

// [structure.nonlinear] control_set or control_point (neither: no control node).
struct ControlNodeSpec {
  SetName set;
  std::optional<Vec3> point;
};

// A hydrostatic load on a face set, and where its `level` is (a set that lies above it).
struct HydrostaticSpec {
  OnSet<HydrostaticLoad> on;
  config::Origin level_origin;
};

// A [[structure.added_mass]] entry: its model (faces found by the build), whether `bottom` was
// given (else the set's lowest point), and where its keys are.
struct AddedMassSpec {
  OnSet<AddedMass> on;
  bool bottom_given = false;
  config::Origin level_origin;
};

struct StructureSpec {
  std::vector<MaterialSpec> materials;
  std::vector<SectionSpec> sections;
  ElementOptions options;
  config::Origin follower_pressure_origin;
  MeshSpec mesh;
  std::vector<NodeSetSpec> node_sets;
  std::vector<OnSet<Support>> supports;
  std::vector<OnSet<NodalLoad>> nodal_loads;
  std::vector<OnSet<PressureLoad>> pressure_loads;
  std::vector<OnSet<TractionLoad>> traction_loads;
  std::vector<HydrostaticSpec> hydrostatic_loads;
  std::vector<BodyLoad> body_loads;
  std::vector<AddedMassSpec> added_masses;
  std::vector<GroundMotion> ground_motions;
  AnalysisSpec analysis;
  ControlNodeSpec control;
};

// `root` is the document root; relative mesh and record files resolve against `case_dir`.
// Throws core::InputError (at the key) for what the sections alone show to be wrong.
StructureSpec read_structure_spec(const config::TableView& root,
                                  const std::filesystem::path& case_dir);
// The [structure.analysis] type of the document root `root`, for the checks a run makes before
// it reads the rest.
AnalysisType read_analysis_type(const config::TableView& root);

}  // namespace seiche::fem
