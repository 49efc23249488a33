#include "experiments/report.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/svg_plot.hpp"
#include "search/scaling_fit.hpp"

namespace walker {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using ojson = nlohmann::ordered_json;

std::string cell(const ojson& v) {
  if (v.is_null()) return "–";
  if (v.is_string()) return v.get<std::string>() == "inf" ? "∞" : v.get<std::string>();
  if (v.is_number_float()) {
    std::ostringstream o;
    o << std::setprecision(4) << v.get<double>();
    return o.str();
  }
  return v.dump();
}

// Walk time as a number, "inf" -> the trial length given.
double walk_value(const ojson& v, double inf_value = 60.0) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string() && v.get<std::string>() == "inf") return inf_value;
  return kNaN;
}

bool walks_on(const ojson& v) { return v.is_string() && v.get<std::string>() == "inf"; }

const ojson* table(const TablesById& t, const std::string& id) {
  const auto it = t.find(id);
  return it == t.end() ? nullptr : &it->second;
}

const ojson& ours(const ojson& tbl, size_t row) { return tbl["rows"][row]["compare"]["ours"]; }

std::string fmt(double v, int precision = 3) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

std::string list_walk_times(const ojson& tbl) {
  std::string s;
  for (size_t i = 0; i < tbl["rows"].size(); ++i) s += (i ? ", " : "") + cell(ours(tbl, i));
  return s;
}

Finding not_run(const std::string& claim) { return {claim, "not run", "table not in this run"}; }

}  // namespace

std::vector<Finding> check_findings(const TablesById& t) {
  std::vector<Finding> f;
  // 2.5: no feedback at speed 1.1 falls (12 s).
  {
    const std::string claim = "2.5: with the learned trajectories alone (speed x1.1) the robot falls (thesis: after 12 s)";
    if (const ojson* b = table(t, "baseline_no_feedback"))
      f.push_back({claim, walks_on(ours(*b, 0)) ? "does not hold" : "holds", "walk time " + cell(ours(*b, 0)) + " s"});
    else f.push_back(not_run(claim));
  }
  // 3.3 eq 15 helps over a wide range.
  {
    const std::string claim = "3.3: the eq. 15 ankle reflex helps for B from 1/100000 to 1/1000 (all walk longer than B = 0)";
    if (const ojson* a = table(t, "ankle_reflex_proportional")) {
      const double zero = walk_value(ours(*a, a->at("rows").size() - 1));
      int better = 0, n = 0;
      for (size_t i = 0; i + 1 < a->at("rows").size(); ++i) {
        const double B = a->at("rows")[i]["params"].value("B", kNaN);
        if (B >= 1e-5 - 1e-12 && B <= 1e-3 + 1e-12) {
          ++n;
          better += walk_value(ours(*a, i)) > zero ? 1 : 0;
        }
      }
      f.push_back({claim, better == n ? "holds" : "does not hold",
                   std::to_string(better) + " of " + std::to_string(n) + " gains walk longer than B = 0 (" + cell(ours(*a, a->at("rows").size() - 1)) + " s); walk times: " + list_walk_times(*a)});
    } else f.push_back(not_run(claim));
  }
  // 3.3 eq 16 halves the CoP variance.
  {
    const std::string claim = "3.3: the stance-decaying eq. 16 lowers the CoP variance against eq. 15 (thesis 1600 -> 800)";
    if (const ojson* c = table(t, "ankle_reflex_cop_variance")) {
      const double v15 = walk_value(ours(*c, 0)), v16 = walk_value(ours(*c, 1));
      f.push_back({claim, v16 < v15 ? "holds" : "does not hold",
                   "variance " + fmt(v15, 4) + " N^2 (eq. 15) vs " + fmt(v16, 4) + " N^2 (eq. 16), ratio " + fmt(v16 / v15)});
    } else f.push_back(not_run(claim));
  }
  // 3.3 eq 17 walks on for B3 in [1/1000, 2], falls for 5 and 10.
  {
    const std::string claim = "3.3: eq. 17 walks on for B3 in [1/1000, 2] and falls at once for B3 = 5 and 10";
    if (const ojson* d = table(t, "ankle_reflex_derivative")) {
      int in_range = 0, in_range_on = 0, high_fall = 0, high = 0;
      for (size_t i = 0; i < d->at("rows").size(); ++i) {
        const double b = d->at("rows")[i]["params"].value("B_ankle", kNaN);
        if (b >= 1e-3 - 1e-12 && b <= 2.0 + 1e-12) ++in_range, in_range_on += walks_on(ours(*d, i)) ? 1 : 0;
        if (b >= 5.0) ++high, high_fall += walks_on(ours(*d, i)) ? 0 : 1;
      }
      f.push_back({claim, in_range_on == in_range && high_fall == high ? "holds" : "does not hold",
                   std::to_string(in_range_on) + "/" + std::to_string(in_range) + " in-range gains walk on, " +
                       std::to_string(high_fall) + "/" + std::to_string(high) + " high gains fall; walk times: " + list_walk_times(*d)});
    } else f.push_back(not_run(claim));
  }
  // 3.4 knee alone helps, best 300..600 ms.
  {
    const std::string claim = "3.4: the knee reflex alone helps, most for durations 300-600 ms (thesis: 31-40 s against 13 s at 1 ms)";
    if (const ojson* k = table(t, "knee_reflex_duration")) {
      double best_mid = 0, shortest = kNaN;
      for (size_t i = 0; i < k->at("rows").size(); ++i) {
        const double ms = k->at("rows")[i]["params"].value("B_knee", kNaN);
        if (ms >= 300 && ms <= 600) best_mid = std::max(best_mid, walk_value(ours(*k, i)));
        if (ms <= 1.0) shortest = walk_value(ours(*k, i));
      }
      f.push_back({claim, best_mid > shortest ? "holds" : "does not hold",
                   "best 300-600 ms: " + fmt(best_mid) + " s, 1 ms: " + fmt(shortest) + " s; walk times: " + list_walk_times(*k)});
    } else f.push_back(not_run(claim));
  }
  // 3.5 combinations: ankle alone walks on; ankle+knee walks on.
  {
    const std::string claim = "3.5: the ankle reflex alone walks on at x1.1, and so does ankle + knee; hip alone helps (31 s vs 12 s)";
    if (const ojson* c = table(t, "reflex_combinations")) {
      const bool ankle = walks_on(ours(*c, 2)), ankle_knee = walks_on(ours(*c, 6));
      const bool hip_helps = walk_value(ours(*c, 1)) > walk_value(ours(*c, 0));
      f.push_back({claim, ankle && ankle_knee && hip_helps ? "holds" : "does not hold",
                   "none " + cell(ours(*c, 0)) + ", hip " + cell(ours(*c, 1)) + ", ankle " + cell(ours(*c, 2)) + ", knee " + cell(ours(*c, 3)) +
                       ", ankle+knee " + cell(ours(*c, 6)) + ", all " + cell(ours(*c, 7))});
    } else f.push_back(not_run(claim));
  }
  // 4.1 ×1.2: each alone fails, together walk on.
  {
    const std::string claim = "4.1: at x1.2 the ankle and the knee reflex alone fail, together they walk on";
    const ojson *a = table(t, "speed_1.2_ankle"), *k = table(t, "speed_1.2_knee"), *ak = table(t, "speed_1.2_ankle_knee");
    if (a && k && ak) {
      int alone_on = 0, together_on = 0;
      for (size_t i = 0; i < a->at("rows").size(); ++i) alone_on += walks_on(ours(*a, i));
      for (size_t i = 0; i < k->at("rows").size(); ++i) alone_on += walks_on(ours(*k, i));
      for (size_t i = 0; i < ak->at("rows").size(); ++i) together_on += walks_on(ours(*ak, i));
      f.push_back({claim, alone_on == 0 && together_on > 0 ? "holds" : "does not hold",
                   std::to_string(alone_on) + " single-reflex rows walk on; " + std::to_string(together_on) + " of " +
                       std::to_string(ak->at("rows").size()) + " ankle+knee rows walk on (" + list_walk_times(*ak) + ")"});
    } else f.push_back(not_run(claim));
  }
  // 4.1 ×1.3 sagittal crucial.
  {
    const std::string claim = "4.1: at x1.3 the sagittal ankle reflex is crucial (B_ankle_bis 1/3 walks on, 0 falls at 25 s)";
    if (const ojson* s = table(t, "speed_1.3_sagittal")) {
      const size_t n = s->at("rows").size();
      const bool with = walks_on(ours(*s, 8)), without = walks_on(ours(*s, n - 1));
      int on = 0;
      for (size_t i = 0; i < n; ++i) on += walks_on(ours(*s, i));
      f.push_back({claim, with && !without ? "holds" : "does not hold",
                   "1/3, 1/3, 200: " + cell(ours(*s, 8)) + "; without sagittal: " + cell(ours(*s, n - 1)) + "; " +
                       std::to_string(on) + " of " + std::to_string(n) + " rows walk on"});
    } else f.push_back(not_run(claim));
  }
  // 4.1 speed record.
  {
    const std::string claim = "4.1: the best x1.4 setting walks on (table), and x1.5 falls (15 s)";
    const ojson *s4 = table(t, "speed_1.4_sagittal"), *s5 = table(t, "speed_1.5");
    if (s4 && s5)
      f.push_back({claim, walks_on(ours(*s4, 1)) && !walks_on(ours(*s5, 0)) ? "holds" : "does not hold",
                   "x1.4 (200, 1/2, 2/5): " + cell(ours(*s4, 1)) + "; x1.5: " + cell(ours(*s5, 0))});
    else f.push_back(not_run(claim));
  }
  // Scaling law.
  {
    const std::string claim = "4.1: the speed-parameter law (B_ankle_bis x^2, B_ankle x^3, B_knee^(1/x^2)) works up to x1.4";
    if (const ojson* s = table(t, "speed_parameter_scaling_law")) {
      int on = 0;
      for (size_t i = 0; i < s->at("rows").size(); ++i) on += walks_on(ours(*s, i));
      f.push_back({claim, on == static_cast<int>(s->at("rows").size()) ? "holds" : "does not hold",
                   std::to_string(on) + " of " + std::to_string(s->at("rows").size()) + " speeds walk on: " + list_walk_times(*s)});
    } else f.push_back(not_run(claim));
  }
  // Turning radius shrinks.
  {
    const std::string claim = "4.2: the turn radius shrinks as alpha + beta grows (1.17 m -> 0.65 m)";
    if (const ojson* s = table(t, "turning")) {
      std::vector<double> ab, r;
      std::string ev;
      for (size_t i = 0; i < s->at("rows").size(); ++i) {
        const double radius = walk_value(ours(*s, i));
        ev += (i ? ", " : "") + fmt(s->at("rows")[i]["params"].value("alpha_plus_beta_rad", kNaN)) + " rad -> " + fmt(radius) + " m";
        if (std::isfinite(radius)) ab.push_back(s->at("rows")[i]["params"].value("alpha_plus_beta_rad", kNaN)), r.push_back(radius);
      }
      const double rho = ab.size() >= 2 ? spearman(ab, r) : kNaN;
      f.push_back({claim, ab.size() == s->at("rows").size() && rho < -0.99 ? "holds" : "does not hold", ev + " (Spearman " + fmt(rho) + ")"});
    } else f.push_back(not_run(claim));
  }
  // Backwards.
  {
    const std::string claim = "4.3: inverting the frequency, the robot walks backwards with ease";
    if (const ojson* b = table(t, "backwards")) {
      const ojson& res = b->at("rows")[0]["result"];
      const double d = res.contains("distance_m") && res["distance_m"].is_number() ? res["distance_m"].get<double>() : kNaN;
      f.push_back({claim, walks_on(ours(*b, 0)) && d < 0 ? "holds" : "does not hold",
                   "walk time " + cell(ours(*b, 0)) + " s, distance " + fmt(d) + " m"});
    } else f.push_back(not_run(claim));
  }
  // Slope.
  {
    const std::string claim = "4.4: with the torso reflex the robot walks up 1 and 2 degree slopes (and 3-4 with retuned gains)";
    if (const ojson* s = table(t, "slope"))
      f.push_back({claim, walks_on(ours(*s, 0)) && walks_on(ours(*s, 1)) ? "holds" : "does not hold", "walk times: " + list_walk_times(*s)});
    else f.push_back(not_run(claim));
  }
  // Gravity.
  {
    const std::string claim = "4.5: the best walking frequency scales with sqrt(g) (f ~ g^k, k = 0.5)";
    if (const ojson* s = table(t, "reduced_gravity")) {
      std::vector<double> g, fq, tg, tf;
      for (const auto& row : s->at("rows")) {
        const double gv = row["params"].value("gravity_mps2", kNaN);
        const ojson& o = row["compare"]["ours"];
        if (o.is_number() && o.get<double>() > 0) g.push_back(gv), fq.push_back(o.get<double>());
        if (row["compare"]["thesis"].is_number()) tg.push_back(gv), tf.push_back(row["compare"]["thesis"].get<double>());
      }
      if (g.size() >= 3) {
        const PowerLawFit fit = fit_power_law(g, fq);
        const PowerLawFit thesis_fit = fit_power_law(tg, tf);
        const bool decided = fit.se_k <= 0.1;
        const bool holds = std::abs(fit.k - 0.5) <= std::max(0.1, 2 * fit.se_k);
        f.push_back({claim, !decided ? "inconclusive" : holds ? "holds" : "does not hold",
                     "ours k = " + fmt(fit.k) + " +- " + fmt(fit.se_k) + " (R^2 " + fmt(fit.r_squared_log) + "); the thesis's own rows give k = " +
                         fmt(thesis_fit.k) + " +- " + fmt(thesis_fit.se_k)});
      } else {
        f.push_back({claim, "does not hold", "fewer than 3 gravities with a best frequency"});
      }
    } else f.push_back(not_run(claim));
  }
  return f;
}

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
    write_text_file(dir + "/walk_times.svg", render_svg_grid(panels, 3));
    files.push_back("walk_times.svg");
  }
  if (const ojson* s = table(t, "reduced_gravity")) {
    PlotSpec p{"best walking frequency vs gravity", "g [m/s^2]", "frequency multiplier", {}, {}};
    PlotSeries th{"thesis", {}, {}, thesis_color, 1.5, true}, us{"ours", {}, {}, ours_color, 1.5, false},
        sq{"sqrt(g / 9.81) x thesis at 9.81", {}, {}, "#7f7f7f", 1.0, true};
    for (const auto& row : s->at("rows")) {
      const double g = row["params"].value("gravity_mps2", kNaN);
      if (row["compare"]["thesis"].is_number()) th.x.push_back(g), th.y.push_back(row["compare"]["thesis"].get<double>());
      if (row["compare"]["ours"].is_number()) us.x.push_back(g), us.y.push_back(row["compare"]["ours"].get<double>());
      sq.x.push_back(g), sq.y.push_back(1.3 * std::sqrt(g / 9.81));
    }
    p.series = {th, us, sq};
    write_text_file(dir + "/reduced_gravity.svg", render_svg(p));
    files.push_back("reduced_gravity.svg");
  }
  if (const ojson* s = table(t, "turning")) {
    PlotSpec p{"turn radius vs alpha + beta", "alpha + beta [rad]", "turn radius [m]", {}, {}};
    PlotSeries th{"thesis", {}, {}, thesis_color, 1.5, true}, us{"ours", {}, {}, ours_color, 1.5, false};
    for (const auto& row : s->at("rows")) {
      const double ab = row["params"].value("alpha_plus_beta_rad", kNaN);
      if (row["compare"]["thesis"].is_number()) th.x.push_back(ab), th.y.push_back(row["compare"]["thesis"].get<double>());
      if (row["compare"]["ours"].is_number()) us.x.push_back(ab), us.y.push_back(row["compare"]["ours"].get<double>());
    }
    p.series = {th, us};
    write_text_file(dir + "/turning.svg", render_svg(p));
    files.push_back("turning.svg");
  }
  return files;
}

std::string render_report(const TablesById& t, const std::vector<std::string>& order, const ojson& run,
                          const std::vector<Finding>& findings, const std::vector<std::string>& figures,
                          const std::string& extra_markdown) {
  std::ostringstream o;
  o << "# Reproduction of the thesis tables\n\n";
  o << "Produced by `" << run.value("command", "walker reproduce") << "`; never edited by hand.\n\n";
  o << "| | |\n|---|---|\n";
  for (const char* k : {"git_commit", "date_utc", "build_type", "threads"})
    if (run["context"].contains(k)) o << "| " << k << " | " << cell(run["context"][k]) << " |\n";
  o << "| trials | " << cell(run["jobs"]) << " (" << cell(run["evaluated"]) << " run, " << cell(run["resumed"]) << " resumed) |\n";
  o << "| wall time | " << cell(run["wall_time_s"]) << " s |\n";
  o << "| physics | " << run["context"]["physics"].dump() << " |\n\n";
  o << "## How to read this\n\n"
       "- **Walk time** is counted from the start of the CPG (after a 0.5 s settle) to the fall; `∞` means the robot was "
       "still walking when the trial ended (60 s, the thesis's \"ever, for us, means at least one minute\").\n"
       "- **Repeats**: each trial row runs at three CPG start phases (0, 2π/3, 4π/3 rad); the table shows the median "
       "(∞ when the median trial walks on) and the share of the three that walk on. Walk times near a stability "
       "boundary are chaotic (sim/README.md), so one trial is one sample.\n"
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
  o << "## Summary\n\n| table | section | rows | walks-on agreement | rank correlation |\n|---|---|---|---|---|\n";
  for (const auto& id : order) {
    const auto it = t.find(id);
    if (it == t.end()) continue;
    const ojson& a = it->second["agreement"];
    o << "| [" << id << "](#" << id << ") | " << cell(it->second["section"]) << " | " << it->second["rows"].size() << " | "
      << (a.contains("walks_on_agreement_share") ? fmt(a["walks_on_agreement_share"].get<double>()) : "–") << " | "
      << cell(a.value("rank_correlation", ojson(nullptr))) << " |\n";
  }
  o << "\n## The thesis's findings, checked\n\n| finding | verdict | our evidence |\n|---|---|---|\n";
  for (const auto& f : findings) o << "| " << f.claim << " | **" << f.verdict << "** | " << f.evidence << " |\n";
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
    o << "\n### " << id << "\n\n" << "Section " << cell(tbl["section"]) << ". " << tbl.value("about", "") << "\n\n";
    if (!tbl["assumptions"].empty()) {
      o << "Assumptions:\n";
      for (const auto& a : tbl["assumptions"]) o << "- " << a.get<std::string>() << "\n";
      o << "\n";
    }
    o << "| row | parameters | thesis " << tbl.value("thesis_key", "") << " | ours " << tbl.value("measure", "")
      << " | walks on | status |\n|---|---|---|---|---|---|\n";
    for (const auto& row : tbl["rows"]) {
      std::string params;
      for (const auto& [k, v] : row["params"].items()) params += (params.empty() ? "" : ", ") + k + " = " + cell(v);
      if (row.contains("label")) params = row["label"].get<std::string>() + (params.empty() ? "" : ": " + params);
      o << "| " << row["row"] << " | " << (params.empty() ? "–" : params) << " | " << cell(row["compare"]["thesis"]) << " | "
        << cell(row["compare"]["ours"]) << " | "
        << (row.contains("walks_on_share") ? fmt(row["walks_on_share"].get<double>() * row["repeats"].size(), 2) + "/" +
                                                 std::to_string(row["repeats"].size())
                                           : "–")
        << " | " << cell(row.value("status", ojson(""))) << " |\n";
    }
    const ojson& a = tbl["agreement"];
    o << "\nAgreement: walks-on " << (a.contains("walks_on_agreement_share") ? fmt(a["walks_on_agreement_share"].get<double>()) : "–")
      << ", rank correlation " << cell(a.value("rank_correlation", ojson(nullptr))) << ".\n";
    for (const auto& r : tbl.value("replays", ojson::array()))
      o << "\nReplay: [row " << r["row"] << ", " << r.value("why", "") << "](" << r.value("file", "") << ") ("
        << (r.value("status", "") == "walking" ? "walks all its " : r.value("status", "") + " after ")
        << cell(r.value("walk_time_s", ojson(nullptr))) << " s; a page that opens offline in a browser).\n";
  }
  return o.str();
}

}  // namespace walker
