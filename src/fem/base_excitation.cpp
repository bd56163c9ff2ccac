#include "fem/base_excitation.hpp"

namespace seiche::fem {

Eigen::VectorXd influence_vector(const Assembler& asmb, const Vec3& direction) {
  const DofMap& dofs = asmb.dofs();
  Eigen::VectorXd iota = Eigen::VectorXd::Zero(dofs.total);
  for (std::size_t n = 0; n < dofs.count.size(); ++n) {
    if (dofs.count[n] > 0) iota.segment<3>(dofs.first[n]) = direction;
  }
  return iota;
}

BaseExcitation::BaseExcitation(const Assembler& asmb, const MassTimes& mass_times)
    : asmb_(&asmb), motions_(&asmb.model().ground_motions) {
  for (const GroundMotion& g : *motions_) {
    forces_.push_back(-mass_times(influence_vector(asmb, g.direction)));
  }
}

Eigen::VectorXd BaseExcitation::external_load(double t) const {
  Eigen::VectorXd f = asmb_->load(t);
  for (std::size_t k = 0; k < forces_.size(); ++k) {
    f += (*motions_)[k].acceleration(t) * forces_[k];
  }
  return f;
}

Vec3 ground_acceleration(const Model& model, double t) {
  Vec3 a = Vec3::Zero();
  for (const GroundMotion& g : model.ground_motions) a += g.direction * g.acceleration(t);
  return a;
}

}  // namespace seiche::fem
