#pragma once
// The degrees of freedom the controller drives (thesis 2.1, plus hip3 for turning
// and the torso for slopes). Names are the Webots motor names used in the walk CSV.
#include <array>
#include <optional>
#include <string_view>

namespace walker {

enum class Dof : int {
  r_hip3 = 0,  // rleg_joint_1, hip yaw
  r_hip2,      // rleg_joint_2, hip roll
  r_hip1,      // rleg_joint_3, hip pitch
  r_knee,      // rleg_joint_4
  r_ankle1,    // rleg_joint_5, ankle pitch
  r_ankle2,    // rleg_joint_6, ankle roll
  l_hip3,      // lleg_joint_1
  l_hip2,      // lleg_joint_2
  l_hip1,      // lleg_joint_3
  l_knee,      // lleg_joint_4
  l_ankle1,    // lleg_joint_5
  l_ankle2,    // lleg_joint_6
  torso,       // body_joint_1, waist pitch
};

inline constexpr int kDofCount = 13;

inline constexpr std::array<std::string_view, kDofCount> kDofMotorNames = {
    "rleg_joint_1", "rleg_joint_2", "rleg_joint_3", "rleg_joint_4", "rleg_joint_5",
    "rleg_joint_6", "lleg_joint_1", "lleg_joint_2", "lleg_joint_3", "lleg_joint_4",
    "lleg_joint_5", "lleg_joint_6", "body_joint_1"};

// Thesis names (hip1 = pitch, hip2 = roll, hip3 = yaw, ankle1 = pitch, ankle2 = roll).
inline constexpr std::array<std::string_view, kDofCount> kDofThesisNames = {
    "r_hip3", "r_hip2", "r_hip1", "r_knee", "r_ankle1", "r_ankle2",
    "l_hip3", "l_hip2", "l_hip1", "l_knee", "l_ankle1", "l_ankle2", "torso"};

constexpr int index(Dof d) { return static_cast<int>(d); }

inline std::optional<Dof> dof_from_motor_name(std::string_view name) {
  for (int i = 0; i < kDofCount; ++i)
    if (kDofMotorNames[i] == name) return static_cast<Dof>(i);
  return std::nullopt;
}

using DofArray = std::array<double, kDofCount>;

}  // namespace walker
