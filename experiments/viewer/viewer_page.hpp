#pragma once
// The replay viewer: one self-contained HTML page per recording (experiments/viewer/recording_json.hpp),
// with three.js (Debian's libjs-three, read at run time) and the viewer's own script and
// style (experiments/viewer/, embedded at build time) inlined. Works offline from disk.
#include <string>

#include <nlohmann/json.hpp>

#include "core/usage_error.hpp"
#include "core/gait_file.hpp"
#include "sim/trial.hpp"

namespace walker {

// The default of --three_js: $WALKER_THREE_JS, else where Debian's libjs-three puts
// three.min.js (no path is compiled in).
std::string default_three_js_path();

// Reads three.js; throws UsageError when the file is missing or is not the classic (UMD)
// build that defines THREE.
std::string load_three_js(const std::string& path);

// The page for a recording that passed check_recording (any JSON serialisation of it).
std::string viewer_page_html(const std::string& recording_json, const std::string& three_js_source);

// The recording of a trial run here, checked as walker view checks it; `title` names it in
// the page. Its "setup" is the trial's whole setup (sim/trial_setup.hpp), as walker run
// --config reads it.
nlohmann::ordered_json recording_document(const TrialRecording& rec, const TrialResult& result, const TrialSetup& setup,
                                          const std::string& title);

// Runs `setup` recorded at record_hz and writes its replay page; returns the trial's result.
TrialResult write_trial_replay(const std::string& html_path, const std::string& title, const TrialSetup& setup,
                               std::shared_ptr<const LearnedGait> gait, double record_hz, const std::string& three_js_path);

// The viewer's embedded assets (generated from experiments/viewer/ by CMake).
extern const char* const kViewerHtml;
extern const char* const kViewerCss;
extern const char* const kViewerJs;

}  // namespace walker
