// The one registry of material laws, keyed by the case-file name (docs/architecture.md: explicit
// registration in one .cpp, no static-initialiser self-registration); the laws' parameters are
// read from the case file by fem/material_reader.cpp.
#include <type_traits>

#include "core/error.hpp"
#include "fem/materials/material.hpp"

namespace seiche::fem {

std::size_t MaterialHistory::add_point(int size) {
  offset.push_back(offset.back() + static_cast<std::size_t>(size));
  committed.resize(offset.back(), 0.0);
  trial.resize(offset.back(), 0.0);
  return offset.size() - 2;
}

HistoryView MaterialHistory::view(std::size_t p) {
  const std::size_t b = offset[p], n = offset[p + 1] - b;
  return {std::span<const double>(committed.data() + b, n), std::span<double>(trial.data() + b, n)};
}

const core::NameTable<MaterialType>& material_types() {
  static const core::NameTable<MaterialType> table(
      "material", {{"linear_elastic", MaterialType::linear_elastic},
                   {"j2_plasticity", MaterialType::j2_plasticity},
                   {"concrete", MaterialType::concrete},
                   {"rebar", MaterialType::rebar}});
  return table;
}

namespace {

template <class Law>
constexpr MaterialType type_of() {
  if constexpr (std::is_same_v<Law, LinearElastic>) {
    return MaterialType::linear_elastic;
  } else if constexpr (std::is_same_v<Law, J2Plasticity>) {
    return MaterialType::j2_plasticity;
  } else if constexpr (std::is_same_v<Law, ConcreteSmearedCrack>) {
    return MaterialType::concrete;
  } else {
    static_assert(std::is_same_v<Law, RebarLayer>, "a law of Material without a MaterialType");
    return MaterialType::rebar;
  }
}

}  // namespace

MaterialType material_type(const Material& m) {
  return std::visit([](const auto& law) { return type_of<std::decay_t<decltype(law)>>(); }, m);
}

std::string material_type_name(const Material& m) {
  return material_types().name(material_type(m));
}

LinearElastic elastic_part(const Material& m) {
  if (std::holds_alternative<RebarLayer>(m)) {
    throw core::InputError(
        "rebar is uniaxial steel and has no isotropic elastic part; elastic_materials = true "
        "cannot stand in for it");
  }
  return std::visit(
      [](const auto& law) {
        return LinearElastic{.E = law.E, .nu = law.nu, .rho = law.rho, .kappa = law.kappa};
      },
      m);
}

void require_linear_materials(const std::vector<Material>& materials,
                              const std::vector<std::string>& names,
                              const std::vector<int>& element_material,
                              const std::string& analysis) {
  for (const int i : element_material) {
    const auto k = static_cast<std::size_t>(i);
    if (!is_nonlinear(materials[k])) continue;
    const std::string name = k < names.size() ? names[k] : "#" + std::to_string(i);
    throw core::InputError(
        analysis + ": material \"" + name + "\" is " + material_type_name(materials[k]) +
        " (nonlinear), and nonlinear analysis is not available yet; use type = "
        "\"linear_elastic\", or set [structure.analysis] elastic_materials = true to run it "
        "with its elastic constants E, nu only");
  }
}

}  // namespace seiche::fem
