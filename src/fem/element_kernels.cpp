#include "fem/element_kernels.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace seiche::fem {

int element_dofs_per_node(const Model& model, int e) {
  return element_traits(model.mesh.kind[e]).dofs_per_node;
}

// Homogeneous: Gauss points; layered: the matrix layers' midpoints, zeta_k = -1 + (2k + 1)/n with
// weight 2/n, then each bar layer at zeta = 2 z / h with weight 2 A / h (A: area per unit width,
// so that (h/2) w sigma = A sigma is the bar force per unit width; theory §14.5).
ShellSection shell_section(const Model& model, int e) {
  const double h = model.mesh.thickness[e];
  const LayeredSection* layered = model.section_of(e);
  if (!layered) return gauss_section(h, model.options.shell_thickness_points);
  ShellSection sec;
  sec.thickness = h;
  const Material* matrix = &model.materials[static_cast<std::size_t>(layered->matrix)];
  for (int k = 0; k < layered->layers; ++k) {
    sec.zeta.push_back(-1.0 + (2.0 * k + 1.0) / layered->layers);
    sec.weight.push_back(2.0 / layered->layers);
    sec.material.push_back(matrix);
  }
  for (const LayeredSection::Bar& bar : layered->bars) {
    sec.zeta.push_back(2.0 * bar.z / h);
    sec.weight.push_back(2.0 * bar.area / h);
    sec.material.push_back(&bar.law);
  }
  return sec;
}

int element_history_size(const Model& model, int e) {
  int n = history_size(model.materials[model.mesh.material[e]]);
  if (const LayeredSection* layered = model.section_of(e)) {
    for (const LayeredSection::Bar& bar : layered->bars) n = std::max(n, history_size(bar.law));
  }
  return n;
}

ShellAssumedStrain make_shell(const Model& model, int e) {
  const Mesh& mesh = model.mesh;
  if (mesh.director.size() != mesh.x.size()) {
    throw core::InputError("shell directors not computed (call fem::compute_directors)");
  }
  const auto nodes = mesh.element_nodes(e);
  ShellNodes nd;
  nd.n = static_cast<int>(nodes.size());
  for (int a = 0; a < nd.n; ++a) {
    nd.x[a] = mesh.x[nodes[a]];
    nd.director[a] = mesh.director[nodes[a]];
  }
  ShellSection sec = shell_section(model, e);
  sec.drill_factor = model.options.drill_factor;
  sec.assumed_strain = model.options.assumed_strain;
  return {nd, sec};
}

HexSolid make_hex(const Model& model, int e) {
  const auto nodes = model.mesh.element_nodes(e);
  std::array<Vec3, 27> x{};
  for (std::size_t a = 0; a < nodes.size(); ++a) x[a] = model.mesh.x[nodes[a]];
  return {static_cast<int>(nodes.size()), x, model.options.brick_order};
}

void element_stiffness(const Model& model, int e, ElementMatrix& K) {
  const Material& mat = model.materials[model.mesh.material[e]];
  if (is_shell(model.mesh.kind[e])) {
    ShellMatrix Ks;
    const ShellAssumedStrain shell = make_shell(model, e);
    shell.stiffness(mat, Ks);
    K = Ks.topLeftCorner(shell.dofs(), shell.dofs());
  } else {
    HexMatrix Kh;
    const HexSolid hex = make_hex(model, e);
    hex.stiffness(mat, Kh);
    K = Kh.topLeftCorner(hex.dofs(), hex.dofs());
  }
}

int element_points(const Model& model, int e) {
  if (is_shell(model.mesh.kind[e])) {
    const LayeredSection* layered = model.section_of(e);
    return 9 * (layered ? layered->layers + static_cast<int>(layered->bars.size())
                        : model.options.shell_thickness_points);
  }
  const int o = model.options.brick_order;
  return o * o * o;
}

namespace {

// The element's fixed-size internal_force on its first ue.size() DOFs.
template <class Vector, class Matrix, class Element>
void padded_internal_force(const Element& element, const Material& mat, const ElementVector& ue,
                           const ElementHistory& history, ElementVector& f, ElementMatrix& K) {
  const auto n = ue.size();
  Vector u = Vector::Zero(), fe;
  Matrix Ke;
  u.head(n) = ue;
  element.internal_force(mat, u, history, fe, Ke);
  f = fe.head(n);
  K = Ke.topLeftCorner(n, n);
}

}  // namespace

void element_internal_force(const Model& model, int e, const ElementVector& ue,
                            const ElementHistory& history, ElementVector& f, ElementMatrix& K) {
  const Material& mat = model.materials[model.mesh.material[e]];
  if (is_shell(model.mesh.kind[e])) {
    padded_internal_force<ShellVector, ShellMatrix>(make_shell(model, e), mat, ue, history, f, K);
  } else {
    padded_internal_force<HexVector, HexMatrix>(make_hex(model, e), mat, ue, history, f, K);
  }
}

void element_mass(const Model& model, int e, ElementMatrix& M) {
  const double rho = density(model.materials[model.mesh.material[e]]);
  if (is_shell(model.mesh.kind[e])) {
    ShellMatrix Ms;
    const ShellAssumedStrain shell = make_shell(model, e);
    shell.mass(rho, Ms);
    M = Ms.topLeftCorner(shell.dofs(), shell.dofs());
  } else {
    HexMatrix Mh;
    const HexSolid hex = make_hex(model, e);
    hex.mass(rho, Mh);
    M = Mh.topLeftCorner(hex.dofs(), hex.dofs());
  }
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
  if (is_shell(model.mesh.kind[face.element])) {
    ShellVector fs;
    const ShellAssumedStrain shell = make_shell(model, face.element);
    shell.pressure_load(face.side, p, fs);
    f = fs.head(shell.dofs());
  } else {
    HexVector fh;
    const HexSolid hex = make_hex(model, face.element);
    hex.pressure_load(face.side, p, fh);
    f = fh.head(hex.dofs());
  }
}

void element_traction(const Model& model, const Face& face, const Vec3& q, ElementVector& f) {
  if (is_shell(model.mesh.kind[face.element])) {
    ShellVector fs;
    const ShellAssumedStrain shell = make_shell(model, face.element);
    shell.traction_load(face.side, q, fs);
    f = fs.head(shell.dofs());
  } else {
    HexVector fh;
    const HexSolid hex = make_hex(model, face.element);
    hex.traction_load(face.side, q, fh);
    f = fh.head(hex.dofs());
  }
}

}  // namespace seiche::fem
