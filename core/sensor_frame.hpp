#pragma once
// What the controller sees each control step. All SI: s, N, rad, rad/s, m, m/s.
#include <array>

#include "core/dof.hpp"

namespace walker {

// Sole force sensors, thesis Fig. 9: left foot S0..S3, right foot S4..S7.
// Within a foot (k = 0..3): 0 front-left, 1 front-right, 2 rear-right, 3 rear-left,
// "left"/"right" meaning the robot's +y / -y side, "front" +x.
inline constexpr int kSensorsPerFoot = 4;
inline constexpr int kLeftFootFirstSensor = 0;
inline constexpr int kRightFootFirstSensor = 4;

enum class Side : int { left = 0, right = 1 };

struct SensorFrame {
  double t_s = 0.0;
  std::array<double, 8> sole_force_N{};  // normal force at each sole corner, >= 0
  std::array<double, 3> gyro_rad_s{};    // torso angular velocity, torso frame (x fwd, y left, z up)
  double tilt_roll_rad = 0.0;            // torso roll w.r.t. gravity, right-handed about x: + = top leans to the right (-y)
  double tilt_pitch_rad = 0.0;           // torso pitch w.r.t. gravity, right-handed about y: + = top leans forward (+x)
  std::array<double, 3> com_m{};         // whole-body centre of mass, ground frame
  std::array<double, 3> com_velocity_mps{};
  std::array<std::array<double, 3>, 2> foot_position_m{};  // ankle centres [left, right], ground frame
  DofArray joint_angle_rad{};            // measured angles of the driven DOFs
};

inline double foot_force_N(const SensorFrame& s, Side side) {
  const int first = side == Side::left ? kLeftFootFirstSensor : kRightFootFirstSensor;
  double sum = 0.0;
  for (int k = 0; k < kSensorsPerFoot; ++k) sum += s.sole_force_N[first + k];
  return sum;
}

// Lateral centre of pressure of one foot as the thesis defines it (eq. 15):
// sum of the right-side sensors minus sum of the left-side sensors, in N.
inline double lateral_cop_N(const SensorFrame& s, Side side) {
  const int f = side == Side::left ? kLeftFootFirstSensor : kRightFootFirstSensor;
  return (s.sole_force_N[f + 1] + s.sole_force_N[f + 2]) - (s.sole_force_N[f + 0] + s.sole_force_N[f + 3]);
}

// Sagittal analogue: front sensors minus rear sensors, in N.
inline double sagittal_cop_N(const SensorFrame& s, Side side) {
  const int f = side == Side::left ? kLeftFootFirstSensor : kRightFootFirstSensor;
  return (s.sole_force_N[f + 0] + s.sole_force_N[f + 1]) - (s.sole_force_N[f + 2] + s.sole_force_N[f + 3]);
}

}  // namespace walker
