#include "sph/boundary/wall_pressure.hpp"

#include <algorithm>
#include <stdexcept>

namespace seiche::sph {

WallSample wall_sample(const FluidSolver& solver, const Vec3& q, const Vec3& n, double d) {
  const ParticleSet& ps = solver.particles();
  const FluidView fluid{solver.grids(), ps.x.data(), ps.y.data(),        ps.z.data(),
                        ps.rho.data(),  ps.mass,     solver.params().dim};
  const Vec3 g = q + d * n;
  const GhostSample s = sample_ghost(solver.kernel(), fluid, g);
  const double rho0 = solver.params().rho0;
  WallSample out;
  out.density = std::max(rho0, extrapolate(s, g, q, rho0));  // English et al. 2022, eq. 12
  out.pressure = std::max(0.0, solver.eos().pressure(out.density));
  out.order = s.order;
  out.kernel_sum = s.kernel_sum;
  return out;
}

WallSample boundary_wall_sample(const FluidSolver& solver, std::size_t i) {
  const ParticleSet& ps = solver.particles();
  if (!ps.has_wall_geometry() || i >= ps.nx.size()) {
    throw std::logic_error("boundary_wall_sample: no wall geometry for this boundary particle");
  }
  const Vec3 n(ps.nx[i], ps.ny[i], ps.nz[i]);
  const double d = ps.wall_distance[i];
  return wall_sample(solver, Vec3(ps.x[i], ps.y[i], ps.z[i]) + d * n, n, d);
}

}  // namespace seiche::sph
