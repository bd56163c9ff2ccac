#include "fem/external_loads.hpp"

#include <stdexcept>
#include <string>

namespace seiche::fem {

Eigen::VectorXd influence_vector(const Assembler& asmb, const Vec3& direction) {
  const DofMap& dofs = asmb.dofs();
  Eigen::VectorXd iota = Eigen::VectorXd::Zero(dofs.total);
  for (std::size_t n = 0; n < dofs.count.size(); ++n) {
    if (dofs.count[n] > 0) iota.segment<3>(dofs.first[n]) = direction;
  }
  return iota;
}

ExternalLoads::ExternalLoads(const Assembler& asmb, const MassTimes& mass_times)
    : asmb_(&asmb), motions_(&asmb.model().ground_motions) {
  for (const GroundMotion& g : *motions_) {
    forces_.push_back(-mass_times(influence_vector(asmb, g.direction)));
  }
}

Eigen::VectorXd ExternalLoads::external_load(double t) const {
  Eigen::VectorXd f = asmb_->load(t);
  for (std::size_t k = 0; k < forces_.size(); ++k) {
    f += (*motions_)[k].acceleration(t) * forces_[k];
  }
  add_nodal_load(external_, t, f);
  return f;
}

void add_nodal_load(const NodalLoadFunction& load, double t, Eigen::VectorXd& f) {
  if (!load) return;
  const Eigen::VectorXd g = load(t);
  if (g.size() != f.size()) {
    throw std::invalid_argument("external nodal load of " + std::to_string(g.size()) +
                                " values for " + std::to_string(f.size()) + " DOFs");
  }
  f += g;
}

Vec3 ground_acceleration(const Model& model, double t) {
  Vec3 a = Vec3::Zero();
  for (const GroundMotion& g : model.ground_motions) a += g.direction * g.acceleration(t);
  return a;
}

}  // namespace seiche::fem
