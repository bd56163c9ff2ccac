#pragma once
// The closed set of element kinds and their registry (elements/registry.cpp): names as used in
// case files, node counts, and the traits of their family, the questions that code outside the
// element classes asks of an element (docs/architecture.md "The element family"). The element
// classes themselves are reached through fem/element_family.hpp.
#include <cstdint>
#include <string>
#include <vector>

namespace seiche::fem {

enum class ElementKind : std::uint8_t { shell8, shell9, hex20, hex27 };

// shell: degenerated shells, ShellAssumedStrain (shell8, shell9); brick: HexSolid (hex20, hex27).
enum class ElementFamily : std::uint8_t { shell, brick };

struct ElementTraits {
  ElementFamily family;
  int dofs_per_node;  // 6: translations and rotations (shells); 3: translations (bricks)
  // Geometry: a mid-surface with nodal directors, X = sum N_a (x_a + zeta h/2 V_a), zeta through
  // the thickness (shells); else a solid, X = sum N_a x_a, zeta the third natural coordinate.
  bool mid_surface;
  // Local faces a face load names by Face::side 0..local_faces-1 (bricks: 6, hex_face_nodes);
  // 0: the face is the whole element, on side +1 (top) or -1 (bottom) (shells).
  int local_faces;
  // Material points: in-plane Gauss points times the points of a through-thickness section,
  // plane-stress laminas each with its layer's law, so layered sections and lamina-only laws
  // need it (shells); else a solid Gauss rule of the element's law (bricks).
  bool through_thickness_section;
  // A pressure load may follow the current geometry (the load stiffness is derived: shells).
  bool follower_pressure;
};

std::vector<std::string> element_names();
// Throws core::InputError listing the valid names (and the nearest one).
ElementKind element_kind(const std::string& name);
std::string element_name(ElementKind kind);
int element_nodes(ElementKind kind);
const ElementTraits& element_traits(ElementKind kind);

}  // namespace seiche::fem
