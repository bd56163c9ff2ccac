#pragma once
// What the structure offers the coupler (docs/architecture.md): position, velocity, normal of the
// structure at an element point (e, xi, eta, zeta) for the current displacements and velocities.
// Shells: X + U from eq. (1') of docs/theory-fem.md with the director rotated by the finite
// rotation exp([theta]x) of u's rotation entries (exact for the total rotation vector log R_a
// that corotational analyses keep there; under small kinematics it differs from the linearised
// theta x V by O(theta^2), which keeps the director's length), normal = the interpolated
// rotated director. Bricks: isoparametric interpolation; the normal is the
// outward normal of the deformed face when the point lies on a face (|xi_d| = 1), else zero.
#include <Eigen/Core>
#include <vector>

#include "core/types.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

struct SurfacePoint {
  Vec3 x = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
};

// `u` and `v` are full DOF vectors (DynamicState::u, v). For bricks zeta is the third natural
// coordinate.
SurfacePoint element_point(const Model& model, const DofMap& dofs, int e, const Vec3& natural,
                           const Eigen::VectorXd& u, const Eigen::VectorXd& v);
// The same with the nodes' current directors given (current_directors of the same u), for many
// points at one u: no rotation is evaluated per point.
SurfacePoint element_point(const Model& model, const DofMap& dofs, int e, const Vec3& natural,
                           const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                           const std::vector<Vec3>& directors);

// The current director exp([theta_a]x) V_a of every 6-DOF node (zero for the others).
std::vector<Vec3> current_directors(const Model& model, const DofMap& dofs,
                                    const Eigen::VectorXd& u);

}  // namespace seiche::fem
