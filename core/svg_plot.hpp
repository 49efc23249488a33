#pragma once
// A tiny dependency-free SVG line-plot writer (axes, "nice" ticks, legend, several
// series, small multiples), and the gait figures of thesis Fig. 3-4.
#include <cmath>
#include <string>
#include <vector>

namespace walker {

struct LearnedGait;
class WalkCsv;

struct PlotSeries {
  std::string label;  // empty = not in the legend
  std::vector<double> x;
  std::vector<double> y;
  std::string color = "#1f77b4";
  double width_px = 1.5;
  bool dashed = false;
  bool line = true;     // false: markers only
  std::string marker = "";  // "", "circle" (filled), "ring" (open circle) or "triangle"
  std::string dash_array = "";  // an SVG stroke-dasharray ("6,3"); wins over `dashed`
  std::string legend_marker = "";  // a marker drawn in the legend only (as `marker`)
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  std::vector<double> vertical_lines_x;  // e.g. step-cycle boundaries (Fig. 3)
  bool log_x = false;         // logarithmic x axis (every x must be > 0; others are dropped)
  double y_min = std::nan(""), y_max = std::nan("");  // fixed y range (NaN: from the data)
  int legend_columns = 3;     // with legend_below
  bool legend_below = false;  // the legend under the axes, never over the data
  std::string note = "";      // a line of text under the title (e.g. "every trial fell")
};

// One plot as a complete SVG document of width x height px.
std::string render_svg(const PlotSpec& plot, double width_px = 640.0, double height_px = 400.0);
// Several plots on a grid of `columns` panels, each panel_w x panel_h px.
std::string render_svg_grid(const std::vector<PlotSpec>& plots, int columns, double panel_w_px = 420.0,
                            double panel_h_px = 280.0);

// Per DOF, learned (steady-state playback) vs reference over one step cycle
// (thesis Fig. 4): out_dir/gait_<thesis name>.svg; all DOFs on one page:
// out_dir/gait_overview.svg; and the right-leg reference over the whole file with
// the steady window's stride boundaries (Fig. 3): out_dir/walk_right_leg.svg.
// The cycle is found in `csv` with the default stride detection. out_dir must exist.
void write_gait_figures(const LearnedGait& gait, const WalkCsv& csv, const std::string& out_dir);

}  // namespace walker
