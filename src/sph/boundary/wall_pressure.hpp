#pragma once
// The pressure on a wall at a point of its surface, as a structure would feel it there: mDBC's
// ghost interpolation (boundary/mdbc.hpp; English et al. 2022, eq. 8-12) evaluated for that point.
// For a surface point q with unit normal n (towards the fluid) the fluid density and its gradient
// are interpolated at the ghost point g = q + d n (first-order corrected, Shepard where the moment
// matrix is ill-conditioned) and extrapolated back to q; then p = max(0, P(rho)) (the Tait EOS;
// no suction on a wall, as on mDBC's boundary particles). With d = d_a, q = r_a + d_a n_a of a
// boundary particle a this is the pressure of that particle extrapolated to its wall surface.
// It reads the fluid only, so it serves DBC runs too (a wall-normal extrapolation from the fluid).
//
// Needs the solver's current cell grid (valid after each step), like the probes.
// Limitations: the wall's own pressure-gradient correction (gravity or wall acceleration along n,
// the "pressure cloning" of later mDBC versions) is not added: over d = dp/2 it is rho |g| dp/2.
#include "core/types.hpp"
#include "sph/boundary/mdbc.hpp"
#include "sph/fluid_solver.hpp"

namespace seiche::sph {

struct WallSample {
  double pressure = 0.0;  // gauge [Pa]
  double density = 0.0;   // [kg/m^3], at q
  GhostOrder order = GhostOrder::none;
  double kernel_sum = 0.0;  // at the ghost point
};

// The pressure at surface point q (normal n, unit, towards the fluid) from the ghost at q + d n.
WallSample wall_sample(const FluidSolver& solver, const Vec3& q, const Vec3& n, double d);

// The same for boundary particle i (0 <= i < boundary_count(), wall geometry present: mDBC): at
// its surface point r_i + d_i n_i from its own ghost point.
WallSample boundary_wall_sample(const FluidSolver& solver, std::size_t i);

}  // namespace seiche::sph
