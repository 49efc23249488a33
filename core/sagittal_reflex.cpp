#include "core/sagittal_reflex.hpp"

#include <stdexcept>
#include <string>

#include "core/reflex_scales.hpp"

namespace walker {

std::optional<double> sagittal_support_point_x_m(const SensorFrame& frame) {
  const double f_left = foot_force_N(frame, Side::left);
  const double f_right = foot_force_N(frame, Side::right);
  const double total = f_left + f_right;
  if (!(total > 0.0)) return std::nullopt;
  return (f_left * frame.foot_position_m[0][0] + f_right * frame.foot_position_m[1][0]) / total;
}

std::optional<double> sagittal_signal(SagittalSignal signal, const SensorFrame& frame) {
  if (signal == SagittalSignal::sagittal_cop_N)
    return sagittal_cop_N(frame, Side::left) + sagittal_cop_N(frame, Side::right);
  const std::optional<double> support_x = sagittal_support_point_x_m(frame);
  if (!support_x) return std::nullopt;
  return frame.com_m[0] - *support_x;
}

double SagittalReflex::step(const SensorFrame& frame) {
  const std::optional<double> c = sagittal_signal(signal_, frame);
  if (!c) return integrator_.beta_rad();  // flight: hold
  return integrator_.step(*c);            // eq. 25: d(beta) = B4 dc
}

void SagittalReflex::step(const ReflexInput& in, ReflexOutput& out) {
  const double beta = step(in.frame);
  out.beta_rad[index(Dof::l_ankle1)] += beta;
  out.beta_rad[index(Dof::r_ankle1)] += beta;
}

ReflexDecl sagittal_reflex_decl() {
  ReflexDecl d;
  d.name = "sagittal";
  d.summary = "sagittal ankle reflex on ankle1 (4.1, eq. 25)";
  d.settings = {
      Setting::choice("sagittal_signal", {"com", "cop"}, 0, "what c of eq. 25 is")
          .in("readings")
          .rests_on("c(t) this time is the evolution of the center of mass along the sagittal plane (4.1)")
          .explain({"CoM x minus the load-weighted support point x, m (B_ankle_bis in rad/m)",
                    "front minus rear sole force of both feet, N (scaled to rad/m)"}),
      Setting::number("B_ankle_bis", "rad/m", 1.0 / 3.0, 0.0, 5.0,
                      "eq. 25 gain B4 (B_Ankle-bis of 4.1); CoM reading in rad/m, CoP reading scaled to match")
          .in("gains")
          .log(),
  };
  for (Setting& s : d.settings) s.of("sagittal");
  d.make = [](const SettingValues& v) {
    const auto signal = static_cast<SagittalSignal>(static_cast<int>(v.value("sagittal_signal")));
    const double scale = signal == SagittalSignal::com_over_support_m ? kScaleSagittalCom : kScaleSagittalCop;
    return std::make_unique<SagittalReflex>(signal, scale * v.number("B_ankle_bis"));
  };
  return d;
}

const char* to_string(SagittalSignal s) {
  return s == SagittalSignal::com_over_support_m ? "com" : "cop";
}

SagittalSignal parse_sagittal_signal(const char* name) {
  const std::string s(name);
  if (s == "com") return SagittalSignal::com_over_support_m;
  if (s == "cop") return SagittalSignal::sagittal_cop_N;
  throw std::invalid_argument("unknown sagittal signal '" + s + "' (com|cop)");
}

}  // namespace walker
