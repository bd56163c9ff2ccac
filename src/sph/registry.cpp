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

const std::vector<std::string>& integrator_names() {
  static const std::vector<std::string> names = {"symplectic", "predictor_corrector", "verlet"};
  return names;
}

Kernel make_kernel(const std::string& name, int dim, double h) {
  if (name == "wendland_c2") return WendlandC2(dim, h);
  if (name == "cubic_spline") return CubicSpline(dim, h);
  if (name == "gaussian") return Gaussian(dim, h);
  throw std::invalid_argument("unknown kernel \"" + name +
                              "\"; valid: " + core::join(kernel_names()));
}

}  // namespace seiche::sph
