#include "core/hip_reflex.hpp"

namespace walker {

HipReflexOutput hip_reflex(double k_G_per_rad, double k_ankle_rad_per_rad, double tilt_roll_rad) {
  HipReflexOutput out;
  out.hip2_radius_input_G = -k_G_per_rad * tilt_roll_rad;    // eq. 22, sense: see the header
  out.ankle2_beta_rad = k_ankle_rad_per_rad * tilt_roll_rad;   // the opposite sense, gain B2
  return out;
}

}  // namespace walker

namespace walker {

double roll_signal(TiltSignal s, const SensorFrame& frame) {
  return s == TiltSignal::tilt ? frame.tilt_roll_rad : frame.gyro_rad_s[0];
}

void HipReflex::step(const ReflexInput& in, ReflexOutput& out) {
  const HipReflexOutput hip = hip_reflex(k_G_, k_ankle_, roll_signal(signal_, in.frame));
  out.hip2_radius_input_G += hip.hip2_radius_input_G;
  out.beta_rad[index(Dof::l_ankle2)] += hip.ankle2_beta_rad;
  out.beta_rad[index(Dof::r_ankle2)] += hip.ankle2_beta_rad;
}

ReflexDecl hip_reflex_decl() {
  ReflexDecl d;
  d.name = "hip";
  d.summary = "Righetti's gyroscope hip2 reflex with its ankle2 companion (3.5, eq. 22-24)";
  d.settings = {
      Setting::choice("hip_signal", {"tilt", "rate"}, 0, "what alpha of eq. 22 is: torso roll tilt or roll rate")
          .in("readings")
          .rests_on("alpha is the value measured by the gyroscope (in radians) (3.5)")
          .explain({"torso roll w.r.t. gravity, rad", "gyro roll rate, rad/s"}),
      // Default reverse: chosen by the fidelity study (results/fidelity.json, model m052).
      Setting::choice("hip_sense", {"restore", "reverse"}, 1, "the sense of the hip2/ankle2 pair")
          .in("readings")
          .rests_on("the hip2 reflex was accompanied by a reflex that tilts the corresponding ankle2 joint in the "
                    "opposite direction (3.5)")
          .explain({"the ankle2 correction rolls the torso back upright (G shrinks the hip2 cycle leaning right)",
                    "both senses flipped"}),
      Setting::number("B1", "thesis", 2040.0, 0.0, 5000.0,
                      "eq. 22 hip2 radius input G = B1 x alpha (x scale_gyro); thesis useful 1500..2700")
          .in("gains"),
      Setting::number("B2", "thesis", 100.0, 0.0, 1000.0,
                      "ankle2 counter-tilt beta = B2 x alpha (x scale_gyro); thesis 100")
          .in("gains"),
  };
  for (Setting& s : d.settings) s.of("hip");
  d.make = [](const SettingValues& v) {
    const double unit = v.number("scale_gyro");
    const double sense = v.choice("hip_sense") == "reverse" ? -1.0 : 1.0;
    return std::make_unique<HipReflex>(static_cast<TiltSignal>(static_cast<int>(v.value("hip_signal"))),
                                       sense * unit * v.number("B1"), sense * unit * v.number("B2"));
  };
  return d;
}

}  // namespace walker
