#pragma once
// The coupled participant of a case with [fluid], [structure] and [coupling], built from the
// three specs: the structure first (its mesh gives the interface), then the interface from its
// wet face set, then the fluid with the interface particles in place of the named wall (the
// fluid particles placed after them, so that none overlap), then the Coupler.
//
// Refused with a core::InputError at the key's file:line:column (before any stepping):
// a structural analysis that does not step in time (the coupling step is its dt), a fluid with a
// fixed dt that does not divide the coupling step, a wet face set the mesh does not have, a
// fluid wall name the fluid does not have (or a wall with a prescribed motion), a wet face that
// does not lie on the wall it replaces (within dp/2) or, on a plane wall, faces away from the
// fluid, and in 2D faces that are not a strip along y (coupling/interface.hpp).
#include <filesystem>
#include <memory>

#include "config/table_view.hpp"
#include "coupling/coupler.hpp"
#include "coupling/coupling_spec.hpp"
#include "fem/structure_spec.hpp"
#include "sph/fluid_participant.hpp"
#include "sph/fluid_spec.hpp"

namespace seiche::coupling {

// The fluid spec with the interface in place of spec.fluid_wall, and the interface.
struct CoupledFluid {
  sph::FluidSpec fluid;
  Interface interface;
};
CoupledFluid couple_fluid(const CouplingSpec& spec, const sph::FluidSpec& fluid,
                          const fem::Model& model);

// The fluid spec as the run estimate counts it without the mesh: the replaced wall, when a plane,
// with exact edges (the interface's particles stay within the wet face, as a plane's with
// edges = "exact" do).
sph::FluidSpec estimated_fluid(const CouplingSpec& spec, sph::FluidSpec fluid);

// Checks that need no mesh (the analysis type, the time steps).
void check_coupling(const CouplingSpec& spec, const sph::FluidSpec& fluid,
                    const fem::StructureSpec& structure);

// A coupled case under a ground motion is solved with the fluid in the tank frame and the
// structure relative to the ground (docs/theory-coupling.md "Ground motion"): refuses
// [fluid] frame = "absolute" there, before the structure is read. `fluid_table`: [fluid].
void refuse_absolute_ground_frame(const config::TableView& fluid_table,
                                  const sph::FluidSpec& fluid);

std::unique_ptr<Coupler> build_coupled(const CouplingSpec& spec, const sph::FluidSpec& fluid,
                                       const sph::FluidRunSpec& run,
                                       const fem::StructureSpec& structure,
                                       const std::filesystem::path& out_dir);

}  // namespace seiche::coupling
