// walker optimize, scaling-laws and records on the command line: reproducible for a seed
// whatever --threads, within budget and bounds, strict about the search space; the --quick
// versions of the two studies write their files; the report section reads them.
#include <gtest/gtest.h>

#include "tests/experiments/walker_process.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "experiments/report/records_report.hpp"

namespace fs = std::filesystem;

namespace {

using walker::testing::Outcome;
using walker::testing::run_walker;


nlohmann::json read(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

const std::string kTiny =
    "optimize --quiet --speed 1.2 --ankle --knee --budget 8 --search_duration_s 3 --final_duration_s 3.5 "
    "--finalists 2 --check_phases_rad 0.5,2.5 --space B_ankle:0.01:3:log,B_knee:10:1000:log";

}  // namespace

TEST(OptimizeCli, SameSeedSameHistoryWhateverTheThreads) {
  const fs::path d = walker::testing::fresh_dir("optimize_cli_repro");
  const Outcome a = run_walker(kTiny + " --seed 4 --threads 1 --out " + (d / "a.json").string());
  ASSERT_EQ(a.code, 0) << a.output;
  const Outcome b = run_walker(kTiny + " --seed 4 --threads 2 --out " + (d / "b.json").string());
  ASSERT_EQ(b.code, 0) << b.output;
  const Outcome c = run_walker(kTiny + " --seed 5 --threads 2 --out " + (d / "c.json").string());
  ASSERT_EQ(c.code, 0) << c.output;
  const nlohmann::json ja = read(d / "a.json"), jb = read(d / "b.json"), jc = read(d / "c.json");
  EXPECT_EQ(ja.at("history").dump(), jb.at("history").dump());
  EXPECT_EQ(ja.at("best").dump(), jb.at("best").dump());
  EXPECT_EQ(ja.at("reevaluation").dump(), jb.at("reevaluation").dump());
  EXPECT_NE(ja.at("history").dump(), jc.at("history").dump());  // the seed matters

  // Budget and bounds.
  const auto& h = ja.at("history");
  EXPECT_LE(h.size(), 8u);
  EXPECT_GE(h.size(), 4u);
  EXPECT_EQ(ja.at("optimizer").at("evaluations").get<std::size_t>(), h.size());
  for (const auto& e : h) {
    const double a_ = e.at("params").at("B_ankle").get<double>(), k = e.at("params").at("B_knee").get<double>();
    EXPECT_GE(a_, 0.01);
    EXPECT_LE(a_, 3.0);
    EXPECT_GE(k, 10.0);
    EXPECT_LE(k, 1000.0);
    EXPECT_EQ(e.at("walk_time_s").size(), 1u);
    EXPECT_TRUE(e.contains("score") && e.contains("status") && e.contains("phase") && e.contains("index"));
  }
  EXPECT_TRUE(ja.at("context").contains("git_commit"));
  EXPECT_EQ(ja.at("reevaluation").at("trials").get<int>(), 2);
  EXPECT_EQ(ja.at("best").at("per_condition").size(), 1u);
  EXPECT_LE(ja.at("best").at("per_condition")[0].at("trial").at("walk_time_s").get<double>(), 3.5);
}

TEST(OptimizeCli, BadSpaceIsAUsageError) {
  const fs::path d = walker::testing::fresh_dir("optimize_cli_bad");
  const std::string out = " --out " + (d / "x.json").string();
  for (const char* bad : {"B_ankle:0.001", "B_fake:1:2", "B_ankle:0:3:log", "B_ankle:2:1", "B_ankle:1:2:cubic",
                                 "B_ankle:1:2,B_ankle:1:3"}) {
    const Outcome o = run_walker(std::string("optimize --quiet --budget 2 --space ") + bad + out);
    EXPECT_EQ(o.code, 2) << bad << ": " << o.output;
    EXPECT_NE(o.output.find("--space"), std::string::npos) << o.output;
  }
  Outcome o = run_walker("optimize --quiet --budget 2 --space B_fake:1:2" + out);
  EXPECT_NE(o.output.find("B_fake"), std::string::npos) << o.output;
  o = run_walker("optimize --quiet --budget 2 --speed 1.2 --space speed:1:1.3" + out);
  EXPECT_EQ(o.code, 2) << o.output;
  o = run_walker("optimize --quiet --budget 2 --speed 1.2,abc" + out);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("--speed"), std::string::npos);
  o = run_walker("optimize --quiet --budget 2 --aggregate median" + out);
  EXPECT_EQ(o.code, 2);
  EXPECT_FALSE(fs::exists(d / "x.json"));
}

TEST(OptimizeCli, ConfigFileIsStrict) {
  const fs::path d = walker::testing::fresh_dir("optimize_cli_config");
  const fs::path good = d / "good.json", bad = d / "bad.json";
  std::ofstream(good) << R"({"reflexes": {"ankle": true}, "conditions": {"speed": [1.2, 1.25]},
    "space": [{"name": "B_ankle", "lower": 0.01, "upper": 3, "scale": "log"}],
    "budget": 4, "seed": 2, "search_duration_s": 3, "final_duration_s": 3, "finalists": 1,
    "check_phases_rad": [0.5], "aggregate": "min"})";
  std::ofstream(bad) << R"({"conditions": {"speed": [1.2]}, "budgett": 4})";
  Outcome o = run_walker("optimize --quiet --config " + good.string() + " --out " + (d / "g.json").string());
  ASSERT_EQ(o.code, 0) << o.output;
  const nlohmann::json j = read(d / "g.json");
  EXPECT_EQ(j.at("conditions").size(), 2u);
  EXPECT_EQ(j.at("objective").at("aggregate"), "min");
  EXPECT_LE(j.at("history").size(), 4u);
  EXPECT_EQ(j.at("history")[0].at("walk_time_s").size(), 2u);
  o = run_walker("optimize --quiet --config " + bad.string() + " --out " + (d / "b.json").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("budgett"), std::string::npos) << o.output;
}

TEST(OptimizeCli, HelpDocumentsTheObjective) {
  for (const char* c : {"optimize", "scaling-laws", "records"}) {
    const Outcome o = run_walker(std::string(c) + " --help");
    EXPECT_EQ(o.code, 0) << c;
    EXPECT_NE(o.output.find("--budget"), std::string::npos) << c;
  }
  EXPECT_NE(run_walker("optimize --help").output.find("score = S +"), std::string::npos);
}

TEST(ScalingLawsCli, QuickRunWritesJsonAndFigure) {
  const fs::path d = walker::testing::fresh_dir("optimize_cli_scaling");
  const Outcome o = run_walker("scaling-laws --quick --quiet --threads 2 --out " + d.string());
  ASSERT_EQ(o.code, 0) << o.output;
  ASSERT_TRUE(fs::exists(d / "scaling_laws.json"));
  ASSERT_TRUE(fs::exists(d / "figures" / "scaling_laws.svg"));
  const nlohmann::json j = read(d / "scaling_laws.json");
  EXPECT_EQ(j.at("runs").size(), 6u);  // (2 grid speeds + 1 held-out) x 2 seeds
  for (const char* g : {"B_ankle", "B_knee", "B_ankle_bis"}) EXPECT_TRUE(j.at("fits").contains(g)) << g;
  EXPECT_EQ(j.at("heldout").size(), 1u);
  EXPECT_TRUE(j.at("heldout")[0].contains("thesis_scheme"));
  EXPECT_TRUE(j.at("settings").at("quick").get<bool>());
  EXPECT_EQ(j.at("speeds").size(), 2u);

  const std::string md = walker::render_records_section(d.string());
  EXPECT_NE(md.find("Speed-parameter scaling laws"), std::string::npos);
  EXPECT_NE(md.find("| B_knee |"), std::string::npos) << md;
  EXPECT_NE(md.find("--quick"), std::string::npos);
  EXPECT_NE(md.find("not run yet"), std::string::npos);  // no records.json in this folder
}

TEST(RecordsCli, QuickRunWritesRecords) {
  const fs::path d = walker::testing::fresh_dir("optimize_cli_records");
  const Outcome o = run_walker("records --quick --quiet --threads 2 --out " + d.string());
  ASSERT_EQ(o.code, 0) << o.output;
  ASSERT_TRUE(fs::exists(d / "records.json"));
  const nlohmann::json j = read(d / "records.json");
  ASSERT_EQ(j.at("records").size(), 4u);
  for (const auto& r : j.at("records")) {
    EXPECT_TRUE(r.at("thesis").contains("value")) << r.at("id");
    EXPECT_TRUE(r.at("ours").contains("value")) << r.at("id");
    EXPECT_GE(r.at("levels").size(), 1u);
  }
  const std::string md = walker::render_records_section(d.string());
  EXPECT_NE(md.find("| Record | Thesis"), std::string::npos) << md;
  EXPECT_NE(md.find("highest speed"), std::string::npos);
  const Outcome bad = run_walker("records --quick --quiet --only fastest --out " + d.string());
  EXPECT_EQ(bad.code, 2);
}

TEST(RecordsCli, BothStrategiesRunAndAreRecorded) {
  const fs::path d = walker::testing::fresh_dir("optimize_cli_records_strategy");
  for (const char* s : {"full", "fast"}) {
    const fs::path out = d / s;
    const Outcome o = run_walker(std::string("records --quick --quiet --threads 2 --replays none --only "
                                             "lowest_gravity,highest_speed --strategy ") + s + " --out " + out.string());
    ASSERT_EQ(o.code, 0) << o.output;
    const nlohmann::json j = read(out / "records.json");
    EXPECT_EQ(j.at("settings").at("strategy"), s);
    for (const auto& r : j.at("records"))
      for (const auto& L : r.at("levels")) {
        EXPECT_TRUE(L.contains("probe_passed"));
        // A level the carried gains pass costs no search (fast only).
        if (L.at("probe_passed").get<bool>()) {
          EXPECT_EQ(std::string(s), "fast");
          EXPECT_EQ(L.at("evaluations"), 0);
        }
      }
  }
  const Outcome bad = run_walker("records --quick --quiet --strategy quickest --out " + (d / "bad").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--strategy"), std::string::npos) << bad.output;
}

TEST(ScalingLawsCli, FastStrategyClimbsPerSeed) {
  const fs::path d = walker::testing::fresh_dir("optimize_cli_scaling_strategy");
  const Outcome o = run_walker("scaling-laws --quick --quiet --threads 2 --no_figure --strategy fast --out " + d.string());
  ASSERT_EQ(o.code, 0) << o.output;
  const nlohmann::json j = read(d / "scaling_laws.json");
  EXPECT_EQ(j.at("settings").at("strategy"), "fast");
  EXPECT_EQ(j.at("settings").at("budget_per_optimisation"), 3);  // budget 6 / 2
  for (const auto& r : j.at("runs")) {
    EXPECT_LE(r.at("evaluations").get<int>(), 3);
    // Held-out speeds and each seed's first speed start cold; the chain warm-starts.
    if (r.at("heldout").get<bool>() || r.at("speed").get<double>() == 1.0) {
      EXPECT_FALSE(r.at("warm_started").get<bool>());
    }
  }
  const Outcome bad = run_walker("scaling-laws --quick --quiet --strategy none --out " + d.string());
  EXPECT_EQ(bad.code, 2);
}

TEST(OptimizeCli, TheWinnersSetupRunsTheWinnerAndTheOutputSaysWhere) {
  // A search at speed 1.2: #/best_setup is the winner's final trial at 1.2, and no "setup" in
  // #/best holds the base alone (speed 1.0), which walked at the wrong speed.
  const fs::path d = walker::testing::fresh_dir("optimize_cli_winner");
  const std::string out = (d / "o.json").string();
  const Outcome o = run_walker(kTiny + " --out " + out);
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("walker run --config " + out + "#/best_setup"), std::string::npos) << o.output;
  const nlohmann::json j = read(out);
  EXPECT_FALSE(j.at("best").contains("setup"));
  EXPECT_EQ(j.at("best_setup").at("condition").at("speed").get<double>(), 1.2);
  EXPECT_EQ(j.at("best_setup"), j.at("best").at("per_condition")[0].at("setup"));
  const Outcome again = run_walker("run --json --config " + out + "#/best_setup");
  ASSERT_EQ(again.code, 0) << again.output;
  const nlohmann::json r = nlohmann::json::parse(again.output.substr(again.output.find('{')));
  EXPECT_EQ(r.at("result").at("walk_time_s"), j.at("best").at("per_condition")[0].at("trial").at("walk_time_s"));
  EXPECT_NE(run_walker("optimize --help").output.find("best_setup"), std::string::npos);
}

TEST(OptimizeCli, ProgressCountsEveryStage) {
  // 8 evaluations x 1 condition + 2 finalists x 1 + 2 check phases x 1 = 12 trials; before, the
  // count was the budget alone and said 100 % before the finalists and the re-evaluation ran.
  const fs::path d = walker::testing::fresh_dir("optimize_cli_progress");
  std::string tiny = kTiny;
  tiny.replace(tiny.find("--quiet "), 8, "");
  const Outcome o = run_walker(tiny + " --out " + (d / "o.json").string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("optimize trials: 12/12 (100%) finished"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("/8 ("), std::string::npos) << o.output;
}
