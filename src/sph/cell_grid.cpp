#include "sph/cell_grid.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace seiche::sph {

namespace {

// Index of the first particle with a non-finite coordinate (called only once one is known).
std::size_t first_non_finite(std::span<const double> x, std::span<const double> y,
                             std::span<const double> z, bool use_y) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(z[i]) || (use_y && !std::isfinite(y[i]))) return i;
  }
  return x.size();
}

// The one message for a blown-up position (docs/architecture.md "Errors": what, where, what to do).
[[noreturn]] void throw_non_finite(std::size_t i, double x, double y, double z) {
  std::ostringstream os;
  os << "neighbour search: particle at index " << i << " has a non-finite position (" << x << ", "
     << y << ", " << z << "); the particle field blew up (reduce the time step or CFL number)";
  throw core::NumericalError(os.str());
}

}  // namespace

// Cells of size support / cells_per_support, enlarged by kMargin (see the header on exactness).
CellGrid::CellGrid(int dim, double support, int cells_per_support)
    : dim_(dim), support_(support), span_(cells_per_support) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("CellGrid: dim must be 2 or 3");
  if (!(support > 0.0) || !std::isfinite(support)) {
    throw std::invalid_argument("CellGrid: support must be positive and finite");
  }
  if (cells_per_support != 1 && cells_per_support != 2) {
    throw std::invalid_argument("CellGrid: cells_per_support must be 1 or 2");
  }
  cell_size_ = support / cells_per_support * (1.0 + kMargin);
  inv_cell_ = 1.0 / cell_size_;
  reach_ = support * (1.0 + kMargin) * inv_cell_;
}

// Bounding box by min/max reductions (exact, so independent of the order); a running sum of v*0
// turns NaN as soon as any coordinate is NaN or Inf. Serial but vectorised, like the rest of
// bin(): the whole bin costs ~8 ns per particle on one core (~0.5% of a neighbour pass), and an
// OpenMP region here measured 10-20x slower than serial whenever the other core was busy (the
// worker waits for a time slice), against a best-case gain of ~0.4 ms at 170k particles.
void CellGrid::find_bounds(std::span<const double> x, std::span<const double> y,
                           std::span<const double> z, double hi[3]) {
  const bool use_y = dim_ == 3;
  const auto n = static_cast<std::int64_t>(x.size());
  constexpr double big = std::numeric_limits<double>::max();
  double l0 = big, l1 = use_y ? big : 0.0, l2 = big;
  double h0 = -big, h1 = use_y ? -big : 0.0, h2 = -big;
  double poison = 0.0;
#pragma omp simd reduction(min : l0, l1, l2) reduction(max : h0, h1, h2) reduction(+ : poison)
  for (std::int64_t i = 0; i < n; ++i) {
    const double yi = use_y ? y[i] : 0.0;
    l0 = std::min(l0, x[i]), h0 = std::max(h0, x[i]);
    l1 = std::min(l1, yi), h1 = std::max(h1, yi);
    l2 = std::min(l2, z[i]), h2 = std::max(h2, z[i]);
    poison += x[i] * 0.0 + yi * 0.0 + z[i] * 0.0;
  }
  if (!std::isfinite(poison)) {
    const std::size_t i = first_non_finite(x, y, z, use_y);
    throw_non_finite(i, x[i], use_y ? y[i] : 0.0, z[i]);
  }
  lo_ = Vec3(l0, l1, l2);
  hi[0] = h0, hi[1] = h1, hi[2] = h2;
}

// Cells per axis n_a = floor((hi_a - lo_a) / cell) + 1 (the same expression as the binning, so
// every particle lands in [0, n_a - 1]); cells enlarged uniformly while the count exceeds
// max(4 N, kMinCellCap) or kMaxCellsPerAxis on an axis.
void CellGrid::size_cells(std::size_t n, const double hi[3]) {
  const std::size_t cap = std::min(std::max(4 * n, kMinCellCap), kMaxCells);
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(hi[a] - lo_[a])) {
      throw core::NumericalError("neighbour search: the particle cloud's extent overflows");
    }
  }
  cell_size_ = support_ / span_ * (1.0 + kMargin);
  coarsened_ = false;
  for (int attempt = 0;; ++attempt) {
    inv_cell_ = 1.0 / cell_size_;
    double total = 1.0;
    double worst_axis = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double u = (a == 1 && dim_ == 2) ? 0.0 : (hi[a] - lo_[a]) * inv_cell_;
      worst_axis = std::max(worst_axis, u + 1.0);
      total *= std::floor(u) + 1.0;
    }
    if (total <= static_cast<double>(cap) && worst_axis <= kMaxCellsPerAxis) break;
    const double grow = std::max(std::pow(total / static_cast<double>(cap), 1.0 / dim_),
                                 worst_axis / kMaxCellsPerAxis);
    cell_size_ *= std::max(grow, 1.0) * (1.0 + 1e-3 * (attempt + 1));
    coarsened_ = true;
  }
  for (int a = 0; a < 3; ++a) {
    const double u = (a == 1 && dim_ == 2) ? 0.0 : (hi[a] - lo_[a]) * inv_cell_;
    n_[a] = static_cast<int>(u) + 1;
  }
  reach_ = support_ * (1.0 + kMargin) * inv_cell_;
}

// Linear cell index (iz * ny + iy) * nx + ix of every particle; truncation is floor here since
// every coordinate is >= lo.
void CellGrid::assign_cells(std::span<const double> x, std::span<const double> y,
                            std::span<const double> z) {
  const auto n = static_cast<std::int64_t>(x.size());
  const bool use_y = dim_ == 3;
  const double lx = lo_[0], ly = lo_[1], lz = lo_[2], inv = inv_cell_;
  const std::uint32_t nx = n_[0], ny = n_[1];
  std::uint32_t* cell = cell_of_.data();
#pragma omp simd
  for (std::int64_t i = 0; i < n; ++i) {
    const auto ix = static_cast<std::uint32_t>((x[i] - lx) * inv);
    const auto iy = use_y ? static_cast<std::uint32_t>((y[i] - ly) * inv) : 0u;
    const auto iz = static_cast<std::uint32_t>((z[i] - lz) * inv);
    cell[i] = (iz * ny + iy) * nx + ix;
  }
}

// Stable counting sort (Cormen et al., "Introduction to Algorithms", 8.2): histogram, exclusive
// prefix sum, scatter in input order; then cell_of_ is rewritten in sorted order.
void CellGrid::counting_sort(std::size_t n) {
  const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Scatter with cell_start_[c] as the cursor; afterwards it holds the end of cell c.
  for (std::size_t i = 0; i < n; ++i)
    order_[cell_start_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  std::copy_backward(cell_start_.begin(), cell_start_.end() - 1, cell_start_.end());
  cell_start_[0] = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      cell_of_[k] = static_cast<std::uint32_t>(c);
    }
  }
}

// Cell-linked list build (Monaghan & Lattanzio 1985): bounds, cell sizes, cell of each particle,
// stable counting sort by cell.
void CellGrid::bin(std::span<const double> x, std::span<const double> y,
                   std::span<const double> z) {
  const std::size_t n = x.size();
  if (z.size() != n || (dim_ == 3 && y.size() != n) || (dim_ == 2 && !y.empty() && y.size() != n)) {
    throw std::invalid_argument("CellGrid::bin: coordinate arrays differ in size");
  }
  if (n >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("CellGrid::bin: at most 2^32 - 1 particles");
  }
  order_.resize(n);
  cell_of_.resize(n);
  if (n == 0) {
    lo_ = Vec3::Zero();
    n_[0] = n_[1] = n_[2] = 0;
    cell_start_.assign(1, 0);
    return;
  }
  double hi[3];
  find_bounds(x, y, z, hi);
  size_cells(n, hi);
  assign_cells(x, y, z);
  counting_sort(n);
}

}  // namespace seiche::sph
