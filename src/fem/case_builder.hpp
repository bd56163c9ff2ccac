#pragma once
// From the validated [structure...] sections of a case file to a Model and the analysis
// settings (one place that reads them; defaults live in fem/schema.cpp).
#include <filesystem>
#include <string>

#include "config/table_view.hpp"
#include "fem/analysis_type.hpp"
#include "fem/linear_solver.hpp"
#include "fem/model.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/transient.hpp"

namespace seiche::fem {

struct AnalysisSpec {
  AnalysisType type = AnalysisType::linear_static;
  int modes = 6;
  bool lumped_mass = false;
  double end_time = 1.0;
  int output_every = 10;
  NewmarkOptions newmark;
  LinearSolver::Type solver = LinearSolver::Type::cholmod;
  std::string probe_set;
  // nonlinear_static: the path control and Newton settings (nonlinear_transient: the Newton
  // settings); the control DOF is the node of control_set (control_node, -1: none) and its
  // component (0..5), numbered by the structure solver.
  NonlinearStaticOptions nonlinear;
  Kinematics kinematics = Kinematics::small;
  int control_node = -1;
  int control_component = 2;
};

struct StructureCase {
  Model model;
  AnalysisSpec analysis;
};

// `root` is the document root; relative mesh files resolve against `case_dir`.
StructureCase build_structure(const config::TableView& root, const std::filesystem::path& case_dir);
// The [structure.analysis] type of the document root `root` (what build_structure reads), for
// the checks a run makes before it builds the model.
AnalysisType analysis_type(const config::TableView& root);

}  // namespace seiche::fem
