#pragma once
// Ankle roll (ankle2) reflex from the lateral centre of pressure (thesis 3.3, eq. 15-17).
//
// Each foot f has its own c_f = lateral_cop_N(frame, f) (right-side minus left-side sensors, N)
// and drives its own ankle2. A foot in the air reads 0 N on all corners, so c_f = 0 and the swing
// ankle gets no correction from eq. 15-17 (eq. 17: its integral returns to 0 with c_f); in double
// support each loaded foot corrects itself from its own c_f.
//
// Sign (joint coordinates, both ankle2 axes are +x): beta = -k * c. c > 0 means the ground pushes
// the right (-y) edge of the sole harder, i.e. a ground torque of negative sense about x on the
// foot; the ankle yields to it (foot rolls negative: left edge down, right edge up), so the sole
// conforms to the ground and the CoP moves back towards the middle: negative feedback on c
// ("maximise the contact area", Vukobratovic; the jiggings the thesis sees are that loop).
// The thesis writes beta = +B c in its own, unstated, joint convention; a positive thesis gain
// here always means this negative feedback.
//
// The gain k passed in is already in SI: k = scale x thesis gain (core/reflex_scales.hpp),
// rad/N for eq. 15 and 17, rad*s/N for eq. 16. beta is not clamped here; the servo clips
// alpha + beta to the joint range.
#include <array>

#include "core/derivative_reflex.hpp"
#include "core/sensor_frame.hpp"
#include "core/support_phase.hpp"

namespace walker {

enum class AnkleVariant {
  eq15_proportional,  // beta = -k c                         (thesis B)
  eq16_stance_decay,  // beta = -k c / (t - t0), t0 = landing (thesis B_2 of eq. 16)
  eq17_derivative,    // d(beta)/dt = -k dc/dt                (thesis B_3 = B_ankle)
};

// eq. 15.
double ankle_eq15_beta_rad(double k_rad_per_N, double c_N);

// eq. 16. t0_s = this foot's last landing (kNever_s before the first: beta = 0). The singularity at
// t = t0 is guarded by using max(t - t0, min_elapsed_s); ReflexSet passes one control step, so at
// the landing frame itself beta = -k c / dt (large, clipped by the servo) and then decays as
// 1/(t - t0) through the stance, as the thesis intends.
double ankle_eq16_beta_rad(double k_rad_s_per_N, double c_N, double t_s, double t0_s,
                           double min_elapsed_s);

// eq. 17, one foot: beta += -k (c - c_prev) each control step. Starts from beta = 0 at c_prev = 0
// (the centred CoP, the same reference as eq. 15), so without clamping beta = -k c exactly up to
// rounding. No reset and no decay at landing: at touchdown c_prev is the swing foot's 0, so beta
// starts at 0 and follows the CoP change smoothly from there; at lift-off it returns to 0 with c.
// eq. 17 on one foot: d(beta) = -k dc (the sign: see above).
class AnkleEq17Integrator : public DerivativeReflex {
 public:
  explicit AnkleEq17Integrator(double k_rad_per_N) : DerivativeReflex(-k_rad_per_N) {}
};

// Both feet, one variant.
class AnkleReflex {
 public:
  AnkleReflex(AnkleVariant variant, double k_si);
  // beta for [left ankle2, right ankle2], rad. dt_s = control step (eq. 16 guard).
  std::array<double, 2> step(const SensorFrame& frame, const SupportState& support, double dt_s);
  void reset();
  AnkleVariant variant() const { return variant_; }

 private:
  AnkleVariant variant_;
  double k_;
  std::array<AnkleEq17Integrator, 2> eq17_;
};

const char* to_string(AnkleVariant v);
// "eq15" | "eq16" | "eq17"; throws std::invalid_argument otherwise.
AnkleVariant parse_ankle_variant(const char* name);

}  // namespace walker
