#include "sim/trial.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "core/alpha_source.hpp"
#include "core/math_constants.hpp"
#include "core/reflex_set.hpp"
#include "core/support_phase.hpp"
#include "core/turning.hpp"
#include "core/walk_csv.hpp"
#include "core/walk_trajectory.hpp"
#include "sim/circle_fit.hpp"
#include "sim/robot_sim.hpp"
#include "sim/sensor_pipeline.hpp"
#include "sim/stand.hpp"

namespace walker {

const char* to_string(TrialStatus s) {
  switch (s) {
    case TrialStatus::walking: return "walking";
    case TrialStatus::fell: return "fell";
    case TrialStatus::diverged: return "diverged";
  }
  return "?";
}

namespace {

double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// A repeat's start phase, for the file's own start (which has no phase): an offset of the file's
// clock within one of its 10 ms rows, phase / 2 pi of a row. The start stays the file's; the
// trials differ by less than a row, which is what a chaotic walk needs to be sampled.
double file_start_offset_s(double start_phase_rad) {
  double u = std::fmod(start_phase_rad, kTwoPi);
  if (u < 0.0) u += kTwoPi;
  return 0.01 * u / kTwoPi;
}

struct Accumulator {
  double sum = 0.0, sum_sq = 0.0;
  long n = 0;
  void add(double v) {
    sum += v;
    sum_sq += v * v;
    ++n;
  }
  double variance() const { return n > 1 ? std::max(0.0, sum_sq / n - (sum / n) * (sum / n)) : 0.0; }
  double rms() const { return n > 0 ? std::sqrt(sum_sq / n) : 0.0; }
};

}  // namespace

TrialResult run_trial(const Hoap2Model& model, std::shared_ptr<const LearnedGait> gait, const TrialSetup& setup,
                      const RecordOptions& record) {
  const Condition c = setup.condition();
  const ControllerSettings ctl = setup.controller();
  const PhysicsSettings physics = setup.physics();
  AlphaSettings alpha_settings;
  alpha_settings.kind = ctl.alpha_kind;
  alpha_settings.cpg = ctl.cpg;
  alpha_settings.cpg.start_phase_rad = c.start_phase_rad;
  alpha_settings.file_start_offset_s = file_start_offset_s(c.start_phase_rad);
  AlphaSource cpg(gait, ctl.alpha_kind == AlphaKind::cpg ? nullptr : load_walk_trajectory(default_walk_csv_path()),
                  alpha_settings);
  cpg.set_frequency_multiplier(c.backwards ? -c.speed : c.speed);  // thesis 4.3
  cpg.set_amplitude_multiplier(c.amplitude);

  RobotPlacement place;
  place.pose_rad = cpg.targets();  // alpha at t = 0: the CPG's offset pose, or the file's first pose
  RobotSim robot(model, physics, gravity_vector(c.gravity_mps2, c.slope_deg * M_PI / 180.0), place);
  ReflexSet reflexes(setup);
  SupportPhaseConfig sp = ctl.support;
  sp.body_weight_N = robot.total_mass_kg() * c.gravity_mps2;
  SupportPhase support(sp);
  SensorPipeline sensors(ctl.sensor_refresh, ctl.sensor_delay_steps);

  TrialResult r;
  if (record.record) r.recording = std::make_shared<TrialRecording>();
  const long steps_per_control = setup.steps_per_control();
  const double control_dt = ctl.control_dt_s;
  const long settle_steps = std::lround(ctl.settle_s / physics.dt_s);
  for (long i = 0; i < settle_steps; ++i) robot.step();
  const double t_start = robot.time_s();

  const double left_hip1_amplitude = gait->dofs[index(Dof::l_hip1)].oscillators.empty()
                                         ? 1.0
                                         : gait->dofs[index(Dof::l_hip1)].oscillators[0].amplitude_rad;
  const Eigen::Vector3d p0 = robot.torso_position_m();
  double yaw_prev = yaw_of(robot.torso_rotation()), heading = 0.0;
  Accumulator cop, roll, pitch;
  double roll_max = 0.0, pitch_max = 0.0;
  std::vector<double> path_x, path_y;
  const long n_control = std::lround(c.duration_s / control_dt);
  const long record_every = std::max(1L, std::lround(record.record_dt_s / control_dt));
  std::optional<TrialRecorder> recorder;
  if (r.recording) recorder.emplace(*r.recording, model, robot, record_every * control_dt);
  DofArray theta{};

  for (long k = 0; k < n_control && r.status == TrialStatus::walking; ++k) {
    SensorFrame measured = robot.sensors();
    measured.t_s = robot.time_s() - t_start;
    const ContactSummary& touch = robot.contacts();
    const SensorFrame frame =
        sensors.push(measured, {touch.sole_contacts_by_side[0] > 0, touch.sole_contacts_by_side[1] > 0});
    const SupportState sup = support.update(frame);
    for (int f = 0; f < 2; ++f) r.steps_taken += sup.events.landed[f] ? 1 : 0;
    const DofArray& alpha = cpg.step(control_dt);
    const double turn_phase = turning_phase_from_cpg(cpg.left_hip1_phase_rad(), left_hip1_amplitude);
    const ReflexOutput out = reflexes.step(ReflexInput{frame, sup, turn_phase, control_dt});
    cpg.set_hip2_radius_input(out.hip2_radius_input_G);  // eq. 23-24, from the next step
    for (int d = 0; d < kDofCount; ++d) theta[d] = alpha[d] + out.beta_rad[d];  // eq. 14
    robot.set_targets(theta);

    // Metrics of this control step, from what was measured (not what the controller saw).
    if (sup.stance == Stance::left) cop.add(lateral_cop_N(measured, Side::left));
    if (sup.stance == Stance::right) cop.add(lateral_cop_N(measured, Side::right));
    roll.add(measured.tilt_roll_rad);
    pitch.add(measured.tilt_pitch_rad);
    roll_max = std::max(roll_max, std::abs(measured.tilt_roll_rad));
    pitch_max = std::max(pitch_max, std::abs(measured.tilt_pitch_rad));
    const Eigen::Vector3d p = robot.torso_position_m();
    path_x.push_back(p.x());
    path_y.push_back(p.y());
    if (recorder) recorder->control_step(robot, measured, sup, alpha, out.beta_rad, k % record_every == 0);

    for (long i = 0; i < steps_per_control; ++i) {
      robot.step();
      ++r.physics_steps;
      const DofArray& tau = robot.motor_torques_Nm();
      const DofArray omega = robot.joint_rates_rad_s();
      for (int d = 0; d < kDofCount; ++d) r.energy_J += std::abs(tau[d] * omega[d]) * physics.dt_s;
      if (!robot.state_is_finite()) {
        r.status = TrialStatus::diverged;
        r.fall_cause = "diverged";
        break;
      }
      const FallCause cause = detect_fall(robot, ctl.fall);
      if (cause != FallCause::none) {
        r.status = TrialStatus::fell;
        r.fall_cause = to_string(cause);
        break;
      }
    }
    if (r.status == TrialStatus::walking) {
      const double yaw = yaw_of(robot.torso_rotation());
      heading += std::remainder(yaw - yaw_prev, 2.0 * M_PI);
      yaw_prev = yaw;
    }
  }

  if (recorder)
    recorder->finish(robot, robot.time_s() - t_start, r.status == TrialStatus::fell, r.status == TrialStatus::diverged,
                     r.fall_cause);
  r.walk_time_s = std::min(c.duration_s, robot.time_s() - t_start);
  if (r.status == TrialStatus::diverged) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.distance_m = r.mean_speed_mps = r.lateral_m = r.turn_radius_m = nan;
    r.heading_change_rad = heading;
  } else {
    const Eigen::Vector3d d = robot.torso_position_m() - p0;
    r.distance_m = d.x();
    r.lateral_m = d.y();
    r.mean_speed_mps = r.walk_time_s > 0 ? r.distance_m / r.walk_time_s : 0.0;
    r.heading_change_rad = heading;
    r.turn_radius_m = std::numeric_limits<double>::quiet_NaN();
    if (std::abs(heading) > 1.0) {
      const Circle circle = fit_circle(path_x, path_y);
      if (circle.ok) r.turn_radius_m = circle.radius_m;
    }
  }
  r.cop_variance_N2 = cop.variance();
  r.tilt_roll_rms_rad = roll.rms();
  r.tilt_pitch_rms_rad = pitch.rms();
  r.tilt_roll_max_rad = roll_max;
  r.tilt_pitch_max_rad = pitch_max;
  // Energy per weight and metre (dimensionless); the weight under this condition's gravity.
  r.cost_of_transport = r.energy_J / (robot.total_mass_kg() * c.gravity_mps2 * std::abs(r.distance_m));
  return r;
}

}  // namespace walker
