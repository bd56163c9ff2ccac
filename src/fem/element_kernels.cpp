#include "fem/element_kernels.hpp"

#include <algorithm>

#include "fem/element_family.hpp"

namespace seiche::fem {

namespace {
const Material& element_material(const Model& model, int e) {
  return model.materials[model.mesh.material[e]];
}
}  // namespace

int element_dofs_per_node(const Model& model, int e) {
  return element_traits(model.mesh.kind[e]).dofs_per_node;
}

int element_history_size(const Model& model, int e) {
  int n = history_size(element_material(model, e));
  if (const LayeredSection* layered = model.section_of(e)) {
    for (const LayeredSection::Bar& bar : layered->bars) n = std::max(n, history_size(bar.law));
  }
  return n;
}

void element_stiffness(const Model& model, int e, ElementMatrix& K) {
  with_element(model, e, [&]<class Element>(const Element& element) {
    typename Element::Matrix Ke;
    element.stiffness(element_material(model, e), Ke);
    K = Ke.topLeftCorner(element.dofs(), element.dofs());
  });
}

int element_points(const Model& model, int e) {
  return with_element(model, e, [](const auto& element) { return element.points(); });
}

// The element's fixed-size internal_force on its first ue.size() DOFs.
void element_internal_force(const Model& model, int e, const ElementVector& ue,
                            const ElementHistory& history, ElementVector& f, ElementMatrix& K) {
  with_element(model, e, [&]<class Element>(const Element& element) {
    typename Element::Vector fe;
    typename Element::Matrix Ke;
    element.internal_force(element_material(model, e), padded<Element>(ue), history, fe, Ke);
    f = fe.head(ue.size());
    K = Ke.topLeftCorner(ue.size(), ue.size());
  });
}

void element_mass(const Model& model, int e, ElementMatrix& M) {
  const double rho = density(element_material(model, e));
  with_element(model, e, [&]<class Element>(const Element& element) {
    typename Element::Matrix Me;
    element.mass(rho, Me);
    M = Me.topLeftCorner(element.dofs(), element.dofs());
  });
}

// HRZ lumping: m_ii = M_ii * (total / sum of translational M_ii) (Hinton, Rock & Zienkiewicz
// 1976, Earthq. Eng. Struct. Dyn. 4), same factor on rotations.
void element_lumped_mass(const Model& model, int e, ElementVector& m) {
  ElementMatrix M;
  element_mass(model, e, M);
  const int dpn = element_dofs_per_node(model, e), n = static_cast<int>(M.rows()) / dpn;
  double total = 0.0, diag = 0.0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) total += M(dpn * a, dpn * b);
    diag += M(dpn * a, dpn * a);
  }
  m = M.diagonal() * (total / diag);
}

void element_pressure(const Model& model, const Face& face, double p, ElementVector& f) {
  with_element(model, face.element, [&]<class Element>(const Element& element) {
    typename Element::Vector fe;
    element.pressure_load(face.side, p, fe);
    f = fe.head(element.dofs());
  });
}

void element_traction(const Model& model, const Face& face, const Vec3& q, ElementVector& f) {
  with_element(model, face.element, [&]<class Element>(const Element& element) {
    typename Element::Vector fe;
    element.traction_load(face.side, q, fe);
    f = fe.head(element.dofs());
  });
}

}  // namespace seiche::fem
