// The one registry of element kinds (docs/architecture.md "Registries": registered in one .cpp).
#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/elements/element_kind.hpp"

namespace seiche::fem {

namespace {
struct Entry {
  const char* name;
  ElementKind kind;
  int nodes;
};
constexpr Entry entries[] = {
    {"shell8", ElementKind::shell8, 8},  // serendipity: reduced MITC9 membrane, MITC8 (BDFM) shear
    {"shell9", ElementKind::shell9, 9},  // MITC9 membrane, MITC9 (RT) edge shear tying
    {"hex20", ElementKind::hex20, 20},
    {"hex27", ElementKind::hex27, 27},
};
}  // namespace

std::vector<std::string> element_names() {
  std::vector<std::string> names;
  for (const auto& e : entries) names.emplace_back(e.name);
  return names;
}

ElementKind element_kind(const std::string& name) {
  for (const auto& e : entries) {
    if (name == e.name) return e.kind;
  }
  std::string msg = "unknown element \"" + name + "\"; valid: " + core::join(element_names());
  const std::string near = core::nearest(name, element_names());
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  throw core::InputError(msg);
}

std::string element_name(ElementKind kind) {
  for (const auto& e : entries) {
    if (e.kind == kind) return e.name;
  }
  return "?";
}

int element_nodes(ElementKind kind) {
  for (const auto& e : entries) {
    if (e.kind == kind) return e.nodes;
  }
  return 0;
}

bool is_shell(ElementKind kind) { return kind == ElementKind::shell8 || kind == ElementKind::shell9; }
int dofs_per_node(ElementKind kind) { return is_shell(kind) ? 6 : 3; }

}  // namespace seiche::fem
