#pragma once
// Builds the initial fluid state of a case from its FluidSpec (fluid_spec.hpp, read once from the
// case file): fluid particles in the blocks, boundary particles behind the walls (geometry/), the
// initial density (hydrostatic or rho0), the walls' motions, and the probes. What generation
// refuses (a block with no particle, overlapping blocks, fluid outside the domain, a wall's
// geometry) is an InputError at the file:line:column of the item's `shape` key.
//
// Hydrostatic start: a fluid particle at depth d below the top of its block gets P = rho0 |g| d
// and rho from the inverse Tait EOS; a boundary particle gets the pressure of the deepest water
// above it (the highest block top over its (x, y), blocks widened by the kernel support), zero
// elsewhere. Known limitation: assumes gravity along -z for the hydrostatic profile.
#include <vector>

#include "sph/fluid_solver.hpp"
#include "sph/fluid_spec.hpp"
#include "sph/params.hpp"
#include "sph/particles.hpp"
#include "sph/probes.hpp"

namespace seiche::sph {

struct FluidSetup {
  FluidParams params;
  ParticleSet particles;
  std::vector<Wall> walls;
  ProbeSpec probes;
};

FluidSetup build_fluid(const FluidSpec& spec);

// The boundary layers of a wall: `given` (> 0), else as many as keep layer k, (k + 1)·dp from
// the first fluid layer, within the kernel support (at least 1).
int resolve_layers(int given, const FluidParams& p);

}  // namespace seiche::sph
