#pragma once
// Modal analysis: the lowest k eigenpairs of K phi = omega^2 M phi on the free DOFs, by Spectra's
// symmetric generalised shift-and-invert Lanczos (SymGEigsShiftSolver, GEigsMode::ShiftInvert)
// with the shifted matrix K - sigma M factorised by CHOLMOD (Bathe, FE Procedures §11.6 for the
// shift-invert spectral transformation).
// M is the inertia mass: the structure's own with its Westergaard added mass (fem/added_mass.hpp),
// in the participation factors too.
// Limitations: sigma must lie below the lowest eigenvalue (a small negative shift is used), so
// K - sigma M is positive definite; rigid-body modes (unsupported structures) are allowed.
#include <Eigen/Core>
#include <vector>

#include "core/types.hpp"
#include "fem/assembly.hpp"

namespace seiche::fem {

struct ModalResult {
  std::vector<double> frequency;  // [Hz], ascending
  Eigen::MatrixXd modes;          // all DOFs x k, M-orthonormal on the free DOFs
};

struct ModalOptions {
  int modes = 6;
  bool lumped_mass = false;
  double shift = 0.0;  // sigma [rad^2/s^2]; 0: -1e-3 * (the smallest K_ii / M_ii) scale
};

ModalResult solve_modal(const Assembler& assembler, const ModalOptions& options);

// Modal participation in the global directions (Chopra 2012, Dynamics of Structures, ch. 13):
// with the modes M-orthonormal, L_n = phi_n^T M iota_d is the participation factor Gamma_n and
// L_n^2 the effective modal mass M*_n (iota_d: 1 on every node's translation along d). The sum
// of M*_n over all modes is the mass that moves with the free DOFs; `total_mass` is
// iota^T M iota over all DOFs (supports included), the reference of the mass ratios.
struct ModalParticipation {
  std::vector<Vec3> gamma;           // Gamma_n along x, y, z [sqrt(kg)]
  std::vector<Vec3> effective_mass;  // M*_n along x, y, z [kg]
  Vec3 total_mass = Vec3::Zero();    // [kg]
};
// `lumped_mass`: the mass matrix the modes were computed with.
ModalParticipation modal_participation(const Assembler& assembler, const ModalResult& modes,
                                       bool lumped_mass);

}  // namespace seiche::fem
