#include "run/sampled_history.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace seiche::run {

namespace {

// Row times within this fraction of the interval of a sample count as reached (a participant
// that lands on a row time may miss it by rounding).
constexpr double kTimeTolerance = 1e-9;

}  // namespace

SampledHistory::SampledHistory(std::unique_ptr<io::CsvWriter> csv, double interval,
                               int average_rows)
    : csv_(std::move(csv)), interval_(interval), average_rows_(std::max(1, average_rows)) {
  if (!(interval_ > 0.0)) throw std::invalid_argument("SampledHistory: interval must be > 0");
}

std::vector<std::string> SampledHistory::columns(const std::vector<std::string>& names,
                                                 int average_rows, double interval) {
  std::vector<std::string> out = {"t [s]"};
  for (const std::string& name : names) {
    out.push_back(name);
    if (average_rows > 1) {
      // "p1@(...) [Pa]" -> "p1@(...) avg 1 ms [Pa]": the unit stays last.
      const auto unit = name.rfind(" [");
      const std::string window = fmt::format(" avg {:g} ms", 1e3 * average_rows * interval);
      out.push_back(unit == std::string::npos ? name + window
                                              : name.substr(0, unit) + window + name.substr(unit));
    }
  }
  return out;
}

void SampledHistory::sample(double t, const std::vector<double>& values) {
  const double tolerance = kTimeTolerance * interval_;
  if (sampled_ && t <= last_t_) return;  // this time was sampled (a forced output after a step)
  if (!sampled_) {
    const double k = std::floor(t / interval_ + kTimeTolerance);
    if (std::abs(t - k * interval_) <= tolerance) row(t, values);
    next_row_ = static_cast<std::int64_t>(k) + 1;
  } else {
    for (double tk = next_row_ * interval_; tk <= t + tolerance; tk = ++next_row_ * interval_) {
      // v(t_k) = v_a + (v_b - v_a) (t_k - t_a) / (t_b - t_a)
      const double f = std::clamp((tk - last_t_) / (t - last_t_), 0.0, 1.0);
      std::vector<double> at(values.size());
      for (std::size_t c = 0; c < values.size(); ++c) {
        at[c] = last_values_[c] + (values[c] - last_values_[c]) * f;
      }
      row(tk, at);
    }
  }
  sampled_ = true;
  last_t_ = t;
  last_values_ = values;
}

// One row at t: the values and, when averaging, each followed by its trailing mean.
void SampledHistory::row(double t, const std::vector<double>& values) {
  const std::size_t n = values.size();
  const auto rows = static_cast<std::size_t>(average_rows_);
  std::vector<double> out = {t};
  if (rows == 1) {
    out.insert(out.end(), values.begin(), values.end());
    csv_->row(out);
    return;
  }
  window_.resize(rows * n, 0.0);
  const std::size_t slot = static_cast<std::size_t>(window_rows_) % rows;
  std::copy(values.begin(), values.end(), window_.begin() + static_cast<std::ptrdiff_t>(slot * n));
  ++window_rows_;
  const std::size_t filled = std::min(rows, static_cast<std::size_t>(window_rows_));
  for (std::size_t c = 0; c < n; ++c) {
    double sum = 0.0;
    for (std::size_t j = 0; j < filled; ++j) sum += window_[j * n + c];
    out.push_back(values[c]);
    out.push_back(sum / static_cast<double>(filled));
  }
  csv_->row(out);
}

void SampledHistory::write_state(io::CheckpointWriter& w, const std::string& group) const {
  w.write(group + "last_t", sampled_ ? last_t_ : std::nan(""));
  w.write(group + "last_values", std::span<const double>(last_values_));
  w.write(group + "next_row", next_row_);
  w.write(group + "window", std::span<const double>(window_));
  w.write(group + "window_rows", window_rows_);
}

void SampledHistory::read_state(const io::CheckpointReader& r, const std::string& group) {
  if (!r.has(group + "last_t")) {
    throw core::InputError(r.path().string() + ": no " + group + " state of the sampled history " +
                           csv_->path().filename().string() +
                           " (written by another version or kind of run?)");
  }
  last_t_ = r.real(group + "last_t");
  sampled_ = !std::isnan(last_t_);
  last_values_ = r.doubles(group + "last_values");
  next_row_ = r.integer(group + "next_row");
  window_ = r.doubles(group + "window");
  window_rows_ = r.integer(group + "window_rows");
  const std::size_t values = (csv_->columns() - 1) / (average_rows_ > 1 ? 2 : 1);
  if ((sampled_ && last_values_.size() != values) ||
      (!window_.empty() && window_.size() != values * static_cast<std::size_t>(average_rows_))) {
    throw core::InputError(r.path().string() + ": the state of " +
                           csv_->path().filename().string() +
                           " does not fit this case (other probes or averaging window)");
  }
}

}  // namespace seiche::run
