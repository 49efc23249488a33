#pragma once
// A pool of adaptive Hopf oscillators that learns a periodic teaching signal as a
// sum of sinusoids, i.e. a "Fourier series" found online (thesis eq. 6-7, 10;
// Righetti & Ijspeert 2006, "Programmable central pattern generators"):
//
//   A(t)     = F(t) - alpha_c - sum_j alpha_j x_j          what remains to be learned
//   x_i'     = gamma (mu - r_i^2) x_i - omega_i y_i + eps A(t)
//   y_i'     = gamma (mu - r_i^2) y_i + omega_i x_i
//   omega_i' = -eps A(t) y_i / r_i                        frequency
//   alpha_i' =  eta x_i A(t)                              amplitude
//   alpha_c' =  eta A(t)                                  constant offset (posture)
//   phi_i'   =  lambda sin(d_i - phi_i)                   phase (eq. 10, 13)
//
// with d_0 = theta_0 - Psi(t) (the lowest oscillator against an external reference
// phase, eq. 13) and d_i = theta_i - (omega_i / omega_0) theta_0 for i >= 1 (eq. 9-10),
// theta = phase of (x, y) in [0, 2 pi).
//
// Deviations from the thesis's notation, following Righetti's papers: every
// learning rule is driven by the remaining error A(t) (the thesis writes F(t) in
// the omega rule); the offset is an extra amplitude alpha_c on the constant 1; and
// phases are only recorded here (no tau coupling term while learning), since the
// input already fixes every phase. Coupling is used in playback (cpg_network).
//
// Integrator: RK4 over the whole pool state at a fixed step (see hopf_oscillator.hpp).
#include <vector>

#include "core/hopf_oscillator.hpp"

namespace walker {

struct PoolSettings {
  HopfParams hopf;           // gamma = 8, mu = 1, epsilon = 0.9
  double eta = 0.5;          // amplitude learning rate (1/s per unit^2 of x)
  double phase_rate = 1.0;   // lambda of eq. 10 (1/s)
};

struct PoolOscillator {
  double x = 1.0;
  double y = 0.0;
  double omega_rad_s = 0.0;
  double alpha = 0.0;    // amplitude, in the teaching signal's unit per unit radius
  double phi_rad = 0.0;  // learned phase difference, see d_i above
};

class OscillatorPool {
 public:
  // One oscillator per initial frequency; index 0 must be the lowest one.
  OscillatorPool(const PoolSettings& settings, const std::vector<double>& initial_omega_rad_s);

  // One RK4 step from t_s to t_s + dt_s. teaching(t) is F; reference_phase(t) is
  // Psi, the phase the lowest oscillator's phase is recorded against.
  void step(double t_s, double dt_s, const TimeSignal& teaching, const TimeSignal& reference_phase);

  int size() const { return static_cast<int>(osc_.size()); }
  const PoolOscillator& oscillator(int i) const { return osc_[static_cast<std::size_t>(i)]; }
  double offset() const { return offset_; }
  double output() const;  // alpha_c + sum alpha_i x_i (eq. 7)

 private:
  // Flat state: per oscillator (x, y, omega, alpha, phi), then alpha_c.
  void derivative(const std::vector<double>& s, double teaching, double psi_rad, std::vector<double>& d) const;
  void pack(std::vector<double>& s) const;
  void unpack(const std::vector<double>& s);

  PoolSettings p_;
  std::vector<PoolOscillator> osc_;
  double offset_ = 0.0;
  std::vector<double> s0_, tmp_, k1_, k2_, k3_, k4_;  // RK4 scratch, reused every step
};

}  // namespace walker
