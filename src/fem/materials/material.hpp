#pragma once
// The material family: a closed set of laws in a std::variant (docs/architecture.md: the call is
// hot, inside element integration), and the per-point history store with trial/commit/revert.
//
// Laws: linear_elastic, j2_plasticity (von Mises steel), concrete (Figueiras & Owen smeared-crack
// concrete, shell layers only), rebar (uniaxial bilinear smeared steel, shell layers only).
// Adding a law: one .hpp/.cpp pair with `history_size`, `density()`, `lamina_update()` and
// `solid_update()`, one alternative in `Material`, one entry in materials/registry.cpp, its reader
// in fem/material_reader.cpp (and its keys in fem/schema.cpp).
#include <string>
#include <variant>
#include <vector>

#include "core/name_table.hpp"
#include "fem/materials/concrete_smeared_crack.hpp"
#include "fem/materials/j2_plasticity.hpp"
#include "fem/materials/linear_elastic.hpp"
#include "fem/materials/rebar_layer.hpp"

namespace seiche::fem {

using Material = std::variant<LinearElastic, J2Plasticity, ConcreteSmearedCrack, RebarLayer>;

// The laws by their [structure.materials.NAME] type (one per alternative of Material).
enum class MaterialType { linear_elastic, j2_plasticity, concrete, rebar };
// Registry (materials/registry.cpp): the laws' case-file names.
const core::NameTable<MaterialType>& material_types();
MaterialType material_type(const Material& m);

inline double density(const Material& m) {
  return std::visit([](const auto& law) { return law.density(); }, m);
}
inline int history_size(const Material& m) {
  return std::visit([](const auto& law) { return law.history_size; }, m);
}
inline void lamina_update(const Material& m, const Vec5& strain, HistoryView h, Vec5& stress,
                          Mat5& tangent) {
  std::visit([&](const auto& law) { law.lamina_update(strain, h, stress, tangent); }, m);
}
inline void solid_update(const Material& m, const Vec6& strain, HistoryView h, Vec6& stress,
                         Mat6& tangent) {
  std::visit([&](const auto& law) { law.solid_update(strain, h, stress, tangent); }, m);
}

// Laws with history (plasticity): the linear analyses refuse them (see require_linear_materials).
inline bool is_nonlinear(const Material& m) {
  return !std::holds_alternative<LinearElastic>(m);
}
// Whether the law's tangent is always symmetric (associative plasticity); a law with an
// unsymmetric tangent (e.g. non-associative flow) declares `static constexpr bool symmetric_tangent
// = false` and the nonlinear solvers then factorise with LU (concrete's tangent is symmetric but
// indefinite on softening branches: the first non-positive-definite tangent switches to LU).
inline bool has_symmetric_tangent(const Material& m) {
  return std::visit(
      [](const auto& law) {
        if constexpr (requires { law.symmetric_tangent; })
          return bool(law.symmetric_tangent);
        else
          return true;
      },
      m);
}
// Laws that only shell layers (lamina points) can use: concrete, rebar (their solid_update
// throws InputError). The case builder refuses them on bricks.
inline bool is_lamina_only(const Material& m) {
  return std::holds_alternative<ConcreteSmearedCrack>(m) || std::holds_alternative<RebarLayer>(m);
}
// Case-file name of the law (from material_types()).
std::string material_type_name(const Material& m);
// The elastic part of a law (E, nu, rho, kappa) as LinearElastic. Throws InputError for rebar
// (uniaxial: it has no isotropic elastic part).
LinearElastic elastic_part(const Material& m);
// Throws InputError naming the first material used by some element (`element_material`: index
// per element into `materials`) that is nonlinear: nonlinear analysis is not available yet.
void require_linear_materials(const std::vector<Material>& materials,
                              const std::vector<std::string>& names,
                              const std::vector<int>& element_material,
                              const std::string& analysis);

// History of all integration points, two contiguous copies (docs/architecture.md: state apart
// from algorithms). Point p owns [offset[p], offset[p+1]).
struct MaterialHistory {
  std::vector<std::size_t> offset{0};
  std::vector<double> committed;
  std::vector<double> trial;

  std::size_t add_point(int size);
  HistoryView view(std::size_t point);
  void commit() { committed = trial; }  // once per converged step
  void revert() { trial = committed; }  // back to the last converged step
};

}  // namespace seiche::fem
