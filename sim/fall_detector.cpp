#include "sim/fall_detector.hpp"

#include <cmath>

namespace walker {

const char* to_string(FallCause c) {
  switch (c) {
    case FallCause::none: return "none";
    case FallCause::body_contact: return "body_contact";
    case FallCause::torso_low: return "torso_low";
    case FallCause::tilted: return "tilted";
  }
  return "?";
}

FallCause detect_fall(const RobotSim& robot, const FallCriteria& criteria) {
  if (robot.contacts().other_contacts > 0) return FallCause::body_contact;
  // Height along the ground normal (z): the plane is z = 0 whatever the slope.
  if (robot.torso_position_m().z() < criteria.min_torso_height_m) return FallCause::torso_low;
  const SensorFrame& s = robot.sensors();
  const double tilt = std::acos(std::min(1.0, std::cos(s.tilt_roll_rad) * std::cos(s.tilt_pitch_rad)));
  if (tilt > criteria.max_tilt_rad) return FallCause::tilted;
  return FallCause::none;
}

}  // namespace walker
