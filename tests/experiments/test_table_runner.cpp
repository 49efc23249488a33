// The table runner: repeats at several start phases, medians, thesis beside ours.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "experiments/table_runner.hpp"
#include "experiments/trial_options.hpp"

using namespace walker;

namespace {

ExperimentSpec spec_from(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / "walker_table_runner_spec.json";
  std::ofstream(path) << text;
  return read_experiment_spec(path.string());
}

}  // namespace

TEST(TableRunner, RepeatsReportTheMedianOverStartPhases) {
  const ExperimentSpec s = spec_from(R"({
    "id": "speed_1.2_knee", "kind": "trials", "assumptions": ["test"],
    "base": {"condition": {"speed": 1.2, "duration_s": 8}, "reflexes": {"knee": true}},
    "rows": [{"B_knee": 600}, {"B_knee": 100}]
  })");
  const nlohmann::json thesis = nlohmann::json::parse(R"([{"id": "speed_1.2_knee", "section": "4.1",
      "rows": [{"B_knee": 600, "walk_time_s": 5}, {"B_knee": 100, "walk_time_s": "inf"}]}])");
  TableRunOptions o;
  o.threads = 2;
  o.show_progress = false;
  o.repeats = 3;
  const TableRunOutput out = run_tables({s}, thesis, load_gait(default_gait_path()), o);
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

TEST(TableRunner, ScalingLawSetsTheThesisGains) {
  TrialSetup s;
  apply_thesis_scaling_law(s, 1.2);
  EXPECT_DOUBLE_EQ(s.gains.B_ankle_bis, 0.1 * 1.44);
  EXPECT_DOUBLE_EQ(s.gains.B_ankle, 0.1 * 1.2 * 1.2 * 1.2);
  EXPECT_DOUBLE_EQ(s.gains.B_knee, std::pow(500.0, 1.0 / 1.44));
}
