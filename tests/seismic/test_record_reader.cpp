// Ground-motion record readers: CSV tables and PEER .AT2 files, units, and clear errors with
// file:line:column for broken records.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "seismic/record_reader.hpp"

using namespace seiche;
using namespace seiche::seismic;

namespace {

ReadOptions csv(const std::string& units) {
  ReadOptions o;
  o.format = "csv";
  o.units = units;
  return o;
}

// The InputError message of parsing `text`, or "" if it parses.
std::string error_of(const std::string& text, const ReadOptions& o,
                     const std::string& source = "rec.csv") {
  try {
    parse_record(text, source, o);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const char* at2_nga =
    "PEER NGA STRONG MOTION DATABASE RECORD\n"
    "IMPERIAL VALLEY 5/19/40, EL CENTRO ARRAY #9, 180\n"
    "ACCELERATION TIME SERIES IN UNITS OF G\n"
    "NPTS=    5, DT=   .0100 SEC\n"
    "  .6300E-02  .3640E-02  .9900E-03\n"
    "  .4280E-02 -.1280E-02\n";

}  // namespace

TEST(RecordReader, CsvWithNamedColumnsAndUnitsOfG) {
  ReadOptions o = csv("g");
  o.time_column = "t_s";
  o.column = "ag_g";
  const Record r = parse_record("# a comment\nt_s,ag_g,other\n0,0.1,9\n0.02,-0.2,9\n", "r.csv", o);
  ASSERT_EQ(r.t.size(), 2u);
  EXPECT_DOUBLE_EQ(r.t[1], 0.02);
  EXPECT_DOUBLE_EQ(r.a[0], 0.1 * standard_gravity);
  EXPECT_DOUBLE_EQ(r.a[1], -0.2 * standard_gravity);
}

TEST(RecordReader, CsvColumnsByNumberWhitespaceAndScale) {
  ReadOptions o = csv("cm/s^2");
  o.column = "3";
  o.scale = 2.0;
  const Record r = parse_record("0.0  1  100\n0.5\t2\t-50\n1.0 3 25\n", "r.txt", o);
  ASSERT_EQ(r.a.size(), 3u);
  EXPECT_DOUBLE_EQ(r.a[0], 2.0);
  EXPECT_DOUBLE_EQ(r.a[1], -1.0);
  EXPECT_DOUBLE_EQ(r.t[2], 1.0);
}

TEST(RecordReader, SingleColumnWithDt) {
  ReadOptions o = csv("m/s^2");
  o.dt = 0.01;
  const Record r = parse_record("1\n2\n3\n", "r.csv", o);
  ASSERT_EQ(r.t.size(), 3u);
  EXPECT_DOUBLE_EQ(r.t[2], 0.02);
  EXPECT_DOUBLE_EQ(r.a[2], 3.0);
}

TEST(RecordReader, PeerAt2TakesUnitsAndStepFromItsHeader) {
  ReadOptions o;  // format auto: by the .AT2 extension
  const Record r = parse_record(at2_nga, "RSN6_IMPVALL.I_I-ELC180.AT2", o);
  ASSERT_EQ(r.t.size(), 5u);
  EXPECT_DOUBLE_EQ(r.t[4], 0.04);
  EXPECT_DOUBLE_EQ(r.a[0], 0.0063 * standard_gravity);
  EXPECT_DOUBLE_EQ(r.a[4], -0.00128 * standard_gravity);
}

TEST(RecordReader, PeerAt2OldHeaderAndExplicitUnits) {
  const std::string old =
      "PEER STRONG MOTION DATABASE RECORD\nTITLE\nACCELERATION TIME HISTORY IN CM/SEC/SEC\n"
      "   3   0.0050   NPTS, DT\n1.0 2.0\n3.0\n";
  ReadOptions o;
  o.format = "peer_at2";
  const Record r = parse_record(old, "x.txt", o);
  ASSERT_EQ(r.t.size(), 3u);
  EXPECT_DOUBLE_EQ(r.t[2], 0.01);
  EXPECT_DOUBLE_EQ(r.a[2], 0.03);
  o.units = "g";  // contradicts the header
  EXPECT_NE(error_of(old, o, "x.at2").find("the header says units of cm/s^2"), std::string::npos);
}

TEST(RecordReader, BadRecordsGiveFileLineColumnAndWhatToDo) {
  const auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  // a broken number: line 3, column 5
  std::string e = error_of("t,a\n0,1\n0.1,1.2x\n", csv("g"));
  EXPECT_TRUE(has(e, "rec.csv:3:5:") && has(e, "\"1.2x\" is not a finite number")) << e;
  e = error_of("0,1\n0.1,nan\n", csv("g"));
  EXPECT_TRUE(has(e, "rec.csv:2:5:")) << e;
  // finite in the file, not in m/s^2 (found by the fuzzer)
  e = error_of("0,0\n1,0.31e308\n", csv("g"));
  EXPECT_TRUE(has(e, "rec.csv:2:3:") && has(e, "overflows")) << e;
  // time going back
  e = error_of("0,1\n0.2,1\n0.1,1\n", csv("g"));
  EXPECT_TRUE(has(e, "rec.csv:3:1:") && has(e, "does not increase")) << e;
  // a short row
  e = error_of("0,1\n0.1\n", csv("g"));
  EXPECT_TRUE(has(e, "rec.csv:2:") && has(e, "column 2 is needed")) << e;
  // no units
  e = error_of("0,1\n0.1,1\n", csv(""));
  EXPECT_TRUE(has(e, "needs its units")) << e;
  // unknown column name, with a suggestion
  ReadOptions o = csv("g");
  o.column = "ag";
  e = error_of("t_s,ag_g\n0,1\n0.1,1\n", o);
  EXPECT_TRUE(has(e, "names no column") && has(e, "did you mean \"ag_g\"")) << e;
  // one sample
  e = error_of("0,1\n", csv("g"));
  EXPECT_TRUE(has(e, "at least 2")) << e;
  // AT2: truncated, too long, a velocity file, a broken header
  std::string at2 = at2_nga;
  e = error_of(at2.substr(0, at2.rfind(" -.128")) + "\n", ReadOptions{}, "r.AT2");
  EXPECT_TRUE(has(e, "NPTS = 5 but the file has 4 values")) << e;
  e = error_of(at2 + "0.1\n", ReadOptions{}, "r.AT2");
  EXPECT_TRUE(has(e, "r.AT2:7:1:") && has(e, "more values than NPTS")) << e;
  std::string vel = at2;
  vel.replace(vel.find("ACCELERATION"), 12, "VELOCITY");
  e = error_of(vel, ReadOptions{}, "r.AT2");
  EXPECT_TRUE(has(e, "r.AT2:3:1:") && has(e, "not an acceleration record")) << e;
  std::string head = at2;
  head.replace(head.find("NPTS="), 5, "N=");
  e = error_of(head, ReadOptions{}, "r.AT2");
  EXPECT_TRUE(has(e, "r.AT2:4:")) << e;
  std::string huge = at2;
  huge.replace(huge.find(".0100"), 5, "1e308");
  e = error_of(huge, ReadOptions{}, "r.AT2");
  EXPECT_TRUE(has(e, "sample times overflow")) << e;
  e = error_of("A\nB\n", ReadOptions{}, "r.AT2");
  EXPECT_TRUE(has(e, "4 header lines")) << e;
}

TEST(RecordReader, MissingFileSaysWhatToCheck) {
  try {
    read_record("/nonexistent/record.csv", csv("g"));
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/record.csv"), std::string::npos);
  }
}

TEST(Record, LinearBetweenSamplesAndZeroOutside) {
  Record r;
  r.t = {1.0, 2.0, 4.0};
  r.a = {1.0, 3.0, -1.0};
  EXPECT_DOUBLE_EQ(r(1.5), 2.0);
  EXPECT_DOUBLE_EQ(r(3.0), 1.0);
  EXPECT_DOUBLE_EQ(r(4.0), -1.0);
  EXPECT_DOUBLE_EQ(r(0.5), 0.0);
  EXPECT_DOUBLE_EQ(r(4.5), 0.0);
  EXPECT_DOUBLE_EQ(r.min_step(), 1.0);
}

// Reference: the record's provenance (Chopra, Appendix 6; tests/data/README.md): PGA 0.3188 g
// at t = 2.04 s (tolerance: that value's rounding to 4 digits).
TEST(Record, ElCentroPeakGroundAcceleration) {
  ReadOptions o = csv("g");
  o.column = "ag_g";
  const Record r =
      read_record(std::filesystem::path(SEICHE_SOURCE_DIR) / "tests/data/elcentro1940_ns.csv", o);
  const RecordSummary s = summarise(r);
  EXPECT_EQ(r.t.size(), 1560u);
  EXPECT_NEAR(s.pga / standard_gravity, 0.3188, 5e-5);
  EXPECT_NEAR(s.pga_time, 2.04, 1e-12);
}
