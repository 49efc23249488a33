#include "core/hopf_oscillator.hpp"

#include <algorithm>
#include <cmath>

namespace walker {

HopfState hopf_derivative(const HopfState& s, const HopfParams& p, double input) {
  const double r2 = s.x * s.x + s.y * s.y;
  const double r = std::max(std::sqrt(r2), 1e-9);
  const double radial = p.gamma * (p.mu - r2);
  HopfState d;
  d.x = radial * s.x - s.omega_rad_s * s.y + p.epsilon * input;  // eq. 5
  d.y = radial * s.y + s.omega_rad_s * s.x;
  d.omega_rad_s = -p.epsilon * input * s.y / r;
  return d;
}

double hopf_phase_rad(double x, double y) {
  const double two_pi = 2.0 * M_PI;
  double th = std::atan2(y, x);
  if (th < 0.0) th += two_pi;
  if (th >= two_pi) th -= two_pi;  // atan2 rounding can give exactly 2*pi after the add
  return th;
}

AdaptiveHopfOscillator::AdaptiveHopfOscillator(const HopfParams& params, double omega0_rad_s, double x0,
                                               double y0)
    : p_(params) {
  s_.x = x0;
  s_.y = y0;
  s_.omega_rad_s = omega0_rad_s;
}

double AdaptiveHopfOscillator::radius() const { return std::sqrt(s_.x * s_.x + s_.y * s_.y); }

void AdaptiveHopfOscillator::step(double t_s, double dt_s, const TimeSignal& input) {
  auto add = [](const HopfState& a, const HopfState& d, double h) {
    return HopfState{a.x + h * d.x, a.y + h * d.y, a.omega_rad_s + h * d.omega_rad_s};
  };
  const double half = 0.5 * dt_s;
  const double f_mid = input(t_s + half);
  const HopfState k1 = hopf_derivative(s_, p_, input(t_s));
  const HopfState k2 = hopf_derivative(add(s_, k1, half), p_, f_mid);
  const HopfState k3 = hopf_derivative(add(s_, k2, half), p_, f_mid);
  const HopfState k4 = hopf_derivative(add(s_, k3, dt_s), p_, input(t_s + dt_s));
  const double w = dt_s / 6.0;
  s_.x += w * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
  s_.y += w * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
  s_.omega_rad_s += w * (k1.omega_rad_s + 2.0 * k2.omega_rad_s + 2.0 * k3.omega_rad_s + k4.omega_rad_s);
}

}  // namespace walker
