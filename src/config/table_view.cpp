#include "config/table_view.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include "config/origin.hpp"

namespace seiche::config {

namespace {
double as_number(const toml::node& n) {
  if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
  return n.as_floating_point()->get();
}

template <int N>
Eigen::Matrix<double, N, 1> as_vector(const toml::node& n) {
  Eigen::Matrix<double, N, 1> v;
  const auto& a = *n.as_array();
  for (int i = 0; i < N; ++i) v[i] = as_number(*a.get(static_cast<std::size_t>(i)));
  return v;
}
}  // namespace

const toml::node& TableView::node(const std::string& key) const {
  const toml::node* n = table_->get(key);
  if (n == nullptr) throw std::logic_error("config: no value at " + key_path(key));
  return *n;
}

bool TableView::has(const std::string& key) const {
  return table_->contains(key);
}
bool TableView::boolean(const std::string& key) const {
  return node(key).as_boolean()->get();
}
long TableView::integer(const std::string& key) const {
  return node(key).as_integer()->get();
}
double TableView::real(const std::string& key) const {
  return as_number(node(key));
}
std::string TableView::string(const std::string& key) const {
  return node(key).as_string()->get();
}
Vec3 TableView::vec3(const std::string& key) const {
  return as_vector<3>(node(key));
}
Eigen::Vector2d TableView::vec2(const std::string& key) const {
  return as_vector<2>(node(key));
}

std::vector<double> TableView::reals(const std::string& key) const {
  std::vector<double> out;
  for (const auto& e : *node(key).as_array()) out.push_back(as_number(e));
  return out;
}

std::vector<Eigen::Vector2d> TableView::vec2s(const std::string& key) const {
  std::vector<Eigen::Vector2d> out;
  for (const auto& e : *node(key).as_array()) out.push_back(as_vector<2>(e));
  return out;
}

std::vector<Vec3> TableView::vec3s(const std::string& key) const {
  std::vector<Vec3> out;
  for (const auto& e : *node(key).as_array()) out.push_back(as_vector<3>(e));
  return out;
}

bool TableView::has_table(const std::string& name) const {
  const toml::node* n = table_->get(name);
  return n != nullptr && n->is_table();
}

TableView TableView::table(const std::string& name) const {
  const toml::node& n = node(name);
  return TableView(n.as_table(), key_path(name), source_);
}

std::vector<TableView> TableView::tables(const std::string& name) const {
  std::vector<TableView> out;
  const toml::node* n = table_->get(name);
  if (n == nullptr || !n->is_array()) return out;
  std::size_t i = 0;
  for (const auto& e : *n->as_array()) {
    out.emplace_back(e.as_table(), fmt::format("{}[{}]", key_path(name), i++), source_);
  }
  return out;
}

std::vector<std::string> TableView::table_names() const {
  std::vector<std::string> names;
  for (const auto& [k, v] : *table_) {
    if (v.is_table()) names.emplace_back(k.str());
  }
  return names;
}

std::string TableView::key_path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string TableView::where(const std::string& key) const {
  const toml::node* n = key.empty() ? table_ : table_->get(key);
  if (n == nullptr) n = table_;
  std::string at = source_;
  if (n->source().begin.line > 0) {
    at = fmt::format("{}:{}:{}", source_, n->source().begin.line, n->source().begin.column);
  }
  return fmt::format("{}: [{}]", at, key_path(key));
}

void TableView::fail(const std::string& key, const std::string& message) const {
  Origin(*this, key).fail(message);
}

}  // namespace seiche::config
