// A result table in long format (walker export --csv, the Python DataFrames): one line per trial,
// the measures and the trial's own settings as columns, inf and empty cells as documented; and a
// row's trial K set up as the table ran it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/config_reader.hpp"
#include "experiments/report/table_trials.hpp"

namespace walker {
namespace {

using ojson = nlohmann::ordered_json;
const std::string kSource = WALKER_SOURCE_DIR;

ojson committed(const std::string& id) { return read_table_file(kSource + "/results/" + id + ".json"); }

TEST(TableTrials, OneLinePerRepeatWithItsOwnStartPhase) {
  const ojson t = committed("speed_1.2_knee");
  const TrialTable long_form = table_trials(t, "speed_1.2_knee.json");
  std::size_t trials = 0;
  for (const auto& r : t["rows"]) trials += r["repeats"].size();
  ASSERT_EQ(long_form.trials, trials);
  const TrialColumn& phase = *long_form.find("start_phase_rad");
  const TrialColumn& walk = *long_form.find("walk_time_s");
  const TrialColumn& trial = *long_form.find("trial");
  const TrialColumn& b_knee = *long_form.find("B_knee");
  std::size_t i = 0;
  for (const auto& r : t["rows"])
    for (std::size_t k = 0; k < r["repeats"].size(); ++k, ++i) {
      const auto& rep = r["repeats"][k];
      EXPECT_EQ(phase.numbers[i], rep["start_phase_rad"].get<double>());
      EXPECT_EQ(trial.numbers[i], static_cast<double>(k));
      if (rep["walk_time_s"] == "inf") {
        EXPECT_TRUE(std::isinf(walk.numbers[i]));
      } else {
        EXPECT_EQ(walk.numbers[i], rep["walk_time_s"].get<double>());
      }
      EXPECT_EQ(b_knee.numbers[i], r["setup"]["gains"]["B_knee"].get<double>());
    }
  // The columns: the fixed ones, the measures, the thesis's value, then the settings.
  std::vector<std::string> names;
  for (const TrialColumn& c : long_form.columns) names.push_back(c.name);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 10),
            (std::vector<std::string>{"row", "label", "trial", "status", "fall_cause", "walk_time_s", "distance_m",
                                      "turn_radius_m", "cop_variance_N2", "thesis_walk_time_s"}));
  EXPECT_EQ(names[10], "speed");
}

TEST(TableTrials, SettingsThatDoNotActAreEmptyCells) {
  // reflex_combinations: the hip reflex's gains only in its rows.
  const TrialTable t = table_trials(committed("reflex_combinations"), "reflex_combinations.json");
  const TrialColumn& hip = *t.find("hip");
  const TrialColumn& b1 = *t.find("B1");
  EXPECT_EQ(hip.type, TrialCellType::flag);
  for (std::size_t i = 0; i < t.trials; ++i) {
    EXPECT_TRUE(hip.present[i]);
    EXPECT_EQ(b1.present[i], hip.numbers[i] != 0.0) << i;
  }
  const std::string csv = trials_csv(t);
  EXPECT_NE(csv.find(",,"), std::string::npos) << "an empty cell";
}

TEST(TableTrials, StandAndBestFrequencyTables) {
  const TrialTable stand = table_trials(committed("static_foot_force_sum"), "static_foot_force_sum.json");
  EXPECT_EQ(stand.trials, committed("static_foot_force_sum")["rows"].size());
  ASSERT_NE(stand.find("sum_force_N"), nullptr);
  ASSERT_NE(stand.find("S7"), nullptr);
  const ojson g = committed("reduced_gravity");
  const TrialTable bf = table_trials(g, "reduced_gravity.json");
  std::size_t trials = 0;
  for (const auto& r : g["rows"]) trials += r["sweep"].size();
  ASSERT_EQ(bf.trials, trials);
  EXPECT_EQ(bf.find("speed")->numbers[1], g["rows"][0]["sweep"][1]["speed"].get<double>());  // the grid's, not the row's
}

TEST(TableTrials, CsvQuotesLabelsAndWritesInfAndNan) {
  ojson t = ojson::parse(R"({"id": "t", "rows": [{"label": "a, \"b\"", "setup": {"condition": {"speed": 1.1}},
      "compare": {"thesis": "inf", "ours": "inf"},
      "repeats": [{"start_phase_rad": 0, "status": "walking", "walk_time_s": "inf", "distance_m": 0.25,
                   "turn_radius_m": null, "fall_cause": "none"}]}], "thesis": {"table": "x", "key": "walk_time_s"}})");
  const std::string csv = trials_csv(table_trials(t, "t.json"));
  EXPECT_EQ(csv,
            "row,label,trial,status,fall_cause,walk_time_s,distance_m,turn_radius_m,thesis_walk_time_s,speed,start_phase_rad\n"
            "0,\"a, \"\"b\"\"\",0,walking,none,inf,0.25,nan,inf,1.1,0\n");
}

TEST(TableTrials, MalformedTablesNameWhere) {
  auto message = [](const std::string& text) {
    try {
      table_trials(ojson::parse(text), "t.json");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message(R"({"budget": 1})").find("t.json: not a result table"), std::string::npos);
  EXPECT_NE(message(R"({"history": [], "best": {}, "budget": 1})").find("optimisation"), std::string::npos);
  EXPECT_NE(message(R"({"id": "t", "rows": [{"repeats": []}]})").find("rows[0].setup"), std::string::npos);
  EXPECT_NE(message(R"({"id": "t", "rows": [{"setup": {}, "repeats": []}]})").find("rows[0].repeats"), std::string::npos);
  EXPECT_NE(message(R"({"id": "t", "rows": [{"setup": {"gains": {"B_knee": "x"}}, "repeats": [{}]}]})")
                .find("rows[0].setup.gains.B_knee"),
            std::string::npos);
  EXPECT_NE(message(R"({"id": "t", "kind": "odd", "rows": []})").find("kind"), std::string::npos);
}

TEST(TableTrials, ARowsTrialIsSetUpAsTheTableRanIt) {
  const ojson t = committed("speed_1.2_knee");
  const TrialSetup s = table_trial_setup(t, 2, 1, "speed_1.2_knee.json");
  EXPECT_EQ(s.number("start_phase_rad"), t["rows"][2]["repeats"][1]["start_phase_rad"].get<double>());
  EXPECT_EQ(s.number("B_knee"), t["rows"][2]["setup"]["gains"]["B_knee"].get<double>());
  // Every setting the table wrote, as written (a setting newer than the table keeps its default).
  const ojson read_back = s.to_json();
  for (const auto& [section, values] : t["rows"][2]["setup"].items())
    for (const auto& [name, v] : values.items())
      if (name != "start_phase_rad") {
        EXPECT_EQ(read_back[section][name], v) << section << "." << name;
      }
  EXPECT_THROW(table_trial_setup(t, 2, 99, "x.json"), ConfigError);
  EXPECT_THROW(table_trial_setup(t, 999, 0, "x.json"), ConfigError);
}

}  // namespace
}  // namespace walker
