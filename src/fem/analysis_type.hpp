#pragma once
// The structural analyses ([structure.analysis] type) as an enum and one table that maps each to
// its name in the case file and back, and says what kind of run it is. The schema's choices, the
// case builder, the log and every message take the names from here; nothing else compares the
// type's name.
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace seiche::fem {

enum class AnalysisType {
  linear_static,
  modal,
  linear_transient,
  nonlinear_static,
  nonlinear_transient
};

struct AnalysisTypeInfo {
  AnalysisType type;
  std::string_view name;  // in the case file
  bool nonlinear;         // material (and geometric) nonlinearity, Newton-Raphson
  bool time_stepping;     // Newmark / HHT-alpha in time (dt, end_time, ground motion)
  bool restartable;       // writes checkpoints a run can continue from
};

inline constexpr std::array<AnalysisTypeInfo, 5> analysis_types = {{
    {AnalysisType::linear_static, "static", false, false, false},
    {AnalysisType::modal, "modal", false, false, false},
    {AnalysisType::linear_transient, "transient", false, true, true},
    {AnalysisType::nonlinear_static, "nonlinear_static", true, false, true},
    {AnalysisType::nonlinear_transient, "nonlinear_transient", true, true, true},
}};

const AnalysisTypeInfo& info(AnalysisType type);
std::string_view name(AnalysisType type);
// The names, in the table's order (the schema's choices).
std::vector<std::string> analysis_type_names();
// The type of a name; throws core::InputError naming the valid ones for another name.
AnalysisType parse_analysis_type(std::string_view name);

}  // namespace seiche::fem
