#pragma once
// The fixed walls of a fluid solved in the absolute frame under a ground motion (FluidParams::
// frame, docs/theory.md "Ground motion"): a rigid translation with the ground,
//   x(t) = x0 + d_g(t),  v(t) = v_g(t),
// d_g and v_g the ground's displacement and velocity (seismic/ground_motion.hpp: exact for
// analytic motions, the exact integrals of a record's piecewise-linear acceleration).
#include <memory>

#include "seismic/ground_motion.hpp"
#include "sph/wall_motion.hpp"

namespace seiche::sph {

class GroundWallMotion final : public WallMotion {
 public:
  explicit GroundWallMotion(std::shared_ptr<const seismic::GroundMotion> ground)
      : ground_(std::move(ground)) {}
  void place(double t, std::span<const Vec3> rest, std::span<Vec3> position,
             std::span<Vec3> velocity) override {
    const seismic::Kinematics k = ground_->at(t);
    for (std::size_t i = 0; i < rest.size(); ++i) {
      position[i] = rest[i] + k.d;
      velocity[i] = k.v;
    }
  }

 private:
  std::shared_ptr<const seismic::GroundMotion> ground_;
};

}  // namespace seiche::sph
