#pragma once
// Learning the walking gait from the Fujitsu walk CSV (thesis 2.2-2.4):
//  1. find the steady walk: strides between upward mid-crossings of the right hip
//     roll (rleg_joint_2, one stride ~2.51 s); keep the longest run of whole
//     strides in which consecutive strides agree in duration and shape;
//  2. average those strides, each resampled in phase, into one cycle per DOF;
//  3. teach each DOF's cycle, repeated periodically, to a pool of N adaptive
//     oscillators (oscillator_pool.hpp) and keep the parameters averaged over
//     the end of learning;
//  4. sweep N = 1..max_oscillators and choose the smallest N with every leg DOF
//     within target_rms_deg (RMS over a cycle, learned vs averaged cycle).
//
// Choices, and why:
// - Teaching signals are mapped affinely to [-2, 2] (normalized_half_range) about
//   their mid-range before learning and mapped back after. Righetti's constants
//   assume an input of order 1 about zero: in rad (0.05-0.5) the weak harmonics
//   never lock, in deg the pool goes chaotic, and a DC term larger than the
//   oscillation (knee: mean 55 deg, half range 15 deg) pulls the lowest oscillator
//   to omega = 0. Flat DOFs (hip yaw, torso) use a floor of 1 deg so their
//   quantisation noise is not blown up.
// - Initial frequencies are the harmonics (i + 1) * 2 pi / T of the detected
//   stride (initial_detune = 0). With a 5-10 % detune the harmonics below ~1 deg
//   stay unlocked after 600 s and add noise (tried: ankle pitch 1.09 deg at N = 5
//   instead of 0.86). The oscillators still adapt; they end within ~0.1 % of the
//   harmonics.
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "core/dof.hpp"
#include "core/gait_file.hpp"
#include "core/oscillator_pool.hpp"

namespace walker {

class WalkCsv;

struct StrideDetectionSettings {
  Dof reference_dof = Dof::r_hip2;    // its upward mid-crossings delimit strides
  double max_period_mismatch = 0.01;  // consecutive strides, and each vs the median, relative
  double max_shape_rms_deg = 0.5;     // consecutive strides, worst DOF, RMS over phase
  int shape_samples = 100;            // phase samples for the shape comparison
  int min_strides = 2;
};

struct GaitLearningSettings {
  StrideDetectionSettings stride;
  int cycle_samples = 250;              // averaged cycle resolution (~10 ms at T = 2.5 s)
  PoolSettings pool;                    // gamma 8, mu 1, epsilon 0.9, eta 0.5 (Righetti)
  double dt_s = 0.005;                  // RK4 step; omega_max dt = 0.1 at N = 8
  double duration_s = 600.0;            // learning time per DOF
  double averaging_s = 25.0;            // parameters averaged over the last ~10 strides
  double normalized_half_range = 2.0;   // see above
  double min_half_range_rad = 0.01745;  // 1 deg floor for flat DOFs
  double initial_detune = 0.0;          // initial omega_i = (i + 1)(1 + detune) 2 pi / T
  int oscillators = 0;                  // N; 0 = choose by the sweep
  int max_oscillators = 8;              // sweep 1..max
  double target_rms_deg = 1.0;          // every leg DOF, over a cycle
  double max_fundamental_mismatch = 0.05;  // learned omega_0 vs 2 pi / T, moving DOFs only
};

// All settings as (name, value) for the gait file's provenance.
std::vector<std::pair<std::string, double>> named_values(const GaitLearningSettings& s);

struct SteadyWalk {
  std::vector<double> stride_start_s;  // strides + 1 crossing times (t_s, interpolated)
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  std::size_t first_row = 0;  // first data row with t_s >= t_begin_s
  std::size_t last_row = 0;   // last data row with t_s <= t_end_s
  double period_s = 0.0;      // mean stride duration
  int strides() const { return static_cast<int>(stride_start_s.size()) - 1; }
};

// Throws std::runtime_error if no run of min_strides agreeing strides exists.
SteadyWalk detect_steady_walk(const WalkCsv& csv, const StrideDetectionSettings& s = {});

// One averaged stride per DOF, sample j at phase 2 pi j / samples.
struct GaitCycle {
  double period_s = 0.0;
  std::array<std::vector<double>, kDofCount> angle_rad;
  double at_phase_rad(Dof d, double phase_rad) const;  // periodic linear interpolation
};

GaitCycle average_cycle(const WalkCsv& csv, const SteadyWalk& walk, int samples);

// Learns one DOF's cycle with n oscillators (throws if learning ends degenerate).
DofGait learn_dof(const std::vector<double>& cycle_rad, double period_s, int n, const GaitLearningSettings& s);

// RMS (deg) of the learned steady-state output vs the averaged cycle.
double cycle_rms_error_deg(const DofGait& gait, const std::vector<double>& cycle_rad);
// RMS (deg) vs every CSV row of the steady window, each at its own stride's phase.
double strides_rms_error_deg(const DofGait& gait, const WalkCsv& csv, const SteadyWalk& walk, Dof d);

// The whole pipeline; `log` (optional) gets the window and the N table.
LearnedGait learn_gait(const WalkCsv& csv, const GaitLearningSettings& s = {}, std::ostream* log = nullptr);
LearnedGait learn_gait_from_csv(const std::string& csv_path, const GaitLearningSettings& s = {},
                                std::ostream* log = nullptr);

// For `walker learn`: learn with default settings, write the gait file, log the
// table. Returns 0, or 1 after logging the error.
int run_learn(const std::string& csv_path, const std::string& out_path, std::ostream& log);

}  // namespace walker
