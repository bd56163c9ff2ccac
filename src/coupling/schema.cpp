#include "coupling/schema.hpp"

#include "coupling/coupling_spec.hpp"

namespace seiche::coupling {

using namespace seiche::config;

config::Schema coupling_schema() {
  Schema s;
  s.add({.path = "coupling",
         .doc = "Partitioned fluid-structure coupling: the structure's wet face set carries "
                "boundary particles into the fluid in place of one fluid wall; every coupling "
                "step (structure.analysis.dt) the structure advances under the fluid's load "
                "averaged over the step, and the fluid subcycles to the same time with the "
                "interface following the structure: once, under the last step's load (explicit "
                "staggered scheme), or iterated with Aitken relaxation (implicit).",
         .keys = {required(string_key("wet_faces", "",
                                      "face set of the structure's mesh in contact with the "
                                      "fluid (a shell's top or bottom, or brick faces)")),
                  required(string_key("fluid_wall", "",
                                      "name of the [[fluid.boundary.walls]] entry the "
                                      "interface replaces (its particles come from the "
                                      "structure instead)")),
                  name_key("loads", "particle_forces", load_transfers().names(),
                           "particle_forces: the SPH forces of the fluid on the interface "
                           "particles, distributed to the nodes with N^T (momentum-consistent: "
                           "a still column's weight within 1%); pressure: the wall pressure at "
                           "the wet face's Gauss points integrated to consistent nodal forces "
                           "(f = -Q P; mDBC's ghost interpolation, reads high next to a dynamic "
                           "boundary, docs/theory-coupling.md); shepard_pressure: the same with "
                           "the kernel-sum normalised pressure of the fluid at each Gauss point "
                           "(the reference model's interpolation)"),
                  name_key("displacement_check", "warn", displacement_checks().names(),
                           "when the structure moves more than max_displacement * dp in one "
                           "coupling step: warn (with the place and time), stop the run, or "
                           "reduce: take the step again in sub-steps of the structure (dt / 2, "
                           "dt / 4, ... down to dt / 1024) short enough to keep within it, "
                           "lengthened again once the motion allows (outputs stay at whole "
                           "steps)"),
                  name_key("scheme", "explicit", schemes().names(),
                           "explicit: staggered, one pass per coupling step (stable for light "
                           "fluid loading, see docs/theory-coupling.md); implicit: each step "
                           "iterated with Aitken relaxation until the interface settles"),
                  name_key("initial_load", "zero", initial_loads().names(),
                           "zero: the structure starts undeformed and unloaded (the fluid's load "
                           "acts from the first coupling step on); equilibrium: it starts in "
                           "static equilibrium under the fluid's initial load (a hydrostatic "
                           "fluid against it; linear: K u = f, nonlinear: Newton in 10 load "
                           "increments)"),
                  name_key("implicit_load", "end", implicit_loads().names(),
                           "implicit: the load the structure takes over a coupling step: end: "
                           "the fluid's load at the step's end (consistent with the Newmark "
                           "step's equilibrium there); mean: its mean over the fluid's "
                           "sub-steps (half a step late: long coupling steps can ring, "
                           "docs/theory-coupling.md)"),
                  at_least(int_key("max_iterations", "20",
                                   "implicit: most passes per coupling step (then it goes on "
                                   "with a warning)"),
                           1.0),
                  above(real_key("tolerance", "1.0e-3", "",
                                 "implicit: converged when the interface displacement changes "
                                 "by less than this fraction of the step's displacement"),
                        0.0),
                  above(at_most(real_key("relaxation", "0.5", "",
                                         "implicit: the first Aitken relaxation factor of a step"),
                                1.0),
                        0.0),
                  above(real_key("max_displacement", "0.1", "",
                                 "largest interface displacement per coupling step, as a "
                                 "fraction of the particle spacing dp"),
                        0.0)},
         .optional = true});
  return s;
}

}  // namespace seiche::coupling
