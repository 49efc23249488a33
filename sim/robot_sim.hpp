#pragma once
// One HOAP-2 in one ODE world: the per-trial mutable state (the model is const data).
// Hinges of the 13 driven DOFs are simulated; every other joint (arms, neck, hands,
// touch-plate welds) is welded at its held angle, merging those links into one rigid
// body, which is exact for a joint that does not move.
#include <Eigen/Core>
#include <array>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/dof.hpp"
#include "core/sensor_frame.hpp"
#include "sim/hoap2_model.hpp"
#include "sim/physics_settings.hpp"

namespace walker {

struct RobotPlacement {
  DofArray pose_rad{};               // initial angles of the driven DOFs
  double sole_clearance_m = 0.0;     // gap between the lowest sole point and the ground
  bool level_foot = true;            // turn the whole robot so the lower foot's sole is flat
};

struct ContactSummary {
  int sole_contacts = 0;
  std::array<int, 2> sole_contacts_by_side{};  // [left, right]
  int foot_box_contacts = 0;
  int other_contacts = 0;            // torso, legs, arms, head: the robot has fallen
  std::uint64_t links_touching = 0;  // bit i: model link i touched the ground (any role)
};

class RobotSim {
 public:
  RobotSim(const Hoap2Model& model, const PhysicsSettings& physics,
           const Eigen::Vector3d& gravity_mps2, const RobotPlacement& placement,
           bool with_ground = true);
  ~RobotSim();
  RobotSim(const RobotSim&) = delete;
  RobotSim& operator=(const RobotSim&) = delete;

  // Servo targets (rad), clipped to the joint's soft limits as Webots does.
  void set_targets(const DofArray& target_rad);
  const DofArray& targets() const { return target_rad_; }
  void set_motors_enabled(bool on) { motors_on_ = on; }

  // One physics step: servo law, collisions, ODE step, sensor feedback.
  void step();

  double time_s() const { return time_s_; }
  const SensorFrame& sensors() const { return sensors_; }
  const ContactSummary& contacts() const { return contacts_; }
  bool state_is_finite() const;

  DofArray joint_angles_rad() const;
  DofArray joint_rates_rad_s() const;
  const DofArray& motor_torques_Nm() const { return torque_Nm_; }  // from the last step

  double total_mass_kg() const { return total_mass_kg_; }
  Eigen::Vector3d com_position_m() const;
  Eigen::Vector3d com_velocity_mps() const;
  Eigen::Vector3d torso_position_m() const;   // torso link origin (waist axis point)
  Eigen::Matrix3d torso_rotation() const;
  double kinetic_energy_J() const;
  double potential_energy_J() const;          // -m g . x, zero at the ground origin
  int body_count() const;

  // --- Read-only views for recordings and viewers (they change nothing in the world).
  // A collision shape as attached to its body (a group of welded links, body_count()).
  struct Shape {
    int body = 0;
    int link = 0;                       // the model link it belongs to
    GeomRole role = GeomRole::body;
    bool sphere = false;                // else a box
    Eigen::Vector3d size_m;             // box: full edges; sphere: (radius, radius, radius)
    Eigen::Vector3d offset_m;           // centre, body frame
    Eigen::Quaterniond rotation;        // shape axes in the body frame
  };
  std::vector<Shape> shapes() const;
  int body_root_link(int body) const;   // its axes are the body's; its name names the body
  std::vector<int> body_links(int body) const;
  double body_mass_kg(int body) const;
  int body_of_link(int link) const;
  Eigen::Vector3d body_position_m(int body) const;     // the body's centre of mass, world
  Eigen::Quaterniond body_orientation(int body) const;
  Eigen::Isometry3d link_in_body(int link) const;      // constant: the links are welded
  const Eigen::Vector3d& gravity_mps2() const { return gravity_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void update_sensors();

  const Hoap2Model& model_;
  PhysicsSettings physics_;
  Eigen::Vector3d gravity_;
  DofArray target_rad_{};
  DofArray torque_Nm_{};
  bool motors_on_ = true;
  long steps_ = 0;
  double time_s_ = 0.0;
  double total_mass_kg_ = 0.0;
  SensorFrame sensors_{};
  ContactSummary contacts_{};
};

// Forward kinematics of the description: world transform of every link frame for
// the given driven angles (held joints at their held angle), torso at the identity.
std::vector<Eigen::Isometry3d> link_frames(const Hoap2Model& model, const DofArray& pose_rad);

}  // namespace walker
