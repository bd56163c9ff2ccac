#include "sph/fluid_summary.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/system_info.hpp"
#include "sph/force_pass.hpp"
#include "sph/registry.hpp"
#include "sph/wall_summary.hpp"

namespace seiche::sph {

std::string describe(const FluidSolver& s) {
  const auto& p = s.params();
  std::size_t fluid = 0;
  for (auto k : s.particles().kind) fluid += k == Kind::fluid ? 1 : 0;
  std::string text = fmt::format(
      "fluid: {}D, {} particles ({} fluid, {} boundary in {} walls), dp = {:g} m, h = {:g} m, "
      "kernel {}, c0 = {:.4g} m/s, rho0 = {:g} kg/m^3, integrator {}, CFL {:g}, initial dt "
      "limit {:.3e} s{}, pair loops {}",
      p.dim, s.particles().size(), fluid, s.particles().size() - fluid, s.walls().size(), p.dp, p.h,
      kernels().name(p.kernel), p.c0, p.rho0, integrators().name(p.time.integrator), p.time.cfl,
      s.initial_dt_limit(),
      p.time.dt_fixed ? fmt::format(", fixed dt {:.3e} s", *p.time.dt_fixed) : std::string(),
      simd_name(best_simd()));
  for (const std::string& line : describe_walls(s)) text += "\n  " + line;  // one line a wall
  return text;
}

void log_summary(const FluidSolver& solver, const FluidRunFigures& f) {
  const double wall = std::max(f.wall, 1e-9);
  spdlog::info("time step used: min {:.3e} s, max {:.3e} s", f.dt_min, f.dt_max);
  spdlog::info(
      "throughput: {:.3e} particle-steps/s, {:.3e} neighbour interactions/s, peak "
      "memory {:.1f} MiB",
      f.particle_steps / wall, f.interactions / wall,
      static_cast<double>(core::peak_rss_bytes()) / (1024.0 * 1024.0));
  spdlog::info("timing by phase:\n{}", solver.timers().table());
}

}  // namespace seiche::sph
