#include "core/knee_reflex.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/reflex_scales.hpp"

namespace walker {

namespace {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

double knee_profile_end_s(const KneeProfile& p) {
  switch (p.variant) {
    case KneeVariant::eq18_step: return p.duration_s;
    case KneeVariant::eq20_ramp: return 2.0 * p.delta_s + p.duration_s;
    case KneeVariant::eq21_sigmoid: return p.delta_s + p.duration_s + 40.0 / p.k_per_s;
  }
  return 0.0;
}

double knee_profile_rad(const KneeProfile& p, double tau_s) {
  if (tau_s < 0.0 || tau_s >= knee_profile_end_s(p)) return 0.0;
  const double amplitude_rad = p.rate_rad_s * p.delta_s;
  switch (p.variant) {
    case KneeVariant::eq18_step: return amplitude_rad;  // eq. 18, 0 <= tau < eps
    case KneeVariant::eq20_ramp: {
      // eq. 20 integrated: rate x (time spent in the rising window - time spent in the falling one).
      const double up_s = std::clamp(tau_s, 0.0, p.delta_s);
      const double down_s = std::clamp(tau_s - p.delta_s - p.duration_s, 0.0, p.delta_s);
      return p.rate_rad_s * up_s - p.rate_rad_s * down_s;
    }
    case KneeVariant::eq21_sigmoid:  // eq. 21
      return amplitude_rad * (sigmoid(2.0 * p.k_per_s * (tau_s - p.delta_s)) -
                              sigmoid(2.0 * p.k_per_s * (tau_s - p.delta_s - p.duration_s)));
  }
  return 0.0;
}

void KneeReflex::reset() {
  active_ = {};
  t0_s_ = {kNever_s, kNever_s};
}

std::array<double, 2> KneeReflex::step(const SupportState& support) {
  std::array<double, 2> beta{};
  for (int k = 0; k < 2; ++k) {
    // Profile over: exactly 0 from here, and free to fire again in this very step.
    if (active_[k] && support.t_s - t0_s_[k] >= knee_profile_end_s(profile_)) active_[k] = false;
  }
  for (Side side : {Side::left, Side::right}) {
    const int f = foot_index(side);
    if (!(support.events.single_support_start[f] && support.landed_last(side))) continue;
    const int knee = leg_ == KneeLeg::stance ? f : 1 - f;
    if (active_[knee]) continue;
    active_[knee] = true;
    t0_s_[knee] = support.single_support_start_t_s[f];
  }
  for (int k = 0; k < 2; ++k)
    if (active_[k]) beta[k] = knee_profile_rad(profile_, support.t_s - t0_s_[k]);
  return beta;
}

void KneeReflex::step(const ReflexInput& in, ReflexOutput& out) {
  const auto beta = step(in.support);
  out.beta_rad[index(Dof::l_knee)] += beta[foot_index(Side::left)];
  out.beta_rad[index(Dof::r_knee)] += beta[foot_index(Side::right)];
}

ReflexDecl knee_reflex_decl() {
  ReflexDecl d;
  d.name = "knee";
  d.summary = "knee flexion reflex of the landing leg at the start of single support (3.4, eq. 18/20/21)";
  d.settings = {
      Setting::choice("knee_variant", {"eq18", "eq20", "eq21"}, 1,
                      "eq. 18 step, eq. 20 ramp (the thesis's choice), eq. 21 sigmoid")
          .in("variants"),
      Setting::choice("knee_leg", {"stance", "swing"}, 0, "which knee bends when single support begins")
          .in("readings")
          .rests_on("as soon as a single support phase begins, the robot bends its landing knee to soften the landing; "
                    "due to this knee flexion, the robot foot impacts the ground with a greater contact area (3.4)")
          .explain({"the knee of the leg that has just landed and carries the robot",
                    "the knee of the leg that has just lifted and will land next"}),
      Setting::number("B_knee_rate", "thesis", 10.0, 0.0, 50.0,
                      "eq. 20 flexion rate B (thesis 10), x scale_knee_rate -> rad/s; plateau = rate x delta")
          .in("gains"),
      Setting::number("delta_knee_s", "s", 0.1, 0.001, 1.0, "eq. 20/21 ramp time delta (thesis 0.1 s)").in("gains"),
      Setting::number("B_knee", "ms", 300.0, 0.0, 2000.0, "reflex duration eps (duration_ms of 3.4, B_Knee of 4.1)")
          .in("gains"),
      Setting::number("k_knee", "1/s", 50.0, 1.0, 1000.0, "eq. 21 steepness k; k x delta >> 1 so beta(t0) ~ 0")
          .in("gains")
          .when("knee_variant", {"eq21"}),
      Setting::number("scale_knee_rate", "rad/s per unit", kScaleKneeRate, kScaleKneeRateMin, kScaleKneeRateMax,
                      "knee rate B -> rad/s (a calibration, core/reflex_scales.hpp)")
          .in("scales")
          .rests_on("we have found a solution that seemed to provide good results: bending the knees while landing "
                    "(3.4), with B = 10 and delta = 0.1"),
  };
  for (Setting& s : d.settings) s.of("knee");
  d.make = [](const SettingValues& v) {
    KneeProfile p;
    p.variant = static_cast<KneeVariant>(static_cast<int>(v.value("knee_variant")));
    p.rate_rad_s = v.number("scale_knee_rate") * v.number("B_knee_rate");
    p.delta_s = v.number("delta_knee_s");
    p.duration_s = kKneeDurationSecondsPerMs * v.number("B_knee");
    p.k_per_s = v.number("k_knee");
    return std::make_unique<KneeReflex>(p, static_cast<KneeLeg>(static_cast<int>(v.value("knee_leg"))));
  };
  return d;
}

const char* to_string(KneeVariant v) {
  switch (v) {
    case KneeVariant::eq18_step: return "eq18";
    case KneeVariant::eq20_ramp: return "eq20";
    case KneeVariant::eq21_sigmoid: return "eq21";
  }
  return "?";
}

KneeVariant parse_knee_variant(const char* name) {
  const std::string s(name);
  if (s == "eq18") return KneeVariant::eq18_step;
  if (s == "eq20") return KneeVariant::eq20_ramp;
  if (s == "eq21") return KneeVariant::eq21_sigmoid;
  throw std::invalid_argument("unknown knee variant '" + s + "' (eq18|eq20|eq21)");
}

}  // namespace walker
