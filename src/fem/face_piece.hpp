#pragma once
// A square piece of a face's natural square [-1, 1]^2, for face integrals bisected toward a water
// level (the hydrostatic load's kink, the added mass's square root: hydrostatic_load.cpp,
// added_mass.cpp).

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace seiche::fem {

// [s0, s0 + size] x [t0, t0 + size]; the default is the whole face.
struct FacePiece {
  double s0 = -1.0, t0 = -1.0, size = 2.0;

  std::array<FacePiece, 4> quarters() const {
    const double h = 0.5 * size;
    return {FacePiece{s0, t0, h}, FacePiece{s0 + h, t0, h}, FacePiece{s0, t0 + h, h},
            FacePiece{s0 + h, t0 + h, h}};
  }

  // The range of height(s, t) over the piece's corners, mid-edges and centre (a whole quadratic
  // face: at its nodes).
  template <class Height>
  std::pair<double, double> z_range(const Height& height) const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const double z = height(s0 + 0.5 * size * i, t0 + 0.5 * size * j);
        lo = std::min(lo, z), hi = std::max(hi, z);
      }
    }
    return {lo, hi};
  }
};

}  // namespace seiche::fem
