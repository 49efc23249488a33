#include "experiments/trial_options.hpp"

namespace walker {

TrialOptions default_trial_options() { return TrialOptions{}; }

std::shared_ptr<const LearnedGait> load_gait(const std::string& path) {
  return std::make_shared<const LearnedGait>(read_gait_file(path));
}

}  // namespace walker
