#pragma once
// Removing points that lie too close to others, with a spatial hash of cells of the tolerance's
// size (expected O(N): each query looks at the 27 cells around the point).
//
// Fluid blocks that overlap walls: remove_near(fluid, walls, clearance_factor * dp) keeps the fluid
// particles at least 0.9·dp from every wall particle. A fluid lattice that ends at the physical
// wall is dp from the first wall layer and is kept whole; any fluid point inside the wall layers
// is within √3/2·dp ≈ 0.87·dp (3D cubic lattice; √2/2·dp in 2D) of a wall particle and goes, as
// does a fluid point whose cell reaches across the physical wall by more than ~0.1·dp.
#include <vector>

#include "core/types.hpp"

namespace seiche::geometry {

// Recommended clearance between fluid and wall particles, as a multiple of dp (see above).
inline constexpr double clearance_factor = 0.9;

// The points farther than `tolerance` (>= tolerance) from every wall point, in their order.
// Throws core::InputError unless tolerance is positive.
std::vector<Vec3> remove_near(std::vector<Vec3> points, const std::vector<Vec3>& walls,
                              double tolerance);

// The points left after dropping each point closer than `tolerance` to an earlier kept one; the
// first of a cluster stays, so the result does not depend on anything but the input order.
std::vector<Vec3> remove_duplicates(std::vector<Vec3> points, double tolerance);
// The same as the indices of the points kept, in order.
std::vector<std::size_t> distinct_points(const std::vector<Vec3>& points, double tolerance);

}  // namespace seiche::geometry
