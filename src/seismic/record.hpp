#pragma once
// Ground-motion records: accelerations at increasing times, in m/s^2, read from a CSV table or a
// PEER NGA .AT2 file (record_reader.hpp), optionally baseline-corrected (baseline.hpp).
//
// Between samples the acceleration is linear (the usual assumption of strong-motion processing
// and of the exact piecewise-linear SDOF solution, Chopra 2012 §5.2); before the first and after
// the last sample the ground is at rest (a = 0).
#include <string>
#include <vector>

namespace seiche::seismic {

constexpr double standard_gravity = 9.80665;  // m/s^2, for records in units of g

struct Record {
  std::vector<double> t;  // s, strictly increasing
  std::vector<double> a;  // m/s^2
  std::string source;     // the file, for messages
  // Linear between samples, 0 outside [t.front(), t.back()].
  double operator()(double time) const;
  double duration() const { return t.empty() ? 0.0 : t.back() - t.front(); }
  // The shortest sample interval.
  double min_step() const;
};

// Peak ground acceleration |a|max and its time; velocity and displacement by exact integration
// of the piecewise-linear acceleration from rest.
struct RecordSummary {
  double pga = 0.0, pga_time = 0.0;  // m/s^2, s
  double pgv = 0.0, pgd = 0.0;       // m/s, m
  double end_velocity = 0.0, end_displacement = 0.0;
};
RecordSummary summarise(const Record& r);

// Velocity and displacement at the samples (from rest at t.front()); exact for linear
// acceleration between samples: v_{i+1} = v_i + h (a_i + a_{i+1}) / 2,
// d_{i+1} = d_i + h v_i + h^2 (2 a_i + a_{i+1}) / 6.
void integrate(const Record& r, std::vector<double>& v, std::vector<double>& d);

}  // namespace seiche::seismic
