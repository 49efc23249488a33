#pragma once
// All reflexes of one trial together: theta = alpha + beta (eq. 14); this computes beta per DOF
// and the hip2 radius input G for the CPG. Gains come in thesis units and are mapped to SI here
// and only here, k = scale x gain (core/reflex_scales.hpp).
//
// A reflex switched off contributes exactly +0.0; a reflex switched on with gain 0 gives the
// bit-identical output (every contribution is added onto a +0.0 array, and 0 x finite is +-0.0,
// which adds to +0.0), given finite sensor values.
//
// Where each reflex writes (contributions on the same DOF add):
//   ankle (eq. 15/16/17)  -> l_ankle2, r_ankle2 (each foot its own CoP)
//   hip (eq. 22-24)       -> hip2_radius_input_G, and l_ankle2, r_ankle2 (counter-tilt)
//   knee (eq. 18/20/21)   -> l_knee / r_knee of the leg that starts single support after landing
//   sagittal (eq. 25)     -> l_ankle1, r_ankle1
//   torso (eq. 26)        -> torso
//   turning (4.2)         -> r_hip3
#include "core/ankle_reflex.hpp"
#include "core/dof.hpp"
#include "core/knee_reflex.hpp"
#include "core/reflex_gains.hpp"
#include "core/reflex_scales.hpp"
#include "core/sagittal_reflex.hpp"
#include "core/sensor_frame.hpp"
#include "core/support_phase.hpp"
#include "core/torso_reflex.hpp"

namespace walker {

struct ReflexOutput {
  DofArray beta_rad{};               // added to the CPG trajectories alpha (eq. 14)
  double hip2_radius_input_G = 0.0;  // eq. 22, for the hip2 limit cycle (eq. 23-24)
};

class ReflexSet {
 public:
  explicit ReflexSet(const ReflexGains& gains, const ReflexScales& scales = ReflexScales{});

  // One control step. support = SupportPhase::update(frame) of this same frame.
  // left_hip1_phase_rad: left hip1 phase in [0, 2 pi), 0 = left leg fully forward (turning
  // only; from CpgNetwork use turning_phase_from_cpg(left_hip1_phase_rad(), amplitude), see
  // core/turning.hpp). dt_s > 0: the control step (eq. 16 guard); throws
  // std::invalid_argument otherwise.
  ReflexOutput step(const SensorFrame& frame, const SupportState& support,
                    double left_hip1_phase_rad, double dt_s);

  void reset();  // back to the start-of-trial state

  const ReflexGains& gains() const { return gains_; }
  const ReflexScales& scales() const { return scales_; }

 private:
  ReflexGains gains_;
  ReflexScales scales_;
  AnkleReflex ankle_;
  KneeReflex knee_;
  SagittalReflex sagittal_;
  TorsoReflex torso_;
};

// SI gains and profile a ReflexSet builds from thesis gains (exposed for tests and logs).
double ankle_gain_si(const ReflexGains& g, const ReflexScales& s);
KneeProfile knee_profile_si(const ReflexGains& g, const ReflexScales& s);
double sagittal_gain_si(const ReflexGains& g, const ReflexScales& s);
double torso_gain_si(const ReflexGains& g, const ReflexScales& s);

}  // namespace walker
