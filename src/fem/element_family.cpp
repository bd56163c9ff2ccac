#include "fem/element_family.hpp"

#include "core/error.hpp"

namespace seiche::fem {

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

}  // namespace seiche::fem
