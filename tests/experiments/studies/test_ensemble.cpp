// The ensemble of plausible robots: members drawn deterministically inside their ranges, one per
// stratum of every parameter (a Latin hypercube); rows' probabilities and intervals; calibration
// weights from Bernoulli likelihoods; the scores of predictions; a strict design file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "core/config_reader.hpp"
#include "experiments/studies/ensemble.hpp"
#include "tests/temp_dir_test.hpp"

namespace walker {
namespace {

const std::string kDesign = std::string(WALKER_SOURCE_DIR) + "/experiments/data/studies/ensemble.json";

using ojson = nlohmann::ordered_json;

// A table of rows with a thesis verdict (y) and a walks-on share (p).
ojson table(const std::vector<std::pair<int, double>>& rows) {
  ojson t;
  t["rows"] = ojson::array();
  for (const auto& [y, p] : rows) {
    ojson r;
    r["walks_on_share"] = p;
    r["compare"] = {{"thesis", y ? ojson("inf") : ojson(12.0)}, {"agree_walks_on", true}};
    t["rows"].push_back(r);
  }
  return t;
}

TEST(Ensemble, MembersAreDeterministicInsideTheirRangesOnePerStratum) {
  const EnsembleDesign d = read_ensemble_design(kDesign);
  const auto a = draw_members(d, 8), b = draw_members(d, 8);
  ASSERT_EQ(a.size(), 8u);
  for (std::size_t j = 0; j < d.parameters.size(); ++j) {
    const UncertainParameter& p = d.parameters[j];
    std::set<int> strata;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].values[j], b[k].values[j]);
      const double v = a[k].values[j].second;
      if (!p.values.empty()) {
        EXPECT_NE(std::find(p.values.begin(), p.values.end(), v), p.values.end());
        continue;
      }
      EXPECT_GE(v, p.lower);
      EXPECT_LE(v, p.upper);
      const double u = p.log ? std::log(v / p.lower) / std::log(p.upper / p.lower) : (v - p.lower) / (p.upper - p.lower);
      strata.insert(std::min(7, static_cast<int>(u * 8)));
    }
    if (p.values.empty()) {
      EXPECT_EQ(strata.size(), 8u) << p.name;
    }
  }
  EXPECT_EQ(a[3].id, "e03");
  // A member is the base model with its values explicit; its options say the same.
  const TrialSetup m = a[0].model(TrialSetup{});
  for (const auto& [name, v] : a[0].values) {
    EXPECT_TRUE(m.is_explicit(name));
    EXPECT_EQ(m.number(name), v);
    EXPECT_NE(a[0].options().find("--" + name + " "), std::string::npos);
  }
}

TEST(Ensemble, RowsAreTheMeanShareWithAWilsonInterval) {
  std::vector<TablesById> members = {{{"t", table({{1, 1.0}, {0, 0.0}})}}, {{"t", table({{1, 0.5}, {0, 0.0}})}}};
  const auto rows = ensemble_rows(members);
  ASSERT_EQ(rows.at("t").size(), 2u);
  EXPECT_DOUBLE_EQ(rows.at("t")[0].probability, 0.75);
  EXPECT_LT(rows.at("t")[0].lower, 0.75);
  EXPECT_GT(rows.at("t")[0].upper, 0.75);
  EXPECT_DOUBLE_EQ(rows.at("t")[1].probability, 0.0);
  EXPECT_EQ(rows.at("t")[1].lower, 0.0);
  // Wilson at p = 1/2 over 100 units: 0.5 +- 1.645 * 0.05, nearly.
  const auto [lo, hi] = wilson_interval_90(0.5, 100);
  EXPECT_NEAR(lo, 0.5 - 0.0818, 2e-3);
  EXPECT_NEAR(hi, 0.5 + 0.0818, 2e-3);
}

TEST(Ensemble, CalibrationWeightsAreBernoulliLikelihoodsWithAFloor) {
  EnsembleDesign d;
  d.calibration = {"cal"};
  d.floor = 0.05;
  // Member 0 predicts the thesis's verdicts, member 1 the opposite, member 2 is unsure.
  std::vector<TablesById> m = {{{"cal", table({{1, 1.0}, {0, 0.0}})}},
                               {{"cal", table({{1, 0.0}, {0, 1.0}})}},
                               {{"cal", table({{1, 0.5}, {0, 0.5}})}}};
  const EnsembleWeights w = calibration_weights(m, d);
  EXPECT_EQ(w.calibration_rows, 2);
  EXPECT_DOUBLE_EQ(w.base_rate, 0.5);
  EXPECT_NEAR(w.log_likelihood[0], 2 * std::log(0.95), 1e-12);
  EXPECT_NEAR(w.log_likelihood[1], 2 * std::log(0.05), 1e-12);
  EXPECT_NEAR(w.log_likelihood[2], 2 * std::log(0.5), 1e-12);
  EXPECT_NEAR(w.weight[0] + w.weight[1] + w.weight[2], 1.0, 1e-12);
  EXPECT_GT(w.weight[0], w.weight[2]);
  EXPECT_GT(w.weight[2], w.weight[1]);
  EXPECT_NEAR(w.weight[0] / w.weight[1], (0.95 * 0.95) / (0.05 * 0.05), 1e-6);
}

TEST(Ensemble, ScoresAreBrierAndClippedLogLoss) {
  const PredictionScore s = score_predictions({1.0, 0.0, 0.5}, {1, 1, 0}, 0.05);
  EXPECT_EQ(s.rows, 3);
  EXPECT_NEAR(s.brier, (0.0 + 1.0 + 0.25) / 3, 1e-12);
  EXPECT_NEAR(s.log_loss, -(std::log(0.95) + std::log(0.05) + std::log(0.5)) / 3, 1e-12);
}

class EnsembleDesignFile : public testing::TempDirTest {
 protected:
  std::string write(const std::string& text) {
    const std::string p = (dir / "e.json").string();
    std::ofstream(p) << text;
    return p;
  }
};

TEST_F(EnsembleDesignFile, IsStrict) {
  const std::string ok = R"({"parameters": [{"name": "servo_gain_per_s", "lower": 8, "upper": 12}],
                             "weighting": {"text": "w"}})";
  EXPECT_NO_THROW(read_ensemble_design(write(ok)));
  for (const std::string bad : {
           R"({"parameters": [{"name": "servo_gain_per_s", "lower": 8, "upper": 12}], "weighting": {"text": "w"}, "memberz": 3})",
           R"({"parameters": [{"name": "no_such", "lower": 8, "upper": 12}], "weighting": {"text": "w"}})",
           R"({"parameters": [{"name": "ankle", "lower": 0, "upper": 1}], "weighting": {"text": "w"}})",
           R"({"parameters": [{"name": "servo_gain_per_s", "lower": 12, "upper": 8}], "weighting": {"text": "w"}})",
           R"({"parameters": [{"name": "contact_damping_Ns_m", "lower": 0, "upper": 8, "scale": "log"}], "weighting": {"text": "w"}})",
           R"({"parameters": [{"name": "sensor_delay_steps", "lower": 0, "upper": 1}], "weighting": {"text": "w"}})",
           R"({"parameters": [{"name": "sensor_delay_steps", "values": [0.5]}], "weighting": {"text": "w"}})",
           R"({"parameters": [], "weighting": {"text": "w"}})",
           R"({"parameters": [{"name": "servo_gain_per_s", "lower": 8, "upper": 12}], "weighting": {}})"})
    EXPECT_THROW(read_ensemble_design(write(bad)), ConfigError) << bad;
}

TEST(Ensemble, TheDesignsTableGroupsAreTheFidelityStudys) {
  const EnsembleDesign d = read_ensemble_design(kDesign);
  const nlohmann::json f = load_json_file(std::string(WALKER_SOURCE_DIR) + "/experiments/data/studies/fidelity.json");
  EXPECT_EQ(d.calibration, f["calibration"].get<std::vector<std::string>>());
  EXPECT_EQ(d.heldout, f["heldout"].get<std::vector<std::string>>());
}

}  // namespace
}  // namespace walker
