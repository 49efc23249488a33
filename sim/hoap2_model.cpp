// HOAP-2 numbers from ../shared/reference/HOAP2_MODEL.md (§3 joints, §4 masses,
// §5 collision boxes, §6 feet). SI units throughout.
#include "sim/hoap2_model.hpp"

#include <cstdio>

#include "core/fingerprint.hpp"

#include <cmath>
#include <stdexcept>

namespace walker {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d inertia(double i11, double i22, double i33, double i12, double i13, double i23) {
  Eigen::Matrix3d m;
  m << i11, i12, i13, i12, i22, i23, i13, i23, i33;
  return m;
}

// Seven links carry a mass but no CoM or inertia in Webots, only a 1 mm cube, which
// gives inertias down to 3e-9 kg m^2 for up to 0.44 kg. We use a solid cube of a
// plausible housing size instead, centred at the link origin (the joint centre,
// where Webots puts their CoM).
Eigen::Matrix3d solid_cube(double mass_kg, double edge_m) {
  return Eigen::Matrix3d::Identity() * (mass_kg * 2.0 * edge_m * edge_m / 12.0);
}

LinkSpec link(std::string name, double mass, Eigen::Vector3d com, Eigen::Matrix3d inertia_kgm2,
              std::vector<BoxGeom> boxes = {}, GeomRole role = GeomRole::body) {
  return LinkSpec{std::move(name), mass, com, inertia_kgm2, true, std::move(boxes), {}, role};
}

LinkSpec estimated_link(std::string name, double mass, double cube_edge_m) {
  LinkSpec l = link(std::move(name), mass, Eigen::Vector3d::Zero(), solid_cube(mass, cube_edge_m));
  l.inertia_from_source = false;
  return l;
}

JointSpec hinge(std::string name, int parent, int child, Eigen::Vector3d anchor,
                Eigen::Vector3d axis, double lo, double hi, std::optional<Dof> dof,
                double held_rad = 0.0) {
  return JointSpec{std::move(name), parent, child, anchor, axis, lo, hi, dof, held_rad, false};
}

Hoap2Model build() {
  Hoap2Model m;
  auto& L = m.links;
  auto add = [&L](LinkSpec l) {
    L.push_back(std::move(l));
    return static_cast<int>(L.size()) - 1;
  };
  using V = Eigen::Vector3d;

  const int torso = add(link("torso", 2.37622, V(-0.03, 0.000279815, 0.0671529),
                             inertia(0.008602, 0.011272, 0.009781, -0.000016, 0.000478, -0.000003),
                             {{V(0.1, 0.134, 0.135), V(-0.021, 0, 0.056)},
                              {V(0.063, 0.134, 0.133), V(-0.099, 0, 0.09)},
                              {V(0.043, 0.134, 0.053), V(-0.089, 0, -0.005)}}));
  // The pelvis has no real collision shape in Webots.
  const int pelvis = add(link("pelvis", 0.49768, V(-0.025737, 0.000362732, 0.00556017),
                              inertia(0.000016, 0.000345, 0.000330, 0.000005, 0.000071, -0.000001)));

  auto& J = m.joints;
  J.push_back(hinge("body_joint_1", torso, pelvis, V(0, 0, 0), V(0, -1, 0), -0.017453, 1.5708,
                    Dof::torso));

  // Legs. The right leg reuses several left-side nodes unmirrored in Webots (§12.3);
  // we keep those numbers as they are.
  struct LegNumbers {
    const char* side;
    double y;
    double thigh_com_y, thigh_com_z, thigh_i12, thigh_i23;
    double hip_pitch_mass;
    double yaw_lo, yaw_hi, roll_lo, roll_hi;
    Dof hip3, hip1, hip2, knee, ankle1, ankle2;
  };
  const LegNumbers legs[2] = {
      {"l", 0.039, 0.0006, -0.0033, 0.000001, -0.000005, 0.438537, -0.541052, 1.58825,
       -0.36652, 0.541052, Dof::l_hip3, Dof::l_hip1, Dof::l_hip2, Dof::l_knee, Dof::l_ankle1,
       Dof::l_ankle2},
      {"r", -0.039, -0.000501018, -0.00328966, -0.000001, 0.000004, 0.438575, -1.58825,
       0.541052, -0.541052, 0.36652, Dof::r_hip3, Dof::r_hip1, Dof::r_hip2, Dof::r_knee,
       Dof::r_ankle1, Dof::r_ankle2},
  };
  for (const auto& g : legs) {
    const std::string s = g.side;
    const double thigh_com_x = s == "l" ? 0.0035 : 0.0034717;
    const int yaw = add(estimated_link(s + "_hip_yaw", 0.039388, 0.03));
    const int pitch = add(estimated_link(s + "_hip_pitch", g.hip_pitch_mass, 0.04));
    const int thigh = add(link(s + "_thigh", 0.172696, V(thigh_com_x, g.thigh_com_y, g.thigh_com_z),
                               inertia(0.000532, 0.000529, 0.000112, g.thigh_i12, 0.000069, g.thigh_i23),
                               {{V(0.052, 0.063, 0.11), V(0.013, 0, -0.045)}}));
    const int shank = add(link(s + "_shank", 0.285827, V(0.0117225, 0.00297242, -0.0429459),
                               inertia(0.000532, 0.000529, 0.000112, 0.000001, 0.000069, -0.000005),
                               {{V(0.055, 0.063, 0.1), V(0.008, 0, -0.05)}}));
    const int ankle = add(link(s + "_ankle", 0.171128, V(0.00465209, 0.000781354, 0.0032429),
                               inertia(0.000002, 0.000006, 0.000004, 0, 0, 0)));
    const int foot = add(link(s + "_foot", 0.136753, V(0.00382498, -0.000078506, -0.0248732),
                              inertia(0.000079, 0.000139, 0.000156, 0, -0.000008, 0),
                              {{V(0.095, 0.065, 0.039), V(0.01, 0, -0.015)}}, GeomRole::foot));
    // Touch plate: sensor frame turned +pi/2 about y, so its inertia (7e-6, 1.5e-5, 2.1e-5)
    // and box (0.094 x 0.062 x 0.015) are written here in foot axes.
    const int plate = add(link(s + "_touch", 0.02, V(0, 0, 0), inertia(0.000007, 0.000015, 0.000021, 0, 0, 0),
                               {{V(0.094, 0.062, 0.015), V(0, 0, 0)}}, GeomRole::sole));
    J.push_back(hinge(s + "leg_joint_1", pelvis, yaw, V(-0.034, g.y, -0.055), V(0, 0, 1), g.yaw_lo,
                      g.yaw_hi, g.hip3));
    J.push_back(hinge(s + "leg_joint_3", yaw, pitch, V(0, 0, 0), V(0, 1, 0), -1.43117, 1.23918, g.hip1));
    J.push_back(hinge(s + "leg_joint_2", pitch, thigh, V(0, 0, 0), V(1, 0, 0), g.roll_lo, g.roll_hi, g.hip2));
    J.push_back(hinge(s + "leg_joint_4", thigh, shank, V(0, 0, -0.1), V(0, 1, 0), -0.017453, 2.26893, g.knee));
    J.push_back(hinge(s + "leg_joint_5", shank, ankle, V(0, 0, -0.1), V(0, 1, 0), -1.06465, 1.06465, g.ankle1));
    J.push_back(hinge(s + "leg_joint_6", ankle, foot, V(0, 0, 0), V(1, 0, 0), -0.43633, 0.43633, g.ankle2));
    JointSpec weld = hinge(s + "_touch_weld", foot, plate, V(0.0112, 0, -0.033), V(1, 0, 0), 0, 0,
                           std::nullopt);
    weld.fixed = true;
    J.push_back(weld);
  }

  // Arms: held, as in the thesis, at the walk's first-row pose (HOAP2_MODEL.md §10:
  // shoulder pitch +90 deg = hanging, abduction and twist +-10 deg, elbow -25 deg).
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const std::string s = left ? "l" : "r";
    const double sy = left ? 1.0 : -1.0;
    const int arm1 = add(estimated_link(s + "_arm_link1", 0.199031, 0.03));
    const int shoulder = add(link(s + "_shoulder", 0.201439,
                                  left ? V(0.00991179, -0.00010261, -0.00228301)
                                       : V(0.00991179, -0.000010018, -0.00228428),
                                  inertia(0.000258, 0.000278, 0.000086, 0, -0.00002, 0),
                                  {{V(0.053, 0.044, 0.096), V(0.0045, 0, -0.021)}}));
    const int upper = add(left ? link("l_upper_arm", 0.218287, V(0.0683622, -0.00294852, -0.0000262609),
                                      inertia(0.000056, 0.000105, 0.000117, 0.000002, 0, 0),
                                      {{V(0.067, 0.042, 0.035), V(0.066, 0, 0)}})
                               : link("r_upper_arm", 0.220645, V(0.0686287, 0.00296507, 0.0000784781),
                                      inertia(0.000057, 0.000107, 0.000118, -0.000002, 0, 0),
                                      {{V(0.067, 0.042, 0.035), V(0.066, 0, 0)}}));
    const int fore = add(left ? link("l_forearm", 0.167592, V(0.0462509, -0.00506704, -0.00529933),
                                     inertia(0.000043, 0.000105, 0.000120, 0.000004, 0.000009, -0.000003),
                                     {{V(0.02, 0.041, 0.022), V(0.008, 0, 0.003)},
                                      {V(0.06, 0.042, 0.03), V(0.05, 0, -0.003)}})
                              : link("r_forearm", 0.167552, V(0.0462381, 0.00506243, -0.00529577),
                                     inertia(0.000043, 0.000105, 0.000119, -0.000004, 0.000009, 0.000003),
                                     {{V(0.02, 0.041, 0.022), V(0.008, 0, 0.003)},
                                      {V(0.06, 0.042, 0.03), V(0.05, 0, -0.003)}}));
    const int hand = add(link(s + "_hand", 0.0472, V(0, 0, 0),
                              inertia(0.000006, 0.000027, 0.000031, -0.000007, 0, 0),
                              {{V(0.0622, 0.005, 0.02), V(0.015, 0.01 * sy, 0)}}));
    J.push_back(hinge(s + "arm_joint_1", torso, arm1, V(-0.034, 0.0995 * sy, 0.09), V(0, 1, 0), -1.5882,
                      2.6354, std::nullopt, 90.0 * kDeg));
    J.push_back(hinge(s + "arm_joint_2", arm1, shoulder, V(0, 0, 0), V(0, 0, 1), left ? -0.0175 : -1.6755,
                      left ? 1.6755 : 0.0175, std::nullopt, 10.0 * kDeg * sy));
    J.push_back(hinge(s + "arm_joint_3", shoulder, upper, V(0, 0, 0), V(1, 0, 0), -1.5882, 1.5882,
                      std::nullopt, -10.0 * kDeg * sy));
    J.push_back(hinge(s + "arm_joint_4", upper, fore, V(0.101, 0, 0), V(0, 1, 0), -2.0071, 0.01745,
                      std::nullopt, -25.0 * kDeg));
    J.push_back(hinge(s + "arm_joint_5", fore, hand, V(0.1, 0, 0), V(1, 0, 0), -1.0472, 1.0472,
                      std::nullopt, 0.0));
  }

  const int neck = add(estimated_link("neck", 0.0208892, 0.02));
  LinkSpec head = link("head", 0.0669886, V(0.000529511, -0.000235569, 0.00394438),
                       inertia(0.000047, 0.000047, 0.000039, 0, 0, 0));
  head.spheres.push_back({0.038, V(0, 0, -0.007)});
  const int head_i = add(head);
  J.push_back(hinge("head_joint_1", torso, neck, V(-0.034, 0, 0.09), V(0, 0, 1), -1.0472, 1.0472,
                    std::nullopt));
  J.push_back(hinge("head_joint_2", neck, head_i, V(0.008, 0, 0.081), V(0, 1, 0), -0.2618, 1.0472,
                    std::nullopt));
  return m;
}

}  // namespace

double Hoap2Model::total_mass_kg() const {
  double sum = 0.0;
  for (const auto& l : links) sum += l.mass_kg;
  return sum;
}

int Hoap2Model::link_index(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

int Hoap2Model::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

const JointSpec& Hoap2Model::dof_joint(Dof d) const {
  for (const auto& j : joints)
    if (j.dof == d) return j;
  throw std::logic_error("no joint drives DOF " + std::string(kDofThesisNames[index(d)]));
}

const Hoap2Model& hoap2_model() {
  static const Hoap2Model model = build();
  return model;
}

std::string model_fingerprint(const Hoap2Model& m) {
  std::string text;
  char buf[32];
  auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g,", v);
    text += buf;
  };
  auto add3 = [&](const Eigen::Vector3d& v) { add(v.x()), add(v.y()), add(v.z()); };
  for (const LinkSpec& l : m.links) {
    text += l.name + ":";
    add(l.mass_kg);
    add3(l.com_m);
    for (int i = 0; i < 9; ++i) add(l.inertia_kgm2(i));
    for (const BoxGeom& b : l.boxes) add3(b.size_m), add3(b.center_m);
    for (const SphereGeom& sp : l.spheres) add(sp.radius_m), add3(sp.center_m);
    add(static_cast<double>(l.role));
  }
  for (const JointSpec& j : m.joints) {
    text += j.name + ":";
    add(j.parent_link), add(j.child_link);
    add3(j.anchor_m), add3(j.axis);
    add(j.min_rad), add(j.max_rad), add(j.dof ? index(*j.dof) : -1), add(j.held_rad), add(j.fixed);
  }
  add(m.servo_max_velocity_rad_s), add(m.servo_max_torque_Nm);
  add(m.sole_x_range_m.x()), add(m.sole_x_range_m.y()), add(m.sole_y_range_m.x()), add(m.sole_y_range_m.y()), add(m.sole_z_m);
  return fingerprint_hex(text);
}

}  // namespace walker
