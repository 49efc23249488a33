#include "core/cpg_network.hpp"
#include "core/math_constants.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace walker {

namespace {


// Into [0, 2 pi). Phases move by far less than 2 pi per step, so one add/subtract
// is enough; fmod handles perturbations and large inputs.
double wrap_phase(double a) {
  if (a >= 0.0 && a < kTwoPi) return a;
  if (a >= kTwoPi && a < 2.0 * kTwoPi) {
    a -= kTwoPi;
  } else if (a < 0.0 && a >= -kTwoPi) {
    a += kTwoPi;
  } else {
    a = std::fmod(a, kTwoPi);
    if (a < 0.0) a += kTwoPi;
  }
  return a >= kTwoPi ? 0.0 : a;  // rounding of a + 2 pi for tiny negative a
}

}  // namespace

CpgNetwork::CpgNetwork(std::shared_ptr<const LearnedGait> gait, const CpgSettings& settings)
    : gait_(std::move(gait)), settings_(settings) {
  if (!gait_) throw std::invalid_argument("CpgNetwork: null gait");
  if (!(gait_->period_s > 0.0)) throw std::invalid_argument("CpgNetwork: gait period must be > 0");
  omega_rad_s_ = gait_->frequency_rad_s();
  clock_rad_ = wrap_phase(settings_.start_phase_rad);
  for (int k = 0; k < kDofCount; ++k) {
    const DofGait& d = gait_->dofs[k];
    const int n = static_cast<int>(d.oscillators.size());
    if (n < 1 || n > kMaxOscillatorsPerDof)
      throw std::invalid_argument("CpgNetwork: DOF " + std::string(kDofThesisNames[k]) + " has " +
                                  std::to_string(n) + " oscillators (1.." +
                                  std::to_string(kMaxOscillatorsPerDof) + " supported)");
    DofConst& c = const_[k];
    DofState& s = dof_[k];
    c.offset_rad = d.offset_rad;
    s.n = n;
    const double w0 = d.oscillators[0].frequency_rad_s;
    for (int i = 0; i < n; ++i) {
      c.amplitude_rad[i] = d.oscillators[i].amplitude_rad;
      c.ratio[i] = d.oscillators[i].frequency_rad_s / w0;
      c.phase_rad[i] = d.oscillators[i].phase_rad;
      s.r[i] = 1.0;
    }
    // The locked configuration at the start phase (what the coupling converges to).
    s.theta[0] = wrap_phase(clock_rad_ + c.phase_rad[0]);
    for (int i = 1; i < n; ++i) s.theta[i] = wrap_phase(c.ratio[i] * s.theta[0] + c.phase_rad[i]);
  }
  update_targets();
}

void CpgNetwork::set_frequency_multiplier(double m) {
  if (!std::isfinite(m)) throw std::invalid_argument("CpgNetwork: frequency multiplier must be finite");
  freq_mult_ = m;
}

void CpgNetwork::set_amplitude_multiplier(double a) {
  if (!(a >= 0.0) || !std::isfinite(a)) throw std::invalid_argument("CpgNetwork: amplitude multiplier must be >= 0");
  amp_mult_ = a;
}

void CpgNetwork::set_hip2_radius_input(double g_right, double g_left) {
  if (!std::isfinite(g_right) || !std::isfinite(g_left))
    throw std::invalid_argument("CpgNetwork: hip2 radius input must be finite");
  g_[index(Dof::r_hip2)] = g_right;
  g_[index(Dof::l_hip2)] = g_left;
}

double CpgNetwork::ramp_factor() const { return ramp_factor(0.0); }

double CpgNetwork::ramp_factor(double delay_s) const {
  const double t = t_s_ - delay_s;
  if (t <= 0.0) return settings_.ramp_s > 0.0 || delay_s > 0.0 ? 0.0 : 1.0;
  if (!(settings_.ramp_s > 0.0) || t >= settings_.ramp_s) return 1.0;
  const double u = t / settings_.ramp_s;
  return u * u * (3.0 - 2.0 * u);
}

void CpgNetwork::perturb_phase(Dof d, double delta_rad) {
  DofState& s = dof_[index(d)];
  for (int i = 0; i < s.n; ++i) s.theta[i] = wrap_phase(s.theta[i] + delta_rad);
  update_targets();
}

void CpgNetwork::perturb_radius(Dof d, double factor) {
  DofState& s = dof_[index(d)];
  for (int i = 0; i < s.n; ++i) s.r[i] = std::max(s.r[i] * factor, settings_.min_radius);
  update_targets();
}

const DofArray& CpgNetwork::step(double dt_s) {
  const double tau = settings_.tau;
  const double w = freq_mult_ * omega_rad_s_;
  const double mu = amp_mult_ * amp_mult_;
  const double gamma = settings_.gamma;

  // Explicit Euler: every coupling error is taken at the start of the step, so a
  // locked network advances each phase by exactly its natural rate and stays locked.
  const double clock_before = clock_rad_;
  clock_rad_ = wrap_phase(clock_rad_ + dt_s * w);
  for (int k = 0; k < kDofCount; ++k) {
    DofState& s = dof_[k];
    const DofConst& c = const_[k];
    const double theta0 = s.theta[0];
    // Fundamental: 1:1 to the clock with the learned shift (eq. 12-13).
    s.theta[0] = wrap_phase(theta0 + dt_s * (w + tau * std::sin(clock_before + c.phase_rad[0] - theta0)));
    // Harmonics: to the fundamental with the learned ratio (eq. 8-10).
    for (int i = 1; i < s.n; ++i) {
      const double target = c.ratio[i] * theta0 + c.phase_rad[i];
      s.theta[i] = wrap_phase(s.theta[i] + dt_s * (w * c.ratio[i] + tau * std::sin(target - s.theta[i])));
    }
    // Radius (eq. 4, 23-24), linearly implicit Euler on the stable side.
    const double g = g_[k];
    for (int i = 0; i < s.n; ++i) {
      const double r = s.r[i];
      const double f = gamma * (mu * r - r * r * r + g);
      const double df = gamma * (mu - 3.0 * r * r);
      s.r[i] = std::max(r + dt_s * f / (1.0 - dt_s * std::min(df, 0.0)), settings_.min_radius);
    }
  }
  t_s_ += dt_s;
  update_targets();
  return targets_;
}

bool is_sagittal_dof(Dof d) {
  return d == Dof::l_hip1 || d == Dof::r_hip1 || d == Dof::l_knee || d == Dof::r_knee || d == Dof::l_ankle1 ||
         d == Dof::r_ankle1;
}

bool is_lateral_dof(Dof d) { return d == Dof::l_hip2 || d == Dof::r_hip2 || d == Dof::l_ankle2 || d == Dof::r_ankle2; }

void CpgNetwork::update_targets() {
  const double s_lateral = ramp_factor();
  const double s_sagittal = ramp_factor(settings_.sagittal_delay_s);
  for (int k = 0; k < kDofCount; ++k) {
    const double s = is_sagittal_dof(static_cast<Dof>(k)) ? s_sagittal : s_lateral;
    const DofState& st = dof_[k];
    const DofConst& c = const_[k];
    double osc = 0.0;
    for (int i = 0; i < st.n; ++i) osc += c.amplitude_rad[i] * st.r[i] * std::cos(st.theta[i]);
    targets_[k] = c.offset_rad + s * (settings_.dof_scale[k] * osc);
  }
}

}  // namespace walker
