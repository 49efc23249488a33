#include "experiments/trial_setup.hpp"

#include <cmath>
#include <stdexcept>

namespace walker {

namespace {

bool* switch_by_name(TrialSetup& s, const std::string& name) {
  ReflexGains& g = s.gains;
  if (name == "ankle") return &g.ankle_on;
  if (name == "knee") return &g.knee_on;
  if (name == "hip") return &g.hip_on;
  if (name == "sagittal") return &g.sagittal_on;
  if (name == "torso") return &g.torso_on;
  if (name == "turning") return &g.turning_on;
  if (name == "backwards") return &s.condition.backwards;
  return nullptr;
}

// Thesis 4.2 keeps alpha/beta at 0.13/0.11 while varying alpha + beta.
constexpr double kTurnAlphaShare = 0.13 / (0.13 + 0.11);

}  // namespace

const std::vector<std::string>& reflex_switch_names() {
  static const std::vector<std::string> names = {"ankle", "knee", "hip", "sagittal", "torso", "turning", "backwards"};
  return names;
}

bool is_value_name(const std::string& name) {
  TrialSetup s;
  return switch_by_name(s, name) || condition_value_by_name(s.condition, name) ||
         reflex_gain_by_name(s.gains, name) || name == "alpha_plus_beta_rad";
}

void apply_value(TrialSetup& s, const std::string& name, double value) {
  if (!std::isfinite(value)) throw std::invalid_argument(name + ": value is not finite");
  if (bool* sw = switch_by_name(s, name)) {
    if (value != 0.0 && value != 1.0) throw std::invalid_argument(name + ": a switch is 0 or 1");
    *sw = value != 0.0;
  } else if (double* c = condition_value_by_name(s.condition, name)) {
    *c = value;
  } else if (double* g = reflex_gain_by_name(s.gains, name)) {
    *g = value;
  } else if (name == "alpha_plus_beta_rad") {
    s.gains.turning_on = true;
    s.gains.turn_alpha_rad = value * kTurnAlphaShare;
    s.gains.turn_beta_rad = value * (1.0 - kTurnAlphaShare);
  } else {
    throw std::invalid_argument("unknown parameter '" + name + "'");
  }
}

void apply_variant(TrialSetup& s, const std::string& name, const std::string& value) {
  try {
    if (name == "ankle_variant") s.gains.ankle_variant = parse_ankle_variant(value.c_str());
    else if (name == "knee_variant") s.gains.knee_variant = parse_knee_variant(value.c_str());
    else if (name == "sagittal_signal") s.gains.sagittal_signal = parse_sagittal_signal(value.c_str());
    else if (name == "torso_signal") s.gains.torso_signal = parse_torso_signal(value.c_str());
    else throw std::invalid_argument("unknown variant '" + name + "'");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
}

TrialSetup read_trial_setup(ConfigReader& cfg, TrialSetup s) {
  ConfigReader cond = cfg.child("condition");
  for (const auto& spec : condition_param_specs()) {
    ParamSpec sp = spec;
    sp.default_value = *condition_value_by_name(s.condition, spec.name);
    *condition_value_by_name(s.condition, spec.name) = cond.number(sp);
  }
  s.condition.backwards = cond.boolean("backwards", s.condition.backwards);
  ConfigReader reflexes = cfg.child("reflexes");
  for (const auto& name : reflex_switch_names()) {
    if (name == "backwards") continue;
    bool* sw = switch_by_name(s, name);
    *sw = reflexes.boolean(name, *sw);
  }
  ConfigReader variants = cfg.child("variants");
  const std::vector<std::pair<std::string, std::vector<std::string>>> variant_keys = {
      {"ankle_variant", {"eq15", "eq16", "eq17"}},
      {"knee_variant", {"eq18", "eq20", "eq21"}},
      {"sagittal_signal", {"com", "cop"}},
      {"torso_signal", {"tilt", "rate"}}};
  for (const auto& [key, allowed] : variant_keys) {
    if (!variants.has(key)) continue;
    const std::string v = variants.string(key, "", allowed);
    try {
      apply_variant(s, key, v);
    } catch (const std::invalid_argument& e) {
      variants.fail(key, e.what());
    }
  }
  ConfigReader gains = cfg.child("gains");
  for (const auto& spec : reflex_param_specs()) {
    ParamSpec sp = spec;
    sp.default_value = *reflex_gain_by_name(s.gains, spec.name);
    *reflex_gain_by_name(s.gains, spec.name) = gains.number(sp);
  }
  return s;
}

nlohmann::json to_json(const TrialSetup& s) {
  return {{"condition", to_json(s.condition)}, {"reflexes", to_json(s.gains)}};
}

}  // namespace walker
