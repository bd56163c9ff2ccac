#include "sph/force_pass.hpp"

#include <algorithm>
#include <cmath>

#include "sph/diffusion/fourtakas.hpp"
#include "sph/diffusion/molteni_colagrossi.hpp"
#include "sph/viscosity/artificial.hpp"
#include "sph/viscosity/laminar.hpp"

namespace seiche::sph {

namespace {

// Sums of one particle's interactions, per unit neighbour mass (every particle has the same mass
// m, which multiplies the sums once at the end), and the largest c + |mu_ab| of its pairs (the
// acoustic step limit, with c the larger sound speed of the pair's fluid particles).
struct Accumulator {
  double ax = 0.0, ay = 0.0, az = 0.0, drho = 0.0, max_cmu = 0.0;
  Sym6 strain{};
  std::size_t pairs = 0;
};

// The per-pair physics of a fluid particle a with neighbour b, templated on the kernel only
// (the kernel is the profile-relevant choice; the other choices are uniform branches).
template <class K>
class FluidInteraction {
 public:
  FluidInteraction(const ForceModel& m, const K& k, const PassInput& in)
      : m_(m), k_(k), in_(in), support2_(k.support() * k.support()) {
    artificial_ = {m.viscosity.alpha, m.viscosity.beta};
    morris_ = {m.viscosity.nu};
    lo_shao_ = {m.viscosity.nu};
    molteni_ = {m.diffusion_coef};
    fourtakas_ = {m.diffusion_coef, m.rho0, m.eos_b, 1.0 / m.gamma, m.gravity};
  }

  // What the pair loop needs of particle a, loaded once.
  struct Self {
    std::size_t a;
    double x, y, z, vx, vy, vz, rho, pr, c;
  };

  Self self(std::size_t a) const {
    return {a,         in_.x[a],  in_.y[a],   in_.z[a],           in_.vx[a],
            in_.vy[a], in_.vz[a], in_.rho[a], in_.p_over_rho2[a], m_.eos.sound_speed(in_.rho[a])};
  }

  // Boundary neighbours b in [begin, end): their terms on a only (a boundary particle's density
  // rate comes from its own gather, boundary_pass).
  void boundary_range(const Self& s, std::uint32_t begin, std::uint32_t end,
                      Accumulator& acc) const {
    scan(s, begin, end, [&](std::size_t b, double dx, double dy, double dz, double r2) {
      boundary_pair(s, b, dx, dy, dz, r2, acc);
    });
  }

  // Fluid neighbours b in [begin, end), all after a: each pair once, its terms on a into `acc`
  // and the opposite ones (Newton's third law) straight into b's sums in `out`.
  void fluid_range(const Self& s, std::uint32_t begin, std::uint32_t end, Accumulator& acc,
                   const PassOutput& out) const {
    scan(s, begin, end, [&](std::size_t b, double dx, double dy, double dz, double r2) {
      fluid_pair(s, b, dx, dy, dz, r2, acc, out);
    });
  }

 private:
  // Calls pair(b, dx, dy, dz, r2) for the candidates b in [begin, end) within the support.
  template <class Pair>
  void scan(const Self& s, std::uint32_t begin, std::uint32_t end, Pair&& pair) const {
    for (std::uint32_t b = begin; b < end; ++b) {
      const double dx = s.x - in_.x[b], dy = s.y - in_.y[b], dz = s.z - in_.z[b];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < support2_) pair(b, dx, dy, dz, r2);
    }
  }

  // The terms common to both kinds of neighbour (continuity, pressure, viscosity), added on a to
  // `acc`; returns the pair's quantities for the terms on b.
  struct Common {
    double f, fx, fy, fz, dvx, dvy, dvz, drho, mu, coef, lam;  // lam: laminar factor (or 0)
  };
  Common common(const Self& s, std::size_t b, double dx, double dy, double dz, double r2,
                Accumulator& acc) const {
    Common c{};
    c.f = k_.f(std::sqrt(r2));
    c.fx = dx * c.f, c.fy = dy * c.f, c.fz = dz * c.f;  // grad_a W_ab
    c.dvx = s.vx - in_.vx[b], c.dvy = s.vy - in_.vy[b], c.dvz = s.vz - in_.vz[b];
    const double vdotr = c.dvx * dx + c.dvy * dy + c.dvz * dz;
    c.drho = c.dvx * c.fx + c.dvy * c.fy + c.dvz * c.fz;  // continuity, Monaghan 1992 eq. 2.9
    const double mu = m_.h * vdotr / (r2 + m_.eta2);
    c.mu = mu;
    c.coef = s.pr + in_.p_over_rho2[b];  // symmetric pressure gradient
    if (m_.viscosity.model == ViscosityModel::artificial) {
      if (mu < 0.0) {  // approaching pairs only: Pi_ab = 0 otherwise
        const double c_mean = 0.5 * (s.c + m_.eos.sound_speed(in_.rho[b]));
        c.coef += artificial_.pi(mu, c_mean, 0.5 * (s.rho + in_.rho[b]));
      }
    } else {
      const double ra = s.rho, rb = in_.rho[b], r2f = r2 * c.f, r2e = r2 + m_.eta2;
      c.lam = m_.viscosity.model == ViscosityModel::morris ? morris_.factor(1.0, ra, rb, r2f, r2e)
                                                           : lo_shao_.factor(1.0, ra, rb, r2f, r2e);
    }
    acc.drho += c.drho;
    acc.ax += c.lam * c.dvx - c.coef * c.fx;
    acc.ay += c.lam * c.dvy - c.coef * c.fy;
    acc.az += c.lam * c.dvz - c.coef * c.fz;
    acc.max_cmu = std::max(acc.max_cmu, s.c + std::abs(mu));
    return c;
  }

  void boundary_pair(const Self& s, std::size_t b, double dx, double dy, double dz, double r2,
                     Accumulator& acc) const {
    common(s, b, dx, dy, dz, r2, acc);
    ++acc.pairs;
  }

  // A fluid pair: the common terms on a, their opposites on b (grad_b W_ba = -grad_a W_ab, v_ba =
  // -v_ab; the continuity term is the same on both), then diffusion and SPS on both sides.
  void fluid_pair(const Self& s, std::size_t b, double dx, double dy, double dz, double r2,
                  Accumulator& acc, const PassOutput& out) const {
    const Common c = common(s, b, dx, dy, dz, r2, acc);
    acc.max_cmu = std::max(acc.max_cmu, m_.eos.sound_speed(in_.rho[b]) + std::abs(c.mu));
    double drho_b = c.drho;
    double bx = c.coef * c.fx - c.lam * c.dvx, by = c.coef * c.fy - c.lam * c.dvy,
           bz = c.coef * c.fz - c.lam * c.dvz;
    const double va = 1.0 / s.rho, vb = 1.0 / in_.rho[b];  // volumes per unit mass
    if (m_.diffusion == DiffusionModel::molteni_colagrossi) {
      acc.drho += molteni_.term(s.rho, in_.rho[b], c.f, vb);
      drho_b += molteni_.term(in_.rho[b], s.rho, c.f, va);
    } else if (m_.diffusion == DiffusionModel::fourtakas) {
      acc.drho +=
          fourtakas_.term(s.rho, in_.rho[b], fourtakas_.hydrostatic(-dx, -dy, -dz), c.f, vb);
      drho_b += fourtakas_.term(in_.rho[b], s.rho, fourtakas_.hydrostatic(dx, dy, dz), c.f, va);
    }
    if (in_.tau != nullptr) sps_pair(s.a, b, c, va, vb, acc, bx, by, bz, out);
    out.ax[b] += bx;
    out.ay[b] += by;
    out.az[b] += bz;
    out.drho[b] += drho_b;
    acc.pairs += 2;  // counted from both sides
  }

  // SPS: stress divergence (Dalrymple & Rogers 2006, eq. 11), antisymmetric in a, b, and the
  // strain rate, grad v ~ sum_b V_b (v_b - v_a) (x) grad_a W_ab (the same form on b with V_a).
  void sps_pair(std::size_t a, std::size_t b, const Common& c, double va, double vb,
                Accumulator& acc, double& bx, double& by, double& bz, const PassOutput& out) const {
    const Sym6& ta = in_.tau[a];
    const Sym6& tb = in_.tau[b];
    Sym6 t;
    for (int k = 0; k < 6; ++k) t[k] = ta[k] * va * va + tb[k] * vb * vb;
    const double sx = t[0] * c.fx + t[1] * c.fy + t[2] * c.fz;
    const double sy = t[1] * c.fx + t[3] * c.fy + t[4] * c.fz;
    const double sz = t[2] * c.fx + t[4] * c.fy + t[5] * c.fz;
    acc.ax += sx, acc.ay += sy, acc.az += sz;
    bx -= sx, by -= sy, bz -= sz;
    const double ux = -c.dvx, uy = -c.dvy, uz = -c.dvz;  // v_b - v_a
    const Sym6 g = {ux * c.fx, 0.5 * (ux * c.fy + uy * c.fx), 0.5 * (ux * c.fz + uz * c.fx),
                    uy * c.fy, 0.5 * (uy * c.fz + uz * c.fy), uz * c.fz};
    for (int k = 0; k < 6; ++k) {
      acc.strain[k] += vb * g[k];
      out.strain[b][k] += va * g[k];
    }
  }

  const ForceModel& m_;
  const K& k_;
  const PassInput& in_;
  double support2_;
  ArtificialViscosity artificial_;
  MorrisViscosity morris_;
  LoShaoViscosity lo_shao_;
  MolteniColagrossiDiffusion molteni_;
  FourtakasDiffusion fourtakas_;
};

// Dynamic boundary particle a: continuity from its fluid neighbours in [begin, end) (Crespo et al.
// 2007, eq. 3).
template <class K>
double boundary_density_rate(const K& k, double support2, const PassInput& in, std::size_t a,
                             std::uint32_t begin, std::uint32_t end) {
  double drho = 0.0;
  for (std::uint32_t b = begin; b < end; ++b) {
    const double dx = in.x[a] - in.x[b], dy = in.y[a] - in.y[b], dz = in.z[a] - in.z[b];
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= support2) continue;
    const double f = k.f(std::sqrt(r2));
    drho +=
        f * ((in.vx[a] - in.vx[b]) * dx + (in.vy[a] - in.vy[b]) * dy + (in.vz[a] - in.vz[b]) * dz);
  }
  return in.mass * drho;
}

template <class K>
void boundary_pass(const K& k, const Grids& grids, const PassInput& in, const PassOutput& out) {
  const double support2 = k.support() * k.support();
  const auto nb = static_cast<std::ptrdiff_t>(in.nb);
#pragma omp for schedule(static) nowait
  for (std::ptrdiff_t ia = 0; ia < nb; ++ia) {
    const auto a = static_cast<std::size_t>(ia);
    double drho = 0.0;
    for_each_fluid_range(grids, in.x[a], in.y[a], in.z[a], [&](auto b, auto e) {
      drho += boundary_density_rate(k, support2, in, a, b, e);
    });
    out.ax[a] = out.ay[a] = out.az[a] = 0.0;
    out.drho[a] = drho;
  }
}

// The fluid particles in blocks of S x S rows of cells (S = the grid's reach in cells): block
// (bz, by) holds the cell rows iz in [bz S, bz S + S), iy in [by S, by S + S), as S contiguous
// index ranges (cells are ordered x fastest, then y, then z). A particle's fluid neighbours after
// it lie in its block's z slab or the next, and within one block of its y row: a block writes
// only to blocks (bz..bz+1, by-1..by+1). Blocks of one colour (bz mod 2, by mod 3) therefore
// write to disjoint particles and run in parallel without atomics, and every particle receives
// its sums in an order fixed by the colours, not by the threads (results independent of the
// thread count). 2D (ny = 1): two colours.
class FluidBlocks {
 public:
  explicit FluidBlocks(const CellGrid& g)
      : g_(g), s_(g.span()), nx_(g.cells_along(0)), ny_(g.cells_along(1)), nz_(g.cells_along(2)) {
    bz_ = (nz_ + s_ - 1) / s_;
    by_ = (ny_ + s_ - 1) / s_;
  }
  static constexpr int colours = 6;
  // Blocks of colour c (0..5), as indices for block_ranges().
  int count(int c) const { return ((bz_ - c / 3 + 1) / 2) * ((by_ - c % 3 + 2) / 3); }
  // Calls f(begin, end) (grid-relative sorted indices) for the k-th block of colour c.
  template <class F>
  void for_each_range(int c, int k, F&& f) const {
    const int per_row = (by_ - c % 3 + 2) / 3;
    const int bz = c / 3 + 2 * (k / per_row), by = c % 3 + 3 * (k % per_row);
    const int y0 = by * s_, y1 = std::min(ny_, y0 + s_);
    for (int iz = bz * s_; iz < std::min(nz_, bz * s_ + s_); ++iz) {
      const std::size_t row = static_cast<std::size_t>(iz) * ny_;
      const std::uint32_t begin = g_.cell_starts()[(row + y0) * nx_];
      const std::uint32_t end = g_.cell_starts()[(row + y1) * nx_];
      if (begin < end) f(begin, end);
    }
  }

 private:
  const CellGrid& g_;
  int s_, nx_, ny_, nz_, bz_ = 0, by_ = 0;
};

// Fluid particle a: its pairs with the fluid particles after it (both sides) and with boundary
// particles (its side), then its own sums added to what earlier particles gave it.
template <class K>
void fluid_particle(const FluidInteraction<K>& fluid, const Grids& grids, const PassOutput& out,
                    std::size_t a, double& max_cmu, std::size_t& pairs) {
  Accumulator acc;
  const auto self = fluid.self(a);
  const auto first = static_cast<std::uint32_t>(a + 1);
  for_each_fluid_range(grids, self.x, self.y, self.z, [&](std::uint32_t b, std::uint32_t e) {
    if (e > first) fluid.fluid_range(self, std::max(b, first), e, acc, out);
  });
  grids.boundary.for_each_candidate_range(
      self.x, self.y, self.z, [&](auto b, auto e) { fluid.boundary_range(self, b, e, acc); });
  out.ax[a] += acc.ax;
  out.ay[a] += acc.ay;
  out.az[a] += acc.az;
  out.drho[a] += acc.drho;
  if (out.strain != nullptr) {
    for (int c = 0; c < 6; ++c) out.strain[a][c] += acc.strain[c];
  }
  max_cmu = std::max(max_cmu, acc.max_cmu);
  pairs += acc.pairs;
}

// The sums of fluid particle a per unit mass to rates: times m, plus gravity; its force limit.
void finish_fluid_particle(const ForceModel& m, const PassInput& in, const PassOutput& out,
                           std::size_t a, double& min_af, double& max_c) {
  const double mass = in.mass;
  out.ax[a] = mass * out.ax[a] + m.gravity.x();
  out.ay[a] = m.dim == 2 ? 0.0 : mass * out.ay[a] + m.gravity.y();
  out.az[a] = mass * out.az[a] + m.gravity.z();
  out.drho[a] *= mass;
  if (out.strain != nullptr) {
    for (int c = 0; c < 6; ++c) out.strain[a][c] *= mass;
  }
  const double a2 = out.ax[a] * out.ax[a] + out.ay[a] * out.ay[a] + out.az[a] * out.az[a];
  min_af = std::min(min_af, std::sqrt(m.h / std::sqrt(std::max(a2, 1e-300))));
  max_c = std::max(max_c, m.eos.sound_speed(in.rho[a]));
}

void clear_fluid(const PassInput& in, const PassOutput& out) {
  const auto n = static_cast<std::ptrdiff_t>(in.n);
#pragma omp for schedule(static)
  for (std::ptrdiff_t ia = static_cast<std::ptrdiff_t>(in.nb); ia < n; ++ia) {
    out.ax[ia] = out.ay[ia] = out.az[ia] = out.drho[ia] = 0.0;
    if (out.strain != nullptr) out.strain[ia] = Sym6{};
  }
}

// Step limits (Monaghan & Kos 1999): dt_f = min_a sqrt(h / |a_a|) and dt_cv = min_a h / (c_a +
// max_b |mu_ab|) = h / max over pairs and particles of (c + |mu|).
template <class K>
PassLimits run_pass(const ForceModel& m, const K& k, const Grids& grids, const PassInput& in,
                    const PassOutput& out) {
  const FluidInteraction<K> fluid(m, k, in);
  const FluidBlocks blocks(grids.fluid);
  double min_af = 1e300, max_cmu = 0.0;
  std::size_t pairs = 0;
  const auto n = static_cast<std::ptrdiff_t>(in.n);
  const auto nb = static_cast<std::ptrdiff_t>(in.nb);
  const auto offset = static_cast<std::size_t>(in.nb);
#pragma omp parallel reduction(min : min_af) reduction(max : max_cmu) reduction(+ : pairs)
  {
    boundary_pass(k, grids, in, out);
    clear_fluid(in, out);  // (its barrier also ends the boundary pass's writes of out)
    for (int c = 0; c < FluidBlocks::colours; ++c) {
      // Dynamic: blocks differ in size (free surface, walls) and a core may be shared.
#pragma omp for schedule(dynamic, 1)
      for (int b = 0; b < blocks.count(c); ++b) {
        blocks.for_each_range(c, b, [&](std::uint32_t begin, std::uint32_t end) {
          for (std::size_t a = begin + offset; a < end + offset; ++a) {
            fluid_particle(fluid, grids, out, a, max_cmu, pairs);
          }
        });
      }
    }
#pragma omp for schedule(static)
    for (std::ptrdiff_t ia = nb; ia < n; ++ia) {
      finish_fluid_particle(m, in, out, static_cast<std::size_t>(ia), min_af, max_cmu);
    }
  }
  return {min_af, max_cmu > 0.0 ? m.h / max_cmu : 1e300, pairs};
}

}  // namespace

ForceModel make_force_model(const FluidParams& p) {
  ForceModel m(make_kernel(p.kernel, p.dim, p.h));
  m.dim = p.dim;
  m.h = p.h;
  m.eta2 = 0.01 * p.h * p.h;
  m.gravity = p.gravity;
  m.rho0 = p.rho0;
  m.eos_b = p.eos_b();
  m.gamma = p.gamma;
  m.eos = {p.rho0, p.c0, p.gamma};
  m.viscosity = p.viscosity;
  m.diffusion = p.diffusion.model;
  m.diffusion_coef = 2.0 * p.diffusion.delta * p.h * p.c0;
  m.sps_delta = p.dp;
  return m;
}

PassLimits compute_forces(const ForceModel& model, const Grids& grids, const PassInput& in,
                          const PassOutput& out) {
  return std::visit([&](const auto& k) { return run_pass(model, k, grids, in, out); },
                    model.kernel);
}

}  // namespace seiche::sph
