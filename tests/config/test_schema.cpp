// Case-file schema engine: types, ranges, names, unknown keys with suggestions, defaults,
// required keys, arrays of tables with variants, --set overrides, positions in messages.
#include <gtest/gtest.h>

#include "config/document.hpp"
#include "core/error.hpp"

using namespace seiche::config;

namespace {

Schema test_schema() {
  Schema s;
  s.add({.path = "", .doc = "top", .keys = {int_key("version", "1", "format")}});
  s.add({.path = "fluid",
         .doc = "fluid",
         .keys = {required(above(real_key("dp", "", "m", "spacing"), 0.0)),
                  name_key("kernel", "wendland_c2", {"wendland_c2", "cubic_spline"}, "kernel"),
                  vec3_key("gravity", "[0.0, 0.0, -9.81]", "m/s^2", "g"),
                  optional(real_key("c0", "", "m/s", "sound speed"))}});
  s.add({.path = "fluid.time",
         .doc = "time",
         .keys = {on_restart(at_most(above(real_key("cfl", "0.2", "", "CFL"), 0.0), 1.0))}});
  s.add({.path = "blocks",
         .doc = "blocks",
         .keys = {required(name_key("shape", "", {"box", "sphere"}, "shape"))},
         .array = true,
         .discriminator = "shape",
         .variants = {{"box", "box", {required(vec3_key("min", "", "m", "lo"))}},
                      {"sphere", "sphere", {real_key("radius", "1.0", "m", "r")}}}});
  return s;
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    Document::parse(text, "case.toml", test_schema(), overrides);
  } catch (const seiche::core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Schema, FillsDefaultsAndReadsValues) {
  const auto doc = Document::parse("[fluid]\ndp = 0.01\n", "case.toml", test_schema());
  const TableView fluid = doc.root().table("fluid");
  EXPECT_DOUBLE_EQ(fluid.real("dp"), 0.01);
  EXPECT_EQ(fluid.string("kernel"), "wendland_c2");
  EXPECT_DOUBLE_EQ(fluid.vec3("gravity").z(), -9.81);
  EXPECT_FALSE(fluid.has("c0"));
  EXPECT_DOUBLE_EQ(fluid.table("time").real("cfl"), 0.2);  // absent section created
  EXPECT_EQ(doc.root().integer("version"), 1);
  EXPECT_NE(doc.resolved_toml().find("cfl = 0.2"), std::string::npos);
}

TEST(Schema, IntegerAcceptedForReal) {
  const auto doc = Document::parse("[fluid]\ndp = 1\n", "case.toml", test_schema());
  EXPECT_DOUBLE_EQ(doc.root().table("fluid").real("dp"), 1.0);
}

TEST(Schema, UnknownKeySuggestsNearest) {
  EXPECT_EQ(error_of("[fluid]\ndp = 0.01\nkernal = \"x\"\n"),
            "case.toml:3:10: [fluid.kernal] unknown key \"kernal\" (did you mean \"kernel\"?)");
}

TEST(Schema, UnknownNameListsValidOnes) {
  EXPECT_EQ(error_of("[fluid]\ndp = 0.01\nkernel = \"wendlan\"\n"),
            "case.toml:3:10: [fluid.kernel] unknown kernel \"wendlan\"; valid: wendland_c2, "
            "cubic_spline (did you mean \"wendland_c2\"?)");
}

TEST(Schema, WrongTypeOutOfRangeAndMissing) {
  EXPECT_NE(error_of("[fluid]\ndp = \"small\"\n").find("[fluid.dp] expected a number in m"),
            std::string::npos);
  EXPECT_NE(error_of("[fluid]\ndp = -1.0\n").find("-1 is out of range: must be > 0 in m"),
            std::string::npos);
  EXPECT_NE(error_of("[fluid]\n").find("[fluid.dp] missing required key \"dp\""),
            std::string::npos);
  EXPECT_NE(error_of("[fluid]\ndp = 0.1\ngravity = [0, 1]\n").find("got 2 values"),
            std::string::npos);
  EXPECT_NE(error_of("[fluid]\ndp = 0.1\n[fluid.time]\ncfl = 1.5\n").find("must be <= 1"),
            std::string::npos);
}

TEST(Schema, InvalidTomlGivesLineAndColumn) {
  EXPECT_EQ(error_of("[fluid]\ndp = = 1\n").rfind("case.toml:2:", 0), 0u);
}

TEST(Schema, ArraysOfTablesWithVariants) {
  const auto doc = Document::parse(
      "[fluid]\ndp = 0.1\n[[blocks]]\nshape = \"box\"\nmin = [0, 0, 0]\n[[blocks]]\nshape = "
      "\"sphere\"\n",
      "case.toml", test_schema());
  const auto blocks = doc.root().tables("blocks");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_DOUBLE_EQ(blocks[1].real("radius"), 1.0);
  EXPECT_NE(error_of("[fluid]\ndp = 0.1\n[[blocks]]\nshape = \"box\"\nradius = 2\n")
                .find("[blocks.radius] unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of("[fluid]\ndp = 0.1\n[[blocks]]\nshape = \"cube\"\n").find("unknown shape \"cube\""),
      std::string::npos);
}

TEST(Schema, OverridesApplyBeforeValidation) {
  const auto doc = Document::parse("[fluid]\ndp = 0.1\n", "case.toml", test_schema(),
                                   {"fluid.dp=0.05", "fluid.kernel=cubic_spline"});
  EXPECT_DOUBLE_EQ(doc.root().table("fluid").real("dp"), 0.05);
  EXPECT_EQ(doc.root().table("fluid").string("kernel"), "cubic_spline");
  EXPECT_NE(error_of("[fluid]\ndp = 0.1\n", {"fluid.dpp=1"}).find("did you mean \"dp\""),
            std::string::npos);
}

TEST(Schema, FailReportsKeyPosition) {
  const auto doc = Document::parse("[fluid]\ndp = 0.1\n", "case.toml", test_schema());
  try {
    doc.root().table("fluid").fail("dp", "too coarse");
    FAIL();
  } catch (const seiche::core::InputError& e) {
    EXPECT_STREQ(e.what(), "case.toml:2:6: [fluid.dp] too coarse");
  }
}

// A restart compares the checkpoint's resolved case with the one being run: every differing
// leaf, with both values (floats in their shortest exact text), and nothing for equal cases.
TEST(Schema, CaseDifferencesListChangedAddedAndRemovedKeys) {
  const std::string a = "[fluid]\ndp = 0.0028575\n[[fluid.blocks]]\nshape = \"box\"\n";
  const std::string b =
      "[fluid]\ndp = 0.002\n[[fluid.blocks]]\nshape = \"box\"\n[[fluid.blocks]]\nshape = \"box\"\n";
  EXPECT_TRUE(seiche::config::case_differences(a, a).empty());
  const auto d = seiche::config::case_differences(a, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "fluid.blocks[1].shape: (absent) -> 'box'");
  EXPECT_EQ(d[1], "fluid.dp: 0.0028575 -> 0.002");
}

// The keys a restart may change are flagged in the schema itself; a case difference's key path
// (array indices and vector components included) finds its key, in a variant too.
TEST(Schema, RestartKeysAreFlaggedInTheSchema) {
  const Schema s = test_schema();
  EXPECT_EQ(s.restart_keys(), std::vector<std::string>{"fluid.time.cfl"});
  ASSERT_NE(s.find_key("fluid.time.cfl"), nullptr);
  EXPECT_TRUE(s.find_key("fluid.time.cfl")->restart_may_change);
  ASSERT_NE(s.find_key("fluid.gravity[2]"), nullptr);
  EXPECT_FALSE(s.find_key("fluid.gravity[2]")->restart_may_change);
  ASSERT_NE(s.find_key("blocks[1].radius"), nullptr);
  EXPECT_EQ(s.find_key("blocks[1].radius")->unit, "m");
  EXPECT_EQ(s.find_key("version")->name, "version");
  EXPECT_EQ(s.find_key("fluid.viscosity"), nullptr);
  EXPECT_EQ(s.find_key("nowhere.cfl"), nullptr);
  EXPECT_NE(to_markdown(s).find("apart from these keys: `fluid.time.cfl`"), std::string::npos);
}
