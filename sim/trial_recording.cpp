#include "sim/trial_recording.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace walker {

const char* to_string(TrialEventKind k) {
  switch (k) {
    case TrialEventKind::landed: return "landed";
    case TrialEventKind::lifted: return "lifted";
    case TrialEventKind::fell: return "fell";
    case TrialEventKind::diverged: return "diverged";
  }
  return "?";
}

namespace {

std::array<double, 3> arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
std::array<double, 4> arr(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace

TrialRecorder::TrialRecorder(TrialRecording& rec, const Hoap2Model& model, const RobotSim& robot, double record_dt_s)
    : rec_(rec), model_(model) {
  rec_.record_dt_s = record_dt_s;
  if (robot.body_count() > 32) throw std::logic_error("TrialRecording::bodies_touching holds at most 32 bodies");
  RecordedGeometry& g = rec_.geometry;
  for (int b = 0; b < robot.body_count(); ++b) {
    RecordedBody body;
    body.name = model.links[robot.body_root_link(b)].name;
    for (int li : robot.body_links(b)) body.links.push_back(model.links[li].name);
    body.mass_kg = robot.body_mass_kg(b);
    g.bodies.push_back(body);
  }
  for (const RobotSim::Shape& s : robot.shapes()) {
    RecordedShape r;
    r.link = model.links[s.link].name;
    r.role = s.role;
    r.sphere = s.sphere;
    r.size_m = arr(s.size_m);
    r.offset_m = arr(s.offset_m);
    r.rotation_wxyz = arr(s.rotation);
    g.bodies[s.body].shapes.push_back(r);
  }
  g.gravity_mps2 = arr(robot.gravity_mps2());
  g.total_mass_kg = robot.total_mass_kg();
  for (int side = 0; side < 2; ++side) {
    const int link = model.link_index(side == 0 ? "l_foot" : "r_foot");
    g.foot_body[side] = robot.body_of_link(link);
    const Eigen::Isometry3d in_body = robot.link_in_body(link);
    const double front = model.sole_x_range_m[1], rear = model.sole_x_range_m[0];
    const double left = model.sole_y_range_m[1], right = model.sole_y_range_m[0];
    // core/sensor_frame.hpp: front-left, front-right, rear-right, rear-left.
    const std::array<Eigen::Vector3d, 4> corners = {Eigen::Vector3d(front, left, model.sole_z_m),
                                                    Eigen::Vector3d(front, right, model.sole_z_m),
                                                    Eigen::Vector3d(rear, right, model.sole_z_m),
                                                    Eigen::Vector3d(rear, left, model.sole_z_m)};
    const int first = side == 0 ? kLeftFootFirstSensor : kRightFootFirstSensor;
    for (int k = 0; k < kSensorsPerFoot; ++k) g.sole_corner_m[first + k] = arr(in_body * corners[k]);
  }
}

void TrialRecorder::control_step(const RobotSim& robot, const SensorFrame& frame, const SupportState& support,
                                 const DofArray& alpha, const DofArray& beta, bool sample) {
  for (int f = 0; f < 2; ++f) {
    if (support.events.landed[f]) rec_.events.push_back({frame.t_s, TrialEventKind::landed, f, "", {}});
    if (support.events.lifted[f]) rec_.events.push_back({frame.t_s, TrialEventKind::lifted, f, "", {}});
  }
  alpha_ = alpha;
  theta_ = robot.targets();
  beta_ = beta;
  stance_ = static_cast<int>(support.stance);
  if (sample) add_sample(robot, frame, frame.t_s);
}

void TrialRecorder::finish(const RobotSim& robot, double t_s, bool fell, bool diverged, const std::string& cause) {
  if (diverged) {
    rec_.events.push_back({t_s, TrialEventKind::diverged, -1, "diverged", {}});
    return;  // the state is not finite: no last sample
  }
  if (fell) {
    TrialEvent e{t_s, TrialEventKind::fell, -1, cause, {}};
    for (size_t li = 0; li < model_.links.size(); ++li)
      if (((robot.contacts().links_touching >> li) & 1U) && model_.links[li].role == GeomRole::body)
        e.links.push_back(model_.links[li].name);
    rec_.events.push_back(e);
  }
  if (rec_.t_s.empty() || t_s > rec_.t_s.back()) {
    SensorFrame frame = robot.sensors();
    frame.t_s = t_s;
    add_sample(robot, frame, t_s);
  }
}

void TrialRecorder::add_sample(const RobotSim& robot, const SensorFrame& frame, double t_s) {
  TrialRecording& rec = rec_;
  rec.t_s.push_back(t_s);
  rec.alpha_rad.push_back(alpha_);
  rec.theta_rad.push_back(theta_);
  rec.angle_rad.push_back(frame.joint_angle_rad);
  rec.beta_rad.push_back(beta_);
  rec.sole_force_N.push_back(frame.sole_force_N);
  rec.lateral_cop_N.push_back({lateral_cop_N(frame, Side::left), lateral_cop_N(frame, Side::right)});
  const RecordedGeometry& g = rec.geometry;
  std::array<std::array<double, 3>, 2> cop{};
  for (int side = 0; side < 2; ++side) {
    const int b = g.foot_body[side];
    const Eigen::Vector3d p = robot.body_position_m(b);
    const Eigen::Quaterniond q = robot.body_orientation(b);
    const int first = side == 0 ? kLeftFootFirstSensor : kRightFootFirstSensor;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double force = 0.0;
    for (int k = 0; k < kSensorsPerFoot; ++k) {
      const auto& c = g.sole_corner_m[first + k];
      const double f = frame.sole_force_N[first + k];
      sum += f * (p + q * Eigen::Vector3d(c[0], c[1], c[2]));
      force += f;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    cop[side] = force > 0.0 ? arr(Eigen::Vector3d(sum / force)) : std::array<double, 3>{nan, nan, nan};
  }
  rec.cop_m.push_back(cop);
  rec.com_m.push_back(frame.com_m);
  rec.torso_position_m.push_back(arr(robot.torso_position_m()));
  rec.tilt_rad.push_back({frame.tilt_roll_rad, frame.tilt_pitch_rad});
  const Eigen::Matrix3d R = robot.torso_rotation();
  rec.torso_yaw_rad.push_back(std::atan2(R(1, 0), R(0, 0)));
  rec.stance.push_back(stance_);
  std::vector<BodyPose> poses(g.bodies.size());
  for (size_t b = 0; b < poses.size(); ++b) {
    poses[b].position_m = arr(robot.body_position_m(static_cast<int>(b)));
    poses[b].quaternion_wxyz = arr(robot.body_orientation(static_cast<int>(b)).normalized());
  }
  rec.body_pose.push_back(std::move(poses));
  std::uint32_t touching = 0;
  for (size_t li = 0; li < model_.links.size(); ++li)
    if ((robot.contacts().links_touching >> li) & 1U) touching |= 1U << robot.body_of_link(static_cast<int>(li));
  rec.bodies_touching.push_back(touching);
}

}  // namespace walker
