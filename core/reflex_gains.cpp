#include "core/reflex_gains.hpp"

#include <cstdio>
#include <string>

#include "core/reflex_scales.hpp"

namespace walker {

namespace {

// "thesis (x 4.5e-04 -> rad/N)"
std::string thesis_unit(double scale, const char* si_unit) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "thesis (x %.3g -> %s)", scale, si_unit);
  return buf;
}

struct GainField {
  const char* name;
  double ReflexGains::*member;
};

// One table for name <-> member; reflex_param_specs lists the same names in the same order.
constexpr GainField kGainFields[] = {
    {"B", &ReflexGains::B},
    {"B2_eq16", &ReflexGains::B2_eq16},
    {"B_ankle", &ReflexGains::B_ankle},
    {"B_knee_rate", &ReflexGains::B_knee_rate},
    {"delta_knee_s", &ReflexGains::delta_knee_s},
    {"B_knee", &ReflexGains::B_knee},
    {"k_knee", &ReflexGains::k_knee},
    {"B1", &ReflexGains::B1},
    {"B2", &ReflexGains::B2},
    {"B_ankle_bis", &ReflexGains::B_ankle_bis},
    {"B_torso", &ReflexGains::B_torso},
    {"turn_alpha_rad", &ReflexGains::turn_alpha_rad},
    {"turn_beta_rad", &ReflexGains::turn_beta_rad},
};

}  // namespace

const ParamSpecList& reflex_param_specs() {
  static const ParamSpecList specs = [] {
    const ReflexGains d;
    return ParamSpecList{
        {"B", thesis_unit(kScaleAnkleEq15, "rad/N"), d.B, 0.0, 0.01,
         "eq. 15 ankle2 gain, beta = -B c (c = lateral CoP, N); thesis best 1/15000..1/6000"},
        {"B2_eq16", thesis_unit(kScaleAnkleEq16, "rad*s/N"), d.B2_eq16, 0.0, 1e-3,
         "eq. 16 ankle2 gain, beta = -B2 c/(t - t0), t0 = landing; no thesis value"},
        {"B_ankle", thesis_unit(kScaleAnkleEq17, "rad/N"), d.B_ankle, 0.0, 10.0,
         "eq. 17 ankle2 gain (= B3 of thesis 3.3), d(beta) = -B_ankle dc; walks for 1/1000..2"},
        {"B_knee_rate", thesis_unit(kScaleKneeRate, "rad/s"), d.B_knee_rate, 0.0, 50.0,
         "eq. 20 knee flexion rate B (thesis 10); plateau = rate x delta"},
        {"delta_knee_s", "s", d.delta_knee_s, 0.001, 1.0,
         "eq. 20/21 ramp time delta (thesis 0.1 s)"},
        {"B_knee", thesis_unit(kKneeDurationSecondsPerMs, "s") + " [ms]", d.B_knee, 0.0, 2000.0,
         "knee reflex duration eps in ms (= duration_ms of thesis 3.4)"},
        {"k_knee", "1/s", d.k_knee, 1.0, 1000.0,
         "eq. 21 sigmoid steepness k; need k x delta >> 1 for beta(t0) ~ 0"},
        {"B1", thesis_unit(kScaleHipG, "1/rad"), d.B1, 0.0, 5000.0,
         "eq. 22 hip2 radius input G = B1 x lateral tilt; thesis useful 1500..2700"},
        {"B2", thesis_unit(kScaleHipAnkle, "rad/rad"), d.B2, 0.0, 1000.0,
         "hip reflex ankle2 counter-tilt, beta = -B2 x lateral tilt (thesis 100)"},
        {"B_ankle_bis", thesis_unit(kScaleSagittalCom, "rad/m") + " or " +
                            thesis_unit(kScaleSagittalCop, "rad/N"),
         d.B_ankle_bis, 0.0, 5.0,
         "eq. 25 ankle1 gain (B4): CoM over support (m, default) or sagittal CoP (N)"},
        {"B_torso", thesis_unit(kScaleTorsoTilt, "rad/rad") + " or " +
                        thesis_unit(kScaleTorsoRate, "rad/(rad/s)"),
         d.B_torso, 0.0, 2000.0,
         "eq. 26 waist gain on torso pitch tilt (default) or pitch rate; thesis 800..960"},
        {"turn_alpha_rad", "rad", d.turn_alpha_rad, -0.5, 0.5,
         "right hip3 yaw while on the right foot (thesis 0.13); alpha, beta > 0 turn right"},
        {"turn_beta_rad", "rad", d.turn_beta_rad, -0.5, 0.5,
         "right hip3 yaw (negative sense) while on the left foot (thesis 0.11)"},
    };
  }();
  return specs;
}

double* reflex_gain_by_name(ReflexGains& gains, std::string_view name) {
  for (const GainField& f : kGainFields)
    if (name == f.name) return &(gains.*(f.member));
  return nullptr;
}

const double* reflex_gain_by_name(const ReflexGains& gains, std::string_view name) {
  for (const GainField& f : kGainFields)
    if (name == f.name) return &(gains.*(f.member));
  return nullptr;
}

nlohmann::json to_json(const ReflexGains& g) {
  nlohmann::json j;
  j["ankle_on"] = g.ankle_on;
  j["ankle_variant"] = to_string(g.ankle_variant);
  j["knee_on"] = g.knee_on;
  j["knee_variant"] = to_string(g.knee_variant);
  j["hip_on"] = g.hip_on;
  j["sagittal_on"] = g.sagittal_on;
  j["sagittal_signal"] = to_string(g.sagittal_signal);
  j["torso_on"] = g.torso_on;
  j["torso_signal"] = to_string(g.torso_signal);
  j["turning_on"] = g.turning_on;
  for (const GainField& f : kGainFields) j[f.name] = g.*(f.member);
  return j;
}

}  // namespace walker
