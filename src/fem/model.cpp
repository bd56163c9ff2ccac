#include "fem/model.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/dof_map.hpp"

namespace seiche::fem {

double TimeFunction::operator()(double time) const {
  if (t.empty()) return 1.0;
  if (time <= t.front()) return f.front();
  if (time >= t.back()) return f.back();
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double s = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return f[i - 1] + s * (f[i] - f[i - 1]);
}

std::vector<std::string> support_types() {
  return {"fixed", "pinned", "symmetry_x", "symmetry_y", "symmetry_z", "free"};
}

std::array<bool, 6> support_mask(const std::string& type) {
  if (type == "fixed") return {true, true, true, true, true, true};
  if (type == "pinned") return {true, true, true, false, false, false};
  if (type == "symmetry_x") return {true, false, false, false, true, true};
  if (type == "symmetry_y") return {false, true, false, true, false, true};
  if (type == "symmetry_z") return {false, false, true, true, true, false};
  if (type == "free") return {};
  throw core::InputError("unknown support type \"" + type +
                         "\"; valid: " + core::join(support_types()));
}

int DofMap::node_of(int g) const {
  const auto it = std::upper_bound(first.begin(), first.end(), g);
  int node = static_cast<int>(it - first.begin()) - 1;
  while (node > 0 && count[node] == 0) --node;
  return node;
}

int DofMap::global_of(long equation) const {
  if (equation < 0) return -1;
  const auto it = std::find(eq.begin(), eq.end(), static_cast<int>(equation));
  return it == eq.end() ? -1 : static_cast<int>(it - eq.begin());
}

std::string DofMap::describe(int g) const {
  static const char* names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  const int node = node_of(g);
  return "node " + std::to_string(node) + " " + names[g - first[node]];
}

DofMap number_dofs(const Model& model) {
  const Mesh& mesh = model.mesh;
  DofMap map;
  map.count.assign(mesh.nodes(), 0);
  for (int e = 0; e < mesh.elements(); ++e) {
    for (int n : mesh.element_nodes(e)) {
      map.count[n] = std::max(map.count[n], element_traits(mesh.kind[e]).dofs_per_node);
    }
  }
  map.first.resize(mesh.nodes());
  for (int n = 0; n < mesh.nodes(); ++n) {
    map.first[n] = map.total;
    map.total += map.count[n];
  }
  std::vector<char> fixed(map.total, 0);
  for (const Support& s : model.supports) {
    for (int n : s.nodes) {
      for (int d = 0; d < map.count[n]; ++d) fixed[map.first[n] + d] |= s.dofs[d] ? 1 : 0;
    }
  }
  map.eq.assign(map.total, -1);
  for (int g = 0; g < map.total; ++g) {
    if (fixed[g])
      map.prescribed.push_back(g);
    else
      map.eq[g] = map.free++;
  }
  return map;
}

}  // namespace seiche::fem
