// The fluid's name tables (sph/registry.hpp, core/name_table.hpp): every name reads to its value
// and back, the schema offers exactly those names, and an unknown name is refused listing the
// valid ones (no catch-all arm).
#include <gtest/gtest.h>

#include <stdexcept>

#include "sph/registry.hpp"

using namespace seiche;

namespace {

template <class Enum>
void expect_round_trip(const core::NameTable<Enum>& table) {
  ASSERT_FALSE(table.names().empty());
  for (const std::string& name : table.names()) EXPECT_EQ(table.name(table.value(name)), name);
  try {
    table.value("no_such_name");
    FAIL() << "an unknown name was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid: " + core::join(table.names())), std::string::npos)
        << e.what();
  }
}

TEST(Registry, EveryFamilyReadsBothWaysAndRefusesUnknownNames) {
  expect_round_trip(sph::viscosity_models());
  expect_round_trip(sph::turbulence_models());
  expect_round_trip(sph::diffusion_models());
  expect_round_trip(sph::integrators());
  expect_round_trip(sph::boundary_conditions());
  EXPECT_EQ(sph::integrators().value("verlet"), sph::IntegratorType::verlet);
  EXPECT_EQ(sph::diffusion_models().name(sph::DiffusionModel::fourtakas), "fourtakas");
}

}  // namespace
