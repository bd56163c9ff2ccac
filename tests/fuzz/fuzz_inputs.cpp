#include "fuzz_inputs.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "casefile/case_schema.hpp"
#include "config/document.hpp"
#include "core/error.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/mesh.hpp"
#include "seismic/record_reader.hpp"

namespace seiche::fuzz {

namespace {

// "#set key=value" comment lines: the --set overrides of this input.
std::vector<std::string> overrides_in(const std::string& text) {
  std::vector<std::string> overrides;
  std::istringstream in(text);
  const std::string prefix = "#set ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) overrides.push_back(line.substr(prefix.size()));
  }
  return overrides;
}

void check_mesh(const fem::Mesh& mesh) {
  const auto node_ok = [&](int n) { return n >= 0 && n < mesh.nodes(); };
  const auto element_ok = [&](int e) { return e >= 0 && e < mesh.elements(); };
  for (int n : mesh.conn) {
    if (!node_ok(n)) throw std::logic_error("gmsh: element refers to node " + std::to_string(n));
  }
  for (const auto& [name, set] : mesh.node_sets) {
    for (int n : set) {
      if (!node_ok(n)) throw std::logic_error("gmsh: node set " + name + " has a bad node");
    }
  }
  for (const auto& [name, set] : mesh.element_sets) {
    for (int e : set) {
      if (!element_ok(e)) throw std::logic_error("gmsh: element set " + name + " is bad");
    }
  }
  for (const auto& [name, set] : mesh.face_sets) {
    for (const auto& f : set) {
      if (!element_ok(f.element)) throw std::logic_error("gmsh: face set " + name + " is bad");
    }
  }
}

void check_record(const seismic::Record& r) {
  if (r.t.size() < 2 || r.a.size() != r.t.size()) {
    throw std::logic_error("ground motion: accepted a record of " + std::to_string(r.t.size()) +
                           " times and " + std::to_string(r.a.size()) + " accelerations");
  }
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (!std::isfinite(r.t[i]) || !std::isfinite(r.a[i])) {
      throw std::logic_error("ground motion: accepted a non-finite sample " + std::to_string(i));
    }
    if (i > 0 && !(r.t[i] > r.t[i - 1])) {
      throw std::logic_error("ground motion: accepted times that do not increase at " +
                             std::to_string(i));
    }
  }
}

}  // namespace

bool case_file(std::string_view text) {
  const std::string source = "fuzz.toml";
  const std::string input(text);
  std::string resolved;
  try {
    const auto doc =
        config::Document::parse(input, source, casefile::case_schema(), overrides_in(input));
    resolved = doc.resolved_toml();
  } catch (const core::InputError&) {
    return false;
  }
  // resolved.toml is written for the user to rerun: it must be a valid case, and a fixed point.
  try {
    const auto again = config::Document::parse(resolved, source, casefile::case_schema());
    if (again.resolved_toml() != resolved) {
      throw std::logic_error("resolved TOML changes when resolved again:\n" + resolved +
                             "\nbecomes\n" + again.resolved_toml());
    }
  } catch (const core::InputError& e) {
    throw std::logic_error(std::string("resolved TOML is not a valid case: ") + e.what() + "\n" +
                           resolved);
  }
  return true;
}

bool gmsh(std::string_view text) {
  fem::Mesh mesh;
  try {
    fem::read_gmsh_text(std::string(text), "fuzz.msh", 0.01, 0, mesh);
  } catch (const core::InputError&) {
    return false;
  }
  check_mesh(mesh);
  return true;
}

bool ground_motion(std::string_view text) {
  seismic::ReadOptions at2, csv, column;
  at2.format = "peer_at2";
  csv.format = column.format = "csv";
  csv.units = column.units = "g";
  column.dt = 0.01;
  bool accepted = false;
  for (const seismic::ReadOptions* o : {&at2, &csv, &column}) {
    try {
      check_record(seismic::parse_record(text, "fuzz.rec", *o));
      accepted = true;
    } catch (const core::InputError&) {
    }
  }
  return accepted;
}

}  // namespace seiche::fuzz
