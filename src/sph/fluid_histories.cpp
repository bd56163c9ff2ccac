#include "sph/fluid_histories.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "sph/diagnostics.hpp"

namespace seiche::sph {

namespace {

std::vector<std::string> energy_columns() {
  return {"t [s]",
          "kinetic [J]",
          "potential [J]",
          "total [J]",
          "fluid_mass [kg]",
          "max_speed [m/s]",
          "rho_min [kg/m^3]",
          "rho_max [kg/m^3]",
          "fluid_particles [-]",
          "lost_particles [-]",
          "dt [s]"};
}

std::vector<std::string> probe_columns(const std::vector<Vec3>& points) {
  std::vector<std::string> columns = {"t [s]"};
  for (std::size_t i = 0; i < points.size(); ++i) {
    columns.push_back(fmt::format("p{}@({:g} {:g} {:g}) [Pa]", i + 1, points[i].x(),
                                  points[i].y(), points[i].z()));
  }
  return columns;
}

std::vector<std::string> gauge_columns(const std::vector<Eigen::Vector2d>& points) {
  std::vector<std::string> columns = {"t [s]"};
  for (std::size_t i = 0; i < points.size(); ++i) {
    columns.push_back(fmt::format("eta{}@({:g} {:g}) [m]", i + 1, points[i].x(), points[i].y()));
  }
  return columns;
}

// Throws InputError unless `resume` counted rows of every file in `names`.
void check_record(const run::OutputRecord& resume, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (!resume.csv_rows.contains(name)) {
      throw core::InputError("the checkpoint has no record of " + name +
                             " (written by another kind of run?)");
    }
  }
}

}  // namespace

FluidHistories::FluidHistories(const std::filesystem::path& dir, ProbeSpec probes,
                               const run::OutputRecord* resume)
    : probes_(std::move(probes)) {
  std::vector<std::string> names = {"energies.csv"};
  if (!probes_.pressure.empty()) names.emplace_back("probes_pressure.csv");
  if (!probes_.surface.empty()) names.emplace_back("probes_surface.csv");
  if (resume) check_record(*resume, names);
  energies_ = run::open_history(dir / "energies.csv", energy_columns(), resume);
  if (!probes_.pressure.empty()) {
    pressure_ =
        run::open_history(dir / "probes_pressure.csv", probe_columns(probes_.pressure), resume);
  }
  if (!probes_.surface.empty()) {
    surface_ =
        run::open_history(dir / "probes_surface.csv", gauge_columns(probes_.surface), resume);
  }
}

void FluidHistories::row(const FluidSolver& s, double dt) {
  const FluidTotals f = fluid_totals(s.particles(), s.params().gravity);
  energies_->row({s.time(), f.kinetic, f.potential, f.kinetic + f.potential, f.mass, f.max_speed,
                  f.rho_min, f.rho_max, static_cast<double>(f.fluid_count),
                  static_cast<double>(s.lost()), dt});
  if (pressure_) {
    std::vector<double> row = {s.time()};
    for (double p : probe_pressures(s, probes_.pressure, probes_.min_kernel_sum)) {
      row.push_back(p);
    }
    pressure_->row(row);
  }
  if (surface_) {
    std::vector<double> row = {s.time()};
    for (double h : surface_heights(s, probes_.surface)) row.push_back(h);
    surface_->row(row);
  }
}

void FluidHistories::count(run::OutputRecord& record) const {
  for (const auto* csv : {energies_.get(), pressure_.get(), surface_.get()}) {
    if (csv) record.count(*csv);
  }
}

}  // namespace seiche::sph
