#pragma once
// The size of a fluid case from its FluidSpec alone, before any particle exists: what `seiche
// check` and the start of `seiche run` print, and what the run's memory and disk limits judge
// (app/run_estimate.hpp).
//
// Fluid particles: the lattice of geometry/lattice.hpp counted without generating it, points
// origin + (i + 1/2)·dp with n = round(extent / dp) per axis: a box is the product of its n; a
// cylinder (3D) and a polygon are counted row by row (each lattice row crosses the shape in
// intervals: the points in them counted in closed form), O(rows) work; past max_exact_rows rows
// the count falls back to measure / dp^dim (error about surface·dp/2 / volume, `exact` false).
// The core of solid obstacles is taken off as the overlap of its bounding box with the block's,
// times the obstacle's share of its own bounding box (exact for boxes within boxes).
//
// Boundary particles: each wall's layer volume / dp^dim — the shell L·dp thick behind the
// surface, grown by L·dp past every extended edge (tank corners included) — i.e. area × L /
// dp^(dim−1) plus the edges and corners; L as build_fluid resolves it (resolve_layers).
// A box's or plane's side of length a is taken as round(a/dp)·dp, as the generators space it:
// exact for box tanks and solid boxes (tests/sph/test_fluid_estimate.cpp); rings of cylinders
// hold fewer points than 2πr/dp (within 1% there). Limitations: points that walls share
// (merged by build_fluid) are counted once per wall; fluid removed next to a wall that cuts
// through a block is not taken off.
//
// Time step: the initial state's CFL limit, the solver's initial_dt_limit (Monaghan & Kos 1999,
// eq. 23-25: cfl·min(h/c0, sqrt(h/|g|), h²/(8ν))), or dt_fixed.
#include <cstdint>

#include "sph/fluid_spec.hpp"

namespace seiche::sph {

// Rows of a curved block above which its count becomes measure / dp^dim.
inline constexpr std::int64_t max_exact_rows = 20'000'000;

struct FluidEstimate {
  std::int64_t fluid = 0;     // fluid particles
  std::int64_t boundary = 0;  // boundary particles (estimated)
  bool fluid_exact = true;    // false: a block was counted as measure / dp^dim
  int layers = 0;             // boundary layers, resolved
  double dt = 0.0;            // initial time step [s]
  double dp = 0.0;            // particle spacing [m]
  int dim = 3;
  std::int64_t total() const { return fluid + boundary; }
};

FluidEstimate estimate_fluid(const FluidSpec& spec);

// Lattice points of one block (exact: the count fill_box / fill_cylinder / fill_polygon
// return; a curved block of more than max_exact_rows rows: measure / dp^dim, `exact` false).
std::int64_t lattice_count(const BlockRegion& region, double dp, int dim, bool& exact);

// Boundary particles of one wall with `layers` layers (see above).
double wall_particles(const geometry::WallSurface& surface, double dp, int dim, int layers);

}  // namespace seiche::sph
