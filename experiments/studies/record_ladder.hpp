#pragma once
// The ladders of `walker records` (experiments/FAST_STUDIES.md). The records are specs,
// experiments/data/records/<id>.json (experiments/studies/record_spec.hpp reads them into RecordDefs):
//   highest_speed   the highest speed multiplier that walks 60 s (any thesis reflexes, hip included)
//   steepest_slope  the steepest slope climbed for 60 s (torso reflex on)
//   tightest_turn   the smallest turn radius of a 60 s walk (alpha + beta and gains optimised)
//   lowest_gravity  the lowest gravity that still walks 60 s (speed optimised per g)
// Each ladder record climbs its levels (speeds up, slopes up, gravities down) with
// search/level_ladder.hpp and stops after `patience` failing levels in a row. A level passes
// when the winner's final trial walks the whole final duration and, except for the turn, moves
// forward at least min_progress_mps x duration (a robot marking time or sliding back does not
// count); the turn passes with a fitted radius (|heading| > 1 rad) and an arc |heading| x radius
// at least as long. "Robust" levels also walk at >= 60 % of the check phases.
//   full: every level optimised with the whole budget, warm-started from the last passing winner.
//   fast: the carried gains probed first, then a budget/4 search, then the whole budget; before a
//         ladder stops on a level reached by a cheap step, the level below is refined with the
//         whole budget and the failing level retried; search evaluations stop below the incumbent.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/studies/gain_objective.hpp"
#include "experiments/studies/progress.hpp"
#include "experiments/studies/study_strategy.hpp"

namespace walker {

constexpr double kRecordRobustShare = 0.6;

struct RecordSettings {
  std::size_t budget = 160, finalists = 3, patience = 1;
  std::uint64_t seed = 1;
  int threads = 0;
  double search_duration_s = 30.0, final_duration_s = 60.0, min_progress_mps = 0.01;
  std::vector<double> check_phases = kCheckPhasesRad;
  bool quick = false;
  StudyStrategy strategy = StudyStrategy::fast;
};

// --quick: budget 6, 1 finalist, 3 s / 4 s trials, 2 check phases, no progress minimum.
RecordSettings quick_record_settings();

// One record as a ladder runs it (record_def() builds it from its spec and the model).
struct RecordDef {
  std::string id, title, unit, level_name;  // level_name: the condition value a level sets ("" = none)
  std::vector<double> levels;               // in the order they are climbed
  bool lower_is_better = false;             // gravity: lower levels are the record
  TrialSetup base;
  std::string space;
  ScoreGoal goal = ScoreGoal::walk;
  std::size_t budget_factor = 1;            // the single-level turn gets more
  nlohmann::ordered_json thesis;            // labelled as the thesis's
  std::string reflexes;
  int start_rank = 0;  // ladders expected to climb furthest start first (lower first): wall time only
};

struct RecordLevel {
  double level = std::numeric_limits<double>::quiet_NaN();  // NaN: no level (the turn)
  GainSearchSpec spec;
  GainSearchOutcome outcome;
  bool passes = false, robust = false;
  bool probed = false;  // fast strategy: the carried gains passed as they were (no optimisation)
  bool refined = false;  // fast: this passing level re-optimised with the whole budget before a stop
  // Fast: what ran at this level before this outcome and failed (the probe's trials, the
  // budget/4 search).
  std::size_t screen_evaluations = 0, screen_trials = 0;
};

struct RecordRun {
  std::vector<RecordLevel> levels;
  double wall_time_s = 0.0;
};

// The pass criterion above.
bool record_passes(const RecordDef& d, const GainSearchOutcome& o, const RecordSettings& st);

// One ladder (its levels in the order visited; under fast a refined level appears again).
RecordRun run_record(const RecordDef& d, const RecordSettings& st, const TrialContext& ctx, int threads,
                     Progress* progress);

// The ladders side by side, one per thread, spare threads to each ladder's optimiser; runs[i]
// belongs to defs[i]. Results do not depend on `threads`; only the wall time depends on the order
// they start in. Rethrows the first failure.
std::vector<RecordRun> run_records(const std::vector<RecordDef>& defs, const RecordSettings& st,
                                   const TrialContext& ctx, int threads, Progress* progress);

}  // namespace walker
