#pragma once
// What the controller sees of the robot's sensors: the physics frame, with the sole values
// refreshed only at impacts (sensor_refresh impact) and delayed by whole control steps
// (sensor_delay_steps), as a controller running beside the simulator sees them.
#include <array>
#include <deque>

#include "core/sensor_frame.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

class SensorPipeline {
 public:
  SensorPipeline(SensorRefresh refresh, int delay_steps);
  // One control step: the frame measured now, and whether each sole [left, right] touched the
  // ground in the last physics step. Returns the frame the controller sees this step (before
  // delay_steps frames exist, the oldest one).
  const SensorFrame& push(const SensorFrame& measured, const std::array<bool, 2>& sole_touches);

 private:
  SensorRefresh refresh_;
  int delay_steps_;
  bool have_latched_ = false;
  std::array<double, 8> latched_N_{};
  std::deque<SensorFrame> queue_;
};

}  // namespace walker
