#pragma once
// The learned gait: what the oscillator pools learned from the Fujitsu walk, as
// const data that the CPG network plays back, and its JSON file (nlohmann).
//
// Meaning of the numbers (the steady state of cpg_network, eq. 7-10, 13):
//   angle(Psi) = offset + sum_i amplitude_i cos(theta_i)
//   theta_0    = wrap(Psi + phase_0)                           fundamental vs the clock (eq. 13)
//   theta_i    = (frequency_i / frequency_0) theta_0 + phase_i  harmonic vs fundamental (eq. 9-10)
// with Psi the clock phase of the stride (0 = upward mid-crossing of the right hip
// roll, rleg_joint_2) and wrap() into [0, 2 pi). Oscillator 0 has the lowest frequency.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/dof.hpp"

namespace walker {

// "core/data/hoap2_gait.json", the committed gait, relative to the data root (core/data_paths.hpp).
std::string default_gait_path();

struct OscillatorGait {
  double frequency_rad_s = 0.0;  // learned omega_i
  double amplitude_rad = 0.0;    // learned alpha_i (angle per unit radius)
  double phase_rad = 0.0;        // learned phi_i, see above
};

struct DofGait {
  double offset_rad = 0.0;  // learned constant term (posture)
  std::vector<OscillatorGait> oscillators;

  // The locked, unit-radius output at clock phase Psi (formula above).
  double angle_at_phase_rad(double clock_phase_rad) const;
};

// Where the gait came from and how well it fits: written by the learner, checked
// by nothing at run time.
struct GaitProvenance {
  std::string source_path;          // the CSV path as given to the learner
  std::size_t first_row = 0;        // steady window, 0-based data rows, inclusive
  std::size_t last_row = 0;
  double t_begin_s = 0.0;           // window in t_s (whole strides)
  double t_end_s = 0.0;
  int strides = 0;
  std::vector<std::pair<std::string, double>> learning_settings;  // name, value
  DofArray rms_error_deg{};             // learned vs the averaged cycle
  DofArray rms_error_vs_strides_deg{};  // learned vs every row of the window
  std::vector<std::pair<int, DofArray>> rms_error_by_n_deg;  // N oscillators -> per DOF
};

struct LearnedGait {
  double period_s = 0.0;  // stride period of the clock at frequency multiplier 1
  int oscillators_per_dof = 0;
  std::array<DofGait, kDofCount> dofs;
  GaitProvenance provenance;

  double frequency_rad_s() const;  // 2 pi / period_s
};

// JSON text (2-space indent, DOFs in DofArray order, doubles round-trip exactly).
std::string gait_to_json_text(const LearnedGait& gait);
// Parses and validates strictly (a missing, mistyped or unknown key is an error); errors are
// ConfigErrors (exit 2) naming `source` and the key path, e.g.
// "x.json: gait file: missing key 'dofs.r_knee.oscillators[2].phase_rad'".
LearnedGait gait_from_json_text(const std::string& text, const std::string& source);

void write_gait_file(const LearnedGait& gait, const std::string& path);  // throws on I/O error
LearnedGait read_gait_file(const std::string& path);                     // throws ConfigError
// The same, shared read-only by every trial of a run; a relative path is resolved by
// resolve_data_path (core/data_paths.hpp).
std::shared_ptr<const LearnedGait> load_gait(const std::string& path);

}  // namespace walker
