#pragma once
// One table that maps the names of a family of choices (kernels, viscosity models, integrators,
// boundary conditions...) to an enum and back, used by the schema (the allowed names), the
// readers (name -> value) and the log (value -> name), so that no family has a catch-all arm
// that turns an unknown name into a default (docs/architecture.md, "Registries").
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/strings.hpp"

namespace seiche::core {

template <class Enum>
class NameTable {
 public:
  // `family`: what the names are, for messages ("integrator").
  NameTable(std::string family, std::vector<std::pair<std::string, Enum>> entries)
      : family_(std::move(family)), entries_(std::move(entries)) {
    for (const auto& [name, value] : entries_) names_.push_back(name);
  }
  // The names in the table's order (the schema's choices).
  const std::vector<std::string>& names() const { return names_; }
  // Throws std::invalid_argument listing the valid names for an unknown one.
  Enum value(const std::string& name) const {
    for (const auto& [n, v] : entries_) {
      if (n == name) return v;
    }
    throw std::invalid_argument("unknown " + family_ + " \"" + name + "\"; valid: " + join(names_));
  }
  // Throws std::logic_error for a value missing from the table (a programming error).
  const std::string& name(Enum value) const {
    for (const auto& [n, v] : entries_) {
      if (v == value) return n;
    }
    throw std::logic_error(family_ + ": a value missing from its name table");
  }

 private:
  std::string family_;
  std::vector<std::pair<std::string, Enum>> entries_;
  std::vector<std::string> names_;
};

}  // namespace seiche::core
