// The "hold under no model, and why" part of the fidelity section: the eq. 17 gain window
// beside the thesis's walks-on rows, and the counts drawn from them.
#include "experiments/report/failing_findings.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

using namespace walker;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json window_row(double b_ankle, bool knee, double speed, double share) {
  return {{"values", {{"B_ankle", b_ankle}, {"knee", knee}, {"sagittal", false}, {"speed", speed}}},
          {"walks_on_share", share}};
}

json thesis_row(double b_ankle, bool knee, double speed, const std::string& status, double slope_deg = 0.0,
                double roll_max_rad = 0.0, double pitch_max_rad = 0.0) {
  return {{"thesis", {{"walk_time_s", "inf"}}},
          {"status", status},
          {"result", {{"status", status}, {"tilt_roll_max_rad", roll_max_rad}, {"tilt_pitch_max_rad", pitch_max_rad}}},
          {"setup",
           {{"condition", {{"speed", speed}, {"slope_deg", slope_deg}}},
            {"reflexes", {{"ankle", true}, {"knee", knee}}},
            {"variants", {{"ankle_variant", "eq17"}}},
            {"gains", {{"B_ankle", b_ankle}}}}}};
}

struct Dir {
  fs::path path = fs::temp_directory_path() / ("walker_test_failing_" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path / "diagnostics");
  }
  ~Dir() { fs::remove_all(path); }
  void put(const std::string& name, const json& j) const { std::ofstream(path / name) << j.dump(); }
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(FailingFindings, NothingToSayWhenEveryFindingHoldsSomewhere) {
  const Dir d;
  EXPECT_EQ(render_failing_findings({}, d.path.string()), "");
}

TEST(FailingFindings, WithoutTheDiagnosticSaysHowToMeasureIt) {
  const Dir d;
  const std::string s = render_failing_findings({{"speed_record", "walk on 0/1"}}, d.path.string());
  EXPECT_TRUE(contains(s, "- speed_record: walk on 0/1")) << s;
  EXPECT_TRUE(contains(s, "walker sweep experiments/data/diagnostics/eq17_gain_window.json")) << s;
}

TEST(FailingFindings, WindowsBesideTheThesisRowsAndTheCounts) {
  const Dir d;
  d.put("diagnostics/eq17_gain_window.json",
        {{"repeats", 3},
         {"rows",
          {window_row(0.1, false, 1.3, 0.0), window_row(0.5, false, 1.3, 1.0), window_row(1.0, false, 1.3, 1.0),
           window_row(2.0, false, 1.3, 1.0 / 3), window_row(0.1, true, 1.3, 0.0), window_row(0.5, true, 1.3, 0.0),
           window_row(1.0, true, 1.3, 0.0), window_row(2.0, true, 1.3, 0.0)}}});
  // Ankle alone: 0.2 falls below the window (0.5 - 1), 0.7 walks; ankle+knee: no gain walks;
  // the slope row and the x1.1 row are outside what the diagnostic speaks for / ran.
  d.put("speed_x.json", {{"thesis", {{"table", "x"}}},
                         {"rows",
                          {thesis_row(0.2, false, 1.3, "fell", 0.0, 1.0, 0.1), thesis_row(0.7, false, 1.3, "walking"),
                           thesis_row(0.7, true, 1.3, "fell", 0.0, 0.2, 1.0), thesis_row(0.7, false, 1.3, "fell", 2.0),
                           thesis_row(0.7, false, 1.1, "fell", 0.0, 0.1, 1.0)}}});
  const std::string s = render_failing_findings({{"f", "e"}}, d.path.string());
  EXPECT_TRUE(contains(s, "| speed | ankle | ankle+knee | the thesis's walks-on rows |")) << s;
  EXPECT_TRUE(contains(s, "| x1.3 | 0.5 – 1 (at some phases: 2) | none | 0.2 ankle falls; 0.7 ankle walks; "
                          "0.7 ankle+knee falls |"))
      << s;
  EXPECT_TRUE(contains(s, "Of these 4 thesis walks-on rows, 3 fall here: 1 with a B_ankle below the smallest gain "
                          "that walks on at their speed with their reflexes, 1 at a speed and reflex set where no "
                          "swept gain walks on, 0 inside or above the window, 1 at a speed or reflex set the "
                          "diagnostic did not run. Where the row's first trial fell, it fell sideways in 1 and "
                          "forwards or backwards in 2"))
      << s;
}

TEST(FailingFindings, TheDiagnosticOnOtherModelsComesBeside) {
  const Dir d;
  const json window = {{"repeats", 3}, {"rows", {window_row(0.5, false, 1.2, 1.0), window_row(1.0, false, 1.2, 0.5)}}};
  d.put("diagnostics/eq17_gain_window.json", window);
  fs::create_directories(d.path / "diagnostics" / "webots_physics");
  json other = window;
  other["model"] = "physics webots";
  other["rows"][0]["walks_on_share"] = 0.0;
  d.put("diagnostics/webots_physics/eq17_gain_window.json", other);
  const std::string s = render_failing_findings({{"f", "e"}}, d.path.string());
  EXPECT_TRUE(contains(s, "| x1.2 | 0.5 (at some phases: 1) | – |")) << s;
  EXPECT_TRUE(contains(s, "The same window on the model of [diagnostics/webots_physics/eq17_gain_window.json]"
                          "(diagnostics/webots_physics/eq17_gain_window.json) (physics webots):\n\n| speed | ankle |\n"
                          "|---|---|\n| x1.2 | none (at some phases: 1) |"))
      << s;
}

TEST(FailingFindings, TheWindowAgainstThePhysicalParameters) {
  const Dir d;
  d.put("diagnostics/eq17_gain_window.json", {{"repeats", 3}, {"rows", {window_row(0.5, false, 1.2, 1.0)}}});
  auto row = [](double b, double damping, double speed, double share) {
    return json{{"values", {{"B_ankle", b}, {"contact_damping_Ns_m", damping}, {"speed", speed}}}, {"walks_on_share", share}};
  };
  d.put("diagnostics/eq17_window_physics.json",
        {{"rows", {row(0.1, 500, 1.3, 0.0), row(1.0, 500, 1.3, 1.0), row(0.1, 2000, 1.3, 1.0), row(1.0, 2000, 1.3, 1.0)}}});
  const std::string s = render_failing_findings({{"f", "e"}}, d.path.string());
  EXPECT_TRUE(contains(s, "| change | x1.3 |\n|---|---|\n| the default model | 1 |\n"
                          "| contact_damping_Ns_m 2000 | 0.1 – 1 |\n"))
      << s;
}
