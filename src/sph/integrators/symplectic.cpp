// Symplectic position-Verlet scheme as in DualSPHysics (Leimkuhler et al. 1996; Crespo et al.
// 2015, eq. 14-16), two force evaluations per step:
//   half step:  rho^{n+1/2} = rho^n + dt/2 D^n,  v^{n+1/2} = v^n + dt/2 a^n,  r^{n+1/2} = r^n +
//   dt/2 v^n full step:  v^{n+1} = v^n + dt a^{n+1/2},  r^{n+1} = r^{n+1/2} + dt/2 v^{n+1}
//               rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(D^{n+1/2} / rho^{n+1/2}) dt
#include <algorithm>

#include "sph/integrators/step_context.hpp"

namespace seiche::sph {

namespace {

void half_step(StepContext& c, double half) {
  ParticleSet& ps = c.ps;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    ps.rho[i] = ps.rho[i] + half * c.rates.drho[i];
    if (ps.kind[i] != Kind::fluid) {
      ps.rho[i] = std::max(ps.rho[i], c.rho0);
      continue;
    }
    ps.x[i] += half * ps.vx[i];
    ps.y[i] += half * ps.vy[i];
    ps.z[i] += half * ps.vz[i];
    ps.vx[i] += half * c.rates.ax[i];
    ps.vy[i] += half * c.rates.ay[i];
    ps.vz[i] += half * c.rates.az[i];
  }
}

void full_step(StepContext& c, double dt) {
  ParticleSet& ps = c.ps;
  const SavedState& s = c.saved;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double eps = -c.rates.drho[i] / ps.rho[i] * dt;
    ps.rho[i] = s.rho[i] * (2.0 - eps) / (2.0 + eps);
    if (ps.kind[i] != Kind::fluid) {
      ps.rho[i] = std::max(ps.rho[i], c.rho0);
      continue;
    }
    ps.vx[i] = s.vx[i] + dt * c.rates.ax[i];
    ps.vy[i] = s.vy[i] + dt * c.rates.ay[i];
    ps.vz[i] = s.vz[i] + dt * c.rates.az[i];
    ps.x[i] += 0.5 * dt * ps.vx[i];
    ps.y[i] += 0.5 * dt * ps.vy[i];
    ps.z[i] += 0.5 * dt * ps.vz[i];
  }
}

}  // namespace

double symplectic_step(StepContext& c) {
  const double dt = c.choose_dt(c.evaluate(c.t)).dt;
  c.saved.save(c.ps, false);
  half_step(c, 0.5 * dt);
  c.move_boundaries(c.t + 0.5 * dt);
  c.evaluate(c.t + 0.5 * dt);
  full_step(c, dt);
  c.move_boundaries(c.t + dt);
  return dt;
}

}  // namespace seiche::sph
