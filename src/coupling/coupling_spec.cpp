#include "coupling/coupling_spec.hpp"

#include "config/table_view.hpp"

namespace seiche::coupling {

const core::NameTable<LoadTransfer>& load_transfers() {
  static const core::NameTable<LoadTransfer> t(
      "load transfer", {{"pressure", LoadTransfer::pressure},
                        {"shepard_pressure", LoadTransfer::shepard_pressure},
                        {"particle_forces", LoadTransfer::particle_forces}});
  return t;
}

const core::NameTable<DisplacementCheck>& displacement_checks() {
  static const core::NameTable<DisplacementCheck> t("displacement check",
                                                    {{"warn", DisplacementCheck::warn},
                                                     {"stop", DisplacementCheck::stop},
                                                     {"reduce", DisplacementCheck::reduce}});
  return t;
}

const core::NameTable<Scheme>& schemes() {
  static const core::NameTable<Scheme> t(
      "coupling scheme",
      {{"explicit", Scheme::explicit_staggered}, {"implicit", Scheme::implicit}});
  return t;
}

const core::NameTable<InitialLoad>& initial_loads() {
  static const core::NameTable<InitialLoad> t(
      "initial load", {{"zero", InitialLoad::zero}, {"equilibrium", InitialLoad::equilibrium}});
  return t;
}

const core::NameTable<ImplicitLoad>& implicit_loads() {
  static const core::NameTable<ImplicitLoad> t(
      "implicit load", {{"end", ImplicitLoad::end}, {"mean", ImplicitLoad::mean}});
  return t;
}

CouplingSpec read_coupling_spec(const config::TableView& root) {
  const config::TableView c = root.table("coupling");
  const config::TableView analysis = root.table("structure").table("analysis");
  return {.wet_faces = c.string("wet_faces"),
          .fluid_wall = c.string("fluid_wall"),
          .loads = load_transfers().value(c.string("loads")),
          .check = displacement_checks().value(c.string("displacement_check")),
          .max_displacement = c.real("max_displacement"),
          .scheme = schemes().value(c.string("scheme")),
          .initial = initial_loads().value(c.string("initial_load")),
          .implicit_load = implicit_loads().value(c.string("implicit_load")),
          .max_iterations = static_cast<int>(c.integer("max_iterations")),
          .tolerance = c.real("tolerance"),
          .relaxation = c.real("relaxation"),
          .wet_faces_origin = c.origin("wet_faces"),
          .fluid_wall_origin = c.origin("fluid_wall"),
          .dt_origin = analysis.origin("dt"),
          .analysis_origin = analysis.origin("type")};
}

}  // namespace seiche::coupling
