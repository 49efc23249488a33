#pragma once
// Hip reflex of Righetti (thesis 3.5, eq. 22-24) with its ankle2 companion.
//
// eq. 22: G = B1 x alpha, alpha = lateral tilt of the torso w.r.t. gravity (SensorFrame
// tilt_roll_rad, + = top leans to the right, -y). G is the input added to the radius of the hip2
// limit cycle, eq. 23-24: x' = ((1 + G/rho) - rho^2) x - omega y, y' = ((1 + G/rho) - rho^2) y +
// omega x, whose radius settles near 1 + G/2 for small G. The CPG applies the one G to the hip2
// oscillator(s) of both legs (the legs' hip rolls move together in a lateral sway); this unit only
// computes G. Its sign is the sign of the roll: leaning right enlarges the hip2 cycle, leaning left
// shrinks it (the thesis gives nothing more).
//
// Ankle2 companion ("tilts the corresponding ankle2 joint in the opposite direction", gain B2):
// beta_ankle2 = -k_ankle x alpha on BOTH ankle2 joints. With the waist pitch-only, a foot's roll
// w.r.t. the ground is ~ torso roll + hip2 + ankle2 (all about +x), so -alpha counter-rotates the
// soles against the measured tilt: negative feedback on the sole-to-ground angle, stance and swing
// foot alike (the swing foot then lands flatter).
//
// Gains in SI: k_G = kScaleHipG x B1 (1/rad), k_ankle = kScaleHipAnkle x B2 (rad/rad).

namespace walker {

struct HipReflexOutput {
  double hip2_radius_input_G = 0.0;  // dimensionless, added to the hip2 limit-cycle radius
  double ankle2_beta_rad = 0.0;      // for l_ankle2 and r_ankle2 alike
};

HipReflexOutput hip_reflex(double k_G_per_rad, double k_ankle_rad_per_rad, double tilt_roll_rad);

}  // namespace walker
