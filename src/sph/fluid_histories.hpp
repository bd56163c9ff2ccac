#pragma once
// The CSV histories of a fluid run (docs/conventions.md, "CSV time series"), one row each per
// record:
//   energies.csv         t, kinetic, potential and total energy, fluid mass, max speed, density
//                        range, fluid and lost particle counts, the last step dt (diagnostics.hpp),
//                        of the state at the first step at or after each multiple of csv_interval
//   probes_pressure.csv  t, the pressure at each [probes] pressure point (probes.hpp)
//   probes_surface.csv   t, the free-surface height at each [probes] surface point
//   probes_wall.csv      t, the pressure on the wall at each [probes] wall point
// (the probe files only when the case has such probes). The probe files are sampled at every step
// and written at exactly t = k csv_interval, interpolated between the steps around each row, with
// a trailing moving average column per probe when [probes] average_window is set
// (run/sampled_history.hpp).
#include <filesystem>
#include <memory>

#include "io/checkpoint_file.hpp"
#include "io/csv_writer.hpp"
#include "run/output_record.hpp"
#include "run/sampled_history.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/probes.hpp"

namespace seiche::sph {

class FluidHistories {
 public:
  // New files in `dir` (`resume` null), or continued after the rows `resume` counted. Throws
  // InputError when `resume` has no record of one of them, before any file is touched.
  FluidHistories(const std::filesystem::path& dir, ProbeSpec probes, double csv_interval,
                 const run::OutputRecord* resume);
  // The probes at the solver's current time (every step): their rows due since the last sample.
  void sample_probes(const FluidSolver& solver);
  // One row of energies.csv at the solver's current time; `dt` is the step that led there.
  void energy_row(const FluidSolver& solver, double dt);
  // Records the rows written so far.
  void count(run::OutputRecord& record) const;
  // The probes' sampling state (last sample, averaging window) in `group`pressure/, surface/,
  // wall/.
  void write_state(io::CheckpointWriter& w, const std::string& group) const;
  void read_state(const io::CheckpointReader& r, const std::string& group);

 private:
  ProbeSpec probes_;
  std::unique_ptr<io::CsvWriter> energies_;
  std::unique_ptr<run::SampledHistory> pressure_, surface_, wall_;
};

}  // namespace seiche::sph
