#include "sph/wall_summary.hpp"

#include <fmt/format.h>

#include "core/strings.hpp"
#include "sph/registry.hpp"

namespace seiche::sph {

namespace {

const char* motion_name(MotionType m) {
  switch (m) {
    case MotionType::fixed:
      return "fixed";
    case MotionType::oscillating:
      return "oscillating";
    case MotionType::external:
      return "external (coupled)";
  }
  return "";
}

}  // namespace

std::string describe_wall(const Wall& wall, const FluidParams& p) {
  const int layers = p.boundary.layers;
  std::vector<std::string> depths;
  for (int k = 0; k < layers; ++k) depths.push_back(fmt::format("{:.4g}", (k + 0.5) * p.dp * 1e3));
  return fmt::format(
      "wall \"{}\": {}, {} particles in {} layer{} at (k + 1/2) dp = {} mm behind its surface "
      "(fluid from dp/2 = {:.4g} mm in front), {}staggered, motion {}, condition {}",
      wall.name, wall.geometry, wall.count, layers, layers == 1 ? "" : "s", core::join(depths),
      0.5 * p.dp * 1e3, p.boundary.staggered ? "" : "not ", motion_name(wall.motion),
      boundary_conditions().name(p.boundary.condition));
}

std::vector<std::string> describe_walls(const FluidSolver& solver) {
  std::vector<std::string> lines;
  for (const auto& w : solver.walls()) lines.push_back(describe_wall(w, solver.params()));
  return lines;
}

}  // namespace seiche::sph
