// A sweep's figure: which setting is on x and which make the series (the spec's "figure", else
// the defaults), one legend entry per series with filled and open markers explained once, a dash
// pattern per series, and the notes that say what is not shown.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "experiments/report/sweep_report.hpp"

namespace walker {
namespace {

using ojson = nlohmann::ordered_json;

// A table as run_tables writes it: the product speed (2) x ankle_c (2) x B (n), in that natural
// order; every other row walks on.
ojson product_table(int n_b, const ojson& figure = nullptr) {
  ojson t;
  t["id"] = "natural";
  t["measure"] = "walk_time_s";
  t["swept"] = {"speed", "ankle_c", "B"};
  if (!figure.is_null()) t["figure"] = figure;
  ojson rows = ojson::array();
  int i = 0;
  for (double speed : {1.1, 1.2})
    for (const char* c : {"foot", "body"})
      for (int k = 0; k < n_b; ++k) {
        const bool on = i % 2 == 0;
        rows.push_back({{"row", i++},
                        {"values", {{"speed", speed}, {"ankle_c", c}, {"B", 1e-5 * (k + 1)}}},
                        {"status", on ? "walking" : "fell"},
                        {"trial_duration_s", 60.0},
                        {"compare", {{"thesis", nullptr}, {"ours", on ? ojson("inf") : ojson(3.0 + k)}}}});
      }
  t["rows"] = rows;
  return t;
}

std::vector<std::string> legend(const PlotSpec& p) {
  std::vector<std::string> out;
  for (const PlotSeries& s : p.series)
    if (!s.label.empty()) out.push_back(s.label);
  return out;
}

TEST(SweepFigure, TheGainIsOnXWhateverTheProductsOrder) {
  // speed has two values, B seven: B goes on x, speed x ankle_c make 4 series (before: speed on
  // x, 14 series and "first 8 of 14 groups shown").
  const PlotSpec p = sweep_panel(product_table(7));
  EXPECT_EQ(p.x_label.rfind("B [", 0), 0u) << p.x_label;
  EXPECT_EQ(legend(p), (std::vector<std::string>{"speed 1.1, ankle_c foot", "speed 1.1, ankle_c body",
                                                 "speed 1.2, ankle_c foot", "speed 1.2, ankle_c body",
                                                 "filled: walks on", "open: falls"}));
  EXPECT_EQ(p.note.find("series shown"), std::string::npos) << p.note;
}

TEST(SweepFigure, OneLegendEntryPerSeriesAndItsOwnDash) {
  const PlotSpec p = sweep_panel(product_table(7));
  std::set<std::string> dashes;
  int lines = 0;
  for (const PlotSeries& s : p.series)
    if (s.line && !s.label.empty()) {
      ++lines;
      dashes.insert(s.dash_array);
      EXPECT_EQ(s.legend_marker, "circle") << s.label;
    }
  EXPECT_EQ(lines, 4);
  EXPECT_EQ(dashes.size(), 4u) << "series on top of each other must stay apart";
  for (const PlotSeries& s : p.series)
    if (s.marker == "circle" || s.marker == "ring") {
      EXPECT_TRUE(s.label.empty() || s.color == "#000000") << "walks on / falls per series in the legend: " << s.label;
    }
  EXPECT_NE(render_sweep_figure(product_table(7)).find("stroke-dasharray=\"7,3\""), std::string::npos);
}

TEST(SweepFigure, TheSpecsFigureChoosesTheAxes) {
  const PlotSpec p = sweep_panel(product_table(7, {{"x", "speed"}, {"series", "ankle_c"}}));
  EXPECT_EQ(p.x_label.rfind("speed [", 0), 0u) << p.x_label;
  EXPECT_EQ(legend(p), (std::vector<std::string>{"ankle_c foot", "ankle_c body", "filled: walks on", "open: falls"}));
  // B then varies at one point: said, not hidden.
  EXPECT_NE(p.note.find("several rows share a point"), std::string::npos) << p.note;
  EXPECT_FALSE(sweep_panel(product_table(7, {{"x", "B"}, {"log_x", false}})).log_x);
  EXPECT_TRUE(sweep_panel(product_table(7, {{"x", "B"}, {"log_x", true}})).log_x);
}

TEST(SweepFigure, TwoValuedSettingsStayOnXWhenNothingElseIsSwept) {
  // No swept number has more than two values: the first swept number, as before.
  const PlotSpec p = sweep_panel(product_table(2));
  EXPECT_EQ(p.x_label.rfind("speed [", 0), 0u) << p.x_label;
}

TEST(SweepFigure, MoreThanEightSeriesAreSaidAndTheFigureKeyNamed) {
  ojson t = product_table(3, {{"x", "B"}, {"series", {"speed", "ankle_c"}}});
  const ojson more = product_table(3);  // named: a temporary's rows would dangle in the loop
  for (int k = 0; k < 6; ++k)  // 6 more speeds: 16 series
    for (ojson row : more["rows"]) {
      row["values"]["speed"] = 1.3 + 0.01 * k;
      t["rows"].push_back(row);
    }
  const PlotSpec p = sweep_panel(t);
  EXPECT_NE(p.note.find("first 8 of 16 series shown"), std::string::npos) << p.note;
  EXPECT_NE(p.note.find("\"figure\""), std::string::npos) << p.note;
}

}  // namespace
}  // namespace walker
