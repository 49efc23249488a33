#include "core/torso_reflex.hpp"

#include <stdexcept>
#include <string>

namespace walker {

double torso_signal(TorsoSignal signal, const SensorFrame& frame) {
  return signal == TorsoSignal::tilt_pitch_rad ? frame.tilt_pitch_rad : frame.gyro_rad_s[1];
}

double TorsoReflex::step(const SensorFrame& frame) {
  return integrator_.step(torso_signal(signal_, frame));  // eq. 26: d(beta) = -B dc
}

const char* to_string(TorsoSignal s) { return s == TorsoSignal::tilt_pitch_rad ? "tilt" : "rate"; }

TorsoSignal parse_torso_signal(const char* name) {
  const std::string s(name);
  if (s == "tilt") return TorsoSignal::tilt_pitch_rad;
  if (s == "rate") return TorsoSignal::gyro_pitch_rate_rad_s;
  throw std::invalid_argument("unknown torso signal '" + s + "' (tilt|rate)");
}

}  // namespace walker
