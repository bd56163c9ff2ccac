#include "sph/read_params.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sph/registry.hpp"

namespace seiche::sph {

namespace {

using config::TableView;

ViscosityParams read_viscosity(const TableView& t) {
  ViscosityParams v;
  v.model = viscosity_models().value(t.string("model"));  // names checked by the schema
  v.alpha = t.real("alpha");
  v.beta = t.real("beta");
  v.nu = t.real("nu");
  v.turbulence = turbulence_models().value(t.string("turbulence"));
  v.smagorinsky = t.real("smagorinsky");
  v.blin = t.real("blin");
  if (v.turbulence == Turbulence::sps && v.model == ViscosityModel::artificial) {
    t.fail("turbulence", "SPS turbulence needs a laminar viscosity model (morris or lo_shao)");
  }
  return v;
}

DiffusionParams read_diffusion(const TableView& t) {
  DiffusionParams d;
  d.model = diffusion_models().value(t.string("model"));
  d.delta = t.real("delta");
  return d;
}

TimeParams read_time(const TableView& t) {
  TimeParams p;
  p.integrator = integrators().value(t.string("integrator"));  // the schema checked the name
  p.cfl = t.real("cfl");
  if (t.has("dt_fixed")) p.dt_fixed = t.real("dt_fixed");
  p.verlet_steps = static_cast<int>(t.integer("verlet_steps"));
  return p;
}

void read_domain(const TableView& root, FluidParams& p) {
  const TableView d = root.table("domain");
  p.dim = static_cast<int>(d.integer("dimensions"));
  p.domain_min = d.vec3("min");
  p.domain_max = d.vec3("max");
  for (int a = 0; a < 3; ++a) {
    if (p.dim == 2 && a == 1) continue;
    if (!(p.domain_max[a] > p.domain_min[a])) {
      d.fail("max", fmt::format("must exceed min in every axis (axis {}: {} <= {})", "xyz"[a],
                                p.domain_max[a], p.domain_min[a]));
    }
  }
}

void resolve_sound_speed(const TableView& f, FluidParams& p) {
  const double g = p.gravity.norm();
  if (f.has("c0")) {
    p.c0 = f.real("c0");
    return;
  }
  if (!(p.h_swl > 0.0) || !(g > 0.0)) {
    f.fail("c0_coef",
           "cannot derive c0 = c0_coef * sqrt(g * h_swl) without gravity and a "
           "water depth; give c0 explicitly");
  }
  p.c0 = f.real("c0_coef") * std::sqrt(g * p.h_swl);
}

// A fixed dt above the CFL limit of the initial state is refused (Monaghan & Kos 1999, eq. 23-25:
// dt <= CFL min(h / c0, sqrt(h / |g|), h^2 / (8 nu))).
void check_fixed_step(const TableView& t, const FluidParams& p) {
  if (!p.time.dt_fixed) return;
  const double g = std::max(p.gravity.norm(), 1e-300);
  std::string which = fmt::format("h/c0 with h = {:.4g} m, c0 = {:.4g} m/s", p.h, p.c0);
  double limit = p.h / p.c0;
  if (std::sqrt(p.h / g) < limit) {
    limit = std::sqrt(p.h / g);
    which = fmt::format("sqrt(h/|g|) with h = {:.4g} m, |g| = {:.4g} m/s^2", p.h, g);
  }
  if (p.viscosity.model != ViscosityModel::artificial && p.viscosity.nu > 0.0 &&
      0.125 * p.h * p.h / p.viscosity.nu < limit) {
    limit = 0.125 * p.h * p.h / p.viscosity.nu;
    which = fmt::format("h^2/(8 nu) with nu = {:.4g} m^2/s", p.viscosity.nu);
  }
  limit *= p.time.cfl;
  if (*p.time.dt_fixed > limit) {
    t.fail("dt_fixed", fmt::format("{:.4g} s exceeds the CFL limit {:.4g} s (cfl {:g} x {}); lower "
                                   "dt_fixed, or remove it to use the variable time step",
                                   *p.time.dt_fixed, limit, p.time.cfl, which));
  }
}

}  // namespace

double FluidParams::particle_volume() const {
  return std::pow(dp, dim);
}

FluidParams read_params(const config::TableView& root, double fluid_bottom, double fluid_top) {
  FluidParams p;
  read_domain(root, p);
  const TableView f = root.table("fluid");
  p.dp = f.real("dp");
  p.rho0 = f.real("rho0");
  p.h = f.real("h_coef") * p.dp;
  p.kernel = f.string("kernel");
  p.gamma = f.real("gamma");
  p.gravity = f.vec3("gravity");
  if (p.dim == 2) p.gravity.y() = 0.0;
  p.hydrostatic_start = f.string("initial_pressure") == "hydrostatic";
  p.z_surface = fluid_top;
  p.h_swl = f.has("h_swl") ? f.real("h_swl") : fluid_top - fluid_bottom;
  if (f.has("vapour_pressure")) p.vapour_pressure = f.real("vapour_pressure");
  p.shepard_interval = static_cast<int>(f.integer("shepard_interval"));
  p.viscosity = read_viscosity(f.table("viscosity"));
  p.diffusion = read_diffusion(f.table("density_diffusion"));
  p.time = read_time(f.table("time"));
  p.boundary.condition = boundary_conditions().value(f.table("boundary").string("condition"));
  resolve_sound_speed(f, p);
  check_fixed_step(f.table("time"), p);
  if (std::abs(p.rho0 - 1.0) < 0.5) {
    f.fail("rho0", "1 kg/m^3 looks like a unit slip for water (1000 kg/m^3); rho0 is in kg/m^3");
  }
  return p;
}

}  // namespace seiche::sph
