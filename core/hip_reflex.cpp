#include "core/hip_reflex.hpp"

namespace walker {

HipReflexOutput hip_reflex(double k_G_per_rad, double k_ankle_rad_per_rad, double tilt_roll_rad) {
  HipReflexOutput out;
  out.hip2_radius_input_G = -k_G_per_rad * tilt_roll_rad;    // eq. 22, sense: see the header
  out.ankle2_beta_rad = k_ankle_rad_per_rad * tilt_roll_rad;   // the opposite sense, gain B2
  return out;
}

}  // namespace walker
