#pragma once
// Every reflex's switch, variant and gains, with the thesis's names (one name in code, config
// and results). Gains are in thesis units; ReflexSet maps them to SI with ReflexScales
// (core/reflex_scales.hpp). Defaults: all reflexes off; gains at the thesis's main settings.
//
// Where the thesis reuses a name for different things, one name is chosen and the other noted:
//   B        eq. 15 gain (table ankle_reflex_proportional, "B").
//   B2_eq16  eq. 16 gain (the thesis's "B_2" of 3.3; not the hip B2). No value in the thesis.
//   B_ankle  eq. 17 gain; table ankle_reflex_derivative calls it "B3".
//   B_knee_rate, delta_knee_s, k_knee: eq. 20's "B", "delta" and eq. 21's "k".
//   B_knee   knee duration eps in ms; table knee_reflex_duration calls it "duration_ms".
//   B1, B2   hip reflex (eq. 22 and its ankle2 companion).
//   B_ankle_bis  eq. 25's "B4".   B_torso  eq. 26's "B".
//   turn_alpha_rad, turn_beta_rad: thesis 4.2's alpha and beta (table: alpha_plus_beta_rad).
#include <nlohmann/json.hpp>
#include <string_view>

#include "core/ankle_reflex.hpp"
#include "core/knee_reflex.hpp"
#include "core/param_spec.hpp"
#include "core/sagittal_reflex.hpp"
#include "core/torso_reflex.hpp"

namespace walker {

struct ReflexGains {
  // Lateral ankle (3.3). The thesis kept eq. 17 with B3 = 1/30 on flat ground.
  bool ankle_on = false;
  AnkleVariant ankle_variant = AnkleVariant::eq17_derivative;
  double B = 1.0 / 10000.0;   // eq. 15, best range 1/15000..1/6000
  double B2_eq16 = 1e-5;      // eq. 16: not given; = B x 0.1 s (eq. 15's best 0.1 s after landing)
  double B_ankle = 1.0 / 30.0;  // eq. 17

  // Knee (3.4): B = 10, delta = 0.1 s, eps = 300 ms (the thesis's Fig. 22 setting).
  bool knee_on = false;
  KneeVariant knee_variant = KneeVariant::eq20_ramp;
  double B_knee_rate = 10.0;
  double delta_knee_s = 0.1;
  double B_knee = 300.0;   // ms
  double k_knee = 50.0;    // 1/s, eq. 21 only: beta(t0) ~ e^(-2 k delta) = 4.5e-5 of the plateau

  // Hip (3.5): B1 = 2040 (best), B2 = 100.
  bool hip_on = false;
  double B1 = 2040.0;
  double B2 = 100.0;

  // Sagittal ankle (4.1): B_ankle_bis = 1/3 (speed 1.3 settings).
  bool sagittal_on = false;
  SagittalSignal sagittal_signal = SagittalSignal::com_over_support_m;
  double B_ankle_bis = 1.0 / 3.0;

  // Torso (4.4): B_torso = 800.
  bool torso_on = false;
  TorsoSignal torso_signal = TorsoSignal::tilt_pitch_rad;
  double B_torso = 800.0;

  // Turning (4.2): alpha = 0.13, beta = 0.11 rad.
  bool turning_on = false;
  double turn_alpha_rad = 0.13;
  double turn_beta_rad = 0.11;
};

// Every numeric gain above: name, unit ("thesis" + what the scale maps it to), default, range, help.
const ParamSpecList& reflex_param_specs();

// The member a gain name refers to (names as in reflex_param_specs); nullptr if unknown.
double* reflex_gain_by_name(ReflexGains& gains, std::string_view name);
const double* reflex_gain_by_name(const ReflexGains& gains, std::string_view name);

// Switches, variants (as "eq17", "com", "tilt", ...) and every gain by name.
nlohmann::json to_json(const ReflexGains& gains);

}  // namespace walker
