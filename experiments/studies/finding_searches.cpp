#include "experiments/studies/finding_searches.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "core/config_reader.hpp"
#include "core/statistics.hpp"
#include "experiments/spec/experiment_spec.hpp"
#include "core/data_paths.hpp"
#include "core/earlier_results.hpp"
#include "core/output_folder.hpp"
#include "core/usage_error.hpp"
#include "experiments/studies/gain_objective.hpp"
#include "experiments/studies/reproduction.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

bool all_walk(const std::vector<TrialResult>& trials) {
  return std::all_of(trials.begin(), trials.end(), [](const TrialResult& t) { return t.status == TrialStatus::walking; });
}

std::vector<double> walk_times(const std::vector<TrialResult>& trials) {
  std::vector<double> out;
  for (const TrialResult& t : trials) out.push_back(t.walk_time_s);
  return out;
}

}  // namespace

FindingSearchDesign read_finding_search_design(const std::string& path, const std::vector<std::string>& finding_ids) {
  ConfigReader cfg = ConfigReader::from_file(path);
  FindingSearchDesign d;
  d.path = path;
  d.source = cfg.node();
  cfg.string("id", "");
  cfg.string("about", "");
  cfg.string("stated", "");
  cfg.child("outcomes").allow({"walks_on", "falls", "longer"});
  for (const char* k : {"walks_on", "falls", "longer"}) cfg.child("outcomes").string(k, "");
  d.budget = cfg.integer("budget", 40, 1, 100000);
  d.search_duration_s = cfg.number("search_duration_s", 30.0, 0.1, 3600.0);
  d.final_duration_s = cfg.number("final_duration_s", 60.0, 0.1, 3600.0);
  d.finalists = cfg.integer("finalists", 2, 1, 100);
  d.check_phases_rad = cfg.numbers("check_phases_rad", kCheckPhasesRad, -6.2832, 6.2832);
  d.seed = cfg.integer("seed", 1, 0, 2147483647);
  cfg.require("findings");
  for (ConfigReader f : cfg.children("findings")) {
    FindingSearchSet set;
    f.require("finding");
    set.finding = f.string("finding", "");
    if (std::find(finding_ids.begin(), finding_ids.end(), set.finding) == finding_ids.end())
      f.fail("finding", "'" + set.finding + "' is not a finding of the specs");
    for (const auto& other : d.findings)
      if (other.finding == set.finding) f.fail("finding", "'" + set.finding + "' is given twice");
    set.not_searched = f.string("not_searched", "");
    set.fixed_part = f.string("fixed_part", "");
    for (ConfigReader s : f.children("searches")) {
      FindingSearch x;
      s.require("id");
      x.id = s.string("id", "");
      for (const auto& other : d.findings)
        for (const auto& y : other.searches)
          if (y.id == x.id) s.fail("id", "'" + x.id + "' is given twice");
      for (const auto& y : set.searches)
        if (y.id == x.id) s.fail("id", "'" + x.id + "' is given twice");
      x.base = read_spec_base(s);
      TrialSetup check = apply_spec_base(TrialSetup{}, x.base, s.file());
      s.require("space");
      x.space = s.string("space", "");
      ParameterSpace space;
      try {
        space = parse_search_space(x.space);
      } catch (const std::invalid_argument& e) {
        s.fail("space", e.what());
      }
      for (const Dimension& dim : space.dimensions())
        if (!check.in_effect(dim.name)) s.fail("space", "searching " + dim.name + " does nothing: " + check.why_idle(dim.name));
      s.require("outcome");
      x.outcome = s.string("outcome", "", {"walks_on", "falls", "longer"});
      x.reference_off = s.strings("reference_off");
      for (const auto& r : x.reference_off)
        if (!check.registry().find(r) || check.registry().find(r)->section != "reflexes" || !check.flag(r))
          s.fail("reference_off", "'" + r + "' is not a reflex switched on in the base");
      if (x.outcome == "longer" && x.reference_off.empty()) s.fail("reference_off", "outcome longer needs a reference");
      set.searches.push_back(std::move(x));
    }
    if (set.searches.empty() == set.not_searched.empty())
      f.fail("searches", "a finding has searches or says why it has none (not_searched), not both");
    d.findings.push_back(std::move(set));
  }
  cfg.finish();
  return d;
}

ojson run_finding_searches(const FindingSearchDesign& design, const std::vector<SearchModel>& models,
                           std::shared_ptr<const LearnedGait> gait, const FindingSearchOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TrialContext ctx;
  ctx.gait = std::move(gait);
  const int budget = o.quick ? 4 : o.budget > 0 ? o.budget : design.budget;
  const double search_s = o.quick ? 3.0 : design.search_duration_s;
  const double final_s = o.quick ? 4.0 : design.final_duration_s;
  std::vector<double> phases = design.check_phases_rad;
  if (o.quick && phases.size() > 2) phases.resize(2);
  std::size_t trials = 0;
  ojson out_models = ojson::array();
  for (const SearchModel& m : models) {
    ojson findings = ojson::array();
    int held = 0, searched = 0;
    for (const FindingSearchSet& set : design.findings) {
      ojson f;
      f["finding"] = set.finding;
      if (!set.not_searched.empty()) {
        f["verdict"] = "not searched";
        f["why"] = set.not_searched;
        findings.push_back(f);
        continue;
      }
      bool holds = true;
      ojson searches = ojson::array();
      for (const FindingSearch& s : set.searches) {
        std::cerr << "findings: " << m.name << " " << s.id << "\n";
        GainSearchSpec spec;
        spec.base = apply_spec_base(m.model, s.base, design.path);
        spec.conditions = {ParamRow{}};
        spec.space = parse_search_space(s.space);
        spec.search_duration_s = search_s;
        spec.final_duration_s = final_s;
        spec.finalists = static_cast<std::size_t>(design.finalists);
        spec.check_phases_rad = phases;
        spec.optimizer.budget = static_cast<std::size_t>(budget);
        spec.optimizer.seed = static_cast<std::uint64_t>(design.seed);
        spec.optimizer.threads = o.threads;
        const GainSearchOutcome g = run_gain_search(spec, ctx);
        trials += g.trials_run;
        const ConditionOutcome& c = g.per_condition.at(0);
        const bool walks_on = g.final_walks && all_walk(c.phase_trials);
        ojson j;
        j["id"] = s.id;
        j["outcome_claimed"] = s.outcome;
        j["best"] = g.best.to_json();
        j["best_setup"] = c.resolved.to_json();
        j["final_walk_time_s"] = c.final_trial.walk_time_s;
        j["check_phases_rad"] = phases;
        j["check_walk_time_s"] = walk_times(c.phase_trials);
        j["walks_on"] = walks_on;
        j["evaluations"] = g.optimization.evaluations;
        bool ok = s.outcome == "walks_on" ? walks_on : s.outcome == "falls" ? !walks_on : false;
        if (s.outcome == "longer") {
          std::vector<TrialSetup> ref;
          for (double ph : phases) {
            TrialSetup r = c.resolved;
            for (const auto& off : s.reference_off) r.set(off, 0.0);
            r.set("start_phase_rad", ph);
            ref.push_back(r);
          }
          const std::vector<TrialResult> rr = run_trials(ref, ctx, o.threads);
          trials += rr.size();
          const double mine = median(walk_times(c.phase_trials)), theirs = median(walk_times(rr));
          j["reference_walk_time_s"] = walk_times(rr);
          j["median_walk_time_s"] = mine;
          j["reference_median_walk_time_s"] = theirs;
          ok = mine > theirs;
        }
        j["holds"] = ok;
        holds = holds && ok;
        searches.push_back(j);
      }
      ++searched;
      held += holds ? 1 : 0;
      f["verdict"] = holds ? "holds" : "does not hold";
      if (!set.fixed_part.empty()) f["fixed_part"] = set.fixed_part;
      f["searches"] = searches;
      findings.push_back(f);
    }
    out_models.push_back({{"model", m.name}, {"options", m.options}, {"settings", m.model.to_json(false)},
                          {"findings_searched", searched}, {"findings_holding", held}, {"findings", findings}});
  }
  ojson doc;
  doc["design"] = design.source;
  doc["quick"] = o.quick;
  doc["budget"] = budget;
  doc["trials"] = trials;
  doc["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  doc["models"] = out_models;
  return doc;
}

ojson run_finding_search_study(const FindingSearchRequest& r) {
  const nlohmann::json thesis = load_json_file(resolve_data_path(r.tables_path));
  const std::vector<ExperimentSpec> specs = load_specs(resolve_data_path(r.specs_dir), thesis_table_ids(thesis));
  std::vector<std::string> ids;
  for (const ExperimentSpec& s : specs)
    for (const auto& f : s.findings) ids.push_back(f.at("id").get<std::string>());
  const FindingSearchDesign design = read_finding_search_design(resolve_data_path(r.design_path), ids);
  std::vector<SearchModel> models = {{"default", "", TrialSetup{}}};
  if (r.members > 0) {
    const ConfigReader probe = ConfigReader::from_file(r.ensemble_path);  // a missing file: ConfigError naming it
    const nlohmann::json& e = probe.node();
    if (!e.contains("most_likely_members") || !e.contains("members"))
      throw ConfigError(r.ensemble_path, "most_likely_members",
                        "no calibration weights in this ensemble (walker reproduce --ensemble N over every table writes them)");
    const auto& likely = e["most_likely_members"];
    for (std::size_t k = 0; k < likely.size() && static_cast<int>(k) < r.members; ++k)
      for (const auto& m : e["members"])
        if (m["id"] == likely[k]) {
          TrialSetup s;
          for (const auto& [name, v] : m["settings"].items()) s.set_json(name, v);
          models.push_back({m["id"].get<std::string>(), m["options"].get<std::string>(), s});
        }
  }
  const auto gait = load_gait(r.gait_path);
  require_out_folder(r.out_dir, "--out");
  require_output_file_in(r.out_dir, "finding_searches.json", "--out");
  require_no_earlier_results({r.out_dir + "/finding_searches.json"}, r.force, r.options.quick, "--out");
  const ojson body = run_finding_searches(design, models, gait, r.options);  // named: items() must not outlive it
  make_out_folder(r.out_dir, "--out");
  RunContext ctx = make_run_context({{"design", design.source}, {"members", r.members}, {"quick", r.options.quick}},
                                    to_json(TrialSetup{}.physics()), static_cast<std::uint64_t>(design.seed),
                                    resolve_thread_count(r.options.threads));
  ojson table = new_result_table(ctx);
  table["id"] = "finding_searches";
  table["command"] = r.command;
  if (r.members > 0) table["ensemble"] = r.ensemble_path;
  for (const auto& [k, v] : body.items()) table[k] = v;
  write_result_table(r.out_dir + "/finding_searches.json", table);
  return table;
}

}  // namespace walker
