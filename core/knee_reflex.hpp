#pragma once
// Knee flexion reflex (thesis 3.4): as soon as single support begins on a foot, that (landing)
// leg's knee bends for a while to soften the landing. Sign: + knee angle = flexion, both knees
// (HOAP2_MODEL 3), so beta_knee >= 0.
//
// Profiles, as functions of tau = t - t0 (t0 = start of single support), all with the plateau
// height A = rate x delta so that the three variants share one parameter set:
//   eq. 18 step:    beta = A (H(tau) - H(tau - eps))
//   eq. 20 ramp:    d(beta)/dt = +rate on (0, delta), -rate on (delta + eps, 2 delta + eps), else 0;
//                   integrated exactly: up for delta, hold eps, down for delta, then exactly 0.
//                   (The thesis's choice.)
//   eq. 21 sigmoid: beta = A (s(2k(tau - delta)) - s(2k(tau - delta - eps))), s(x) = 1/(1 + e^-x);
//                   a smooth eq. 18 delayed by delta; beta(t0)/A ~ e^(-2 k delta), so k delta >> 1
//                   (default k = 50 /s with delta = 0.1 s: 4.5e-5).
// Parameters in SI here: rate_rad_s = kScaleKneeRate x thesis B (thesis B = 10), delta_s (thesis
// 0.1 s), duration_s = eps = B_knee [ms] x 1e-3.
#include <array>

#include "core/reflex.hpp"
#include "core/support_phase.hpp"

namespace walker {

enum class KneeVariant { eq18_step, eq20_ramp, eq21_sigmoid };

// Which knee bends when single support begins on foot f (setting knee_leg): the thesis's "the
// robot bends its landing knee to soften the landing" and "due to this knee flexion, the robot
// foot impacts the ground with a greater contact area" fit either
//   stance: f's own knee, the leg that has just landed and now carries the robot, or
//   swing:  the other knee, of the leg that has just lifted and will land next.
enum class KneeLeg { stance, swing };

struct KneeProfile {
  KneeVariant variant = KneeVariant::eq20_ramp;
  double rate_rad_s = 1.0;
  double delta_s = 0.1;
  double duration_s = 0.3;
  double k_per_s = 50.0;  // eq. 21 only
};

// beta(t0 + tau), rad; 0 for tau < 0 and for tau >= knee_profile_end_s.
double knee_profile_rad(const KneeProfile& p, double tau_s);

// tau after which the profile is exactly 0: eps (eq. 18), 2 delta + eps (eq. 20),
// delta + eps + 40/k (eq. 21: both sigmoids have rounded to 1.0 there, so nothing is cut).
double knee_profile_end_s(const KneeProfile& p);

// Both knees. Trigger on foot f: events.single_support_start[f] and f is the landing leg
// (support.landed_last(f)), so a brushing touch of the swing foot that ends in single support on
// the old stance foot does not fire. The trigger bends f's knee (stance) or the other (swing).
// A trigger while that knee's profile is still running is ignored (a restart would jump beta);
// the profile runs to its end, then the knee can fire again.
class KneeReflex : public Reflex {
 public:
  explicit KneeReflex(const KneeProfile& profile, KneeLeg leg = KneeLeg::stance) : profile_(profile), leg_(leg) {}
  // beta for [left knee, right knee], rad.
  std::array<double, 2> step(const SupportState& support);
  void step(const ReflexInput& in, ReflexOutput& out) override;
  bool active(Side s) const { return active_[foot_index(s)]; }
  double t0_s(Side s) const { return t0_s_[foot_index(s)]; }
  void reset();

 private:
  KneeProfile profile_;
  KneeLeg leg_;
  std::array<bool, 2> active_{};
  std::array<double, 2> t0_s_{kNever_s, kNever_s};
};

// The declaration: switch "knee", knee_variant, gains B_knee_rate, delta_knee_s, B_knee, k_knee,
// scale scale_knee_rate.
ReflexDecl knee_reflex_decl();

const char* to_string(KneeVariant v);
// "eq18" | "eq20" | "eq21"; throws std::invalid_argument otherwise.
KneeVariant parse_knee_variant(const char* name);

}  // namespace walker
