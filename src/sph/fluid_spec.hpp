#pragma once
// The fluid's part of a case as plain values, read once from the validated case file
// ([domain], [fluid] and its sub-tables, [[fluid.blocks]], [[fluid.boundary.walls]], [probes]);
// build_fluid (setup.hpp) generates the particles from it alone.
//
// Checks that need only the values are made here: the domain's corners in order, every block a
// shape of at least dp along each axis, SPS turbulence only with a laminar viscosity, c0
// resolvable, a fixed dt within the CFL limit (Monaghan & Kos 1999, eq. 23-25), rho0 not a unit
// slip. What particle generation may still refuse (a block with no particle at this dp,
// overlapping blocks, fluid outside the domain, a wall's geometry, a polyline wall in 3D) keeps
// the config::Origin of its `shape` key, so that the message names its file:line:column as the
// reader would have.
#include <string>
#include <variant>
#include <vector>

#include "config/origin.hpp"
#include "geometry/shapes.hpp"
#include "geometry/wall_surface.hpp"
#include "sph/params.hpp"
#include "sph/probes.hpp"
#include "sph/wall_motion.hpp"

namespace seiche::config {
class TableView;
}  // namespace seiche::config

namespace seiche::sph {

// The shapes of the case file (names: registry.cpp).
enum class BlockShape { box, cylinder, polygon };
enum class WallShape { box, plane, cylinder, polyline, solid_box, solid_cylinder };
// A plane wall's layers reach layers*dp past its edges (extended) or stay within it (exact).
enum class PlaneEdges { extended, exact };

// The region a fluid block fills (alternatives in the order of BlockShape).
using BlockRegion = std::variant<geometry::Box, geometry::Cylinder, geometry::Polygon>;

// One [[fluid.blocks]].
struct BlockSpec {
  BlockRegion region;
  config::Origin origin;  // of its `shape` key
};

// The bounding box of a block (a polygon's: its vertices' x and z, [y_min, y_max]).
geometry::Box bounding_box(const BlockRegion& region);

// One [[fluid.boundary.walls]].
struct WallSpec {
  std::string name;               // as given, else "wallN" (N from 1, in the file's order)
  geometry::WallSurface surface;  // the physical wall: its shape and the shape's options
  MotionType motion = MotionType::fixed;
  Vec3 amplitude = Vec3::Zero();  // oscillating: displacement amplitude [m]
  double frequency = 0.0;         // oscillating [Hz]
  config::Origin origin;          // of its `shape` key
};

struct FluidSpec {
  // Everything resolved (c0, h_swl, z_surface) but boundary.layers, which build_fluid resolves
  // from `layers`.
  FluidParams params;
  int layers = 0;  // [fluid.boundary] layers as given; 0: as many as the kernel support holds
  std::vector<BlockSpec> blocks;  // at least one
  std::vector<WallSpec> walls;
  ProbeSpec probes;
};

// Throws core::InputError, at the key's file:line:column, for a check above that fails.
FluidSpec read_fluid_spec(const config::TableView& root);

// With a ground motion (params.ground) in the absolute frame every wall moves with the ground: a
// wall with a motion of its own is refused (InputError at its shape key). Nothing otherwise.
void check_ground_frame(const FluidSpec& spec);

}  // namespace seiche::sph
