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

const core::NameTable<ViscosityModel>& viscosity_models() {
  static const core::NameTable<ViscosityModel> table("viscosity model",
                                                     {{"artificial", ViscosityModel::artificial},
                                                      {"morris", ViscosityModel::morris},
                                                      {"lo_shao", ViscosityModel::lo_shao}});
  return table;
}

const core::NameTable<Turbulence>& turbulence_models() {
  static const core::NameTable<Turbulence> table(
      "turbulence model", {{"none", Turbulence::none}, {"sps", Turbulence::sps}});
  return table;
}

const core::NameTable<DiffusionModel>& diffusion_models() {
  static const core::NameTable<DiffusionModel> table(
      "density diffusion", {{"none", DiffusionModel::none},
                            {"molteni_colagrossi", DiffusionModel::molteni_colagrossi},
                            {"fourtakas", DiffusionModel::fourtakas}});
  return table;
}

const core::NameTable<IntegratorType>& integrators() {
  static const core::NameTable<IntegratorType> table(
      "integrator", {{"symplectic", IntegratorType::symplectic},
                     {"predictor_corrector", IntegratorType::predictor_corrector},
                     {"verlet", IntegratorType::verlet}});
  return table;
}

const core::NameTable<BoundaryCondition>& boundary_conditions() {
  static const core::NameTable<BoundaryCondition> table(
      "boundary condition", {{"dbc", BoundaryCondition::dbc}, {"mdbc", BoundaryCondition::mdbc}});
  return table;
}

const core::NameTable<SurfaceMode>& surface_modes() {
  static const core::NameTable<SurfaceMode> table(
      "surface probe mode",
      {{"first_run", SurfaceMode::first_run}, {"topmost", SurfaceMode::topmost}});
  return table;
}

Kernel make_kernel(const std::string& name, int dim, double h) {
  if (name == "wendland_c2") return WendlandC2(dim, h);
  if (name == "cubic_spline") return CubicSpline(dim, h);
  if (name == "gaussian") return Gaussian(dim, h);
  throw std::invalid_argument("unknown kernel \"" + name +
                              "\"; valid: " + core::join(kernel_names()));
}

}  // namespace seiche::sph
