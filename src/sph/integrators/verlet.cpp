// Verlet scheme as in DualSPHysics (Verlet 1967; Crespo et al. 2015, eq. 12-13), one force
// evaluation per step:
//   v^{n+1} = v^{n-1} + 2 dt a^n,  r^{n+1} = r^n + dt v^n + dt^2/2 a^n,  rho^{n+1} = rho^{n-1} + 2
//   dt D^n
// and every `verlet_steps` steps an Euler step (v^{n+1} = v^n + dt a^n, rho^{n+1} = rho^n + dt D^n)
// to stop the odd and even steps from decoupling. `saved` holds v^{n-1}, rho^{n-1}.
// A step shortened to land on a target is an Euler step too, and so is the step after it: it
// clears `saved`, whose v^{n-1} would otherwise be a short step old, not one of dt.
// Known limitation: assumes a slowly varying dt (as DualSPHysics does).
#include <algorithm>

#include "sph/integrators/step_context.hpp"

namespace seiche::sph {

double verlet_step(StepContext& c) {
  const StepSize size = c.choose_dt(c.evaluate(c.t));
  const double dt = size.dt;
  ParticleSet& ps = c.ps;
  SavedState& s = c.saved;
  const bool afresh = s.vx.size() != ps.size();  // first step, or the step after a shortened one
  const bool euler = afresh || size.shortened || c.step == 0 || (c.step + 1) % c.verlet_steps == 0;
  if (afresh) s.save(ps, false);  // v^{n-1} = v^n
  const double w = euler ? 1.0 : 2.0;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double rho_prev = euler ? ps.rho[i] : s.rho[i];
    s.rho[i] = ps.rho[i];
    ps.rho[i] = rho_prev + w * dt * c.rates.drho[i];
    if (ps.kind[i] != Kind::fluid) {
      ps.rho[i] = std::max(ps.rho[i], c.rho0);
      continue;
    }
    const double vx = ps.vx[i], vy = ps.vy[i], vz = ps.vz[i];
    ps.x[i] += dt * vx + 0.5 * dt * dt * c.rates.ax[i];
    ps.y[i] += dt * vy + 0.5 * dt * dt * c.rates.ay[i];
    ps.z[i] += dt * vz + 0.5 * dt * dt * c.rates.az[i];
    ps.vx[i] = (euler ? vx : s.vx[i]) + w * dt * c.rates.ax[i];
    ps.vy[i] = (euler ? vy : s.vy[i]) + w * dt * c.rates.ay[i];
    ps.vz[i] = (euler ? vz : s.vz[i]) + w * dt * c.rates.az[i];
    s.vx[i] = vx;
    s.vy[i] = vy;
    s.vz[i] = vz;
  }
  if (size.shortened) s.clear();
  c.move_boundaries(c.t + dt);
  return dt;
}

}  // namespace seiche::sph
