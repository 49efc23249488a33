// The table runner: repeats at several start phases, medians, thesis beside ours.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "experiments/studies/table_runner.hpp"
#include "core/gait_file.hpp"
#include "search/trial_json.hpp"
#include "sim/trial.hpp"

using namespace walker;

namespace {

ExperimentSpec spec_from(const std::string& text) {
  return experiment_spec_from_json(parse_json_text(text, "test.json"), "test.json");
}

std::shared_ptr<const LearnedGait> gait() {
  static const auto g = load_gait(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  return g;
}

}  // namespace

TEST(TableRunner, RepeatsReportTheMedianOverStartPhases) {
  const ExperimentSpec s = spec_from(R"({
    "id": "speed_1.2_knee", "kind": "trials", "assumptions": ["test"],
    "base": {"condition": {"speed": 1.2, "duration_s": 8}, "reflexes": {"knee": true}},
    "rows": [{"B_knee": 600}, {"B_knee": 100}], "thesis": {"table": "speed_1.2_knee"}
  })");
  const nlohmann::json thesis = nlohmann::json::parse(R"([{"id": "speed_1.2_knee", "section": "4.1",
      "rows": [{"B_knee": 600, "walk_time_s": 5}, {"B_knee": 100, "walk_time_s": "inf"}]}])");
  TableRunOptions o;
  o.threads = 2;
  o.show_progress = false;
  o.repeats = 3;
  const TableRunOutput out = run_tables({s}, thesis, gait(), o);
  ASSERT_EQ(out.tables.size(), 1u);
  EXPECT_EQ(out.jobs, 6u);
  const auto& rows = out.tables[0]["rows"];
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    ASSERT_EQ(row["repeats"].size(), 3u);
    std::vector<double> w;
    for (const auto& r : row["repeats"]) w.push_back(r["walk_time_s"].is_string() ? 8.0 : r["walk_time_s"].get<double>());
    std::sort(w.begin(), w.end());
    const auto& ours = row["compare"]["ours"];
    if (ours.is_string()) EXPECT_EQ(w[1], 8.0);
    else EXPECT_DOUBLE_EQ(ours.get<double>(), w[1]);
    EXPECT_NE(row["repeats"][0]["start_phase_rad"], row["repeats"][1]["start_phase_rad"]);
  }
  EXPECT_EQ(rows[0]["compare"]["thesis"], 5);
  EXPECT_EQ(rows[1]["compare"]["thesis"], "inf");
  EXPECT_TRUE(out.tables[0]["agreement"].contains("walks_on_agreement_share"));
}

TEST(TableRunner, RowSetupsRunAgainBitForBit) {
  // Each row's "setup" is the exact trial of its first repeat: read back, it gives its result.
  const ExperimentSpec s = spec_from(R"({"id": "t", "base": {"condition": {"speed": 1.1, "duration_s": 3},
      "reflexes": {"ankle": true}}, "rows": [{"B_ankle": 0.2, "ankle_variant": "eq17"}, {"ankle": false}]})");
  TableRunOptions o;
  o.show_progress = false;
  o.repeats = 2;
  o.model.set_text("physics", "webots");
  const TableRunOutput out = run_tables({s}, nlohmann::json::array(), gait(), o);
  for (const auto& row : out.tables[0]["rows"]) {
    ConfigReader cfg(nlohmann::json::parse(row["setup"].dump()), "row");
    TrialSetup again;
    again.read(cfg);
    cfg.finish();
    EXPECT_EQ(again.choice("physics"), "webots") << "the model is part of the row's setup";
    const TrialResult r = run_trial(hoap2_model(), gait(), again);
    EXPECT_EQ(nlohmann::json::parse(to_json(r).dump()), nlohmann::json::parse(row["result"].dump()));
  }
}

TEST(TableRunner, TheModelUnderliesEveryRowAndEntersTheIdentity) {
  const ExperimentSpec s = spec_from(R"({"id": "t", "base": {"condition": {"duration_s": 1}}, "rows": [{}]})");
  TableRunOptions a, b;
  a.show_progress = b.show_progress = false;
  b.model.set_text("ankle_c", "landing_hold");  // not the default
  const TableRunOutput x = run_tables({s}, nlohmann::json::array(), gait(), a);
  const TableRunOutput y = run_tables({s}, nlohmann::json::array(), gait(), b);
  EXPECT_NE(x.identity.at("jobs"), y.identity.at("jobs"));
  EXPECT_EQ(x.identity.at("gait"), y.identity.at("gait"));
  EXPECT_EQ(x.identity.at("model"), y.identity.at("model"));
}

// A row whose start phases disagree runs again at the finer grid, with a checkpoint of its own
// that keep_checkpoints keeps, so that a resume redoes neither pass (the fidelity study's stages
// resume this way); without keep_checkpoints the finished fragile checkpoint goes.
TEST(TableRunner, FragileRowsHaveAResumableCheckpointOfTheirOwn) {
  // x1.3 with B_ankle 1/2: on the default model the third of three start phases falls at 5.5 s
  // (results/speed_1.3_sagittal.json), the others walk on.
  const ExperimentSpec s = spec_from(R"({
    "id": "fragile", "kind": "trials", "assumptions": ["test"],
    "base": {"condition": {"speed": 1.3, "duration_s": 8}, "reflexes": {"ankle": true, "knee": true, "sagittal": true},
             "variants": {"ankle_variant": "eq17"}},
    "rows": [{"B_ankle": 0.5, "B_knee": 200, "B_ankle_bis": 0.3333333333333333}]
  })");
  const auto dir = std::filesystem::temp_directory_path() / ("walker_test_fragile_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  TableRunOptions o;
  o.threads = 2;
  o.show_progress = false;
  o.repeats = 3;
  o.fragile_repeats = 6;
  o.checkpoint_path = (dir / "t.checkpoint.jsonl").string();
  o.keep_checkpoints = true;
  const TableRunOutput first = run_tables({s}, nlohmann::json::array(), gait(), o);
  const auto& row = first.tables[0]["rows"][0];
  const double share = row["walks_on_share"].get<double>();
  ASSERT_EQ(row["repeats"].size(), 6u) << "the row no longer disagrees across start phases (walks-on share " << share
                                       << "): the test needs a fragile row of the default model";
  EXPECT_EQ(first.evaluated, 6u);
  EXPECT_TRUE(std::filesystem::exists(o.checkpoint_path + ".fragile"));

  o.resume = true;
  const TableRunOutput again = run_tables({s}, nlohmann::json::array(), gait(), o);
  EXPECT_EQ(again.evaluated, 0u);
  EXPECT_EQ(again.resumed, 6u);
  EXPECT_EQ(again.tables[0]["rows"].dump(), first.tables[0]["rows"].dump());

  o.resume = false;
  o.keep_checkpoints = false;
  run_tables({s}, nlohmann::json::array(), gait(), o);
  EXPECT_FALSE(std::filesystem::exists(o.checkpoint_path + ".fragile"));
  std::filesystem::remove_all(dir);
}

TEST(TableRunner, EnergyAndCostOfTransportAreMeasuresATableCanReport) {
  // energy_J existed but could not be a table's measure; through the registry it and the cost of
  // transport are: the median over the start phases, each repeat's value beside its walk time.
  for (const char* measure : {"energy_J", "cost_of_transport"}) {
    const ExperimentSpec s = spec_from(std::string(R"({"id": "e", "base": {"condition": {"speed": 1.1, "duration_s": 3}},
      "rows": [{"amplitude": 1.0}, {"amplitude": 0.8}], "repeats": 3, "measure": ")") + measure + "\"}");
    TableRunOptions o;
    o.threads = 2;
    o.show_progress = false;
    const TableRunOutput out = run_tables({s}, nlohmann::json::array(), gait(), o);
    for (const auto& row : out.tables[0]["rows"]) {
      std::vector<double> v;
      for (const auto& r : row["repeats"]) {
        ASSERT_TRUE(r.contains(measure)) << measure;
        v.push_back(r[measure].get<double>());
      }
      std::sort(v.begin(), v.end());
      EXPECT_EQ(row["compare"]["ours"].get<double>(), v[1]) << measure;
      EXPECT_TRUE(row["result"].contains("cost_of_transport"));
      EXPECT_GT(v[0], 0.0);
    }
    EXPECT_EQ(out.tables[0]["measure"], measure);
  }
}
