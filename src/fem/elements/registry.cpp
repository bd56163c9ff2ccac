// The one registry of element kinds (docs/architecture.md "Registries": registered in one .cpp).
#include <iterator>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/elements/element_kind.hpp"

namespace seiche::fem {

namespace {
constexpr ElementTraits shell_traits{.family = ElementFamily::shell,
                                     .dofs_per_node = 6,
                                     .mid_surface = true,
                                     .local_faces = 0,
                                     .through_thickness_section = true,
                                     .follower_pressure = true};
constexpr ElementTraits brick_traits{.family = ElementFamily::brick,
                                     .dofs_per_node = 3,
                                     .mid_surface = false,
                                     .local_faces = 6,
                                     .through_thickness_section = false,
                                     .follower_pressure = false};

struct Entry {
  const char* name;
  ElementKind kind;
  int nodes;
  const ElementTraits* traits;
};
// In the order of ElementKind (element_traits indexes it by kind).
constexpr Entry entries[] = {
    // serendipity: reduced MITC9 membrane, MITC8 (BDFM) shear
    {"shell8", ElementKind::shell8, 8, &shell_traits},
    {"shell9", ElementKind::shell9, 9, &shell_traits},  // MITC9 membrane, MITC9 (RT) shear tying
    {"hex20", ElementKind::hex20, 20, &brick_traits},
    {"hex27", ElementKind::hex27, 27, &brick_traits},
};
constexpr bool in_kind_order() {
  for (std::size_t i = 0; i < std::size(entries); ++i) {
    if (static_cast<std::size_t>(entries[i].kind) != i) return false;
  }
  return true;
}
static_assert(in_kind_order(), "entries must follow the order of ElementKind");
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

const ElementTraits& element_traits(ElementKind kind) {
  return *entries[static_cast<std::size_t>(kind)].traits;
}

}  // namespace seiche::fem
