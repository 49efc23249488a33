// walker reproduce: every thesis table, side by side with the thesis's numbers.
#include <iostream>

#include "core/config_reader.hpp"
#include "core/data_paths.hpp"
#include "experiments/cli/batch_options.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/studies/reproduction.hpp"

namespace walker {

int cmd_reproduce(const Args& argv) {
  const ReproduceRequest d;
  const std::vector<OptionSpec> specs = concat(
      {OptionSpec::text("tables", d.tables_path, "the thesis tables (the project's copy), relative to the data root"),
       OptionSpec::text("specs", d.specs_dir, "folder of experiment specs, one per thesis table id"),
       OptionSpec::text("only", "", "comma-separated thesis table ids to run (the report keeps the others' last results)"),
       OptionSpec::text("beside", "", "another reproduce's output folder, shown beside ours in REPORT.md"),
       OptionSpec::flag("list", "only list the thesis tables, whether each spec reads, and the reflexes its rows use"),
       OptionSpec::text("replays", "sections", "replay pages of the thesis's best rows (experiments/report/replays.hpp): sections, all, none"),
       OptionSpec::text("three_js", d.three_js_path, "three.js inlined into the replay pages (Debian libjs-three)")},
      batch_options(d));
  const CliArgs args(argv, specs);
  std::string slope_reflexes = "see --list";
  if (args.help()) {
    try {  // from the spec itself, so that the help cannot drift from it
      slope_reflexes = spec_reflexes(load_specs(resolve_data_path(args.text("specs")), {"slope"}).at(0));
    } catch (const std::exception&) {
    }
  }
  if (print_help_if_asked(args, "walker reproduce [options] [model settings]",
                          "Run the spec of every thesis table and write <out>/<id>.json and <out>/REPORT.md\n"
                          "with the thesis's values beside ours and the thesis's findings checked. Rows run in\n"
                          "parallel; results do not depend on the thread count. Model settings (readings,\n"
                          "scales, controller, physics) apply to every row, e.g. --physics webots.\n"
                          "--list names the reflexes of each table's rows (the slope table: " + slope_reflexes + ");\n"
                          "experiments/README.md lists them too.",
                          specs))
    return 0;
  ReproduceRequest r;
  read_batch_options(args, argv, "walker reproduce", r);
  r.tables_path = args.text("tables");
  try {
    r.replays = parse_replay_tables(args.text("replays"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--replays: ") + e.what());
  }
  r.three_js_path = args.text("three_js");
  r.three_js_explicit = args.has("three_js");
  r.specs_dir = args.text("specs");
  r.beside_dir = args.text("beside");
  if (args.has("only")) {
    r.only = split_only_ids(args.text("only"));
  }
  if (args.flag("list")) {
    const std::vector<std::string> ids = thesis_table_ids(load_json_file(resolve_data_path(r.tables_path)));
    const std::string dir = resolve_data_path(r.specs_dir);
    int ready = 0;
    for (const auto& id : ids) {
      std::string state = "spec ready";
      try {
        state += "; reflexes: " + spec_reflexes(load_specs(dir, {id}).at(0));
        ++ready;
      } catch (const ConfigError& e) {
        state = std::string("spec error: ") + e.what();
      }
      std::cout << "  " << id << std::string(id.size() < 30 ? 30 - id.size() : 1, ' ') << state << "\n";
    }
    std::cout << ready << " of " << ids.size() << " thesis tables have a spec that reads\n";
    return ready == static_cast<int>(ids.size()) ? 0 : 2;
  }
  const BatchOutcome o = reproduce(r);
  std::cout << "ran " << o.run.evaluated << " trials (" << o.run.resumed << " resumed) of " << o.specs.size()
            << " tables in " << o.run.wall_time_s << " s; wrote " << r.out_dir << "/REPORT.md\n";
  return 0;
}

}  // namespace walker
