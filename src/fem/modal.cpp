#include "fem/modal.hpp"

#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/CholmodSupport>
#include <cmath>

#include "core/error.hpp"
#include "fem/external_loads.hpp"
#include "fem/linear_solver.hpp"

namespace seiche::fem {

namespace {

// y = (K - sigma M)^-1 x, the operator Spectra's ShiftInvert mode requires.
class ShiftInvertOp {
 public:
  using Scalar = double;
  ShiftInvertOp(const SparseMatrix& K, const SparseMatrix& M, const DofMap& dofs)
      : K_(K), M_(M), dofs_(dofs) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    const SparseMatrix A = K_ - sigma * M_;
    solver_.factor(A, dofs_);
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<const Eigen::VectorXd> xv(x, rows());
    Eigen::Map<Eigen::VectorXd>(y, rows()) = solver_.solve(xv);
  }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  const DofMap& dofs_;
  LinearSolver solver_;
};

// y = M x.
class MassOp {
 public:
  using Scalar = double;
  explicit MassOp(const SparseMatrix& M) : M_(M) {}
  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.cols(); }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<const Eigen::VectorXd> xv(x, rows());
    Eigen::Map<Eigen::VectorXd>(y, rows()) = M_ * xv;
  }

 private:
  const SparseMatrix& M_;
};

SparseMatrix diagonal_matrix(const Eigen::VectorXd& d) {
  SparseMatrix D(d.size(), d.size());
  D.reserve(Eigen::VectorXi::Ones(d.size()));
  for (Eigen::Index i = 0; i < d.size(); ++i) D.insert(i, i) = d[i];
  D.makeCompressed();
  return D;
}

}  // namespace

// K phi = lambda M phi by shift-invert Lanczos: (K - sigma M)^-1 M phi = phi / (lambda - sigma).
ModalResult solve_modal(const Assembler& asmb, const ModalOptions& opt) {
  const Model& model = asmb.model();
  require_linear_materials(model.materials, model.material_names, model.mesh.material,
                           "modal analysis");
  const SparseMatrix K = asmb.free_block(asmb.stiffness());
  // The inertia mass: the structure's own with the added mass (fem/added_mass.hpp).
  const SparseMatrix M = opt.lumped_mass ? diagonal_matrix(asmb.to_free(asmb.total_lumped_mass()))
                                         : asmb.free_block(asmb.total_consistent_mass());
  const int n = static_cast<int>(K.rows());
  const int k = std::min(opt.modes, n - 1);
  if (k < 1) throw core::InputError("modal analysis: too few free DOFs for the modes asked");
  double sigma = opt.shift;
  if (sigma == 0.0) {
    const Eigen::VectorXd kd = K.diagonal(), md = M.diagonal();
    double ratio = 1e300;
    for (int i = 0; i < n; ++i) {
      if (md[i] > 0) ratio = std::min(ratio, kd[i] / md[i]);
    }
    sigma = -1e-6 * ratio;
  }
  ShiftInvertOp op(K, M, asmb.dofs());
  MassOp bop(M);
  Spectra::SymGEigsShiftSolver<ShiftInvertOp, MassOp, Spectra::GEigsMode::ShiftInvert> eig(
      op, bop, k, std::min(n, std::max(2 * k + 1, k + 20)), sigma);
  eig.init();
  eig.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (eig.info() != Spectra::CompInfo::Successful) {
    throw core::NumericalError("modal analysis: the eigensolver did not converge (" +
                               std::to_string(eig.num_iterations()) + " iterations)");
  }
  const Eigen::VectorXd lambda = eig.eigenvalues();
  const Eigen::MatrixXd phi = eig.eigenvectors();
  ModalResult out;
  out.modes.resize(asmb.dofs().total, k);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(asmb.dofs().total);
  for (int i = 0; i < k; ++i) {
    out.frequency.push_back(std::sqrt(std::max(0.0, lambda[i])) / (2.0 * M_PI));
    out.modes.col(i) = asmb.to_full(phi.col(i), zero);
  }
  return out;
}

ModalParticipation modal_participation(const Assembler& asmb, const ModalResult& modes,
                                       bool lumped_mass) {
  const Eigen::VectorXd m_lumped = lumped_mass ? asmb.total_lumped_mass() : Eigen::VectorXd();
  const SparseMatrix M = lumped_mass ? SparseMatrix() : asmb.total_consistent_mass();
  const auto mass_times = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return lumped_mass ? Eigen::VectorXd(m_lumped.cwiseProduct(x)) : Eigen::VectorXd(M * x);
  };
  ModalParticipation p;
  p.gamma.assign(modes.frequency.size(), Vec3::Zero());
  p.effective_mass.assign(modes.frequency.size(), Vec3::Zero());
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd iota = influence_vector(asmb, Vec3::Unit(d));
    const Eigen::VectorXd m_iota = mass_times(iota);
    p.total_mass[d] = iota.dot(m_iota);
    for (std::size_t n = 0; n < modes.frequency.size(); ++n) {
      const double L = modes.modes.col(static_cast<Eigen::Index>(n)).dot(m_iota);
      p.gamma[n][d] = L;
      p.effective_mass[n][d] = L * L;
    }
  }
  return p;
}

}  // namespace seiche::fem
