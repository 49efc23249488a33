#pragma once
// Sanity conditions on a model (its readings and physics), stated without the thesis's tables
// (issue 18): a reading that topples a walk that stands, or that answers a sway by growing it, is
// not a plausible reading of the thesis, whatever it scores. The conditions come from the study's
// design file ("sanity" of experiments/data/studies/fidelity.json):
//   keeps the walk   at `speed` on flat ground, where the open loop walks on, every listed reflex
//                    switched on alone at the thesis's gain (its settings' defaults) walks on at
//                    every start phase at which the open loop walks on;
//   no positive feedback
//                    with the reflex on, the torso's RMS tilt in the reflex's plane (roll or
//                    pitch; none for an event reflex like the knee's) is at most tilt_ratio_max
//                    times the open loop's, in the mean over the phases where both walk on.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config_reader.hpp"
#include "core/gait_file.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

struct SanityReflex {
  std::string reflex;  // a reflex switch
  std::string plane;   // "roll", "pitch" or "" (no tilt condition)
};

struct SanityDesign {
  std::string text;
  double speed = 1.0;
  int repeats = 3;
  double duration_s = 60.0;
  double tilt_ratio_max = 1.1;
  std::vector<SanityReflex> reflexes;
};

// Strict (ConfigError naming the file and key).
SanityDesign read_sanity_design(ConfigReader& cfg);

struct SanityVerdict {
  bool passed = true;
  std::vector<std::string> failures;  // "hip: falls at 3 of 3 phases where the open loop walks on", ...
  nlohmann::ordered_json detail;      // per reflex: walk times, tilt RMS, ratio
  std::size_t trials = 0;
};

// The trials of the conditions for `model` (the model's explicit settings kept), in parallel.
// `duration_s` overrides the design's trial length when > 0 (the study's quick smoke version).
SanityVerdict check_sanity(const SanityDesign& design, const TrialSetup& model, std::shared_ptr<const LearnedGait> gait,
                           int threads, double duration_s = 0.0);

}  // namespace walker
