#pragma once
// Quadrature on the faces of the structure, for loads that vary over a face (the fluid pressure
// of a coupling, a hydrostatic load): the Gauss points of a face with their natural coordinates
// and the area each stands for, and the consistent nodal load of a force acting at an element
// point. What the structure offers the coupler besides element_point (fem/surface.hpp).
//
// A shell face is the element's top (side +1) or bottom (side -1) surface itself, zeta = side,
// x = sum N_a (x_a + zeta h/2 V_a) (theory eq. 1'), not the mid-surface: on a curved shell the
// two areas differ by O(h/R). A brick face f holds natural coordinate f/2 at -1 (even f) or +1
// (odd f) (hex_face_nodes).
//
// Limitation: areas are those of the reference geometry (the loads of a coupling are updated
// every step, but the area change of the deformed face is not taken into account: second order
// in the strains for a plate).
#include <Eigen/Core>
#include <vector>

#include "core/types.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

struct FacePoint {
  int element = 0;
  Vec3 natural = Vec3::Zero();  // (xi, eta, zeta) of the element, on the face
  double area = 0.0;            // w_i w_j |dx/ds x dx/dt| [m^2]: sums to the face's area
};

// The natural coordinates of the point (s, t) in [-1, 1]^2 of `face` (shells: (s, t, side);
// brick face f: xi_{f/2} = -1 or +1, s and t the next two natural coordinates in cyclic order).
Vec3 face_natural(const Model& model, const Face& face, double s, double t);

// |dx/ds x dx/dt| of `face` at its point `natural` on the reference geometry: the area per unit
// (s, t) of the face's natural square.
double face_jacobian(const Model& model, const Face& face, const Vec3& natural);

// The order x order Gauss points of `face` (1 <= order <= 5).
std::vector<FacePoint> face_points(const Model& model, const Face& face, int order = 3);

// The unit outward normal of `face` at its point `natural` on the reference geometry (shells:
// side * the interpolated director; bricks: out of the brick).
Vec3 face_normal(const Model& model, const Face& face, const Vec3& natural);

// Adds to f (all DOFs) the consistent nodal load of a force F [N] at element point
// (e, natural), the virtual work F . dx of the point's displacement: f_a = N_a F on the
// translations and, for shells, N_a (zeta h/2 d_a) x F on the rotations, so that the total
// force and the moment about any point are those of F at the point (conservative mapping).
// d_a = V_a on the reference geometry, or the nodes' current directors (fem::current_directors:
// exp([theta_a]x) V_a, spatial rotation increments, CR10: the moment arm of a point on a face
// turned by large rotations).
void add_point_force(const Model& model, const DofMap& dofs, int e, const Vec3& natural,
                     const Vec3& F, Eigen::VectorXd& f,
                     const std::vector<Vec3>* directors = nullptr);

}  // namespace seiche::fem
