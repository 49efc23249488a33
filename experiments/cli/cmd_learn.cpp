// walker learn: learn the CPG from the walk file, write the gait file and figures.
#include <filesystem>
#include <iostream>

#include "core/gait_file.hpp"
#include "core/gait_learning.hpp"
#include "core/svg_plot.hpp"
#include "core/walk_csv.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"

namespace walker {

int cmd_learn(const Args& argv) {
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("csv", "../shared/reference/hoap2_walk.csv", "the walk file (recorded as given in the provenance)"),
      OptionSpec::text("out", default_gait_path(), "the gait file to write"),
      OptionSpec::text("figures", "", "also write learned-vs-reference SVG figures (thesis Fig. 3-4) into this folder"),
      OptionSpec::text("from_gait", "", "skip learning: draw the figures of this existing gait file")};
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker learn [options]",
                          "Find the steady walk in the CSV, learn every driven DOF with pools of adaptive\n"
                          "Hopf oscillators (eq. 6-10) and write the gait file with its provenance.\n"
                          "Deterministic: the same CSV gives the same bytes.",
                          specs))
    return 0;
  const std::string csv_path = args.text("csv");
  if (!std::filesystem::exists(csv_path)) throw UsageError("--csv: no such file '" + csv_path + "'");
  std::string gait_path = args.text("from_gait");
  // Both outputs checked before the learning, which takes a while.
  if (gait_path.empty()) {
    require_output_file(args.text("out"), "--out");
    require_distinct_paths({{"--out", args.text("out")}}, {{"--csv", csv_path}});
  }
  if (!args.text("figures").empty()) require_out_folder(args.text("figures"), "--figures");
  if (gait_path.empty()) {
    gait_path = args.text("out");
    if (const int rc = run_learn(csv_path, gait_path, std::cerr); rc != 0) return rc;
  }
  if (!args.text("figures").empty()) {
    make_out_folder(args.text("figures"), "--figures");
    write_gait_figures(read_gait_file(gait_path), WalkCsv::read(csv_path), args.text("figures"));
    std::cout << "wrote figures to " << args.text("figures") << "\n";
  }
  return 0;
}

}  // namespace walker
