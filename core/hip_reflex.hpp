#pragma once
// Hip reflex of Righetti (thesis 3.5, eq. 22-24) with its ankle2 companion.
//
// eq. 22: G = B1 x alpha, alpha = lateral tilt of the torso w.r.t. gravity (SensorFrame
// tilt_roll_rad, + = top leans to the right, -y). G is the input added to the radius of the hip2
// limit cycle, eq. 23-24: x' = ((1 + G/rho) - rho^2) x - omega y, y' = ((1 + G/rho) - rho^2) y +
// omega x, whose radius settles near 1 + G/2 for small G. The CPG applies the one G to the hip2
// oscillator(s) of both legs; this unit only computes G.
//
// Ankle2 companion ("tilts the corresponding ankle2 joint in the opposite direction", gain B2),
// on BOTH ankle2 joints.
//
// Signs. The thesis fixes only that the two act in opposite senses. We take the sense in which
// the ankle correction restores the torso: beta_ankle2 = +k_ankle x alpha (leaning right, the sole
// normal of the planted foot is turned to +y, which through the ground pushes the body back to
// the left; HOAP2_MODEL.md §3: ankle roll + = sole normal to +y), and so G = -k_G x alpha
// (leaning right shrinks the hip2 cycle). During development, a scan at speed 1.1 with the
// reversed ankle sense made every fall come sooner (2.3-3.4 s against 4.8 s without the reflex),
// while the sense above walked the whole minute at 0.3 rad/rad (for k_G from -0.5 to 2 per rad, in the sense above).
// Gains in SI: k_G = kScaleHipG x B1 (1/rad), k_ankle = kScaleHipAnkle x B2 (rad/rad).

#include "core/reflex.hpp"

namespace walker {

// What alpha of eq. 22 is, setting hip_signal: "tilt" (default), the torso's roll w.r.t. gravity
// in rad ("the value measured by the gyroscope (in radians)"; the thesis's gyroscope "measures
// the tilt of the body", 2.5), or "rate", the gyro's roll rate in rad/s. Both + = leaning right.
enum class TiltSignal { tilt, rate };
double roll_signal(TiltSignal s, const SensorFrame& frame);

struct HipReflexOutput {
  double hip2_radius_input_G = 0.0;  // dimensionless, added to the hip2 limit-cycle radius
  double ankle2_beta_rad = 0.0;      // for l_ankle2 and r_ankle2 alike
};

HipReflexOutput hip_reflex(double k_G_per_rad, double k_ankle_rad_per_rad, double tilt_roll_rad);

// The sense of the pair (setting hip_sense): "restore" as above, or "reverse", both signs flipped
// (the thesis fixes only that hip2 and ankle2 act in opposite senses).
enum class HipSense { restore, reverse };

class HipReflex : public Reflex {
 public:
  HipReflex(TiltSignal signal, double k_G, double k_ankle) : signal_(signal), k_G_(k_G), k_ankle_(k_ankle) {}
  void step(const ReflexInput& in, ReflexOutput& out) override;

 private:
  TiltSignal signal_;
  double k_G_, k_ankle_;
};

// The declaration: switch "hip", hip_signal, gains B1, B2 (unit: the shared scale_gyro).
ReflexDecl hip_reflex_decl();

}  // namespace walker
