#pragma once
// Thesis-style trajectory figures (Fig. 13-19, 22-23, 26-29): desired and real joint
// angles from recorded trials, written as SVG.
#include <memory>
#include <string>
#include <vector>

#include "core/gait_file.hpp"
#include "sim/trial.hpp"

namespace walker {

// Runs the recorded trials (short, speed 1.1) and writes the figures into dir;
// returns their file names.
std::vector<std::string> write_trajectory_figures(std::shared_ptr<const LearnedGait> gait, const TrialSetup& model,
                                                  const std::string& dir, double seconds);

}  // namespace walker
