#include "config/origin.hpp"

#include "core/error.hpp"

namespace seiche::config {

Origin::Origin(const TableView& table, const std::string& key) : where_(table.where(key)) {}

void Origin::fail(const std::string& message) const {
  throw core::InputError(where_.empty() ? message : where_ + " " + message);
}

}  // namespace seiche::config
