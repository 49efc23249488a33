#include "experiments/viewer/viewer_page.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "experiments/viewer/recording_json.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace_once(std::string& text, const std::string& marker, const std::string& with) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw std::logic_error("viewer template has no " + marker);
  text.replace(at, marker.size(), with);
}

// JSON inside <script>: "<" only occurs in strings, where \u003c is the same character, so the
// text can never close the script element.
std::string script_safe_json(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 64);
  for (char ch : text) {
    if (ch == '<') out += "\\u003c";
    else out += ch;
  }
  return out;
}

}  // namespace

std::string default_three_js_path() {
  const char* env = std::getenv("WALKER_THREE_JS");
  return env && *env ? env : "/usr/share/javascript/three/three.min.js";
}

std::string load_three_js(const std::string& three_js_path) {
  const std::string three = read_file(three_js_path);
  if (three.empty())
    throw UsageError("three.js not found at " + three_js_path +
                     " (install Debian's libjs-three, or give --three_js PATH to three.min.js)");
  if (three.find("REVISION") == std::string::npos || three.find("THREE") == std::string::npos)
    throw UsageError(three_js_path + " is not the classic three.js build that defines THREE (three.min.js)");
  if (three.find("</script") != std::string::npos || three.find("<!--") != std::string::npos)
    throw UsageError(three_js_path + " cannot be inlined into a page (it holds </script or <!--)");
  return three;
}

std::string viewer_page_html(const std::string& recording_json, const std::string& three_js_source) {
  const nlohmann::json recording = nlohmann::json::parse(recording_json);
  std::string title = "walker replay";
  if (recording.contains("context") && recording["context"].contains("title") && recording["context"]["title"].is_string())
    title += ": " + recording["context"]["title"].get<std::string>();
  std::string escaped;
  for (char ch : title) {
    if (ch == '<') escaped += "&lt;";
    else if (ch == '&') escaped += "&amp;";
    else escaped += ch;
  }
  // Last marker first: each is then found in template text, never in text put in before it.
  std::string page = kViewerHtml;
  replace_once(page, "/*@VIEWER_JS@*/", kViewerJs);
  replace_once(page, "@RECORDING_JSON@", script_safe_json(recording_json));
  replace_once(page, "/*@THREE_JS@*/", three_js_source);
  replace_once(page, "/*@VIEWER_CSS@*/", kViewerCss);
  replace_once(page, "@TITLE@", escaped);
  return page;
}

nlohmann::ordered_json recording_document(const TrialRecording& rec, const TrialResult& result, const TrialSetup& setup,
                                          const std::string& title) {
  const nlohmann::ordered_json setup_json = setup.to_json();
  nlohmann::ordered_json context =
      make_context(make_run_context(nlohmann::json::parse(setup_json.dump()), to_json(setup.physics()), 0, 1));
  context["title"] = title;
  nlohmann::ordered_json doc = recording_json(rec, result, setup_json, context);
  check_recording(nlohmann::json::parse(doc.dump()), title);  // what this walker writes, it must read
  return doc;
}

TrialResult write_trial_replay(const std::string& html_path, const std::string& title, const TrialSetup& setup,
                               std::shared_ptr<const LearnedGait> gait, double record_hz, const std::string& three_js_path) {
  const std::string three = load_three_js(three_js_path);
  RecordOptions record;
  record.record = true;
  record.record_dt_s = 1.0 / record_hz;
  const TrialResult r = run_trial(hoap2_model(), gait, setup, record);
  write_text_atomic(html_path, viewer_page_html(recording_document(*r.recording, r, setup, title).dump(), three));
  return r;
}

}  // namespace walker
