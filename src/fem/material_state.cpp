#include "fem/material_state.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "fem/element_family.hpp"
#include "fem/elements/element_kind.hpp"

namespace seiche::fem {

PointState point_state(const Material& law, std::span<const double> h) {
  return std::visit(
      [&h](const auto& m) {
        using Law = std::decay_t<decltype(m)>;
        PointState s;
        if constexpr (std::is_same_v<Law, J2Plasticity>) {
          s.plastic_strain = h[HistoryLayout::equivalent_plastic_strain];
        } else if constexpr (std::is_same_v<Law, RebarLayer>) {
          s.plastic_strain = h[RebarLayout::accumulated_plastic_strain];
        } else if constexpr (std::is_same_v<Law, ConcreteSmearedCrack>) {
          s.plastic_strain = h[ConcreteLayout::equivalent_plastic_strain];
          s.crack_state = static_cast<int>(h[ConcreteLayout::state]);
          s.crack_angle = h[ConcreteLayout::crack_angle];
        }
        s.yielded = s.plastic_strain > 0.0;
        return s;
      },
      law);
}

namespace {

struct ElementSummary {
  double plastic_strain = 0.0;
  int yielded_layers = 0, crack_state = 0, cracked_points = 0;
  double crack_angle = std::numeric_limits<double>::quiet_NaN();
};

ElementSummary summarise(const StructureResponse& r, int e) {
  const Model& model = r.assembler().model();
  const MaterialHistory& hist = r.history();
  const Material& element_law = model.materials[model.mesh.material[e]];
  const bool layered = element_traits(model.mesh.kind[e]).through_thickness_section;
  const ShellSection section = layered ? shell_section(model, e) : ShellSection{};
  const int points = element_points(model, e);
  const int nz = layered ? static_cast<int>(section.zeta.size()) : points;
  std::vector<bool> layer_yielded(static_cast<std::size_t>(nz), false);
  ElementSummary out;
  for (int p = 0; p < points; ++p) {
    const int k = layered ? p % nz : p;
    const Material& law = layered && !section.material.empty()
                              ? *section.material[static_cast<std::size_t>(k)]
                              : element_law;
    const std::size_t at = r.first_point(e) + static_cast<std::size_t>(p);
    const std::span<const double> h(hist.committed.data() + hist.offset[at],
                                    hist.offset[at + 1] - hist.offset[at]);
    if (h.empty()) continue;
    const PointState s = point_state(law, h);
    out.plastic_strain = std::max(out.plastic_strain, s.plastic_strain);
    if (s.yielded) layer_yielded[static_cast<std::size_t>(k)] = true;
    out.crack_state = std::max(out.crack_state, s.crack_state);
    if (s.crack_state == 1 || s.crack_state == 2) {
      ++out.cracked_points;
      const bool centre = layered && p / nz == 4;  // Gauss point (1, 1) of the 3 x 3 rule
      if (centre && std::isnan(out.crack_angle))
        out.crack_angle = s.crack_angle * 180.0 / std::numbers::pi;
    }
  }
  for (bool y : layer_yielded) out.yielded_layers += y ? 1 : 0;
  return out;
}

}  // namespace

std::vector<io::DataArray> material_state_arrays(const StructureResponse& r) {
  const int n = r.assembler().model().mesh.elements();
  std::vector<double> eps(n), layers(n), state(n), cracked(n), angle(n);
  for (int e = 0; e < n; ++e) {
    const ElementSummary s = summarise(r, e);
    eps[e] = s.plastic_strain;
    layers[e] = s.yielded_layers;
    state[e] = s.crack_state;
    cracked[e] = s.cracked_points;
    angle[e] = s.crack_angle;
  }
  return {io::scalar_array("equivalent_plastic_strain", std::move(eps)),
          io::scalar_array("yielded_layers", std::move(layers)),
          io::scalar_array("crack_state", std::move(state)),
          io::scalar_array("cracked_points", std::move(cracked)),
          io::scalar_array("crack_angle", std::move(angle))};
}

}  // namespace seiche::fem
