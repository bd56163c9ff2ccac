#pragma once
// The ground motion of a case: up to three components (top-level [[ground_motion]],
// ground_motion_input.hpp), each a direction and a scalar motion, acting on every participant
// (docs/theory.md "Ground motion"; docs/theory-fem.md §16). A component is either
//
// - analytic: d(t) = r(t) D(t), a shape D (harmonic.hpp, sine_sweep.hpp, ricker.hpp) under a
//   smooth envelope r (envelope.hpp); velocity and acceleration are its exact derivatives
//   v = r' D + r D', a = r'' D + 2 r' D' + r D'';
// - sampled (a record): the acceleration linear between samples (record.hpp), velocity and
//   displacement its exact integrals from rest (the trapezoid rule for v, exact for the
//   piecewise-linear a: seismic::integrate); before the first sample the ground is at rest, after
//   the last one a = 0 and the ground keeps its last velocity (after_end = "zero").
//
// Evaluating a component is a handful of operations (a binary search for a record): callers in
// hot paths evaluate it once per step or stage, never per particle.
#include <string>
#include <variant>
#include <vector>

#include "core/types.hpp"
#include "seismic/envelope.hpp"
#include "seismic/harmonic.hpp"
#include "seismic/record.hpp"
#include "seismic/ricker.hpp"
#include "seismic/sine_sweep.hpp"

namespace seiche::seismic {

// Ground displacement [m], velocity [m/s] and acceleration [m/s^2] at one time.
struct Kinematics {
  Vec3 d = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
};

using Shape = std::variant<Harmonic, SineSweep, Ricker>;

struct AnalyticMotion {
  Shape shape;
  Envelope envelope;
  Scalar3 at(double t) const;
};

// A record's samples with their integrals, from rest at t.front().
class SampledMotion {
 public:
  SampledMotion() = default;
  // The record shifted to start at `start` [s], its accelerations times the up-ramp of `ramp`
  // [s] (envelope.hpp); a record whose first sample is not 0 gets a zero sample one interval
  // before it (the ground at rest before the record).
  SampledMotion(const Record& r, double start, double ramp);
  Scalar3 at(double t) const;
  const std::vector<double>& times() const { return r_.t; }
  const std::vector<double>& accelerations() const { return r_.a; }
  double end_time() const { return r_.t.back(); }
  double min_step() const { return r_.min_step(); }

 private:
  Record r_;  // shifted and ramped
  std::vector<double> v_, d_;
};

struct Component {
  Vec3 direction = Vec3::UnitX();  // unit vector
  std::variant<AnalyticMotion, SampledMotion> motion;
  std::string name;     // "harmonic", "ricker", ... or the record's file, for messages
  std::string summary;  // what the log says of it (its peaks, how it ends)
  Scalar3 at(double t) const;
};

class GroundMotion {
 public:
  void add(Component c) { components_.push_back(std::move(c)); }
  bool empty() const { return components_.empty(); }
  const std::vector<Component>& components() const { return components_; }
  // sum_k direction_k a_k(t) [m/s^2].
  Vec3 acceleration(double t) const;
  Kinematics at(double t) const;

 private:
  std::vector<Component> components_;
};

}  // namespace seiche::seismic
