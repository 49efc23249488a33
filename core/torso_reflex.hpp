#pragma once
// Torso (waist pitch, Dof::torso = body_joint_1) reflex for slopes (thesis 4.4, eq. 26):
// d(beta)/dt = B_torso dc/dt, c = "the value returned by the gyroscope".
//
// Signal (selectable):
//   tilt_pitch_rad (default): SensorFrame tilt_pitch_rad, torso pitch w.r.t. gravity, + = top leans
//     forward. The thesis's "gyroscope" measures the tilt of the body (2.5), and on a slope made by
//     tilting gravity the static lean is what changes; a rate carries no steady slope information.
//   gyro_pitch_rate_rad_s: gyro_rad_s[1], about the torso's +y (left) axis, + = pitching forward.
// Sign: beta = -k c. Uphill the robot leans back (c < 0) -> beta > 0 = torso bends forward over the
// legs (HOAP2_MODEL 3); bending forward raises the measured pitch, so it is negative feedback on the
// lean. (The waist cannot bend back past -1 deg: downhill corrections are clipped by the servo.)
// Integration as eq. 17: beta += -k (c - c_prev) from beta = 0 at c_prev = 0 (upright / at rest),
// so a slope present from t = 0 is compensated too. k in SI: kScaleTorsoTilt x B_torso (rad/rad)
// or kScaleTorsoRate x B_torso (rad per rad/s).
#include "core/derivative_reflex.hpp"
#include "core/reflex.hpp"
#include "core/sensor_frame.hpp"

namespace walker {

enum class TorsoSignal { tilt_pitch_rad, gyro_pitch_rate_rad_s };

double torso_signal(TorsoSignal signal, const SensorFrame& frame);

class TorsoReflex : public Reflex {
 public:
  TorsoReflex(TorsoSignal signal, double k_si) : signal_(signal), integrator_(-k_si) {}
  double step(const SensorFrame& frame);  // beta for Dof::torso, rad
  void step(const ReflexInput& in, ReflexOutput& out) override { out.beta_rad[index(Dof::torso)] += step(in.frame); }
  double beta_rad() const { return integrator_.beta_rad(); }
  void reset() { integrator_.reset(); }

 private:
  TorsoSignal signal_;
  DerivativeReflex integrator_;  // eq. 26, bending against the lean
};

// The declaration: switch "torso", torso_signal, gain B_torso (unit: the shared scale_gyro).
ReflexDecl torso_reflex_decl();

const char* to_string(TorsoSignal s);
// "tilt" | "rate"; throws std::invalid_argument otherwise.
TorsoSignal parse_torso_signal(const char* name);

}  // namespace walker
