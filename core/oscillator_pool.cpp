#include "core/oscillator_pool.hpp"

#include <cmath>
#include <stdexcept>

namespace walker {

namespace {
constexpr int kStride = 5;  // x, y, omega, alpha, phi
}

OscillatorPool::OscillatorPool(const PoolSettings& settings, const std::vector<double>& initial_omega_rad_s)
    : p_(settings) {
  if (initial_omega_rad_s.empty()) throw std::invalid_argument("OscillatorPool: no oscillators");
  for (double w : initial_omega_rad_s) {
    if (!(w > 0.0)) throw std::invalid_argument("OscillatorPool: initial frequencies must be > 0");
    if (w < initial_omega_rad_s.front())
      throw std::invalid_argument("OscillatorPool: oscillator 0 must have the lowest frequency");
    PoolOscillator o;
    o.omega_rad_s = w;
    osc_.push_back(o);
  }
}

double OscillatorPool::output() const {
  double q = offset_;
  for (const PoolOscillator& o : osc_) q += o.alpha * o.x;
  return q;
}

void OscillatorPool::pack(std::vector<double>& s) const {
  s.clear();
  for (const PoolOscillator& o : osc_) s.insert(s.end(), {o.x, o.y, o.omega_rad_s, o.alpha, o.phi_rad});
  s.push_back(offset_);
}

void OscillatorPool::unpack(const std::vector<double>& s) {
  for (std::size_t i = 0; i < osc_.size(); ++i) {
    const double* v = &s[i * kStride];
    osc_[i] = PoolOscillator{v[0], v[1], v[2], v[3], v[4]};
  }
  offset_ = s.back();
}

void OscillatorPool::derivative(const std::vector<double>& s, double teaching, double psi_rad,
                                std::vector<double>& d) const {
  const std::size_t n = osc_.size();
  double learned = s.back();  // alpha_c
  for (std::size_t i = 0; i < n; ++i) learned += s[i * kStride + 3] * s[i * kStride];
  const double remaining = teaching - learned;  // A(t), eq. 6

  d.resize(s.size());
  const double theta0 = hopf_phase_rad(s[0], s[1]);
  const double omega0 = s[2];
  for (std::size_t i = 0; i < n; ++i) {
    const double* v = &s[i * kStride];
    const HopfState ds = hopf_derivative(HopfState{v[0], v[1], v[2]}, p_.hopf, remaining);
    double* dv = &d[i * kStride];
    dv[0] = ds.x;
    dv[1] = ds.y;
    dv[2] = ds.omega_rad_s;
    dv[3] = p_.eta * v[0] * remaining;
    // eq. 13 for the lowest oscillator, eq. 9-10 for the others.
    const double theta = hopf_phase_rad(v[0], v[1]);
    const double target = i == 0 ? psi_rad : (v[2] / omega0) * theta0;
    dv[4] = p_.phase_rate * std::sin(theta - target - v[4]);
  }
  d.back() = p_.eta * remaining;
}

void OscillatorPool::step(double t_s, double dt_s, const TimeSignal& teaching, const TimeSignal& reference_phase) {
  pack(s0_);
  const std::size_t m = s0_.size();
  tmp_.resize(m);
  const double half = 0.5 * dt_s;
  auto stage = [&](const std::vector<double>& k, double h) {
    for (std::size_t j = 0; j < m; ++j) tmp_[j] = s0_[j] + h * k[j];
  };
  const double f_mid = teaching(t_s + half);
  const double psi_mid = reference_phase(t_s + half);
  derivative(s0_, teaching(t_s), reference_phase(t_s), k1_);
  stage(k1_, half);
  derivative(tmp_, f_mid, psi_mid, k2_);
  stage(k2_, half);
  derivative(tmp_, f_mid, psi_mid, k3_);
  stage(k3_, dt_s);
  derivative(tmp_, teaching(t_s + dt_s), reference_phase(t_s + dt_s), k4_);
  const double w = dt_s / 6.0;
  for (std::size_t j = 0; j < m; ++j) tmp_[j] = s0_[j] + w * (k1_[j] + 2.0 * k2_[j] + 2.0 * k3_[j] + k4_[j]);
  unpack(tmp_);
}

}  // namespace walker
