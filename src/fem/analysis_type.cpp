#include "fem/analysis_type.hpp"

#include "core/error.hpp"
#include "core/strings.hpp"

namespace seiche::fem {

const AnalysisTypeInfo& info(AnalysisType type) {
  for (const AnalysisTypeInfo& i : analysis_types) {
    if (i.type == type) return i;
  }
  throw std::logic_error("fem::info: an AnalysisType without an entry in analysis_types");
}

std::string_view name(AnalysisType type) {
  return info(type).name;
}

std::vector<std::string> analysis_type_names() {
  std::vector<std::string> names;
  for (const AnalysisTypeInfo& i : analysis_types) names.emplace_back(i.name);
  return names;
}

AnalysisType parse_analysis_type(std::string_view text) {
  for (const AnalysisTypeInfo& i : analysis_types) {
    if (i.name == text) return i.type;
  }
  throw core::InputError("[structure.analysis] type = \"" + std::string(text) +
                         "\" is not an analysis; valid: " + core::join(analysis_type_names()));
}

}  // namespace seiche::fem
