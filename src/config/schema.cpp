#include "config/schema.hpp"

#include <algorithm>
#include <regex>
#include <sstream>

namespace seiche::config {

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

bool path_matches(const std::string& pattern, const std::string& path) {
  const auto a = split_path(pattern);
  const auto b = split_path(path);
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != "*" && a[i] != b[i]) return false;
  }
  return true;
}

// True when `pattern` lies strictly below `path`; `child` gets the next segment.
bool is_below(const std::string& pattern, const std::string& path, std::string* child) {
  const auto a = split_path(pattern);
  const auto b = split_path(path);
  if (a.size() <= b.size()) return false;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (a[i] != "*" && a[i] != b[i]) return false;
  }
  if (child != nullptr) *child = a[b.size()];
  return true;
}

}  // namespace

Key real_key(std::string name, std::string default_value, std::string unit, std::string doc) {
  Key k;
  k.name = std::move(name);
  k.type = Type::real;
  k.default_value = std::move(default_value);
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}

Key int_key(std::string name, std::string default_value, std::string doc) {
  Key k = real_key(std::move(name), std::move(default_value), "", std::move(doc));
  k.type = Type::integer;
  return k;
}

Key bool_key(std::string name, bool default_value, std::string doc) {
  Key k = real_key(std::move(name), default_value ? "true" : "false", "", std::move(doc));
  k.type = Type::boolean;
  return k;
}

Key name_key(std::string name, std::string default_value, std::vector<std::string> choices,
             std::string doc) {
  Key k = real_key(std::move(name), "\"" + default_value + "\"", "", std::move(doc));
  k.type = Type::name;
  k.choices = std::move(choices);
  return k;
}

Key string_key(std::string name, std::string default_value, std::string doc) {
  Key k = real_key(std::move(name), "\"" + default_value + "\"", "", std::move(doc));
  k.type = Type::string;
  return k;
}

Key vec3_key(std::string name, std::string default_value, std::string unit, std::string doc) {
  Key k = real_key(std::move(name), std::move(default_value), std::move(unit), std::move(doc));
  k.type = Type::vec3;
  return k;
}

Key required(Key key) {
  key.default_value.reset();
  key.optional = false;
  return key;
}

Key optional(Key key) {
  key.default_value.reset();
  key.optional = true;
  return key;
}

Key at_least(Key key, double min) {
  key.min = min;
  key.min_exclusive = false;
  return key;
}

Key above(Key key, double min) {
  key.min = min;
  key.min_exclusive = true;
  return key;
}

Key at_most(Key key, double max) {
  key.max = max;
  key.max_exclusive = false;
  return key;
}

Key below(Key key, double max) {
  key.max = max;
  key.max_exclusive = true;
  return key;
}

Key typed(Key key, Type type) {
  key.type = type;
  return key;
}

Key on_restart(Key key) {
  key.restart_may_change = true;
  return key;
}

void Schema::add(const Schema& other) {
  for (const auto& s : other.sections()) sections_.push_back(s);
}

const Key* Schema::find_key(const std::string& dotted) const {
  static const std::regex index(R"(\[[0-9]+\])");
  const std::string plain = std::regex_replace(dotted, index, "");
  const std::size_t dot = plain.rfind('.');
  const std::string section = dot == std::string::npos ? "" : plain.substr(0, dot);
  const std::string name = dot == std::string::npos ? plain : plain.substr(dot + 1);
  const auto in = [&](const std::vector<Key>& keys) -> const Key* {
    for (const Key& k : keys) {
      if (k.name == name) return &k;
    }
    return nullptr;
  };
  const Section* s = find(section);
  if (!s) return nullptr;
  if (const Key* k = in(s->keys)) return k;
  for (const Variant& v : s->variants) {
    if (const Key* k = in(v.keys)) return k;
  }
  return nullptr;
}

std::vector<std::string> Schema::restart_keys() const {
  std::vector<std::string> out;
  for (const Section& s : sections_) {
    for (const Key& k : s.keys) {
      if (k.restart_may_change) out.push_back(s.path.empty() ? k.name : s.path + "." + k.name);
    }
  }
  return out;
}

const Section* Schema::find(const std::string& path) const {
  for (const auto& s : sections_) {
    if (path_matches(s.path, path)) return &s;
  }
  return nullptr;
}

std::vector<std::string> Schema::child_sections(const std::string& path) const {
  std::vector<std::string> names;
  for (const auto& s : sections_) {
    std::string child;
    if (is_below(s.path, path, &child) && child != "*" &&
        std::find(names.begin(), names.end(), child) == names.end()) {
      names.push_back(child);
    }
  }
  return names;
}

bool Schema::is_container(const std::string& path) const {
  for (const auto& s : sections_) {
    if (is_below(s.path, path, nullptr)) return true;
  }
  return false;
}

std::string type_name(Type type) {
  switch (type) {
    case Type::boolean:
      return "boolean";
    case Type::integer:
      return "integer";
    case Type::real:
      return "real";
    case Type::string:
      return "string";
    case Type::name:
      return "name";
    case Type::vec2:
      return "[x, y]";
    case Type::vec3:
      return "[x, y, z]";
    case Type::real_list:
      return "list of reals";
    case Type::vec2_list:
      return "list of [x, y]";
    case Type::vec3_list:
      return "list of [x, y, z]";
  }
  return "?";
}

}  // namespace seiche::config
