#pragma once
// When the loop writes checkpoints ([checkpoint] of the case): every `interval` simulated
// seconds and/or every `wall_interval` wall seconds, and at the end (`at_end`), keeping the
// newest `keep`.
#include <chrono>

#include "config/table_view.hpp"

namespace seiche::app {

struct CheckpointSettings {
  double interval = 0.0;       // simulated s; 0: none
  double wall_interval = 0.0;  // wall s; 0: none
  int keep = 3;
  bool at_end = true;
};

// The [checkpoint] settings of a case (its table `checkpoint`).
CheckpointSettings checkpoint_settings(const config::TableView& checkpoint);

class CheckpointSchedule {
 public:
  // `next`: the next simulated checkpoint time (from the checkpoint of a restart), or < 0.
  CheckpointSchedule(const CheckpointSettings& settings, double next);
  bool due(double t) const;
  // A checkpoint was written at simulated time t: schedules the next one.
  void written(double t);
  // Continues the schedule of a checkpoint (restart).
  void resume(double next) { next_ = next; }
  double next() const { return next_; }
  int keep() const { return settings_.keep; }
  bool at_end() const { return settings_.at_end; }

 private:
  using Clock = std::chrono::steady_clock;
  CheckpointSettings settings_;
  double next_;
  Clock::time_point last_ = Clock::now();
};

}  // namespace seiche::app
