#include "app/input_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/strings.hpp"
#include "fem/case_names.hpp"

namespace seiche::app {

namespace {

namespace fs = std::filesystem;

// FNV-1a, 64 bits (Fowler, Noll & Vo): a change detector, not a cryptographic hash.
std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string describe(const std::string& key, const fs::path& dir, const std::string& file) {
  std::ifstream in(dir / file, std::ios::binary);
  if (!in) return fmt::format("{} = {}: missing", key, file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string bytes = text.str();
  return fmt::format("{} = {}: {} bytes, fnv1a64 {:016x}", key, file, bytes.size(), fnv1a64(bytes));
}

}  // namespace

std::string input_file_digest(const config::Document& doc) {
  const fs::path dir = fs::path(doc.source()).parent_path();
  const config::TableView root = doc.root();
  std::string digest;
  const auto ground = root.tables("ground_motion");
  for (std::size_t i = 0; i < ground.size(); ++i) {
    if (ground[i].string("type") != "record") continue;
    digest +=
        describe(fmt::format("ground_motion[{}].file", i), dir, ground[i].string("file")) + "\n";
  }
  if (!root.has_table("structure")) return digest;
  const config::TableView s = root.table("structure");
  if (s.has_table("mesh") &&
      fem::mesh_types().value(s.table("mesh").string("type")) == fem::MeshType::gmsh) {
    digest += describe("structure.mesh.file", dir, s.table("mesh").string("file")) + "\n";
  }
  const auto motions = s.tables("ground_motion");
  for (std::size_t i = 0; i < motions.size(); ++i) {
    digest += describe(fmt::format("structure.ground_motion[{}].file", i), dir,
                       motions[i].string("file")) +
              "\n";
  }
  return digest;
}

std::vector<std::string> changed_input_files(const std::string& before, const std::string& now) {
  const std::vector<std::string> old_lines = core::split(before, '\n');
  std::vector<std::string> changed;
  for (const std::string& line : core::split(now, '\n')) {
    if (line.empty()) continue;
    if (std::find(old_lines.begin(), old_lines.end(), line) == old_lines.end()) {
      changed.push_back(line);
    }
  }
  return changed;
}

}  // namespace seiche::app
