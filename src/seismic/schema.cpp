#include "seismic/schema.hpp"

namespace seiche::seismic {

using namespace seiche::config;

std::vector<Key> record_file_keys() {
  return {
      required(string_key("file", "", "the record, relative to the case file")),
      name_key("format", "auto", {"auto", "csv", "peer_at2"},
               "csv: a table of numbers (comma, semicolon or space separated, # comments, an "
               "optional header row); peer_at2: a PEER NGA .AT2 file; auto: peer_at2 for .AT2 "
               "files, else csv"),
      optional(name_key("units", "", {"g", "m/s^2", "cm/s^2"},
                        "units of the record's accelerations (g = 9.80665 m/s^2); required for "
                        "csv, taken from the header of an .AT2 file")),
      string_key("time_column", "",
                 "csv: the time column, by header name or number from 1 (default \"1\"); none "
                 "when dt is set"),
      string_key("column", "",
                 "csv: the acceleration column, by header name or number from 1 (default "
                 "\"2\", or \"1\" when dt is set)"),
      at_least(real_key("dt", "0.0", "s",
                        "csv without a time column: the sample interval (samples from t = 0); "
                        "0: the file has a time column"),
               0.0),
      real_key("scale", "1.0", "", "factor on the accelerations (e.g. to a target PGA)"),
      name_key("baseline", "none", {"none", "constant", "linear", "quadratic"},
               "baseline correction: subtract the polynomial of this degree whose integral best "
               "fits the record's velocity (least squares; Boore & Bommer 2005)")};
}

namespace {

std::vector<Key> record_keys() {
  std::vector<Key> keys = record_file_keys();
  keys.insert(
      keys.end(),
      {at_least(real_key("start_time", "0.0", "s", "time of the record's first sample"), 0.0),
       name_key("after_end", "zero", {"zero", "refuse"},
                "a record that ends before [run] t_end: zero (no ground acceleration after its "
                "last sample; the ground keeps its last velocity) or refuse (an error)")});
  return keys;
}

}  // namespace

Section ground_motion_section() {
  return {
      .path = "ground_motion",
      .doc =
          "Ground motion of the whole case, one table per component (up to three): the "
          "structure is solved relative to the ground (-M iota a_g(t), theory-fem.md §16), the "
          "fluid in the tank frame (body force g - a_g(t)) or, with [fluid] frame = "
          "\"absolute\", with its fixed walls moving with the ground (theory.md \"Ground "
          "motion\"). Analytic motions are defined by their displacement d(t) = r(t) D(t) under "
          "a cosine ramp r, so that the ground starts at rest and oscillates about its start. "
          "The history t, a, v, d of every component goes to ground_motion.csv.",
      .keys = {required(name_key("type", "",
                                 std::vector<std::string>(std::begin(motion_type_names),
                                                          std::end(motion_type_names)),
                                 "record: a recorded acceleration; harmonic: a(t) = A sin(2 pi f "
                                 "t); sine_sweep: a linear sweep of amplitude A from f_start to "
                                 "f_end; ricker: a Ricker wavelet of peak A")),
               vec3_key("direction", "[1.0, 0.0, 0.0]", "",
                        "direction of the ground acceleration (normalised; 2D cases: in the x-z "
                        "plane)"),
               at_least(real_key("ramp", "0.0", "s",
                                 "length of the cosine ramp r(t) = (1 - cos(pi t / ramp)) / 2 "
                                 "that starts the motion (and ends one of finite duration); "
                                 "analytic motions need ramp > 0, at most [run] t_end"),
                        0.0)},
      .array = true,
      .discriminator = "type",
      .variants = {
          {"record", "A recorded ground acceleration (the formats of record_reader.hpp).",
           record_keys()},
          {"harmonic",
           "a(t) = A sin(2 pi f t) from the displacement -(A / w^2) sin(w t).",
           {required(real_key("amplitude", "", "m/s^2", "acceleration amplitude A")),
            required(above(real_key("frequency", "", "Hz", "frequency f"), 0.0)),
            optional(above(real_key("duration", "", "s",
                                    "length of the motion, its last `ramp` seconds ramping it "
                                    "down to rest (absent: to the end of the run)"),
                           0.0))}},
          {"sine_sweep",
           "A linear sweep of constant acceleration amplitude A, frequency from f_start to "
           "f_end over `duration`, ramped up and down by `ramp`.",
           {required(real_key("amplitude", "", "m/s^2", "acceleration amplitude A")),
            required(above(real_key("f_start", "", "Hz", "frequency at t = 0"), 0.0)),
            required(above(real_key("f_end", "", "Hz", "frequency at t = duration"), 0.0)),
            required(above(real_key("duration", "", "s", "length of the sweep"), 0.0))}},
          {"ricker",
           "a(t) = A (1 - 2 u^2) exp(-u^2), u = pi f (t - t0).",
           {required(real_key("amplitude", "", "m/s^2", "peak acceleration A")),
            required(above(real_key("frequency", "", "Hz", "peak frequency f"), 0.0)),
            required(above(real_key("peak_time", "", "s", "time t0 of the peak"), 0.0))}},
      }};
}

}  // namespace seiche::seismic
