#pragma once
// alpha(t) of theta = alpha + beta (eq. 14), from one of the two readings of what the thesis
// played: "alpha(t) is the Fujitsu trajectory" (eq. 14) and "we used the original Fujitsu
// trajectories, increasing their frequency by 10 percent" (4.1), or the learned CPG (2.4).
//   cpg      the programmable CPG (core/cpg_network.hpp) from its offset pose, with its ramp;
//   file     the walk file itself on its own clock tau, time-scaled by the speed: its own start
//            (tau < t_begin of the learned window, gait provenance) once, then its learned
//            strides [t_begin, t_end) looped; rows linearly interpolated;
//   teacher  the file's own start as above, then the CPG locked in phase at full amplitude:
//            t_begin is the clock's phase 0 (the upward mid-crossing of the right hip roll).
// In file playback every DOF's oscillation about its learned offset o_k is scaled by a radius
// r_k that follows the CPG's own radial law, r' = gamma (a^2 r - r^3 + G) (eq. 4, 23-24), so the
// amplitude multiplier and the hip reflex's G act on the file as they act on the CPG:
//   alpha_k = o_k + r_k (s_k (F_k(tau) - o_k)),  s_k the DOF's gait scale (1 = as learned).
// Backwards (a negative multiplier): the start plays forwards, the loop backwards.
#include <memory>
#include <optional>

#include "core/cpg_network.hpp"
#include "core/walk_trajectory.hpp"

namespace walker {

enum class AlphaKind { cpg, file, teacher };

struct AlphaSettings {
  AlphaKind kind = AlphaKind::cpg;
  CpgSettings cpg;               // cpg: all of it; teacher: tau, gamma, min_radius after the start
  double file_start_offset_s = 0.0;  // file, teacher: tau at t = 0 (a repeat's offset within one row)
};

class AlphaSource {
 public:
  // `walk` is needed (non-null) for file and teacher; throws std::invalid_argument otherwise,
  // or when the gait's learned window [t_begin_s, t_end_s) is empty or outside the file.
  AlphaSource(std::shared_ptr<const LearnedGait> gait, std::shared_ptr<const Trajectory> walk,
              const AlphaSettings& settings);

  void set_frequency_multiplier(double m);  // speed; negative = backwards (4.3)
  void set_amplitude_multiplier(double a);  // >= 0
  void set_hip2_radius_input(double g_right, double g_left);  // G of eq. 23-24
  void set_hip2_radius_input(double g) { set_hip2_radius_input(g, g); }

  const DofArray& step(double dt_s);
  const DofArray& targets() const { return targets_; }
  // The left hip1 fundamental's phase (turning, 4.2): the CPG's, or the file's clock read as the
  // CPG's (theta_0 = Psi + phase_0, Psi = 2 pi (tau - t_begin) / period).
  double left_hip1_phase_rad() const;
  bool playing_file() const { return !cpg_; }
  double file_time_s() const { return tau_s_; }  // the file's clock (file, teacher)

 private:
  void update_file_targets();
  void enter_loop_or_cpg();
  double loop_file_time_s() const;  // tau from loop_s_

  std::shared_ptr<const LearnedGait> gait_;
  std::shared_ptr<const Trajectory> walk_;
  AlphaSettings settings_;
  double freq_mult_ = 1.0, amp_mult_ = 1.0;
  DofArray g_{};
  std::optional<CpgNetwork> cpg_;  // cpg from the start; teacher once the start has played
  // File playback.
  bool looping_ = false;
  double tau_s_ = 0.0;   // file time
  double loop_s_ = 0.0;  // time into the loop, unwrapped (negative when backwards)
  double t_begin_s_ = 0.0, t_end_s_ = 0.0;
  DofArray r_{};         // radii, 1 at the start
  DofArray targets_{};
};

}  // namespace walker
