#pragma once
// The case-file schema, declared once in code (docs/architecture.md): for each key
// its type, default, SI unit, allowed range or names, and a one-line doc. The same schema drives
// validation (`seiche check`), default filling (resolved.toml) and the reference (`seiche doc`).
//
// Each part of seiche declares its own sections (sph:: the [fluid...] ones, fem:: the
// [structure...] ones); the app assembles them into one Schema.
#include <optional>
#include <string>
#include <vector>

namespace seiche::config {

enum class Type {
  boolean,
  integer,
  real,
  string,
  name,       // one of Key::choices
  vec2,       // [x, y]
  vec3,       // [x, y, z]
  real_list,  // [a, b, ...]
  vec2_list,  // [[x, y], ...]
  vec3_list,  // [[x, y, z], ...]
};

struct Key {
  std::string name;
  Type type = Type::real;
  std::string doc;
  std::string unit;  // SI unit; "" when dimensionless
  // Default as a TOML value literal ("0.1", "\"wendland_c2\"", "[0.0, 0.0, -9.81]").
  // Absent: the key is required, unless `optional` is set (then it may stay absent).
  std::optional<std::string> default_value;
  bool optional = false;
  std::optional<double> min;  // applies to every component of vectors and lists
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // for Type::name
  // A restart (`seiche run --restart`) may continue with another value: how far to run, how
  // often to report or checkpoint, and what gets a failed run past its failure without changing
  // the solution before it. Every other key must equal the checkpoint's.
  bool restart_may_change = false;
};

// Key-building helpers that read like the schema table in docs/case-file.md.
Key real_key(std::string name, std::string default_value, std::string unit, std::string doc);
Key int_key(std::string name, std::string default_value, std::string doc);
Key bool_key(std::string name, bool default_value, std::string doc);
Key name_key(std::string name, std::string default_value, std::vector<std::string> choices,
             std::string doc);
Key string_key(std::string name, std::string default_value, std::string doc);
Key vec3_key(std::string name, std::string default_value, std::string unit, std::string doc);
Key required(Key key);              // no default: must be given
Key optional(Key key);              // no default: may be absent
Key at_least(Key key, double min);  // min <= value
Key above(Key key, double min);     // min < value
Key at_most(Key key, double max);   // value <= max
Key below(Key key, double max);     // value < max
Key typed(Key key, Type type);      // change the type (e.g. to a list)
Key on_restart(Key key);            // a restart may change it (Key::restart_may_change)

struct Variant {
  std::string name;  // value of the discriminator key
  std::string doc;
  std::vector<Key> keys;  // keys in addition to the section's common keys
};

struct Section {
  // Dotted path. A "*" segment matches any user-chosen name ("structure.materials.*").
  // "" is the top level of the file.
  std::string path;
  std::string doc;
  std::vector<Key> keys;
  bool array = false;     // [[path]]: an array of tables
  bool optional = false;  // may be absent; a non-optional absent section is created with defaults
  // For tables whose further keys depend on one discriminating key (e.g. shape = "box").
  std::string discriminator;
  std::vector<Variant> variants;
};

class Schema {
 public:
  void add(Section section) { sections_.push_back(std::move(section)); }
  void add(const Schema& other);
  const std::vector<Section>& sections() const { return sections_; }
  // Section whose path matches `path` (with "*" wildcards), or nullptr.
  const Section* find(const std::string& path) const;
  // Names of the sections directly under `path` (their last path segment).
  std::vector<std::string> child_sections(const std::string& path) const;
  // True when some section lies under `path` (a pure container like [structure]).
  bool is_container(const std::string& path) const;
  // The key at a dotted path of a case ("fluid.time.cfl", "fluid.blocks[0].origin[2]": array
  // indices are skipped), in its section or one of its variants; nullptr when none.
  const Key* find_key(const std::string& dotted) const;
  // The dotted paths of the keys a restart may change ("run.t_end", "checkpoint.keep", ...).
  std::vector<std::string> restart_keys() const;

 private:
  std::vector<Section> sections_;
};

// Markdown reference of the schema (`seiche doc`, docs/case-file.md).
std::string to_markdown(const Schema& schema);

std::string type_name(Type type);

}  // namespace seiche::config
