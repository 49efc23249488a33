// The graded gain objective: longer walks score higher, distance breaks ties among full
// walks, the score is bounded; the search space parser names bad items; one short gain
// search is deterministic whatever the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "experiments/studies/gain_objective.hpp"
#include "core/gait_file.hpp"
#include "sim/measure_registry.hpp"

namespace walker {
namespace {

Condition condition(double duration_s = 60.0) {
  Condition c;
  c.duration_s = duration_s;
  return c;
}

TrialResult trial(double walk_time_s, double distance_m, double tilt_rad = 0.04, bool walked = false) {
  TrialResult r;
  r.status = walked ? TrialStatus::walking : TrialStatus::fell;
  r.walk_time_s = walk_time_s;
  r.distance_m = distance_m;
  r.tilt_roll_rms_rad = tilt_rad;
  r.tilt_pitch_rms_rad = tilt_rad / 2;
  r.turn_radius_m = std::numeric_limits<double>::quiet_NaN();
  return r;
}

TEST(GainObjective, LongerWalkScoresHigher) {
  const Condition c = condition();
  double last = -1.0;
  for (double t : {0.0, 2.5, 3.0, 4.9, 10.0, 30.0, 59.9}) {
    const double s = gain_score(trial(t, 0.1), c);
    EXPECT_GT(s, last) << t;
    last = s;
  }
  EXPECT_GT(gain_score(trial(60.0, 0.1, 0.04, true), c), last);
  // Survival dominates: a fall 0.1 T shorter loses even with the best secondary terms.
  EXPECT_GT(gain_score(trial(60.0, 0.0, 10.0, true), c), gain_score(trial(53.9, 1e6, 0.0), c));
}

TEST(GainObjective, DistanceBreaksTiesAmongFullWalks) {
  const Condition c = condition();
  const double a = gain_score(trial(60.0, 4.0, 0.04, true), c);
  const double b = gain_score(trial(60.0, 5.0, 0.04, true), c);
  EXPECT_GT(b, a);
  EXPECT_GT(a, 1.0);  // a full walk scores above any fall's survival term
  // Steadier (less tilt) wins at equal distance.
  EXPECT_GT(gain_score(trial(60.0, 4.0, 0.02, true), c), gain_score(trial(60.0, 4.0, 0.08, true), c));
  // Backwards walking counts distance along -x as forward.
  Condition back = c;
  back.backwards = true;
  EXPECT_GT(gain_score(trial(60.0, -5.0, 0.04, true), back), gain_score(trial(60.0, -4.0, 0.04, true), back));
  EXPECT_EQ(score_parts(trial(60.0, 5.0, 0.04, true), back).progress, 0.0);
}

TEST(GainObjective, BoundedAndFinite) {
  const ScoreSettings walk, turn{ScoreGoal::tight_turn, {}};
  const double walk_max = 1.0 + walk.weights.distance + walk.weights.regularity;
  const double turn_max = 1.0 + turn.weights.regularity + turn.weights.turn;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double t : {0.0, 30.0, 60.0, 1e9, nan})
    for (double d : {-1e9, 0.0, 3.0, 1e9, nan})
      for (double tilt : {0.0, 0.05, 1e3, nan}) {
        TrialResult r = trial(t, d, tilt, t >= 60.0);
        r.turn_radius_m = 1e-9;
        for (const ScoreSettings* s : {&walk, &turn}) {
          const double v = gain_score(r, condition(), *s);
          EXPECT_TRUE(std::isfinite(v));
          EXPECT_GE(v, 0.0);
          EXPECT_LE(v, s == &walk ? walk_max : turn_max);
        }
      }
  TrialResult diverged = trial(60.0, 5.0, 0.01, true);
  diverged.status = TrialStatus::diverged;
  EXPECT_EQ(gain_score(diverged, condition()), 0.0);
}

TEST(GainObjective, TightTurnRanksRadiusOnlyForFullWalks) {
  const ScoreSettings turn{ScoreGoal::tight_turn, {}};
  TrialResult wide = trial(60.0, 0.5, 0.04, true), tight = wide, fall = trial(50.0, 0.5, 0.04);
  wide.turn_radius_m = 1.2;
  tight.turn_radius_m = 0.6;
  fall.turn_radius_m = 0.3;
  EXPECT_GT(gain_score(tight, condition(), turn), gain_score(wide, condition(), turn));
  EXPECT_GT(gain_score(wide, condition(), turn), gain_score(fall, condition(), turn));
  EXPECT_EQ(score_parts(fall, condition(), turn).turn, 0.0);
  TrialResult straight = wide;
  straight.turn_radius_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_GT(gain_score(wide, condition(), turn), gain_score(straight, condition(), turn));
}

TEST(GainObjective, SearchSpaceParsing) {
  const ParameterSpace s = parse_search_space("B_ankle:0.001:3:log,B_knee:10:1000:log,speed:0.8:1.3");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.dimensions()[0].scale, Scale::log);
  EXPECT_EQ(s.dimensions()[2].scale, Scale::linear);
  EXPECT_DOUBLE_EQ(s.dimensions()[1].upper, 1000.0);
  EXPECT_EQ(parse_search_space("alpha_plus_beta_rad:0.02:0.8").size(), 1u);
  auto message = [](const std::string& text) {
    try {
      parse_search_space(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("B_ankle:0.001").find("'B_ankle:0.001'"), std::string::npos);
  EXPECT_NE(message("B_ankle:0.001:3,B_fake:1:2").find("B_fake"), std::string::npos);
  EXPECT_NE(message("B_ankle:0:3:log").find("log"), std::string::npos);
  EXPECT_NE(message("B_ankle:3:1").find("below"), std::string::npos);
  EXPECT_NE(message("B_ankle:0.1:50").find("allowed range"), std::string::npos);  // spec max 10
  EXPECT_NE(message("B_ankle:0.1:1,B_ankle:0.2:2").find("twice"), std::string::npos);
  EXPECT_NE(message("B_ankle:0.1:1:cubic").find("cubic"), std::string::npos);
  EXPECT_NE(message("duration_s:1:5").find("duration_s"), std::string::npos);  // set by the search itself
  EXPECT_NE(message("sensor_delay_steps:0:2").find("sensor_delay_steps"), std::string::npos);  // whole numbers
  EXPECT_NE(message("").find("empty"), std::string::npos);
}

TEST(GainObjective, ConditionProductOrder) {
  const auto rows = condition_product({{"speed", {1.2, 1.25}}, {"slope_deg", {}}, {"start_phase_rad", {0.0, 1.0}}});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].at("speed"), 1.2);
  EXPECT_EQ(rows[1].at("start_phase_rad"), 1.0);
  EXPECT_EQ(rows[2].at("speed"), 1.25);
  EXPECT_FALSE(rows[0].contains("slope_deg"));
  EXPECT_EQ(condition_product({}).size(), 1u);
}

std::shared_ptr<const LearnedGait> gait() {
  static const auto g = load_gait(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  return g;
}

TEST(GainObjective, TrialObjectiveRunsAndScoresARealTrial) {
  TrialContext ctx{gait()};
  TrialSetup base;
  base.set("speed", 1.0);
  base.set("duration_s", 1.0);
  const EvaluateFn f = make_trial_objective(base, ScoreSettings{}, ctx);
  ParamRow row;
  row.values = {{"ankle", 1.0}, {"B_ankle", 0.1}};
  const Evaluation e = f(row, 0);
  EXPECT_EQ(e.status, "walking");  // the open-loop gait stands the first second
  EXPECT_GT(e.score, 1.0);
  EXPECT_DOUBLE_EQ(e.detail.at("walk_time_s").get<double>(), 1.0);
  ParamRow bad;
  bad.values = {{"no_such_gain", 1.0}};
  EXPECT_THROW(f(bad, 1), std::invalid_argument);
}

TEST(GainObjective, GainSearchIsDeterministicAcrossThreadCounts) {
  TrialContext ctx{gait()};
  GainSearchSpec spec;
  spec.base.set("ankle", 1.0);
  spec.base.set("knee", 1.0);
  spec.base.set("speed", 1.2);
  spec.conditions = condition_product({{"start_phase_rad", {0.0, 1.0}}});
  spec.space = parse_search_space("B_ankle:0.01:3:log,B_knee:10:1000:log");
  spec.search_duration_s = 3.0;
  spec.final_duration_s = 3.5;
  spec.finalists = 2;
  spec.check_phases_rad = {0.5, 2.5};
  spec.optimizer.budget = 6;
  spec.optimizer.seed = 3;
  spec.optimizer.threads = 1;
  const GainSearchOutcome a = run_gain_search(spec, ctx);
  spec.optimizer.threads = 2;
  const GainSearchOutcome b = run_gain_search(spec, ctx);
  ASSERT_EQ(a.optimization.history.size(), b.optimization.history.size());
  EXPECT_LE(a.optimization.evaluations, 6u);
  EXPECT_EQ(history_json(a.optimization).dump(), history_json(b.optimization).dump());
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_final_score, b.best_final_score);
  EXPECT_EQ(a.finalists.size(), 2u);
  EXPECT_NE(a.finalists[0].params, a.finalists[1].params);
  // The two conditions differ only in start phase: one set of check phases, held by the first.
  EXPECT_EQ(a.phase_trial_count, 2u);
  ASSERT_EQ(a.per_condition.size(), 2u);
  EXPECT_EQ(a.per_condition[0].phase_trials.size(), 2u);
  EXPECT_TRUE(a.per_condition[1].phase_trials.empty());
  EXPECT_DOUBLE_EQ(a.per_condition[1].resolved.number("start_phase_rad"), 1.0);
  EXPECT_DOUBLE_EQ(a.per_condition[0].resolved.number("duration_s"), 3.5);
  spec.space.check_row(a.best);
  // A name both searched and set by a condition is refused.
  spec.conditions = condition_product({{"speed", {1.2}}});
  spec.space = parse_search_space("speed:1:1.3");
  EXPECT_THROW(run_gain_search(spec, ctx), std::invalid_argument);
}

TEST(GainObjective, EarlyStopIsDeterministicAndRunsFewerTrials) {
  TrialContext ctx{gait()};
  GainSearchSpec spec;
  spec.base.set("ankle", 1.0);
  spec.base.set("knee", 1.0);
  spec.base.set("speed", 1.2);
  spec.conditions = condition_product({{"start_phase_rad", {0.0, 1.0, 2.0}}});
  spec.space = parse_search_space("B_ankle:0.01:3:log,B_knee:10:1000:log");
  spec.search_duration_s = 4.0;
  spec.final_duration_s = 4.0;
  spec.finalists = 1;
  spec.check_phases_rad = {0.5};
  spec.optimizer.budget = 8;
  spec.optimizer.seed = 3;
  spec.optimizer.threads = 1;
  const GainSearchOutcome full = run_gain_search(spec, ctx);
  spec.early_stop = true;
  const GainSearchOutcome a = run_gain_search(spec, ctx);
  spec.optimizer.threads = 2;
  const GainSearchOutcome b = run_gain_search(spec, ctx);
  EXPECT_EQ(history_json(a.optimization).dump(), history_json(b.optimization).dump());
  EXPECT_EQ(a.best, b.best);
  EXPECT_LE(a.trials_run, full.trials_run);
  // Every evaluation not stopped is the full search's evaluation of the same point.
  for (const HistoryEntry& h : a.optimization.history) {
    if (is_stopped(h.status)) {
      EXPECT_LT(h.score, max_gain_score(spec.score));
      continue;
    }
    for (const HistoryEntry& g : full.optimization.history)
      if (g.params == h.params) {
        EXPECT_EQ(g.score, h.score);
      }
  }
  EXPECT_DOUBLE_EQ(max_gain_score(ScoreSettings{}), 1.1);
  EXPECT_DOUBLE_EQ(max_gain_score(ScoreSettings{ScoreGoal::tight_turn, {}}), 1.55);
}

TEST(GainObjective, EvaluateCandidatesRunsTheFinalStepsOnly) {
  TrialContext ctx{gait()};
  GainSearchSpec spec;
  spec.base.set("ankle", 1.0);
  spec.base.set("speed", 1.0);
  spec.conditions = {ParamRow{}};
  spec.space = parse_search_space("B_ankle:0.01:3:log");
  spec.final_duration_s = 1.0;
  spec.check_phases_rad = {0.5, 2.5};
  ParamRow p;
  p.values = {{"B_ankle", 0.1}};
  const GainSearchOutcome o = evaluate_candidates(spec, {p}, ctx, true);
  EXPECT_EQ(o.optimization.evaluations, 0u);
  ASSERT_EQ(o.finalists.size(), 1u);
  EXPECT_EQ(o.best, p);
  EXPECT_TRUE(o.final_walks);  // the first second stands
  EXPECT_EQ(o.phase_trial_count, 2u);
  EXPECT_EQ(o.trials_run, 3u);
  EXPECT_DOUBLE_EQ(o.per_condition[0].resolved.number("duration_s"), 1.0);
  // A candidate whose final trial falls: no check trials with check_only_if_walks.
  spec.final_duration_s = 30.0;
  spec.base.set("speed", 2.0);
  const GainSearchOutcome f = evaluate_candidates(spec, {p}, ctx, true);
  if (!f.final_walks) {
    EXPECT_EQ(f.phase_trial_count, 0u);
  }
  ParamRow outside;
  outside.values = {{"B_ankle", 30.0}};
  EXPECT_THROW(evaluate_candidates(spec, {outside}, ctx), std::invalid_argument);
  EXPECT_THROW(evaluate_candidates(spec, {}, ctx), std::invalid_argument);
}

TEST(GainObjective, TheWireCarriesEveryMeasureExactly) {
  // Under MPI a trial's result crosses as JSON: every field measure of the registry, bit for bit
  // (a NaN too), and nothing else is lost.
  TrialResult r;
  r.status = TrialStatus::fell;
  r.fall_cause = "tilted";
  r.steps_taken = 7;
  r.physics_steps = 1234;
  double v = 0.1;
  for (const Measure& m : measure_registry())
    if (m.field) r.*m.field = (v = v * 3.3 + 1.0 / 3.0);
  r.turn_radius_m = std::nan("");
  const nlohmann::json wire = trial_to_wire(r);
  const TrialResult back = trial_from_wire(nlohmann::json::parse(wire.dump()));
  EXPECT_EQ(back.status, r.status);
  EXPECT_EQ(back.fall_cause, r.fall_cause);
  EXPECT_EQ(back.steps_taken, 7);
  EXPECT_EQ(back.physics_steps, 1234);
  for (const Measure& m : measure_registry()) {
    if (!m.field) continue;
    EXPECT_TRUE(wire.contains(m.name)) << m.name;
    const double a = r.*m.field, b = back.*m.field;
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << m.name << ": " << a << " vs " << b;
  }
  EXPECT_TRUE(wire.contains("cost_of_transport"));
}

}  // namespace
}  // namespace walker
