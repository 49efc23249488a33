#pragma once
// Online playback of a learned gait: the programmable CPG (thesis 2.4, eq. 4, 8-13,
// 23-24). Output: the target angles alpha(t) of theta = alpha + beta (eq. 14).
//
// Structure. One clock (the rhythm: a Hopf oscillator on its limit cycle, of which
// only the phase Psi matters) turns at m * Omega, m the frequency multiplier and
// Omega = 2 pi / period of the learned stride. Each DOF k has the oscillators it
// learned; oscillator i has radius r_ik and phase theta_ik:
//   Psi'      = m Omega
//   theta_0k' = m Omega             + tau sin(Psi + phi_0k - theta_0k)               eq. 12-13
//   theta_ik' = m Omega w_ik / w_0k + tau sin((w_ik / w_0k) wrap(theta_0k) + phi_ik - theta_ik)  eq. 8-10
//   r_ik'     = gamma (mu r_ik - r_ik^3 + G_k),  mu = a^2                             eq. 4, 23-24
//   alpha_k   = offset_k + s(t) sum_i amplitude_ik r_ik cos(theta_ik)                eq. 7
// i.e. every DOF fundamental is Kuramoto-coupled 1:1 to the clock with its learned
// shift, every harmonic to its own fundamental with the learned frequency ratio.
//
// Deviations, and why:
// - The polar form (eq. 2) of the Cartesian oscillator is integrated. The thesis adds
//   the coupling tau sin(.) to x' only (eq. 8, 12); forcing x alone also pushes the
//   radius (by ~tau / (2 gamma) = 6 % with a 2-omega ripple, ~2 deg on the hip pitch),
//   so here the coupling acts on the phase only and a locked oscillator stays exactly
//   on its circle: the played-back waveform is the learned one.
// - Each DOF's fundamental runs at the clock frequency (one shared rhythm); its
//   harmonics keep the learned ratios w_ik / w_0k.
// - Amplitude multiplier a: sets mu = a^2, i.e. the limit-cycle radius, so the
//   oscillation about the offset scales by a and reaches a new value smoothly at the
//   radial rate 2 gamma a^2 (no jump). Thesis 4.4 uses a = 0.72-0.76.
// - G (hip reflex, eq. 23-24) enters as x' = gamma ((mu + G/r) - r^2) x - omega y:
//   the equilibrium radius solves r^3 - mu r = G. It acts on every oscillator of
//   the hip2 DOF, so the whole hip-roll oscillation grows or shrinks. For
//   G < -2 mu^1.5 / (3 sqrt 3) the cycle collapses; r is floored at min_radius.
// - Start from rest: s(t) = smoothstep(t / ramp_s) (3u^2 - 2u^3, zero slope at both
//   ends) scales the oscillation, so at t = 0 the output is exactly the offset pose
//   and there is no velocity jump when the ramp ends. The rhythm runs from t = 0.
//
// Integrator, per control step dt (fixed, <= ~10 ms): phases by explicit Euler with
// every coupling error taken at the start of the step, which is exact for the
// free rotation and keeps a locked network exactly locked (taking the already
// updated clock instead would make each phase lead by omega dt, ~0.4 deg at 2 ms);
// O((tau dt)^2) in the coupling. Radii by linearly implicit Euler, stable for stiff G.
//
// Value type: copying a network copies its whole state; the gait is shared const
// data (shared_ptr), safe to share across threads.
#include <array>
#include <memory>

#include "core/dof.hpp"
#include "core/gait_file.hpp"

namespace walker {

inline constexpr int kMaxOscillatorsPerDof = 12;

inline DofArray unit_dof_array() {
  DofArray a{};
  a.fill(1.0);
  return a;
}

// The sagittal DOFs (hip1, knee, ankle1) whose ramp cpg_sagittal_delay_s delays; the lateral
// ones are hip2 and ankle2.
bool is_sagittal_dof(Dof d);
bool is_lateral_dof(Dof d);

struct CpgSettings {
  double tau = 2.0;              // coupling strength (1/s), Righetti's tau
  double gamma = 8.0;            // radial convergence (1/s), eq. 4
  double ramp_s = 2.0;           // start-from-rest amplitude ramp; 0 = none
  // Staged start, as the Fujitsu walk itself starts (sway first, then steps): the
  // sagittal DOFs (hip1, knee, ankle1) begin their ramp this much later than the
  // lateral ones (hip2, ankle2).
  double sagittal_delay_s = 0.0;
  double start_phase_rad = 0.0;  // clock phase at t = 0 (0 = right hip roll rising through mid)
  double min_radius = 1e-3;      // floor so a collapsed cycle can regrow
  // Per-DOF factor on the oscillation about the offset (1 = as learned): the model uncertainty
  // of a learned waveform against its teacher (settings gait_scale_lateral / _sagittal).
  DofArray dof_scale = unit_dof_array();
};

class CpgNetwork {
 public:
  // Starts at t = 0 with every oscillator locked at start_phase_rad, radius 1.
  // Throws std::invalid_argument if the gait is empty or has too many oscillators.
  explicit CpgNetwork(std::shared_ptr<const LearnedGait> gait, const CpgSettings& settings = {});

  // Inputs, settable at any time; they act from the next step on.
  void set_frequency_multiplier(double m);  // speed; negative = time-reversed (thesis 4.3)
  void set_amplitude_multiplier(double a);  // >= 0, limit-cycle radius
  void set_hip2_radius_input(double g_right, double g_left);  // G of eq. 23-24
  void set_hip2_radius_input(double g) { set_hip2_radius_input(g, g); }

  // Advances by dt_s and returns the new targets.
  const DofArray& step(double dt_s);

  const DofArray& targets() const { return targets_; }  // alpha(t), rad
  double time_s() const { return t_s_; }
  double clock_phase_rad() const { return clock_rad_; }                   // [0, 2 pi)
  double phase_rad(Dof d) const { return dof_[index(d)].theta[0]; }       // fundamental, [0, 2 pi)
  double left_hip1_phase_rad() const { return phase_rad(Dof::l_hip1); }  // for turning (thesis 4.2)
  double radius(Dof d) const { return dof_[index(d)].r[0]; }
  double ramp_factor() const;                 // s(t) of the lateral DOFs
  double ramp_factor(double delay_s) const;   // s(t - delay)
  double frequency_multiplier() const { return freq_mult_; }
  double amplitude_multiplier() const { return amp_mult_; }
  const LearnedGait& gait() const { return *gait_; }
  const CpgSettings& settings() const { return settings_; }

  // State perturbations (a push, a test): shift every phase of DOF d, or scale its radii.
  void perturb_phase(Dof d, double delta_rad);
  void perturb_radius(Dof d, double factor);

 private:
  struct DofState {
    int n = 0;
    std::array<double, kMaxOscillatorsPerDof> theta{};  // [0, 2 pi)
    std::array<double, kMaxOscillatorsPerDof> r{};
  };
  // Per-DOF constants taken from the gait once.
  struct DofConst {
    double offset_rad = 0.0;
    std::array<double, kMaxOscillatorsPerDof> amplitude_rad{};
    std::array<double, kMaxOscillatorsPerDof> ratio{};  // w_i / w_0
    std::array<double, kMaxOscillatorsPerDof> phase_rad{};
  };

  void update_targets();

  std::shared_ptr<const LearnedGait> gait_;
  CpgSettings settings_;
  double omega_rad_s_ = 0.0;  // Omega
  std::array<DofConst, kDofCount> const_{};

  double t_s_ = 0.0;
  double clock_rad_ = 0.0;
  double freq_mult_ = 1.0;
  double amp_mult_ = 1.0;
  DofArray g_{};  // G per DOF (nonzero only on the hip2 DOFs)
  std::array<DofState, kDofCount> dof_{};
  DofArray targets_{};
};

}  // namespace walker
