#pragma once
// The HOAP-2 as modelled in Webots (../shared/reference/HOAP2_MODEL.md), as const data.
// All 26 links and 25 hinges are described here; sim/robot_sim.cpp decides which
// hinges are simulated (the driven DOFs) and which are welded at their held angle.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/dof.hpp"

namespace walker {

struct BoxGeom {
  Eigen::Vector3d size_m;    // full edges, link frame
  Eigen::Vector3d center_m;  // link frame
};

struct SphereGeom {
  double radius_m;
  Eigen::Vector3d center_m;
};

enum class GeomRole { body, foot, sole };  // sole = the touch plate, the only sensed surface

struct LinkSpec {
  std::string name;
  double mass_kg;
  Eigen::Vector3d com_m;            // link frame
  Eigen::Matrix3d inertia_kgm2;     // about the CoM, link axes
  bool inertia_from_source;         // false: our box estimate (see hoap2_model.cpp)
  std::vector<BoxGeom> boxes;       // collision boxes (the 1 mm "FAKE" cubes are omitted)
  std::vector<SphereGeom> spheres;
  GeomRole role = GeomRole::body;
};

struct JointSpec {
  std::string name;                 // Webots motor name
  int parent_link;
  int child_link;
  Eigen::Vector3d anchor_m;         // = child origin, parent frame
  Eigen::Vector3d axis;             // parent frame (all link frames parallel at q = 0)
  double min_rad;                   // soft limits: targets are clipped to them
  double max_rad;
  std::optional<Dof> dof;           // driven by the controller
  double held_rad = 0.0;            // angle of a joint that is not driven
  bool fixed = false;               // the touch-plate weld (not a hinge in Webots either)
};

struct Hoap2Model {
  std::vector<LinkSpec> links;      // links[0] is the torso (root)
  std::vector<JointSpec> joints;    // in tree order: a parent link precedes its children

  // Webots motor limits (HOAP2_MODEL.md §3, §8). The servo gain P = 10/s is the physics
  // setting servo_gain_per_s (sim/trial_setup.cpp), an uncertain parameter of the studies.
  double servo_max_velocity_rad_s = 5.0;
  double servo_max_torque_Nm = 9.0;

  // Touch-plate underside in the foot frame (§6): the sole the sensors sit on.
  Eigen::Vector2d sole_x_range_m{-0.0358, 0.0582};
  Eigen::Vector2d sole_y_range_m{-0.031, 0.031};
  double sole_z_m = -0.0405;

  double total_mass_kg() const;
  int link_index(const std::string& name) const;   // -1 if absent
  int joint_index(const std::string& name) const;  // -1 if absent
  const JointSpec& dof_joint(Dof d) const;
};

// The one HOAP-2 description, built once; safe to share between threads.
const Hoap2Model& hoap2_model();

// 16 hex digits that change with any number of the description (checkpoints, context blocks).
std::string model_fingerprint(const Hoap2Model& model);

}  // namespace walker
