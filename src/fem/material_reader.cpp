#include "fem/material_reader.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

namespace seiche::fem {

namespace {

// Keys of [structure.materials.NAME] that only some laws read (fem/schema.cpp), with those laws.
struct LawKey {
  const char* key;
  std::vector<MaterialType> laws;
};

const std::vector<LawKey>& law_keys() {
  static const std::vector<LawKey> keys{
      {"fy", {MaterialType::j2_plasticity, MaterialType::rebar}},
      {"hardening_modulus", {MaterialType::j2_plasticity, MaterialType::rebar}},
      {"tangent_modulus", {MaterialType::j2_plasticity, MaterialType::rebar}},
      {"kinematic_fraction", {MaterialType::j2_plasticity}},
      {"hardening_curve", {MaterialType::j2_plasticity}},
      {"fc", {MaterialType::concrete}},
      {"ft", {MaterialType::concrete}},
      {"elastic_limit", {MaterialType::concrete}},
      {"crushing_strain", {MaterialType::concrete}},
      {"tension_stiffening", {MaterialType::concrete}},
      {"tension_stiffening_strain", {MaterialType::concrete}},
      {"shear_retention", {MaterialType::concrete}},
      {"angle", {MaterialType::rebar}},
  };
  return keys;
}

// Refuses, at the key, a law-specific key given to another law.
void refuse_foreign_keys(const config::TableView& t, MaterialType type) {
  for (const LawKey& k : law_keys()) {
    if (!t.has(k.key) || std::find(k.laws.begin(), k.laws.end(), type) != k.laws.end()) continue;
    std::string laws;
    for (const MaterialType law : k.laws)
      laws += (laws.empty() ? "type = \"" : " or \"") + material_types().name(law) + "\"";
    t.fail(k.key, "\"" + std::string(k.key) + "\" applies to " + laws + " only, not to \"" +
                      material_types().name(type) + "\"");
  }
}

// Poisson's ratio: required by the isotropic laws, default 0.2 for concrete, refused for rebar.
double poisson_ratio(const config::TableView& t, MaterialType type) {
  if (type == MaterialType::rebar) {
    if (t.has("nu")) t.fail("nu", "rebar is uniaxial: it has no Poisson's ratio");
    return 0.0;
  }
  if (t.has("nu")) return t.real("nu");
  if (type == MaterialType::concrete) return 0.2;
  t.fail("type", material_types().name(type) + " needs Poisson's ratio nu");
}

void warn_if_mpa(const config::TableView& t, const std::string& key, double value, double floor) {
  if (value < floor) {
    spdlog::warn("{}: {} = {} Pa is suspiciously small (seiche uses SI units: Pa, not MPa)",
                 t.where(key), key, value);
  }
}

LinearElastic make_linear_elastic(const config::TableView& t) {
  LinearElastic m{
      .E = t.real("E"), .nu = poisson_ratio(t, MaterialType::linear_elastic), .rho = t.real("rho")};
  warn_if_mpa(t, "E", m.E, 1.0e6);
  return m;
}

// Linear plastic modulus H = hardening_modulus, or from tangent_modulus (bilinear E_t).
double plastic_modulus(const config::TableView& t, double E) {
  if (t.has("hardening_modulus") && t.has("tangent_modulus")) {
    t.fail("tangent_modulus", "give either hardening_modulus or tangent_modulus, not both");
  }
  double H = t.has("hardening_modulus") ? t.real("hardening_modulus") : 0.0;
  if (t.has("tangent_modulus")) {
    const double E_t = t.real("tangent_modulus");
    if (!(E_t < E)) t.fail("tangent_modulus", "the tangent modulus must be below E");
    H = plastic_modulus_from_tangent(E, E_t);
  }
  return H;
}

// Linear hardening H split into isotropic (1 - beta) H and kinematic beta H by
// kinematic_fraction beta.
void linear_hardening(const config::TableView& t, J2Plasticity& m) {
  const double H = plastic_modulus(t, m.E);
  const double beta = t.has("kinematic_fraction") ? t.real("kinematic_fraction") : 0.0;
  m.H_iso = (1.0 - beta) * H;
  m.H_kin = beta * H;
}

// Multilinear isotropic hardening: points after (0, fy), eps_p increasing, stress non-decreasing.
void hardening_curve(const config::TableView& t, J2Plasticity& m) {
  for (const char* key : {"hardening_modulus", "tangent_modulus", "kinematic_fraction"}) {
    if (t.has(key)) {
      t.fail(key, std::string(key) +
                      " cannot be combined with hardening_curve (the curve is "
                      "isotropic; its slopes are the hardening)");
    }
  }
  m.curve = t.vec2s("hardening_curve");
  Eigen::Vector2d previous(0.0, m.fy);
  for (const Eigen::Vector2d& point : m.curve) {
    if (!(point.x() > previous.x()) || point.y() < previous.y()) {
      t.fail("hardening_curve",
             "points [eps_p, stress] must follow (0, fy) with eps_p increasing and stress "
             "non-decreasing (no softening)");
    }
    previous = point;
  }
}

J2Plasticity make_j2_plasticity(const config::TableView& t) {
  J2Plasticity m{
      .E = t.real("E"), .nu = poisson_ratio(t, MaterialType::j2_plasticity), .rho = t.real("rho")};
  warn_if_mpa(t, "E", m.E, 1.0e6);
  if (!t.has("fy")) t.fail("type", "j2_plasticity needs the yield stress fy [Pa]");
  m.fy = t.real("fy");
  warn_if_mpa(t, "fy", m.fy, 1.0e4);
  if (t.has("hardening_curve")) {
    hardening_curve(t, m);
  } else {
    linear_hardening(t, m);
  }
  return m;
}

double real_or(const config::TableView& t, const std::string& key, double fallback) {
  return t.has(key) ? t.real(key) : fallback;
}

// Figueiras & Owen concrete (concrete_smeared_crack.hpp); ft defaults to fib MC2010 (5.1-3).
ConcreteSmearedCrack make_concrete(const config::TableView& t) {
  ConcreteSmearedCrack m{
      .E = t.real("E"), .nu = poisson_ratio(t, MaterialType::concrete), .rho = t.real("rho")};
  warn_if_mpa(t, "E", m.E, 1.0e6);
  if (!t.has("fc")) t.fail("type", "concrete needs the compressive strength fc [Pa, positive]");
  m.fc = t.real("fc");
  if (!(m.fc > 0.0)) t.fail("fc", "the compressive strength fc must be positive (in Pa)");
  warn_if_mpa(t, "fc", m.fc, 1.0e4);
  m.ft = t.has("ft") ? t.real("ft") : model_code_tensile_strength(m.fc);
  if (!t.has("ft") && !(m.ft > 0.0)) {
    t.fail("fc", "fc below 8 MPa: give the tensile strength ft explicitly");
  }
  if (!(m.ft > 0.0) || !(m.ft < m.fc)) {
    t.fail("ft", "the tensile strength ft must be positive and below fc");
  }
  m.elastic_limit = real_or(t, "elastic_limit", m.elastic_limit);
  m.crushing_strain = real_or(t, "crushing_strain", m.crushing_strain);
  m.tension_stiffening = real_or(t, "tension_stiffening", m.tension_stiffening);
  m.tension_strain = real_or(t, "tension_stiffening_strain", m.tension_strain);
  m.shear_retention = real_or(t, "shear_retention", m.shear_retention);
  if (!(m.elastic_limit > 0.0 && m.elastic_limit < 1.0)) {
    t.fail("elastic_limit", "the elastic limit is a fraction of fc in (0, 1)");
  }
  if (!(m.crushing_strain > m.peak_strain())) {
    t.fail("crushing_strain", "the crushing strain must exceed the peak strain 2 fc / E = " +
                                  std::to_string(m.peak_strain()));
  }
  if (!(m.tension_strain > m.ft / m.E)) {
    t.fail("tension_stiffening_strain",
           "the tension-stiffening strain must exceed the cracking strain ft / E = " +
               std::to_string(m.ft / m.E));
  }
  return m;
}

RebarLayer make_rebar(const config::TableView& t) {
  RebarLayer m{.E = t.real("E"), .nu = poisson_ratio(t, MaterialType::rebar), .rho = t.real("rho")};
  warn_if_mpa(t, "E", m.E, 1.0e6);
  if (!t.has("fy")) t.fail("type", "rebar needs the yield stress fy [Pa]");
  m.fy = t.real("fy");
  warn_if_mpa(t, "fy", m.fy, 1.0e4);
  m.H = plastic_modulus(t, m.E);
  m.angle = real_or(t, "angle", 0.0) * std::numbers::pi / 180.0;
  return m;
}

}  // namespace

Material read_material(const config::TableView& t) {
  const MaterialType type = material_types().value(t.string("type"));
  refuse_foreign_keys(t, type);
  switch (type) {
    case MaterialType::linear_elastic:
      return make_linear_elastic(t);
    case MaterialType::j2_plasticity:
      return make_j2_plasticity(t);
    case MaterialType::concrete:
      return make_concrete(t);
    case MaterialType::rebar:
      return make_rebar(t);
  }
  throw std::logic_error("fem::read_material: a MaterialType without a reader");
}

}  // namespace seiche::fem
