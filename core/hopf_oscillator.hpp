#pragma once
// The adaptive Hopf oscillator (thesis eq. 4-5; Righetti, Buchli & Ijspeert 2006):
//   x' = gamma (mu - r^2) x - omega y + eps F(t)
//   y' = gamma (mu - r^2) y + omega x
//   omega' = -eps F(t) y / r
// Without input it settles on a circle of radius sqrt(mu) turning at omega; with a
// periodic input F its frequency omega drifts to a frequency component of F
// ("dynamic Hebbian learning") and stays there after F is removed.
//
// Integrator: classical RK4 at a fixed step, the input sampled at t, t + dt/2 and
// t + dt. With omega * dt <= 0.1 the per-step error is ~1e-7 of the radius, far
// below the learning ripple, and the same inputs give bit-identical states.
#include <functional>

namespace walker {

struct HopfParams {
  double gamma = 8.0;    // speed of convergence to the limit cycle (1/s)
  double mu = 1.0;       // squared radius of the limit cycle
  double epsilon = 0.9;  // coupling to the input and frequency learning rate
};

// One oscillator's state; also the derivative type.
struct HopfState {
  double x = 1.0;
  double y = 0.0;
  double omega_rad_s = 0.0;
};

// Right-hand side of eq. 5 for input value F. r is floored at 1e-9 so the
// frequency equation stays finite at the origin.
HopfState hopf_derivative(const HopfState& s, const HopfParams& p, double input);

// x = r cos(theta): the phase in [0, 2*pi). (Eq. 9's sgn(x) acos(-y/r) is this
// angle plus pi/2; the constant shift cancels in learned phase differences.)
double hopf_phase_rad(double x, double y);

using TimeSignal = std::function<double(double t_s)>;

class AdaptiveHopfOscillator {
 public:
  AdaptiveHopfOscillator(const HopfParams& params, double omega0_rad_s, double x0 = 1.0, double y0 = 0.0);

  // One RK4 step from t_s to t_s + dt_s driven by input(t).
  void step(double t_s, double dt_s, const TimeSignal& input);

  const HopfState& state() const { return s_; }
  double omega_rad_s() const { return s_.omega_rad_s; }
  double radius() const;
  double phase_rad() const { return hopf_phase_rad(s_.x, s_.y); }

 private:
  HopfParams p_;
  HopfState s_;
};

}  // namespace walker
