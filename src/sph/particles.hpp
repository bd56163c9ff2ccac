#pragma once
// The particle state, structure of arrays (docs/architecture.md): plain data that is written and
// read back (checkpoints), apart from the algorithms that advance it. Fluid and boundary
// particles live in one set, boundary particles first, told apart by `kind`; boundary particles
// carry the index of their wall (`wall`) so that a prescribed or coupled motion can move them.
#include <cstdint>
#include <span>
#include <vector>

namespace seiche::sph {

enum class Kind : std::uint8_t { fluid = 0, boundary = 1 };

struct ParticleSet {
  // Position [m], velocity [m/s], density [kg/m^3]. Pressure is not stored: it follows from the
  // density through the EOS (one source of truth), see FluidSolver::eos().
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;
  std::vector<double> rho;
  // Mass [kg] of every particle, rho0 dp^dim (one value: the memory target is 200 bytes per
  // particle, and a per-particle array would cost 8 of them for the same number everywhere).
  double mass = 0.0;
  std::vector<Kind> kind;
  std::vector<std::int32_t> wall;  // wall index for boundary particles, -1 for fluid
  std::vector<std::int64_t> id;    // stable identity across reordering
  // Wall geometry of the boundary particles only, entries [0, boundary_count()) in their order
  // (fluid particles have none, so that they cost nothing): the unit normal of the wall surface
  // towards the fluid, and the distance from the particle to the surface point r + d n it was
  // made for [m]. mDBC's ghost point is r + 2 d n (English et al. 2022). Set at generation from
  // the wall's shape (setup.cpp); a moving wall's motion updates them (WallMotion::orient: a rigid
  // translation keeps them, the coupler gives the structure's surface normals). Empty in a set
  // read from a checkpoint file: FluidSolver::restore rebuilds them from the case.
  std::vector<double> nx, ny, nz, wall_distance;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Whether the boundary particles carry their wall geometry (nx, ny, nz, wall_distance).
  bool has_wall_geometry() const;
  // Appends one particle at rest.
  void push(double px, double py, double pz, double density, Kind k, std::int32_t w,
            std::int64_t identity);
  // Reorders the block [offset, offset + order.size()) of every array:
  // new[offset + k] = old[offset + order[k]]; `scratch` is reused working memory.
  void permute(std::span<const std::uint32_t> order, std::size_t offset,
               std::vector<double>& scratch, std::vector<std::int64_t>& scratch_ints);
  // Number of boundary particles: they come first, fluid particles after (an invariant that
  // setup establishes and compact() keeps).
  std::size_t boundary_count() const;
  // Keeps the particles whose keep[i] is true, in order.
  void compact(const std::vector<std::uint8_t>& keep);
};

}  // namespace seiche::sph
