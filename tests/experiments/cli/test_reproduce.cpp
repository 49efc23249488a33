// walker reproduce --quick: the smoke version of the main job; threads and resume
// must not change a single bit of the results.
#include <gtest/gtest.h>

#include "tests/experiments/walker_process.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using walker::testing::Outcome;
using walker::testing::run_walker;

nlohmann::json rows_of(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in).at("rows");
}

const std::string kTables = "baseline_no_feedback,static_foot_force_sum,reflex_combinations,turning,reduced_gravity";


}  // namespace

TEST(Reproduce, QuickRunWritesTablesAndReport) {
  const fs::path out = walker::testing::fresh_dir("reproduce_all");
  const Outcome o = run_walker("reproduce --quick --no_figures --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_TRUE(fs::exists(out / "REPORT.md"));
  EXPECT_FALSE(fs::exists(out / "reproduce.checkpoint.jsonl"));
  std::ifstream in(out / "baseline_no_feedback.json");
  const auto table = nlohmann::json::parse(in);
  EXPECT_TRUE(table.contains("context"));
  EXPECT_EQ(table.at("rows").size(), 1u);
  EXPECT_TRUE(table.at("rows")[0].at("compare").contains("thesis"));
  for (const auto& id : {"slope", "speed_1.3_sagittal", "static_foot_force_sum"}) EXPECT_TRUE(fs::exists(out / (std::string(id) + ".json"))) << id;
}

TEST(Reproduce, OneAndTwoThreadsGiveIdenticalResults) {
  const fs::path a = walker::testing::fresh_dir("reproduce_t1"), b = walker::testing::fresh_dir("reproduce_t2");
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --threads 1 --only " + kTables + " --out " + a.string()).code, 0);
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --threads 2 --only " + kTables + " --out " + b.string()).code, 0);
  for (const auto& entry : fs::directory_iterator(a)) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_EQ(rows_of(entry.path()).dump(), rows_of(b / entry.path().filename()).dump()) << entry.path().filename();
  }
}

TEST(Reproduce, ResumeRedoesNothing) {
  const fs::path d = walker::testing::fresh_dir("reproduce_resume");
  Outcome first = run_walker("reproduce --quick --no_figures --keep_checkpoint --only " + kTables + " --out " + d.string());
  ASSERT_EQ(first.code, 0) << first.output;
  const std::string before = rows_of(d / "turning.json").dump();
  const Outcome again = run_walker("reproduce --quick --no_figures --resume --only " + kTables + " --out " + d.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("ran 0 trials"), std::string::npos) << again.output;
  EXPECT_EQ(before, rows_of(d / "turning.json").dump());
}

// Warnings from loading a checkpoint reach stderr (they were collected and never shown).
TEST(Reproduce, CheckpointWarningsArePrinted) {
  const fs::path d = walker::testing::fresh_dir("reproduce_warnings");
  const std::string run = "reproduce --quick --no_figures --replays none --only static_foot_force_sum --out " + d.string();
  ASSERT_EQ(run_walker(run + " --keep_checkpoint").code, 0);
  const fs::path ck = d / "reproduce.checkpoint.jsonl";
  std::string text;
  {
    std::ifstream in(ck);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t record = text.find('\n') + 1, end = text.find('\n', record) + 1;
  // The first record once more (its row appears again), then a truncated line (a killed run).
  std::ofstream(ck, std::ios::app) << text.substr(record, end - record) << text.substr(record, 20);
  const Outcome o = run_walker(run + " --resume");
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("warning: checkpoint '" + ck.string() + "' line 4: row "), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("appears again; keeping the first record"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("warning: checkpoint '" + ck.string() + "': ignoring truncated last line"), std::string::npos)
      << o.output;
}

// --repeats is honoured with --quick (which otherwise means one start phase).
TEST(Reproduce, RepeatsAreHonouredWithQuick) {
  const fs::path d = walker::testing::fresh_dir("reproduce_repeats");
  const Outcome o = run_walker("reproduce --quick --no_figures --replays none --repeats 2 --only baseline_no_feedback --out " +
                               (d / "out").string());
  ASSERT_EQ(o.code, 0) << o.output;
  std::ifstream in(d / "out" / "baseline_no_feedback.json");
  const nlohmann::json t = nlohmann::json::parse(in);
  EXPECT_EQ(t.at("repeats"), 2);
  EXPECT_EQ(t.at("rows").at(0).at("repeats").size(), 2u);
}

TEST(Reproduce, UnknownTableIsAUsageError) {
  const Outcome o = run_walker("reproduce --quick --only no_such_table --out " + walker::testing::fresh_dir("reproduce_bad").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("no_such_table"), std::string::npos);
}

TEST(Reproduce, PhysicsStudySmoke) {
  if (!fs::exists(WALKER_REFERENCE_DIR "/hoap2_walk.csv")) GTEST_SKIP() << "no walk CSV beside the checkout";
  const fs::path d = walker::testing::fresh_dir("reproduce_study");
  const Outcome o = run_walker("physics-study --quick --out " + (d / "study.json").string());
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_TRUE(fs::exists(d / "study.json"));
}

// --ensemble N: every row also under N robots; the rows carry their probability and interval,
// ensemble.json its members, and one or two threads give the same bits.
TEST(Reproduce, EnsembleMarksRowsAndIsThreadIndependent) {
  const fs::path a = walker::testing::fresh_dir("reproduce_ens1"), b = walker::testing::fresh_dir("reproduce_ens2");
  const std::string only = " --only baseline_no_feedback,ankle_reflex_proportional,speed_1.2_ankle";
  const Outcome o = run_walker("reproduce --quick --no_figures --replays none --ensemble 2 --threads 1" + only + " --out " + a.string());
  ASSERT_EQ(o.code, 0) << o.output;
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --replays none --ensemble 2 --threads 2" + only + " --out " + b.string()).code, 0);
  const nlohmann::json rows = rows_of(a / "ankle_reflex_proportional.json");
  for (const auto& r : rows) {
    ASSERT_TRUE(r.contains("ensemble")) << r.dump();
    const double p = r["ensemble"]["walks_on_probability"].get<double>();
    EXPECT_LE(r["ensemble"]["interval_90"][0].get<double>(), p);
    EXPECT_GE(r["ensemble"]["interval_90"][1].get<double>(), p);
    EXPECT_EQ(r["ensemble"]["members_walk_on"].size(), 2u);
  }
  std::ifstream in(a / "ensemble.json"), in2(b / "ensemble.json");
  const auto e = nlohmann::json::parse(in), e2 = nlohmann::json::parse(in2);
  EXPECT_EQ(e.at("members").size(), 2u);
  EXPECT_TRUE(e.contains("weighting"));  // calibration and held-out tables ran
  EXPECT_EQ(e.at("tables").dump(), e2.at("tables").dump());
  EXPECT_EQ(e.at("heldout_scores").dump(), e2.at("heldout_scores").dump());
  EXPECT_FALSE(fs::exists(a / "ensemble_work"));
  EXPECT_EQ(run_walker("reproduce --quick --ensemble_design x.json --out " + a.string() + "/x").code, 2);
}
