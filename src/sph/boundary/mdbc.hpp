#pragma once
// The modified dynamic boundary condition, mDBC (English, Domínguez, Vacondio, Crespo, Stansby,
// Lind, Chiapponi & Gómez-Gesteira 2022, "Modified dynamic boundary conditions (mDBC) for
// general-purpose smoothed particle hydrodynamics (SPH): application to tank sloshing, dam break
// and fish pass problems", Comp. Part. Mech. 9:1-15).
//
// Each boundary particle a has a ghost point g = r_a + 2 d_a n_a mirrored into the fluid through
// its wall surface point r_a + d_a n_a (n_a, d_a: ParticleSet::nx..wall_distance). The density at
// g and its gradient come from the fluid particles b around g, by the first-order corrected
// (Liu & Liu 2006) interpolation — English et al. eq. 8-10 — solving
//     A [rho_g, grad rho_g]^T = [sum_b m_b W_gb, sum_b m_b G_gb]^T,
//     A = sum_b V_b [[W_gb, W_gb (r_b - g)^T], [G_gb, G_gb (r_b - g)^T]],
// with G_gb = grad_g W(g - r_b) = (g - r_b) f(|g - r_b|) and V_b = m_b / rho_b: a (dim + 1)^2
// system, 3x3 in 2D, 4x4 in 3D. The interpolation is exact for a density field linear in space.
// Where |det A| < 1e-3 (too few or one-sided neighbours; the paper's and DualSPHysics' limit; A is
// dimensionless, det A = 1 in a full support of a lattice) it falls back to Shepard's zeroth order,
// rho_g = sum_b m_b W_gb / sum_b V_b W_gb, grad rho_g = 0 (English et al. eq. 11). The particle
// then gets the value extrapolated back along the normal (eq. 12):
//     rho_a = rho_g + (r_a - g) . grad rho_g.
// No fluid within the support of g (a dry wall): rho_a = rho0.
//
// Choice (docs/theory.md, "Boundary conditions"): rho_a is never below rho0 — the boundary carries
// no negative gauge pressure, as under DBC. A wall with suction would pull the fluid particles
// next to it onto the wall (the tensile instability at a free surface that meets a wall), and the
// ghost interpolation of a thin, splashing layer is first order only in name; cavitation is the
// fluid's own floor ([fluid] vapour_pressure).
//
// Limitations: the boundary velocity stays the wall's (free slip is not modelled: the viscosity
// sees the wall at rest, as English et al.'s "SLIP_Vel0"); the ghost interpolation uses fluid
// particles only.
#include <cstddef>
#include <cstdint>

#include "core/types.hpp"
#include "sph/force_pass.hpp"
#include "sph/kernel.hpp"

namespace seiche::sph {

// |det A| below which the ghost interpolation falls back to zeroth order (English et al. 2022).
inline constexpr double kMdbcDeterminantLimit = 1e-3;

enum class GhostOrder : std::uint8_t { none, zeroth, first };

// The fluid density at a ghost point and its gradient, and the kernel sum sum_b V_b W_gb.
struct GhostSample {
  double rho = 0.0;
  Vec3 grad = Vec3::Zero();
  double kernel_sum = 0.0;
  GhostOrder order = GhostOrder::none;
  double shepard_rho = 0.0;  // the zeroth-order value, whichever order was used (0: no fluid)
  double determinant = 0.0;  // det A
};

// The fluid particles [grids.nb, ...) of the cell-sorted state, as the ghost interpolation reads
// them.
struct FluidView {
  const Grids& grids;
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* rho = nullptr;
  double mass = 0.0;
  int dim = 3;
};

// The boundary particles [0, nb) with their wall geometry.
struct BoundaryView {
  std::size_t nb = 0;
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* nx = nullptr;
  const double* ny = nullptr;
  const double* nz = nullptr;
  const double* distance = nullptr;
};

// First-order corrected interpolation of the fluid density at point g (English et al. 2022,
// eq. 8-11; see above).
GhostSample sample_ghost(const Kernel& kernel, const FluidView& fluid, const Vec3& g);

// The density the sample gives at point q (eq. 12), rho0 where there was no fluid.
double extrapolate(const GhostSample& s, const Vec3& g, const Vec3& q, double rho0);

// The mDBC densities of all boundary particles, max(rho0, rho_a), into rho[0, nb); in parallel,
// each particle from its own neighbours (independent of the thread count, bitwise).
void mdbc_densities(const Kernel& kernel, const FluidView& fluid, const BoundaryView& boundary,
                    double rho0, double* rho);

}  // namespace seiche::sph
