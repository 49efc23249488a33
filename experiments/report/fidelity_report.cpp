#include "experiments/report/fidelity_report.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/number_format.hpp"
#include "experiments/report/failing_findings.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

std::string pct(double v) { return fixed_text(100.0 * v, 0) + " %"; }

// "a/b (x %)" or "–" when the group was not run.
std::string ratio(const ojson& g, const char* part, const char* whole) {
  if (!g.value("run", false) || g.value(whole, 0) == 0) return "–";
  const int a = g.value(part, 0), b = g.value(whole, 0);
  return std::to_string(a) + "/" + std::to_string(b) + " (" + pct(static_cast<double>(a) / b) + ")";
}

const ojson* find_model(const ojson& f, const std::string& id) {
  for (const auto& m : f["models"])
    if (m["id"] == id) return &m;
  return nullptr;
}

std::string goal_mark(bool met) { return met ? "met" : "**not met**"; }

}  // namespace

std::string render_fidelity_section(const std::string& dir) {
  const std::string path = dir + "/fidelity.json";
  if (!std::filesystem::exists(path)) return "";
  const ojson f = read_json_file(path);
  const ojson* chosen = find_model(f, f.value("chosen", ""));
  const ojson* baseline = find_model(f, f.value("baseline", ""));
  if (!chosen || !baseline) return "";
  std::ostringstream o;
  o << "## Fidelity: the model under which the thesis's findings hold\n\n";
  o << "Produced by `" << f.value("command", "walker fidelity") << "` from the design in "
    << "[experiments/data/studies/fidelity.json](../experiments/data/studies/fidelity.json): " << f["models"].size() << " models, "
    << f.value("trials", 0) << " trials, " << significant_text(f.value("wall_time_s", 0.0), 4) << " s of trials"
    << (f.value("quick", false) ? " (**--quick**: a smoke version, not a result)" : "") << ". Every row at "
    << f["design"].value("repeats", 3) << " start phases, rows whose phases disagree at "
    << f["design"].value("fragile_repeats", 6) << ".\n\n";
  o << "**Criterion**, stated in the design file before the study ran: " << f.value("criterion", "") << "\n\n";
  for (const auto& a : f["design"].value("amendments", ojson::array()))
    o << "**Amendment to the design:** " << a.get<std::string>() << "\n\n";
  if (f.contains("sanity")) {
    o << "**Sanity conditions**, stated in the design file before the study ran, without the thesis's tables: "
      << f["sanity"].get<std::string>() << "\n\n";
    std::string failed;
    int checked = 0;
    for (const auto& m : f["models"]) {
      if (!m.contains("sanity")) continue;
      ++checked;
      if (m["sanity"].value("passed", true)) continue;
      std::string why;
      for (const auto& x : m["sanity"]["failures"]) why += (why.empty() ? "" : "; ") + x.get<std::string>();
      failed += "| " + m.value("id", "") + " | " + m.value("label", "") + " | " + significant_text(m.value("score", 0.0)) +
                " | " + why + " |\n";
    }
    o << checked << " models were checked (those the climb or the choice could take); "
      << (failed.empty() ? "all passed.\n\n"
                         : "these failed and could not be chosen:\n\n| model | settings | S_cal | failed |\n|---|---|---|---|\n" +
                               failed + "\n");
  }
  o << "**Chosen model:** " << chosen->value("label", "") << " (" << chosen->value("id", "") << ", S_cal "
    << significant_text(chosen->value("score", 0.0)) << "). Today's model before the study, " << baseline->value("label", "")
    << ", scores S_cal " << significant_text(baseline->value("score", 0.0)) << ".\n\n";

  // The scores, calibration and held-out apart, against the goals.
  o << "| | model | calibration tables (2.5-3.5) | held-out tables (4.1-4.5) |\n|---|---|---|---|\n";
  for (const auto& id : f["judged"]) {
    const ojson* m = find_model(f, id.get<std::string>());
    if (!m) continue;
    const std::string name = m == chosen ? "**chosen**" : m == baseline ? "baseline"
                             : m->value("stage", "") == "named" ? "named in the design" : "next best";
    o << "| " << name << " | " << m->value("label", "") << " | | |\n";
    o << "| | thesis walks-on rows that walk on (goal >= 80 %) | "
      << ratio((*m)["calibration"], "ours_walk_on_of_those", "thesis_walks_on_rows") << " | "
      << ratio((*m)["heldout"], "ours_walk_on_of_those", "thesis_walks_on_rows") << " |\n";
    o << "| | walks-on agreement, all rows (goal >= 80 %) | " << ratio((*m)["calibration"], "rows_agree", "rows_compared")
      << " | " << ratio((*m)["heldout"], "rows_agree", "rows_compared") << " |\n";
    o << "| | findings that hold | " << ratio((*m)["calibration"], "findings_held", "findings") << " | "
      << ratio((*m)["heldout"], "findings_held", "findings") << " |\n";
    o << "| | fragile rows (0 < walks-on share <= 1/2) | " << (*m)["calibration"].value("fragile_rows", 0) << " | "
      << ((*m)["heldout"].value("run", false) ? std::to_string((*m)["heldout"].value("fragile_rows", 0)) : "–") << " |\n";
  }
  const ojson& cc = (*chosen)["calibration"];
  const ojson& ch = (*chosen)["heldout"];
  const int held = cc.value("findings_held", 0) + ch.value("findings_held", 0);
  const int total = cc.value("findings", 0) + ch.value("findings", 0);
  o << "\nGoals for the chosen model: thesis walks-on rows walking on >= 80 %: calibration "
    << goal_mark(cc.value("walks_on_share_of_thesis_rows", 0.0) >= 0.8) << ", held-out "
    << goal_mark(ch.value("walks_on_share_of_thesis_rows", 0.0) >= 0.8) << "; walks-on agreement >= 80 %: calibration "
    << goal_mark(cc.value("walks_on_agreement", 0.0) >= 0.8) << ", held-out "
    << goal_mark(ch.value("walks_on_agreement", 0.0) >= 0.8) << "; >= 11 of the 14 findings: " << held << " of " << total
    << " (" << goal_mark(held >= 11) << "). The scaling-law goal is judged in the scaling-law section below.\n\n";

  // Every finding, and under which models it holds.
  o << "### Each finding, and the models under which it holds\n\n| finding | chosen | baseline | holds under |\n|---|---|---|---|\n";
  std::map<std::string, std::vector<std::string>> holds_under;
  std::map<std::string, int> runs;
  std::vector<std::pair<std::string, std::string>> failing;  // holds under no model
  for (const auto& m : f["models"])
    for (const auto& [fid, v] : m["findings"].items()) {
      ++runs[fid];
      if (v["verdict"] == "holds") holds_under[fid].push_back(m["id"].get<std::string>());
    }
  for (const auto& [fid, v] : (*chosen)["findings"].items()) {
    const ojson& b = (*baseline)["findings"];
    std::string under;
    for (const auto& id : holds_under[fid]) under += (under.empty() ? "" : ", ") + id;
    o << "| " << fid << " | **" << v["verdict"].get<std::string>() << "**: " << v["evidence"].get<std::string>() << " | "
      << (b.contains(fid) ? b[fid]["verdict"].get<std::string>() : "–") << " | "
      << (under.empty() ? "none of the " + std::to_string(runs[fid]) + " models that ran it"
                        : std::to_string(holds_under[fid].size()) + " of " + std::to_string(runs[fid]) + ": " + under)
      << " |\n";
    if (holds_under[fid].empty()) failing.emplace_back(fid, v["evidence"].get<std::string>());
  }
  o << "\n" << render_failing_findings(failing, dir);

  // Sensitivity.
  o << "### Sensitivity around the chosen model (one reading at a time)\n\n"
       "| change | findings flipped | calibration agreement change | held-out agreement change |\n|---|---|---|---|\n";
  for (const auto& s : f["sensitivity"]) {
    std::string flips;
    for (const auto& x : s["findings_flipped"]) flips += (flips.empty() ? "" : ", ") + x.get<std::string>();
    o << "| " << s.value("change", "") << " | " << (flips.empty() ? "none" : flips) << " | "
      << significant_text(100 * s.value("calibration_agreement_delta", 0.0), 2) << " pp | "
      << significant_text(100 * s.value("heldout_agreement_delta", 0.0), 2) << " pp |\n";
  }

  // The whole matrix.
  o << "\n### The matrix: every model of the study\n\nS_cal by the criterion; walks-on = thesis walks-on rows that walk "
       "on; agree = walks-on agreement over all rows; findings = findings that hold. Held-out columns only for the "
       "models judged there.\n\n| model | stage | settings | S_cal | cal walks-on | cal agree | cal findings | held-out walks-on "
       "| held-out agree | held-out findings |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<const ojson*> ms;
  for (const auto& m : f["models"]) ms.push_back(&m);
  std::stable_sort(ms.begin(), ms.end(), [](const ojson* a, const ojson* b) { return a->value("score", 0.0) > b->value("score", 0.0); });
  for (const ojson* m : ms) {
    o << "| " << m->value("id", "") << " | " << m->value("stage", "") << " | "
      << (m->contains("change") ? (*m)["parent"].get<std::string>() + " + " + (*m)["change"].get<std::string>()
                                : m->value("label", ""))
      << " | " << significant_text(m->value("score", 0.0)) << " | "
      << ratio((*m)["calibration"], "ours_walk_on_of_those", "thesis_walks_on_rows") << " | "
      << ratio((*m)["calibration"], "rows_agree", "rows_compared") << " | "
      << ratio((*m)["calibration"], "findings_held", "findings") << " | "
      << ratio((*m)["heldout"], "ours_walk_on_of_those", "thesis_walks_on_rows") << " | "
      << ratio((*m)["heldout"], "rows_agree", "rows_compared") << " | "
      << ratio((*m)["heldout"], "findings_held", "findings") << " |\n";
  }
  return o.str();
}

}  // namespace walker
