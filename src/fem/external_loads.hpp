#pragma once
// All external loads of a dynamic analysis at time t:
//   f(t) = f_model(t) + f_g(t) + f_x(t),
// f_model the model's loads (Assembler::load: nodal, pressure, traction and body loads with their
// histories); f_g the effective earthquake forces of the model's ground motions (Chopra 2012,
// eq. 9.4.9; the equation of motion relative to the ground, docs/architecture.md "Reference
// model")
//   f_g(t) = - sum_k M iota_k a_k(t),   iota_k = direction_k on every translational DOF,
// with M the analysis's own mass matrix (lumped or consistent), so that a structure free of
// supports follows the ground exactly (prescribed DOFs keep their prescribed relative motion);
// and f_x(t) an external nodal load over all DOFs given as a function of time (set_external: the
// forces of another participant, e.g. the fluid), evaluated at every time a step needs (the
// nonlinear bisection substeps at their own times; both ends of an HHT step).
// Limitation: f_x is a dead load (not updated with the geometry); without one, f(t) is computed
// exactly as before it existed (no zero vector added, so signed zeros stay).
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/types.hpp"
#include "fem/assembly.hpp"

namespace seiche::fem {

// A nodal load over all DOFs as a function of time [N, N m].
using NodalLoadFunction = std::function<Eigen::VectorXd(double t)>;

class ExternalLoads {
 public:
  using MassTimes = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
  ExternalLoads() = default;
  // `mass_times`: x -> M x over all DOFs.
  ExternalLoads(const Assembler& assembler, const MassTimes& mass_times);
  // f(t) above.
  Eigen::VectorXd external_load(double t) const;
  // f_x (empty: none). The vectors it returns must have one entry per DOF.
  void set_external(NodalLoadFunction load) { external_ = std::move(load); }

 private:
  const Assembler* asmb_ = nullptr;
  const std::vector<GroundMotion>* motions_ = nullptr;
  std::vector<Eigen::VectorXd> forces_;  // -M iota_k
  NodalLoadFunction external_;
};

// The ground acceleration vector sum_k direction_k a_k(t) of the model's ground motions [m/s^2].
Vec3 ground_acceleration(const Model& model, double t);

// iota for `direction`: the direction on every node's translations, 0 on rotations.
Eigen::VectorXd influence_vector(const Assembler& assembler, const Vec3& direction);

// Adds load(t) to f (all DOFs) when `load` is set; throws std::invalid_argument when its size
// is not f's.
void add_nodal_load(const NodalLoadFunction& load, double t, Eigen::VectorXd& f);

}  // namespace seiche::fem
