// Predictor-corrector scheme of Monaghan 1989 (J. Comput. Phys. 82; SPHysics user guide,
// Gomez-Gesteira et al. 2012, eq. 28-31), two force evaluations per step:
//   predictor:  phi^{n+1/2} = phi^n + dt/2 F(phi^n)          for v, rho (and r with v^n)
//   corrector:  phi^{n+1/2} = phi^n + dt/2 F(phi^{n+1/2})    (r with the corrected v^{n+1/2})
//   final:      phi^{n+1} = 2 phi^{n+1/2} - phi^n
#include <algorithm>

#include "sph/integrators/step_context.hpp"

namespace seiche::sph {

namespace {

// phi = phi^n + dt/2 rate; positions advance with `use_new_velocity` ? v^{n+1/2} : v^n.
void half_from_saved(StepContext& c, double half, bool use_new_velocity) {
  ParticleSet& ps = c.ps;
  const SavedState& s = c.saved;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    ps.rho[i] = s.rho[i] + half * c.rates.drho[i];
    if (ps.kind[i] != Kind::fluid) {
      ps.rho[i] = std::max(ps.rho[i], c.rho0);
      continue;
    }
    ps.vx[i] = s.vx[i] + half * c.rates.ax[i];
    ps.vy[i] = s.vy[i] + half * c.rates.ay[i];
    ps.vz[i] = s.vz[i] + half * c.rates.az[i];
    const double ux = use_new_velocity ? ps.vx[i] : s.vx[i];
    const double uy = use_new_velocity ? ps.vy[i] : s.vy[i];
    const double uz = use_new_velocity ? ps.vz[i] : s.vz[i];
    ps.x[i] = s.x[i] + half * ux;
    ps.y[i] = s.y[i] + half * uy;
    ps.z[i] = s.z[i] + half * uz;
  }
}

void extrapolate(StepContext& c) {
  ParticleSet& ps = c.ps;
  const SavedState& s = c.saved;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    ps.rho[i] = 2.0 * ps.rho[i] - s.rho[i];
    if (ps.kind[i] != Kind::fluid) {
      ps.rho[i] = std::max(ps.rho[i], c.rho0);
      continue;
    }
    ps.vx[i] = 2.0 * ps.vx[i] - s.vx[i];
    ps.vy[i] = 2.0 * ps.vy[i] - s.vy[i];
    ps.vz[i] = 2.0 * ps.vz[i] - s.vz[i];
    ps.x[i] = 2.0 * ps.x[i] - s.x[i];
    ps.y[i] = 2.0 * ps.y[i] - s.y[i];
    ps.z[i] = 2.0 * ps.z[i] - s.z[i];
  }
}

}  // namespace

double predictor_corrector_step(StepContext& c) {
  const double dt = c.choose_dt(c.evaluate(c.t)).dt;
  c.saved.save(c.ps, true);
  half_from_saved(c, 0.5 * dt, false);
  c.move_boundaries(c.t + 0.5 * dt);
  c.evaluate(c.t + 0.5 * dt);
  half_from_saved(c, 0.5 * dt, true);
  extrapolate(c);
  c.move_boundaries(c.t + dt);
  return dt;
}

}  // namespace seiche::sph
