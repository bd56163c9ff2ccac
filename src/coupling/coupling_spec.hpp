#pragma once
// The [coupling] section of a case as plain values (read once, like sph::FluidSpec and
// fem::StructureSpec): which face set of the structure is wet, which fluid wall it replaces, how
// the fluid loads the structure, and what to do when the structure moves too far in one
// coupling step. The coupling step is the structure's own step (structure.analysis.dt): the fluid
// subcycles and lands exactly on each multiple of it.
#include <string>

#include "config/origin.hpp"
#include "core/name_table.hpp"

namespace seiche::config {
class TableView;
}  // namespace seiche::config

namespace seiche::coupling {

// How the fluid loads the structure (coupling/load_transfer.hpp): the wall pressure sampled at
// the wet face's Gauss points and integrated (f = -Q P) — by mDBC's ghost interpolation
// (pressure) or by the kernel-sum normalised (Shepard) interpolation at the point itself
// (shepard_pressure, the reference model's) —, or the SPH forces of the fluid on the interface
// particles distributed with N^T (the default: momentum-consistent).
enum class LoadTransfer { pressure, shepard_pressure, particle_forces };
// What a coupling step whose largest interface displacement exceeds max_displacement does:
// warn, stop the run, or take the step again in sub-steps of the structure short enough to keep
// within it (coupling/coupler.hpp).
enum class DisplacementCheck { warn, stop, reduce };
// The coupling scheme (coupling/coupler.hpp): explicit staggered (one pass per step), or
// implicit (the step iterated with Aitken relaxation until the interface displacement settles).
enum class Scheme { explicit_staggered, implicit };
// The structure's initial state: undeformed with no fluid load over the first coupling step (the
// reference model's zero initial pressure), or in static equilibrium under the fluid's initial
// load (a fluid that starts hydrostatic against the structure: no spurious step load).
enum class InitialLoad { zero, equilibrium };
// The load the structure takes over an implicit coupling step (coupling/coupler.hpp): the fluid's
// load at the step's end t1 (what the Newmark step's equilibrium at t1 asks for), or its mean
// over the fluid's sub-steps (about its value at the step's middle: half a step late at t1).
enum class ImplicitLoad { end, mean };

const core::NameTable<LoadTransfer>& load_transfers();
const core::NameTable<DisplacementCheck>& displacement_checks();
const core::NameTable<Scheme>& schemes();
const core::NameTable<InitialLoad>& initial_loads();
const core::NameTable<ImplicitLoad>& implicit_loads();

struct CouplingSpec {
  std::string wet_faces;   // a face set of the structure's mesh
  std::string fluid_wall;  // the [[fluid.boundary.walls]] name it replaces
  LoadTransfer loads = LoadTransfer::particle_forces;
  DisplacementCheck check = DisplacementCheck::warn;
  double max_displacement = 0.1;  // per coupling step, as a fraction of dp
  Scheme scheme = Scheme::explicit_staggered;
  InitialLoad initial = InitialLoad::zero;
  ImplicitLoad implicit_load = ImplicitLoad::end;
  int max_iterations = 20;  // implicit: passes per coupling step
  double tolerance = 1e-3;  // implicit: |r| <= tolerance |u(t1) - u(t0)| (interface DOFs)
  double relaxation = 0.5;  // implicit: the first Aitken factor of a step
  config::Origin wet_faces_origin, fluid_wall_origin, dt_origin, analysis_origin;
};

// Reads [coupling] of the validated case (`root`: the case's top level). Throws
// core::InputError at the key's file:line:column.
CouplingSpec read_coupling_spec(const config::TableView& root);

}  // namespace seiche::coupling
