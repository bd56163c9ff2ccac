#include "casefile/case_schema.hpp"

#include "coupling/schema.hpp"
#include "fem/schema.hpp"
#include "seismic/schema.hpp"
#include "sph/schema.hpp"

namespace seiche::casefile {

namespace {

using namespace seiche::config;

Section top_level() {
  return {.path = "",
          .doc = "Top level of the case file.",
          .keys = {int_key("version", "1", "case-file format version (this seiche reads 1)")}};
}

Section run_section() {
  return {.path = "run",
          .doc = "What to run and for how long.",
          .keys = {
              string_key("name", "", "name of the case (default: the case file's stem)"),
              on_restart(above(real_key("t_end", "1.0", "s",
                                        "simulated time to reach (fluid; structural transients: "
                                        "in ceil(t_end / dt) steps of structure.analysis.dt)"),
                               0.0)),
              on_restart(above(
                  real_key("progress_interval", "5.0", "s", "wall seconds between progress lines"),
                  0.0)),
          }};
}

Section output_section() {
  return {
      .path = "output",
      .doc = "ParaView frames and CSV histories written to the output folder.",
      .keys = {
          above(real_key("frame_interval", "0.02", "s",
                         "simulated time between ParaView frames (structural transients: a whole "
                         "multiple of structure.analysis.dt)"),
                0.0),
          above(real_key("csv_interval", "0.001", "s",
                         "simulated time between CSV rows (probes, energies; structural "
                         "transients: a whole multiple of structure.analysis.dt)"),
                0.0),
          bool_key("boundary_frames", true,
                   "write boundary particles (boundary.pvd) with every frame"),
      }};
}

Section checkpoint_section() {
  return {
      .path = "checkpoint",
      .doc =
          "Checkpoints (HDF5) in OUTPUT/checkpoints/ for `seiche run CASE --restart latest`. "
          "SIGINT/SIGTERM also write one before the run stops.",
      .keys = {
          on_restart(at_least(
              real_key("interval", "0.0", "s",
                       "simulated time between checkpoints (nonlinear static: pseudo-time under "
                       "load control, increments otherwise; 0: none on simulated time)"),
              0.0)),
          on_restart(at_least(real_key("wall_interval", "1800.0", "s",
                                       "wall-clock seconds between checkpoints (0: none on wall "
                                       "time)"),
                              0.0)),
          on_restart(
              at_least(int_key("keep", "2", "how many of the newest checkpoints to keep"), 1.0)),
          on_restart(bool_key("at_end", true,
                              "write a checkpoint at the end of the run (to extend it later)")),
      }};
}

Schema build() {
  Schema s;
  s.add(top_level());
  s.add(run_section());
  s.add(output_section());
  s.add(checkpoint_section());
  s.add(seismic::ground_motion_section());
  s.add(sph::fluid_schema());
  s.add(fem::structure_schema());
  s.add(coupling::coupling_schema());
  return s;
}

}  // namespace

const config::Schema& case_schema() {
  static const config::Schema schema = build();
  return schema;
}

}  // namespace seiche::casefile
