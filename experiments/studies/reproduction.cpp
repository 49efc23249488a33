#include "experiments/studies/reproduction.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

#include "core/config_reader.hpp"
#include "core/data_paths.hpp"
#include "core/earlier_results.hpp"
#include "core/output_rank.hpp"
#include "core/usage_error.hpp"
#include "core/output_folder.hpp"
#include "experiments/studies/ensemble.hpp"
#include "experiments/studies/fidelity_study.hpp"
#include "experiments/report/ensemble_report.hpp"
#include "experiments/report/fidelity_report.hpp"
#include "experiments/report/tuned_findings_report.hpp"
#include "experiments/report/records_report.hpp"
#include "experiments/report/report.hpp"
#include "experiments/report/sweep_report.hpp"
#include "experiments/report/trajectory_figures.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace fs = std::filesystem;

std::vector<std::string> thesis_table_ids(const nlohmann::json& doc) {
  std::vector<std::string> ids;
  if (!doc.contains("tables") || !doc["tables"].is_array()) throw std::runtime_error("thesis tables: no \"tables\" list");
  for (const auto& t : doc["tables"]) ids.push_back(t.at("id").get<std::string>());
  return ids;
}

std::vector<ExperimentSpec> load_specs(const std::string& specs_dir, const std::vector<std::string>& ids) {
  std::error_code ec;
  if (!fs::is_directory(specs_dir, ec)) throw ConfigError(specs_dir, "", "no such specs folder");
  std::vector<ExperimentSpec> specs;
  for (const auto& id : ids) {
    const std::string path = specs_dir + "/" + id + ".json";
    if (!fs::exists(path, ec)) throw ConfigError(path, "", "no spec for table '" + id + "' in " + specs_dir);
    specs.push_back(read_experiment_spec(path));
    if (specs.back().id != id) throw ConfigError(path, "id", "expected '" + id + "' (the file name)");
  }
  return specs;
}

void check_checkpoint_policy(const std::string& path, bool resume, bool force) {
  // Under MPI only the writing rank decides: a slower rank would find the checkpoint that rank 0
  // has just started. Rank 0's error ends every rank.
  if (!this_process_writes()) return;
  std::error_code ec;
  if (!resume && !force && fs::exists(path, ec) && fs::file_size(path, ec) > 0)
    throw UsageError("checkpoint '" + path + "' exists (an interrupted run): continue it with --resume, or start over with --force");
}

namespace {

// The ensemble of a batch run, set up before any trial (experiments/studies/ensemble.hpp).
struct EnsemblePlan {
  EnsembleDesign design;
  std::vector<EnsembleMember> members;
  std::string work_dir;
  bool active() const { return !members.empty(); }
};

EnsemblePlan plan_ensemble(const BatchRequest& r, int members, const std::string& out_dir) {
  EnsemblePlan p;
  if (members <= 0) return p;
  if (out_dir.empty())
    throw UsageError("ensemble: its members run with checkpoints in an output folder: give one (--out; from Python, out=)");
  if (r.run.shard.active()) throw UsageError("--ensemble: not with --shard (run the ensemble in one job)");
  p.design = read_ensemble_design(resolve_data_path(r.ensemble_design));
  p.members = draw_members(p.design, static_cast<std::size_t>(members));
  p.work_dir = out_dir + "/ensemble_work";
  std::error_code ec;
  if (fs::is_directory(p.work_dir, ec) && !r.run.resume) {
    if (!r.force)
      throw UsageError("'" + p.work_dir + "' holds an interrupted ensemble: continue it with --resume, or start over with --force");
    if (this_process_writes()) fs::remove_all(p.work_dir, ec);
  }
  return p;
}

// Runs the ensemble after the default model's tables and marks their rows.
EnsembleRunOutput run_planned_ensemble(const EnsemblePlan& p, const std::vector<ExperimentSpec>& specs,
                                       const nlohmann::json& thesis_tables, std::shared_ptr<const LearnedGait> gait,
                                       const TableRunOptions& run) {
  TableRunOptions o = run;
  o.fragile_repeats = 0;  // the members are the repeats that matter here
  return run_ensemble(specs, thesis_tables, std::move(gait), o, p.members, p.work_dir);
}

void write_ensemble(const EnsemblePlan& p, const EnsembleRunOutput& e, const std::vector<ExperimentSpec>& all_specs,
                    const TablesById& default_tables, const TableRunOptions& run, const std::string& path) {
  RunContext ctx = make_run_context({{"ensemble", p.design.source}, {"members", p.members.size()}, {"quick", run.quick},
                                     {"model", run.model.to_json(false)}},
                                    to_json(run.model.physics()), p.design.seed, resolve_thread_count(run.threads));
  nlohmann::ordered_json table = new_result_table(ctx);
  table["id"] = "ensemble";
  table["quick"] = run.quick;
  const nlohmann::ordered_json body = ensemble_json(p.design, e, all_specs, default_tables);  // named: items() must not outlive it
  for (const auto& [k, v] : body.items()) table[k] = v;
  write_result_table(path, table);
  std::error_code ec;
  if (this_process_writes()) fs::remove_all(p.work_dir, ec);
}

// A result table written earlier, checked enough for the report to use it.
nlohmann::ordered_json read_table(const std::string& path) {
  nlohmann::ordered_json t;
  try {
    t = read_json_file(path);
  } catch (const std::exception& e) {
    throw ConfigError(path, "", std::string("an earlier result table is unreadable (") + e.what() + "); remove it or rerun its table");
  }
  if (!t.is_object() || !t.contains("rows") || !t["rows"].is_array() || !t.contains("id"))
    throw ConfigError(path, "", "not a result table (no id or rows); remove it or rerun its table");
  // What the report and its figures read with operator[] must be there, with its type.
  auto need = [&](const nlohmann::ordered_json& obj, const std::string& at, const char* key, bool object) {
    if (!obj.contains(key) || (object && !obj[key].is_object()))
      throw ConfigError(path, at.empty() ? key : at + "." + key,
                        std::string(object ? "missing or not an object" : "missing") +
                            " (not a table of this workbench); remove it or rerun its table");
  };
  need(t, "", "section", false);
  need(t, "", "agreement", true);
  if (!t.contains("assumptions") || !t["assumptions"].is_array())
    throw ConfigError(path, "assumptions", "missing or not a list; remove it or rerun its table");
  for (std::size_t i = 0; i < t["rows"].size(); ++i) {
    const auto& r = t["rows"][i];
    const std::string at = "rows[" + std::to_string(i) + "]";
    if (!r.is_object() || !r.contains("compare") || !r.contains("label"))
      throw ConfigError(path, at, "a row without compare/label: a table of an older workbench; rerun it");
    need(r, at, "compare", true);
    need(r, at, "values", true);
    need(r, at, "row", false);
    need(r["compare"], at + ".compare", "thesis", false);
    need(r["compare"], at + ".compare", "ours", false);
  }
  return t;
}

// A table of an earlier run, tried on the findings and the report before any trial: a wrong
// value type would otherwise surface as a bare json error after the run, naming no file.
void check_earlier_table(const std::string& path, const nlohmann::ordered_json& table,
                         const std::vector<ExperimentSpec>& specs, const std::vector<std::string>& order) {
  try {
    const TablesById one = {{table["id"].get<std::string>(), table}};
    const std::vector<Finding> findings = check_findings(specs, one);
    nlohmann::ordered_json info = {{"context", {{"physics", nlohmann::ordered_json::object()}}},
                                   {"jobs", 0}, {"evaluated", 0}, {"resumed", 0}, {"wall_time_s", 0}};
    render_report(one, order, info, findings, {});
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(path, "", std::string("an earlier result table the report cannot read (") + e.what() +
                                    "); remove it or rerun its table");
  }
}

// The model settings a run set explicitly, for reports ("physics webots, ankle_c body").
std::string model_summary(const TrialSetup& model) {
  std::string s;
  for (const Setting& st : model.registry().settings())
    if (model.is_explicit(st.name)) s += (s.empty() ? "" : ", ") + st.name + " " + setting_value_text(st, model.value(st.name));
  return s.empty() ? "the defaults" : s;
}

nlohmann::ordered_json table_with_context(const ExperimentSpec& spec, const nlohmann::ordered_json& body,
                                          const TableRunOptions& run, const RunIdentity& identity) {
  const nlohmann::json config = {{"spec", spec.source}, {"model", run.model.to_json(false)}, {"quick", run.quick}};
  RunContext ctx = make_run_context(config, to_json(run.model.physics()), 0, resolve_thread_count(run.threads));
  ctx.identity = identity;
  nlohmann::ordered_json table = new_result_table(ctx);
  for (const auto& [k, v] : body.items()) table[k] = v;
  table["model"] = model_summary(run.model);
  return table;
}

// A model setting that acts in none of the rows would do nothing: an input error.
void require_model_acts(const std::vector<ExperimentSpec>& specs, const TrialSetup& model) {
  for (const std::string& name : idle_model_settings(specs, model))
    throw UsageError("--" + name + " does nothing in any row of this run (" +
                     row_setup(specs.at(0), 0, model).why_idle(name) + " in every row)");
}

// --fragile_repeats that no table of the run can use (each runs at least that many phases).
void require_fragile_acts(const std::vector<ExperimentSpec>& specs, const TableRunOptions& run) {
  if (run.fragile_repeats <= 0) return;
  int most = 0;
  for (const ExperimentSpec& s : specs) {
    if (s.kind != SpecKind::trials) continue;
    const int repeats = repeats_for(s, run);
    if (run.fragile_repeats > repeats) return;
    most = std::max(most, repeats);
  }
  throw UsageError("--fragile_repeats " + std::to_string(run.fragile_repeats) + " does nothing: " +
                   (most == 0 ? std::string("no table of this run has start phases")
                              : "every table already runs " + std::to_string(most) + " or fewer phases, no fewer than it (--repeats " +
                                    std::to_string(run.repeats) + "); give more than the repeats"));
}

// Every file the run writes, checked before the first trial: each absent or a regular file
// (core/output_folder.hpp), the checkpoint policy, and, unless --force or this is the resume of
// the run's own checkpoint, none a result of an earlier run.
void require_batch_outputs(const std::string& out_dir, const std::vector<std::string>& results, const TableRunOptions& run,
                     bool force, bool figures, bool replays, bool ensemble) {
  for (const std::string& f : results) require_output_file_in(out_dir, f, "--out");
  const std::string checkpoint = fs::path(run.checkpoint_path).filename().string();
  require_output_file_in(out_dir, checkpoint, "--out");
  require_output_file_in(out_dir, checkpoint + ".fragile", "--out");
  if (figures) require_out_subfolder(out_dir + "/figures", "--out");
  if (replays) require_out_subfolder(out_dir + "/replays", "--out");
  if (ensemble) require_out_subfolder(out_dir + "/ensemble_work", "--out");
  check_checkpoint_policy(run.checkpoint_path, run.resume, force);  // an interrupted run: say so first
  if (!this_process_writes() || run.shard.active()) return;  // a shard writes no table
  std::error_code ec;
  const bool resuming = run.resume && fs::exists(run.checkpoint_path, ec) && fs::file_size(run.checkpoint_path, ec) > 0;
  if (resuming) return;  // the interrupted run passed this check when it started
  std::vector<std::string> paths;
  for (const std::string& f : results) paths.push_back(out_dir + "/" + f);
  require_no_earlier_results(paths, force, run.quick, "--out");
}

void print_warnings(const TableRunOutput& run) {
  for (const auto& w : run.warnings) std::cerr << "walker: warning: " << w << "\n";
}

}  // namespace

BatchOutcome reproduce(const ReproduceRequest& r) {
  const std::string tables_path = resolve_data_path(r.tables_path);
  const nlohmann::json thesis_doc = load_json_file(tables_path);
  const std::vector<std::string> order = thesis_table_ids(thesis_doc);
  std::vector<std::string> selected = r.only.empty() ? order : r.only;
  std::set<std::string> seen;
  for (const auto& id : selected) {
    if (std::find(order.begin(), order.end(), id) == order.end())
      throw UsageError("--only: '" + id + "' is not a thesis table (walker reproduce --list; run a spec of your own with walker sweep)");
    if (!seen.insert(id).second) throw UsageError("--only: '" + id + "' given twice");
  }
  const std::string specs_dir = resolve_data_path(r.specs_dir);
  // Every spec, not just the selected ones: the findings of all of them go into the report.
  const std::vector<ExperimentSpec> all_specs = load_specs(specs_dir, order);
  for (const ExperimentSpec& s : all_specs) check_thesis_column(s, thesis_doc.at("tables"));
  check_finding_tables(all_specs);
  std::vector<ExperimentSpec> chosen;
  for (const auto& s : all_specs)
    if (std::find(selected.begin(), selected.end(), s.id) != selected.end()) chosen.push_back(s);
  require_model_acts(chosen, r.run.model);
  require_fragile_acts(chosen, r.run);
  const auto gait = load_gait(r.gait_path);

  const bool writes = !r.out_dir.empty();  // else the tables only, in the outcome
  if (writes) require_out_folder(r.out_dir, "--out");
  // The tables of earlier runs that the report will use, read now so a broken one stops us first.
  TablesById earlier;
  for (const auto& id : order) {
    const std::string path = r.out_dir + "/" + id + ".json";
    if (writes && std::find(selected.begin(), selected.end(), id) == selected.end() && fs::exists(path)) {
      earlier[id] = read_table(path);
      check_earlier_table(path, earlier[id], all_specs, order);
    }
  }
  BesideTables beside;
  if (!r.beside_dir.empty()) {
    std::error_code bec;
    if (!fs::is_directory(r.beside_dir, bec)) throw UsageError("--beside: no folder '" + r.beside_dir + "'");
    for (const auto& id : order) {
      const std::string path = r.beside_dir + "/" + id + ".json";
      if (fs::exists(path)) {
        beside.tables[id] = read_table(path);
        check_earlier_table(path, beside.tables[id], all_specs, order);
      }
    }
    if (beside.tables.empty()) throw UsageError("--beside: no result table in '" + r.beside_dir + "'");
    beside.label = beside.tables.begin()->second.value("model", r.beside_dir) + " (" + r.beside_dir + ")";
    beside.findings = check_findings(all_specs, beside.tables);
  }
  TableRunOptions run = r.run;
  run.checkpoint_path = writes ? r.out_dir + "/reproduce.checkpoint.jsonl" : "";
  if (writes && run.shard.active()) run.checkpoint_path = shard_checkpoint_path(run.checkpoint_path, run.shard);
  run.keep_checkpoints = r.keep_checkpoint;
  std::set<std::string> replay_ids =
      writes ? replay_table_ids(r.replays, all_specs, thesis_doc.at("tables")) : std::set<std::string>{};
  if (writes) {
    std::vector<std::string> results = {"REPORT.md"};
    for (const ExperimentSpec& s : chosen) results.push_back(s.id + ".json");
    if (r.ensemble > 0) results.push_back("ensemble.json");
    require_batch_outputs(r.out_dir, results, run, r.force, r.figures, !replay_ids.empty(), r.ensemble > 0);
  }
  if (!replay_ids.empty()) {
    try {
      load_three_js(r.three_js_path);  // before the trials, not after them
    } catch (const UsageError& e) {
      if (r.three_js_explicit) throw;
      std::cerr << "walker reproduce: no replay pages: " << e.what() << "\n";
      replay_ids.clear();
    }
  }

  const EnsemblePlan ensemble = plan_ensemble(r, r.ensemble, r.out_dir);

  // Everything is checked: only now may the folder appear.
  if (writes) make_out_folder(r.out_dir, "--out");
  BatchOutcome out;
  out.specs = chosen;
  out.run = run_tables(chosen, thesis_doc.at("tables"), gait, run);
  print_warnings(out.run);
  EnsembleRunOutput members;
  std::map<std::string, std::vector<EnsembleRow>> member_rows;
  if (ensemble.active()) {
    members = run_planned_ensemble(ensemble, chosen, thesis_doc.at("tables"), gait, run);
    member_rows = ensemble_rows(members.member_tables);
  }

  TablesById all = earlier;
  for (size_t i = 0; i < chosen.size(); ++i) {
    auto table = table_with_context(chosen[i], out.run.tables[i], run, out.run.identity);
    if (member_rows.count(chosen[i].id)) annotate_table_with_ensemble(table, member_rows[chosen[i].id], ensemble.members);
    if (!writes) {
      out.tables.push_back(table);
      continue;
    }
    if (replay_ids.count(chosen[i].id)) {
      table["replays"] = write_table_replays(chosen[i], out.run.tables[i], gait, r.out_dir, r.three_js_path);
      for (const auto& e : table["replays"]) out.written.push_back(e["file"].get<std::string>());
    }
    write_result_table(r.out_dir + "/" + chosen[i].id + ".json", table);
    out.written.push_back(chosen[i].id + ".json");
    all[chosen[i].id] = table;
    out.tables.push_back(table);
  }
  if (!writes) return out;
  out.findings = check_findings(all_specs, all);
  if (ensemble.active()) {
    write_ensemble(ensemble, members, all_specs, all, run, r.out_dir + "/ensemble.json");
    out.written.push_back("ensemble.json");
  }
  std::vector<std::string> figures;
  if (r.figures) {
    make_out_subfolder(r.out_dir + "/figures", "--out");
    figures = write_report_figures(all, r.out_dir + "/figures");
    for (const auto& f : write_trajectory_figures(gait, run.model, r.out_dir + "/figures", run.quick ? 3.0 : 12.0))
      figures.push_back(f);
  }
  nlohmann::ordered_json info;
  info["command"] = r.command;
  RunContext ctx = make_run_context({{"only", selected}, {"quick", run.quick}, {"model", run.model.to_json(false)}},
                                    to_json(run.model.physics()), 0, resolve_thread_count(run.threads));
  ctx.identity = out.run.identity;
  info["context"] = make_context(ctx);
  info["model"] = model_summary(run.model);
  info["jobs"] = out.run.jobs;
  info["evaluated"] = out.run.evaluated;
  info["resumed"] = out.run.resumed;
  info["wall_time_s"] = out.run.wall_time_s;
  write_text_atomic(r.out_dir + "/REPORT.md",
                    render_report(all, order, info, out.findings, figures,
                                  render_fidelity_section(r.out_dir) + "\n" + render_ensemble_section(r.out_dir) + "\n" +
                                      render_tuned_findings_section(r.out_dir, out.findings) + "\n" +
                                      render_records_section(r.out_dir),
                                  r.beside_dir.empty() ? nullptr : &beside));
  out.written.push_back("REPORT.md");
  if (!r.keep_checkpoint && this_process_writes()) fs::remove(run.checkpoint_path);
  return out;
}

BatchOutcome run_sweep(const SweepRequest& r) {
  const ExperimentSpec spec =
      r.spec_doc.is_null() ? read_experiment_spec(r.spec_path) : experiment_spec_from_json(r.spec_doc, r.spec_path);
  nlohmann::json thesis_tables = nlohmann::json::array();
  if (!spec.thesis_table.empty()) {
    const nlohmann::json doc = load_json_file(resolve_data_path(r.tables_path));
    thesis_table_ids(doc);  // the file's shape
    thesis_tables = doc.at("tables");
    check_thesis_column(spec, thesis_tables);
  }
  check_finding_tables({spec});
  require_model_acts({spec}, r.run.model);
  require_fragile_acts({spec}, r.run);
  const auto gait = load_gait(r.gait_path);
  const bool writes = !r.out_dir.empty();  // else the table only, in the outcome
  if (writes) require_out_folder(r.out_dir, "--out");
  TableRunOptions run = r.run;
  run.checkpoint_path = writes ? r.out_dir + "/" + spec.id + ".checkpoint.jsonl" : "";
  if (writes && run.shard.active()) run.checkpoint_path = shard_checkpoint_path(run.checkpoint_path, run.shard);
  run.keep_checkpoints = r.keep_checkpoint;
  run.progress_label = spec.id;
  const int ensemble_members = r.ensemble > 0 ? r.ensemble : spec.ensemble;
  if (writes) {
    std::vector<std::string> results = {spec.id + ".json", spec.id + ".md"};
    if (r.figures) results.push_back(spec.id + ".svg");
    if (ensemble_members > 0) results.push_back(spec.id + ".ensemble.json");
    require_batch_outputs(r.out_dir, results, run, r.force, false, false, ensemble_members > 0);
  }
  const EnsemblePlan ensemble = plan_ensemble(r, ensemble_members, r.out_dir);

  if (writes) make_out_folder(r.out_dir, "--out");
  BatchOutcome out;
  out.specs = {spec};
  out.run = run_tables(out.specs, thesis_tables, gait, run);
  print_warnings(out.run);
  auto table = table_with_context(spec, out.run.tables[0], run, out.run.identity);
  if (ensemble.active()) {
    const EnsembleRunOutput members = run_planned_ensemble(ensemble, out.specs, thesis_tables, gait, run);
    annotate_table_with_ensemble(table, ensemble_rows(members.member_tables).at(spec.id), ensemble.members);
    write_ensemble(ensemble, members, out.specs, {{spec.id, table}}, run, r.out_dir + "/" + spec.id + ".ensemble.json");
    out.written.push_back(spec.id + ".ensemble.json");
  }
  out.tables.push_back(table);
  TablesById by_id = {{spec.id, table}};
  out.findings = check_findings(out.specs, by_id);
  if (!writes) return out;
  write_result_table(r.out_dir + "/" + spec.id + ".json", table);
  out.written.push_back(spec.id + ".json");
  std::string figure;
  if (r.figures) {
    figure = spec.id + ".svg";
    write_text_atomic(r.out_dir + "/" + figure, render_sweep_figure(table));
    out.written.push_back(figure);
  }
  nlohmann::ordered_json info;
  info["command"] = r.command;
  info["model"] = model_summary(run.model);
  info["jobs"] = out.run.jobs;
  info["evaluated"] = out.run.evaluated;
  info["resumed"] = out.run.resumed;
  info["wall_time_s"] = out.run.wall_time_s;
  write_text_atomic(r.out_dir + "/" + spec.id + ".md", render_sweep_report(table, info, out.findings, figure));
  out.written.push_back(spec.id + ".md");
  if (!r.keep_checkpoint && this_process_writes()) fs::remove(run.checkpoint_path);
  return out;
}

}  // namespace walker
