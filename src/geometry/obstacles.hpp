#pragma once
// Solid obstacles: walls whose boundary particles fill a skin INSIDE the given (physical) shape,
// with the fluid outside it — a box, or a vertical cylinder (a pier, a column). The given shape is
// the physical surface: layer k lies (k + 1/2)·dp inside every face, k = 0 … L − 1 (the first
// layer dp/2 behind the surface, dp from the first fluid layer outside it, as for tank walls in
// geometry/walls.hpp); the core deeper than L·dp stays empty (a fluid particle never sees it).
//
// Along a face of length a the particles sit at (i + 1/2)·h, h = a / round(a/dp) (h = dp when a
// is a multiple of dp); staggered walls shift every odd layer by h/2 (the midpoints, never the
// face's edge itself, which lies on the neighbouring face's surface). Where two faces meet at a
// convex edge their layers cover the corner region twice: points closer than merge_tolerance()
// are merged, as box_walls does. Faces left out (a cylinder standing on the floor needs no bottom
// cap) get no particles; the other faces then reach that end.
//
// Cylinders: the side in rings at radius R − (k + 1/2)·dp (each ring with the most points whose
// chord is at least dp), every h in z between the caps' layers; each cap (top, bottom) in L layers
// of rings at depth (k + 1/2)·dp, radii (i + 1/2)·h_r out to R − h_r/2. In 2D the axial section:
// the solid box [x − R, x + R] × [z, z + height] without the left-out caps.
//
// Limitations: faces whose length is not a multiple of dp do not line up at the edges (the edge is
// still covered; the spacing there can drop to the merge tolerance); a solid thinner than 2·L·dp
// has its layers from opposite faces merged (its points all lie inside it).
#include <array>
#include <vector>

#include "core/types.hpp"
#include "geometry/shapes.hpp"
#include "geometry/walls.hpp"

namespace seiche::geometry {

struct SolidBox {
  Box box;
};

struct SolidCylinder {
  Cylinder cylinder;
  bool top = true;     // close the top (leave out for a pier through the free surface)
  bool bottom = true;  // close the bottom (leave out for a cylinder standing on the floor)
};

// The boundary particles of a solid box (all faces; 2D: its four edges), sorted (z slowest).
std::vector<Vec3> solid_box_walls(const SolidBox& solid, double dp, int dim, WallLayers layers);

// The boundary particles of a solid vertical cylinder, sorted (z slowest).
std::vector<Vec3> solid_cylinder_walls(const SolidCylinder& solid, double dp, int dim,
                                       WallLayers layers);

// Whether p lies strictly inside the solid (the fluid set-up removes fluid there).
bool inside(const SolidBox& solid, const Vec3& p, int dim);
bool inside(const SolidCylinder& solid, const Vec3& p, int dim);

}  // namespace seiche::geometry
