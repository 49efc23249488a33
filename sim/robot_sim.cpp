#include "sim/robot_sim.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "sim/ode_runtime.hpp"

namespace walker {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d to_eigen(const dReal* v) { return Vector3d(v[0], v[1], v[2]); }

Matrix3d to_eigen_rotation(const dReal* r) {  // ODE: 3x4 row-major
  Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

void to_ode_rotation(const Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[4 * i + j] = m(i, j);
    r[4 * i + 3] = 0.0;
  }
}

bool simulated(const JointSpec& j) { return j.dof.has_value(); }

double joint_angle_for(const JointSpec& j, const DofArray& pose) {
  if (j.fixed) return 0.0;
  return j.dof ? pose[index(*j.dof)] : j.held_rad;
}

}  // namespace

std::vector<Isometry3d> link_frames(const Hoap2Model& model, const DofArray& pose_rad) {
  std::vector<Isometry3d> frames(model.links.size(), Isometry3d::Identity());
  for (const auto& j : model.joints) {
    const Isometry3d& parent = frames[j.parent_link];
    Isometry3d child = Isometry3d::Identity();
    child.linear() = parent.linear() * Eigen::AngleAxisd(joint_angle_for(j, pose_rad), j.axis).toRotationMatrix();
    child.translation() = parent * j.anchor_m;
    frames[j.child_link] = child;
  }
  return frames;
}

// A rigid group of links welded together, simulated as one ODE body. Its axes are
// those of its root link; its origin is the group's centre of mass.
struct BodyGroup {
  int root_link = 0;
  std::vector<int> links;
  double mass_kg = 0.0;
  Vector3d com_in_root = Vector3d::Zero();
  Matrix3d inertia_about_com = Matrix3d::Zero();
  dBodyID body = nullptr;
};

struct SoleGeom {
  dGeomID geom;
  int group;
  Side side;
};

struct RobotSim::Impl {
  dWorldID world = nullptr;
  dJointGroupID contact_group = nullptr;
  dGeomID ground = nullptr;
  dThreadingImplementationID threading = nullptr;
  std::unique_lock<std::mutex> quick_step_lock;

  std::vector<BodyGroup> groups;
  std::vector<int> group_of_link;
  std::vector<std::pair<dGeomID, GeomRole>> geoms;
  std::vector<Side> geom_side;  // meaningful for feet and soles
  std::vector<int> geom_group;
  std::vector<int> geom_link;

  std::array<dJointID, kDofCount> hinge{};
  std::array<dJointFeedback, kDofCount> hinge_feedback{};
  std::array<const JointSpec*, kDofCount> dof_joint{};
  std::array<int, kDofCount> hinge_parent_group{};

  struct SoleContact {
    dJointID joint;
    Side side;
    int group;
    Vector3d position;
  };
  std::vector<SoleContact> sole_contacts;
  std::vector<dJointFeedback> sole_feedback;  // sized once; indices match sole_contacts
  std::array<int, 2> foot_group{};            // group of the left/right foot
  std::array<Vector3d, 2> foot_com_in_foot{};  // body origin in foot-link coordinates
  std::array<int, 2> foot_link{};
  int torso_group = 0;
  int pelvis_group = 0;
  Vector3d torso_com_in_torso = Vector3d::Zero();
};

RobotSim::RobotSim(const Hoap2Model& model, const PhysicsSettings& physics,
                   const Vector3d& gravity_mps2, const RobotPlacement& placement, bool with_ground)
    : impl_(std::make_unique<Impl>()), model_(model), physics_(physics), gravity_(gravity_mps2) {
  ensure_ode_thread();
  Impl& s = *impl_;
  if (physics.stepper == Stepper::quick_step) {
    s.quick_step_lock = std::unique_lock<std::mutex>(quick_step_mutex());
    dRandSetSeed(0);
  }
  const size_t n_links = model.links.size();
  if (n_links > 64) throw std::logic_error("ContactSummary::links_touching holds at most 64 links");

  // 1. Group links welded by non-simulated joints.
  s.group_of_link.assign(n_links, -1);
  s.group_of_link[0] = 0;
  s.groups.push_back(BodyGroup{0, {0}});
  for (const auto& j : model.joints) {
    if (simulated(j)) {
      s.group_of_link[j.child_link] = static_cast<int>(s.groups.size());
      s.groups.push_back(BodyGroup{j.child_link, {j.child_link}});
    } else {
      const int g = s.group_of_link[j.parent_link];
      s.group_of_link[j.child_link] = g;
      s.groups[g].links.push_back(j.child_link);
    }
  }

  // 2. Mass properties of each group, in its root link's axes, at the held pose.
  const std::vector<Isometry3d> zero = link_frames(model, DofArray{});
  for (auto& g : s.groups) {
    const Isometry3d root_inv = zero[g.root_link].inverse();
    Vector3d first_moment = Vector3d::Zero();
    for (int li : g.links) {
      const Isometry3d in_root = root_inv * zero[li];
      g.mass_kg += model.links[li].mass_kg;
      first_moment += model.links[li].mass_kg * (in_root * model.links[li].com_m);
    }
    g.com_in_root = first_moment / g.mass_kg;
    for (int li : g.links) {
      const Isometry3d in_root = root_inv * zero[li];
      const Matrix3d R = in_root.linear();
      const Vector3d d = in_root * model.links[li].com_m - g.com_in_root;
      const double m = model.links[li].mass_kg;
      g.inertia_about_com += R * model.links[li].inertia_kgm2 * R.transpose() +
                             m * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
    }
    total_mass_kg_ += g.mass_kg;
  }

  // 3. ODE world and bodies at the zero pose (so every hinge's zero angle is q = 0).
  s.world = dWorldCreate();
  dWorldSetGravity(s.world, gravity_mps2.x(), gravity_mps2.y(), gravity_mps2.z());
  dWorldSetERP(s.world, physics.joint_erp);
  dWorldSetCFM(s.world, physics.joint_cfm);
  dWorldSetQuickStepNumIterations(s.world, physics.quick_step_iterations);
  s.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(s.world, dThreadingImplementationGetFunctions(s.threading),
                                       s.threading);
  s.contact_group = dJointGroupCreate(0);
  if (with_ground) s.ground = dCreatePlane(nullptr, 0, 0, 1, 0);

  for (size_t gi = 0; gi < s.groups.size(); ++gi) {
    auto& g = s.groups[gi];
    g.body = dBodyCreate(s.world);
    const Vector3d p = zero[g.root_link] * g.com_in_root;
    dBodySetPosition(g.body, p.x(), p.y(), p.z());
    dMass mass;
    const Matrix3d& I = g.inertia_about_com;
    dMassSetParameters(&mass, g.mass_kg, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(g.body, &mass);
    dBodySetGyroscopicMode(g.body, 1);
    // Collision geoms of every link in the group.
    const Isometry3d root_inv = zero[g.root_link].inverse();
    for (int li : g.links) {
      const LinkSpec& link = model.links[li];
      const Isometry3d in_root = root_inv * zero[li];
      auto attach = [&](dGeomID geom, const Vector3d& center) {
        dGeomSetBody(geom, g.body);
        const Vector3d off = in_root * center - g.com_in_root;
        dGeomSetOffsetPosition(geom, off.x(), off.y(), off.z());
        dMatrix3 r;
        to_ode_rotation(in_root.linear(), r);
        dGeomSetOffsetRotation(geom, r);
        s.geoms.emplace_back(geom, link.role);
        s.geom_side.push_back(link.name[0] == 'l' ? Side::left : Side::right);
        s.geom_group.push_back(static_cast<int>(gi));
        s.geom_link.push_back(li);
      };
      for (const auto& b : link.boxes) attach(dCreateBox(nullptr, b.size_m.x(), b.size_m.y(), b.size_m.z()), b.center_m);
      for (const auto& sp : link.spheres) attach(dCreateSphere(nullptr, sp.radius_m), sp.center_m);
    }
  }
  s.torso_group = 0;
  s.torso_com_in_torso = s.groups[0].com_in_root;
  for (int side = 0; side < 2; ++side) {
    const int li = model.link_index(side == 0 ? "l_foot" : "r_foot");
    s.foot_link[side] = li;
    s.foot_group[side] = s.group_of_link[li];
    s.foot_com_in_foot[side] = s.groups[s.foot_group[side]].com_in_root;
  }

  // 4. Hinges of the driven DOFs, attached (child, parent) so that the ODE angle is the
  //    child's rotation about the axis relative to the parent: Webots' q.
  for (const auto& j : model.joints) {
    if (!simulated(j)) continue;
    const int d = index(*j.dof);
    const dBodyID child = s.groups[s.group_of_link[j.child_link]].body;
    const dBodyID parent = s.groups[s.group_of_link[j.parent_link]].body;
    dJointID h = dJointCreateHinge(s.world, nullptr);
    dJointAttach(h, child, parent);
    const Vector3d anchor = zero[j.parent_link] * j.anchor_m;
    const Vector3d axis = zero[j.parent_link].linear() * j.axis;
    dJointSetHingeAnchor(h, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
    dJointSetFeedback(h, &s.hinge_feedback[d]);
    s.hinge[d] = h;
    s.dof_joint[d] = &j;
    s.hinge_parent_group[d] = s.group_of_link[j.parent_link];
  }
  for (int d = 0; d < kDofCount; ++d)
    if (!s.hinge[d]) throw std::logic_error("model has no joint for DOF " + std::string(kDofThesisNames[d]));

  // 5. Move every body to the initial pose; then level the left sole, centre the
  //    feet on the origin and lift the lowest sole point to the requested clearance.
  const std::vector<Isometry3d> start = link_frames(model, placement.pose_rad);
  Isometry3d fix = Isometry3d::Identity();
  if (placement.level_foot) {
    // The foot that stands: the one whose sole centre is lower with the torso upright.
    const Vector3d sole_centre(0.5 * (model.sole_x_range_m[0] + model.sole_x_range_m[1]), 0.0, model.sole_z_m);
    const int standing = (start[s.foot_link[0]] * sole_centre).z() <= (start[s.foot_link[1]] * sole_centre).z() ? 0 : 1;
    fix.linear() = start[s.foot_link[standing]].linear().transpose();
  }
  double lowest = 1e9;
  Vector3d feet_mid = Vector3d::Zero();
  for (int side = 0; side < 2; ++side) {
    const Isometry3d foot = fix * start[s.foot_link[side]];
    feet_mid += 0.5 * foot.translation();
    for (double x : {model.sole_x_range_m[0], model.sole_x_range_m[1]})
      for (double y : {model.sole_y_range_m[0], model.sole_y_range_m[1]})
        lowest = std::min(lowest, (foot * Vector3d(x, y, model.sole_z_m)).z());
  }
  fix.pretranslate(Vector3d(-feet_mid.x(), -feet_mid.y(), placement.sole_clearance_m - lowest));
  for (auto& g : s.groups) {
    const Isometry3d root = fix * start[g.root_link];
    const Vector3d p = root * g.com_in_root;
    dBodySetPosition(g.body, p.x(), p.y(), p.z());
    dMatrix3 r;
    to_ode_rotation(root.linear(), r);
    dBodySetRotation(g.body, r);
  }
  target_rad_ = placement.pose_rad;
  set_targets(placement.pose_rad);
  update_sensors();
}

RobotSim::~RobotSim() {
  Impl& s = *impl_;
  for (auto& g : s.geoms) dGeomDestroy(g.first);
  if (s.ground) dGeomDestroy(s.ground);
  dJointGroupDestroy(s.contact_group);
  dWorldDestroy(s.world);  // destroys bodies and joints
  dThreadingFreeImplementation(s.threading);
}

int RobotSim::body_count() const { return static_cast<int>(impl_->groups.size()); }

void RobotSim::set_targets(const DofArray& target_rad) {
  for (int d = 0; d < kDofCount; ++d) {
    const JointSpec& j = *impl_->dof_joint[d];
    target_rad_[d] = std::clamp(target_rad[d], j.min_rad, j.max_rad);
  }
}

void RobotSim::step() {
  Impl& s = *impl_;
  // Webots position control (HOAP2_MODEL.md §8): v = P (q_t - q), |v| <= 5 rad/s, |tau| <= 9 N m.
  for (int d = 0; d < kDofCount; ++d) {
    const double q = dJointGetHingeAngle(s.hinge[d]);
    const double v = std::clamp(physics_.servo_gain_per_s * (target_rad_[d] - q),
                                -model_.servo_max_velocity_rad_s, model_.servo_max_velocity_rad_s);
    dJointSetHingeParam(s.hinge[d], dParamVel, motors_on_ ? v : 0.0);
    dJointSetHingeParam(s.hinge[d], dParamFMax, motors_on_ ? model_.servo_max_torque_Nm : 0.0);
  }

  // Collisions: every robot geom against the ground plane; no self-collision (as Webots).
  dJointGroupEmpty(s.contact_group);
  s.sole_contacts.clear();
  contacts_ = ContactSummary{};
  if (s.ground) {
    constexpr int kMaxContacts = 8;
    dContactGeom cg[kMaxContacts];
    dSurfaceParameters surface{};
    surface.mode = dContactBounce | dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    surface.mu = physics_.friction_mu;
    surface.bounce = physics_.bounce;
    surface.bounce_vel = physics_.bounce_velocity_mps;
    surface.soft_erp = physics_.contact_erp();
    surface.soft_cfm = physics_.contact_cfm();
    if (s.sole_feedback.size() < 64) s.sole_feedback.resize(64);
    for (size_t gi = 0; gi < s.geoms.size(); ++gi) {
      const int n = dCollide(s.geoms[gi].first, s.ground, kMaxContacts, cg, sizeof(dContactGeom));
      if (n == 0) continue;
      const GeomRole role = s.geoms[gi].second;
      if (role == GeomRole::sole) {
        contacts_.sole_contacts += n;
        contacts_.sole_contacts_by_side[s.geom_side[gi] == Side::left ? 0 : 1] += n;
      }
      else if (role == GeomRole::foot) contacts_.foot_box_contacts += n;
      else contacts_.other_contacts += n;
      contacts_.links_touching |= std::uint64_t{1} << s.geom_link[gi];
      const dBodyID body = dGeomGetBody(s.geoms[gi].first);
      for (int k = 0; k < n; ++k) {
        dContact c{};
        c.surface = surface;
        c.geom = cg[k];
        dJointID cj = dJointCreateContact(s.world, s.contact_group, &c);
        dJointAttach(cj, body, nullptr);
        if (role == GeomRole::sole && s.sole_contacts.size() < s.sole_feedback.size()) {
          dJointSetFeedback(cj, &s.sole_feedback[s.sole_contacts.size()]);
          s.sole_contacts.push_back({cj, s.geom_side[gi], s.geom_group[gi], to_eigen(cg[k].pos)});
        }
      }
    }
  }

  if (physics_.stepper == Stepper::world_step) dWorldStep(s.world, physics_.dt_s);
  else dWorldQuickStep(s.world, physics_.dt_s);
  ++steps_;
  time_s_ = steps_ * physics_.dt_s;  // no drift from summing dt

  // Motor torque about each hinge axis, from the joint feedback on the child body,
  // taken about the anchor: tau = (t1 - r1 x f1) . axis.
  for (int d = 0; d < kDofCount; ++d) {
    dVector3 a, axis;
    dJointGetHingeAnchor(s.hinge[d], a);
    dJointGetHingeAxis(s.hinge[d], axis);
    const dBodyID child = dJointGetBody(s.hinge[d], 0);
    const Vector3d r1 = to_eigen(a) - to_eigen(dBodyGetPosition(child));
    const dJointFeedback& fb = s.hinge_feedback[d];
    const Vector3d t = to_eigen(fb.t1) - r1.cross(to_eigen(fb.f1));
    torque_Nm_[d] = t.dot(to_eigen(axis));
  }
  update_sensors();
}

void RobotSim::update_sensors() {
  Impl& s = *impl_;
  SensorFrame f;
  f.t_s = time_s_;
  // Sole sensors: each contact's normal force, split bilinearly onto the four plate
  // corners (exact when the contacts are the corners, as for a flat sole).
  for (size_t k = 0; k < s.sole_contacts.size(); ++k) {
    const auto& c = s.sole_contacts[k];
    const double fn = std::max(0.0, s.sole_feedback[k].f1[2]);  // plane normal is +z
    const int side = c.side == Side::left ? 0 : 1;
    const dBodyID foot = s.groups[c.group].body;
    const Matrix3d R = to_eigen_rotation(dBodyGetRotation(foot));
    const Vector3d p = R.transpose() * (c.position - to_eigen(dBodyGetPosition(foot))) + s.foot_com_in_foot[side];
    const double u = std::clamp((p.x() - model_.sole_x_range_m[0]) / (model_.sole_x_range_m[1] - model_.sole_x_range_m[0]), 0.0, 1.0);
    const double v = std::clamp((p.y() - model_.sole_y_range_m[0]) / (model_.sole_y_range_m[1] - model_.sole_y_range_m[0]), 0.0, 1.0);
    const int first = c.side == Side::left ? kLeftFootFirstSensor : kRightFootFirstSensor;
    f.sole_force_N[first + 0] += fn * u * v;                  // front-left
    f.sole_force_N[first + 1] += fn * u * (1 - v);            // front-right
    f.sole_force_N[first + 2] += fn * (1 - u) * (1 - v);      // rear-right
    f.sole_force_N[first + 3] += fn * (1 - u) * v;            // rear-left
  }
  const dBodyID torso = s.groups[s.torso_group].body;
  const Matrix3d Rt = to_eigen_rotation(dBodyGetRotation(torso));
  const Vector3d w = Rt.transpose() * to_eigen(dBodyGetAngularVel(torso));
  f.gyro_rad_s = {w.x(), w.y(), w.z()};
  const Vector3d up = Rt.transpose() * (-gravity_.normalized());
  f.tilt_roll_rad = std::atan2(up.y(), up.z());
  f.tilt_pitch_rad = std::atan2(-up.x(), up.z());
  const Vector3d com = com_position_m(), vcom = com_velocity_mps();
  f.com_m = {com.x(), com.y(), com.z()};
  f.com_velocity_mps = {vcom.x(), vcom.y(), vcom.z()};
  for (int side = 0; side < 2; ++side) {
    const dBodyID foot = s.groups[s.foot_group[side]].body;
    const Matrix3d R = to_eigen_rotation(dBodyGetRotation(foot));
    const Vector3d ankle = to_eigen(dBodyGetPosition(foot)) - R * s.foot_com_in_foot[side];
    f.foot_position_m[side] = {ankle.x(), ankle.y(), ankle.z()};
  }
  for (int d = 0; d < kDofCount; ++d) f.joint_angle_rad[d] = dJointGetHingeAngle(s.hinge[d]);
  sensors_ = f;
}

bool RobotSim::state_is_finite() const {
  for (const auto& g : impl_->groups) {
    const dReal* p = dBodyGetPosition(g.body);
    const dReal* v = dBodyGetLinearVel(g.body);
    const dReal* w = dBodyGetAngularVel(g.body);
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) return false;
  }
  return true;
}

DofArray RobotSim::joint_angles_rad() const {
  DofArray q{};
  for (int d = 0; d < kDofCount; ++d) q[d] = dJointGetHingeAngle(impl_->hinge[d]);
  return q;
}

DofArray RobotSim::joint_rates_rad_s() const {
  DofArray q{};
  for (int d = 0; d < kDofCount; ++d) q[d] = dJointGetHingeAngleRate(impl_->hinge[d]);
  return q;
}

Vector3d RobotSim::com_position_m() const {
  Vector3d sum = Vector3d::Zero();
  for (const auto& g : impl_->groups) sum += g.mass_kg * to_eigen(dBodyGetPosition(g.body));
  return sum / total_mass_kg_;
}

Vector3d RobotSim::com_velocity_mps() const {
  Vector3d sum = Vector3d::Zero();
  for (const auto& g : impl_->groups) sum += g.mass_kg * to_eigen(dBodyGetLinearVel(g.body));
  return sum / total_mass_kg_;
}

Vector3d RobotSim::torso_position_m() const {
  const dBodyID torso = impl_->groups[impl_->torso_group].body;
  return to_eigen(dBodyGetPosition(torso)) - torso_rotation() * impl_->torso_com_in_torso;
}

Matrix3d RobotSim::torso_rotation() const {
  return to_eigen_rotation(dBodyGetRotation(impl_->groups[impl_->torso_group].body));
}

double RobotSim::kinetic_energy_J() const {
  double e = 0.0;
  for (const auto& g : impl_->groups) {
    const Vector3d v = to_eigen(dBodyGetLinearVel(g.body));
    const Vector3d w = to_eigen(dBodyGetAngularVel(g.body));
    const Matrix3d R = to_eigen_rotation(dBodyGetRotation(g.body));
    e += 0.5 * g.mass_kg * v.squaredNorm() + 0.5 * w.dot(R * g.inertia_about_com * R.transpose() * w);
  }
  return e;
}

double RobotSim::potential_energy_J() const {
  return -total_mass_kg_ * gravity_.dot(com_position_m());
}

// --- Read-only views for recordings and viewers.

std::vector<RobotSim::Shape> RobotSim::shapes() const {
  const Impl& s = *impl_;
  std::vector<Shape> out;
  for (size_t gi = 0; gi < s.geoms.size(); ++gi) {
    const dGeomID g = s.geoms[gi].first;
    Shape sh;
    sh.body = s.geom_group[gi];
    sh.link = s.geom_link[gi];
    sh.role = s.geoms[gi].second;
    sh.sphere = dGeomGetClass(g) == dSphereClass;
    if (sh.sphere) {
      sh.size_m = Vector3d::Constant(dGeomSphereGetRadius(g));
    } else {
      dVector3 l;
      dGeomBoxGetLengths(g, l);
      sh.size_m = to_eigen(l);
    }
    sh.offset_m = to_eigen(dGeomGetOffsetPosition(g));
    dQuaternion q;
    dGeomGetOffsetQuaternion(g, q);
    sh.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    out.push_back(sh);
  }
  return out;
}

int RobotSim::body_root_link(int body) const { return impl_->groups.at(body).root_link; }
std::vector<int> RobotSim::body_links(int body) const { return impl_->groups.at(body).links; }
double RobotSim::body_mass_kg(int body) const { return impl_->groups.at(body).mass_kg; }
int RobotSim::body_of_link(int link) const { return impl_->group_of_link.at(link); }

Vector3d RobotSim::body_position_m(int body) const { return to_eigen(dBodyGetPosition(impl_->groups.at(body).body)); }

Eigen::Quaterniond RobotSim::body_orientation(int body) const {
  const dReal* q = dBodyGetQuaternion(impl_->groups.at(body).body);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

Isometry3d RobotSim::link_in_body(int link) const {
  // As built: the body frame is its root link's axes at the group's centre of mass.
  const BodyGroup& g = impl_->groups.at(impl_->group_of_link.at(link));
  const std::vector<Isometry3d> zero = link_frames(model_, DofArray{});
  Isometry3d in_root = zero[g.root_link].inverse() * zero[link];
  in_root.pretranslate(-g.com_in_root);
  return in_root;
}

}  // namespace walker
