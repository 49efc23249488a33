#include "experiments/report/records_report.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/number_format.hpp"
#include "search/result_table.hpp"
#include "core/math_constants.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

// A number as put_number wrote it (null + status -> NaN); absent or not a number -> NaN.
double num(const ojson& obj, const std::string& key) {
  if (!obj.is_object() || !obj.contains(key)) return kNaN;
  const ojson& v = obj.at(key);
  return v.is_number() ? v.get<double>() : kNaN;
}

std::string str(const ojson& obj, const std::string& key) {
  return obj.is_object() && obj.contains(key) && obj.at(key).is_string() ? obj.at(key).get<std::string>() : "";
}

// {"B_ankle": 0.1234, ...} -> "B_ankle 0.123, ..."
std::string params(const ojson& p) {
  std::string s;
  if (!p.is_object()) return "–";
  for (const auto& [k, v] : p.items()) s += (s.empty() ? "" : ", ") + k + " " + (v.is_number() ? significant_text(v.get<double>()) : v.dump());
  return s;
}

std::string walk_times(const ojson& arr) {
  std::string s;
  if (!arr.is_array()) return "–";
  for (const auto& v : arr) s += (s.empty() ? "" : ", ") + (v.is_number() ? significant_text(v.get<double>(), 3) : std::string("–"));
  return s;
}

bool load(const std::string& path, ojson& out, std::string& error) {
  if (!std::filesystem::exists(path)) {
    error = "not run yet (no " + path + ")";
    return false;
  }
  try {
    out = read_json_file(path);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

void records_part(std::ostringstream& o, const ojson& doc) {
  const ojson& st = doc.value("settings", ojson::object());
  if (st.value("quick", false)) o << "**Smoke run (--quick): not a result.**\n\n";
  o << "Each record is climbed level by level (speed up, slope up, gravity down), optimising the gains at every "
       "level (budget "
    << st.value("budget_per_level", 0) << " evaluations, " << significant_text(num(st, "search_duration_s")) << " s trials in the search, "
    << "the best " << st.value("finalists", 0) << " re-run at " << significant_text(num(st, "final_duration_s"))
    << " s). A level passes when that final trial walks the whole duration and moves forward at least "
    << significant_text(num(st, "min_progress_mps")) << " m/s on average (the turn: a fitted radius, and an arc |heading| × radius at least as long). *Robust* also needs "
    << significant_text(100 * num(st, "robust_share")) << " % of the re-evaluations at other CPG start phases to walk on.\n\n";
  o << "| Record | Thesis (its own numbers) | Ours | Ours, robust | Setting of our record | Re-evaluation (start phases) | Levels tried |\n";
  o << "|---|---|---|---|---|---|---|\n";
  for (const ojson& r : doc.value("records", ojson::array())) {
    const ojson& ours = r.value("ours", ojson::object());
    const ojson& rec = r.value("record", ojson());
    const std::string unit = str(r, "unit");
    std::string setting = "–", reeval = "–";
    if (rec.is_object()) {
      setting = params(rec.value("params", ojson()));
      const ojson& re = rec.value("reevaluation", ojson::object());
      std::string times;
      for (const auto& c : re.value("per_condition", ojson::array()))
        for (const auto& t : c.value("trials", ojson::array())) {
          times += (times.empty() ? "" : ", ") + significant_text(num(t, "walk_time_s"), 3);
          if (r.value("goal", "") == "tight_turn" && std::isfinite(num(t, "turn_radius_m")))
            times += " (r " + significant_text(num(t, "turn_radius_m"), 2) + " m)";
        }
      reeval = std::to_string(re.value("walks", 0)) + "/" + std::to_string(re.value("trials", 0)) + " walk on; " + times + " s";
      const ojson& ft = rec.value("final_trial", ojson::object());
      setting += "; final trial " + significant_text(num(ft, "walk_time_s")) + " s, " + significant_text(num(ft, "distance_m")) + " m";
      if (!str(rec, "replay").empty()) setting += " ([replay](" + str(rec, "replay") + "))";
    }
    std::string levels;
    // The level setting is each level's first key (records_study.cpp writes it before "passes");
    // a record without levels (the turn) starts with "passes".
    std::string level_key;
    const ojson& all_levels = r.value("levels", ojson::array());
    if (!all_levels.empty() && all_levels.front().is_object() && !all_levels.front().empty() &&
        all_levels.front().begin().key() != "passes")
      level_key = all_levels.front().begin().key();
    for (const auto& L : r.value("levels", ojson::array())) {
      const std::string mark = L.value("passes", false) ? "✓" : "✗";
      const ojson& fin = L.value("final", ojson::object());
      const std::string how = str(fin, "status") == "walking" ? "" : str(fin, "status") + " at ";
      levels += (levels.empty() ? "" : ", ") + (level_key.empty() ? std::string("") : significant_text(num(L, level_key)) + " ") + mark +
                " (" + how + significant_text(num(fin, "walk_time_s"), 4) + " s)";
    }
    const double v = num(ours, "value"), rv = num(ours, "robust_value");
    o << "| " << str(r, "title") << " | " << str(r.value("thesis", ojson::object()), "text") << " | "
      << (std::isfinite(v) ? significant_text(v) + " " + unit : "none passed") << " | "
      << (std::isfinite(rv) ? significant_text(rv) + " " + unit : "none") << " | " << setting << " | " << reeval << " | " << levels
      << " |\n";
  }
  const ojson& t = doc.value("timing", ojson::object());
  o << "\nRun: " << t.value("evaluations", 0) << " evaluations, " << t.value("trials", 0) << " trials, "
    << significant_text(num(t, "wall_time_s"), 4) << " s wall on " << t.value("threads", 0) << " threads.\n\n";
}

void scaling_part(std::ostringstream& o, const ojson& doc) {
  const ojson& st = doc.value("settings", ojson::object());
  if (st.value("quick", false)) o << "**Smoke run (--quick): not a result.**\n\n";
  o << "At each speed (" << walk_times(st.value("grid", ojson::array())) << ") and each held-out speed, (B_ankle, "
       "B_knee, B_ankle_bis) were optimised "
    << st.value("seeds", 0) << " times (seeds " << st.value("first_seed", 0) << "..), budget " << st.value("budget", 0)
    << " evaluations of " << significant_text(num(st, "search_duration_s")) << " s trials, the best " << st.value("finalists", 0)
    << " re-run at " << significant_text(num(st, "final_duration_s")) << " s; ankle, knee and sagittal reflexes on. Fit criterion: "
    << str(st, "fit_criterion") << ".\n\n";
  o << "| Speed | Optima walking | Thesis scheme's gains: walk time (s), start-phase share |\n|---|---|---|\n";
  for (const auto& s : doc.value("speeds", ojson::array())) {
    const ojson& th = s.value("thesis_scheme", ojson::object());
    o << "| " << significant_text(num(s, "speed"), 4) << " | " << s.value("optima_walking", 0) << "/" << s.value("optima", 0) << " | "
      << walk_times(th.value("final_walk_time_s", ojson())) << "; " << significant_text(100 * num(th, "check_walk_share")) << " % |\n";
  }
  const ojson& fk = doc.value("fits", ojson::object()).value("B_knee", ojson::object());
  if (fk.contains("speed_range"))
    o << "\nThe fits use the " << fk.value("points", 0) << " walking optima, at speeds " << walk_times(fk.at("speed_range"))
      << " only; outside that range the curves are extrapolations.\n";
  o << "\n| Gain | Thesis scheme | Thesis exponent (power-law equivalent over our speeds) | Ours: k ± se (pooled fit, n) | "
       "Ours: k over seeds (mean ± std, n) | Thesis form fitted to ours | Thesis's value of it | Ours / thesis (geometric mean) |\n";
  o << "|---|---|---|---|---|---|---|---|\n";
  const ojson& fits = doc.value("fits", ojson::object());
  for (const char* g : {"B_ankle", "B_knee", "B_ankle_bis"}) {
    const ojson& f = fits.value(g, ojson::object());
    const ojson& pl = f.value("power_law", ojson::object());
    const ojson& sp = f.value("seed_spread", ojson::object());
    const ojson& tf = f.value("thesis_form_fit", ojson::object());
    const ojson& ts = f.value("thesis_scheme", ojson::object());
    std::string pooled = std::isfinite(num(pl, "k")) ? significant_text(num(pl, "k")) + " ± " + significant_text(num(pl, "se_k"), 2) + " (n " +
                                                           std::to_string(pl.value("n", 0)) + ")"
                                                     : (pl.contains("error") ? str(pl, "error") : str(f, "note"));
    std::string seeds = std::isfinite(num(sp, "mean_k")) ? significant_text(num(sp, "mean_k")) + " ± " + significant_text(num(sp, "std_k"), 2) +
                                                               " (n " + std::to_string(sp.value("n", 0)) + ")"
                                                         : str(sp, "note");
    const bool knee = std::string(g) == "B_knee";
    std::string form = tf.contains("form") ? str(tf, "form") + ": " + (knee ? "base " + significant_text(num(tf, "base")) : "c " + significant_text(num(tf, "c"))) +
                                                 ", R² " + significant_text(num(tf, "r_squared"), 2)
                                           : "–";
    std::string thesis_val = knee ? "base 500" : "c 0.1";
    o << "| " << g << " | " << (ts.contains("formula") ? str(ts, "formula") : "–") << " | "
      << significant_text(num(ts, "power_law_k_equivalent")) << " | " << pooled << " | " << seeds << " | " << form << " | "
      << thesis_val << " | " << significant_text(num(ts, "geometric_mean_ratio_ours_to_thesis")) << " |\n";
  }
  o << "\nHeld-out speeds: each law's gains against the gains optimised there, all re-run at "
    << significant_text(num(st, "final_duration_s")) << " s at the search phase(s) and at the check phases ("
    << walk_times(st.value("check_phases_rad", ojson::array())) << " rad). " << str(doc, "heldout_criterion") << ".\n\n";
  o << "| Speed | Optimised there (per seed: final walk s; check share; mean check score) | Power law | Thesis form fit | Thesis scheme |\n";
  o << "|---|---|---|---|---|\n";
  auto cell = [](const ojson& e) -> std::string {
    if (!e.is_object() || !e.contains("final_walk_time_s")) return e.is_object() && e.contains("note") ? str(e, "note") : "–";
    std::string s = walk_times(e.at("final_walk_time_s")) + " s; " + significant_text(100 * num(e, "check_walk_share")) + " %; " +
                    significant_text(num(e, "check_mean_score"));
    if (e.contains("walks_as_well_as_optimised"))
      s += e.at("walks_as_well_as_optimised").get<bool>() ? " (as well: yes)" : " (as well: no)";
    return s;
  };
  for (const auto& h : doc.value("heldout", ojson::array())) {
    std::string opt;
    for (const auto& e : h.value("optimised", ojson::array())) opt += (opt.empty() ? "" : " / ") + cell(e);
    if (h.contains("note")) opt += " (" + str(h, "note") + ")";
    o << "| " << significant_text(num(h, "speed"), 4) << " | " << opt << " | " << cell(h.value("power_law", ojson())) << " | "
      << cell(h.value("thesis_form_fit", ojson())) << " | " << cell(h.value("thesis_scheme", ojson())) << " |\n";
  }
  const ojson& t = doc.value("timing", ojson::object());
  o << "\nRun: " << t.value("optimisations", 0) << " optimisations, " << t.value("evaluations", 0) << " evaluations, "
    << t.value("trials", 0) << " trials, " << significant_text(num(t, "wall_time_s"), 4) << " s wall on " << t.value("threads", 0)
    << " threads. Figure: figures/scaling_laws.svg.\n\n";
}

}  // namespace

std::string render_records_section(const std::string& results_dir) {
  std::ostringstream o;
  o << "## Records and speed-parameter scaling laws (optimised gains)\n\n";
  o << "### Records against the thesis\n\n";
  ojson doc;
  std::string error;
  if (load(results_dir + "/records.json", doc, error)) {
    try {
      records_part(o, doc);
    } catch (const std::exception& e) {
      o << "records.json could not be read: " << e.what() << "\n\n";
    }
  } else {
    o << error << "\n\n";
  }
  o << "### Speed-parameter scaling laws\n\n";
  if (load(results_dir + "/scaling_laws.json", doc, error)) {
    try {
      scaling_part(o, doc);
    } catch (const std::exception& e) {
      o << "scaling_laws.json could not be read: " << e.what() << "\n\n";
    }
  } else {
    o << error << "\n\n";
  }
  return o.str();
}

}  // namespace walker
