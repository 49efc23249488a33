// walker reproduce: every thesis table, side by side with the thesis's numbers.
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "core/config_reader.hpp"
#include "experiments/commands.hpp"
#include "experiments/common_options.hpp"
#include "experiments/records_report.hpp"
#include "experiments/replays.hpp"
#include "experiments/report.hpp"
#include "experiments/table_runner.hpp"
#include "experiments/trajectory_figures.hpp"
#include "experiments/trial_options.hpp"
#include "experiments/viewer_page.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

std::vector<std::string> split_ids(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string id;
  while (std::getline(ss, id, ','))
    if (!id.empty()) out.push_back(id);
  return out;
}

}  // namespace

int cmd_reproduce(const Args& argv) {
  const std::string src = WALKER_SOURCE_DIR;
  const std::vector<OptionSpec> specs = concat({
      OptionSpec::text("tables", src + "/experiments/reference/thesis_tables.json", "the thesis tables (project copy)"),
      OptionSpec::text("specs", src + "/experiments/specs", "folder of experiment specs, one per table id"),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::text("out", "results", "output folder: <id>.json, REPORT.md, figures/"),
      OptionSpec::text("only", "", "comma-separated table ids to run (the report keeps the others' last results)"),
      OptionSpec::number({"threads", "1", 0, 0, 256, "worker threads (0 = all cores)"}),
      OptionSpec::number({"repeats", "1", 3, 1, 32, "trials per row, at CPG start phases 2 pi k / repeats (median reported)"}),
      OptionSpec::flag("quick", "short smoke version: 3 s trials, 3-point frequency grids"),
      OptionSpec::flag("resume", "continue an interrupted run from <out>/reproduce.checkpoint.jsonl"),
      OptionSpec::flag("keep_checkpoint", "keep the checkpoint after a complete run"),
      OptionSpec::flag("no_figures", "skip the SVG figures"),
      OptionSpec::text("replays", "sections", "replay pages of the thesis's best rows (experiments/replays.hpp): sections, all, none"),
      OptionSpec::text("three_js", default_three_js_path(), "three.js inlined into the replay pages (Debian libjs-three)"),
      OptionSpec::flag("list", "only list the tables and whether each has a spec")},
      physics_options());
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker reproduce [options]",
                          "Run the experiment spec of every thesis table and write results/<id>.json and\n"
                          "results/REPORT.md with the thesis's values beside ours. Rows run in parallel;\n"
                          "results do not depend on the thread count.",
                          specs))
    return 0;
  const nlohmann::json thesis = load_json_file(args.text("tables"));
  const nlohmann::json& tables = thesis.at("tables");
  std::vector<std::string> order;
  for (const auto& t : tables) order.push_back(t.at("id").get<std::string>());

  if (args.flag("list")) {
    int ready = 0;
    for (const auto& id : order) {
      const bool has = std::filesystem::exists(args.text("specs") + "/" + id + ".json");
      ready += has;
      std::cout << "  " << id << std::string(id.size() < 30 ? 30 - id.size() : 1, ' ') << (has ? "spec ready" : "not implemented yet") << "\n";
    }
    std::cout << ready << " of " << order.size() << " tables have a spec\n";
    return 0;
  }

  // Select and validate every spec before any simulation.
  std::vector<std::string> selected = order;
  if (!args.text("only").empty()) {
    selected = split_ids(args.text("only"));
    const std::set<std::string> known(order.begin(), order.end());
    for (const auto& id : selected)
      if (!known.count(id)) throw UsageError("--only: unknown table id '" + id + "' (walker reproduce --list)");
  }
  std::vector<ExperimentSpec> chosen;
  for (const auto& id : selected) {
    const std::string path = args.text("specs") + "/" + id + ".json";
    if (!std::filesystem::exists(path)) {
      std::cerr << "walker reproduce: " << id << ": not implemented yet (no " << path << ")\n";
      continue;
    }
    chosen.push_back(read_experiment_spec(path));
    if (chosen.back().id != id) throw ConfigError(path, "id", "expected '" + id + "'");
  }
  ReplayTables replay_which = ReplayTables::sections;
  try {
    replay_which = parse_replay_tables(args.text("replays"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--replays: ") + e.what());
  }
  auto section_of = [&](const std::string& id) {
    for (const auto& t : tables)
      if (t.at("id") == id) return t.value("section", "");
    return std::string();
  };
  auto runs_trials = [&](const std::string& id) {
    try {
      const std::string path = args.text("specs") + "/" + id + ".json";
      return std::filesystem::exists(path) && read_experiment_spec(path).kind != SpecKind::stand;
    } catch (const ConfigError&) {
      return false;  // a broken spec of a table not run here is not this run's business
    }
  };
  std::set<std::string> replay_ids = replay_table_ids(replay_which, order, section_of, runs_trials);
  if (!replay_ids.empty()) {
    try {
      load_three_js(args.text("three_js"));
    } catch (const UsageError& e) {
      if (args.has("three_js")) throw;
      std::cerr << "walker reproduce: no replay pages: " << e.what() << "\n";
      replay_ids.clear();
    }
  }
  const auto gait = load_gait(args.text("gait"));
  const std::string out = args.text("out");
  std::filesystem::create_directories(out);

  TableRunOptions o;
  o.quick = args.flag("quick");
  o.threads = static_cast<int>(args.number("threads"));
  o.checkpoint_path = out + "/reproduce.checkpoint.jsonl";
  o.resume = args.flag("resume");
  o.repeats = static_cast<int>(args.number("repeats"));
  o.trial = default_trial_options();
  if (args.has("dt_s") || args.has("stepper")) o.trial.physics = read_physics(args);
  const TableRunOutput run = run_tables(chosen, tables, gait, o);

  const int threads = resolve_thread_count(o.threads);
  for (size_t i = 0; i < chosen.size(); ++i) {
    auto table = new_result_table(make_run_context(chosen[i].source, to_json(o.trial.physics), 0, threads));
    for (const auto& [k, v] : run.tables[i].items()) table[k] = v;
    if (replay_ids.count(chosen[i].id))
      table["replays"] = write_table_replays(chosen[i], run.tables[i], gait, o.trial, o.quick, out, args.text("three_js"));
    write_result_table(out + "/" + chosen[i].id + ".json", table);
  }

  // The report covers every table with a result in `out`, this run's and earlier ones'.
  TablesById all;
  for (const auto& id : order) {
    const std::string path = out + "/" + id + ".json";
    if (std::filesystem::exists(path)) all[id] = read_json_file(path);
  }
  std::vector<std::string> figures;
  if (!args.flag("no_figures")) {
    std::filesystem::create_directories(out + "/figures");
    figures = write_report_figures(all, out + "/figures");
    for (const auto& f : write_trajectory_figures(gait, o.trial, out + "/figures", o.quick ? 3.0 : 12.0)) figures.push_back(f);
  }
  nlohmann::ordered_json info;
  std::string command = "walker reproduce";
  for (const auto& a : argv) command += " " + a;
  info["command"] = command;
  info["context"] = make_context(make_run_context({{"only", args.text("only")}, {"quick", o.quick}}, to_json(o.trial.physics), 0, threads));
  info["jobs"] = run.jobs;
  info["evaluated"] = run.evaluated;
  info["resumed"] = run.resumed;
  info["wall_time_s"] = run.wall_time_s;
  write_text_atomic(out + "/REPORT.md", render_report(all, order, info, check_findings(all), figures, render_records_section(out)));
  if (!args.flag("keep_checkpoint")) std::filesystem::remove(o.checkpoint_path);
  std::cout << "ran " << run.evaluated << " trials (" << run.resumed << " resumed) of " << chosen.size()
            << " tables in " << run.wall_time_s << " s on " << threads << " threads; wrote " << out << "/REPORT.md\n";
  return 0;
}

}  // namespace walker
