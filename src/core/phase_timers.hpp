#pragma once
// Wall-clock accumulators by named phase (neighbour search, forces, integration, output, ...),
// for the end-of-run timing table (docs/conventions.md "Logging and progress").
#include <chrono>
#include <string>
#include <vector>

namespace seiche::core {

class PhaseTimers {
 public:
  // Index of phase `name`, created on first use. Call at set-up, not in hot loops.
  std::size_t phase(const std::string& name);
  void add(std::size_t phase, double seconds) { seconds_[phase] += seconds; }
  double seconds(std::size_t phase) const { return seconds_[phase]; }
  const std::vector<std::string>& names() const { return names_; }
  double total() const;
  // A table: phase, seconds, share of the total.
  std::string table() const;

 private:
  std::vector<std::string> names_;
  std::vector<double> seconds_;
};

// Adds the scope's wall time to one phase.
class ScopedPhase {
 public:
  ScopedPhase(PhaseTimers& timers, std::size_t phase)
      : timers_(timers), phase_(phase), start_(std::chrono::steady_clock::now()) {}
  ~ScopedPhase() {
    const auto end = std::chrono::steady_clock::now();
    timers_.add(phase_, std::chrono::duration<double>(end - start_).count());
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PhaseTimers& timers_;
  std::size_t phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace seiche::core
