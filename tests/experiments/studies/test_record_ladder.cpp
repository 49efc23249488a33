// The records' ladders: the pass criterion, the fast ladder's probes and stages, and the same
// runs for any thread count (short trials: the --quick settings).
#include "experiments/studies/record_ladder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/gait_file.hpp"
#include "experiments/studies/record_spec.hpp"

namespace walker {
namespace {

RecordSettings quick(StudyStrategy s) {
  RecordSettings st;
  st.quick = true;
  st.budget = 6;
  st.finalists = 1;
  st.search_duration_s = 3.0;
  st.final_duration_s = 4.0;
  st.check_phases = {0.5};
  st.min_progress_mps = 0.0;
  st.strategy = s;
  return st;
}

// The four records of experiments/records, quick levels, default model.
std::vector<RecordDef> quick_defs() {
  return record_defs(load_record_specs(std::string(WALKER_SOURCE_DIR) + "/experiments/data/records"), true, TrialSetup{});
}

const RecordDef& def(const std::vector<RecordDef>& defs, const std::string& id) {
  for (const RecordDef& d : defs)
    if (d.id == id) return d;
  throw std::runtime_error("no record " + id);
}

TEST(RecordLadder, PassCriterion) {
  const RecordSettings st = quick(StudyStrategy::fast);
  const std::vector<RecordDef> defs = quick_defs();
  GainSearchOutcome o;
  ConditionOutcome c;
  c.resolved.set("duration_s", 60.0);
  c.final_trial.status = TrialStatus::walking;
  c.final_trial.distance_m = 1.0;
  o.per_condition = {c};
  o.final_walks = true;
  RecordSettings strict = st;
  strict.min_progress_mps = 0.01;
  EXPECT_TRUE(record_passes(def(defs, "highest_speed"), o, strict));
  o.per_condition[0].final_trial.distance_m = 0.5;  // < 0.01 m/s x 60 s
  EXPECT_FALSE(record_passes(def(defs, "highest_speed"), o, strict));
  // The turn needs a fitted radius and an arc |heading| x radius of at least 0.6 m.
  o.per_condition[0].final_trial.turn_radius_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(record_passes(def(defs, "tightest_turn"), o, strict));
  o.per_condition[0].final_trial.turn_radius_m = 0.3;
  o.per_condition[0].final_trial.heading_change_rad = 3.0;
  EXPECT_TRUE(record_passes(def(defs, "tightest_turn"), o, strict));
  o.final_walks = false;
  EXPECT_FALSE(record_passes(def(defs, "tightest_turn"), o, strict));
}

TEST(RecordLadder, FastLaddersProbeAndAreThreadIndependent) {
  TrialContext ctx{load_gait(default_gait_path())};
  const RecordSettings fast = quick(StudyStrategy::fast);
  std::vector<RecordDef> defs = quick_defs();
  defs = {def(defs, "lowest_gravity"), def(defs, "highest_speed")};
  const std::vector<RecordRun> one = run_records(defs, fast, ctx, 1, nullptr);
  const std::vector<RecordRun> two = run_records(defs, fast, ctx, 2, nullptr);
  ASSERT_EQ(one.size(), 2u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].levels.size(), two[i].levels.size());
    for (std::size_t k = 0; k < one[i].levels.size(); ++k) {
      const RecordLevel &a = one[i].levels[k], &b = two[i].levels[k];
      EXPECT_EQ(a.level, b.level);
      EXPECT_EQ(a.passes, b.passes);
      EXPECT_EQ(a.outcome.best, b.outcome.best);
      EXPECT_EQ(a.outcome.best_final_score, b.outcome.best_final_score);
      // A probe that passes runs no search; the first level starts from the base setup's gains.
      if (a.probed) {
        EXPECT_EQ(a.outcome.optimization.evaluations, 0u);
      } else {
        EXPECT_FALSE(a.spec.optimizer.initial_points.empty());
        EXPECT_LE(a.outcome.optimization.evaluations, 6u);
      }
    }
  }
  // Full: every level is searched, the first without a warm start.
  const std::vector<RecordRun> full = run_records(defs, quick(StudyStrategy::full), ctx, 2, nullptr);
  for (const RecordRun& r : full) {
    ASSERT_FALSE(r.levels.empty());
    EXPECT_TRUE(r.levels[0].spec.optimizer.initial_points.empty());
    for (const RecordLevel& L : r.levels) EXPECT_FALSE(L.probed);
  }
}

}  // namespace
}  // namespace walker
