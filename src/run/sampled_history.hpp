#pragma once
// A CSV history whose rows lie at exact times k * interval (k = 0, 1, 2, ...), as a measured
// record does, although the steps that produce the values have other lengths: each row is
// interpolated linearly in time between the two samples (steps) around it,
//   v(t_k) = v_a + (v_b - v_a) (t_k - t_a) / (t_b - t_a),   t_a < t_k <= t_b,
// a NaN at either end giving NaN. With `average_rows` n > 1 every value column is followed by
// its trailing moving average over the last n rows, (1/n) sum_{j=k-n+1..k} v(t_j) (the mean of
// the rows so far while fewer than n have been written): a box filter of window n * interval,
// whose output lags the signal by (n - 1) interval / 2.
//
// Its state (the last sample, the next row, the averaging window) goes into a checkpoint group
// so that a restart continues the rows bitwise.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/checkpoint_file.hpp"
#include "io/csv_writer.hpp"

namespace seiche::run {

class SampledHistory {
 public:
  // `csv` has 1 + values * (average_rows > 1 ? 2 : 1) columns (see columns()).
  SampledHistory(std::unique_ptr<io::CsvWriter> csv, double interval, int average_rows);
  // The header: "t [s]" then each name, followed by its average's name when averaging.
  static std::vector<std::string> columns(const std::vector<std::string>& names, int average_rows,
                                          double interval);

  // The values at time t (later than the previous sample): writes the rows due in
  // (previous t, t], or the row at t itself for the first sample when t is a row time.
  void sample(double t, const std::vector<double>& values);
  const io::CsvWriter& csv() const { return *csv_; }

  // Datasets `group`last_t, last_values, next_row, window, window_rows.
  void write_state(io::CheckpointWriter& w, const std::string& group) const;
  // Throws InputError when the datasets are missing or do not fit this history.
  void read_state(const io::CheckpointReader& r, const std::string& group);

 private:
  void row(double t, const std::vector<double>& values);

  std::unique_ptr<io::CsvWriter> csv_;
  double interval_;
  int average_rows_;
  bool sampled_ = false;
  double last_t_ = 0.0;
  std::vector<double> last_values_;
  std::int64_t next_row_ = 0;     // k of the next row time k * interval
  std::vector<double> window_;    // the last average_rows rows, a ring
  std::int64_t window_rows_ = 0;  // rows pushed into the ring so far
};

}  // namespace seiche::run
