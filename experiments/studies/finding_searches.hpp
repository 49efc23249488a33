#pragma once
// The thesis's findings with gains tuned for this robot (issue 18). Each finding is a claim about
// gains; the design file (experiments/data/studies/finding_searches.json) states it as searches:
// which reflexes and condition, a search space, and the outcome that makes the claim hold:
//   walks_on  the search's winner walks the whole final trial at every check phase;
//   falls     even the winner falls at some check phase (no gains in the space walk on);
//   longer    the winner's median walk time over the check phases beats the reference's (the same
//             condition with the named reflexes off) at the same phases.
// A finding holds when all its searches' outcomes do; a finding that is not about gains says why
// it is not searched. Each search is one gain search (gain_objective.hpp: LHS + Subplex on the
// graded walk score at start phase 0, finalists re-run, the winner re-evaluated at the check
// phases), run on each model it is given (the default model, the ensemble's most likely robots);
// the winner's setup is written as a ready `walker run --config`.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gait_file.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

struct FindingSearch {
  std::string id;
  nlohmann::json base;  // setup sections, as a spec's base
  std::string space;
  std::string outcome;  // walks_on | falls | longer
  std::vector<std::string> reference_off;  // longer: reflexes switched off for the reference
};

struct FindingSearchSet {
  std::string finding;
  std::string not_searched;  // why, when the finding is not about gains
  std::string fixed_part;    // a part of the claim kept from the thesis-gain table
  std::vector<FindingSearch> searches;
};

struct FindingSearchDesign {
  std::string path;
  nlohmann::json source;
  int budget = 40, finalists = 2, seed = 1;
  double search_duration_s = 30.0, final_duration_s = 60.0;
  std::vector<double> check_phases_rad;
  std::vector<FindingSearchSet> findings;
};

// Strict; `finding_ids` are the ids the specs declare (an unknown one is a ConfigError), every
// search's space is parsed and its base read before any trial.
FindingSearchDesign read_finding_search_design(const std::string& path, const std::vector<std::string>& finding_ids);

struct SearchModel {
  std::string name;     // "default", or an ensemble member's id
  std::string options;  // how to get it from the default model ("" for the default)
  TrialSetup model;
};

struct FindingSearchOptions {
  int threads = 0;
  bool quick = false;  // budget 4, 3 s searches, 4 s finals, 2 check phases: a smoke test
  int budget = 0;      // > 0: overrides the design's
};

// Runs every search on every model; the document written as <out>/finding_searches.json.
nlohmann::ordered_json run_finding_searches(const FindingSearchDesign& design, const std::vector<SearchModel>& models,
                                            std::shared_ptr<const LearnedGait> gait, const FindingSearchOptions& options);

// `walker findings`: the searches on the default model and on the ensemble's most likely robots
// (read from an ensemble.json that walker reproduce --ensemble wrote), into <out>/finding_searches.json.
struct FindingSearchRequest {
  std::string design_path = "experiments/data/studies/finding_searches.json";
  std::string specs_dir = "experiments/data/specs";
  std::string tables_path = "experiments/data/reference/thesis_tables.json";
  std::string gait_path = "core/data/hoap2_gait.json";
  std::string ensemble_path = "results/ensemble/ensemble.json";
  int members = 2;  // the most likely robots searched besides the default (0 = the default alone)
  std::string out_dir = "results";
  bool force = false;  // replace the finding_searches.json of an earlier run
  FindingSearchOptions options;
  std::string command;
};

nlohmann::ordered_json run_finding_search_study(const FindingSearchRequest& request);

}  // namespace walker
