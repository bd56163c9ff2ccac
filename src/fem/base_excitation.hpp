#pragma once
// The effective earthquake forces of a model's ground motions (Chopra 2012, eq. 9.4.9; the
// equation of motion relative to the ground, docs/architecture.md "Reference model"):
//   f_g(t) = - sum_k M iota_k a_k(t),   iota_k = direction_k on every translational DOF,
// with M the analysis's own mass matrix (lumped or consistent), so that a structure free of
// supports follows the ground exactly. Prescribed DOFs keep their prescribed relative motion.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/types.hpp"
#include "fem/assembly.hpp"

namespace seiche::fem {

class BaseExcitation {
 public:
  using MassTimes = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
  BaseExcitation() = default;
  // `mass_times`: x -> M x over all DOFs.
  BaseExcitation(const Assembler& assembler, const MassTimes& mass_times);
  // The external load of a dynamic analysis at t: the model's loads (Assembler::load) + f_g(t).
  Eigen::VectorXd external_load(double t) const;
  bool empty() const { return forces_.empty(); }

 private:
  const Assembler* asmb_ = nullptr;
  const std::vector<GroundMotion>* motions_ = nullptr;
  std::vector<Eigen::VectorXd> forces_;  // -M iota_k
};

// The ground acceleration vector sum_k direction_k a_k(t) of the model's ground motions [m/s^2].
Vec3 ground_acceleration(const Model& model, double t);

// iota for `direction`: the direction on every node's translations, 0 on rotations.
Eigen::VectorXd influence_vector(const Assembler& assembler, const Vec3& direction);

}  // namespace seiche::fem
