#include "core/alpha_source.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/math_constants.hpp"

namespace walker {

AlphaSource::AlphaSource(std::shared_ptr<const LearnedGait> gait, std::shared_ptr<const Trajectory> walk,
                         const AlphaSettings& settings)
    : gait_(std::move(gait)), walk_(std::move(walk)), settings_(settings) {
  if (!gait_) throw std::invalid_argument("AlphaSource: null gait");
  r_.fill(1.0);
  if (settings_.kind == AlphaKind::cpg) {
    cpg_.emplace(gait_, settings_.cpg);
    targets_ = cpg_->targets();
    return;
  }
  if (!walk_ || walk_->t_s.empty()) throw std::invalid_argument("AlphaSource: the walk file is needed for alpha_source file");
  t_begin_s_ = gait_->provenance.t_begin_s;
  t_end_s_ = gait_->provenance.t_end_s;
  if (!(t_end_s_ > t_begin_s_) || t_begin_s_ < walk_->t_s.front() || t_end_s_ > walk_->t_s.back())
    throw std::invalid_argument("AlphaSource: the gait's learned window is not inside the walk file");
  tau_s_ = settings_.file_start_offset_s;
  enter_loop_or_cpg();
  if (!cpg_) update_file_targets();
}

void AlphaSource::set_frequency_multiplier(double m) {
  if (!std::isfinite(m)) throw std::invalid_argument("AlphaSource: frequency multiplier must be finite");
  freq_mult_ = m;
  if (cpg_) cpg_->set_frequency_multiplier(m);
}

void AlphaSource::set_amplitude_multiplier(double a) {
  if (!(a >= 0.0) || !std::isfinite(a)) throw std::invalid_argument("AlphaSource: amplitude multiplier must be >= 0");
  amp_mult_ = a;
  if (cpg_) cpg_->set_amplitude_multiplier(a);
}

void AlphaSource::set_hip2_radius_input(double g_right, double g_left) {
  if (!std::isfinite(g_right) || !std::isfinite(g_left))
    throw std::invalid_argument("AlphaSource: hip2 radius input must be finite");
  g_[index(Dof::r_hip2)] = g_right;
  g_[index(Dof::l_hip2)] = g_left;
  if (cpg_) cpg_->set_hip2_radius_input(g_right, g_left);
}

// Past the file's own start: file -> the loop; teacher -> the CPG, locked at the clock phase the
// file has reached, at the radii the file playback has reached.
void AlphaSource::enter_loop_or_cpg() {
  if (cpg_ || looping_ || tau_s_ < t_begin_s_) return;
  // The part of the step past the start runs in the loop's direction.
  const double past_s = (freq_mult_ < 0.0 ? -1.0 : 1.0) * (tau_s_ - t_begin_s_);
  if (settings_.kind == AlphaKind::file) {
    looping_ = true;
    loop_s_ = past_s;
    tau_s_ = loop_file_time_s();
    return;
  }
  CpgSettings c = settings_.cpg;
  c.ramp_s = 0.0;
  c.sagittal_delay_s = 0.0;
  c.start_phase_rad = kTwoPi * past_s / gait_->period_s;
  cpg_.emplace(gait_, c);
  cpg_->set_frequency_multiplier(freq_mult_);
  cpg_->set_amplitude_multiplier(amp_mult_);
  cpg_->set_hip2_radius_input(g_[index(Dof::r_hip2)], g_[index(Dof::l_hip2)]);
  for (int k = 0; k < kDofCount; ++k)
    if (r_[k] != 1.0) cpg_->perturb_radius(static_cast<Dof>(k), r_[k]);  // radii start at 1
  targets_ = cpg_->targets();
}

double AlphaSource::loop_file_time_s() const {
  const double period = t_end_s_ - t_begin_s_;
  double into = std::fmod(loop_s_, period);
  if (into < 0.0) into += period;
  return t_begin_s_ + into;
}

const DofArray& AlphaSource::step(double dt_s) {
  if (cpg_) {
    targets_ = cpg_->step(dt_s);
    return targets_;
  }
  // The CPG's radial law, per DOF (one radius: in file playback the waveform is the file's).
  const double mu = amp_mult_ * amp_mult_;
  const double gamma = settings_.cpg.gamma;
  for (int k = 0; k < kDofCount; ++k) {
    const double r = r_[k];
    const double f = gamma * (mu * r - r * r * r + g_[k]);
    const double df = gamma * (mu - 3.0 * r * r);
    r_[k] = std::max(r + dt_s * f / (1.0 - dt_s * std::min(df, 0.0)), settings_.cpg.min_radius);
  }
  if (looping_) {
    loop_s_ += freq_mult_ * dt_s;
    tau_s_ = loop_file_time_s();
  } else {
    tau_s_ += std::abs(freq_mult_) * dt_s;
    enter_loop_or_cpg();
    if (cpg_) return targets_;
  }
  update_file_targets();
  return targets_;
}

void AlphaSource::update_file_targets() {
  const DofArray f = walk_->angles_at(tau_s_);
  for (int k = 0; k < kDofCount; ++k) {
    const double o = gait_->dofs[k].offset_rad;
    targets_[k] = o + r_[k] * (settings_.cpg.dof_scale[k] * (f[k] - o));
  }
}

double AlphaSource::left_hip1_phase_rad() const {
  if (cpg_) return cpg_->left_hip1_phase_rad();
  const double psi = kTwoPi * (tau_s_ - t_begin_s_) / gait_->period_s;
  const DofGait& d = gait_->dofs[index(Dof::l_hip1)];
  double theta = psi + (d.oscillators.empty() ? 0.0 : d.oscillators[0].phase_rad);
  theta = std::fmod(theta, kTwoPi);
  if (theta < 0.0) theta += kTwoPi;
  return theta;
}

}  // namespace walker
