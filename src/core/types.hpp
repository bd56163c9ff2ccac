#pragma once
// Small shared vocabulary: SI units throughout, +z up (docs/architecture.md "Units and axes").
#include <Eigen/Core>

namespace seiche {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace seiche
