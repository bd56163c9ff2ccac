#include "geometry/proximity.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/error.hpp"
#include "core/stop_signal.hpp"

namespace seiche::geometry {

namespace {

using Cell = std::array<std::int64_t, 3>;

struct CellHash {
  std::size_t operator()(const Cell& c) const {
    // Teschner et al. (2003) spatial hash: XOR of the cell indices times large primes.
    return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
  }
};

// Points bucketed by cubic cells of edge `cell`; finds stored points within that distance.
class PointHash {
 public:
  explicit PointHash(double cell) : cell_(cell) {}

  void insert(const Vec3& p) {
    buckets_[cell_of(p)].push_back(points_.size());
    points_.push_back(p);
  }

  // Whether a stored point lies closer than the cell size to p.
  bool any_closer(const Vec3& p) const {
    const Cell c = cell_of(p);
    const double r2 = cell_ * cell_;
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = buckets_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == buckets_.end()) continue;
          for (std::size_t i : it->second) {
            if ((points_[i] - p).squaredNorm() < r2) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  Cell cell_of(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_)),
            static_cast<std::int64_t>(std::floor(p.z() / cell_))};
  }

  double cell_;
  std::vector<Vec3> points_;
  std::unordered_map<Cell, std::vector<std::size_t>, CellHash> buckets_;
};

// Points between two stop points (SIGTERM during a long set-up; core/stop_signal.hpp).
constexpr std::size_t kStopChunk = 1 << 16;

void check_tolerance(double tolerance) {
  if (!std::isfinite(tolerance) || tolerance <= 0.0) {
    throw core::InputError(fmt::format("proximity tolerance must be positive, not {}", tolerance));
  }
}

}  // namespace

std::vector<Vec3> remove_near(std::vector<Vec3> points, const std::vector<Vec3>& walls,
                              double tolerance) {
  check_tolerance(tolerance);
  PointHash hash(tolerance);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (i % kStopChunk == 0) core::stop_point();
    hash.insert(walls[i]);
  }
  std::size_t tested = 0;
  std::erase_if(points, [&](const Vec3& p) {
    if (tested++ % kStopChunk == 0) core::stop_point();
    return hash.any_closer(p);
  });
  return points;
}

std::vector<std::size_t> distinct_points(const std::vector<Vec3>& points, double tolerance) {
  check_tolerance(tolerance);
  PointHash hash(tolerance);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i % kStopChunk == 0) core::stop_point();
    if (hash.any_closer(points[i])) continue;
    hash.insert(points[i]);
    kept.push_back(i);
  }
  return kept;
}

std::vector<Vec3> remove_duplicates(std::vector<Vec3> points, double tolerance) {
  std::vector<Vec3> kept;
  for (std::size_t i : distinct_points(points, tolerance)) kept.push_back(points[i]);
  return kept;
}

}  // namespace seiche::geometry
