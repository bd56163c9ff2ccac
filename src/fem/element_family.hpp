#pragma once
// The element family behind one interface (docs/architecture.md "The element family"):
// with_element builds the concrete element of element e of a model and hands it to generic
// code. Both classes, ShellAssumedStrain and HexSolid, offer the same members:
//
//   Matrix, Vector                               fixed-size types (54 / 81), dofs() of them used
//   dofs(), points()                             element DOFs, material points
//   stiffness(material, K), mass(rho, M)
//   internal_force(material, ue, history, f, K)  force and consistent tangent at ue
//   pressure_load(side, p, f), traction_load(side, q, f)
//                                                side: Face::side (shell side +-1, brick face)
//
// What code outside the classes asks of a family is in its traits (fem/elements/element_kind.hpp).
// Only the files that build elements include this header; the others use fem/element_kernels.hpp.
#include <utility>

#include "fem/element_kernels.hpp"
#include "fem/elements/hex_solid.hpp"
#include "fem/elements/shell_assumed_strain.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

// Through-thickness points of shell element e: Gauss points, or its layered section's layers.
ShellSection shell_section(const Model& model, int e);
ShellAssumedStrain make_shell(const Model& model, int e);
HexSolid make_hex(const Model& model, int e);

// f(element) for the element e of model: f(const ShellAssumedStrain&) or f(const HexSolid&) by
// its family. f returns the same type for both, never a reference into the element (which lives
// for the call only).
template <class F>
decltype(auto) with_element(const Model& model, int e, F&& f) {
  if (element_traits(model.mesh.kind[e]).family == ElementFamily::shell) {
    return std::forward<F>(f)(make_shell(model, e));
  }
  return std::forward<F>(f)(make_hex(model, e));
}

// Element DOF values ue on the element's fixed-size vector, zero past them.
template <class Element>
typename Element::Vector padded(const ElementVector& ue) {
  typename Element::Vector full = Element::Vector::Zero();
  full.head(ue.size()) = ue;
  return full;
}

}  // namespace seiche::fem
