#include "experiments/studies/fidelity_study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/config_reader.hpp"
#include "core/earlier_results.hpp"
#include "core/output_folder.hpp"
#include "core/data_paths.hpp"
#include "core/usage_error.hpp"
#include "core/output_folder.hpp"
#include "experiments/spec/experiment_spec.hpp"
#include "experiments/studies/reproduction.hpp"
#include "experiments/studies/run_identity.hpp"
#include "experiments/studies/sanity.hpp"
#include "experiments/spec/sweep_axes.hpp"
#include "experiments/studies/table_runner.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// --- Scores ---------------------------------------------------------------------------------

double criterion_score(const GroupScore& c, double agreement_weight, double walks_on_weight, double findings_weight) {
  return agreement_weight * c.agreement() + walks_on_weight * c.walks_on_share() + findings_weight * c.findings_share();
}

ModelScores score_model(const TablesById& tables, const std::vector<ExperimentSpec>& specs,
                        const std::vector<std::string>& calibration, const std::vector<std::string>& heldout) {
  ModelScores out;
  auto group_of = [&](const std::string& id) -> GroupScore* {
    if (std::find(calibration.begin(), calibration.end(), id) != calibration.end()) return &out.calibration;
    if (std::find(heldout.begin(), heldout.end(), id) != heldout.end()) return &out.heldout;
    return nullptr;
  };
  std::map<GroupScore*, std::pair<double, int>> rank;  // sum, count
  for (const auto& [id, t] : tables) {
    GroupScore* g = group_of(id);
    if (!g) continue;
    g->run = true;
    for (const auto& row : t["rows"]) {
      const ojson& c = row["compare"];
      if (c.contains("agree_walks_on")) {
        ++g->rows_compared;
        g->rows_agree += c["agree_walks_on"].get<bool>() ? 1 : 0;
      }
      if (c["thesis"].is_string() && c["thesis"].get<std::string>() == "inf") {
        ++g->thesis_walks_on;
        g->ours_walk_on_of_those += row.value("status", "") == "walking" ? 1 : 0;
      }
      const double share = row.value("walks_on_share", 0.0);
      if (share > 0.0 && share <= 0.5) ++g->fragile_rows;
    }
    const ojson& a = t["agreement"];
    if (a.contains("rank_correlation") && a["rank_correlation"].is_number()) {
      rank[g].first += a["rank_correlation"].get<double>();
      ++rank[g].second;
    }
  }
  for (const auto& [g, sc] : rank) g->rank_correlation_mean = sc.second ? sc.first / sc.second : 0.0;
  out.findings = check_findings(specs, tables);
  for (const Finding& f : out.findings) {
    GroupScore* g = group_of(f.spec);
    if (!g || f.verdict == "not run") continue;
    ++g->findings;
    g->findings_held += f.verdict == "holds" ? 1 : 0;
  }
  return out;
}

namespace {

// --- The study file ---------------------------------------------------------------------------

struct OneAtATime {
  std::string name;
  std::vector<nlohmann::json> values;
};

struct Study {
  std::vector<std::string> calibration, heldout;
  std::string criterion_text;
  double agreement_weight = 0.5, walks_on_weight = 0.0, findings_weight = 0.5;
  int repeats = 3, fragile_repeats = 6;
  std::vector<std::pair<std::string, nlohmann::json>> baseline;  // the model before the study
  std::vector<SweepRow> screening;
  std::size_t refine_top = 2, heldout_top = 3;
  std::vector<std::vector<std::pair<std::string, nlohmann::json>>> also_judged;  // more models for C
  int refine_rounds = 1;  // > 1: climb, one change a round, while a change raises S_cal
  std::vector<OneAtATime> refine, sensitivity;
  std::vector<std::string> sensitivity_exclude;
  std::optional<SanityDesign> sanity;  // conditions a model must pass to be chosen
  nlohmann::json source;
};

std::vector<OneAtATime> read_oat(ConfigReader& parent, const std::string& key) {
  std::vector<OneAtATime> out;
  for (ConfigReader item : parent.children(key)) {
    const nlohmann::json& j = item.node();
    if (j.size() != 1 || !j.begin().value().is_array() || j.begin().value().empty())
      throw ConfigError(item.file(), item.path(), "one setting with a non-empty list of values, e.g. {\"knee_leg\": [\"swing\"]}");
    OneAtATime o;
    o.name = j.begin().key();
    if (!trial_registry()->find(o.name)) item.fail(o.name, "unknown setting");
    TrialSetup check;
    for (const auto& v : j.begin().value()) {
      try {
        check.set_json(o.name, v);
      } catch (const std::invalid_argument& e) {
        item.fail(o.name, e.what());
      }
      o.values.push_back(v);
    }
    item.allow({o.name});
    out.push_back(std::move(o));
  }
  return out;
}

Study read_study(const std::string& path, const std::vector<std::string>& table_ids) {
  ConfigReader cfg = ConfigReader::from_file(path);
  Study s;
  s.source = cfg.node();
  cfg.string("id", "");
  cfg.string("about", "");
  cfg.strings("amendments");
  auto tables = [&](const std::string& key) {
    cfg.require(key);
    std::vector<std::string> v = cfg.strings(key);
    for (const auto& id : v)
      if (std::find(table_ids.begin(), table_ids.end(), id) == table_ids.end()) cfg.fail(key, "'" + id + "' is not a thesis table");
    return v;
  };
  s.calibration = tables("calibration");
  s.heldout = tables("heldout");
  for (const auto& id : s.calibration)
    if (std::find(s.heldout.begin(), s.heldout.end(), id) != s.heldout.end())
      cfg.fail("heldout", "'" + id + "' is also a calibration table");
  ConfigReader crit = cfg.child("criterion");
  crit.require("text");
  s.criterion_text = crit.string("text", "");
  s.agreement_weight = crit.number("agreement_weight", 0.5, 0.0, 1.0);
  s.walks_on_weight = crit.number("walks_on_weight", 0.0, 0.0, 1.0);
  s.findings_weight = crit.number("findings_weight", 0.5, 0.0, 1.0);
  s.repeats = cfg.integer("repeats", 3, 1, 64);
  s.fragile_repeats = cfg.integer("fragile_repeats", 6, 0, 64);
  cfg.require("baseline");
  {
    ConfigReader base = cfg.child("baseline");
    TrialSetup check;
    for (const auto& [name, v] : base.node().items()) {
      if (!trial_registry()->find(name)) base.fail(name, "unknown setting");
      try {
        check.set_json(name, v);
      } catch (const std::invalid_argument& e) {
        base.fail(name, e.what());
      }
      s.baseline.emplace_back(name, v);
    }
    base.allow([&] {
      std::vector<std::string> names;
      for (const auto& [n, v] : s.baseline) names.push_back(n);
      return names;
    }());
  }
  cfg.require("screening");
  s.screening = expand_sweep(cfg.child("screening"), kMaxSpecRows);  // models, each a whole run of tables
  ConfigReader refine = cfg.child("refine");
  s.refine_top = static_cast<std::size_t>(refine.integer("top", 2, 1, 100));
  s.refine_rounds = refine.integer("rounds", 1, 1, 20);
  s.refine = read_oat(refine, "one_at_a_time");
  ConfigReader judged = cfg.child("heldout_models");
  s.heldout_top = static_cast<std::size_t>(judged.integer("top", 3, 0, 100));
  for (ConfigReader m : judged.children("also")) {
    std::vector<std::pair<std::string, nlohmann::json>> settings;
    TrialSetup check;
    for (const auto& [name, v] : m.node().items()) {
      if (!trial_registry()->find(name)) m.fail(name, "unknown setting");
      try {
        check.set_json(name, v);
      } catch (const std::invalid_argument& e) {
        m.fail(name, e.what());
      }
      settings.emplace_back(name, v);
      m.allow({name});
    }
    s.also_judged.push_back(std::move(settings));
  }
  if (cfg.has("sanity")) {
    ConfigReader sanity = cfg.child("sanity");
    s.sanity = read_sanity_design(sanity);
  }
  ConfigReader sens = cfg.child("sensitivity");
  s.sensitivity_exclude = sens.strings("exclude");
  s.sensitivity = read_oat(sens, "one_at_a_time");
  cfg.finish();
  return s;
}

// --- Models -------------------------------------------------------------------------------------

struct Model {
  std::string id;
  std::string stage;
  std::string parent;  // refine / sensitivity: the model it changes
  std::string change;  // "knee_leg swing"
  TrialSetup setup;    // the model settings, explicit
  TablesById tables;   // compact tables by id, as run
  ModelScores scores;
  double score = 0.0;
  std::optional<SanityVerdict> sanity;  // checked when the model could be chosen
};

std::string value_text(const TrialSetup& s, const std::string& name) {
  return setting_value_text(*s.registry().find(name), s.value(name));
}

// The settings in which a model differs from the baseline (every model starts from it).
std::string label_of(const TrialSetup& s, const TrialSetup& baseline) {
  std::string out;
  for (const Setting& st : s.registry().settings())
    if (s.is_explicit(st.name) && (!baseline.is_explicit(st.name) || s.value(st.name) != baseline.value(st.name)))
      out += (out.empty() ? "" : ", ") + st.name + " " + value_text(s, st.name);
  return out.empty() ? "the baseline" : out;
}

ojson explicit_json(const TrialSetup& s) {
  ojson out = ojson::object();
  for (const Setting& st : s.registry().settings()) {
    if (!s.is_explicit(st.name)) continue;
    const double v = s.value(st.name);
    if (st.kind == SettingKind::number) out[st.name] = v;
    else if (st.kind == SettingKind::flag) out[st.name] = v != 0.0;
    else out[st.name] = setting_value_text(st, v);
  }
  return out;
}

std::string key_of(const TrialSetup& s) { return s.to_json(false).dump(); }

// A spec whose base carries the model's settings (rows are applied on it as usual).
// A model setting that cannot act under the model itself (not a reflex's: cpg_start with
// alpha_source file) stays out, as a setting that does nothing would be refused.
ExperimentSpec with_model(const ExperimentSpec& spec, const TrialSetup& model) {
  ExperimentSpec out = spec;
  if (!out.base.is_object()) out.base = nlohmann::json::object();
  for (const Setting& st : model.registry().settings()) {
    if (!model.is_explicit(st.name) || (st.owner.empty() && !model.in_effect(st.name))) continue;
    const double v = model.value(st.name);
    nlohmann::json j;
    if (st.kind == SettingKind::number) j = v;
    else if (st.kind == SettingKind::flag) j = v != 0.0;
    else j = setting_value_text(st, v);
    out.base[st.section][st.name] = j;
  }
  return out;
}

// What a table keeps in the study: enough for the scores, the findings and the report.
ojson compact(const ojson& table) {
  ojson t;
  for (const char* k : {"id", "section", "measure", "swept", "agreement"})
    if (table.contains(k)) t[k] = table[k];
  ojson rows = ojson::array();
  for (const auto& r : table["rows"]) {
    ojson c;
    for (const char* k : {"row", "label", "values", "status", "walks_on_share", "trial_duration_s", "compare"})
      if (r.contains(k)) c[k] = r[k];
    ojson reps = ojson::array();
    if (r.contains("repeats"))
      for (const auto& rep : r["repeats"]) {
        ojson x;
        for (const char* k : {"start_phase_rad", "status", "walk_time_s", "distance_m", "turn_radius_m", "cop_variance_N2"})
          if (rep.contains(k)) x[k] = rep[k];
        reps.push_back(x);
      }
    c["repeats"] = reps;
    rows.push_back(c);
  }
  t["rows"] = rows;
  return t;
}

ojson group_json(const GroupScore& g) {
  ojson j;
  j["run"] = g.run;
  j["rows_compared"] = g.rows_compared;
  j["rows_agree"] = g.rows_agree;
  j["walks_on_agreement"] = g.agreement();
  j["thesis_walks_on_rows"] = g.thesis_walks_on;
  j["ours_walk_on_of_those"] = g.ours_walk_on_of_those;
  j["walks_on_share_of_thesis_rows"] = g.walks_on_share();
  j["fragile_rows"] = g.fragile_rows;
  j["findings"] = g.findings;
  j["findings_held"] = g.findings_held;
  j["rank_correlation_mean"] = g.rank_correlation_mean;
  return j;
}

class StudyRunner {
 public:
  StudyRunner(const FidelityRequest& r, Study study, std::vector<ExperimentSpec> specs, nlohmann::json thesis,
              std::shared_ptr<const LearnedGait> gait)
      : r_(r), study_(std::move(study)), specs_(std::move(specs)), thesis_(std::move(thesis)), gait_(std::move(gait)) {}

  // The model with these settings: an existing one, or a new one of `stage`.
  std::size_t model(const TrialSetup& setup, const std::string& stage, const std::string& parent = "",
                    const std::string& change = "") {
    const std::string key = key_of(setup);
    const auto it = by_key_.find(key);
    if (it != by_key_.end()) return it->second;
    Model m;
    char id[16];
    std::snprintf(id, sizeof id, "m%03zu", models_.size());
    m.id = id;
    m.stage = stage;
    m.parent = parent;
    m.change = change;
    m.setup = setup;
    models_.push_back(std::move(m));
    by_key_[key] = models_.size() - 1;
    return models_.size() - 1;
  }

  // Runs every (model, table) pair not yet run, as one job list with its own checkpoint.
  void run_stage(const std::string& stage, const std::vector<std::size_t>& models, const std::vector<std::string>& ids) {
    std::vector<ExperimentSpec> specs;
    std::vector<std::pair<std::size_t, std::string>> owner;
    for (std::size_t m : models)
      for (const auto& id : ids) {
        if (models_[m].tables.count(id)) continue;
        const auto spec = std::find_if(specs_.begin(), specs_.end(), [&](const ExperimentSpec& s) { return s.id == id; });
        specs.push_back(with_model(*spec, models_[m].setup));
        owner.push_back({m, id});
      }
    std::cerr << "fidelity: stage " << stage << ": " << specs.size() << " tables of " << models.size() << " models\n";
    if (!specs.empty()) {
      TableRunOptions o;
      o.quick = r_.quick;
      o.threads = r_.threads;
      o.repeats = r_.quick ? 1 : study_.repeats;
      o.fragile_repeats = r_.quick ? 0 : study_.fragile_repeats;
      o.checkpoint_path = work_dir() + "/" + stage + ".checkpoint.jsonl";
      o.keep_checkpoints = true;  // a resume of a later stage must not redo this one's fragile pass
      o.resume = r_.resume;
      o.progress_label = "fidelity " + stage;
      check_checkpoint_policy(o.checkpoint_path, r_.resume, r_.force);
      const TableRunOutput out = run_tables(specs, thesis_.at("tables"), gait_, o);
      for (const auto& w : out.warnings) std::cerr << "walker: warning: " << w << "\n";
      trials_ += out.evaluated;
      resumed_ += out.resumed;
      wall_s_ += out.wall_time_s;
      for (std::size_t k = 0; k < specs.size(); ++k) models_[owner[k].first].tables[owner[k].second] = compact(out.tables[k]);
      checkpoints_.push_back(o.checkpoint_path);
    }
    for (std::size_t m : models) score(m);
  }

  void score(std::size_t m) {
    Model& x = models_[m];
    x.scores = score_model(x.tables, specs_, study_.calibration, study_.heldout);
    x.score = criterion_score(x.scores.calibration, study_.agreement_weight, study_.walks_on_weight, study_.findings_weight);
  }

  // Whether the model passes the design's sanity conditions (checked once, when first asked:
  // only models that could be chosen are checked).
  bool sane(std::size_t m) {
    if (!study_.sanity) return true;
    Model& x = models_[m];
    if (!x.sanity) {
      x.sanity = check_sanity(*study_.sanity, x.setup, gait_, r_.threads, r_.quick ? 3.0 : 0.0);
      trials_ += x.sanity->trials;
      std::cerr << "fidelity: sanity of " << x.id << " (" << label_of(x.setup, models_[0].setup) << "): "
                << (x.sanity->passed ? "passes" : "fails") << "\n";
      for (const auto& f : x.sanity->failures) std::cerr << "  " << f << "\n";
    }
    return x.sanity->passed;
  }

  // The first models of `ranked` that pass the sanity conditions, at most n.
  std::vector<std::size_t> first_sane(const std::vector<std::size_t>& ranked_models, std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t m : ranked_models) {
      if (out.size() >= n) break;
      if (sane(m)) out.push_back(m);
    }
    return out;
  }

  // Models by the criterion: S_cal, then the mean rank correlation, then the study's order.
  std::vector<std::size_t> ranked(const std::vector<std::size_t>& ms) const {
    std::vector<std::size_t> out = ms;
    std::stable_sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) {
      const Model &x = models_[a], &y = models_[b];
      if (std::abs(x.score - y.score) > 1e-9) return x.score > y.score;
      const double rx = x.scores.calibration.rank_correlation_mean, ry = y.scores.calibration.rank_correlation_mean;
      if (std::abs(rx - ry) > 1e-9) return rx > ry;
      return a < b;
    });
    return out;
  }

  // Every single change of `parent` by the one-at-a-time list (changes that leave it as it is are
  // skipped); `changes` gets each one's text ("knee_leg swing"), relative to this parent.
  std::vector<std::size_t> alternatives(std::size_t parent, const std::vector<OneAtATime>& oat, const std::string& stage,
                                        std::vector<std::string>* changes = nullptr) {
    std::vector<std::size_t> out;
    for (const OneAtATime& o : oat)
      for (const auto& v : o.values) {
        TrialSetup s = models_[parent].setup;
        s.set_json(o.name, v);
        if (key_of(s) == key_of(models_[parent].setup)) continue;
        const std::string change = o.name + " " + value_text(s, o.name);
        out.push_back(model(s, stage, models_[parent].id, change));
        if (changes) changes->push_back(change);
      }
    return out;
  }

  ojson run() {
    // The smoke version keeps two tables of each group.
    std::vector<std::string> cal = study_.calibration;
    if (r_.quick && cal.size() > 2) cal.resize(2);
    // A. Screening, and the baseline: the model before the study, named in the design file (so
    // that it stays the same model when the defaults change after the study).
    TrialSetup before;
    for (const auto& [name, v] : study_.baseline) before.set_json(name, v);
    std::vector<std::size_t> screened = {model(before, "baseline")};
    std::vector<SweepRow> rows = study_.screening;
    if (r_.quick && rows.size() > 2) rows.resize(2);
    for (const SweepRow& row : rows) {
      TrialSetup s = before;  // not the defaults: they are the study's outcome
      for (const auto& [name, v] : row) s.set_json(name, v);
      screened.push_back(model(s, "screening"));
    }
    run_stage("A_screening", screened, cal);
    // B. Refinement around the best of A: every single change; with rounds > 1, the best change
    // is kept and the next round starts from it, until no change raises S_cal.
    // The climb starts from the best screened models whether or not they are sane (the screening
    // keeps the baseline's other settings); it only ever moves to a sane model.
    std::vector<std::size_t> top = ranked(screened);
    top.resize(std::min(top.size(), r_.quick ? std::size_t{1} : study_.refine_top));
    std::vector<OneAtATime> refine = study_.refine;
    if (r_.quick && !refine.empty()) refine = {OneAtATime{refine[0].name, {refine[0].values[0]}}};
    std::vector<std::size_t> refined;
    std::vector<std::size_t> current = top;
    for (int round = 1; round <= (r_.quick ? 1 : study_.refine_rounds) && !current.empty(); ++round) {
      std::vector<std::size_t> tried;
      std::vector<std::vector<std::size_t>> by_start;
      for (std::size_t t : current) {
        by_start.push_back(alternatives(t, refine, "refine"));
        tried.insert(tried.end(), by_start.back().begin(), by_start.back().end());
      }
      run_stage("B_refine_" + std::to_string(round), tried, cal);
      refined.insert(refined.end(), tried.begin(), tried.end());
      std::vector<std::size_t> next;
      for (std::size_t i = 0; i < current.size(); ++i) {
        // The best sane model of the round: a change, or the start itself when it is sane and no
        // sane change beats it. An insane start moves to its best sane change whatever it scores.
        std::vector<std::size_t> pool = by_start[i];
        if (sane(current[i])) pool.push_back(current[i]);
        const std::vector<std::size_t> best = first_sane(ranked(pool), 1);
        if (!best.empty() && best[0] != current[i]) next.push_back(best[0]);
      }
      current = next;
    }
    std::vector<std::size_t> candidates = screened;
    candidates.insert(candidates.end(), refined.begin(), refined.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    const std::vector<std::size_t> order = ranked(candidates);
    const std::vector<std::size_t> sane_first = first_sane(order, 1);
    if (sane_first.empty()) throw std::runtime_error("fidelity: no model passes the sanity conditions");
    const std::size_t chosen = sane_first.at(0);
    // C. Held-out judgement: the chosen model, the next best, the baseline.
    std::vector<std::size_t> judged = {chosen};
    for (std::size_t i = 1; i < order.size() && judged.size() < (r_.quick ? 1 : study_.heldout_top); ++i) judged.push_back(order[i]);
    if (std::find(judged.begin(), judged.end(), screened[0]) == judged.end()) judged.push_back(screened[0]);
    if (!r_.quick)
      for (const auto& settings : study_.also_judged) {
        TrialSetup s = before;  // not the defaults: they are the study's outcome
        for (const auto& [name, v] : settings) s.set_json(name, v);
        const std::size_t m = model(s, "named");
        if (std::find(judged.begin(), judged.end(), m) == judged.end()) judged.push_back(m);
      }
    // The named models need their calibration tables too (the report puts both groups side by side).
    run_stage("C_named", judged, cal);
    std::vector<std::string> held = study_.heldout;
    if (r_.quick && held.size() > 2) held.resize(2);
    run_stage("C_heldout", judged, held);
    // D. Sensitivity around the chosen model, on every table but the exclusions.
    std::vector<std::string> all;
    for (const auto& id : cal) all.push_back(id);
    for (const auto& id : held)
      if (std::find(study_.sensitivity_exclude.begin(), study_.sensitivity_exclude.end(), id) == study_.sensitivity_exclude.end())
        all.push_back(id);
    std::vector<OneAtATime> sens = study_.sensitivity;
    if (r_.quick && !sens.empty()) sens.resize(1);
    std::vector<std::string> changes;
    std::vector<std::size_t> around = alternatives(chosen, sens, "sensitivity", &changes);
    run_stage("D_sensitivity", around, all);
    for (const auto& c : checkpoints_) {
      fs::remove(c);
      fs::remove(c + ".fragile");
    }
    return outcome(chosen, screened[0], judged, around, changes);
  }

  ojson outcome(std::size_t chosen, std::size_t baseline, const std::vector<std::size_t>& judged,
                const std::vector<std::size_t>& around, const std::vector<std::string>& changes) {
    ojson out;
    out["design"] = study_.source;
    out["criterion"] = study_.criterion_text;
    if (study_.sanity) out["sanity"] = study_.sanity->text;
    out["quick"] = r_.quick;
    out["chosen"] = models_[chosen].id;
    out["baseline"] = models_[baseline].id;
    out["judged"] = ojson::array();
    for (std::size_t m : judged) out["judged"].push_back(models_[m].id);
    out["trials"] = trials_;
    out["resumed"] = resumed_;
    out["wall_time_s"] = wall_s_;
    ojson models = ojson::array();
    for (const Model& m : models_) {
      ojson j;
      j["id"] = m.id;
      j["stage"] = m.stage;
      if (!m.parent.empty()) j["parent"] = m.parent, j["change"] = m.change;
      j["settings"] = explicit_json(m.setup);
      j["label"] = label_of(m.setup, models_[0].setup);
      j["score"] = m.score;
      if (m.sanity) j["sanity"] = {{"passed", m.sanity->passed}, {"failures", m.sanity->failures}, {"detail", m.sanity->detail}};
      j["calibration"] = group_json(m.scores.calibration);
      j["heldout"] = group_json(m.scores.heldout);
      ojson f = ojson::object();
      for (const Finding& x : m.scores.findings)
        if (x.verdict != "not run") f[x.id] = {{"verdict", x.verdict}, {"evidence", x.evidence}};
      j["findings"] = f;
      ojson tables = ojson::object();
      for (const auto& [id, t] : m.tables) tables[id] = t;
      j["tables"] = tables;
      models.push_back(j);
    }
    out["models"] = models;
    // Sensitivity: per changed setting, the findings that flip and the score deltas.
    const Model& c = models_[chosen];
    ojson rank = ojson::array();
    for (std::size_t i = 0; i < around.size(); ++i) {
      const Model& x = models_[around[i]];
      ojson j;
      j["model"] = x.id;
      j["change"] = changes[i];
      ojson flips = ojson::array();
      for (const Finding& f : x.scores.findings) {
        const auto same = std::find_if(c.scores.findings.begin(), c.scores.findings.end(),
                                       [&](const Finding& g) { return g.id == f.id; });
        if (f.verdict == "not run" || same == c.scores.findings.end() || same->verdict == "not run") continue;
        if ((f.verdict == "holds") != (same->verdict == "holds"))
          flips.push_back(f.id + (f.verdict == "holds" ? " (now holds)" : " (no longer holds)"));
      }
      j["findings_flipped"] = flips;
      j["calibration_agreement_delta"] = x.scores.calibration.agreement() - c.scores.calibration.agreement();
      j["heldout_agreement_delta"] = x.scores.heldout.agreement() - c.scores.heldout.agreement();
      rank.push_back(j);
    }
    std::stable_sort(rank.begin(), rank.end(), [](const ojson& a, const ojson& b) {
      if (a["findings_flipped"].size() != b["findings_flipped"].size())
        return a["findings_flipped"].size() > b["findings_flipped"].size();
      return std::abs(a["heldout_agreement_delta"].get<double>()) + std::abs(a["calibration_agreement_delta"].get<double>()) >
             std::abs(b["heldout_agreement_delta"].get<double>()) + std::abs(b["calibration_agreement_delta"].get<double>());
    });
    out["sensitivity"] = rank;
    return out;
  }

  std::string work_dir() const { return r_.out_dir + "/fidelity_work"; }

 private:
  const FidelityRequest& r_;
  Study study_;
  std::vector<ExperimentSpec> specs_;
  nlohmann::json thesis_;
  std::shared_ptr<const LearnedGait> gait_;
  std::vector<Model> models_;
  std::map<std::string, std::size_t> by_key_;
  std::vector<std::string> checkpoints_;
  std::size_t trials_ = 0, resumed_ = 0;
  double wall_s_ = 0.0;
};

}  // namespace

nlohmann::ordered_json run_fidelity_study(const FidelityRequest& r) {
  const nlohmann::json thesis = load_json_file(resolve_data_path(r.tables_path));
  const std::vector<std::string> ids = thesis_table_ids(thesis);
  Study study = read_study(resolve_data_path(r.study_path), ids);
  std::vector<ExperimentSpec> specs = load_specs(resolve_data_path(r.specs_dir), ids);
  const auto gait = load_gait(r.gait_path);
  std::error_code ec;
  require_out_folder(r.out_dir, "--out");
  require_output_file_in(r.out_dir, "fidelity.json", "--out");
  require_out_subfolder(r.out_dir + "/fidelity_work", "--out");
  // A resumed study continues from its work folder; a new one must not replace a finished one.
  if (!(r.resume && fs::is_directory(r.out_dir + "/fidelity_work", ec)))
    require_no_earlier_results({r.out_dir + "/fidelity.json"}, r.force, r.quick, "--out");
  make_out_folder(r.out_dir, "--out");  // as the other commands: its own folder, in an existing parent
  make_out_subfolder(r.out_dir + "/fidelity_work", "--out");
  StudyRunner runner(r, std::move(study), std::move(specs), thesis, gait);
  ojson body = runner.run();
  RunContext ctx = make_run_context({{"study", body["design"]}, {"quick", r.quick}}, to_json(TrialSetup{}.physics()), 0,
                                    resolve_thread_count(r.threads));
  ctx.identity = {{"build", build_identity()}, {"gait", gait_fingerprint(*gait)}, {"model", model_fingerprint(hoap2_model())}};
  ojson table = new_result_table(ctx);
  table["id"] = "fidelity";
  table["command"] = r.command;
  for (const auto& [k, v] : body.items()) table[k] = v;
  write_result_table(r.out_dir + "/fidelity.json", table);
  fs::remove_all(r.out_dir + "/fidelity_work", ec);
  return table;
}

}  // namespace walker
