#pragma once
// The uncertain robot as an ensemble (issue 18). The design is a file
// (experiments/data/studies/ensemble.json): the uncertain parameters with their stated ranges, a
// fixed seed, the number of members, and the calibration weighting, all stated before a run.
//   members  N robots drawn once by a Latin hypercube (search/optimizer.hpp's maximin design)
//            over the parameters (log-uniform where the design says "log"; a list of values is
//            drawn as a discrete uniform); member k is named "e<kk>" and is the command's model
//            with its values set explicitly, so `walker run ... <its options>` reruns any trial;
//   tables   every row under every member, at the command's start phases: a row's walks-on
//            probability is the mean of the members' walks-on shares, with a 90 % Wilson
//            interval over the members; a finding's share is the share of members under which
//            it holds;
//   weights  each member's likelihood on the calibration tables (rows as Bernoulli outcomes
//            with the member's share clipped by a floor); the weighted prediction is scored on
//            the held-out tables by the Brier score and the log loss beside the deterministic
//            default, the unweighted ensemble and the base rate; and the posterior of each
//            parameter (weighted mean, 5/50/95 % weighted quantiles).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/spec/experiment_spec.hpp"
#include "experiments/spec/findings.hpp"
#include "experiments/studies/table_runner.hpp"

namespace walker {

struct UncertainParameter {
  std::string name;
  double lower = 0.0, upper = 0.0;
  bool log = false;
  std::vector<double> values;  // non-empty: a discrete set instead of a range
  std::string why;
};

struct EnsembleDesign {
  std::string path;
  nlohmann::json source;
  std::uint64_t seed = 1;
  std::size_t members = 16;
  std::size_t lhs_candidates = 16;
  int repeats = 3;
  std::vector<UncertainParameter> parameters;
  std::string weighting_text;
  double floor = 0.05;
  std::vector<std::string> calibration, heldout;
};

// Strict: an unknown key, an unknown or non-number setting, a range outside the setting's, a log
// range with lower <= 0 or lower >= upper is a ConfigError naming the file and key.
EnsembleDesign read_ensemble_design(const std::string& path);

struct EnsembleMember {
  std::string id;                                      // "e00", "e01", ...
  std::vector<std::pair<std::string, double>> values;  // in the design's order
  TrialSetup model(const TrialSetup& base) const;      // base with the values set explicitly
  std::string options() const;                         // "--contact_damping_Ns_m 812.3 ..."
  nlohmann::ordered_json to_json() const;
};

// n members from the design's seed; the same n and seed give the same members everywhere.
std::vector<EnsembleMember> draw_members(const EnsembleDesign& design, std::size_t n);

// One row over the members.
struct EnsembleRow {
  std::vector<double> shares;   // walks-on share over the start phases, per member
  double probability = 0.0;     // mean share
  double lower = 0.0, upper = 0.0;  // 90 % Wilson interval over the members
};

// Wilson's 90 % interval for a proportion p observed on n units.
std::pair<double, double> wilson_interval_90(double p, std::size_t n);

// Every row of every table over the members: tables[m] holds member m's tables by id.
std::map<std::string, std::vector<EnsembleRow>> ensemble_rows(const std::vector<TablesById>& member_tables);

// The members' weights on the calibration tables (log-likelihoods, normalised weights), and the
// scores of the predictions on the held-out rows.
struct EnsembleWeights {
  std::vector<double> log_likelihood, weight;
  int calibration_rows = 0;
  double base_rate = 0.0;  // share of walks-on rows among the calibration rows
};
EnsembleWeights calibration_weights(const std::vector<TablesById>& member_tables, const EnsembleDesign& design);

struct PredictionScore {
  int rows = 0;
  double brier = 0.0, log_loss = 0.0;
};
// y and p per row; p clipped to [floor, 1 - floor] for the log loss only.
PredictionScore score_predictions(const std::vector<double>& p, const std::vector<int>& y, double floor);

struct EnsembleRunOutput {
  std::vector<EnsembleMember> members;
  std::vector<TablesById> member_tables;  // by member, the tables as run (no context)
  std::size_t evaluated = 0, resumed = 0;
  double wall_time_s = 0.0;
};

// Runs the specs under every member (one checkpointed run per member in work_dir, named by the
// member; with options.resume what is done is skipped). options.model is the base every member
// starts from. The caller checks, before any trial, that work_dir holds no checkpoint unless it
// resumes.
EnsembleRunOutput run_ensemble(const std::vector<ExperimentSpec>& specs, const nlohmann::json& thesis_tables,
                               std::shared_ptr<const LearnedGait> gait, const TableRunOptions& options,
                               const std::vector<EnsembleMember>& members, const std::string& work_dir);

// The document <out>/ensemble.json: the design, the members, per table and row the probability,
// interval and shares, the findings' shares over the members, and (with the default's tables and
// when the calibration and held-out tables were run) the weighting, the scores and the posterior.
nlohmann::ordered_json ensemble_json(const EnsembleDesign& design, const EnsembleRunOutput& run,
                                     const std::vector<ExperimentSpec>& all_specs, const TablesById& default_tables);

// Adds each row's "ensemble" {walks_on_probability, interval_90, members_walk_on} to a table.
void annotate_table_with_ensemble(nlohmann::ordered_json& table, const std::vector<EnsembleRow>& rows,
                                  const std::vector<EnsembleMember>& members);

}  // namespace walker
