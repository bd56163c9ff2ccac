#include "fem/assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <string>

#include "core/error.hpp"
#include "core/stop_signal.hpp"
#include "fem/element_kernels.hpp"
#include "fem/elements/shell_assumed_strain.hpp"
#include "fem/hydrostatic_load.hpp"

namespace seiche::fem {

Assembler::Assembler(const Model& model, const DofMap& dofs) : model_(model), dofs_(dofs) {
  build_pattern();
  build_colours();
  build_loads();
  build_added_mass();
}

// Node graph (nodes sharing an element), expanded to DOF columns; per element the row offset
// of node a inside the columns of node b.
void Assembler::build_pattern() {
  const Mesh& mesh = model_.mesh;
  std::vector<std::vector<int>> adj(mesh.nodes());
  for (int e = 0; e < mesh.elements(); ++e) {
    if (e % 4096 == 0) core::stop_point();  // set-up only: SIGTERM honoured within a second
    const auto nodes = mesh.element_nodes(e);
    for (int b : nodes) adj[b].insert(adj[b].end(), nodes.begin(), nodes.end());
  }
  std::vector<std::vector<int>> off(mesh.nodes());
  outer_.assign(dofs_.total + 1, 0);
  std::size_t nnz = 0;
  for (int b = 0; b < mesh.nodes(); ++b) {
    std::sort(adj[b].begin(), adj[b].end());
    adj[b].erase(std::unique(adj[b].begin(), adj[b].end()), adj[b].end());
    int rows = 0;
    for (int a : adj[b]) off[b].push_back(rows), rows += dofs_.count[a];
    for (int c = 0; c < dofs_.count[b]; ++c) {
      outer_[dofs_.first[b] + c] = static_cast<int>(nnz);
      for (int a : adj[b]) {
        for (int r = 0; r < dofs_.count[a]; ++r) inner_.push_back(dofs_.first[a] + r);
      }
      nnz += rows;
    }
  }
  outer_[dofs_.total] = static_cast<int>(nnz);
  elem_off_.assign(mesh.elements() + 1, 0);
  for (int e = 0; e < mesh.elements(); ++e) {
    const auto nodes = mesh.element_nodes(e);
    for (int b : nodes) {
      for (int a : nodes) {
        const auto it = std::lower_bound(adj[b].begin(), adj[b].end(), a);
        pair_offset_.push_back(off[b][it - adj[b].begin()]);
      }
    }
    elem_off_[e + 1] = static_cast<int>(pair_offset_.size());
  }
  // Free-free block: keep the entries whose row and column are free.
  ff_outer_.assign(dofs_.free + 1, 0);
  for (int g = 0; g < dofs_.total; ++g) {
    if (dofs_.eq[g] < 0) continue;
    for (int k = outer_[g]; k < outer_[g + 1]; ++k) {
      if (dofs_.eq[inner_[k]] < 0) continue;
      ff_inner_.push_back(dofs_.eq[inner_[k]]);
      ff_src_.push_back(k);
    }
    ff_outer_[dofs_.eq[g] + 1] = static_cast<int>(ff_inner_.size());
  }
}

// Greedy colouring: an element takes the lowest colour not used by an element sharing a node.
void Assembler::build_colours() {
  const Mesh& mesh = model_.mesh;
  std::vector<std::vector<int>> node_elems(mesh.nodes());
  for (int e = 0; e < mesh.elements(); ++e) {
    for (int n : mesh.element_nodes(e)) node_elems[n].push_back(e);
  }
  std::vector<int> colour(mesh.elements(), -1);
  int ncol = 0;
  std::vector<char> used;
  for (int e = 0; e < mesh.elements(); ++e) {
    used.assign(ncol + 1, 0);
    for (int n : mesh.element_nodes(e)) {
      for (int o : node_elems[n]) {
        if (colour[o] >= 0) used[colour[o]] = 1;
      }
    }
    int c = 0;
    while (used[c]) ++c;
    colour[e] = c;
    ncol = std::max(ncol, c + 1);
  }
  colour_start_.assign(ncol + 1, 0);
  for (int c : colour) ++colour_start_[c + 1];
  for (int c = 0; c < ncol; ++c) colour_start_[c + 1] += colour_start_[c];
  colour_elems_.resize(mesh.elements());
  std::vector<int> fill(colour_start_.begin(), colour_start_.end() - 1);
  for (int e = 0; e < mesh.elements(); ++e) colour_elems_[fill[colour[e]]++] = e;
}

SparseMatrix Assembler::empty_matrix() const {
  SparseMatrix A(dofs_.total, dofs_.total);
  A.resizeNonZeros(static_cast<Eigen::Index>(inner_.size()));
  std::copy(outer_.begin(), outer_.end(), A.outerIndexPtr());
  std::copy(inner_.begin(), inner_.end(), A.innerIndexPtr());
  std::fill(A.valuePtr(), A.valuePtr() + inner_.size(), 0.0);
  return A;
}

// Elements per stop point of an assembly (core/stop_signal.hpp: set-up only): 256 hex20 bricks'
// stiffness take about 0.13 s on one thread of the development VM.
constexpr int assembly_piece = 256;

// Calls work(e) for every element, colour after colour, in parallel inside a colour (no two
// elements of a colour share a node, so their scatters never meet, and the colour's pieces of
// assembly_piece elements, a stop point before each, give the same sums). An exception names
// the element and is rethrown after the loop (exceptions must not leave an OpenMP region).
template <class Work>
void Assembler::for_each_element(Work&& work) const {
  std::exception_ptr error;
  for (int c = 0; c < colours() && !error; ++c) {
    for (int first = colour_start_[c]; first < colour_start_[c + 1] && !error;
         first += assembly_piece) {
      core::stop_point();
      const int last = std::min(first + assembly_piece, colour_start_[c + 1]);
#pragma omp parallel for schedule(dynamic, 8)
      for (int k = first; k < last; ++k) {
        const int e = colour_elems_[k];
        try {
          work(e);
        } catch (const std::exception& ex) {
#pragma omp critical(seiche_fem_assembly_error)
          if (!error)
            error = std::make_exception_ptr(
                core::NumericalError("element " + std::to_string(e) + ": " + ex.what()));
        }
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

// Adds the element matrix Ke into the CSC values through the element's pair offsets.
void Assembler::scatter_matrix(int e, const ElementMatrix& Ke, double* values) const {
  const auto nodes = model_.mesh.element_nodes(e);
  const int n = static_cast<int>(nodes.size()), dpn = element_dofs_per_node(model_, e);
  const int* po = pair_offset_.data() + elem_off_[e];
  for (int b = 0; b < n; ++b) {
    for (int cb = 0; cb < dpn; ++cb) {
      double* col = values + outer_[dofs_.first[nodes[b]] + cb];
      for (int a = 0; a < n; ++a) {
        double* dst = col + po[b * n + a];
        for (int ra = 0; ra < dpn; ++ra) dst[ra] += Ke(dpn * a + ra, dpn * b + cb);
      }
    }
  }
}

SparseMatrix Assembler::assemble(Kind kind) const {
  SparseMatrix A = empty_matrix();
  double* values = A.valuePtr();
  for_each_element([&](int e) {
    ElementMatrix Ke;
    if (kind == Kind::stiffness)
      element_stiffness(model_, e, Ke);
    else
      element_mass(model_, e, Ke);
    scatter_matrix(e, Ke, values);
  });
  return A;
}

void Assembler::assemble_response(const ElementResponse& response, SparseMatrix& K,
                                  Eigen::VectorXd& f) const {
  K = empty_matrix();
  f = Eigen::VectorXd::Zero(dofs_.total);
  double* values = K.valuePtr();
  for_each_element([&](int e) {
    ElementVector fe;
    ElementMatrix Ke;
    response(e, fe, Ke);
    scatter_matrix(e, Ke, values);
    scatter_vector(e, fe, f);
  });
}

void Assembler::gather(int e, const Eigen::VectorXd& u, ElementVector& ue) const {
  const auto nodes = model_.mesh.element_nodes(e);
  const int dpn = element_dofs_per_node(model_, e);
  ue.resize(static_cast<Eigen::Index>(nodes.size()) * dpn);
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (int r = 0; r < dpn; ++r) ue[dpn * static_cast<int>(a) + r] = u[dofs_.first[nodes[a]] + r];
  }
}

SparseMatrix Assembler::stiffness() const {
  return assemble(Kind::stiffness);
}
SparseMatrix Assembler::consistent_mass() const {
  return assemble(Kind::mass);
}

Eigen::VectorXd Assembler::lumped_mass() const {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(dofs_.total);
  for (int e = 0; e < model_.mesh.elements(); ++e) {
    ElementVector me;
    element_lumped_mass(model_, e, me);
    scatter_vector(e, me, m);
  }
  return m;
}

void Assembler::build_added_mass() {
  if (!model_.added_masses.empty()) added_ = added_mass_blocks(model_, dofs_);
}

// The blocks into the full pattern: a node's own translations lie in its diagonal block, which
// every node of an element has, so the sum keeps the pattern free_block() maps.
SparseMatrix Assembler::added_mass() const {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * added_.size());
  for (const NodalAddedMass& a : added_) {
    const int first = dofs_.first[a.node];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) entries.emplace_back(first + i, first + j, a.block(i, j));
    }
  }
  SparseMatrix blocks(dofs_.total, dofs_.total);
  blocks.setFromTriplets(entries.begin(), entries.end());
  return SparseMatrix(empty_matrix() + blocks);
}

SparseMatrix Assembler::total_consistent_mass() const {
  SparseMatrix M = consistent_mass();
  if (has_added_mass()) M += added_mass();
  return M;
}

Eigen::VectorXd Assembler::total_lumped_mass() const {
  Eigen::VectorXd m = lumped_mass();
  for (const NodalAddedMass& a : added_) {
    const double off = (a.block - Mat3(a.block.diagonal().asDiagonal())).cwiseAbs().maxCoeff();
    if (off > 1e-9 * a.block.diagonal().cwiseAbs().maxCoeff()) {
      throw core::InputError(fmt::format(
          "the added mass of node {} at ({:.4g}, {:.4g}, {:.4g}) m acts along a normal "
          "inclined to the axes (its n n^T block is not diagonal), which a lumped (diagonal) "
          "mass cannot hold: set [structure.analysis] lumped_mass = false",
          a.node, model_.mesh.x[a.node].x(), model_.mesh.x[a.node].y(), model_.mesh.x[a.node].z()));
    }
    m.segment<3>(dofs_.first[a.node]) += a.block.diagonal();
  }
  return m;
}

void Assembler::scatter_vector(int e, const Eigen::Ref<const Eigen::VectorXd>& fe,
                               Eigen::VectorXd& f) const {
  const auto nodes = model_.mesh.element_nodes(e);
  const int dpn = element_dofs_per_node(model_, e);
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (int r = 0; r < dpn; ++r) f[dofs_.first[nodes[a]] + r] += fe[dpn * a + r];
  }
}

// Load vectors for a unit history, computed once (body loads: f = M_consistent a; hydrostatic
// loads: fem/hydrostatic_load.hpp).
void Assembler::build_loads() {
  for (const NodalLoad& l : model_.nodal_loads) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs_.total);
    for (int n : l.nodes) {
      for (int d = 0; d < 3; ++d) f[dofs_.first[n] + d] += l.force[d];
      for (int d = 0; d < 3 && dofs_.count[n] == 6; ++d) f[dofs_.first[n] + 3 + d] += l.moment[d];
    }
    load_vectors_.push_back(std::move(f));
    load_histories_.push_back(&l.history);
  }
  for (const PressureLoad& l : model_.pressure_loads) {
    if (model_.options.follower_pressure) break;  // add_follower_pressure
    Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs_.total);
    for (const Face& face : l.faces) {
      ElementVector fe;
      element_pressure(model_, face, l.pressure, fe);
      scatter_vector(face.element, fe, f);
    }
    load_vectors_.push_back(std::move(f));
    load_histories_.push_back(&l.history);
  }
  for (const TractionLoad& l : model_.traction_loads) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs_.total);
    for (const Face& face : l.faces) {
      ElementVector fe;
      element_traction(model_, face, l.traction, fe);
      scatter_vector(face.element, fe, f);
    }
    load_vectors_.push_back(std::move(f));
    load_histories_.push_back(&l.history);
  }
  for (const HydrostaticLoad& l : model_.hydrostatic_loads) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs_.total);
    add_hydrostatic_load(model_, dofs_, l, f);
    load_vectors_.push_back(std::move(f));
    load_histories_.push_back(&l.history);
  }
  if (model_.body_loads.empty()) return;
  const SparseMatrix M = consistent_mass();
  for (const BodyLoad& l : model_.body_loads) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(dofs_.total);
    for (int n = 0; n < model_.mesh.nodes(); ++n) {
      if (dofs_.count[n] > 0) a.segment<3>(dofs_.first[n]) = l.acceleration;
    }
    load_vectors_.push_back(M * a);
    load_histories_.push_back(&l.history);
  }
}

namespace {
double factor(const TimeFunction& history, double t, double ramp) {
  return history.t.empty() ? ramp : history(t);
}
}  // namespace

Eigen::VectorXd Assembler::load(double t, double ramp) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs_.total);
  for (std::size_t i = 0; i < load_vectors_.size(); ++i) {
    f += factor(*load_histories_[i], t, ramp) * load_vectors_[i];
  }
  return f;
}

void Assembler::add_follower_pressure(const Eigen::VectorXd& u, double t, double ramp,
                                      Eigen::VectorXd& f_ext, SparseMatrix& K) const {
  if (!model_.options.follower_pressure) return;
  for (const PressureLoad& l : model_.pressure_loads) {
    const double p = l.pressure * factor(l.history, t, ramp);
    if (p == 0.0) continue;
    for (const Face& face : l.faces) {
      if (!element_traits(model_.mesh.kind[face.element]).follower_pressure) {
        throw core::InputError(fmt::format(
            "follower pressure acts on shell faces only; element {} of a pressure load is a "
            "brick: use follower_pressure = false",
            face.element));
      }
      const auto nodes = model_.mesh.element_nodes(face.element);
      std::array<Vec3, 9> x{};
      for (std::size_t a = 0; a < nodes.size(); ++a) {
        x[a] = model_.mesh.x[nodes[a]] + u.segment<3>(dofs_.first[nodes[a]]);
      }
      ShellVector fe;
      ShellMatrix Ke;
      shell_follower_pressure(static_cast<int>(nodes.size()), x, face.side, p, fe, Ke);
      const int n = 6 * static_cast<int>(nodes.size());
      scatter_vector(face.element, fe.head(n), f_ext);
      scatter_matrix(face.element, -Ke.topLeftCorner(n, n), K.valuePtr());
    }
  }
}

bool Assembler::has_histories() const {
  for (const TimeFunction* h : load_histories_) {
    if (!h->t.empty()) return true;
  }
  for (const Support& s : model_.supports) {
    if (!s.history.t.empty()) return true;
  }
  return false;
}

Eigen::VectorXd Assembler::prescribed(double t, double ramp) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs_.total);
  for (const Support& s : model_.supports) {
    const double h = factor(s.history, t, ramp);
    for (int n : s.nodes) {
      for (int d = 0; d < dofs_.count[n]; ++d) {
        if (s.dofs[d]) u[dofs_.first[n] + d] = s.value[d] * h;
      }
    }
  }
  return u;
}

SparseMatrix Assembler::free_block(const SparseMatrix& A, bool lower_only) const {
  SparseMatrix F(dofs_.free, dofs_.free);
  const double* src = A.valuePtr();
  if (!lower_only) {
    F.resizeNonZeros(static_cast<Eigen::Index>(ff_inner_.size()));
    std::copy(ff_outer_.begin(), ff_outer_.end(), F.outerIndexPtr());
    std::copy(ff_inner_.begin(), ff_inner_.end(), F.innerIndexPtr());
    double* dst = F.valuePtr();
    for (std::size_t k = 0; k < ff_src_.size(); ++k) dst[k] = src[ff_src_[k]];
    return F;
  }
  // Rows are sorted within a column: the lower part of column j starts at the first row >= j.
  std::vector<int> start(static_cast<std::size_t>(dofs_.free));
  int* outer = F.outerIndexPtr();
  outer[0] = 0;
  for (int j = 0; j < dofs_.free; ++j) {
    const auto b = ff_inner_.begin();
    start[j] = static_cast<int>(std::lower_bound(b + ff_outer_[j], b + ff_outer_[j + 1], j) - b);
    outer[j + 1] = outer[j] + ff_outer_[j + 1] - start[j];
  }
  F.resizeNonZeros(outer[dofs_.free]);
  int* inner = F.innerIndexPtr();
  double* dst = F.valuePtr();
  for (int j = 0; j < dofs_.free; ++j) {
    for (int k = start[j], d = outer[j]; k < ff_outer_[j + 1]; ++k, ++d) {
      inner[d] = ff_inner_[k];
      dst[d] = src[ff_src_[k]];
    }
  }
  return F;
}

Eigen::VectorXd Assembler::to_free(const Eigen::VectorXd& full) const {
  Eigen::VectorXd v(dofs_.free);
  for (int g = 0; g < dofs_.total; ++g) {
    if (dofs_.eq[g] >= 0) v[dofs_.eq[g]] = full[g];
  }
  return v;
}

Eigen::VectorXd Assembler::to_full(const Eigen::VectorXd& free,
                                   const Eigen::VectorXd& fixed) const {
  Eigen::VectorXd v = fixed;
  for (int g = 0; g < dofs_.total; ++g) {
    if (dofs_.eq[g] >= 0) v[g] = free[dofs_.eq[g]];
  }
  return v;
}

}  // namespace seiche::fem
