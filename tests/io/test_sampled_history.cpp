// CSV rows at exact times (run/sampled_history.hpp). References are analytic: a linear signal
// v(t) = a + b t is reproduced exactly by linear interpolation between any two samples, and the
// trailing mean of n rows of it is v(t - (n - 1) interval / 2); tolerance 1e-8: the CSV's 10
// significant digits.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "csv_rows.hpp"
#include "run/sampled_history.hpp"
#include "temp_folder.hpp"

using namespace seiche;
namespace fs = std::filesystem;

namespace {

constexpr double kCsvDigits = 1e-8;  // values near 1 printed with 10 significant digits

class SampledHistory : public test::TempFolder {};

double signal(double t) {
  return 3.0 - 2.5 * t;
}

// Sample times of uneven steps between 0 and 0.1 s: 0.0031, 0.0057 ... (never on a row time).
std::vector<double> uneven_times() {
  std::vector<double> t = {0.0};
  for (int k = 1; t.back() < 0.1; ++k) t.push_back(t.back() + 0.0013 + 0.0011 * (k % 3));
  return t;
}

run::SampledHistory history(const fs::path& path, int average_rows, std::size_t resume_rows = 0) {
  const auto columns = run::SampledHistory::columns({"v [m]"}, average_rows, 0.005);
  auto csv = resume_rows ? std::make_unique<io::CsvWriter>(path, columns, resume_rows)
                         : std::make_unique<io::CsvWriter>(path, columns);
  return {std::move(csv), 0.005, average_rows};
}

}  // namespace

TEST_F(SampledHistory, RowsAtExactMultiplesReproduceALinearSignal) {
  {
    auto h = history(dir_ / "v.csv", 1);
    for (double t : uneven_times()) h.sample(t, {signal(t)});
  }
  const auto r = test::csv_rows(dir_ / "v.csv");
  ASSERT_GE(r.size(), 20u);
  for (std::size_t k = 0; k < r.size(); ++k) {
    EXPECT_NEAR(r[k][0], 0.005 * static_cast<double>(k), kCsvDigits) << "row " << k;
    EXPECT_NEAR(r[k][1], signal(r[k][0]), kCsvDigits) << "row " << k;
  }
}

TEST_F(SampledHistory, StepsLongerThanTheIntervalGiveEveryRow) {
  {
    auto h = history(dir_ / "v.csv", 1);
    for (double t : {0.0, 0.0123, 0.05, 0.0501}) h.sample(t, {signal(t)});
  }
  const auto r = test::csv_rows(dir_ / "v.csv");
  ASSERT_EQ(r.size(), 11u);  // 0, 0.005, ..., 0.05
  EXPECT_NEAR(r[10][0], 0.05, 1e-15);
  EXPECT_NEAR(r[7][1], signal(0.035), kCsvDigits);
}

TEST_F(SampledHistory, FirstSampleOffARowTimeWritesNoRow) {
  {
    auto h = history(dir_ / "v.csv", 1);
    h.sample(0.0072, {1.0});
    h.sample(0.0072, {5.0});  // the same time again (a forced output): ignored
    h.sample(0.0112, {2.0});
  }
  const auto r = test::csv_rows(dir_ / "v.csv");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0][0], 0.01, 1e-15);
  EXPECT_NEAR(r[0][1], 1.0 + (2.0 - 1.0) * (0.01 - 0.0072) / (0.0112 - 0.0072), kCsvDigits);
}

TEST_F(SampledHistory, NanAtEitherEndGivesNan) {
  {
    auto h = history(dir_ / "v.csv", 1);
    h.sample(0.0, {std::nan("")});
    h.sample(0.006, {1.0});
    h.sample(0.012, {2.0});
  }
  const auto r = test::csv_rows(dir_ / "v.csv");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(std::isnan(r[0][1]));
  EXPECT_TRUE(std::isnan(r[1][1]));  // between NaN at 0 and 1.0 at 0.006
  EXPECT_FALSE(std::isnan(r[2][1]));
}

TEST_F(SampledHistory, TrailingMeanOfALinearSignalLagsHalfItsWindow) {
  constexpr int n = 4;
  EXPECT_EQ(run::SampledHistory::columns({"p1 [Pa]"}, n, 0.005),
            (std::vector<std::string>{"t [s]", "p1 [Pa]", "p1 avg 20 ms [Pa]"}));
  {
    auto h = history(dir_ / "v.csv", n);
    for (double t : uneven_times()) h.sample(t, {signal(t)});
  }
  const auto r = test::csv_rows(dir_ / "v.csv");
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double rows_averaged = static_cast<double>(std::min<std::size_t>(k + 1, n));
    const double lag = 0.5 * (rows_averaged - 1.0) * 0.005;
    EXPECT_NEAR(r[k][2], signal(r[k][0] - lag), kCsvDigits) << "row " << k;
  }
}

// Reference: the uninterrupted history. Its state written after 15 samples and read into a new
// history that continues the file gives the same file, byte for byte.
TEST_F(SampledHistory, StateContinuesBitwise) {
  const std::vector<double> times = uneven_times();
  {
    auto whole = history(dir_ / "whole.csv", 3);
    for (double t : times) whole.sample(t, {signal(t)});
  }
  std::size_t rows_then = 0;
  {
    auto first = history(dir_ / "part.csv", 3);
    for (std::size_t i = 0; i < 15; ++i) first.sample(times[i], {signal(times[i])});
    io::CheckpointWriter w(dir_ / "c.h5");
    first.write_state(w, "probes/");
    w.commit();
    rows_then = first.csv().rows();
    first.sample(times[15], {99.0});  // written after the checkpoint: cut on restart
  }
  auto next = history(dir_ / "part.csv", 3, rows_then);
  next.read_state(io::CheckpointReader(dir_ / "c.h5"), "probes/");
  for (std::size_t i = 15; i < times.size(); ++i) next.sample(times[i], {signal(times[i])});
  EXPECT_EQ(test::slurp(dir_ / "part.csv"), test::slurp(dir_ / "whole.csv"));
}

TEST_F(SampledHistory, StateOfAnotherHistoryIsRefused) {
  {
    auto two = history(dir_ / "v.csv", 2);
    two.sample(0.0, {1.0});
    io::CheckpointWriter w(dir_ / "c.h5");
    two.write_state(w, "probes/");
    w.commit();
  }
  auto plain = history(dir_ / "w.csv", 5);
  EXPECT_THROW(plain.read_state(io::CheckpointReader(dir_ / "c.h5"), "probes/"), core::InputError);
  EXPECT_THROW(plain.read_state(io::CheckpointReader(dir_ / "c.h5"), "none/"), core::InputError);
}
