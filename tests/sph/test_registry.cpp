// The fluid's name tables (sph/registry.hpp, core/name_table.hpp): every name reads to its value
// and back, the schema offers exactly those names, and an unknown name is refused listing the
// valid ones (no catch-all arm).
#include <gtest/gtest.h>

#include <stdexcept>

#include "../name_table_checks.hpp"
#include "sph/registry.hpp"
#include "sph/schema.hpp"

using namespace seiche;

namespace {

using test::expect_round_trip;

TEST(Registry, EveryFamilyReadsBothWaysAndRefusesUnknownNames) {
  expect_round_trip(sph::kernels());
  expect_round_trip(sph::viscosity_models());
  expect_round_trip(sph::turbulence_models());
  expect_round_trip(sph::diffusion_models());
  expect_round_trip(sph::integrators());
  expect_round_trip(sph::boundary_conditions());
  expect_round_trip(sph::initial_pressures());
  expect_round_trip(sph::block_shapes());
  expect_round_trip(sph::wall_shapes());
  expect_round_trip(sph::plane_edges());
  expect_round_trip(sph::motion_types());
  expect_round_trip(sph::simd_values());
  expect_round_trip(sph::surface_modes());
  EXPECT_EQ(sph::integrators().value("verlet"), sph::IntegratorType::verlet);
  EXPECT_EQ(sph::diffusion_models().name(sph::DiffusionModel::fourtakas), "fourtakas");
  EXPECT_EQ(sph::kernels().value("cubic_spline"), sph::KernelType::cubic_spline);
  EXPECT_EQ(sph::wall_shapes().name(sph::WallShape::solid_cylinder), "solid_cylinder");
}

const config::Key& key(const config::Section& section, const std::string& name) {
  for (const auto& k : section.keys) {
    if (k.name == name) return k;
  }
  for (const auto& v : section.variants) {
    for (const auto& k : v.keys) {
      if (k.name == name) return k;
    }
  }
  throw std::logic_error("no key " + name + " in [" + section.path + "]");
}

std::vector<std::string> variant_names(const config::Section& section) {
  std::vector<std::string> names;
  for (const auto& v : section.variants) names.push_back(v.name);
  return names;
}

TEST(Registry, TheSchemaOffersTheNamesOfTheTables) {
  const config::Schema schema = sph::fluid_schema();
  const config::Section& fluid = *schema.find("fluid");
  EXPECT_EQ(key(fluid, "kernel").choices, sph::kernels().names());
  EXPECT_EQ(key(fluid, "initial_pressure").choices, sph::initial_pressures().names());
  const config::Section& blocks = *schema.find("fluid.blocks");
  EXPECT_EQ(key(blocks, "shape").choices, sph::block_shapes().names());
  EXPECT_EQ(variant_names(blocks), sph::block_shapes().names());
  const config::Section& walls = *schema.find("fluid.boundary.walls");
  EXPECT_EQ(key(walls, "shape").choices, sph::wall_shapes().names());
  EXPECT_EQ(variant_names(walls), sph::wall_shapes().names());
  EXPECT_EQ(key(walls, "motion").choices, sph::motion_types().names());
  EXPECT_EQ(key(walls, "edges").choices, sph::plane_edges().names());
  EXPECT_EQ(key(*schema.find("fluid.boundary"), "condition").choices,
            sph::boundary_conditions().names());
  EXPECT_EQ(key(*schema.find("fluid.time"), "integrator").choices, sph::integrators().names());
  EXPECT_EQ(key(*schema.find("probes"), "surface_mode").choices, sph::surface_modes().names());
}

}  // namespace
