#include "experiments/report/report.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/number_format.hpp"
#include "core/svg_plot.hpp"
#include "experiments/spec/findings.hpp"
#include "search/scaling_fit.hpp"
#include "core/math_constants.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

std::string report_cell(const ojson& v) {
  if (v.is_null()) return "–";
  if (v.is_string()) return v.get<std::string>() == "inf" ? "∞" : v.get<std::string>();
  if (v.is_number_float()) return significant_text(v.get<double>(), 4);
  return v.dump();
}

// A row's walks-on probability over the ensemble: "0.25 (0.11-0.47)".
std::string robots_cell(const ojson& row) {
  if (!row.contains("ensemble")) return "–";
  const ojson& e = row["ensemble"];
  return fixed_text(e["walks_on_probability"].get<double>(), 2) + " (" + fixed_text(e["interval_90"][0].get<double>(), 2) + "–" +
         fixed_text(e["interval_90"][1].get<double>(), 2) + ")";
}

// Walk time as a number, "inf" -> the trial length given.
double walk_value(const ojson& v, double inf_value = 60.0) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string() && v.get<std::string>() == "inf") return inf_value;
  return kNaN;
}

const ojson* table(const TablesById& t, const std::string& id) {
  const auto it = t.find(id);
  return it == t.end() ? nullptr : &it->second;
}

}  // namespace

std::vector<std::string> write_report_figures(const TablesById& t, const std::string& dir) {
  std::vector<std::string> files;
  const std::string thesis_color = "#d62728", ours_color = "#1f77b4";
  // Walk-time tables: thesis vs ours per row (inf drawn at 60 s).
  std::vector<PlotSpec> panels;
  for (const auto& [id, tbl] : t) {
    if (tbl.value("measure", "") != "walk_time_s") continue;
    PlotSpec p;
    p.title = id;
    p.x_label = "row";
    p.y_label = "walk time [s]";
    PlotSeries th{"thesis", {}, {}, thesis_color, 1.5, true}, us{"ours", {}, {}, ours_color, 1.5, false};
    for (size_t i = 0; i < tbl["rows"].size(); ++i) {
      const double tv = walk_value(tbl["rows"][i]["compare"]["thesis"]);
      const double ov = walk_value(tbl["rows"][i]["compare"]["ours"]);
      if (std::isfinite(tv)) th.x.push_back(i), th.y.push_back(tv);
      if (std::isfinite(ov)) us.x.push_back(i), us.y.push_back(ov);
    }
    p.series = {th, us};
    panels.push_back(p);
  }
  if (!panels.empty()) {
    write_text_atomic(dir + "/walk_times.svg", render_svg_grid(panels, 3));
    files.push_back("walk_times.svg");
  }
  if (const ojson* s = table(t, "reduced_gravity")) {
    PlotSpec p{"best walking frequency vs gravity", "g [m/s^2]", "frequency multiplier", {}, {}};
    PlotSeries th{"thesis", {}, {}, thesis_color, 1.5, true}, us{"ours", {}, {}, ours_color, 1.5, false},
        sq{"sqrt(g / 9.81) x thesis at 9.81", {}, {}, "#7f7f7f", 1.0, true};
    for (const auto& row : s->at("rows")) {
      const double g = row["values"].value("gravity_mps2", kNaN);
      if (row["compare"]["thesis"].is_number()) th.x.push_back(g), th.y.push_back(row["compare"]["thesis"].get<double>());
      if (row["compare"]["ours"].is_number()) us.x.push_back(g), us.y.push_back(row["compare"]["ours"].get<double>());
      sq.x.push_back(g), sq.y.push_back(1.3 * std::sqrt(g / 9.81));
    }
    p.series = {th, us, sq};
    write_text_atomic(dir + "/reduced_gravity.svg", render_svg(p));
    files.push_back("reduced_gravity.svg");
  }
  if (const ojson* s = table(t, "turning")) {
    PlotSpec p{"turn radius vs alpha + beta", "alpha + beta [rad]", "turn radius [m]", {}, {}};
    PlotSeries th{"thesis", {}, {}, thesis_color, 1.5, true}, us{"ours", {}, {}, ours_color, 1.5, false};
    for (const auto& row : s->at("rows")) {
      const double ab = row["values"].value("alpha_plus_beta_rad", kNaN);
      if (row["compare"]["thesis"].is_number()) th.x.push_back(ab), th.y.push_back(row["compare"]["thesis"].get<double>());
      if (row["compare"]["ours"].is_number()) us.x.push_back(ab), us.y.push_back(row["compare"]["ours"].get<double>());
    }
    p.series = {th, us};
    write_text_atomic(dir + "/turning.svg", render_svg(p));
    files.push_back("turning.svg");
  }
  return files;
}

std::string render_report(const TablesById& t, const std::vector<std::string>& order, const ojson& run,
                          const std::vector<Finding>& findings, const std::vector<std::string>& figures,
                          const std::string& extra_markdown, const BesideTables* beside) {
  std::ostringstream o;
  // The beside run's table, and its row i, when there is one.
  auto beside_table = [&](const std::string& id) -> const ojson* {
    if (!beside) return nullptr;
    const auto it = beside->tables.find(id);
    return it == beside->tables.end() ? nullptr : &it->second;
  };
  o << "# Reproduction of the thesis tables\n\n";
  o << "Produced by `" << run.value("command", "walker reproduce") << "`; never edited by hand.\n\n";
  o << "| | |\n|---|---|\n";
  for (const char* k : {"git_commit", "date_utc", "build_type", "threads"})
    if (run["context"].contains(k)) o << "| " << k << " | " << report_cell(run["context"][k]) << " |\n";
  o << "| trials | " << report_cell(run["jobs"]) << " (" << report_cell(run["evaluated"]) << " run, " << report_cell(run["resumed"]) << " resumed) |\n";
  o << "| wall time | " << report_cell(run["wall_time_s"]) << " s |\n";
  o << "| model | " << run.value("model", "") << " |\n";
  o << "| physics | " << run["context"]["physics"].dump() << " |\n";
  if (beside) o << "| beside | " << beside->label << " (the column \"beside\") |\n";
  o << "\n";
  o << "## How to read this\n\n"
       "- **Walk time** is counted from the start of the CPG (after a 0.5 s settle) to the fall; `∞` means the robot was "
       "still walking when the trial ended (60 s, the thesis's \"ever, for us, means at least one minute\").\n"
       "- **Repeats**: each trial row runs at three CPG start phases (0, 2π/3, 4π/3 rad), and a row whose phases "
       "disagree at more when --fragile_repeats says so; the table shows the median (∞ when the median trial walks on) "
       "and the share that walk on. A row is **fragile** when some but at most half of its phases walk on. Walk times "
       "near a stability boundary are chaotic (sim/README.md), so one trial is one sample.\n"
       "- **Falls** (sim/fall_detector.hpp): a body other than a foot touches the ground, the waist drops below 0.15 m, "
       "or the torso tilts more than 1 rad.\n"
       "- **Gains** are entered in thesis units and mapped to SI once, in core/reflex_scales.hpp; where a scale is a "
       "calibration and not a derivation, that file says so.\n"
       "- **Agreement**: the share of rows where thesis and workbench agree on \"walks on\" (∞) versus \"falls\", and "
       "Spearman's rank correlation of the compared values (∞ ranked as the trial length).\n"
       "- **Best frequency** (reduced gravity): among the speeds of the grid that walk the whole trial, the one with the "
       "smallest torso tilt (roll² + pitch² RMS); if none walks, the longest walk.\n"
       "- **Replays** (`replays/*.html`, one self-contained page each, `walker view`): the thesis's best row of the first "
       "table of each section (walk times: the longest; other measures: the smallest), as the table ran it at its first "
       "start phase, recorded at 25 Hz.\n"
       "- The thesis ran Webots with its own (unpublished) controller code; this workbench rebuilds the robot in ODE. "
       "Disagreement is a finding, not an error to be tuned away.\n\n";
  o << "## Summary\n\n| table | section | rows | walks-on agreement | rank correlation |"
    << (beside ? " beside: walks-on agreement |" : "") << "\n|---|---|---|---|---|" << (beside ? "---|" : "") << "\n";
  auto share = [&](const ojson& a) {
    return a.contains("walks_on_agreement_share") ? significant_text(a["walks_on_agreement_share"].get<double>()) : std::string("–");
  };
  for (const auto& id : order) {
    const auto it = t.find(id);
    if (it == t.end()) continue;
    const ojson& a = it->second["agreement"];
    o << "| [" << id << "](#" << id << ")" << (it->second.value("quick", false) ? " (quick)" : "") << " | " << report_cell(it->second["section"]) << " | " << it->second["rows"].size() << " | "
      << share(a) << " | " << report_cell(a.value("rank_correlation", ojson(nullptr))) << " |";
    if (beside) o << " " << (beside_table(id) ? share((*beside_table(id))["agreement"]) : "–") << " |";
    o << "\n";
  }
  o << "\n## The thesis's findings, checked\n\n| finding | verdict | our evidence |" << (beside ? " beside |" : "")
    << "\n|---|---|---|" << (beside ? "---|" : "") << "\n";
  for (const auto& f : findings) {
    o << "| " << f.section << ": " << f.claim << " | **" << f.verdict << "** | " << f.evidence << " |";
    if (beside) {
      std::string v = "–";
      for (const auto& b : beside->findings)
        if (b.id == f.id) v = b.verdict;
      o << " " << v << " |";
    }
    o << "\n";
  }
  if (!extra_markdown.empty()) o << "\n" << extra_markdown << "\n";
  if (!figures.empty()) {
    o << "\n## Figures\n\n";
    for (const auto& fig : figures) o << "- [" << fig << "](figures/" << fig << ")\n";
  }
  o << "\n## Tables\n";
  for (const auto& id : order) {
    const auto it = t.find(id);
    if (it == t.end()) continue;
    const ojson& tbl = it->second;
    o << "\n### " << id << "\n\n";
    // A quick table beside full ones (walker reproduce --quick --only ... --force) says so.
    if (tbl.value("quick", false)) o << "**Quick run (--quick): shortened trials, one start phase; not a result.**\n\n";
    o << "Section " << report_cell(tbl["section"]) << ". " << tbl.value("about", "") << "\n\n";
    if (!tbl["assumptions"].empty()) {
      o << "Assumptions:\n";
      for (const auto& a : tbl["assumptions"]) o << "- " << a.get<std::string>() << "\n";
      o << "\n";
    }
    const ojson* bt = beside_table(id);
    bool robots = false;  // rows run over the ensemble too
    for (const auto& row : tbl["rows"]) robots = robots || row.contains("ensemble");
    o << "| row | parameters | thesis " << (tbl.contains("thesis") ? tbl["thesis"].value("key", "") : "") << " | ours " << tbl.value("measure", "")
      << " | walks on | status |" << (bt ? " beside |" : "") << (robots ? " robots: walks on (90 %) |" : "")
      << "\n|---|---|---|---|---|---|" << (bt ? "---|" : "") << (robots ? "---|" : "") << "\n";
    for (const auto& row : tbl["rows"]) {
      std::string beside_cell;
      if (bt)
        for (const auto& b : (*bt)["rows"])
          if (b.value("label", "") == row.value("label", "")) beside_cell = " " + report_cell(b["compare"]["ours"]) + " |";
      std::string params;
      for (const auto& [k, v] : row["values"].items()) params += (params.empty() ? "" : ", ") + k + " = " + report_cell(v);
      const std::string label = row.value("label", "");
      if (!label.empty() && label != params) params = label + (params.empty() ? "" : ": " + params);
      o << "| " << row["row"] << " | " << (params.empty() ? "–" : params) << " | " << report_cell(row["compare"]["thesis"]) << " | "
        << report_cell(row["compare"]["ours"]) << " | "
        << (row.contains("walks_on_share") ? significant_text(row["walks_on_share"].get<double>() * row["repeats"].size(), 2) + "/" +
                                                 std::to_string(row["repeats"].size())
                                           : "–")
        << " | " << report_cell(row.value("status", ojson(""))) << " |" << (bt ? (beside_cell.empty() ? " – |" : beside_cell) : "")
        << (robots ? " " + robots_cell(row) + " |" : "") << "\n";
    }
    const ojson& a = tbl["agreement"];
    o << "\nAgreement: walks-on " << (a.contains("walks_on_agreement_share") ? significant_text(a["walks_on_agreement_share"].get<double>()) : "–")
      << ", rank correlation " << report_cell(a.value("rank_correlation", ojson(nullptr))) << ".\n";
    for (const auto& r : tbl.value("replays", ojson::array()))
      o << "\nReplay: [row " << r["row"] << ", " << r.value("why", "") << "](" << r.value("file", "") << ") ("
        << (r.value("status", "") == "walking" ? "walks all its " : r.value("status", "") + " after ")
        << report_cell(r.value("walk_time_s", ojson(nullptr))) << " s; a page that opens offline in a browser).\n";
  }
  return o.str();
}

}  // namespace walker
