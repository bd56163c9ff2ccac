#pragma once
// Where a value of the case file came from: the "file:line:column: [key.path]" of a key
// (TableView::where), kept by the plain specs read from a case (fem/structure_spec.hpp) so that
// a check made later, when the model is built, reports with the very text TableView::fail gives.
#include <string>

#include "config/table_view.hpp"

namespace seiche::config {

class Origin {
 public:
  // No position: a value not read from a case file (a spec built in code); fail() throws the
  // message alone.
  Origin() = default;
  // The key `key` of `table` (the table itself for ""), present or not.
  Origin(const TableView& table, const std::string& key);

  const std::string& where() const { return where_; }
  // Throws core::InputError "where message", as TableView::fail(key, message).
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string where_;
};

}  // namespace seiche::config
