#pragma once
// Ankle roll (ankle2) reflex from the lateral centre of pressure (thesis 3.3, eq. 15-17).
//
// What c is, the thesis leaves open ("the foot's center of pressure (the sum of the sensor
// values on the right of the sole, minus the sum of the sensor values on the left)", and "every
// time the robot's feet impact the ground, the physics library sends the measured values to the
// controller"). Four readings, setting ankle_c:
//   foot          each foot's own c_f = right-side minus left-side corners of that sole (N),
//                 driving its own ankle2; a foot in the air reads 0.
//   stance        c of the support: right-side minus left-side corners of both soles (in single
//                 support the stance foot's c_f), one beta for both ankle2 joints.
//   body          c = F_right - F_left, the right sole's total minus the left sole's (the
//                 "right" and "left" of the whole sole), one beta for both ankle2 joints.
//   landing_hold  each foot's c_f sampled at its landing and held through its stance (0 in the
//                 air), driving its own ankle2.
// And its sign, setting ankle_sign: the thesis writes beta = +B c in its controller's joint
// sense, which is either
//   fujitsu  the Fujitsu walk file's sense, whose ankle-roll pulse is -209 on both legs
//            (HOAP2_MODEL 10): beta = -B c in model joint coordinates. For a foot's own c the
//            ankle yields to the pressed edge and the sole conforms ("maximise the contact
//            area"); for the body's c it leans the body further over the loaded foot.
//   webots   the model's joint sense (both ankle2 axes +x): beta = +B c. For a foot's own c the
//            ankle presses the loaded edge harder; for the body's c it rolls the body back
//            towards the midline, away from the loaded foot.
//
// The gain k passed in is already in SI: k = scale x thesis gain (core/reflex_scales.hpp),
// rad/N for eq. 15 and 17, rad*s/N for eq. 16. beta is not clamped; the servo clips alpha + beta.
#include <array>

#include "core/derivative_reflex.hpp"
#include "core/reflex.hpp"
#include "core/sensor_frame.hpp"
#include "core/support_phase.hpp"

namespace walker {

enum class AnkleVariant {
  eq15_proportional,  // beta = s k c                          (thesis B)
  eq16_stance_decay,  // beta = s k c / (t - t0), t0 = landing  (thesis B_2 of eq. 16)
  eq17_derivative,    // d(beta)/dt = s k dc/dt                (thesis B_3 = B_ankle)
};
enum class AnkleSignal { foot, stance, body, landing_hold };
enum class AnkleSign { fujitsu, webots };

// -1 (fujitsu) or +1 (webots): beta = sign x k x c in model joint coordinates.
constexpr double ankle_sign_factor(AnkleSign s) { return s == AnkleSign::webots ? 1.0 : -1.0; }

// eq. 15 with the fujitsu sign (beta = -k c); the webots sign is -ankle_eq15_beta_rad.
double ankle_eq15_beta_rad(double k_rad_per_N, double c_N);

// eq. 16 with the fujitsu sign. t0_s = the last landing (kNever_s before the first: beta = 0).
// The singularity at t = t0 is guarded by max(t - t0, min_elapsed_s); the reflex passes one
// control step, so at the landing frame beta = -k c / dt (large, clipped by the servo) and then
// decays as 1/(t - t0) through the stance, as the thesis intends.
double ankle_eq16_beta_rad(double k_rad_s_per_N, double c_N, double t_s, double t0_s,
                           double min_elapsed_s);

// eq. 17 on one ankle, fujitsu sign: beta += -k (c - c_prev), from beta = 0 at c_prev = 0 (the
// centred CoP, eq. 15's reference), so without clamping beta = -k c up to rounding.
class AnkleEq17Integrator : public DerivativeReflex {
 public:
  explicit AnkleEq17Integrator(double k_rad_per_N) : DerivativeReflex(-k_rad_per_N) {}
};

// The c each ankle sees under a reading, [left ankle2, right ankle2], N. Keeps the held values of
// landing_hold; the other readings are pure functions of the frame.
class AnkleSignalReader {
 public:
  explicit AnkleSignalReader(AnkleSignal signal) : signal_(signal) {}
  std::array<double, 2> read(const SensorFrame& frame, const SupportState& support);
  // Readings that give both ankles one c (stance, body).
  bool shared() const { return signal_ == AnkleSignal::stance || signal_ == AnkleSignal::body; }
  void reset() { held_N_ = {}; }

 private:
  AnkleSignal signal_;
  std::array<double, 2> held_N_{};
};

struct AnkleConfig {
  AnkleVariant variant = AnkleVariant::eq17_derivative;
  AnkleSignal signal = AnkleSignal::foot;
  AnkleSign sign = AnkleSign::fujitsu;
  double k_si = 0.0;  // rad/N (eq. 15, 17) or rad*s/N (eq. 16)
};

class AnkleReflex : public Reflex {
 public:
  explicit AnkleReflex(const AnkleConfig& config);
  // beta for [left ankle2, right ankle2], rad. dt_s = control step (eq. 16 guard).
  std::array<double, 2> step(const SensorFrame& frame, const SupportState& support, double dt_s);
  void step(const ReflexInput& in, ReflexOutput& out) override;
  void reset();
  const AnkleConfig& config() const { return config_; }

 private:
  AnkleConfig config_;
  AnkleSignalReader reader_;
  std::array<DerivativeReflex, 2> eq17_;
};

// The declaration: switch "ankle", variants ankle_variant, ankle_c, ankle_sign, gains B,
// B2_eq16, B_ankle, scales scale_ankle_eq15/16/17.
ReflexDecl ankle_reflex_decl();

const char* to_string(AnkleVariant v);
// "eq15" | "eq16" | "eq17"; throws std::invalid_argument otherwise.
AnkleVariant parse_ankle_variant(const char* name);

}  // namespace walker
