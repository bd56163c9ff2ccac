// Replays the fuzzing seed corpus (tests/fuzz/corpus/) and the reproducers of bugs the fuzzers
// found (tests/fuzz/regressions/) through the fuzzers' own entry points, in every test build (and
// so under the asan preset): each input is accepted or gives an InputError, nothing else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_inputs.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path fuzz_dir = fs::path(SEICHE_SOURCE_DIR) / "tests" / "fuzz";

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") {
      files.push_back(entry.path());
    }
  }
  return files;
}

template <class Parse>
int replay(const std::string& target, Parse parse) {
  int count = 0;
  for (const auto& sub : {"corpus", "regressions"}) {
    for (const auto& path : files_in(fuzz_dir / sub / target)) {
      SCOPED_TRACE(path.string());
      EXPECT_NO_THROW(parse(read(path)));
      ++count;
    }
  }
  return count;
}

}  // namespace

TEST(FuzzCorpus, CaseFilesAreAcceptedOrGiveInputErrors) {
  EXPECT_GE(replay("case_file", seiche::fuzz::case_file), 5);
}

TEST(FuzzCorpus, GmshMeshesAreAcceptedOrGiveInputErrors) {
  EXPECT_GE(replay("gmsh", seiche::fuzz::gmsh), 3);
}

// The examples are valid, and their resolved TOML is a fixed point (fuzz_inputs.hpp).
TEST(FuzzCorpus, EveryExampleCaseIsAccepted) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SEICHE_SOURCE_DIR) / "cases")) {
    const fs::path toml = entry.path() / "case.toml";
    if (!fs::exists(toml)) continue;
    SCOPED_TRACE(toml.string());
    EXPECT_TRUE(seiche::fuzz::case_file(read(toml)));
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(FuzzCorpus, SeedMeshesAreAccepted) {
  for (const auto* name : {"plate_shell9.msh", "brick_hex20.msh", "brick_hex27.msh"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(seiche::fuzz::gmsh(read(fuzz_dir / "corpus" / "gmsh" / name)));
  }
}

// Bugs the fuzzers found: each input used to end in an exception other than InputError (a crash
// of `seiche`) and now gives one clear InputError.
namespace {

const std::string msh_header = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

}  // namespace

// std::string::erase(npos) threw std::out_of_range for a name without its closing quote.
TEST(FuzzRegression, GmshPhysicalNameWithoutQuotes) {
  EXPECT_FALSE(
      seiche::fuzz::gmsh(msh_header + "$PhysicalNames\n1\n2 1 \"plate\n$EndPhysicalNames\n"));
  EXPECT_FALSE(
      seiche::fuzz::gmsh(msh_header + "$PhysicalNames\n1\n2 1 plate\n$EndPhysicalNames\n"));
}

// std::vector(count) threw std::length_error for a negative count and std::bad_alloc (or ran out
// of memory) for a huge one.
TEST(FuzzRegression, GmshNodeBlockCounts) {
  EXPECT_FALSE(seiche::fuzz::gmsh(msh_header + "$Nodes\n1 1 1 1\n2 1 0 -1\n$EndNodes\n"));
  EXPECT_FALSE(seiche::fuzz::gmsh(msh_header + "$Nodes\n1 1 1 1\n2 1 0 1000000000000\n1\n"));
}

// std::abs(INT_MIN) is undefined behaviour (signed overflow).
TEST(FuzzRegression, GmshPhysicalTagIntMin) {
  EXPECT_FALSE(seiche::fuzz::gmsh(msh_header + "$Entities\n0 0 1 0\n1 0 0 0 1 1 0 1 -2147483648 0\n"
                                               "$EndEntities\n"));
}

// toml++ 3.3 asserts in parse_key() that a table header starts with a key character; built with
// its assertions on (the fuzz build, before TOML_ASSERT was switched off) this aborted. With
// Debian's library it is a parse error, which must reach the user as one InputError.
TEST(FuzzRegression, TableHeaderThatDoesNotStartWithAKey) {
  for (const char* text : {"[[[fluid.blocks]]]\n", "[=run]\n", "[run]\n[#]\n", "[.run]\n"}) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(seiche::fuzz::case_file(text));
  }
}

// toml++ 3.3 reaches TOML_UNREACHABLE for some non-ASCII characters outside strings
// (tests/fuzz/ubsan_ignorelist.txt); with Debian's library they must give one InputError.
TEST(FuzzRegression, NonAsciiAfterAValue) {
  for (const char* text : {"[run]\nt_end = -0.\u02e2\n", "[run]\nt_end = 1\u00b2\n",
                           "[run]\nt_end = [1\u3000]\n", "[run]\nname = \"\u00e9\" \u2c00\n"}) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(seiche::fuzz::case_file(text));
  }
}

TEST(FuzzCorpus, GroundMotionRecordsAreAcceptedOrGiveInputErrors) {
  EXPECT_GE(replay("ground_motion", seiche::fuzz::ground_motion), 3);
}
