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

ReflexDecl torso_reflex_decl() {
  ReflexDecl d;
  d.name = "torso";
  d.summary = "torso (waist pitch) reflex for slopes from the gyroscope (4.4, eq. 26)";
  d.settings = {
      Setting::choice("torso_signal", {"tilt", "rate"}, 0, "what c of eq. 26 is: torso pitch tilt or pitch rate")
          .in("readings")
          .rests_on("c(t) is the value returned by the gyroscope (4.4); the gyroscope measures the tilt of the "
                    "body (2.5)")
          .explain({"torso pitch w.r.t. gravity, rad", "gyro pitch rate, rad/s"}),
      Setting::number("B_torso", "thesis", 800.0, 0.0, 2000.0,
                      "eq. 26 waist gain (x scale_gyro); thesis 800..960")
          .in("gains"),
  };
  for (Setting& s : d.settings) s.of("torso");
  d.make = [](const SettingValues& v) {
    return std::make_unique<TorsoReflex>(static_cast<TorsoSignal>(static_cast<int>(v.value("torso_signal"))),
                                         v.number("scale_gyro") * v.number("B_torso"));
  };
  return d;
}

const char* to_string(TorsoSignal s) { return s == TorsoSignal::tilt_pitch_rad ? "tilt" : "rate"; }

TorsoSignal parse_torso_signal(const char* name) {
  const std::string s(name);
  if (s == "tilt") return TorsoSignal::tilt_pitch_rad;
  if (s == "rate") return TorsoSignal::gyro_pitch_rate_rad_s;
  throw std::invalid_argument("unknown torso signal '" + s + "' (tilt|rate)");
}

}  // namespace walker
