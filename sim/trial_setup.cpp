#include "sim/trial_setup.hpp"

#include <cmath>
#include <stdexcept>

#include "core/number_format.hpp"
#include "core/reflex_registry.hpp"

namespace walker {

namespace {

// The contact spring-damper that ODE's soft ERP/CFM make at a step dt: k = ERP/(dt CFM),
// c = (1 - ERP)/CFM (per contact point).
double stiffness_from(double erp, double cfm, double dt_s) { return erp / (dt_s * cfm); }
double damping_from(double erp, double cfm) { return (1.0 - erp) / cfm; }

SettingList condition_settings() {
  SettingList s = {
      Setting::number("speed", "1", 1.0, 0.05, 5.0,
                      "frequency multiplier of the learned walk (4.1; section 3 runs at 1.1)"),
      Setting::flag("backwards", false, "walk backwards: the frequency is inverted (4.3)"),
      Setting::number("amplitude", "1", 1.0, 0.0, 2.0, "amplitude multiplier of the oscillations (4.4: 0.72-0.76)"),
      Setting::number("slope_deg", "deg", 0.0, -20.0, 20.0, "uphill slope, made by tilting gravity (4.4)"),
      Setting::number("gravity_mps2", "m/s^2", 9.81, 0.1, 30.0, "gravity magnitude (4.5)"),
      Setting::number("duration_s", "s", 60.0, 0.1, 3600.0, "trial length (the thesis's infinity: 60 s)"),
      Setting::number("start_phase_rad", "rad", 0.0, -6.2832, 6.2832, "CPG clock phase at the start"),
  };
  for (Setting& x : s) x.in("condition");
  return s;
}

SettingList controller_settings() {
  Setting source =
      Setting::choice("alpha_source", {"cpg", "file"}, 0, "what plays alpha(t) of eq. 14")
          .in("readings")
          .rests_on("alpha(t) is the Fujitsu trajectory (eq. 14); \"in our previous simulations we used the original "
                    "Fujitsu trajectories, increasing their frequency by 10 percent\" (4.1)")
          .explain({"the learned CPG (2.4), started as cpg_start says",
                    "the walk file itself (read from the reference folder), time-scaled by the speed: its own start, "
                    "then its learned strides looped (core/alpha_source.hpp)"});
  Setting start = Setting::choice("cpg_start", {"staged", "together", "immediate", "teacher"}, 0,
                                  "how the CPG starts from rest (sets cpg_ramp_s and cpg_sagittal_delay_s)")
                      .in("readings")
                      .when("alpha_source", {"cpg"})
                      .rests_on("the thesis does not say; the Fujitsu walk file sways for a stride before its "
                                "steps grow and is steady from t = 5 s")
                      .explain({"the lateral sway ramps in over cpg_ramp_s, the steps over the next",
                                "every DOF ramps in together over cpg_ramp_s",
                                "full amplitude from the first step",
                                "the walk file's own start at the trial's speed (read from the reference folder), "
                                "then the CPG locked in phase at full amplitude"});
  start.presets = {{{"cpg_ramp_s", 2.5}, {"cpg_sagittal_delay_s", 2.5}},
                   {{"cpg_ramp_s", 2.5}, {"cpg_sagittal_delay_s", 0.0}},
                   {{"cpg_ramp_s", 0.0}, {"cpg_sagittal_delay_s", 0.0}},
                   {{"cpg_ramp_s", 0.0}, {"cpg_sagittal_delay_s", 0.0}}};
  SettingList s = {
      Setting::number("control_dt_s", "s", 0.01, 1e-4, 0.1,
                      "controller step, a whole multiple of dt_s (the walk file's 100 Hz)"),
      Setting::number("settle_s", "s", 0.5, 0.0, 10.0, "hold the start pose this long before the CPG starts"),
      source,
      start,
      Setting::number("cpg_ramp_s", "s", 2.5, 0.0, 20.0, "amplitude ramp from rest (smoothstep); 0 = none"),
      Setting::number("cpg_sagittal_delay_s", "s", 2.5, 0.0, 20.0,
                      "the sagittal DOFs (hip1, knee, ankle1) start their ramp this much later"),
      Setting::number("gait_scale_lateral", "1", 1.0, 0.9, 1.1,
                      "factor on the learned lateral oscillations (hip2, ankle2) about their offsets: a learned "
                      "waveform's few per cent against its teacher (the ensemble's uncertainty)"),
      Setting::number("gait_scale_sagittal", "1", 1.0, 0.9, 1.1,
                      "factor on the learned sagittal oscillations (hip1, knee, ankle1) about their offsets"),
      Setting::number("support_on_fraction", "1", 0.15, 0.01, 1.0,
                      "a foot becomes loaded when its four sensors reach this fraction of m g"),
      Setting::number("support_off_fraction", "1", 0.05, 0.0, 0.99,
                      "a loaded foot becomes unloaded below this fraction of m g (< support_on_fraction)"),
      Setting::choice("sensor_refresh", {"step", "impact"}, 0, "when the controller's sole sensor values refresh")
          .in("readings")
                      .rests_on("every time the robot's feet impact the ground, the physics library sends the measured values "
                    "to the controller (3.1)")
          .explain({"every control step", "a foot's values refresh only while that sole touches the ground"}),
      Setting::number("fall_min_torso_height_m", "m", 0.15, 0.0, 0.3, "a fall: the waist axis below this height"),
      Setting::number("fall_max_tilt_rad", "rad", 1.0, 0.1, 1.57, "a fall: the torso tilted beyond this"),
  };
  for (Setting& x : s)
    if (x.section.empty()) x.in("controller");
  return s;
}

SettingList physics_settings() {
  // Webots' world: softERP 0.5, softCFM 0.001 (HOAP2_MODEL 9), at its own basic time step.
  constexpr double kWebotsErp = 0.5, kWebotsCfm = 0.001;
  Setting profile =
      Setting::choice("physics", {"converged", "webots", "webots32"}, 0,
                      "physics profile: sets dt_s, control_dt_s, the contact and sensor_delay_steps")
          .rests_on("the thesis ran Webots (basicTimeStep 25 ms in hoap2_walk.wbt; Webots 5's default is 32 ms), "
                    "its controller a separate program exchanging values with the simulator once per step")
          .explain({"dWorldStep at 5 ms, control at 10 ms, the sensors read when the controller runs "
                    "(chosen by the dt study, sim/README.md)",
                    "Webots' 25 ms: physics step = control step, contact from softERP 0.5 / softCFM 0.001 at "
                    "25 ms, the foot-sensor values one step old when the controller sees them",
                    "the same at 32 ms, Webots 5's default basicTimeStep"});
  profile.presets = {
      {{"dt_s", 0.005}, {"control_dt_s", 0.01}, {"contact_stiffness_N_m", 2.0e4},
       {"contact_damping_Ns_m", 500.0}, {"sensor_delay_steps", 0.0}},
      {{"dt_s", 0.025}, {"control_dt_s", 0.025}, {"contact_stiffness_N_m", stiffness_from(kWebotsErp, kWebotsCfm, 0.025)},
       {"contact_damping_Ns_m", damping_from(kWebotsErp, kWebotsCfm)}, {"sensor_delay_steps", 1.0}},
      {{"dt_s", 0.032}, {"control_dt_s", 0.032}, {"contact_stiffness_N_m", stiffness_from(kWebotsErp, kWebotsCfm, 0.032)},
       {"contact_damping_Ns_m", damping_from(kWebotsErp, kWebotsCfm)}, {"sensor_delay_steps", 1.0}},
  };
  SettingList s = {
      profile,
      Setting::number("dt_s", "s", 0.005, 1e-5, 0.05, "physics step"),
      Setting::choice("stepper", {"world_step", "quick_step"}, 0,
                      "ODE stepper: dWorldStep (exact LCP, what Webots uses) or dWorldQuickStep"),
      Setting::number("quick_step_iterations", "1", 20, 1, 1000, "dWorldQuickStep iterations")
          .whole()
          .when("stepper", {"quick_step"}),
      Setting::number("contact_stiffness_N_m", "N/m", 2.0e4, 1.0, 1e9,
                      "ground contact spring per contact point (uncertain: 1e4..1e5)")
          .log(),
      Setting::number("contact_damping_Ns_m", "N s/m", 500.0, 0.0, 1e7,
                      "ground contact damper per contact point (uncertain: 250..2000)")
          .log(),
      Setting::number("friction_mu", "1", 1.0, 0.0, 100.0, "Coulomb friction (Webots world: 1; thesis 3.1: 0.995)"),
      Setting::number("bounce", "1", 0.5, 0.0, 1.0, "contact restitution (Webots world: 0.5)"),
      Setting::number("bounce_velocity_mps", "m/s", 0.01, 0.0, 10.0, "minimum speed for a bounce (Webots: 0.01)"),
      Setting::number("joint_erp", "1", 0.2, 0.0, 1.0, "joint error reduction (ODE/Webots default)"),
      Setting::number("joint_cfm", "1", 1e-5, 0.0, 1.0, "joint constraint force mixing (ODE/Webots default)").log(),
      Setting::number("servo_gain_per_s", "1/s", 10.0, 0.1, 100.0,
                      "servo P: velocity = P (target - angle) (HOAP2_MODEL 8: 10; uncertain 8..12)"),
      Setting::number("sensor_delay_steps", "1", 0, 0, 5, "control steps between a sensor reading and its use")
          .whole(),
  };
  for (Setting& x : s) x.in("physics");
  return s;
}

}  // namespace

const std::shared_ptr<const SettingRegistry>& trial_registry() {
  static const std::shared_ptr<const SettingRegistry> registry = [] {
    SettingList all = condition_settings();
    for (auto* part : {&controller_settings, &physics_settings, &reflex_settings}) {
      const SettingList more = (*part)();
      all.insert(all.end(), more.begin(), more.end());
    }
    return std::make_shared<const SettingRegistry>(std::move(all));
  }();
  return registry;
}

Condition TrialSetup::condition() const {
  Condition c;
  c.speed = number("speed");
  c.backwards = flag("backwards");
  c.amplitude = number("amplitude");
  c.slope_deg = number("slope_deg");
  c.gravity_mps2 = number("gravity_mps2");
  c.duration_s = number("duration_s");
  c.start_phase_rad = number("start_phase_rad");
  return c;
}

ControllerSettings TrialSetup::controller() const {
  ControllerSettings c;
  c.control_dt_s = steps_per_control() * number("dt_s");
  c.settle_s = number("settle_s");
  c.cpg.ramp_s = number("cpg_ramp_s");
  c.cpg.sagittal_delay_s = number("cpg_sagittal_delay_s");
  for (int k = 0; k < kDofCount; ++k) {
    const Dof d = static_cast<Dof>(k);
    if (is_lateral_dof(d)) c.cpg.dof_scale[k] = number("gait_scale_lateral");
    if (is_sagittal_dof(d)) c.cpg.dof_scale[k] = number("gait_scale_sagittal");
  }
  c.alpha_kind = choice("alpha_source") == "file"  ? AlphaKind::file
                 : choice("cpg_start") == "teacher" ? AlphaKind::teacher
                                                     : AlphaKind::cpg;
  c.support.on_fraction = number("support_on_fraction");
  c.support.off_fraction = number("support_off_fraction");
  c.fall.min_torso_height_m = number("fall_min_torso_height_m");
  c.fall.max_tilt_rad = number("fall_max_tilt_rad");
  c.sensor_refresh = static_cast<SensorRefresh>(static_cast<int>(value("sensor_refresh")));
  c.sensor_delay_steps = static_cast<int>(number("sensor_delay_steps"));
  return c;
}

PhysicsSettings TrialSetup::physics() const {
  PhysicsSettings p;
  p.dt_s = number("dt_s");
  p.stepper = static_cast<Stepper>(static_cast<int>(value("stepper")));
  p.quick_step_iterations = static_cast<int>(number("quick_step_iterations"));
  p.contact_stiffness_N_m = number("contact_stiffness_N_m");
  p.contact_damping_Ns_m = number("contact_damping_Ns_m");
  p.friction_mu = number("friction_mu");
  p.bounce = number("bounce");
  p.bounce_velocity_mps = number("bounce_velocity_mps");
  p.joint_erp = number("joint_erp");
  p.joint_cfm = number("joint_cfm");
  p.servo_gain_per_s = number("servo_gain_per_s");
  return p;
}

long TrialSetup::steps_per_control() const {
  const double ratio = number("control_dt_s") / number("dt_s");
  const long n = std::lround(ratio);
  if (n < 1 || std::abs(ratio - static_cast<double>(n)) > 1e-9 * ratio)
    throw std::invalid_argument("control_dt_s: " + shortest_text(number("control_dt_s")) +
                                " s is not a whole multiple of dt_s " + shortest_text(number("dt_s")) + " s");
  return n;
}

void TrialSetup::check_consistent() const {
  steps_per_control();
  const double on = number("support_on_fraction"), off = number("support_off_fraction");
  // SupportPhase's hysteresis: a foot that loads at `on` must unload below it.
  if (!(off < on))
    throw std::invalid_argument("support_off_fraction: " + shortest_text(off) + " must be below support_on_fraction (" +
                                shortest_text(on) + ")");
}

TrialSetup read_trial_setup(ConfigReader& cfg, TrialSetup base) {
  base.read(cfg);
  return base;
}

}  // namespace walker
