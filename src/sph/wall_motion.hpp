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

// How a wall moves: not at all, by a built-in sinusoid (OscillatingMotion), or by a WallMotion
// the coupler sets (FluidSolver::set_wall_motion). Names: registry.cpp.
enum class MotionType { fixed, oscillating, external };

class WallMotion {
 public:
  virtual ~WallMotion() = default;
  virtual void place(double t, std::span<const Vec3> rest, std::span<Vec3> position,
                     std::span<Vec3> velocity) = 0;
  // The wall geometry of the same particles at time t for mDBC's ghost points r + 2 d n: the unit
  // normals n (towards the fluid) and the distances d to their surface points, from their rest
  // values. The coupler gives the structure's surface normals (and, for a surface that changes
  // shape, the distances); the default, a rigid translation, keeps both.
  virtual void orient(double t, std::span<const Vec3> rest_normal,
                      std::span<const double> rest_distance, std::span<Vec3> normal,
                      std::span<double> distance) {
    (void)t;
    std::copy(rest_normal.begin(), rest_normal.end(), normal.begin());
    std::copy(rest_distance.begin(), rest_distance.end(), distance.begin());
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
