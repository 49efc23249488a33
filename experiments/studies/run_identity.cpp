#include "experiments/studies/run_identity.hpp"

#include "core/build_info.hpp"
#include "core/fingerprint.hpp"
#include "sim/hoap2_model.hpp"

namespace walker {

std::string build_identity() {
  return std::string(build_info::version) + "+" + build_info::git_commit + "/" + build_info::build_type;
}

std::string gait_fingerprint(const LearnedGait& gait) { return fingerprint_hex(gait_to_json_text(gait)); }

RunIdentity run_identity(const LearnedGait& gait, const std::vector<const TrialSetup*>& setups) {
  std::string jobs;
  for (const TrialSetup* s : setups) jobs += s->to_json(false).dump() + "\n";
  return {{"build", build_identity()},
          {"gait", gait_fingerprint(gait)},
          {"model", model_fingerprint(hoap2_model())},
          {"jobs", fingerprint_hex(jobs)}};
}

}  // namespace walker
