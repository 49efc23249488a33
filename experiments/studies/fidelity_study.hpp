#pragma once
// The fidelity study (issue 10): which model -- the readings of the thesis, the physics profile,
// the uncertain physical parameters -- reproduces the thesis, chosen honestly.
//
// The design is a file (experiments/data/studies/fidelity.json):
//   A. screening: every combination of the readings named in "screening" (a sweep node) and the
//      baseline (today's defaults), on the calibration tables (thesis 2.5-3.5);
//   B. refinement: around the "top" models of A, one setting at a time ("one_at_a_time"), on the
//      calibration tables;
//   the choice: the best model of A and B by the criterion stated in the file, computed on the
//      calibration tables only;
//   C. judgement: the held-out tables (thesis section 4) for the chosen model, the baseline and
//      the next best ("heldout_models");
//   D. sensitivity: around the chosen model, one reading at a time, on every table but the listed
//      exclusions: which choice moves which finding.
// Every stage runs as one parallel, checkpointed job list (a killed study resumes with --resume);
// results are bit-identical whatever the thread count. The outcome, results/fidelity.json, holds
// per model and per table the compact rows the scores and findings come from.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/spec/findings.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

struct FidelityRequest {
  std::string study_path = "experiments/data/studies/fidelity.json";
  std::string specs_dir = "experiments/data/specs";
  std::string tables_path = "experiments/data/reference/thesis_tables.json";
  std::string gait_path = "core/data/hoap2_gait.json";
  std::string out_dir = "results";
  int threads = 0;
  bool quick = false;   // a smoke version: two screening models, one refinement, 3-4 s trials
  bool resume = false;
  bool force = false;
  std::string command;
};

// The scores of one model on one group of tables.
struct GroupScore {
  bool run = false;
  int rows_compared = 0, rows_agree = 0;         // walks on vs falls, against the thesis
  int thesis_walks_on = 0, ours_walk_on_of_those = 0;
  int fragile_rows = 0;                          // 0 < walks-on share <= 1/2
  int findings = 0, findings_held = 0;
  double rank_correlation_mean = 0.0;            // over the group's tables with one
  double agreement() const { return rows_compared ? static_cast<double>(rows_agree) / rows_compared : 0.0; }
  double walks_on_share() const {
    return thesis_walks_on ? static_cast<double>(ours_walk_on_of_those) / thesis_walks_on : 0.0;
  }
  double findings_share() const { return findings ? static_cast<double>(findings_held) / findings : 0.0; }
};

// Scores of the tables of one model: by the study's calibration and held-out lists, and the
// findings of the specs (a finding belongs to the group of the spec that declares it).
struct ModelScores {
  GroupScore calibration, heldout;
  std::vector<Finding> findings;
};

ModelScores score_model(const TablesById& tables, const std::vector<struct ExperimentSpec>& specs,
                        const std::vector<std::string>& calibration, const std::vector<std::string>& heldout);

// S_cal of the criterion: agreement_weight x agreement + walks_on_weight x the share of the
// thesis's walks-on rows that walk on + findings_weight x findings share.
double criterion_score(const GroupScore& calibration, double agreement_weight, double walks_on_weight,
                       double findings_weight);

// Runs the study and writes <out>/fidelity.json; returns it.
nlohmann::ordered_json run_fidelity_study(const FidelityRequest& request);

}  // namespace walker
