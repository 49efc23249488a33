#pragma once
// What a batch run's results depend on, part by part, for its checkpoint and its context
// block: the binary (version, commit, build type), the learned gait, the robot description,
// and the full setup of every job (model choices, physics profile, readings, scales...).
#include <string>
#include <vector>

#include "core/gait_file.hpp"
#include "search/checkpoint.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

// "0.1.0+4bfafcc12345/Release"
std::string build_identity();
std::string gait_fingerprint(const LearnedGait& gait);

// build, gait, model; plus "jobs" = the fingerprint of every setup's full JSON, in order; plus
// "walk_file" when a job plays the walk file (alpha_source file, cpg_start teacher).
// The fingerprint of the walk file's driven-DOF rows (what a trial that plays it reads).
std::string walk_file_fingerprint();

RunIdentity run_identity(const LearnedGait& gait, const std::vector<const TrialSetup*>& setups);

}  // namespace walker
