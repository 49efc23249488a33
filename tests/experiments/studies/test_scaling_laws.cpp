// The scaling-laws study as library code: the thesis's scheme, what --quick means, a tiny study
// whose result is typed and whose table does not depend on the thread count (short trials).
#include "experiments/studies/scaling_laws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/data_paths.hpp"
#include "core/gait_file.hpp"

namespace walker {
namespace {

TEST(ScalingLaws, ThesisScheme) {
  EXPECT_DOUBLE_EQ(thesis_scaling_gain("B_ankle", 2.0), 0.8);      // 0.1 x^3
  EXPECT_DOUBLE_EQ(thesis_scaling_gain("B_ankle_bis", 2.0), 0.4);  // 0.1 x^2
  EXPECT_DOUBLE_EQ(thesis_scaling_gain("B_knee", 1.0), 500.0);     // 500^(1/x^2)
  EXPECT_NEAR(thesis_scaling_gain("B_knee", 2.0), std::pow(500.0, 0.25), 1e-12);
  EXPECT_STREQ(thesis_scaling_formula("B_knee"), "500^(1/x^2)");
}

// The thesis table of section 4.1 writes the scheme's gains into its rows (a spec holds data);
// they must be the scheme above, the one place the law is written as a formula.
TEST(ScalingLaws, TheSpecRowsAreTheScheme) {
  const std::string file = std::string(WALKER_SOURCE_DIR) + "/experiments/data/specs/speed_parameter_scaling_law.json";
  std::ifstream in(file);
  const nlohmann::json spec = nlohmann::json::parse(in);
  ASSERT_FALSE(spec.at("rows").empty());
  for (const auto& row : spec.at("rows")) {
    const double x = row.at("speed").get<double>();
    for (const char* g : {"B_ankle", "B_ankle_bis", "B_knee"})
      EXPECT_NEAR(row.at(g).get<double>(), thesis_scaling_gain(g, x), 1e-9 * thesis_scaling_gain(g, x))
          << row.at("label") << " " << g;
  }
}

TEST(ScalingLaws, QuickSettings) {
  const ScalingLawsSettings q = quick_scaling_laws_settings();
  EXPECT_TRUE(q.quick);
  EXPECT_EQ(q.budget, 6u);
  EXPECT_EQ(q.seeds, 2u);
  EXPECT_EQ(q.heldout, std::vector<double>{1.05});
  EXPECT_EQ(q.search_phases, std::vector<double>{0.0});
}

// Drops what may differ between equal runs: wall times, the context's date.
nlohmann::ordered_json without_times(nlohmann::ordered_json j) {
  if (j.is_object()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (auto& [k, v] : j.items())
      if (k != "wall_time_s" && k != "date_utc" && k != "threads") out[k] = without_times(v);
    return out;
  }
  if (j.is_array())
    for (auto& v : j) v = without_times(v);
  return j;
}

TEST(ScalingLaws, TinyStudyIsTypedAndThreadIndependent) {
  const TrialContext ctx{load_gait(resolve_data_path("core/data/hoap2_gait.json"))};
  ScalingLawsRequest request;
  request.settings = quick_scaling_laws_settings();
  request.settings.seeds = 1;
  request.settings.budget = 4;
  request.progress = false;
  request.command = "test";
  request.settings.threads = 1;
  const ScalingLawsResult one = run_scaling_laws(request, ctx);
  request.settings.threads = 2;
  request.figure = false;
  const ScalingLawsResult two = run_scaling_laws(request, ctx);

  // Grid 1.0, 1.1 and held-out 1.05, one seed each; held-out runs last.
  EXPECT_EQ(one.grid, (std::vector<double>{1.0, 1.1}));
  ASSERT_EQ(one.runs.size(), 3u);
  EXPECT_FALSE(one.runs[0].heldout);
  EXPECT_TRUE(one.runs[2].heldout);
  EXPECT_EQ(one.runs[2].speed, 1.05);
  EXPECT_FALSE(one.runs[2].enters_fit);  // held-out optima never enter the fits
  std::size_t walking = 0;
  for (const ScalingRun& r : one.runs) walking += r.enters_fit;
  EXPECT_EQ(one.walking, walking);
  EXPECT_EQ(one.table["runs"].size(), 3u);
  EXPECT_EQ(one.table["command"], "test");
  for (const char* g : kScalingGains) {
    ASSERT_TRUE(one.table["fits"].contains(g)) << g;
    EXPECT_EQ(one.table["fits"][g]["points"], walking);
  }
  EXPECT_EQ(one.table["heldout"].size(), 1u);
  EXPECT_NE(one.figure_svg.find("<svg"), std::string::npos);
  EXPECT_TRUE(two.figure_svg.empty());

  EXPECT_EQ(without_times(one.table).dump(), without_times(two.table).dump());
  for (int g = 0; g < 3; ++g) {
    EXPECT_EQ(one.fits[g].ok, two.fits[g].ok);
    if (one.fits[g].ok) {
      EXPECT_EQ(one.fits[g].pooled.k, two.fits[g].pooled.k);
    }
  }
}

}  // namespace
}  // namespace walker
