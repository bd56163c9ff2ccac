#pragma once
// Measurements at fixed points (docs/conventions.md "CSV time series"):
//   pressure at a point, kernel-sum normalised over fluid particles (Shepard interpolation,
//     Liu & Liu 2003 eq. 4.48):  p(x) = sum_b p_b W(x - x_b) V_b / sum_b W(x - x_b) V_b,
//     NaN where sum_b W V_b < min_kernel_sum (no fluid there);
//   free-surface height at (x, y): scanning upward from the domain bottom in steps of dp/4, the
//     highest z of the first continuous run where the kernel sum stays >= 0.5 (linearly
//     interpolated between samples), as DualSPHysics' gauges do. NaN when there is no fluid.
// Needs the solver's current cell grid (valid after each step).
#include <vector>

#include "core/types.hpp"
#include "sph/fluid_solver.hpp"

namespace seiche::sph {

// Where to measure, from the [probes] section.
struct ProbeSpec {
  std::vector<Vec3> pressure;
  std::vector<Eigen::Vector2d> surface;
  double min_kernel_sum = 0.5;
};

// Kernel sum S(x) = sum_b W V_b and Shepard-normalised pressure.
struct PointSample {
  double kernel_sum = 0.0;
  double pressure = 0.0;
};

PointSample sample_point(const FluidSolver& solver, const Vec3& point);

std::vector<double> probe_pressures(const FluidSolver& solver, const std::vector<Vec3>& points,
                                    double min_kernel_sum);

// `points` are (x, y); in 2D y is ignored.
std::vector<double> surface_heights(const FluidSolver& solver,
                                    const std::vector<Eigen::Vector2d>& points);

}  // namespace seiche::sph
