#include "experiments/studies/run_identity.hpp"

#include "core/build_info.hpp"
#include "core/fingerprint.hpp"
#include "core/number_format.hpp"
#include "core/walk_csv.hpp"
#include "core/walk_trajectory.hpp"
#include "sim/hoap2_model.hpp"

namespace walker {

std::string build_identity() {
  return std::string(build_info::version) + "+" + build_info::git_commit + "/" + build_info::build_type;
}

std::string gait_fingerprint(const LearnedGait& gait) { return fingerprint_hex(gait_to_json_text(gait)); }

RunIdentity run_identity(const LearnedGait& gait, const std::vector<const TrialSetup*>& setups) {
  std::string jobs;
  bool walk_file = false;  // a job plays the walk file (alpha_source file, cpg_start teacher)
  for (const TrialSetup* s : setups) {
    jobs += s->to_json(false).dump() + "\n";
    walk_file = walk_file || s->controller().alpha_kind != AlphaKind::cpg;
  }
  RunIdentity id = {{"build", build_identity()},
                    {"gait", gait_fingerprint(gait)},
                    {"model", model_fingerprint(hoap2_model())},
                    {"jobs", fingerprint_hex(jobs)}};
  if (walk_file) id["walk_file"] = walk_file_fingerprint();
  return id;
}

std::string walk_file_fingerprint() {
  const Trajectory& w = *load_walk_trajectory(default_walk_csv_path());
  std::string text;
  for (std::size_t i = 0; i < w.t_s.size(); ++i) {
    text += shortest_text(w.t_s[i]);
    for (double a : w.angle_rad[i]) text += "," + shortest_text(a);
    text += "\n";
  }
  return fingerprint_hex(text);
}

}  // namespace walker
