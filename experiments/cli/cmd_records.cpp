// walker records: the workbench's records against the thesis's, from optimised gains. The
// records are specs (experiments/data/records/<id>.json, experiments/studies/record_spec.hpp); the ladders,
// their pass criterion and the strategies are experiments/studies/record_ladder.hpp; the study and its
// records.json and replay pages experiments/studies/records_study.hpp. This file reads the options.
#include <algorithm>
#include <iostream>
#include <type_traits>

#include "core/data_paths.hpp"
#include "core/gait_file.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/studies/record_spec.hpp"
#include "experiments/studies/records_study.hpp"
#include "experiments/cli/setup_options.hpp"
#include "experiments/studies/study_strategy.hpp"
#include "experiments/viewer/viewer_page.hpp"

namespace walker {

int cmd_records(const Args& argv) {
  const RecordSettings d;
  std::vector<OptionSpec> specs = {
      OptionSpec::text("out", "results", "results folder: <out>/records.json"),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::text("records", "experiments/data/records", "folder of record specs, <id>.json each (experiments/README.md)"),
      OptionSpec::text("only", "", "comma-separated record ids (of --records; listed above)"),
      OptionSpec::whole({"budget", "1", static_cast<double>(d.budget), 1, 100000, "evaluations per level (x2 for the turn)"}),
      OptionSpec::whole({"seed", "1", static_cast<double>(d.seed), 0, 2147483647, "optimiser seed"}),
      OptionSpec::whole({"threads", "1", 0, 0, 256, "worker threads (0 = all cores); no effect on results"}),
      OptionSpec::whole({"patience", "1", static_cast<double>(d.patience), 1, 20, "failing levels in a row before a ladder stops"}),
      OptionSpec::number({"search_duration_s", "s", d.search_duration_s, 0.1, 3600, "trial length during the search"}),
      OptionSpec::number({"final_duration_s", "s", d.final_duration_s, 0.1, 3600, "trial length of finalists and checks"}),
      OptionSpec::whole({"finalists", "1", static_cast<double>(d.finalists), 1, 100, "best distinct points re-run at final length"}),
      OptionSpec::number({"min_progress_mps", "m/s", d.min_progress_mps, 0, 1, "least forward distance per second of a passing walk"}),
      OptionSpec::text("check_phases_rad", "0.5,1.5,2.5,3.5,4.5", "start phases of the re-evaluation [rad]"),
      OptionSpec::text("strategy", "fast", "fast: probe the carried gains before optimising a level, stop search "
                                           "evaluations that cannot beat the incumbent; full: optimise every level "
                                           "(experiments/FAST_STUDIES.md)"),
      OptionSpec::flag("quick", "smoke version: budget 6, 2 levels per ladder, 3 s / 4 s trials, 2 check phases, no progress minimum"),
      OptionSpec::flag("quiet", "no progress on stderr"),
      OptionSpec::flag("force", "replace the records.json of an earlier run in --out"),
      OptionSpec::text("replays", "all", "replay pages of each record's final trial in <out>/replays/: all or none"),
      OptionSpec::text("three_js", default_three_js_path(), "three.js inlined into the replay pages (Debian libjs-three)")};
  specs = concat(specs, setup_options(model_sections()));
  const CliArgs args(argv, specs);
  std::string listed;  // the records of --records, from their specs
  try {
    listed = "The records of " + args.text("records") + ":\n" +
             record_specs_summary(load_record_specs(resolve_data_path(args.text("records"))));
  } catch (const std::exception& e) {
    listed = "(cannot list the records: " + std::string(e.what()) + ")\n";
  }
  if (print_help_if_asked(
          args, "walker records [options]",
          "Records against the thesis, from gains optimised with walker optimize's objective. Each\n"
          "record is a spec, --records/<id>.json (experiments/README.md, \"Record specs\").\n" + listed +
          "A ladder climbs its levels, each warm-started from the last passing winner, and stops after\n"
          "`patience` failing levels. A level passes when the winner's final trial walks all of\n"
          "final_duration_s and moves forward >= min_progress_mps x duration (the turn: a fitted radius\n"
          "and an arc |heading| x radius at least that long).\n"
          "--strategy fast (the default) first tries the carried gains (at the first level, the base\n"
          "setup's) at a level's final and check trials and optimises only a level they fail, first with\n"
          "budget/4 evaluations, with the whole budget only if that winner fails; search evaluations stop\n"
          "once they cannot beat the incumbent. --strategy full optimises every level with the budget.\n"
          "The ladders run side by side (one per thread); results do not depend on --threads.",
          specs))
    return 0;

  const std::string out = args.text("out");
  // Before the ladders, not after them: the folder, the files, and no finished result replaced.
  require_out_folder(out, "--out");
  require_output_file_in(out, "records.json", "--out");
  require_out_subfolder(out + "/replays", "--out");
  require_no_earlier_results({out + "/records.json"}, args.flag("force"), args.flag("quick"), "--out");
  RecordsRequest request;
  RecordSettings& st = request.settings;
  if (args.flag("quick")) st = quick_record_settings();
  st.strategy = study_strategy_from_string(args.text("strategy"));
  auto num = [&](const char* n, auto& field) {
    if (args.has(n)) field = static_cast<std::decay_t<decltype(field)>>(args.number(n));
  };
  num("budget", st.budget);
  num("seed", st.seed);
  num("threads", st.threads);
  num("patience", st.patience);
  num("search_duration_s", st.search_duration_s);
  num("final_duration_s", st.final_duration_s);
  num("finalists", st.finalists);
  num("min_progress_mps", st.min_progress_mps);
  if (args.has("check_phases_rad")) {
    try {
      st.check_phases = parse_number_list(args.text("check_phases_rad"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--check_phases_rad: ") + e.what());
    }
  }
  TrialSetup& model = request.model;
  apply_setup_options(args, model, model_sections());
  std::vector<RecordDef> defs = record_defs(load_record_specs(resolve_data_path(args.text("records"))), st.quick, model);
  if (args.has("only")) {
    std::vector<RecordDef> chosen;
    for (const std::string& item : split_only_ids(args.text("only"))) {
      auto it = std::find_if(defs.begin(), defs.end(), [&](const RecordDef& r) { return r.id == item; });
      if (it == defs.end()) throw UsageError("--only: unknown record '" + item + "'");
      chosen.push_back(*it);
    }
    defs = chosen;
  }

  if (args.text("replays") != "all" && args.text("replays") != "none") throw UsageError("--replays: all or none");
  bool replays = args.text("replays") == "all";
  if (replays) {
    try {
      load_three_js(args.text("three_js"));  // before the ladders, not after them
    } catch (const UsageError& e) {
      if (args.has("replays") || args.has("three_js")) throw;
      std::cerr << "walker records: no replay pages: " << e.what() << "\n";
      replays = false;
    }
  }

  TrialContext ctx;
  ctx.gait = load_gait(args.text("gait"));
  request.defs = std::move(defs);
  request.progress = !args.flag("quiet");
  request.command = "walker records";
  for (const auto& a : argv) request.command += " " + a;
  RecordsResult result = run_records_study(request, ctx);
  write_records(request, result, ctx, out, replays ? args.text("three_js") : std::string());

  std::cout << records_summary(result.table);
  std::cout << "records: " << result.evaluations << " evaluations, " << result.trials << " trials in "
            << result.wall_time_s << " s on " << result.threads << " threads; wrote " << out << "/records.json\n";
  return 0;
}

}  // namespace walker
