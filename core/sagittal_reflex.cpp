#include "core/sagittal_reflex.hpp"

#include <stdexcept>
#include <string>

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
