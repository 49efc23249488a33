#include "core/svg_plot.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/gait_file.hpp"
#include "core/walk_csv.hpp"

namespace walker {
namespace {

namespace fs = std::filesystem;

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

PlotSpec two_series() {
  PlotSpec p;
  p.title = "knee <test> & co";
  p.x_label = "t [s]";
  p.y_label = "angle [deg]";
  p.series.push_back({"reference", {0, 1, 2, 3}, {40, 70, 40, 55}, "#000", 1.5, true});
  p.series.push_back({"cpg", {0, 1, 2, 3}, {41, 69, 41, 54}, "#d62728", 2.0, false});
  p.series.push_back({"", {0, 3}, {50, 50}, "#bbb", 1.0, false});  // unlabelled: not in the legend
  p.vertical_lines_x = {1.5, 99.0};                                // 99 is outside: dropped
  return p;
}

TEST(SvgPlot, RendersAxesTicksLegendAndEverySeries) {
  const std::string svg = render_svg(two_series());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 3);
  EXPECT_NE(svg.find("knee &lt;test&gt; &amp; co"), std::string::npos);  // escaped title
  EXPECT_NE(svg.find(">reference</text>"), std::string::npos);
  EXPECT_NE(svg.find(">cpg</text>"), std::string::npos);
  EXPECT_EQ(count(svg, "stroke-dasharray=\"4,3\""), 1);  // one vertical line in range
  // y from 40 to 70 (+5 % margins): ticks at 1/2/5 steps include 40, 50, 60, 70.
  for (const char* tick : {">40</text>", ">50</text>", ">60</text>", ">70</text>"})
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  // x ticks 0..3 with a 0.5 step.
  for (const char* tick : {">0.0</text>", ">1.5</text>", ">3.0</text>"}) EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_EQ(render_svg(two_series()), svg);  // deterministic bytes
}

TEST(SvgPlot, GridPlacesOnePanelPerPlot) {
  const std::string svg = render_svg_grid({two_series(), two_series(), two_series(), two_series()}, 3, 400, 300);
  EXPECT_EQ(count(svg, "<g transform="), 4);
  EXPECT_NE(svg.find("width=\"1200\" height=\"600\""), std::string::npos);
  EXPECT_NE(svg.find("translate(0.00,300.00)"), std::string::npos);  // 4th panel, second row
}

TEST(SvgPlot, ASeriesHasItsOwnDashAndALegendOnlyMarker) {
  PlotSpec p;
  p.legend_below = true;
  PlotSeries s{"mine", {1, 2, 3}, {1, 4, 9}, "#123456", 1.2, false};
  s.dash_array = "2,5";
  s.legend_marker = "circle";
  p.series = {s};
  const std::string svg = render_svg(p);
  EXPECT_EQ(count(svg, "stroke-dasharray=\"2,5\""), 2);  // the line and its legend entry
  EXPECT_EQ(count(svg, "<circle"), 1);                      // in the legend only, not at the points
  s.dash_array.clear();
  s.dashed = true;
  p.series = {s};
  EXPECT_EQ(count(render_svg(p), "stroke-dasharray=\"6,4\""), 2);
}

TEST(SvgPlot, WritesTheGaitFigures) {
  if (!fs::exists(default_walk_csv_path())) GTEST_SKIP() << "no reference CSV at " << default_walk_csv_path();
  const fs::path dir = fs::temp_directory_path() / ("walker_gait_figures_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_gait_figures(read_gait_file(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json"), WalkCsv::read(default_walk_csv_path()), dir.string());
  for (int k = 0; k < kDofCount; ++k)
    EXPECT_TRUE(fs::exists(dir / ("gait_" + std::string(kDofThesisNames[k]) + ".svg"))) << kDofThesisNames[k];
  EXPECT_TRUE(fs::exists(dir / "gait_overview.svg"));
  EXPECT_TRUE(fs::exists(dir / "walk_right_leg.svg"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace walker
