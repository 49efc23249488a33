#include "experiments/report/sweep_report.hpp"

#include <cmath>
#include <limits>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "sim/trial_setup.hpp"
#include "core/math_constants.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;
const char* const kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#17becf"};
// One dash pattern per series: lines that lie on top of each other still show each other.
const char* const kDashes[] = {"", "7,3", "2,2", "9,3,2,3", "4,4", "12,4", "1,3", "6,2,2,2"};

std::string sweep_cell(const ojson& v) {
  if (v.is_null()) return "–";
  if (v.is_string()) return v.get<std::string>() == "inf" ? "∞" : v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "on" : "off";
  if (v.is_number_float()) {
    std::ostringstream o;
    o.precision(4);
    o << v.get<double>();
    return o.str();
  }
  return v.dump();
}

double value(const ojson& v, double inf_value) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string() && v.get<std::string>() == "inf") return inf_value;
  return kNaN;
}

}  // namespace

PlotSpec sweep_panel(const ojson& table) {
  PlotSpec p;
  const std::string measure = table.value("measure", "walk_time_s");
  p.title = table.value("title", "").empty() ? table.value("id", "") : table.value("title", "");
  p.y_label = measure == "walk_time_s" ? "walk time [s] (median over start phases)" : measure;
  p.legend_below = true;
  const ojson figure = table.value("figure", ojson::object());
  auto distinct = [&](const std::string& name) {
    std::set<std::string> v;
    for (const auto& row : table["rows"]) v.insert(row["values"].value(name, ojson()).dump());
    return v.size();
  };
  // The x axis: the spec's figure.x, else the first swept number setting with more than two
  // values (so that a product written speed-first still puts the gain on x), else the first
  // swept number setting.
  std::vector<std::string> swept;
  for (const auto& n : table.value("swept", ojson::array())) swept.push_back(n.get<std::string>());
  std::string x_name = figure.value("x", "");
  for (int pass = 0; pass < 2 && x_name.empty(); ++pass)
    for (const auto& name : swept) {
      const Setting* s = trial_registry()->find(name);
      if (s && s->kind == SettingKind::number && (pass == 1 || distinct(name) > 2)) {
        x_name = name;
        break;
      }
    }
  // The series: figure.series, else every other swept setting that takes several values at one
  // x (one zipped to x, a value per x, does not split them).
  std::vector<std::string> group_names;
  if (figure.contains("series")) {
    const ojson& g = figure["series"];
    if (g.is_string()) group_names.push_back(g.get<std::string>());
    else for (const auto& n : g) group_names.push_back(n.get<std::string>());
  } else {
    for (const auto& name : swept) {
      if (name == x_name) continue;
      std::map<std::string, std::set<std::string>> at_x;
      for (const auto& row : table["rows"])
        at_x[x_name.empty() ? "" : row["values"].value(x_name, ojson()).dump()].insert(row["values"].value(name, ojson()).dump());
      if (std::any_of(at_x.begin(), at_x.end(), [](const auto& kv) { return kv.second.size() > 1; })) group_names.push_back(name);
    }
  }
  const Setting* xs = x_name.empty() ? nullptr : trial_registry()->find(x_name);
  p.x_label = xs ? x_name + " [" + xs->unit + "]" : "row";
  double xmin = 1e300, xmax = -1e300;
  std::map<std::string, std::size_t> group_index;
  std::vector<std::vector<const ojson*>> groups;
  std::vector<std::string> group_labels;
  std::set<std::string> points;  // (series, x): two rows on one point hide each other
  bool overlap = false;
  int walking = 0, rows = 0;
  for (const auto& row : table["rows"]) {
    std::string g;
    for (const auto& n : group_names)
      if (row["values"].contains(n)) g += (g.empty() ? "" : ", ") + n + " " + sweep_cell(row["values"][n]);
    if (!group_index.count(g)) group_index[g] = groups.size(), groups.emplace_back(), group_labels.push_back(g);
    groups[group_index[g]].push_back(&row);
    if (xs && row["values"].contains(x_name)) {
      const double x = row["values"][x_name].get<double>();
      xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    }
    if (xs) overlap = overlap || !points.insert(g + "\n" + row["values"].value(x_name, ojson()).dump()).second;
    walking += row.value("status", "") == "walking" ? 1 : 0;
    ++rows;
  }
  const bool auto_log = xs && xmin > 0 && (xs->log_scale || xmax / xmin > 100.0);
  p.log_x = figure.contains("log_x") ? figure["log_x"].get<bool>() && xs && xmin > 0 : auto_log;
  p.legend_columns = 2;
  if (measure == "walk_time_s") {
    double longest = 0;
    for (const auto& row : table["rows"]) longest = std::max(longest, row.value("trial_duration_s", 0.0));
    p.y_min = 0.0, p.y_max = longest;  // the whole trial: a walk that walks on sits at the top
  }
  auto x_of = [&](const ojson& row) {
    return xs && row["values"].contains(x_name) ? row["values"][x_name].get<double>() : row["row"].get<double>();
  };
  const bool many = groups.size() > 8;
  bool any_on = false, any_off = false;
  for (std::size_t gi = 0; gi < groups.size() && gi < 8; ++gi) {
    const std::string color = kColors[gi % 8];
    // One legend entry per series: its line (dashed its own way, so that series on top of each
    // other stay visible) with a filled marker; filled and open are explained once, below.
    PlotSeries line{group_labels[gi].empty() ? "ours" : group_labels[gi], {}, {}, color, 1.2, false};
    line.dash_array = kDashes[gi % 8];
    line.legend_marker = "circle";
    PlotSeries on{"", {}, {}, color, 1.2, false}, off{"", {}, {}, color, 1.2, false}, thesis{"", {}, {}, "#d62728", 1.2, true};
    on.line = off.line = false;
    on.marker = "circle";
    off.marker = "ring";
    thesis.marker = "triangle";
    for (const ojson* row : groups[gi]) {
      const double x = x_of(*row), y = value((*row)["compare"]["ours"], row->value("trial_duration_s", kNaN));
      if (!std::isfinite(y)) continue;
      line.x.push_back(x), line.y.push_back(y);
      PlotSeries& m = row->value("status", "") == "walking" ? on : off;
      m.x.push_back(x), m.y.push_back(y);
      const double t = value((*row)["compare"]["thesis"], 60.0);
      if (std::isfinite(t)) thesis.x.push_back(x), thesis.y.push_back(t);
    }
    if (!thesis.x.empty()) thesis.label = group_labels[gi].empty() ? "thesis" : "thesis, " + group_labels[gi];
    any_on = any_on || !on.x.empty();
    any_off = any_off || !off.x.empty();
    p.series.push_back(line);
    p.series.push_back(on);
    p.series.push_back(off);
    if (!thesis.x.empty()) p.series.push_back(thesis);
  }
  // The key to the markers, once, in black.
  for (const auto& [shown, marker, label] : {std::tuple{any_on, "circle", "filled: walks on"}, std::tuple{any_off, "ring", "open: falls"}}) {
    if (!shown) continue;
    PlotSeries key{label, {}, {}, "#000000", 1.2, false};
    key.line = false;
    key.marker = marker;
    p.series.push_back(key);
  }
  auto add_note = [&](const std::string& n) { p.note += (p.note.empty() ? "" : "; ") + n; };
  if (rows > 0 && walking == 0) add_note("every row fell: none walked the whole trial");
  if (many)
    add_note("first 8 of " + std::to_string(groups.size()) + " series shown (choose x and series: the spec's \"figure\")");
  if (overlap) add_note("several rows share a point: choose x and series with the spec's \"figure\"");
  return p;
}

std::string render_sweep_figure(const ojson& table) { return render_svg(sweep_panel(table), 720, 460); }

std::string render_sweep_report(const ojson& t, const ojson& run, const std::vector<Finding>& findings,
                                const std::string& figure) {
  std::ostringstream o;
  const std::string title = t.value("title", "").empty() ? t.value("id", "") : t.value("title", "");
  o << "# " << title << "\n\n";
  o << "Produced by `" << run.value("command", "walker sweep") << "`; never edited by hand.\n\n";
  if (t.value("quick", false)) o << "**Quick run (--quick): shortened trials, one start phase; not a result.**\n\n";
  if (!t.value("about", "").empty()) o << t.value("about", "") << "\n\n";
  o << "| | |\n|---|---|\n";
  const ojson& c = t["context"];
  for (const char* k : {"git_commit", "date_utc", "build_type", "threads"})
    if (c.contains(k)) o << "| " << k << " | " << sweep_cell(c[k]) << " |\n";
  o << "| model | " << run.value("model", "") << " |\n";
  o << "| trials | " << sweep_cell(run["jobs"]) << " (" << sweep_cell(run["evaluated"]) << " run, " << sweep_cell(run["resumed"]) << " resumed), "
    << sweep_cell(t["repeats"]) << " start phases a row |\n";
  o << "| wall time | " << sweep_cell(run["wall_time_s"]) << " s |\n\n";
  if (!t["assumptions"].empty()) {
    o << "Assumptions:\n";
    for (const auto& a : t["assumptions"]) o << "- " << a.get<std::string>() << "\n";
    o << "\n";
  }
  if (!figure.empty()) o << "![" << title << "](" << figure << ")\n\n";
  const std::string measure = t.value("measure", "walk_time_s");
  const bool thesis = t.contains("thesis");
  o << "| row | label | " << (thesis ? "thesis | " : "") << "ours " << measure << " | walks on | status |\n|---|---|"
    << (thesis ? "---|" : "") << "---|---|---|\n";
  for (const auto& row : t["rows"]) {
    o << "| " << row["row"] << " | " << row.value("label", "") << " | ";
    if (thesis) o << sweep_cell(row["compare"]["thesis"]) << " | ";
    o << sweep_cell(row["compare"]["ours"]) << " | ";
    if (row.contains("walks_on_share"))
      o << std::lround(row["walks_on_share"].get<double>() * row["repeats"].size()) << "/" << row["repeats"].size();
    else
      o << "–";
    o << " | " << row.value("status", "") << " |\n";
  }
  if (!findings.empty()) {
    o << "\n## Findings\n\n| finding | verdict | evidence |\n|---|---|---|\n";
    for (const auto& f : findings) o << "| " << f.section << ": " << f.claim << " | **" << f.verdict << "** | " << f.evidence << " |\n";
  }
  return o.str();
}

}  // namespace walker
