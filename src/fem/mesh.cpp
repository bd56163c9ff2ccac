#include "fem/mesh.hpp"

#include <Eigen/Geometry>

#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "fem/shape_functions.hpp"

namespace seiche::fem {

int Mesh::add_element(ElementKind k, std::span<const int> nodes, int mat, double thick) {
  kind.push_back(k);
  conn.insert(conn.end(), nodes.begin(), nodes.end());
  offset.push_back(static_cast<int>(conn.size()));
  material.push_back(mat);
  thickness.push_back(thick);
  return elements() - 1;
}

// Mid-surface normal g_xi x g_eta at each node of each shell element, averaged per node.
void compute_directors(Mesh& mesh) {
  if (static_cast<int>(mesh.director.size()) == mesh.nodes()) return;
  std::vector<Vec3> sum(mesh.x.size(), Vec3::Zero());
  for (int e = 0; e < mesh.elements(); ++e) {
    if (!element_traits(mesh.kind[e]).mid_surface) continue;
    const auto nodes = mesh.element_nodes(e);
    const int n = static_cast<int>(nodes.size());
    for (int a = 0; a < n; ++a) {
      const auto q = quad_node(a);
      const Shape2 s = quad_shape(n, q[0], q[1]);
      Vec3 g1 = Vec3::Zero(), g2 = Vec3::Zero();
      for (int b = 0; b < n; ++b) g1 += s.dxi[b] * mesh.x[nodes[b]], g2 += s.deta[b] * mesh.x[nodes[b]];
      const Vec3 nrm = g1.cross(g2).normalized();
      if (sum[nodes[a]].dot(nrm) < -0.5 * sum[nodes[a]].norm()) {
        throw core::InputError("shell element " + std::to_string(e) + " is oriented opposite to " +
                               "its neighbours at node " + std::to_string(nodes[a]) +
                               "; reorder its nodes");
      }
      sum[nodes[a]] += nrm;
    }
  }
  mesh.director.resize(mesh.x.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    mesh.director[i] = sum[i].norm() > 0 ? sum[i].normalized() : Vec3::UnitZ();
  }
}

std::vector<int> face_nodes(const Mesh& mesh, const Face& f) {
  const auto nodes = mesh.element_nodes(f.element);
  if (element_traits(mesh.kind[f.element]).local_faces == 0) return {nodes.begin(), nodes.end()};
  std::vector<int> out;
  for (int a : hex_face_nodes(static_cast<int>(nodes.size()), f.side)) out.push_back(nodes[a]);
  return out;
}

namespace {
template <class Map>
const typename Map::mapped_type& find_set(const Map& sets, const std::string& name,
                                          const char* what) {
  const auto it = sets.find(name);
  if (it != sets.end()) return it->second;
  std::vector<std::string> names;
  for (const auto& [k, v] : sets) names.push_back(k);
  std::string msg = std::string("unknown ") + what + " set \"" + name + "\"; the mesh has: " +
                    (names.empty() ? std::string("(none)") : core::join(names));
  const std::string near = core::nearest(name, names);
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  throw core::InputError(msg);
}
}  // namespace

const std::vector<int>& node_set(const Mesh& mesh, const std::string& name) {
  return find_set(mesh.node_sets, name, "node");
}
const std::vector<Face>& face_set(const Mesh& mesh, const std::string& name) {
  return find_set(mesh.face_sets, name, "face");
}

}  // namespace seiche::fem
