#pragma once
// The fluid's part of a checkpoint (io/checkpoint_file.hpp), under a group `g` ("fluid/"):
//   g particles/{x y z vx vy vz rho mass kind wall id}   the particle state (SolverSnapshot)
//   g history/{x y z vx vy vz rho}                        the integrator's saved state
//   g sps_stress (6 per particle), g time, g step, g lost, g dt_cfl (the last CFL step)
//   g outputs/{next_frame next_row last_frame last_row dt dt_min dt_max}
//                                                         where the outputs stand (FluidCounters)
// with, beside the counters, the frames and CSV rows written (run::OutputRecord, g outputs/) and
// the probes' sampling state (g outputs/probes/{pressure,surface}/, run::SampledHistory).
#include <string>

#include "io/checkpoint_file.hpp"
#include "sph/fluid_solver.hpp"

namespace seiche::sph {

// Where a fluid run's outputs and step statistics stand, so that a restart continues them.
struct FluidCounters {
  double next_frame = 0.0;  // the time at or after which the next frame is due
  double next_row = 0.0;    // the same for the next CSV rows
  double last_frame = -1.0;
  double last_row = -1.0;
  double dt = 0.0, dt_min = 1e300, dt_max = 0.0;  // the last step; the CFL steps so far
};

void write_snapshot(io::CheckpointWriter& w, const std::string& group, const SolverSnapshot& s);
// Throws InputError when a dataset is missing or damaged (the fit to a case is
// FluidSolver::restore's check).
SolverSnapshot read_snapshot(const io::CheckpointReader& r, const std::string& group);

// Datasets `group`next_frame ... `group`dt_max.
void write_counters(io::CheckpointWriter& w, const std::string& group, const FluidCounters& c);
FluidCounters read_counters(const io::CheckpointReader& r, const std::string& group);

}  // namespace seiche::sph
