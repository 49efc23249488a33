#pragma once
// The kernel options the workbench uses (the physics study's choice) and the
// learned gait it loads once.
#include <memory>

#include "core/gait_file.hpp"
#include "sim/trial.hpp"

namespace walker {

TrialOptions default_trial_options();

// The committed gait file, read once per process (const, shared by all threads).
std::shared_ptr<const LearnedGait> load_gait(const std::string& path);

}  // namespace walker
