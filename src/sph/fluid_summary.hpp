#pragma once
// The fluid's lines in the log: a one-paragraph summary of a set-up (the run header and
// `seiche check`), and the end-of-run summary of a fluid run (time steps, throughput, timing by
// phase).
#include <string>

#include "sph/fluid_solver.hpp"

namespace seiche::sph {

std::string describe(const FluidSolver& solver);

// What a run (this session of it: a restart counts from the restart) did.
struct FluidRunFigures {
  double dt_min = 0.0, dt_max = 0.0;  // the CFL steps of the whole run [s]
  double particle_steps = 0.0;
  double interactions = 0.0;
  double wall = 0.0;  // [s]
};

// "time step used: ...", "throughput: ..." and the timing table, to the log.
void log_summary(const FluidSolver& solver, const FluidRunFigures& figures);

}  // namespace seiche::sph
