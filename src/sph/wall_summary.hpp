#pragma once
// What `seiche check` and the run header say about each wall: its shape and side, particle
// count, the layer count and the half-spacing offset (layer k at (k + 1/2) dp behind the physical
// surface; the first fluid layer dp/2 in front of it), staggering, motion and boundary condition.
// Call: for (const auto& line : sph::describe_walls(solver)) summary += "\n  " + line;
#include <string>
#include <vector>

#include "sph/fluid_solver.hpp"

namespace seiche::sph {

// e.g. `wall "tank": box tank (fluid inside, open top), 1234 particles in 3 layers at
// (k + 1/2) dp = 0.71, 2.1, 3.6 mm behind its surface (fluid from dp/2 = 0.71 mm in front),
// not staggered, motion fixed, condition dbc`.
std::string describe_wall(const Wall& wall, const FluidParams& params);

// One line per wall of the solver, in order.
std::vector<std::string> describe_walls(const FluidSolver& solver);

}  // namespace seiche::sph
