#include "core/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/gait_file.hpp"
#include "core/gait_learning.hpp"
#include "core/number_format.hpp"
#include "core/walk_csv.hpp"
#include "core/math_constants.hpp"

namespace walker {

namespace {


std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string dash_attribute(const PlotSeries& s) {
  if (!s.dash_array.empty()) return " stroke-dasharray=\"" + escape(s.dash_array) + "\"";
  return s.dashed ? " stroke-dasharray=\"6,4\"" : "";
}

// Ticks at 1, 2 or 5 x 10^k covering [lo, hi] with about `target` intervals.
std::vector<double> nice_ticks(double lo, double hi, int target, int& decimals) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
  decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

// One plot into a <g> at (ox, oy) of size w x h.
// Log-axis ticks: 1, 2 and 5 x 10^k within [lo, hi] (lo > 0), or just the decades when wide.
std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> t;
  const bool wide = std::log10(hi / lo) > 3.0;
  for (int k = static_cast<int>(std::floor(std::log10(lo))); k <= static_cast<int>(std::ceil(std::log10(hi))); ++k)
    for (double m : wide ? std::vector<double>{1.0} : std::vector<double>{1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
    }
  return t;
}

void render_panel(std::ostringstream& o, const PlotSpec& p, double ox, double oy, double w, double h) {
  int entries = 0;
  for (const PlotSeries& s : p.series) entries += s.label.empty() ? 0 : 1;
  const int columns = std::max(1, p.legend_columns);
  const int legend_rows = p.legend_below ? (entries + columns - 1) / columns : 0;
  const double left = 62, right = 14, top = (p.title.empty() ? 12 : 30) + (p.note.empty() ? 0 : 16);
  const double bottom = 46 + 16.0 * legend_rows;
  const double pw = w - left - right, ph = h - top - bottom;

  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const PlotSeries& s : p.series) {
    for (double v : s.x)
      if (!p.log_x || v > 0) xmin = std::min(xmin, v), xmax = std::max(xmax, v);
    for (double v : s.y) ymin = std::min(ymin, v), ymax = std::max(ymax, v);
  }
  if (!(xmin <= xmax)) xmin = 0, xmax = 1;
  if (!(ymin <= ymax)) ymin = 0, ymax = 1;
  if (p.log_x) {
    if (!(xmin > 0)) xmin = 1, xmax = 10;
    if (xmax / xmin < 1.0 + 1e-9) xmin /= 2, xmax *= 2;
    xmin /= 1.15, xmax *= 1.15;  // room for the end markers
  } else if (xmax - xmin < 1e-12) {
    xmin -= 0.5, xmax += 0.5;
  }
  if (std::isfinite(p.y_min)) ymin = std::min(ymin, p.y_min);
  if (std::isfinite(p.y_max)) ymax = std::max(ymax, p.y_max);
  const double ypad = std::max(0.05 * (ymax - ymin), 1e-3);
  ymin -= ypad, ymax += ypad;
  int xdec = 0, ydec = 0;
  const std::vector<double> xt = p.log_x ? log_ticks(xmin, xmax) : nice_ticks(xmin, xmax, 6, xdec);
  const std::vector<double> yt = nice_ticks(ymin, ymax, 5, ydec);
  auto X = [&](double v) {
    return p.log_x ? left + std::log(v / xmin) / std::log(xmax / xmin) * pw : left + (v - xmin) / (xmax - xmin) * pw;
  };
  auto Y = [&](double v) { return top + (ymax - v) / (ymax - ymin) * ph; };

  o << "<g transform=\"translate(" << fixed_text(ox) << "," << fixed_text(oy) << ")\" font-family=\"sans-serif\">\n";
  if (!p.title.empty())
    o << "<text x=\"" << fixed_text(left + pw / 2) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">"
      << escape(p.title) << "</text>\n";
  if (!p.note.empty())
    o << "<text x=\"" << fixed_text(left + pw / 2) << "\" y=\"" << fixed_text(top - 6) << "\" text-anchor=\"middle\" font-size=\"12\" "
      << "fill=\"#b22222\">" << escape(p.note) << "</text>\n";
  o << "<rect x=\"" << fixed_text(left) << "\" y=\"" << fixed_text(top) << "\" width=\"" << fixed_text(pw) << "\" height=\"" << fixed_text(ph)
    << "\" fill=\"none\" stroke=\"#000\"/>\n";
  for (double t : xt) {
    o << "<line x1=\"" << fixed_text(X(t)) << "\" y1=\"" << fixed_text(top + ph) << "\" x2=\"" << fixed_text(X(t)) << "\" y2=\""
      << fixed_text(top + ph + 5) << "\" stroke=\"#000\"/>";
    o << "<text x=\"" << fixed_text(X(t)) << "\" y=\"" << fixed_text(top + ph + 18) << "\" text-anchor=\"middle\" font-size=\"11\">"
      << (p.log_x ? significant_text(t, 6) : fixed_text(t, xdec)) << "</text>\n";
  }
  for (double t : yt) {
    o << "<line x1=\"" << fixed_text(left - 5) << "\" y1=\"" << fixed_text(Y(t)) << "\" x2=\"" << fixed_text(left + pw) << "\" y2=\""
      << fixed_text(Y(t)) << "\" stroke=\"#ddd\"/>";
    o << "<text x=\"" << fixed_text(left - 8) << "\" y=\"" << fixed_text(Y(t) + 4) << "\" text-anchor=\"end\" font-size=\"11\">"
      << fixed_text(t, ydec) << "</text>\n";
  }
  o << "<text x=\"" << fixed_text(left + pw / 2) << "\" y=\"" << fixed_text(top + ph + 38) << "\" text-anchor=\"middle\" font-size=\"12\">"
    << escape(p.x_label) << "</text>\n";
  o << "<text transform=\"translate(14," << fixed_text(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\" "
    << "font-size=\"12\">" << escape(p.y_label) << "</text>\n";
  for (double v : p.vertical_lines_x)
    if (v >= xmin && v <= xmax)
      o << "<line x1=\"" << fixed_text(X(v)) << "\" y1=\"" << fixed_text(top) << "\" x2=\"" << fixed_text(X(v)) << "\" y2=\""
        << fixed_text(top + ph) << "\" stroke=\"#888\" stroke-dasharray=\"4,3\"/>\n";
  auto marker = [&](const PlotSeries& s, double x, double y) {
    if (s.marker == "circle" || s.marker == "ring")
      o << "<circle cx=\"" << fixed_text(x) << "\" cy=\"" << fixed_text(y) << "\" r=\"4\" stroke=\"" << escape(s.color)
        << "\" stroke-width=\"1.5\" fill=\"" << (s.marker == "circle" ? escape(s.color) : std::string("#fff")) << "\"/>";
    else if (s.marker == "triangle")
      o << "<polygon points=\"" << fixed_text(x) << "," << fixed_text(y - 5) << " " << fixed_text(x - 4.5) << "," << fixed_text(y + 3.5) << " "
        << fixed_text(x + 4.5) << "," << fixed_text(y + 3.5) << "\" fill=\"" << escape(s.color) << "\"/>";
  };
  for (const PlotSeries& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.line) {
      o << "<polyline fill=\"none\" stroke=\"" << escape(s.color) << "\" stroke-width=\"" << fixed_text(s.width_px, 1) << "\""
        << dash_attribute(s) << " points=\"";
      bool first = true;
      for (std::size_t i = 0; i < n; ++i) {
        if (p.log_x && !(s.x[i] > 0)) continue;
        o << (first ? "" : " ") << fixed_text(X(s.x[i])) << "," << fixed_text(Y(s.y[i]));
        first = false;
      }
      o << "\"/>\n";
    }
    if (!s.marker.empty()) {
      for (std::size_t i = 0; i < n; ++i)
        if (!p.log_x || s.x[i] > 0) marker(s, X(s.x[i]), Y(s.y[i]));
      o << "\n";
    }
  }
  if (p.legend_below) {
    // Three entries a row, under the x label: nothing drawn over the data.
    int k = 0;
    for (const PlotSeries& s : p.series) {
      if (s.label.empty()) continue;
      const double lx = left + (k % columns) * (pw / columns), ly = top + ph + 56 + 16.0 * (k / columns);
      if (s.line)
        o << "<line x1=\"" << fixed_text(lx) << "\" y1=\"" << fixed_text(ly - 4) << "\" x2=\"" << fixed_text(lx + 22) << "\" y2=\"" << fixed_text(ly - 4)
          << "\" stroke=\"" << escape(s.color) << "\" stroke-width=\"" << fixed_text(s.width_px, 1) << "\""
          << dash_attribute(s) << "/>";
      if (!s.marker.empty()) marker(s, lx + 11, ly - 4);
      if (!s.legend_marker.empty()) {
        PlotSeries shown = s;
        shown.marker = s.legend_marker;
        marker(shown, lx + 11, ly - 4);
      }
      o << "<text x=\"" << fixed_text(lx + 28) << "\" y=\"" << fixed_text(ly) << "\" font-size=\"11\">" << escape(s.label) << "</text>\n";
      ++k;
    }
    o << "</g>\n";
    return;
  }
  // Legend, top right, on a white box so it stays readable over the lines.
  const double lx = left + pw - 150;
  if (entries > 0)
    o << "<rect x=\"" << fixed_text(lx - 6) << "\" y=\"" << fixed_text(top + 4) << "\" width=\"150\" height=\""
      << fixed_text(15.0 * entries + 6) << "\" fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#ccc\"/>\n";
  double ly = top + 16;
  for (const PlotSeries& s : p.series) {
    if (s.label.empty()) continue;
    o << "<line x1=\"" << fixed_text(lx) << "\" y1=\"" << fixed_text(ly - 4) << "\" x2=\"" << fixed_text(lx + 22) << "\" y2=\""
      << fixed_text(ly - 4) << "\" stroke=\"" << escape(s.color) << "\" stroke-width=\"" << fixed_text(s.width_px, 1) << "\""
      << dash_attribute(s) << "/>";
    o << "<text x=\"" << fixed_text(lx + 28) << "\" y=\"" << fixed_text(ly) << "\" font-size=\"11\">" << escape(s.label)
      << "</text>\n";
    ly += 15;
  }
  o << "</g>\n";
}

std::string svg_document(double w, double h, const std::string& body) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed_text(w, 0) +
         "\" height=\"" + fixed_text(h, 0) + "\" viewBox=\"0 0 " + fixed_text(w, 0) + " " + fixed_text(h, 0) +
         "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n" + body + "</svg>\n";
}

}  // namespace

std::string render_svg(const PlotSpec& plot, double width_px, double height_px) {
  std::ostringstream o;
  render_panel(o, plot, 0, 0, width_px, height_px);
  return svg_document(width_px, height_px, o.str());
}

std::string render_svg_grid(const std::vector<PlotSpec>& plots, int columns, double panel_w_px, double panel_h_px) {
  columns = std::max(columns, 1);
  const int rows = (static_cast<int>(plots.size()) + columns - 1) / columns;
  std::ostringstream o;
  for (std::size_t i = 0; i < plots.size(); ++i)
    render_panel(o, plots[i], (i % columns) * panel_w_px, (i / columns) * panel_h_px, panel_w_px, panel_h_px);
  return svg_document(columns * panel_w_px, rows * panel_h_px, o.str());
}

void write_gait_figures(const LearnedGait& gait, const WalkCsv& csv, const std::string& out_dir) {
  const SteadyWalk walk = detect_steady_walk(csv);
  const GaitCycle cycle = average_cycle(csv, walk, 250);
  const int samples = 250;

  std::vector<PlotSpec> panels;
  for (int k = 0; k < kDofCount; ++k) {
    const Dof d = static_cast<Dof>(k);
    PlotSpec p;
    p.title = std::string(kDofThesisNames[k]) + " (" + std::string(kDofMotorNames[k]) + "), RMS " +
              fixed_text(cycle_rms_error_deg(gait.dofs[k], cycle.angle_rad[k]), 2) + " deg";
    p.x_label = "time in step cycle [s]";
    p.y_label = "angle [deg]";
    // Every stride of the window, thin, then the average and the learned output.
    for (int j = 0; j < walk.strides(); ++j) {
      PlotSeries s;
      s.label = j == 0 ? "CSV strides" : "";
      s.color = "#bbbbbb";
      s.width_px = 1.0;
      const double t0 = walk.stride_start_s[j], t1 = walk.stride_start_s[j + 1];
      for (std::size_t row = walk.first_row; row <= walk.last_row; ++row) {
        const double t = csv.t_s()[row];
        if (t < t0 || t >= t1) continue;
        s.x.push_back((t - t0) / (t1 - t0) * cycle.period_s);
        s.y.push_back(csv.dof(d)[row] * kDegPerRad);
      }
      p.series.push_back(s);
    }
    PlotSeries ref{"averaged cycle", {}, {}, "#000000", 1.5, true};
    PlotSeries cpg{"CPG (N = " + std::to_string(gait.dofs[k].oscillators.size()) + ")", {}, {}, "#d62728", 2.0, false};
    for (int i = 0; i <= samples; ++i) {
      const double phase = 2.0 * M_PI * i / samples;
      const double t = cycle.period_s * i / samples;
      ref.x.push_back(t);
      ref.y.push_back(cycle.at_phase_rad(d, phase) * kDegPerRad);
      cpg.x.push_back(t);
      cpg.y.push_back(gait.dofs[k].angle_at_phase_rad(phase) * kDegPerRad);
    }
    p.series.push_back(ref);
    p.series.push_back(cpg);
    write_text_atomic(out_dir + "/gait_" + std::string(kDofThesisNames[k]) + ".svg", render_svg(p));
    panels.push_back(p);
  }
  write_text_atomic(out_dir + "/gait_overview.svg", render_svg_grid(panels, 3));

  // Fig. 3: right leg over the whole file, stride boundaries of the steady window.
  PlotSpec walk_plot;
  walk_plot.title = "Fujitsu walk, right leg; dashed: strides used (" + std::to_string(walk.strides()) + ")";
  walk_plot.x_label = "t [s]";
  walk_plot.y_label = "angle [deg]";
  walk_plot.vertical_lines_x = walk.stride_start_s;
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};
  const Dof right[] = {Dof::r_hip2, Dof::r_hip1, Dof::r_knee, Dof::r_ankle1, Dof::r_ankle2};
  for (int c = 0; c < 5; ++c) {
    PlotSeries s;
    s.label = std::string(kDofThesisNames[index(right[c])]);
    s.color = colors[c];
    s.width_px = 1.2;
    for (std::size_t row = 0; row < csv.rows(); row += 2) {  // 50 Hz is plenty for a figure
      s.x.push_back(csv.t_s()[row]);
      s.y.push_back(csv.dof(right[c])[row] * kDegPerRad);
    }
    walk_plot.series.push_back(s);
  }
  write_text_atomic(out_dir + "/walk_right_leg.svg", render_svg(walk_plot, 900, 420));
}

}  // namespace walker
