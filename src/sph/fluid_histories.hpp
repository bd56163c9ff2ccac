#pragma once
// The CSV histories of a fluid run (docs/conventions.md, "CSV time series"), one row each per
// record:
//   energies.csv         t, kinetic, potential and total energy, fluid mass, max speed, density
//                        range, fluid and lost particle counts, the last step dt (diagnostics.hpp)
//   probes_pressure.csv  t, the pressure at each [probes] pressure point (probes.hpp)
//   probes_surface.csv   t, the free-surface height at each [probes] surface point
// (the probe files only when the case has such probes).
#include <filesystem>
#include <memory>

#include "io/csv_writer.hpp"
#include "run/output_record.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/probes.hpp"

namespace seiche::sph {

class FluidHistories {
 public:
  // New files in `dir` (`resume` null), or continued after the rows `resume` counted. Throws
  // InputError when `resume` has no record of one of them, before any file is touched.
  FluidHistories(const std::filesystem::path& dir, ProbeSpec probes,
                 const run::OutputRecord* resume);
  // One row of each at the solver's current time; `dt` is the step that led there.
  void row(const FluidSolver& solver, double dt);
  // Records the rows written so far.
  void count(run::OutputRecord& record) const;

 private:
  ProbeSpec probes_;
  std::unique_ptr<io::CsvWriter> energies_, pressure_, surface_;
};

}  // namespace seiche::sph
