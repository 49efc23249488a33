#pragma once
// The graded score of a trial, the gain objective built on it, and one gain search
// (optimise, re-run the finalists at full length, re-evaluate the winner at other
// start phases). `walker optimize`, `walker scaling-laws` and `walker records` share it.
//
// Why graded: walk time alone is flat wherever every gain set walks the whole trial
// (all score 1), and nearly flat where they all fall when the staged CPG start brings
// in the steps (t = 2.5-5 s). So the score adds small, bounded secondary terms.
//
// The score of one trial (T = condition.duration_s):
//   S = walk_time_s / T                                      survival, in [0, 1]
//   P = clamp(forward distance / (T * v_ref_mps), 0, 1)      progress (forward = +x,
//       or -x when the condition walks backwards); v_ref_mps = 0.2 (speed 1.0 walks 0.08)
//   R = 1 / (1 + (tilt_rms / tilt_ref_rad)^2)                regularity, in (0, 1];
//       tilt_rms = sqrt(roll_rms^2 + pitch_rms^2), tilt_ref_rad = 0.05
//   goal "walk":        score = S + w_distance * P + w_regularity * S * R
//   goal "tight_turn":  score = S + w_regularity * S * R + [walked all of T] * w_turn * r_ref/(r_ref + radius)
//       (radius = the circle fitted to the torso path, only when it is finite; r_ref = 0.5 m)
//   A diverged trial (physics blew up) scores 0.
// Defaults w_distance = w_regularity = 0.05, w_turn = 0.5, so a "walk" score lies in
// [0, 1.1], a "tight_turn" score in [0, 1.55]. R is weighted by S so that a trial that
// fell early (and barely moved) cannot earn it. With the other terms equal a longer walk
// always scores higher; a fall is outranked by any trial that walks more than
// (w_distance + w_regularity) * T = 0.1 T longer (6 s of 60), so the secondary terms only
// rank walks of similar length: the distance is the tie-breaker among full walks.
// Over K conditions the scores are aggregated by their mean (or min).
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gait_file.hpp"
#include "sim/trial_setup.hpp"
#include "search/evaluator.hpp"
#include "search/multi_condition.hpp"
#include "search/optimizer.hpp"
#include "search/parameter_space.hpp"
#include "sim/trial.hpp"

namespace walker {

// The three gains of the thesis's speed experiments and their search ranges (optimize's
// default space, the scaling laws' space).
inline constexpr const char* kThreeGainSpace = "B_ankle:0.001:3:log,B_knee:10:1000:log,B_ankle_bis:0.01:3:log";

// The start phases at which an optimum is re-evaluated (optimize, records, scaling-laws).
inline const std::vector<double> kCheckPhasesRad = {0.5, 1.5, 2.5, 3.5, 4.5};


enum class ScoreGoal { walk, tight_turn };
std::string to_string(ScoreGoal g);               // "walk" | "tight_turn"
ScoreGoal score_goal_from_string(const std::string& s);  // throws std::invalid_argument

struct ScoreWeights {
  double distance = 0.05;      // w_distance
  double regularity = 0.05;    // w_regularity
  double turn = 0.5;           // w_turn (goal tight_turn)
  double v_ref_mps = 0.2;
  double tilt_ref_rad = 0.05;
  double turn_ref_m = 0.5;     // r_ref
};

struct ScoreSettings {
  ScoreGoal goal = ScoreGoal::walk;
  ScoreWeights weights;
};

struct ScoreParts {
  double survival = 0.0;    // S
  double progress = 0.0;    // P
  double regularity = 0.0;  // R
  double turn = 0.0;        // r_ref/(r_ref + radius) when it counts, else 0
  double score = 0.0;
};

ScoreParts score_parts(const TrialResult& r, const Condition& c, const ScoreSettings& s = {});
inline double gain_score(const TrialResult& r, const Condition& c, const ScoreSettings& s = {}) {
  return score_parts(r, c, s).score;
}

// The highest score one trial can reach under `s` (walk: 1 + w_distance + w_regularity;
// tight_turn: 1 + w_regularity + w_turn); every score is >= 0. The bounds of the early stop.
double max_gain_score(const ScoreSettings& s);

// The formula above as one line, for --help and result files.
std::string score_formula(const ScoreSettings& s);
nlohmann::ordered_json to_json(const ScoreSettings& s);

// Names a search dimension may have: every number setting of the trial registry except
// duration_s (the search sets it). Returns its allowed range (the setting's).
bool is_searchable_name(const std::string& name, double* min_value = nullptr, double* max_value = nullptr);

// "B_ankle:0.001:3:log,B_knee:10:1000:log" -> dimensions (scale optional, default linear).
// Throws std::invalid_argument naming the offending item: bad syntax, an unknown name,
// bounds outside the name's range, lower >= upper, log with lower <= 0, a duplicate.
ParameterSpace parse_search_space(const std::string& text);

// "1.2,1.25" -> {1.2, 1.25} (decimal numbers, core/number_format.hpp); throws std::invalid_argument
// naming the bad item: not a number, or a value given twice.
std::vector<double> parse_number_list(const std::string& text);

// Everything a trial needs besides the setup; shared read-only by all threads.
struct TrialContext {
  std::shared_ptr<const LearnedGait> gait;
};

// A setup with the named values applied (apply_value; throws std::invalid_argument).
TrialSetup setup_with(const TrialSetup& base, const ParamRow& values);

// One trial per row: the row's values (gains, condition values) are applied to `base`,
// the trial is run and scored. Status the trial's: "walking" (the whole duration), "fell" or
// "diverged"; detail = {walk_time_s, distance_m, tilt_rms_rad, turn_radius_m, fall_cause}.
EvaluateFn make_trial_objective(TrialSetup base, ScoreSettings score, TrialContext context);

// The gain objective: make_trial_objective over every condition row (condition values
// only), in parallel, aggregated by mean or min (search/multi_condition.hpp).
EvaluateFn make_gain_objective(const TrialSetup& base, const std::vector<ParamRow>& conditions,
                               const ScoreSettings& score, Aggregate aggregate, const TrialContext& context,
                               int threads);

// The cartesian product of value lists, in the order given (the last varies fastest);
// names with an empty list are skipped; no lists -> one empty row.
std::vector<ParamRow> condition_product(const std::vector<std::pair<std::string, std::vector<double>>>& lists);

// --- One gain search. --------------------------------------------------------------
struct GainSearchSpec {
  TrialSetup base;                  // switches, variants, fixed gains, base condition
  std::vector<ParamRow> conditions; // condition values on top of base; at least one (may be empty)
  ParameterSpace space;
  ScoreSettings score;
  Aggregate aggregate = Aggregate::mean;
  double search_duration_s = 30.0;  // trials during the search (cheaper)...
  double final_duration_s = 60.0;   // ...and when the finalists are re-run
  std::size_t finalists = 3;        // best distinct search points re-run at final_duration_s
  std::vector<double> check_phases_rad = kCheckPhasesRad;  // re-evaluation start phases,
                                    // replacing each condition's own (conditions that differ only in
                                    // start phase are re-evaluated once)
  OptimizerOptions optimizer;       // budget, seed, threads, initial_points, ...
  // Search evaluations over several conditions stop once the remaining conditions, all at
  // max_gain_score, could not lift the mean (min) to the incumbent (search/optimizer.hpp,
  // make_bounded_multi_condition_objective); they are kept as "stopped" with a lower bound.
  bool early_stop = false;
  // Progress: called with the number of trials just finished, in every stage (the search's, the
  // finalists', the re-evaluation's), from any thread; planned_trials() is their total.
  std::function<void(std::size_t trials)> on_trials;
};

// The trials a gain search runs at most: budget x conditions, finalists x conditions, check phases
// x condition groups. Fewer run when an evaluation stops early or fewer points are distinct;
// run_gain_search reports those as finished too, so that the count ends at this total.
std::size_t planned_trials(const GainSearchSpec& spec);

struct ConditionOutcome {
  ParamRow condition;
  ParamRow check_condition;            // `condition` without its start phase
  // The check phases run once per group of conditions that differ only in start phase:
  // the group's first condition holds them, the others none.
  TrialSetup resolved;                 // the setup the final trial ran (final duration)
  TrialResult final_trial;
  double final_score = 0.0;
  std::vector<TrialResult> phase_trials;  // one per check phase
  std::vector<double> phase_scores;
};

struct Finalist {
  ParamRow params;
  std::size_t history_index = 0;
  double search_score = 0.0;
  double final_score = 0.0;            // aggregated over the conditions at final duration
  std::vector<TrialResult> final_trials;
};

struct GainSearchOutcome {
  OptimizationResult optimization;
  std::vector<Finalist> finalists;     // in search-score order
  std::size_t winner = 0;              // index into finalists: highest final score (ties: earliest)
  ParamRow best;                       // finalists[winner].params
  TrialSetup best_setup;               // base with `best` applied, at the final duration
  double best_search_score = 0.0;
  double best_final_score = 0.0;
  std::vector<ConditionOutcome> per_condition;
  bool final_walks = false;            // every condition's final trial walked the whole duration
  std::size_t phase_walks = 0, phase_trial_count = 0;
  double phase_walk_share() const {
    return phase_trial_count ? static_cast<double>(phase_walks) / static_cast<double>(phase_trial_count) : 0.0;
  }
  std::size_t trials_run = 0;          // search + finalists + re-evaluation
  double wall_time_s = 0.0;
};

// Throws std::invalid_argument for a bad spec (e.g. a name both searched and in a condition).
GainSearchOutcome run_gain_search(const GainSearchSpec& spec, const TrialContext& context);

// No search: the given points (at least one, in that order) are the finalists, run at the
// final duration; the best is re-evaluated at the check phases as in run_gain_search, unless
// `check_only_if_walks` and its final trials did not all walk the whole duration (then no
// check trials are run and the share is 0). optimization stays empty (0 evaluations).
// Used to try a carried-over gain set before optimising (experiments/studies/record_ladder.hpp).
GainSearchOutcome evaluate_candidates(const GainSearchSpec& spec, const std::vector<ParamRow>& candidates,
                                      const TrialContext& context, bool check_only_if_walks = false);

// A TrialResult through the MPI layer and back, exactly (no recording): its status, fall
// cause, counts and every measure the kernel fills (sim/measure_registry.hpp).
nlohmann::json trial_to_wire(const TrialResult& r);
TrialResult trial_from_wire(const nlohmann::json& j);

// Runs the setups (in parallel, `threads`, 0 = all) and returns their results in order;
// on_done(n), if given, hears of finished trials (from any thread).
std::vector<TrialResult> run_trials(const std::vector<TrialSetup>& setups, const TrialContext& context, int threads,
                                    const std::function<void(std::size_t)>& on_done = {});

// {space, conditions, base, objective, optimizer, finalists, best, reevaluation[, history]};
// best holds the winner's params, scores and per_condition[i] {condition, setup (the setup its
// final trial ran), score, trial}.
// The history has one compact row per evaluation: index, phase, local_start, params, score,
// status, walk_time_s (one per condition).
nlohmann::ordered_json to_json(const GainSearchOutcome& outcome, const GainSearchSpec& spec, bool with_history);
nlohmann::ordered_json history_json(const OptimizationResult& r);

// Compact trial summary: status, walk_time_s, distance_m, turn_radius_m, tilt RMS.
nlohmann::ordered_json trial_summary(const TrialResult& r);

}  // namespace walker
