#pragma once
// Turning (thesis 4.2): the right hip yaw (Dof::r_hip3) follows the left leg's hip1 rhythm.
//   hip3_R = ((alpha + beta)/2) u + (alpha - beta)/2,   u in [-1, 1]
// u = +1 when the left leg is fully forward (end of the right stance), u = -1 when it is fully back
// (end of the left stance), so hip3_R = +alpha and -beta at those instants and sweeps smoothly in
// between. Input: the left hip1 CPG phase phi in [0, 2 pi) with phi = 0 at the left leg's most
// forward point (left hip1 at its most flexed, i.e. its minimum: - = flexion), u = cos(phi); or
// the left hip1 CPG value normalised to [-1, 1] (-1 = most flexed), u = -value.
//
// Sign (HOAP2_MODEL 3, right hip yaw axis +z): + = right toe turns left (+y). Over the right
// stance hip3_R sweeps from -beta to +alpha with the foot planted, which yaws the pelvis clockwise
// (seen from above) by alpha + beta per stride; the swinging right leg then swings back to -beta.
// So alpha, beta > 0 turn the robot RIGHT (the thesis says both "turn right" and "turns left");
// negate both for a left turn. The turn per stride goes with alpha + beta, the table's parameter.
#include "core/dof.hpp"
#include "core/reflex.hpp"

namespace walker {

// alpha / beta of the thesis runs (0.13 / 0.11), kept fixed while alpha + beta is varied.
inline constexpr double kTurnAlphaOverBeta = 0.13 / 0.11;

struct TurnAngles {
  double turn_alpha_rad = 0.0;
  double turn_beta_rad = 0.0;
};

// Split alpha + beta in the thesis's ratio 0.13 : 0.11.
TurnAngles turn_angles_from_sum(double alpha_plus_beta_rad);

double turning_u_from_left_hip1_phase(double left_hip1_phase_rad);     // cos(phi)

// Phase phi of this file (0 = left leg fully forward) from a CPG fundamental theta of the left
// hip1, whose output is ~ offset + amplitude cos(theta) (core/cpg_network.hpp, gait_file.hpp):
// hip1 is smallest (most flexed, leg forward) at theta = pi if amplitude > 0, at theta = 0 if
// amplitude < 0. Returns theta + pi or theta, wrapped into [0, 2 pi). Harmonics shift the true
// extreme slightly; the fundamental sets the rhythm.
double turning_phase_from_cpg(double left_hip1_theta_rad, double left_hip1_amplitude_rad);
double turning_u_from_left_hip1_normalized(double left_hip1_normalized);  // -value, clamped to [-1, 1]

// hip3_R in rad (added to the flat hip3 trajectory).
double turning_hip3_right_rad(double turn_alpha_rad, double turn_beta_rad, double u);

class TurningReflex : public Reflex {
 public:
  explicit TurningReflex(const TurnAngles& angles) : angles_(angles) {}
  void step(const ReflexInput& in, ReflexOutput& out) override;

 private:
  TurnAngles angles_;
};

// The declaration: switch "turning", gains alpha_plus_beta_rad and turn_alpha_share.
ReflexDecl turning_decl();

}  // namespace walker
