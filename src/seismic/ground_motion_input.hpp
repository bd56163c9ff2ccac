#pragma once
// The top-level [[ground_motion]] of a case (seismic/schema.cpp) as one GroundMotion
// (ground_motion.hpp), read once and shared by every participant. Each component is checked
// against the run it drives, at the file:line:column of the key concerned:
// - a direction of zero length, or with a y part in a 2D case (2D lies in the x-z plane);
// - a ramp longer than the run, or an analytic motion without a ramp (it would not start at
//   rest), a harmonic or sweep shorter than its two ramps;
// - a record that ends before the run with after_end = "refuse" (with "zero": logged);
// - a record sampled coarser than 0.02 s is warned about (its peaks above the Nyquist frequency
//   1 / (2 dt) are lost).
// Records are read, scaled and baseline-corrected as [[structure.ground_motion]] ones are.
#include <filesystem>
#include <memory>

#include "config/table_view.hpp"
#include "seismic/ground_motion.hpp"
#include "seismic/record_reader.hpp"

namespace seiche::seismic {

// What the components are checked against.
struct MotionContext {
  std::filesystem::path case_dir;  // files resolve against it
  double t_end = 0.0;              // [run] t_end [s]
  int dim = 3;                     // 2: a 2D fluid (x-z plane)
};

// The coarsest record sampling accepted without a warning [s].
inline constexpr double coarse_record_step = 0.02;

// The file keys of a record's table (seismic/schema.hpp record_file_keys), as read options.
ReadOptions read_options(const config::TableView& t);

// nullptr when the case has no [[ground_motion]]; throws core::InputError as above.
std::shared_ptr<const GroundMotion> read_ground_motion(const config::TableView& root,
                                                       const MotionContext& context);

// Logs each component with its summary (after the whole case is read: a case refused later
// prints its one error line only).
void log_ground_motion(const GroundMotion& g);

// Writes ground_motion.csv: rows t, then a, v, d of every component [m/s^2, m/s, m] at
// k * interval from 0 to t_end (and t_end itself). Throws core::IoError.
void write_ground_motion_history(const std::filesystem::path& path, const GroundMotion& g,
                                 double t_end, double interval);

}  // namespace seiche::seismic
