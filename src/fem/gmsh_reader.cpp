#include "fem/gmsh_reader.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "fem/shape_functions.hpp"

namespace seiche::fem {

namespace {

// Gmsh -> VTK node order: vtk[i] = gmsh[map[i]] (Gmsh manual §9.2 node ordering).
constexpr int hex20_map[20] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 13, 9, 16, 18, 19, 17, 10, 12, 14, 15};
constexpr int hex27_map[27] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 13, 9,  16, 18,
                               19, 17, 10, 12, 14, 15, 22, 23, 21, 24, 20, 25, 26};

class Lines {
 public:
  Lines(const std::string& text, std::string source) : in_(text), source_(std::move(source)) {}
  std::string next() {
    std::string l;
    if (!std::getline(in_, l)) fail("unexpected end of file");
    ++line_;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return l;
  }
  bool more(std::string& l) {
    if (!std::getline(in_, l)) return false;
    ++line_;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return true;
  }
  template <class... T>
  void read(std::istringstream& s, T&... v) {
    ((s >> v), ...);
    if (s.fail()) fail("malformed numbers");
  }
  [[noreturn]] void fail(const std::string& msg) const {
    throw core::InputError(source_ + ":" + std::to_string(line_) + ": " + msg);
  }

 private:
  std::istringstream in_;
  std::string source_;
  int line_ = 0;
};

struct Raw {
  std::map<std::pair<int, int>, std::vector<int>> entity_groups;  // (dim, tag) -> physical tags
  std::map<std::pair<int, int>, std::string> names;                // (dim, phys tag) -> name
  std::map<long, int> node_index;                                  // gmsh tag -> mesh node
  struct Elem { int type, dim, entity; std::vector<long> nodes; };
  std::vector<Elem> elems;
};

void read_entities(Lines& in, Raw& raw) {
  std::istringstream h(in.next());
  long n[4];
  in.read(h, n[0], n[1], n[2], n[3]);
  for (int dim = 0; dim < 4; ++dim) {
    for (long k = 0; k < n[dim]; ++k) {
      std::istringstream s(in.next());
      int tag;
      double box;
      s >> tag;
      for (int b = 0; b < (dim == 0 ? 3 : 6); ++b) s >> box;
      long np = 0;
      in.read(s, np);
      auto& groups = raw.entity_groups[{dim, tag}];
      for (long p = 0; p < np; ++p) {
        int g;
        in.read(s, g);
        if (g == std::numeric_limits<int>::min()) in.fail("physical tag out of range");
        groups.push_back(std::abs(g));
      }
    }
  }
}

void read_nodes(Lines& in, Mesh& mesh, Raw& raw) {
  std::istringstream h(in.next());
  long blocks, total, lo, hi;
  in.read(h, blocks, total, lo, hi);
  for (long b = 0; b < blocks; ++b) {
    std::istringstream bh(in.next());
    int dim, tag, param;
    long count;
    in.read(bh, dim, tag, param, count);
    if (count < 0) in.fail("negative number of nodes in a block");
    std::vector<long> tags;  // not sized from the file: a huge count runs out of lines instead
    for (long k = 0; k < count; ++k) {
      std::istringstream s(in.next());
      in.read(s, tags.emplace_back());
    }
    for (long t : tags) {
      std::istringstream s(in.next());
      double x, y, z;
      in.read(s, x, y, z);
      raw.node_index[t] = mesh.add_node(Vec3(x, y, z));
    }
  }
}

int nodes_of_type(int type) {
  switch (type) {
    case 8: return 3;    // 3-node line
    case 10: return 9;   // 9-node quadrangle
    case 16: return 8;   // 8-node quadrangle
    case 12: return 27;  // 27-node hexahedron
    case 17: return 20;  // 20-node hexahedron
    case 15: return 1;   // point
    default: return -1;
  }
}

void read_elements(Lines& in, Raw& raw) {
  std::istringstream h(in.next());
  long blocks, total, lo, hi;
  in.read(h, blocks, total, lo, hi);
  for (long b = 0; b < blocks; ++b) {
    std::istringstream bh(in.next());
    int dim, entity, type;
    long count;
    in.read(bh, dim, entity, type, count);
    const int nn = nodes_of_type(type);
    if (nn < 0) {
      in.fail("unsupported element type " + std::to_string(type) +
              " (seiche reads 8/9-node quadrangles, 20/27-node hexahedra, 3-node lines, points)");
    }
    for (long k = 0; k < count; ++k) {
      std::istringstream s(in.next());
      long tag;
      Raw::Elem e{type, dim, entity, std::vector<long>(nn)};
      in.read(s, tag);
      for (auto& n : e.nodes) in.read(s, n);
      for (long n : e.nodes) {
        if (!raw.node_index.count(n)) in.fail("element " + std::to_string(tag) + " uses undefined node " + std::to_string(n));
      }
      raw.elems.push_back(std::move(e));
    }
  }
}

void read_names(Lines& in, Raw& raw) {
  std::istringstream h(in.next());
  int n;
  in.read(h, n);
  for (int k = 0; k < n; ++k) {
    std::istringstream s(in.next());
    int dim, tag;
    std::string name;
    in.read(s, dim, tag);
    std::getline(s, name);
    const auto open = name.find('"');
    const auto close = name.rfind('"');
    if (open == std::string::npos || close == open) in.fail("expected a physical name in quotes");
    raw.names[{dim, tag}] = name.substr(open + 1, close - open - 1);
  }
}

std::string group_name(const Raw& raw, int dim, int tag) {
  const auto it = raw.names.find({dim, tag});
  return it != raw.names.end() ? it->second : "physical_" + std::to_string(dim) + "_" + std::to_string(tag);
}

// Brick faces keyed by their sorted corner nodes.
std::map<std::array<int, 4>, Face> brick_faces(const Mesh& mesh) {
  std::map<std::array<int, 4>, Face> faces;
  for (int e = 0; e < mesh.elements(); ++e) {
    for (int f = 0; f < element_traits(mesh.kind[e]).local_faces; ++f) {
      const auto fn = face_nodes(mesh, {e, f});
      std::array<int, 4> key = {fn[0], fn[1], fn[2], fn[3]};
      std::sort(key.begin(), key.end());
      faces[key] = {e, f};
    }
  }
  return faces;
}

void build(const Raw& raw, double thickness, int material, Mesh& mesh) {
  std::vector<const Raw::Elem*> quads;
  for (const auto& e : raw.elems) {
    std::vector<int> n;
    for (long t : e.nodes) n.push_back(raw.node_index.at(t));
    int id = -1;
    if (e.type == 17 || e.type == 12) {
      std::vector<int> v(n.size());
      for (std::size_t i = 0; i < n.size(); ++i) v[i] = n[e.type == 17 ? hex20_map[i] : hex27_map[i]];
      id = mesh.add_element(e.type == 17 ? ElementKind::hex20 : ElementKind::hex27, v, material, 0.0);
    }
    const auto it = raw.entity_groups.find({e.dim, e.entity});
    if (it == raw.entity_groups.end()) continue;
    for (int g : it->second) {
      auto& set = mesh.node_sets[group_name(raw, e.dim, g)];
      set.insert(set.end(), n.begin(), n.end());
      if (id >= 0) mesh.element_sets[group_name(raw, e.dim, g)].push_back(id);
    }
  }
  const bool bricks = mesh.elements() > 0;
  const auto faces = bricks ? brick_faces(mesh) : std::map<std::array<int, 4>, Face>{};
  for (const auto& e : raw.elems) {
    if (e.type != 10 && e.type != 16) continue;
    std::vector<int> n;
    for (long t : e.nodes) n.push_back(raw.node_index.at(t));
    const auto it = raw.entity_groups.find({e.dim, e.entity});
    std::array<int, 4> key = {n[0], n[1], n[2], n[3]};
    std::sort(key.begin(), key.end());
    if (bricks && faces.count(key)) {  // a face of a brick: face sets only
      if (it != raw.entity_groups.end()) {
        for (int g : it->second) mesh.face_sets[group_name(raw, e.dim, g)].push_back(faces.at(key));
      }
      continue;
    }
    if (thickness <= 0.0) throw core::InputError("the Gmsh mesh has shell quadrangles: give [structure.mesh] thickness");
    const int id = mesh.add_element(e.type == 10 ? ElementKind::shell9 : ElementKind::shell8, n, material, thickness);
    mesh.face_sets["top"].push_back({id, 1});
    mesh.face_sets["bottom"].push_back({id, -1});
    if (it == raw.entity_groups.end()) continue;
    for (int g : it->second) mesh.element_sets[group_name(raw, e.dim, g)].push_back(id);
  }
  for (auto& [name, set] : mesh.node_sets) {
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
}

}  // namespace

void read_gmsh_text(const std::string& text, const std::string& source, double thickness,
                    int material, Mesh& mesh) {
  Lines in(text, source);
  Raw raw;
  std::string line;
  bool format = false;
  while (in.more(line)) {
    if (line == "$MeshFormat") {
      std::istringstream s(in.next());
      double version;
      int binary;
      in.read(s, version, binary);
      if (version < 4.0 || version >= 5.0 || binary != 0) in.fail("only Gmsh .msh 4.x ASCII is supported");
      format = true;
    } else if (line == "$PhysicalNames") {
      read_names(in, raw);
    } else if (line == "$Entities") {
      read_entities(in, raw);
    } else if (line == "$Nodes") {
      read_nodes(in, mesh, raw);
    } else if (line == "$Elements") {
      read_elements(in, raw);
    } else {
      continue;
    }
    if (!in.more(line) || line.rfind("$End", 0) != 0) in.fail("expected the $End line of the section");
  }
  if (!format) in.fail("no $MeshFormat section: not a Gmsh .msh file");
  build(raw, thickness, material, mesh);
  if (mesh.elements() == 0) throw core::InputError(source + ": no 8/9-node quadrangles or 20/27-node hexahedra");
}

void read_gmsh(const std::filesystem::path& path, double thickness, int material, Mesh& mesh) {
  std::ifstream f(path);
  if (!f) throw core::InputError("cannot read the Gmsh mesh " + path.string());
  std::stringstream ss;
  ss << f.rdbuf();
  read_gmsh_text(ss.str(), path.string(), thickness, material, mesh);
}

}  // namespace seiche::fem
