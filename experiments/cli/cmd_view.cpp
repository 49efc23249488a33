// walker view: a recording (walker run --record FILE.json) as one self-contained HTML page.
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/viewer/viewer_page.hpp"
#include "experiments/viewer/recording_json.hpp"
#include "search/result_table.hpp"

namespace walker {

int cmd_view(const Args& argv) {
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("out", "RECORDING with .html", "the page to write"),
      OptionSpec::text("three_js", default_three_js_path(), "three.js classic build (Debian libjs-three), inlined into the page")};
  // The recording is the one positional argument, before or after the options.
  std::string recording;
  Args rest;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) == 0 || a == "-h") {
      rest.push_back(a);
      if (a.find('=') == std::string::npos && (a == "--out" || a == "--three_js") && i + 1 < argv.size()) rest.push_back(argv[++i]);
    } else if (recording.empty()) {
      recording = a;
    } else {
      throw UsageError("unexpected argument '" + a + "' (one recording at a time)");
    }
  }
  const CliArgs args(rest, specs);
  if (print_help_if_asked(args, "walker view RECORDING.json [--out PAGE.html]",
                          "Write one self-contained HTML page replaying a trial recording (walker run --record\n"
                          "FILE.json): the robot in 3D with its sole forces, CoPs and CoM, a timeline and plots.\n"
                          "It opens offline from the local disk (no server, no network). A recording that is not\n"
                          "valid (experiments/RECORDING.md) is an error (exit 2), never a blank page.",
                          specs))
    return 0;
  if (recording.empty()) throw UsageError("missing the recording to view (walker view RECORDING.json)");
  std::string out = args.text("out");
  if (!args.has("out")) {
    const auto dot = recording.rfind('.');
    const auto slash = recording.rfind('/');
    out = (dot != std::string::npos && (slash == std::string::npos || dot > slash) ? recording.substr(0, dot) : recording) + ".html";
  }
  require_output_file(out, "--out");
  require_distinct_paths({{"--out", out}}, {{"the recording", recording}, {"--three_js", args.text("three_js")}});
  const nlohmann::json doc = read_recording_file(recording);
  write_text_atomic(out, viewer_page_html(doc.dump(), load_three_js(args.text("three_js"))));
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace walker
