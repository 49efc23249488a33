#include "core/ankle_reflex.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/reflex_scales.hpp"

namespace walker {

double ankle_eq15_beta_rad(double k_rad_per_N, double c_N) { return -k_rad_per_N * c_N; }  // eq. 15

double ankle_eq16_beta_rad(double k_rad_s_per_N, double c_N, double t_s, double t0_s,
                           double min_elapsed_s) {
  const double elapsed_s = std::max(t_s - t0_s, min_elapsed_s);  // guard t = t0; +inf before landing
  return -k_rad_s_per_N * c_N / elapsed_s;                      // eq. 16
}

std::array<double, 2> AnkleSignalReader::read(const SensorFrame& frame, const SupportState& support) {
  const double c_left = lateral_cop_N(frame, Side::left), c_right = lateral_cop_N(frame, Side::right);
  switch (signal_) {
    case AnkleSignal::foot: return {c_left, c_right};
    case AnkleSignal::stance: return {c_left + c_right, c_left + c_right};
    case AnkleSignal::body: {
      const double c = foot_force_N(frame, Side::right) - foot_force_N(frame, Side::left);
      return {c, c};
    }
    case AnkleSignal::landing_hold: {
      const std::array<double, 2> c{c_left, c_right};
      for (int f = 0; f < 2; ++f) {
        if (support.events.landed[f]) held_N_[f] = c[f];
        if (!support.loaded[f]) held_N_[f] = 0.0;
      }
      return held_N_;
    }
  }
  return {0.0, 0.0};
}

AnkleReflex::AnkleReflex(const AnkleConfig& config)
    : config_(config),
      reader_(config.signal),
      eq17_{DerivativeReflex(ankle_sign_factor(config.sign) * config.k_si),
            DerivativeReflex(ankle_sign_factor(config.sign) * config.k_si)} {}

void AnkleReflex::reset() {
  reader_.reset();
  for (auto& integ : eq17_) integ.reset();
}

std::array<double, 2> AnkleReflex::step(const SensorFrame& frame, const SupportState& support, double dt_s) {
  const std::array<double, 2> c = reader_.read(frame, support);
  const double s = ankle_sign_factor(config_.sign);
  // eq. 16's t0: each foot's own landing, or either foot's latest for a shared c.
  const double latest_landing_s = std::max(support.last_landing_t_s[0], support.last_landing_t_s[1]);
  std::array<double, 2> beta{};
  for (int i = 0; i < 2; ++i) {
    switch (config_.variant) {
      case AnkleVariant::eq15_proportional: beta[i] = -s * ankle_eq15_beta_rad(config_.k_si, c[i]); break;
      case AnkleVariant::eq16_stance_decay: {
        const double t0_s = reader_.shared() ? latest_landing_s : support.last_landing_t_s[i];
        beta[i] = -s * ankle_eq16_beta_rad(config_.k_si, c[i], frame.t_s, t0_s, dt_s);
        break;
      }
      case AnkleVariant::eq17_derivative: beta[i] = eq17_[i].step(c[i]); break;
    }
  }
  return beta;
}

void AnkleReflex::step(const ReflexInput& in, ReflexOutput& out) {
  const auto beta = step(in.frame, in.support, in.dt_s);
  out.beta_rad[index(Dof::l_ankle2)] += beta[foot_index(Side::left)];
  out.beta_rad[index(Dof::r_ankle2)] += beta[foot_index(Side::right)];
}

ReflexDecl ankle_reflex_decl() {
  ReflexDecl d;
  d.name = "ankle";
  d.summary = "lateral ankle reflex on ankle2 from the sole's centre of pressure (3.3, eq. 15-17)";
  d.settings = {
      Setting::choice("ankle_variant", {"eq15", "eq16", "eq17"}, 2,
                      "eq. 15 beta = B c, eq. 16 beta = B2 c/(t - t0), eq. 17 d(beta) = B3 dc (the thesis keeps eq. 17)")
          .in("variants"),
      // Default body and webots: chosen by the fidelity study (results/fidelity.json, model m052).
      Setting::choice("ankle_c", {"foot", "stance", "body", "landing_hold"}, 2, "what c of eq. 15-17 is")
          .in("readings")
          .rests_on("c(t) is the foot's center of pressure (the sum of the sensor values on the right of the sole, "
                    "minus the sum of the sensor values on the left) (3.3); every time the robot's feet impact the "
                    "ground, the physics library sends the measured values to the controller (3.1)")
          .explain({"each foot's own right-minus-left corners drive its own ankle2",
                    "right-minus-left corners of both soles, one beta for both ankle2",
                    "F_right - F_left (whole soles), one beta for both ankle2",
                    "each foot's c sampled at its landing, held through its stance"}),
      Setting::choice("ankle_sign", {"fujitsu", "webots"}, 1, "in which joint sense beta = +B c holds")
          .in("readings")
          .rests_on("beta(t) = B c(t) (eq. 15), in the controller's unstated joint convention")
          .explain({"the Fujitsu file's sense (ankle-roll pulse -209): beta = -B c in model coordinates",
                    "the model's (Webots) sense: beta = +B c in model coordinates"}),
      Setting::number("B", "rad/N", 1.0 / 10000.0, 0.0, 0.01,
                      "eq. 15 gain; thesis best 1/15000..1/6000")
          .in("gains")
          .when("ankle_variant", {"eq15"})
          .log(),
      Setting::number("B2_eq16", "rad*s/N", 1e-5, 0.0, 1e-3,
                      "eq. 16 gain B_2; no thesis value (default = B x 0.1 s)")
          .in("gains")
          .when("ankle_variant", {"eq16"})
          .log(),
      Setting::number("B_ankle", "thesis", 1.0 / 30.0, 0.0, 10.0,
                      "eq. 17 gain (B3 of 3.3, B_Ankle of 4.1), x scale_ankle_eq17 -> rad/N; walks for 1/1000..2")
          .in("gains")
          .when("ankle_variant", {"eq17"})
          .log(),
      Setting::number("scale_ankle_eq17", "rad/N per unit", kScaleAnkleEq17, kScaleAnkleEq17Min, kScaleAnkleEq17Max,
                      "eq. 17 thesis gain -> rad/N (a calibration, core/reflex_scales.hpp)")
          .in("scales")
          .when("ankle_variant", {"eq17"})
          .rests_on("eq. 15 walks at 1/1000 (38 s) and falls at 1/500 (2 s); eq. 17 walks at B3 = 2 and falls at 5"),
  };
  for (Setting& s : d.settings) s.of("ankle");
  d.make = [](const SettingValues& v) {
    AnkleConfig c;
    c.variant = static_cast<AnkleVariant>(static_cast<int>(v.value("ankle_variant")));
    c.signal = static_cast<AnkleSignal>(static_cast<int>(v.value("ankle_c")));
    c.sign = static_cast<AnkleSign>(static_cast<int>(v.value("ankle_sign")));
    switch (c.variant) {
      case AnkleVariant::eq15_proportional: c.k_si = kScaleAnkleEq15 * v.number("B"); break;
      case AnkleVariant::eq16_stance_decay: c.k_si = kScaleAnkleEq16 * v.number("B2_eq16"); break;
      case AnkleVariant::eq17_derivative: c.k_si = v.number("scale_ankle_eq17") * v.number("B_ankle"); break;
    }
    return std::make_unique<AnkleReflex>(c);
  };
  return d;
}

const char* to_string(AnkleVariant v) {
  switch (v) {
    case AnkleVariant::eq15_proportional: return "eq15";
    case AnkleVariant::eq16_stance_decay: return "eq16";
    case AnkleVariant::eq17_derivative: return "eq17";
  }
  return "?";
}

AnkleVariant parse_ankle_variant(const char* name) {
  const std::string s(name);
  if (s == "eq15") return AnkleVariant::eq15_proportional;
  if (s == "eq16") return AnkleVariant::eq16_stance_decay;
  if (s == "eq17") return AnkleVariant::eq17_derivative;
  throw std::invalid_argument("unknown ankle variant '" + s + "' (eq15|eq16|eq17)");
}

}  // namespace walker
