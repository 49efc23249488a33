// walker reproduce: every thesis table, side by side with the thesis's numbers.
#include <filesystem>
#include <iostream>

#include "core/config_reader.hpp"
#include "experiments/commands.hpp"
#include "experiments/common_options.hpp"

namespace walker {

int cmd_reproduce(const Args& argv) {
  const std::string src = WALKER_SOURCE_DIR;
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("tables", src + "/experiments/reference/thesis_tables.json", "the thesis tables (project copy)"),
      OptionSpec::text("specs", src + "/experiments/specs", "folder of experiment specs, one per table id"),
      OptionSpec::text("only", "", "comma-separated table ids to run"),
      OptionSpec::flag("quick", "short smoke version of every table"),
      OptionSpec::flag("list", "only list the tables and whether each is implemented")};
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker reproduce [options]",
                          "Run the experiment spec of every thesis table and write results/<id>.json\n"
                          "and results/REPORT.md with the thesis's values beside ours.",
                          specs))
    return 0;
  const nlohmann::json tables = load_json_file(args.text("tables"));
  int implemented = 0, total = 0;
  std::cout << "thesis tables (" << args.text("tables") << "):\n";
  for (const auto& t : tables.at("tables")) {
    const std::string id = t.at("id").get<std::string>();
    const bool has_spec = std::filesystem::exists(args.text("specs") + "/" + id + ".json");
    implemented += has_spec ? 1 : 0;
    ++total;
    std::cout << "  " << id << std::string(id.size() < 30 ? 30 - id.size() : 1, ' ') << "section " << t.value("section", "?")
              << "  " << t.at("rows").size() << " rows  " << (has_spec ? "spec ready" : "not implemented yet") << "\n";
  }
  std::cout << implemented << " of " << total << " tables implemented\n";
  return 0;
}

}  // namespace walker
