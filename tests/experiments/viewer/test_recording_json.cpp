// The recording file (experiments/viewer/recording_json.hpp): what is written is read back within its
// fixed-point steps, and a damaged file is refused with the JSON path of the damage.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "core/config_reader.hpp"
#include "experiments/viewer/recording_json.hpp"
#include "search/trial_json.hpp"

using namespace walker;

namespace {

struct Recorded {
  TrialResult result;
  nlohmann::json doc;
};

const Recorded& recorded() {
  static const Recorded r = [] {
    TrialSetup s;
    s.set("speed", 1.1);
    s.set("duration_s", 60.0);  // falls within seconds
    RecordOptions o;
    o.record = true;
    o.record_dt_s = 0.02;
    Recorded out;
    out.result = run_trial(hoap2_model(), load_gait(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json"), s, o);
    out.doc = nlohmann::json::parse(recording_json(*out.result.recording, out.result, s.to_json(), {{"title", "test"}}).dump());
    return out;
  }();
  return r;
}

double value(const nlohmann::json& doc, const std::string& column, size_t i) {
  const auto& c = doc["frames"][column];
  return c["data"][i].get<double>() * c["scale"].get<double>();
}

// check_recording's message for a copy of the recording changed by `edit`.
std::string error_of(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json doc = recorded().doc;
  edit(doc);
  try {
    check_recording(doc, "rec.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(RecordingJson, WritesTheFormatAndReadsBackWithinItsSteps) {
  const Recorded& r = recorded();
  const TrialRecording& rec = *r.result.recording;
  const nlohmann::json& doc = r.doc;
  EXPECT_NO_THROW(check_recording(doc, "rec.json"));
  EXPECT_EQ(doc["format"], "walker-recording");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["result"]["status"], "fell");
  EXPECT_EQ(doc["geometry"]["bodies"].size(), rec.geometry.bodies.size());
  const size_t n = rec.t_s.size();
  ASSERT_EQ(doc["frames"]["count"], n);
  const size_t B = rec.geometry.bodies.size();
  for (size_t i = 0; i < n; i += 7) {
    EXPECT_NEAR(value(doc, "t_s", i), rec.t_s[i], 0.5e-4 + 1e-12);
    for (size_t b = 0; b < B; ++b)
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(value(doc, "body_position_m", (i * B + b) * 3 + k), rec.body_pose[i][b].position_m[k], 0.5e-4 + 1e-12);
        EXPECT_NEAR(value(doc, "body_quaternion_wxyz", (i * B + b) * 4 + k), rec.body_pose[i][b].quaternion_wxyz[k], 0.5e-4 + 1e-12);
      }
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(value(doc, "sole_force_N", i * 8 + k), rec.sole_force_N[i][k], 0.005 + 1e-9);
    for (int d = 0; d < kDofCount; ++d) {
      EXPECT_NEAR(value(doc, "alpha_rad", i * kDofCount + d), rec.alpha_rad[i][d], 0.5e-4 + 1e-12);
      EXPECT_NEAR(value(doc, "beta_rad", i * kDofCount + d), rec.beta_rad[i][d], 0.5e-4 + 1e-12);
    }
    for (int side = 0; side < 2; ++side) {
      const nlohmann::json& x = doc["frames"]["cop_m"]["data"][i * 6 + 3 * side];
      EXPECT_EQ(x.is_null(), std::isnan(rec.cop_m[i][side][0]));
    }
    EXPECT_EQ(doc["frames"]["support_phase"]["data"][i], to_string(static_cast<Stance>(rec.stance[i])));
  }
  // The events, with the fall last.
  ASSERT_FALSE(doc["events"].empty());
  const nlohmann::json& fall = doc["events"].back();
  EXPECT_EQ(fall["kind"], "fell");
  EXPECT_EQ(fall["cause"], r.result.fall_cause);
  EXPECT_TRUE(fall["links"].is_array());
}

TEST(RecordingJson, RefusesDamageNamingWhere) {
  auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos ? ::testing::AssertionSuccess()
                                                   : ::testing::AssertionFailure() << "'" << part << "' not in: " << message;
  };
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d.erase("format"); }), "rec.json: format: missing key: not a walker recording"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["format"] = "other"; }), "format: 'other' is not walker-recording"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["version"] = 2; }), "version: version 2 is not supported"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["extra"] = 1; }), "extra: unknown key"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["body_position_m"]["data"].erase(5); }),
                  "frames.body_position_m.data: expected"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["body_position_m"]["data"].erase(5); }), "(truncated?)"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["sole_force_N"]["data"][3] = 1.5; }),
                  "frames.sole_force_N.data[3]: expected a whole number"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["t_s"]["data"][2] = 0; }), "frames.t_s.data[2]: times must increase"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["body_quaternion_wxyz"]["data"][4] = 3000; }),
                  "frames.body_quaternion_wxyz.data[4]: not a unit quaternion"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["support_phase"]["data"][0] = "hopping"; }),
                  "frames.support_phase.data[0]: 'hopping' is not one of none, left, right, double"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["bodies_touching"]["data"][0] = {99}; }),
                  "frames.bodies_touching.data[0][0]: 99 is outside"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["frames"]["count"] = 0; }), "frames.count: a recording needs at least one frame"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["geometry"]["bodies"][0]["shapes"][0]["size_m"][1] = -1; }),
                  "geometry.bodies[0].shapes[0].size_m[1]: a box edge must be positive"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["events"][0]["kind"] = "jumped"; }), "events[0].kind"));
  EXPECT_TRUE(has(error_of([](nlohmann::json& d) { d["result"].erase("status"); }), "result.status: missing key"));
}

TEST(RecordingCsv, KeepsTheOriginalColumnsFirst) {
  const TrialRecording& rec = *recorded().result.recording;
  std::istringstream csv(recording_csv(rec));
  std::string header, line;
  std::getline(csv, header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string name; std::getline(h, name, ',');) names.push_back(name);
  ASSERT_EQ(names.size(), 56u + 13u + 6u + 3u + 2u);
  EXPECT_EQ(names[0], "t_s");
  EXPECT_EQ(names[55], "stance");
  EXPECT_EQ(names[56], "beta_r_hip3_rad");
  EXPECT_EQ(names.back(), "support_phase");
  size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(static_cast<size_t>(std::count(line.begin(), line.end(), ',')), names.size() - 1);
  }
  EXPECT_EQ(rows, rec.t_s.size());
}
