#include "core/turning.hpp"

#include <algorithm>
#include <cmath>

#include "core/reflex_scales.hpp"

namespace walker {

TurnAngles turn_angles_from_sum(double alpha_plus_beta_rad) {
  TurnAngles a;
  a.turn_alpha_rad = alpha_plus_beta_rad * 0.13 / 0.24;
  a.turn_beta_rad = alpha_plus_beta_rad * 0.11 / 0.24;
  return a;
}

double turning_u_from_left_hip1_phase(double left_hip1_phase_rad) {
  return std::cos(left_hip1_phase_rad);
}

double turning_phase_from_cpg(double left_hip1_theta_rad, double left_hip1_amplitude_rad) {
  constexpr double kPi = 3.14159265358979323846, kTwoPi = 2.0 * kPi;
  double phi = left_hip1_theta_rad + (left_hip1_amplitude_rad > 0.0 ? kPi : 0.0);
  phi = std::fmod(phi, kTwoPi);
  if (phi < 0.0) phi += kTwoPi;
  return phi;
}

double turning_u_from_left_hip1_normalized(double left_hip1_normalized) {
  return std::clamp(-left_hip1_normalized, -1.0, 1.0);
}

double turning_hip3_right_rad(double turn_alpha_rad, double turn_beta_rad, double u) {
  return 0.5 * (turn_alpha_rad + turn_beta_rad) * u + 0.5 * (turn_alpha_rad - turn_beta_rad);
}

void TurningReflex::step(const ReflexInput& in, ReflexOutput& out) {
  const double u = turning_u_from_left_hip1_phase(in.left_hip1_phase_rad);
  out.beta_rad[index(Dof::r_hip3)] += turning_hip3_right_rad(angles_.turn_alpha_rad, angles_.turn_beta_rad, u);
}

ReflexDecl turning_decl() {
  ReflexDecl d;
  d.name = "turning";
  d.summary = "turning: the right hip yaw follows the left hip1 rhythm (4.2)";
  d.settings = {
      Setting::number("alpha_plus_beta_rad", "rad", 0.24, 0.0, 1.0,
                      "alpha + beta (the table's parameter; thesis runs 0.02..0.17, then 0.13 + 0.11)")
          .in("gains"),
      Setting::number("turn_alpha_share", "1", 0.13 / 0.24, 0.0, 1.0,
                      "alpha / (alpha + beta), kept constant as the thesis does (0.13 / 0.24)")
          .in("gains"),
  };
  for (Setting& s : d.settings) s.of("turning");
  d.make = [](const SettingValues& v) {
    const double sum = kScaleTurning * v.number("alpha_plus_beta_rad"), share = v.number("turn_alpha_share");
    return std::make_unique<TurningReflex>(TurnAngles{sum * share, sum * (1.0 - share)});
  };
  return d;
}

}  // namespace walker
