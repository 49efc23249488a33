// The fidelity study: scores from tables, the criterion, and the command's smoke version
// (the choice follows the criterion on the calibration tables alone; threads change nothing).
#include "experiments/studies/fidelity_study.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/config_reader.hpp"
#include "experiments/spec/experiment_spec.hpp"
#include "search/result_table.hpp"
#include "tests/experiments/walker_process.hpp"

namespace walker {
namespace {

using ojson = nlohmann::ordered_json;

ojson row(const std::string& label, const ojson& thesis, const ojson& ours, const std::string& status, double share) {
  ojson r;
  r["label"] = label;
  r["status"] = status;
  r["walks_on_share"] = share;
  r["trial_duration_s"] = 60.0;
  r["compare"] = {{"thesis", thesis}, {"ours", ours}};
  r["compare"]["agree_walks_on"] = (thesis == "inf") == (ours == "inf");
  return r;
}

TEST(FidelityScores, CountAgreementWalksOnRowsFragileRowsAndFindingsByGroup) {
  TablesById tables;
  tables["cal"]["rows"] = ojson::array({row("a", "inf", "inf", "walking", 1.0), row("b", "inf", 20.0, "fell", 1.0 / 3),
                                        row("c", 12, 5.0, "fell", 0.0)});
  tables["cal"]["agreement"] = {{"rank_correlation", 0.5}};
  tables["held"]["rows"] = ojson::array({row("d", 30, "inf", "walking", 2.0 / 3)});
  tables["held"]["agreement"] = {{"rank_correlation", nullptr}};
  const ExperimentSpec spec = experiment_spec_from_json(
      parse_json_text(R"({"id": "cal", "rows": [{"label": "a"}, {"label": "b", "speed": 1.1}, {"label": "c", "speed": 1.2}],
        "findings": [{"id": "f1", "claim": "a walks on", "all": [{"walks_on": ["a"]}]},
                     {"id": "f2", "claim": "b walks on", "all": [{"walks_on": ["b"]}]}]})",
                      "cal.json"),
      "cal.json");
  const ModelScores s = score_model(tables, {spec}, {"cal"}, {"held"});
  EXPECT_TRUE(s.calibration.run);
  EXPECT_EQ(s.calibration.rows_compared, 3);
  EXPECT_EQ(s.calibration.rows_agree, 2);  // a and c
  EXPECT_EQ(s.calibration.thesis_walks_on, 2);
  EXPECT_EQ(s.calibration.ours_walk_on_of_those, 1);
  EXPECT_EQ(s.calibration.fragile_rows, 1);  // b: 1/3 of its phases walk on
  EXPECT_DOUBLE_EQ(s.calibration.rank_correlation_mean, 0.5);
  EXPECT_EQ(s.calibration.findings, 2);
  EXPECT_EQ(s.calibration.findings_held, 1);
  EXPECT_EQ(s.heldout.rows_compared, 1);
  EXPECT_EQ(s.heldout.rows_agree, 0);
  EXPECT_EQ(s.heldout.findings, 0);
  EXPECT_DOUBLE_EQ(criterion_score(s.calibration, 0.5, 0.0, 0.5), 0.5 * 2.0 / 3 + 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(criterion_score(s.calibration, 1.0 / 3, 1.0 / 3, 1.0 / 3), (2.0 / 3 + 0.5 + 0.5) / 3);
}

nlohmann::json fidelity_of(const std::filesystem::path& dir, int threads) {
  const auto o = testing::run_walker("fidelity --quick --threads " + std::to_string(threads) + " --out " + dir.string());
  EXPECT_EQ(o.code, 0) << o.output;
  return load_json_file((dir / "fidelity.json").string());
}

TEST(Fidelity, QuickStudyChoosesByTheCalibrationCriterionWhateverTheThreads) {
  const auto dir1 = testing::fresh_dir("fidelity_t1");
  const nlohmann::json a = fidelity_of(dir1, 1);
  const nlohmann::json b = fidelity_of(testing::fresh_dir("fidelity_t2"), 2);
  ASSERT_TRUE(a.contains("models"));
  EXPECT_EQ(a.at("models"), b.at("models"));
  EXPECT_EQ(a.at("chosen"), b.at("chosen"));
  // The chosen model has the highest calibration score of the screened and refined models, and
  // the held-out tables do not enter it.
  double best = -1, chosen = -1;
  for (const auto& m : a.at("models")) {
    const std::string stage = m.at("stage");
    if (stage == "baseline" || stage == "screening" || stage == "refine") best = std::max(best, m.at("score").get<double>());
    if (m.at("id") == a.at("chosen")) chosen = m.at("score").get<double>();
  }
  EXPECT_EQ(chosen, best);
  for (const auto& m : a.at("models")) {
    if (m.at("id") == a.at("chosen")) {
      EXPECT_TRUE(m.at("heldout").at("run").get<bool>()) << "the chosen model is judged";
    }
  }
  EXPECT_FALSE(a.at("sensitivity").empty());
  EXPECT_FALSE(std::filesystem::exists(dir1 / "fidelity_work")) << "work files are removed after a complete study";
}

TEST(Fidelity, AStudyFileIsReadStrictly) {
  const auto dir = testing::fresh_dir("fidelity_bad");
  std::ofstream(dir / "study.json") << R"({"calibration": ["baseline_no_feedback"], "heldout": ["no_such_table"],
      "criterion": {"text": "x"}, "screening": {"physics": ["webots"]}})";
  const auto o = testing::run_walker("fidelity --quick --study " + (dir / "study.json").string() + " --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("heldout"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "fidelity.json"));
}

}  // namespace
}  // namespace walker
