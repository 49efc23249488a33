#include "sim/sensor_pipeline.hpp"

#include <stdexcept>

namespace walker {

SensorPipeline::SensorPipeline(SensorRefresh refresh, int delay_steps) : refresh_(refresh), delay_steps_(delay_steps) {
  if (delay_steps < 0) throw std::invalid_argument("sensor_delay_steps must be >= 0");
}

const SensorFrame& SensorPipeline::push(const SensorFrame& measured, const std::array<bool, 2>& sole_touches) {
  SensorFrame f = measured;
  if (refresh_ == SensorRefresh::impact) {
    // A sole's four values hold from its last contact (0 before the first).
    if (!have_latched_) latched_N_ = {}, have_latched_ = true;
    for (int side = 0; side < 2; ++side) {
      const int first = side == 0 ? kLeftFootFirstSensor : kRightFootFirstSensor;
      for (int k = 0; k < kSensorsPerFoot; ++k)
        if (sole_touches[side]) latched_N_[first + k] = measured.sole_force_N[first + k];
    }
    f.sole_force_N = latched_N_;
  }
  queue_.push_back(f);
  while (static_cast<int>(queue_.size()) > delay_steps_ + 1) queue_.pop_front();
  return queue_.front();
}

}  // namespace walker
