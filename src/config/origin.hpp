#pragma once
// Where a value of the case file came from: the "file:line:column: [key.path]" of a key
// (TableView::where), kept by the plain structs read from a case so that a check made later, at
// particle generation or when the model is built, names the key's position with the same text
// as TableView::fail (sph/fluid_spec.hpp, fem/structure_spec.hpp).
#include <string>
#include <utility>

#include "core/error.hpp"

namespace seiche::config {

class Origin {
 public:
  // No position: a value not read from a case file (a spec built in code); fail() throws the
  // message alone.
  Origin() = default;
  explicit Origin(std::string where) : where_(std::move(where)) {}

  const std::string& where() const { return where_; }
  // Throws core::InputError "where message".
  [[noreturn]] void fail(const std::string& message) const {
    throw core::InputError(where_.empty() ? message : where_ + " " + message);
  }
  // Runs f; an InputError it throws (a geometry check's message) is thrown again prefixed with
  // this origin.
  template <class F>
  auto prefix_errors(F&& f) const {
    try {
      return f();
    } catch (const core::InputError& e) {
      fail(e.what());
    }
  }

 private:
  std::string where_;
};

}  // namespace seiche::config
