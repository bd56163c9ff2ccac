#pragma once
// The structure's part of a checkpoint file (io/checkpoint_file.hpp), under its group `group`
// ("structure/"), with the dataset names of the earlier whole-run checkpoints (formats 1-3), so
// that values can be compared with old files:
//   u v a f time step              the Newmark state and the steps taken (a static path: u, zero
//                                  v and a, its frame time and increment count)
//   nonlinear/  f_int internal_work external_work steps tangent_solver history rotations
//                                  a nonlinear transient's solver state and the committed
//                                  material history and nodal rotations
//   static/     time load_factor step nominal size previous tangent_solver reactions history
//               rotations          a nonlinear static path's state
//   outputs/    frame_times csv_rows csv_names
//                                  what the structure has written of its series
//                                  (run::OutputRecord)
// The tangent solver is stored as a number: 0 CHOLMOD, 1 UMFPACK. Every value reads back bit
// for bit (signed zeros and denormals included).
#include <Eigen/Core>
#include <string>

#include "fem/dof_map.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/structure_response.hpp"
#include "fem/transient.hpp"
#include "io/checkpoint_file.hpp"
#include "run/output_record.hpp"

namespace seiche::fem {

// The Newmark state and the number of steps taken.
struct DynamicCheckpoint {
  DynamicState state;
  long step = 0;
  // Within a step divided into sub-steps (NewmarkAnalysis): the level of the next sub-step and
  // the part of the step taken, in units of dt / 2^max_substep_level.
  int substep_level = 0;
  long substep_phase = 0;
};

// What a nonlinear transient adds: the solver's own state and the response's committed
// material history and nodal rotations.
struct NonlinearTransientCheckpoint {
  NonlinearNewmarkState solver;
  StructureResponse::Snapshot response;
};

// What a nonlinear static analysis holds: the path state (its u is also the dynamic part's u),
// the committed material history and nodal rotations, and the reactions of the last converged
// increment (the run's final structure_reactions.csv).
struct StaticPathCheckpoint {
  StaticState state;
  StructureResponse::Snapshot response;
  Eigen::VectorXd reactions;
};

void write_dynamic(io::CheckpointWriter& w, const std::string& group, const DynamicCheckpoint& c);
// Throws InputError naming the file when the group holds no structure state.
DynamicCheckpoint read_dynamic(const io::CheckpointReader& r, const std::string& group);

void write_nonlinear_transient(io::CheckpointWriter& w, const std::string& group,
                               const NonlinearTransientCheckpoint& c);
// Throws InputError (today's message) when the group has no nonlinear part.
NonlinearTransientCheckpoint read_nonlinear_transient(const io::CheckpointReader& r,
                                                      const std::string& group);

// The path's u is the dynamic part's (write_dynamic): not written again.
void write_static_path(io::CheckpointWriter& w, const std::string& group,
                       const StaticPathCheckpoint& c);
// `u`: the dynamic part's displacement (read_dynamic). Throws InputError (today's message) when
// the group has no static path.
StaticPathCheckpoint read_static_path(const io::CheckpointReader& r, const std::string& group,
                                      const Eigen::VectorXd& u);

void write_output_record(io::CheckpointWriter& w, const std::string& group,
                         const run::OutputRecord& record);
// Throws InputError when the group has no record of its outputs (a checkpoint of the flat layout
// of formats 1-3, which kept one record for the whole run; the envelope refuses those first).
run::OutputRecord read_output_record(const io::CheckpointReader& r, const std::string& group);

// Throws InputError when a Newmark state (u, v, a) does not have the case's DOF count.
void check_fits(const DofMap& dofs, const DynamicState& state);

}  // namespace seiche::fem
