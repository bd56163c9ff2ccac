#include "sph/fluid_checkpoint.hpp"

#include <array>
#include <cstring>
#include <utility>

#include "core/error.hpp"

namespace seiche::sph {

namespace {

// The SPS stress as a flat array of 6 values per particle, and back.
std::vector<double> flatten(const std::vector<Sym6>& tau) {
  std::vector<double> flat(6 * tau.size());
  if (!tau.empty()) std::memcpy(flat.data(), tau.data(), flat.size() * sizeof(double));
  return flat;
}

std::vector<Sym6> unflatten(const io::CheckpointReader& r, const std::string& name) {
  const std::vector<double> flat = r.doubles(name);
  if (flat.size() % 6 != 0) {
    throw core::InputError(r.path().string() + ": " + name +
                           " is not 6 values per particle (damaged?)");
  }
  std::vector<Sym6> tau(flat.size() / 6);
  if (!tau.empty()) std::memcpy(tau.data(), flat.data(), 6 * tau.size() * sizeof(double));
  return tau;
}

// The real-valued arrays of the particle state and of the integrator history, by name (one
// list for writing and reading; both structs have x y z vx vy vz rho).
template <class State>
auto kinematic_arrays(State& s) {
  return std::array{std::pair{"x", &s.x},    std::pair{"y", &s.y},   std::pair{"z", &s.z},
                    std::pair{"vx", &s.vx},  std::pair{"vy", &s.vy}, std::pair{"vz", &s.vz},
                    std::pair{"rho", &s.rho}};
}

void write_particles(io::CheckpointWriter& w, const std::string& g, const ParticleSet& p) {
  for (const auto& [name, values] : kinematic_arrays(p)) w.write(g + name, *values);
  w.write(g + "mass", p.mass);
  w.write(g + "kind", std::span(reinterpret_cast<const std::uint8_t*>(p.kind.data()), p.size()));
  w.write(g + "wall", p.wall);
  w.write(g + "id", p.id);
}

ParticleSet read_particles(const io::CheckpointReader& r, const std::string& g) {
  ParticleSet p;
  for (const auto& [name, values] : kinematic_arrays(p)) *values = r.doubles(g + name);
  p.mass = r.real(g + "mass");
  for (const std::uint8_t k : r.uint8s(g + "kind")) {
    if (k > 1) throw core::InputError(r.path().string() + ": unknown particle kind (damaged?)");
    p.kind.push_back(static_cast<Kind>(k));
  }
  p.wall = r.int32s(g + "wall");
  p.id = r.int64s(g + "id");
  return p;
}

void write_history(io::CheckpointWriter& w, const std::string& g, const SavedState& s) {
  for (const auto& [name, values] : kinematic_arrays(s)) w.write(g + name, *values);
}

SavedState read_history(const io::CheckpointReader& r, const std::string& g) {
  SavedState s;
  for (const auto& [name, values] : kinematic_arrays(s)) *values = r.doubles(g + name);
  return s;
}

// The counters by name (one list for writing and reading).
template <class Counters>
auto counter_fields(Counters& c) {
  return std::array{std::pair{"next_frame", &c.next_frame}, std::pair{"next_row", &c.next_row},
                    std::pair{"last_frame", &c.last_frame}, std::pair{"last_row", &c.last_row},
                    std::pair{"dt", &c.dt},                 std::pair{"dt_min", &c.dt_min},
                    std::pair{"dt_max", &c.dt_max}};
}

}  // namespace

void write_snapshot(io::CheckpointWriter& w, const std::string& group, const SolverSnapshot& s) {
  write_particles(w, group + "particles/", s.particles);
  write_history(w, group + "history/", s.history);
  w.write(group + "sps_stress", flatten(s.sps_stress));
  w.write(group + "time", s.t);
  w.write(group + "step", static_cast<std::int64_t>(s.step));
  w.write(group + "lost", static_cast<std::int64_t>(s.lost));
  w.write(group + "dt_cfl", s.dt_cfl);
}

SolverSnapshot read_snapshot(const io::CheckpointReader& r, const std::string& group) {
  SolverSnapshot s;
  s.particles = read_particles(r, group + "particles/");
  s.history = read_history(r, group + "history/");
  s.sps_stress = unflatten(r, group + "sps_stress");
  s.t = r.real(group + "time");
  s.step = static_cast<long>(r.integer(group + "step"));
  s.lost = static_cast<std::size_t>(r.integer(group + "lost"));
  s.dt_cfl = r.real(group + "dt_cfl");
  return s;
}

void write_counters(io::CheckpointWriter& w, const std::string& group, const FluidCounters& c) {
  for (const auto& [name, value] : counter_fields(c)) w.write(group + name, *value);
}

FluidCounters read_counters(const io::CheckpointReader& r, const std::string& group) {
  FluidCounters c;
  for (const auto& [name, value] : counter_fields(c)) *value = r.real(group + name);
  return c;
}

}  // namespace seiche::sph
