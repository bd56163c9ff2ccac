#include "app/checkpoint_schedule.hpp"

#include "core/time_grid.hpp"

namespace seiche::app {

CheckpointSettings checkpoint_settings(const config::TableView& t) {
  return {.interval = t.real("interval"),
          .wall_interval = t.real("wall_interval"),
          .keep = static_cast<int>(t.integer("keep")),
          .at_end = t.boolean("at_end")};
}

CheckpointSchedule::CheckpointSchedule(const CheckpointSettings& settings, double next)
    : settings_(settings), next_(next >= 0.0 ? next : settings.interval) {}

bool CheckpointSchedule::due(double t) const {
  const double wall = std::chrono::duration<double>(Clock::now() - last_).count();
  return (settings_.interval > 0.0 && t >= next_) ||
         (settings_.wall_interval > 0.0 && wall >= settings_.wall_interval);
}

void CheckpointSchedule::written(double t) {
  const double dt = settings_.interval;
  if (dt > 0.0) next_ = core::next_multiple(t, dt);
  last_ = Clock::now();
}

}  // namespace seiche::app
