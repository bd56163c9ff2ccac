// CellGrid against an O(N^2) reference (docs/architecture.md "Tests": the slow oracle of the
// fast one): for every query point, the particles within the support found through the candidate
// ranges (pruned and full-block variants) must be exactly the brute-force set, with no particle
// reported twice; order() must be a stable permutation into cell order.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "sph/cell_grid.hpp"

namespace {

using seiche::sph::CellGrid;

struct Cloud {
  std::vector<double> x, y, z;
  void add(double px, double py, double pz) { x.push_back(px), y.push_back(py), z.push_back(pz); }
  std::size_t size() const { return x.size(); }
};

// Squared distance as the solver computes it (y ignored in 2D).
double dist2(int dim, double ax, double ay, double az, double bx, double by, double bz) {
  const double dx = ax - bx, dy = dim == 3 ? ay - by : 0.0, dz = az - bz;
  return dx * dx + dy * dy + dz * dz;
}

// Reference: indices (original numbering) with |r - q| <= support, by brute force.
std::vector<std::uint32_t> brute_force(int dim, const Cloud& c, double s, double qx, double qy,
                                       double qz) {
  std::vector<std::uint32_t> out;
  for (std::size_t j = 0; j < c.size(); ++j) {
    if (dist2(dim, c.x[j], c.y[j], c.z[j], qx, qy, qz) <= s * s) {
      out.push_back(static_cast<std::uint32_t>(j));
    }
  }
  return out;
}

// Candidates within the support through the grid (mapped back to original indices), sorted;
// `dupes` counts sorted indices reported more than once.
template <bool kBox>
std::vector<std::uint32_t> via_grid(const CellGrid& g, const Cloud& sorted, double s, double qx,
                                    double qy, double qz, int& dupes) {
  std::vector<std::uint32_t> seen;
  std::vector<std::uint32_t> out;
  auto take = [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t k = b; k < e; ++k) {
      seen.push_back(k);
      if (dist2(g.dim(), sorted.x[k], sorted.y[k], sorted.z[k], qx, qy, qz) <= s * s) {
        out.push_back(g.order()[k]);
      }
    }
  };
  if constexpr (kBox) {
    g.for_each_candidate_range_box(qx, qy, qz, take);
  } else {
    g.for_each_candidate_range(qx, qy, qz, take);
  }
  std::sort(seen.begin(), seen.end());
  dupes += static_cast<int>(seen.end() - std::unique(seen.begin(), seen.end()));
  std::sort(out.begin(), out.end());
  return out;
}

// The cloud permuted by order(): new[k] = old[order[k]], as the solver does.
Cloud permuted(const Cloud& c, std::span<const std::uint32_t> order) {
  Cloud p;
  for (const std::uint32_t i : order) p.add(c.x[i], c.y[i], c.z[i]);
  return p;
}

// Bins `c` and compares grid and brute-force neighbour sets at every particle and every extra
// query point; returns the number of query points that disagree.
int mismatches(int dim, int cps, double s, const Cloud& c, const Cloud& queries = {}) {
  CellGrid g(dim, s, cps);
  g.bin(c.x, c.y, c.z);
  const Cloud sorted = permuted(c, g.order());
  int bad = 0;
  int dupes = 0;
  auto check = [&](double qx, double qy, double qz) {
    const auto ref = brute_force(dim, c, s, qx, qy, qz);
    const bool ok = via_grid<false>(g, sorted, s, qx, qy, qz, dupes) == ref &&
                    via_grid<true>(g, sorted, s, qx, qy, qz, dupes) == ref;
    if (!ok && bad++ == 0) {
      ADD_FAILURE() << "neighbour sets differ at (" << qx << ", " << qy << ", " << qz << ")";
    }
  };
  for (std::size_t i = 0; i < c.size(); ++i) check(c.x[i], c.y[i], c.z[i]);
  for (std::size_t i = 0; i < queries.size(); ++i) check(queries.x[i], queries.y[i], queries.z[i]);
  EXPECT_EQ(dupes, 0) << "a sorted index was reported in two ranges";
  return bad;
}

Cloud random_cloud(std::size_t n, double lo, double hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) c.add(u(rng), u(rng), u(rng));
  return c;
}

class CellGridTest : public ::testing::TestWithParam<std::tuple<int, int>> {
 protected:
  int dim() const { return std::get<0>(GetParam()); }
  int cps() const { return std::get<1>(GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(DimAndCells, CellGridTest,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values(1, 2)),
                         [](const auto& info) {
                           return std::to_string(std::get<0>(info.param)) + "D_cps" +
                                  std::to_string(std::get<1>(info.param));
                         });

// Random cloud in a unit box, support 0.1 (about 4 / 30 neighbours in 2D / 3D at N = 1500).
TEST_P(CellGridTest, RandomCloudMatchesBruteForce) {
  EXPECT_EQ(mismatches(dim(), cps(), 0.1, random_cloud(1500, 0.0, 1.0, 7)), 0);
}

// Random cloud with a non-trivial origin and denser packing.
TEST_P(CellGridTest, DenseShiftedCloudMatchesBruteForce) {
  EXPECT_EQ(mismatches(dim(), cps(), 0.05, random_cloud(2000, -3.3, -3.0, 11)), 0);
}

// Lattices whose spacing divides the support: many pairs at exactly the support distance, and
// points exactly on cell boundaries and on the bounding-box faces (extent a multiple of the
// cell). The grid promises distance <= support, so the reference uses <=.
TEST_P(CellGridTest, LatticeOnCellEdgesMatchesBruteForce) {
  const double s = 0.25;
  for (const double spacing : {s / 2, s / 4, s / 3}) {
    Cloud c;
    const int n = static_cast<int>(std::lround(1.0 / spacing));
    const int ny = dim() == 3 ? n : 0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= ny; ++j)
        for (int k = 0; k <= n; ++k) c.add(i * spacing, j * spacing, k * spacing);
    EXPECT_EQ(mismatches(dim(), cps(), s, c), 0) << "spacing " << spacing;
  }
}

// Points exactly on the grid's own cell boundaries (origin + k * cell_size()) and one ulp either
// side, and on the faces of the bounding box.
TEST_P(CellGridTest, PointsOnGridBoundariesMatchBruteForce) {
  const double s = 0.1;
  const double cell = CellGrid(dim(), s, cps()).cell_size();
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> pick(0, 8);
  std::uniform_int_distribution<int> side(-1, 1);
  Cloud c;
  c.add(0.0, 0.0, 0.0);  // fixes the origin at 0
  auto coord = [&] {
    const double v = pick(rng) * cell;
    const int sd = side(rng);
    return sd == 0 || v == 0.0 ? v : std::nextafter(v, sd * 1e9);
  };
  for (int i = 0; i < 600; ++i) c.add(coord(), coord(), coord());
  c.add(8 * cell, 8 * cell, 8 * cell);  // a face exactly on a cell boundary
  EXPECT_EQ(mismatches(dim(), cps(), s, c), 0);
}

// One particle: it is its own neighbour, and far points see nothing.
TEST_P(CellGridTest, SingleParticle) {
  Cloud c;
  c.add(0.3, -0.2, 5.0);
  Cloud q;
  q.add(0.3 + 0.099, -0.2, 5.0);
  q.add(0.3, -0.2, 5.0 - 0.1);
  q.add(0.3 + 0.2, -0.2, 5.0);
  q.add(-1e300, 1e300, 1e300);
  EXPECT_EQ(mismatches(dim(), cps(), 0.1, c, q), 0);
}

// A dense cluster plus far outliers: the grid must stay exact and bounded in memory (coarsened
// cells: the box would need ~1e24 cells at the nominal size).
TEST_P(CellGridTest, ClusterWithFarOutliers) {
  Cloud c = random_cloud(800, 0.0, 0.2, 3);
  c.add(1e6, 1e6, 1e6);
  c.add(-1e6, 0.0, 1e6);
  c.add(1e6 + 0.05, 1e6, 1e6);
  EXPECT_EQ(mismatches(dim(), cps(), 0.05, c), 0);
  CellGrid g(dim(), 0.05, cps());
  g.bin(c.x, c.y, c.z);
  EXPECT_TRUE(g.coarsened());
  EXPECT_LE(g.cell_count(), std::max<std::size_t>(4 * c.size(), CellGrid::kMinCellCap));
}

// Query points outside the binned box (clipped ranges), including far and huge coordinates.
TEST_P(CellGridTest, QueriesOutsideTheBox) {
  const Cloud c = random_cloud(1000, 0.0, 1.0, 13);
  Cloud q = random_cloud(500, -0.3, 1.3, 17);
  q.add(1.05, 0.5, 0.5);
  q.add(-0.08, -0.08, -0.08);
  q.add(1e300, -1e300, 0.5);
  q.add(-std::numeric_limits<double>::infinity(), 0.5, 0.5);
  EXPECT_EQ(mismatches(dim(), cps(), 0.1, c, q), 0);
}

// A NaN query point gets no ranges.
TEST_P(CellGridTest, NanQueryGetsNothing) {
  const Cloud c = random_cloud(100, 0.0, 1.0, 19);
  CellGrid g(dim(), 0.2, cps());
  g.bin(c.x, c.y, c.z);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int calls = 0;
  g.for_each_candidate_range(nan, 0.5, 0.5, [&](auto, auto) { ++calls; });
  g.for_each_candidate_range(0.5, 0.5, nan, [&](auto, auto) { ++calls; });
  g.for_each_candidate_range_box(nan, 0.5, 0.5, [&](auto, auto) { ++calls; });
  EXPECT_EQ(calls, 0);
}

// order() is a permutation into nondecreasing cells, stable (equal cells keep input order), and
// cell_of / cell_starts agree with it; binning the sorted cloud again gives the identity.
TEST_P(CellGridTest, OrderIsStablePermutation) {
  Cloud c = random_cloud(3000, 0.0, 1.0, 23);
  CellGrid g(dim(), 0.1, cps());
  g.bin(c.x, c.y, c.z);
  const auto order = g.order();
  ASSERT_EQ(order.size(), c.size());
  std::vector<std::uint32_t> sorted(order.begin(), order.end());
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
  for (std::size_t k = 1; k < order.size(); ++k) {
    ASSERT_LE(g.cell_of(k - 1), g.cell_of(k));
    if (g.cell_of(k - 1) == g.cell_of(k)) {
      ASSERT_LT(order[k - 1], order[k]) << "not stable";
    }
  }
  const auto starts = g.cell_starts();
  for (std::size_t k = 0; k < order.size(); ++k) {
    ASSERT_LE(starts[g.cell_of(k)], k);
    ASSERT_GT(starts[g.cell_of(k) + 1], k);
  }
  const Cloud p = permuted(c, order);
  g.bin(p.x, p.y, p.z);
  for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(g.order()[k], k);
}

// Same order with 1 and 2 threads (docs/architecture.md), and no reallocation on a second bin().
TEST_P(CellGridTest, DeterministicAndAllocationFree) {
  const Cloud c = random_cloud(20000, 0.0, 1.0, 29);
  const int threads = omp_get_max_threads();
  CellGrid g1(dim(), 0.05, cps());
  CellGrid g2(dim(), 0.05, cps());
  omp_set_num_threads(1);
  g1.bin(c.x, c.y, c.z);
  omp_set_num_threads(2);
  g2.bin(c.x, c.y, c.z);
  omp_set_num_threads(threads);
  EXPECT_TRUE(std::equal(g1.order().begin(), g1.order().end(), g2.order().begin()));
  const auto* order_data = g1.order().data();
  const auto* start_data = g1.cell_starts().data();
  g1.bin(c.x, c.y, c.z);
  EXPECT_EQ(g1.order().data(), order_data);
  EXPECT_EQ(g1.cell_starts().data(), start_data);
}

// The pruned ranges scan no more candidates than the full block.
TEST_P(CellGridTest, PrunedScansNoMoreThanBox) {
  const Cloud c = random_cloud(4000, 0.0, 1.0, 31);
  CellGrid g(dim(), 0.08, cps());
  g.bin(c.x, c.y, c.z);
  std::size_t pruned = 0, box = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    g.for_each_candidate_range(c.x[i], c.y[i], c.z[i], [&](auto b, auto e) { pruned += e - b; });
    g.for_each_candidate_range_box(c.x[i], c.y[i], c.z[i], [&](auto b, auto e) { box += e - b; });
  }
  EXPECT_LE(pruned, box);
  EXPECT_GT(pruned, 0u);
}

// Empty input: nothing binned, no ranges.
TEST_P(CellGridTest, EmptyCloud) {
  CellGrid g(dim(), 0.1, cps());
  const std::vector<double> none;
  g.bin(none, none, none);
  EXPECT_TRUE(g.order().empty());
  int calls = 0;
  g.for_each_candidate_range(0.0, 0.0, 0.0, [&](auto, auto) { ++calls; });
  g.for_each_candidate_range_box(0.0, 0.0, 0.0, [&](auto, auto) { ++calls; });
  EXPECT_EQ(calls, 0);
}

// A NaN or Inf coordinate is a NumericalError that names the particle index.
TEST_P(CellGridTest, NonFinitePositionIsAClearError) {
  Cloud c = random_cloud(50, 0.0, 1.0, 37);
  c.z[17] = std::numeric_limits<double>::quiet_NaN();
  CellGrid g(dim(), 0.1, cps());
  try {
    g.bin(c.x, c.y, c.z);
    FAIL() << "no error for a NaN position";
  } catch (const seiche::core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("index 17"), std::string::npos) << e.what();
  }
  c.z[17] = 0.5;
  c.x[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(g.bin(c.x, c.y, c.z), seiche::core::NumericalError);
}

// Bad parameters are refused.
TEST(CellGridParams, InvalidArgumentsThrow) {
  EXPECT_THROW(CellGrid(1, 0.1, 1), std::invalid_argument);
  EXPECT_THROW(CellGrid(3, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(CellGrid(3, 0.1, 3), std::invalid_argument);
  CellGrid g(3, 0.1, 1);
  const std::vector<double> a(3, 0.0), b(2, 0.0);
  EXPECT_THROW(g.bin(a, a, b), std::invalid_argument);
}

}  // namespace

namespace {

// In 2D the y coordinates are not read: an empty y gives the same order as any y.
TEST(CellGrid2D, EmptyYIsAccepted) {
  const Cloud c = random_cloud(500, 0.0, 1.0, 41);
  CellGrid with_y(2, 0.1, 2);
  CellGrid without_y(2, 0.1, 2);
  with_y.bin(c.x, c.y, c.z);
  without_y.bin(c.x, std::span<const double>{}, c.z);
  EXPECT_TRUE(std::equal(with_y.order().begin(), with_y.order().end(), without_y.order().begin(),
                         without_y.order().end()));
}

}  // namespace
