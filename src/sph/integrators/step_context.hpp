#pragma once
// What a time-integration scheme sees of the fluid solver: the state, the latest right-hand
// sides, a saved copy of the state at the start of the step, and callbacks to re-evaluate the
// forces, to place the boundary particles at a time, and to pick the time step from the limits.
// One scheme per file (symplectic.cpp, predictor_corrector.cpp, verlet.cpp). The step a scheme
// integrates is the one choose_dt gives (the CFL step, or shorter where it lands on a target).
#include <functional>
#include <vector>

#include "sph/force_pass.hpp"
#include "sph/particles.hpp"

namespace seiche::sph {

struct Derivatives {
  std::vector<double> ax, ay, az, drho;
  void resize(std::size_t n);
};

// State at the start of a step (symplectic, predictor-corrector) or of the previous step
// (Verlet: v^{n-1}, rho^{n-1}).
struct SavedState {
  std::vector<double> x, y, z, vx, vy, vz, rho;
  // Copies velocity and density, and positions when `positions` (only predictor-corrector
  // needs r^n: the others would spend 24 bytes per particle on it).
  void save(const ParticleSet& ps, bool positions);
  // Drops the copy (Verlet: the next step has no v^{n-1} of a step ago and starts afresh).
  void clear();
};

// The step to integrate: the CFL step, or (`shortened`) a shorter one that lands on a target.
struct StepSize {
  double dt = 0.0;
  bool shortened = false;
};

struct StepContext {
  ParticleSet& ps;
  Derivatives& rates;  // the latest right-hand sides (accelerations, density rates)
  SavedState& saved;
  double t = 0.0;
  double rho0 = 1000.0;  // dynamic boundary particles never drop below rho0 (as DualSPHysics)
  long step = 0;         // index of the step being taken
  int verlet_steps = 40;
  std::function<PassLimits(double t)> evaluate;   // forces at the current state, time t
  std::function<void(double t)> move_boundaries;  // prescribed/coupled boundary positions at t
  std::function<StepSize(const PassLimits&)> choose_dt;
};

// Each advances the state from t to t + dt and returns dt.
double symplectic_step(StepContext& c);           // Leimkuhler/Verlet position form, DualSPHysics
double predictor_corrector_step(StepContext& c);  // Monaghan 1989
double verlet_step(StepContext& c);               // Verlet with Euler steps, DualSPHysics

}  // namespace seiche::sph
