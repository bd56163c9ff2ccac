#pragma once
// Builds a FluidSolver from case-file text (the fluid sections only), for verification tests.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "config/document.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/schema.hpp"
#include "sph/setup.hpp"

namespace seiche::sph::test {

struct FluidCase {
  config::Document doc;
  ProbeSpec probes;
  std::unique_ptr<FluidSolver> solver;
};

inline FluidCase make_case(const std::string& toml) {
  static const config::Schema schema = fluid_schema();
  FluidCase c{config::Document::parse(toml, "test.toml", schema), {}, nullptr};
  FluidSetup s = build_fluid(read_fluid_spec(c.doc.root()));
  c.probes = s.probes;
  c.solver = std::make_unique<FluidSolver>(s.params, std::move(s.particles), std::move(s.walls));
  return c;
}

// A 2D water column 0.2 x 0.3 m at the left of a 0.6 x 0.4 m tank, spacing dp, h = 1.5 dp:
// `fluid_extra` ends the [fluid] table (more keys, or sub-tables), `tail` follows the tank wall
// (e.g. [probes]).
inline std::string small_dambreak_2d(double dp, const std::string& fluid_extra,
                                     const std::string& tail = "") {
  return fmt::format(R"(
[domain]
dimensions = 2
min = [-0.1, 0.0, -0.1]
max = [0.7, 0.0, 0.5]
[fluid]
dp = {}
h_coef = 1.5
{}
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.2, 0.0, 0.3]
[[fluid.boundary.walls]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.6, 0.0, 0.4]
{})",
                     dp, fluid_extra, tail);
}

inline void run_until(FluidSolver& solver, double t_end) {
  while (solver.time() < t_end) solver.step();
}

}  // namespace seiche::sph::test
