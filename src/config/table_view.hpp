#pragma once
// Typed, read-only access to one validated table of a Document. Values have been checked against
// the schema, so getters only fail on programming errors; cross-field checks use `fail()` to
// report with the key's source position.
#include <string>
#include <vector>

#include "config/origin.hpp"
#include "core/types.hpp"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace seiche::config {

class TableView {
 public:
  TableView(const toml::table* table, std::string path, std::string source)
      : table_(table), path_(std::move(path)), source_(std::move(source)) {}

  bool has(const std::string& key) const;
  bool boolean(const std::string& key) const;
  long integer(const std::string& key) const;
  double real(const std::string& key) const;
  std::string string(const std::string& key) const;
  Vec3 vec3(const std::string& key) const;
  Eigen::Vector2d vec2(const std::string& key) const;
  std::vector<double> reals(const std::string& key) const;
  std::vector<Eigen::Vector2d> vec2s(const std::string& key) const;
  std::vector<Vec3> vec3s(const std::string& key) const;

  bool has_table(const std::string& name) const;
  TableView table(const std::string& name) const;
  // Elements of an array of tables ([[name]]); empty when absent.
  std::vector<TableView> tables(const std::string& name) const;
  // Names of the sub-tables (for user-named sections like [structure.materials.NAME]).
  std::vector<std::string> table_names() const;

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const;
  // "file:line:column: [path.key]" for messages.
  std::string where(const std::string& key = "") const;
  // The same, kept for a check made later (after the view is gone).
  Origin origin(const std::string& key = "") const { return Origin(where(key)); }
  // Throws InputError "where: message".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const toml::node& node(const std::string& key) const;
  const toml::table* table_;
  std::string path_;
  std::string source_;
};

}  // namespace seiche::config
