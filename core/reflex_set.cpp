#include "core/reflex_set.hpp"

#include <stdexcept>

#include "core/hip_reflex.hpp"
#include "core/turning.hpp"

namespace walker {

double ankle_gain_si(const ReflexGains& g, const ReflexScales& s) {
  switch (g.ankle_variant) {
    case AnkleVariant::eq15_proportional: return s.ankle_eq15 * g.B;
    case AnkleVariant::eq16_stance_decay: return s.ankle_eq16 * g.B2_eq16;
    case AnkleVariant::eq17_derivative: return s.ankle_eq17 * g.B_ankle;
  }
  return 0.0;
}

KneeProfile knee_profile_si(const ReflexGains& g, const ReflexScales& s) {
  KneeProfile p;
  p.variant = g.knee_variant;
  p.rate_rad_s = s.knee_rate * g.B_knee_rate;
  p.delta_s = g.delta_knee_s;
  p.duration_s = kKneeDurationSecondsPerMs * g.B_knee;  // B_knee is in ms
  p.k_per_s = g.k_knee;
  return p;
}

double sagittal_gain_si(const ReflexGains& g, const ReflexScales& s) {
  const double scale =
      g.sagittal_signal == SagittalSignal::com_over_support_m ? s.sagittal_com : s.sagittal_cop;
  return scale * g.B_ankle_bis;
}

double torso_gain_si(const ReflexGains& g, const ReflexScales& s) {
  const double scale = g.torso_signal == TorsoSignal::tilt_pitch_rad ? s.torso_tilt : s.torso_rate;
  return scale * g.B_torso;
}

ReflexSet::ReflexSet(const ReflexGains& gains, const ReflexScales& scales)
    : gains_(gains),
      scales_(scales),
      ankle_(gains.ankle_variant, ankle_gain_si(gains, scales)),
      knee_(knee_profile_si(gains, scales)),
      sagittal_(gains.sagittal_signal, sagittal_gain_si(gains, scales)),
      torso_(gains.torso_signal, torso_gain_si(gains, scales)) {}

void ReflexSet::reset() {
  ankle_.reset();
  knee_.reset();
  sagittal_.reset();
  torso_.reset();
}

ReflexOutput ReflexSet::step(const SensorFrame& frame, const SupportState& support,
                             double left_hip1_phase_rad, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("ReflexSet::step: dt_s must be > 0");
  ReflexOutput out;  // all +0.0; contributions are added so that gain 0 == off, bit for bit
  DofArray& b = out.beta_rad;

  if (gains_.ankle_on) {
    const auto beta = ankle_.step(frame, support, dt_s);
    b[index(Dof::l_ankle2)] += beta[foot_index(Side::left)];
    b[index(Dof::r_ankle2)] += beta[foot_index(Side::right)];
  }
  if (gains_.hip_on) {
    const HipReflexOutput hip =
        hip_reflex(scales_.hip_G * gains_.B1, scales_.hip_ankle * gains_.B2, frame.tilt_roll_rad);
    out.hip2_radius_input_G += hip.hip2_radius_input_G;
    b[index(Dof::l_ankle2)] += hip.ankle2_beta_rad;
    b[index(Dof::r_ankle2)] += hip.ankle2_beta_rad;
  }
  if (gains_.knee_on) {
    const auto beta = knee_.step(support);
    b[index(Dof::l_knee)] += beta[foot_index(Side::left)];
    b[index(Dof::r_knee)] += beta[foot_index(Side::right)];
  }
  if (gains_.sagittal_on) {
    const double beta = sagittal_.step(frame);
    b[index(Dof::l_ankle1)] += beta;
    b[index(Dof::r_ankle1)] += beta;
  }
  if (gains_.torso_on) b[index(Dof::torso)] += torso_.step(frame);
  if (gains_.turning_on) {
    const double u = turning_u_from_left_hip1_phase(left_hip1_phase_rad);
    b[index(Dof::r_hip3)] += turning_hip3_right_rad(scales_.turning * gains_.turn_alpha_rad,
                                                    scales_.turning * gains_.turn_beta_rad, u);
  }
  return out;
}

}  // namespace walker
