#pragma once
// When has the robot fallen? Any one of:
//  - a body other than a foot touches the ground (torso, legs, arms, head);
//  - the torso origin (waist axis) drops below min_torso_height_m (standing: ~0.28 m);
//  - the torso tilts more than max_tilt_rad from the gravity vertical.
#include "sim/robot_sim.hpp"

namespace walker {

struct FallCriteria {
  double min_torso_height_m = 0.15;
  double max_tilt_rad = 1.0;  // ~57 deg
};

enum class FallCause { none, body_contact, torso_low, tilted };

const char* to_string(FallCause c);

FallCause detect_fall(const RobotSim& robot, const FallCriteria& criteria);

}  // namespace walker
