#include "core/ankle_reflex.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace walker {

double ankle_eq15_beta_rad(double k_rad_per_N, double c_N) { return -k_rad_per_N * c_N; }  // eq. 15

double ankle_eq16_beta_rad(double k_rad_s_per_N, double c_N, double t_s, double t0_s,
                           double min_elapsed_s) {
  const double elapsed_s = std::max(t_s - t0_s, min_elapsed_s);  // guard t = t0; +inf before landing
  return -k_rad_s_per_N * c_N / elapsed_s;                      // eq. 16
}

AnkleReflex::AnkleReflex(AnkleVariant variant, double k_si)
    : variant_(variant), k_(k_si), eq17_{AnkleEq17Integrator(k_si), AnkleEq17Integrator(k_si)} {}

void AnkleReflex::reset() {
  for (auto& integ : eq17_) integ.reset();
}

std::array<double, 2> AnkleReflex::step(const SensorFrame& frame, const SupportState& support,
                                        double dt_s) {
  std::array<double, 2> beta{};
  for (Side side : {Side::left, Side::right}) {
    const int i = foot_index(side);
    const double c_N = lateral_cop_N(frame, side);
    switch (variant_) {
      case AnkleVariant::eq15_proportional: beta[i] = ankle_eq15_beta_rad(k_, c_N); break;
      case AnkleVariant::eq16_stance_decay:
        beta[i] = ankle_eq16_beta_rad(k_, c_N, frame.t_s, support.last_landing_t_s[i], dt_s);
        break;
      case AnkleVariant::eq17_derivative: beta[i] = eq17_[i].step(c_N); break;
    }
  }
  return beta;
}

const char* to_string(AnkleVariant v) {
  switch (v) {
    case AnkleVariant::eq15_proportional: return "eq15";
    case AnkleVariant::eq16_stance_decay: return "eq16";
    case AnkleVariant::eq17_derivative: return "eq17";
  }
  return "?";
}

AnkleVariant parse_ankle_variant(const char* name) {
  const std::string s(name);
  if (s == "eq15") return AnkleVariant::eq15_proportional;
  if (s == "eq16") return AnkleVariant::eq16_stance_decay;
  if (s == "eq17") return AnkleVariant::eq17_derivative;
  throw std::invalid_argument("unknown ankle variant '" + s + "' (eq15|eq16|eq17)");
}

}  // namespace walker
