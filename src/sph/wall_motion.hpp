#pragma once
// Motion of the boundary particles of one wall, given from outside the fluid solver: a built-in
// prescribed motion, or one the coupler implements from the structure's motion. The solver calls
// place() for every moving wall at each stage time with the rest positions of that wall's
// particles (in a fixed order: boundary id order); it must write positions and velocities.
#include <algorithm>
#include <memory>
#include <span>

#include "core/types.hpp"

namespace seiche::sph {

class WallMotion {
 public:
  virtual ~WallMotion() = default;
  virtual void place(double t, std::span<const Vec3> rest, std::span<Vec3> position,
                     std::span<Vec3> velocity) = 0;
  // The unit wall normals (towards the fluid) of the same particles at time t, from their rest
  // normals, for mDBC's ghost points (the distance of each particle to its surface point stays).
  // The coupler gives the structure's surface normals; the default, a translation, keeps them.
  virtual void orient(double t, std::span<const Vec3> rest_normal, std::span<Vec3> normal) {
    (void)t;
    std::copy(rest_normal.begin(), rest_normal.end(), normal.begin());
  }
};

// x(t) = x0 + A sin(2 pi f t),  v(t) = 2 pi f A cos(2 pi f t): a rigid sinusoidal translation.
class OscillatingMotion final : public WallMotion {
 public:
  OscillatingMotion(const Vec3& amplitude, double frequency)
      : amplitude_(amplitude), frequency_(frequency) {}
  void place(double t, std::span<const Vec3> rest, std::span<Vec3> position,
             std::span<Vec3> velocity) override;

 private:
  Vec3 amplitude_;
  double frequency_;
};

}  // namespace seiche::sph
