#pragma once
// Readers of ground-motion records (acceleration time series):
//
// - csv: a table of numbers separated by commas, semicolons, tabs or spaces; lines starting
//   with '#' are comments; an optional first row of column names (no field a number). The time
//   column and the acceleration column are named or numbered (from 1); without a time column the
//   samples are `dt` apart from t = 0. The units must be stated (no silent default).
// - peer_at2: the PEER NGA strong-motion format: two title lines, a line with the units
//   ("ACCELERATION TIME SERIES IN UNITS OF G"), a line "NPTS= 4000, DT= .0050 SEC" (or the
//   older "4000 .0050 NPTS, DT"), then NPTS values, any number per line.
//
// Bad input throws core::InputError naming source:line:column, what is wrong and what to do.
#include <filesystem>
#include <string>
#include <string_view>

#include "seismic/record.hpp"

namespace seiche::seismic {

struct ReadOptions {
  std::string format = "auto";  // csv | peer_at2 | auto (".at2" files: peer_at2, else csv)
  std::string units;            // g | m/s^2 | cm/s^2; csv: required; AT2: from its header
  std::string time_column;      // csv: name or number; "" = 1 (none when dt > 0)
  std::string column;           // csv: acceleration column; "" = 2 (1 when dt > 0)
  double dt = 0.0;              // csv without a time column: sample interval [s]
  double scale = 1.0;           // factor on the accelerations
};

// The accepted names of `units`.
const char* const* unit_names();
// Acceleration in m/s^2 per unit of `units` (g: standard gravity); InputError if unknown.
double unit_factor(const std::string& units);

Record parse_record(std::string_view text, const std::string& source, const ReadOptions& options);
// Reads a file; InputError if it cannot be read.
Record read_record(const std::filesystem::path& path, const ReadOptions& options);

}  // namespace seiche::seismic
