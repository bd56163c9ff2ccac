#include "sph/integrators/step_context.hpp"

namespace seiche::sph {

void Derivatives::resize(std::size_t n) {
  for (auto* a : {&ax, &ay, &az, &drho}) a->resize(n, 0.0);
}

namespace {
// to = from, copied in parallel (a serial copy of four arrays per step limited 2-thread scaling).
void copy(std::vector<double>& to, const std::vector<double>& from) {
  to.resize(from.size());
  const auto n = static_cast<std::ptrdiff_t>(from.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) to[i] = from[i];
}
}  // namespace

void SavedState::save(const ParticleSet& ps, bool positions) {
  if (positions) {
    copy(x, ps.x);
    copy(y, ps.y);
    copy(z, ps.z);
  }
  copy(vx, ps.vx);
  copy(vy, ps.vy);
  copy(vz, ps.vz);
  copy(rho, ps.rho);
}

void SavedState::clear() {
  *this = SavedState{};
}

}  // namespace seiche::sph
