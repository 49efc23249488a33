#include "core/gait_file.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/config_reader.hpp"
#include "core/cpg_network.hpp"
#include "core/gait_learning.hpp"
#include "core/walk_csv.hpp"

namespace walker {
namespace {

namespace fs = std::filesystem;
constexpr double kDegPerRad = 180.0 / M_PI;

LearnedGait sample_gait() {
  LearnedGait g;
  g.period_s = 2.512927;
  g.oscillators_per_dof = 2;
  for (int k = 0; k < kDofCount; ++k) {
    g.dofs[k].offset_rad = -0.1 * k + 1.0 / 3.0;
    g.dofs[k].oscillators = {{2.5003, 0.3 / (k + 1), std::sqrt(2.0) + k * 0.1}, {5.0011, -0.07, 1e-17 * k}};
  }
  GaitProvenance& p = g.provenance;
  p.source_path = "some/dir/walk.csv";
  p.first_row = 502;
  p.last_row = 1508;
  p.t_begin_s = 5.0173527339966535;
  p.t_end_s = 15.06906086719884;
  p.strides = 4;
  p.learning_settings = {{"pool.gamma", 8.0}, {"duration_s", 600.0}, {"a_third", 1.0 / 3.0}};
  for (int k = 0; k < kDofCount; ++k) {
    p.rms_error_deg[k] = 0.1 * k + 1e-3;
    p.rms_error_vs_strides_deg[k] = 0.2 * k + M_PI;
  }
  p.rms_error_by_n_deg = {{1, p.rms_error_deg}, {2, p.rms_error_vs_strides_deg}};
  return g;
}

void expect_same(const LearnedGait& a, const LearnedGait& b) {
  EXPECT_EQ(a.period_s, b.period_s);
  EXPECT_EQ(a.oscillators_per_dof, b.oscillators_per_dof);
  for (int k = 0; k < kDofCount; ++k) {
    EXPECT_EQ(a.dofs[k].offset_rad, b.dofs[k].offset_rad);
    ASSERT_EQ(a.dofs[k].oscillators.size(), b.dofs[k].oscillators.size());
    for (std::size_t i = 0; i < a.dofs[k].oscillators.size(); ++i) {
      EXPECT_EQ(a.dofs[k].oscillators[i].frequency_rad_s, b.dofs[k].oscillators[i].frequency_rad_s);
      EXPECT_EQ(a.dofs[k].oscillators[i].amplitude_rad, b.dofs[k].oscillators[i].amplitude_rad);
      EXPECT_EQ(a.dofs[k].oscillators[i].phase_rad, b.dofs[k].oscillators[i].phase_rad);
    }
  }
  const GaitProvenance &p = a.provenance, &q = b.provenance;
  EXPECT_EQ(p.source_path, q.source_path);
  EXPECT_EQ(p.first_row, q.first_row);
  EXPECT_EQ(p.last_row, q.last_row);
  EXPECT_EQ(p.t_begin_s, q.t_begin_s);
  EXPECT_EQ(p.t_end_s, q.t_end_s);
  EXPECT_EQ(p.strides, q.strides);
  EXPECT_EQ(p.learning_settings, q.learning_settings);
  EXPECT_EQ(p.rms_error_deg, q.rms_error_deg);
  EXPECT_EQ(p.rms_error_vs_strides_deg, q.rms_error_vs_strides_deg);
  EXPECT_EQ(p.rms_error_by_n_deg, q.rms_error_by_n_deg);
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("walker_gait_" + std::to_string(::getpid()) + "_" + name)).string();
}

// The error message of reading `text`, or "" if it parsed.
std::string read_error(const std::string& text) {
  try {
    gait_from_json_text(text, "probe.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(GaitFile, RoundTripsEveryNumberExactly) {
  const LearnedGait g = sample_gait();
  const std::string path = temp_path("roundtrip.json");
  write_gait_file(g, path);
  const LearnedGait back = read_gait_file(path);
  expect_same(g, back);
  EXPECT_EQ(gait_to_json_text(back), gait_to_json_text(g));  // same bytes again
  fs::remove(path);
}

TEST(GaitFile, MissingKeysAreNamedWithTheirPathAndTheFile) {
  const nlohmann::ordered_json good = nlohmann::ordered_json::parse(gait_to_json_text(sample_gait()));
  ASSERT_EQ(read_error(good.dump()), "");

  auto without = [&](const std::function<void(nlohmann::ordered_json&)>& cut) {
    nlohmann::ordered_json j = good;
    cut(j);
    return read_error(j.dump());
  };
  std::string e = without([](auto& j) { j["dofs"]["r_knee"]["oscillators"][1].erase("phase_rad"); });
  EXPECT_NE(e.find("'dofs.r_knee.oscillators[1].phase_rad'"), std::string::npos) << e;
  EXPECT_NE(e.find("probe.json"), std::string::npos) << e;
  EXPECT_NE(e.find("missing key"), std::string::npos) << e;

  e = without([](auto& j) { j.erase("period_s"); });
  EXPECT_NE(e.find("'period_s'"), std::string::npos) << e;
  e = without([](auto& j) { j["dofs"].erase("torso"); });
  EXPECT_NE(e.find("'dofs.torso'"), std::string::npos) << e;
  e = without([](auto& j) { j["provenance"]["rms_error_deg"].erase("l_ankle2"); });
  EXPECT_NE(e.find("'provenance.rms_error_deg.l_ankle2'"), std::string::npos) << e;
  e = without([](auto& j) { j["dofs"]["l_hip1"]["offset_rad"] = "zero"; });
  EXPECT_NE(e.find("expected a number at 'dofs.l_hip1.offset_rad'"), std::string::npos) << e;
  e = without([](auto& j) { j["dofs"]["l_hip1"]["oscillators"] = nlohmann::ordered_json::array(); });
  EXPECT_NE(e.find("'dofs.l_hip1.oscillators'"), std::string::npos) << e;
  e = without([](auto& j) { j["dofs"]["r_hip2"]["oscillators"][1]["frequency_rad_s"] = 1.0; });
  EXPECT_NE(e.find("lowest frequency"), std::string::npos) << e;
  e = without([](auto& j) { j["format"] = "something.else"; });
  EXPECT_NE(e.find("'format'"), std::string::npos) << e;

  EXPECT_NE(read_error("{ not json").find("not valid JSON"), std::string::npos);
}

TEST(GaitFile, UnknownKeysAreRejectedNamingTheKeyAndAllAllowedOnes) {
  const nlohmann::ordered_json good = nlohmann::ordered_json::parse(gait_to_json_text(sample_gait()));
  auto with = [&](const std::function<void(nlohmann::ordered_json&)>& add) {
    nlohmann::ordered_json j = good;
    add(j);
    return read_error(j.dump());
  };
  std::string e = with([](auto& j) { j["periode_s"] = 1.0; });
  EXPECT_NE(e.find("unknown key 'periode_s'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected one of: format, version, model, period_s, oscillators_per_dof, dofs, provenance"),
            std::string::npos) << e;
  e = with([](auto& j) { j["dofs"]["r_knee"]["oscillators"][0]["phase"] = 0.0; });
  EXPECT_NE(e.find("'dofs.r_knee.oscillators[0].phase'"), std::string::npos) << e;
  e = with([](auto& j) { j["dofs"]["r_knee"]["offset"] = 0.0; });
  EXPECT_NE(e.find("'dofs.r_knee.offset'"), std::string::npos) << e;
  e = with([](auto& j) { j["dofs"]["r_knee2"] = j["dofs"]["r_knee"]; });
  EXPECT_NE(e.find("'dofs.r_knee2'"), std::string::npos) << e;
  e = with([](auto& j) { j["provenance"]["note"] = "x"; });
  EXPECT_NE(e.find("'provenance.note'"), std::string::npos) << e;
}

// A broken gait file is an input mistake: ConfigError, which the commands turn into exit 2.
TEST(GaitFile, ErrorsAreConfigErrors) {
  EXPECT_THROW(gait_from_json_text("{ not json", "probe.json"), ConfigError);
  EXPECT_THROW(gait_from_json_text("{}", "probe.json"), ConfigError);
  EXPECT_THROW(read_gait_file("/nonexistent/dir/gait.json"), ConfigError);
}

TEST(GaitFile, MissingFileIsNamed) {
  try {
    read_gait_file("/nonexistent/dir/gait.json");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/gait.json"), std::string::npos) << e.what();
  }
}

// The committed gait must always load and be usable, CSV or not.
TEST(CommittedGait, LoadsAndMeetsItsStatedError) {
  const LearnedGait g = read_gait_file(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  EXPECT_GE(g.oscillators_per_dof, 1);
  EXPECT_GT(g.period_s, 2.0);
  EXPECT_LT(g.period_s, 3.0);
  for (int k = 0; k < kDofCount; ++k) {
    EXPECT_EQ(static_cast<int>(g.dofs[k].oscillators.size()), g.oscillators_per_dof) << kDofThesisNames[k];
    if (k != index(Dof::torso)) {
      EXPECT_LE(g.provenance.rms_error_deg[k], 1.0) << kDofThesisNames[k];
    }
  }
  // The chosen N is the smallest in the recorded sweep that meets 1 deg on every leg DOF.
  for (const auto& [n, rms] : g.provenance.rms_error_by_n_deg) {
    double worst = 0.0;
    for (int k = 0; k < kDofCount; ++k)
      if (k != index(Dof::torso)) worst = std::max(worst, rms[k]);
    if (n < g.oscillators_per_dof) {
      EXPECT_GT(worst, 1.0) << "N = " << n;
    }
    if (n == g.oscillators_per_dof) {
      EXPECT_LE(worst, 1.0);
    }
  }
  CpgNetwork net(std::make_shared<const LearnedGait>(g));
  for (int i = 0; i < 1000; ++i) net.step(0.002);
  for (int k = 0; k < kDofCount; ++k) EXPECT_TRUE(std::isfinite(net.targets()[k]));
}

// Played back by the real network, the committed gait reproduces the CSV's cycle.
TEST(CommittedGait, PlaybackMatchesTheReferenceCycle) {
  const std::string csv_path = default_walk_csv_path();
  if (!fs::exists(csv_path)) GTEST_SKIP() << "no reference CSV at " << csv_path;
  const auto gait = std::make_shared<const LearnedGait>(read_gait_file(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json"));
  const WalkCsv csv = WalkCsv::read(csv_path);
  const SteadyWalk walk = detect_steady_walk(csv);
  EXPECT_EQ(walk.first_row, gait->provenance.first_row);
  EXPECT_EQ(walk.last_row, gait->provenance.last_row);
  EXPECT_DOUBLE_EQ(walk.period_s, gait->period_s);
  const GaitCycle cycle = average_cycle(csv, walk, 250);

  CpgNetwork net(gait);  // default start: 2 s ramp from the offset pose
  const double dt = 0.001;
  while (net.time_s() < 4.0) net.step(dt);
  DofArray sum{};
  long count = 0;
  while (net.time_s() < 4.0 + 2.0 * gait->period_s) {
    net.step(dt);
    for (int k = 0; k < kDofCount; ++k) {
      const double e = net.targets()[k] - cycle.at_phase_rad(static_cast<Dof>(k), net.clock_phase_rad());
      sum[k] += e * e;
    }
    ++count;
  }
  for (int k = 0; k < kDofCount; ++k) {
    const double rms_deg = std::sqrt(sum[k] / count) * kDegPerRad;
    EXPECT_LE(rms_deg, gait->provenance.rms_error_deg[k] + 0.02) << kDofThesisNames[k];
    if (k != index(Dof::torso)) {
      EXPECT_LE(rms_deg, 1.0) << kDofThesisNames[k];
    }
  }
}

}  // namespace
}  // namespace walker
