#include "fem/structure_response.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "fem/corotational.hpp"
#include "fem/element_kernels.hpp"
#include "fem/materials/element_history.hpp"

namespace seiche::fem {

StructureResponse::StructureResponse(const Assembler& assembler, Kinematics kinematics)
    : asmb_(assembler), kinematics_(kinematics) {
  const Model& model = asmb_.model();
  first_.reserve(static_cast<std::size_t>(model.mesh.elements()));
  for (int e = 0; e < model.mesh.elements(); ++e) {
    first_.push_back(history_.offset.size() - 1);
    const int size = element_history_size(model, e);
    for (int p = 0; p < element_points(model, e); ++p) history_.add_point(size);
  }
  for (const Material& m : model.materials) symmetric_ = symmetric_ && has_symmetric_tangent(m);
  for (const LayeredSection& s : model.sections) {
    for (const LayeredSection::Bar& bar : s.bars) {
      symmetric_ = symmetric_ && has_symmetric_tangent(bar.law);
    }
  }
  rotation_.assign(static_cast<std::size_t>(model.mesh.nodes()), Mat3::Identity());
  rotation_committed_ = rotation_;
  if (kinematics_ == Kinematics::corotational) cache_linear_stiffness();
}

void StructureResponse::cache_linear_stiffness() {
  const Model& model = asmb_.model();
  linear_stiffness_.resize(static_cast<std::size_t>(model.mesh.elements()));
  for (int e = 0; e < model.mesh.elements(); ++e) {
    if (element_history_size(model, e) > 0 || model.section_of(e)) continue;
    ElementMatrix K;
    element_stiffness(model, e, K);
    linear_stiffness_[static_cast<std::size_t>(e)] = K;
  }
}

void StructureResponse::evaluate(const Eigen::VectorXd& u, SparseMatrix& K, Eigen::VectorXd& f) {
  const Model& model = asmb_.model();
  if (kinematics_ == Kinematics::corotational) {
    asmb_.assemble_response(
        [&](int e, ElementVector& fe, ElementMatrix& Ke) { element_corotational(e, u, fe, Ke); }, K,
        f);
    return;
  }
  asmb_.assemble_response(
      [&](int e, ElementVector& fe, ElementMatrix& Ke) {
        ElementVector ue;
        asmb_.gather(e, u, ue);
        element_internal_force(model, e, ue, {&history_, first_point(e)}, fe, Ke);
      },
      K, f);
}

// (CR1-CR9) around the small-strain element on its reference geometry, with its history. Called
// concurrently for the elements of one colour: reads rotation_, writes only e's trial history.
void StructureResponse::element_corotational(int e, const Eigen::VectorXd& u, ElementVector& fe,
                                             ElementMatrix& Ke) {
  const Model& model = asmb_.model();
  CorotationalElement ce;
  corotational_element(e, u, ce);
  // The local response captures one pointer (fits std::function's local buffer: no allocation).
  struct Local {
    const Model* model;
    int e;
    ElementHistory history;
  } ctx{&model, e, {&history_, first_point(e)}};
  const LocalResponse local = [c = &ctx](const ElementVector& ud, ElementVector& f,
                                         ElementMatrix& K) {
    element_internal_force(*c->model, c->e, ud, c->history, f, K);
  };
  const Eigen::MatrixXd& Kd = linear_stiffness_[static_cast<std::size_t>(e)];
  const LocalResponse linear = [K0 = &Kd](const ElementVector& ud, ElementVector& f,
                                          ElementMatrix& K) {
    K = *K0;
    f.noalias() = *K0 * ud;  // f_d = K_d u_d
  };
  corotational_response(ce, Kd.size() > 0 ? linear : local, fe, Ke);
}

// The element's reference and current node positions and current nodal rotations.
void StructureResponse::corotational_element(int e, const Eigen::VectorXd& u,
                                             CorotationalElement& ce) const {
  const Model& model = asmb_.model();
  const auto nodes = model.mesh.element_nodes(e);
  const int dpn = element_dofs_per_node(model, e);
  ElementVector ue;
  asmb_.gather(e, u, ue);
  ce.nodes = static_cast<int>(nodes.size());
  ce.rotations = dpn == 6;
  for (int a = 0; a < ce.nodes; ++a) {
    const auto n = static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)]);
    ce.X[a] = model.mesh.x[n];
    ce.x[a] = ce.X[a] + ue.segment<3>(dpn * a);
    ce.R[a] = rotation_[n];
  }
}

void StructureResponse::local_displacements(int e, const Eigen::VectorXd& u,
                                            ElementVector& ud) const {
  if (kinematics_ == Kinematics::small) {
    asmb_.gather(e, u, ud);
    return;
  }
  CorotationalElement ce;
  corotational_element(e, u, ce);
  Mat3 Re;
  corotational_deformation(ce, ud, Re);
}

template <class Visit>
void StructureResponse::for_each_rotation_node(Visit&& visit) const {
  const DofMap& dofs = asmb_.dofs();
  for (int n = 0; n < static_cast<int>(dofs.count.size()); ++n) {
    if (dofs.count[static_cast<std::size_t>(n)] == 6) {
      visit(n, dofs.first[static_cast<std::size_t>(n)]);
    }
  }
}

namespace {

bool rotations_prescribed(const DofMap& dofs, int g) {
  return dofs.eq[g + 3] < 0 && dofs.eq[g + 4] < 0 && dofs.eq[g + 5] < 0;
}

}  // namespace

void StructureResponse::add_correction(Eigen::VectorXd& u, const Eigen::VectorXd& du) {
  if (kinematics_ == Kinematics::small) {
    u += du;
    return;
  }
  const DofMap& dofs = asmb_.dofs();
  for (int n = 0; n < static_cast<int>(dofs.count.size()); ++n) {
    const int g = dofs.first[static_cast<std::size_t>(n)];
    const int count = dofs.count[static_cast<std::size_t>(n)];
    if (count == 0) continue;
    u.segment<3>(g) += du.segment<3>(g);
    if (count < 6) continue;
    Mat3& R = rotation_[static_cast<std::size_t>(n)];
    const Vec3 dtheta = du.segment<3>(g + 3);
    // (CR10) spatial increment; a fully prescribed node follows its total rotation vector
    R = rotations_prescribed(dofs, g) ? rotation_exp(u.segment<3>(g + 3) + dtheta)
                                      : Mat3(rotation_exp(dtheta) * R);
    u.segment<3>(g + 3) = rotation_log(R);
  }
}

void StructureResponse::follow_prescribed(const Eigen::VectorXd& u, bool committed) {
  if (kinematics_ == Kinematics::small) return;
  for_each_rotation_node([&](int n, int g) {
    if (!rotations_prescribed(asmb_.dofs(), g)) return;
    const auto i = static_cast<std::size_t>(n);
    rotation_[i] = rotation_exp(u.segment<3>(g + 3));  // (CR10)
    if (committed) rotation_committed_[i] = rotation_[i];
  });
}

// (CR11) translations u - u0; rotations log(R_a R_a,committed^T), |.| <= pi.
Eigen::VectorXd StructureResponse::increment(const Eigen::VectorXd& u,
                                             const Eigen::VectorXd& u0) const {
  Eigen::VectorXd d = u - u0;
  if (kinematics_ == Kinematics::small) return d;
  for_each_rotation_node([&](int n, int g) {
    const auto i = static_cast<std::size_t>(n);
    d.segment<3>(g + 3) = rotation_log(rotation_[i] * rotation_committed_[i].transpose());
  });
  return d;
}

// (CR12) exp([dphi]x) exp([dtheta]x) = exp([dtheta + H(dtheta) dphi]x) to first order in dphi:
// the rotation columns (c_x c_y c_z) of each 6-DOF node become (c_x c_y c_z) H, entry by entry
// (the three columns share their rows in the assembler's node-graph pattern).
void StructureResponse::apply_increment_jacobian(SparseMatrix& A, const Eigen::VectorXd& d) const {
  const int* outer = A.outerIndexPtr();
  double* values = A.valuePtr();
  for_each_rotation_node([&](int, int g) {
    const Mat3 H = rotation_log_jacobian(d.segment<3>(g + 3));
    const int length = outer[g + 4] - outer[g + 3];
    for (int k = 0; k < length; ++k) {
      Eigen::RowVector3d row;
      for (int p = 0; p < 3; ++p) row[p] = values[outer[g + 3 + p] + k];
      row = row * H;
      for (int q = 0; q < 3; ++q) values[outer[g + 3 + q] + k] = row[q];
    }
  });
}

void StructureResponse::commit() {
  history_.commit();
  rotation_committed_ = rotation_;
}

void StructureResponse::restore(const Snapshot& s) {
  if (s.history.size() != history_.committed.size() || s.rotations.size() != rotation_.size()) {
    throw core::InputError(fmt::format(
        "the checkpoint's structure state does not fit this case ({} material history values "
        "and {} nodes where the case has {} and {}); restart with the case it was written with",
        s.history.size(), s.rotations.size(), history_.committed.size(), rotation_.size()));
  }
  history_.committed = history_.trial = s.history;
  rotation_committed_ = rotation_ = s.rotations;
}

void StructureResponse::revert() {
  history_.revert();
  rotation_ = rotation_committed_;
}

}  // namespace seiche::fem
