#pragma once
// The fluid–structure interface: the boundary particles that the structure's wet face carries
// into the fluid, each bound to a point of the structure, and the face points where the fluid
// loads the structure.
//
// Particles: each element of the wet face set is divided into n_s x n_t cells of about dp
// (n = round(L / dp) along each natural direction, L its length through the element's centre),
// and layer k = 0 .. L-1 of particles lies behind the cell centres at (k + 1/2) dp from the wet
// face, against its normal — the layout of a rigid wall's dynamic boundary particles (the first
// layer dp/2 behind the surface, the fluid lattice's first layer dp/2 in front of it). A particle
// is bound to (element, natural coordinates of its face point, offset): its position is
// x_face(xi, eta) - offset n_wet(xi, eta) for the structure's current displacements (fem::
// element_point), so that it follows translations and rotations of the face; the mapping is
// exact for a rigid-body motion of a flat face (consistent mapping) up to the linearised
// rotations of the shell kinematics. With staggered layers ([fluid.boundary] staggered, as the
// rigid walls') every other layer lies at the cells' corners instead (half a cell on along both
// natural directions; along the strip only in 2D), one particle per place where faces meet.
//
// A structure thinner than the layers (the 12 mm plate against dp = 25-30 mm): the particles
// reach through the plate to its dry side, so that the dry side sees a wall L dp thick, not the
// plate itself: water on the dry side is held off (not attracted: a boundary particle's pressure
// is never below zero) at (L dp) behind the wet face. docs/theory-coupling.md.
//
// 2D fluid (x-z plane): the wet faces must form a strip one element across y with one natural
// direction along y; the particles lie on the strip's centre line (natural coordinate 0 along y)
// at y = 0, and the loads of the 2D pressure p(x, z) act over the strip's whole width (the
// structure carries the width b; the fluid's forces per unit width times b).
#include <string>
#include <vector>

#include "core/types.hpp"
#include "fem/dof_map.hpp"
#include "fem/face_quadrature.hpp"
#include "fem/model.hpp"
#include "geometry/wall_surface.hpp"
#include "geometry/walls.hpp"

namespace seiche::coupling {

// A point bound to the structure: x = x_face(e, natural) - offset n_wet.
struct Binding {
  int face = 0;                 // index into Interface::faces
  Vec3 natural = Vec3::Zero();  // on the wet face
  double offset = 0.0;          // [m] behind the face (0: on it)
  double width = 1.0;           // 2D: the strip's width along y [m] (a 2D force is per metre)
};

// A face point where the fluid's pressure is sampled and integrated.
struct WetPoint {
  Binding at;         // offset 0
  double area = 0.0;  // [m^2] its share of the face (fem::FacePoint::area)
};

struct Interface {
  std::vector<fem::Face> faces;
  std::vector<Binding> particles;  // the interface wall's boundary particles, in their order
  std::vector<WetPoint> points;    // 3 x 3 Gauss points of every face
  int dim = 3;
};

// The interface of face set `faces` for particles of spacing dp in layers.count layers
// (staggered or not). Throws
// core::InputError (naming the face set `set_name`) for an empty set, and in 2D for faces
// that are not a strip one element across y.
Interface make_interface(const fem::Model& model, const std::vector<fem::Face>& faces,
                         const std::string& set_name, double dp, geometry::WallLayers layers,
                         int dim);

// Where a bound point is and the unit normal of the wet face there (towards the fluid), for
// displacements u (all DOFs; zero: the reference state). 2D: y = 0.
struct Placed {
  Vec3 x = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
};
Placed place(const fem::Model& model, const fem::DofMap& dofs, const Interface& in,
             const Binding& b, const Eigen::VectorXd& u);
// The same with the structure's current directors (fem::current_directors of u), for many
// bindings at one u.
Placed place(const fem::Model& model, const fem::DofMap& dofs, const Interface& in,
             const Binding& b, const Eigen::VectorXd& u, const std::vector<Vec3>& directors);

// The interface particles as a fluid wall (sph: a SampledSurface of their reference positions,
// foot points and normals), described as `description`.
geometry::SampledSurface sampled_surface(const fem::Model& model, const fem::DofMap& dofs,
                                         const Interface& in, const std::string& description);

}  // namespace seiche::coupling
