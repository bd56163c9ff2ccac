// The one registration file of the fluid plug-in families (docs/architecture.md): the names used in
// the case file, and the factories that turn a name into a variant.
#include "sph/registry.hpp"

#include <stdexcept>

#include "core/strings.hpp"
#include "sph/kernel.hpp"

namespace seiche::sph {

const std::vector<std::string>& kernel_names() {
  static const std::vector<std::string> names = {"wendland_c2", "cubic_spline", "gaussian"};
  return names;
}

const std::vector<std::string>& viscosity_names() {
  static const std::vector<std::string> names = {"artificial", "morris", "lo_shao"};
  return names;
}

const std::vector<std::string>& diffusion_names() {
  static const std::vector<std::string> names = {"none", "molteni_colagrossi", "fourtakas"};
  return names;
}

namespace {

struct NamedIntegrator {
  std::string name;
  IntegratorType value;
};

const std::vector<NamedIntegrator>& integrator_table() {
  static const std::vector<NamedIntegrator> table = {
      {"symplectic", IntegratorType::symplectic},
      {"predictor_corrector", IntegratorType::predictor_corrector},
      {"verlet", IntegratorType::verlet}};
  return table;
}

}  // namespace

const std::vector<std::string>& integrator_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& i : integrator_table()) n.push_back(i.name);
    return n;
  }();
  return names;
}

IntegratorType integrator_from_name(const std::string& name) {
  for (const auto& i : integrator_table()) {
    if (i.name == name) return i.value;
  }
  throw std::invalid_argument("unknown integrator \"" + name +
                              "\"; valid: " + core::join(integrator_names()));
}

const std::string& name_of(IntegratorType integrator) {
  for (const auto& i : integrator_table()) {
    if (i.value == integrator) return i.name;
  }
  throw std::logic_error("name_of: an IntegratorType missing from the name table");
}

namespace {

struct NamedCondition {
  std::string name;
  BoundaryCondition value;
};

const std::vector<NamedCondition>& condition_table() {
  static const std::vector<NamedCondition> table = {{"dbc", BoundaryCondition::dbc},
                                                    {"mdbc", BoundaryCondition::mdbc}};
  return table;
}

}  // namespace

const std::vector<std::string>& boundary_condition_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& c : condition_table()) n.push_back(c.name);
    return n;
  }();
  return names;
}

BoundaryCondition boundary_condition_from_name(const std::string& name) {
  for (const auto& c : condition_table()) {
    if (c.name == name) return c.value;
  }
  throw std::invalid_argument("unknown boundary condition \"" + name +
                              "\"; valid: " + core::join(boundary_condition_names()));
}

const std::string& name_of(BoundaryCondition condition) {
  for (const auto& c : condition_table()) {
    if (c.value == condition) return c.name;
  }
  throw std::logic_error("name_of: a BoundaryCondition missing from the name table");
}

Kernel make_kernel(const std::string& name, int dim, double h) {
  if (name == "wendland_c2") return WendlandC2(dim, h);
  if (name == "cubic_spline") return CubicSpline(dim, h);
  if (name == "gaussian") return Gaussian(dim, h);
  throw std::invalid_argument("unknown kernel \"" + name +
                              "\"; valid: " + core::join(kernel_names()));
}

}  // namespace seiche::sph
