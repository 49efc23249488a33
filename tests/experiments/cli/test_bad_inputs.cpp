// A battery of bad inputs, as a hostile user would type them: CLI options, config files, specs,
// gait files, checkpoints and output paths. Each case runs the real walker binary in a folder
// of its own and must
//   - exit 2 (a usage or config error, never 0, 1 or a crash),
//   - name the culprit (the option, the key or the path) in its message,
//   - write nothing: the folder, which is also the working folder of the run, holds exactly what
//     the case put there before (no new file, no changed file, no empty output folder).
// {d} in a case stands for its folder, {src} for the checkout, {ref} for the reference folder.
#include <gtest/gtest.h>

#include "tests/experiments/walker_process.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using walker::testing::run_walker;

const std::string kSource = WALKER_SOURCE_DIR;

struct BadInput {
  std::string name;    // the test's name
  std::string args;    // the walker command line
  std::string needle;  // what the message must name
  std::function<void(const fs::path& dir)> prepare = {};  // files the case needs, made before the snapshot
};

// gtest prints a case by this (instead of its bytes).
void PrintTo(const BadInput& b, std::ostream* os) { *os << "walker " << b.args; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// Every file and folder under dir with its content: the "nothing was written" check.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    files[rel] = e.is_directory() ? std::string("<folder>") : slurp(e.path());
  }
  return files;
}

ordered_json committed(const std::string& relative) { return ordered_json::parse(slurp(kSource + "/" + relative)); }

// A file made from a committed JSON file with one change.
std::function<void(const fs::path&)> edited(const std::string& from, const std::string& to,
                                            const std::function<void(ordered_json&)>& edit) {
  return [=](const fs::path& d) {
    ordered_json j = committed(from);
    edit(j);
    put(d / to, j.dump(2));
  };
}

std::function<void(const fs::path&)> text_file(const std::string& name, const std::string& text) {
  return [=](const fs::path& d) { put(d / name, text); };
}

std::function<void(const fs::path&)> gait_edited(const std::function<void(ordered_json&)>& edit) {
  return edited("core/data/hoap2_gait.json", "gait.json", edit);
}

std::function<void(const fs::path&)> spec_edited(const std::function<void(ordered_json&)>& edit) {
  return edited("experiments/data/specs/turning.json", "spec.json", [=](ordered_json& j) {
    j["id"] = "mine";
    j.erase("findings");
    edit(j);
  });
}

// A finished quick run of the stand table with its checkpoint kept in {d}/out, then `edit`
// applied to the checkpoint's text: the start of a --resume case. One thread, so that the
// checkpoint's records are in row order (with two, row 1 can finish first: seen in CI).
const char* kStandRun =
    "reproduce --quick --only static_foot_force_sum --replays none --no_figures --threads 1 --out {d}/out";
std::function<void(const fs::path&)> checkpoint_edited(const std::function<std::string(std::string)>& edit) {
  return [=](const fs::path& d) {
    const auto o = run_walker(replace_all(kStandRun, "{d}", d.string()) + " --keep_checkpoint");
    if (o.code != 0) throw std::runtime_error("the stand run failed: " + o.output);
    const fs::path ck = d / "out" / "reproduce.checkpoint.jsonl";
    put(ck, edit(slurp(ck)));
  };
}

// The second line of a checkpoint (its first record), changed by replacing `from` with `to`.
std::function<std::string(std::string)> in_first_record(const std::string& from, const std::string& to) {
  return [=](std::string text) {
    const std::size_t begin = text.find('\n') + 1, at = text.find(from, begin);
    if (at == std::string::npos || at > text.find('\n', begin)) throw std::runtime_error("no '" + from + "' in record 1");
    return text.replace(at, from.size(), to);
  };
}

std::vector<BadInput> cases() {
  const std::string spec = "sweep {d}/spec.json --quick --out {d}/out";
  const std::string run = "run --duration_s 0.1";
  const std::string resume = std::string(kStandRun) + " --resume";
  std::vector<BadInput> c = {
      // --- command-line options
      {"UnknownCommand", "fly", "'fly'"},
      {"UnknownOption", run + " --bogus 1", "--bogus"},
      {"TextForANumber", run + " --slope_deg abc", "--slope_deg"},
      {"NumberOutOfRange", run + " --slope_deg 90", "--slope_deg"},
      {"NanNumber", run + " --B_ankle nan", "--B_ankle"},
      {"InfiniteNumber", "run --duration_s inf", "--duration_s"},
      {"OptionGivenTwice", run + " --slope_deg 1 --slope_deg 2", "--slope_deg"},
      {"MissingValue", "run --record", "--record"},
      {"FlagWithAValue", run + " --ankle=1", "--ankle"},
      {"StrayArgument", "reproduce extra --out {d}/out", "'extra'"},
      {"BadChoice", run + " --stepper bogus", "--stepper"},
      {"FractionalThreadsReproduce", "reproduce --quick --threads 2.5 --out {d}/out", "--threads"},
      {"FractionalRepeatsReproduce", "reproduce --quick --repeats 2.5 --out {d}/out", "--repeats"},
      {"FractionalThreadsRecords", "records --quick --threads 2.5 --out {d}/out", "--threads"},
      {"FractionalBudgetRecords", "records --quick --budget 1.5 --out {d}/out", "--budget"},
      {"FractionalThreadsScalingLaws", "scaling-laws --quick --threads 2.5 --out {d}/out", "--threads"},
      {"FractionalSeedsScalingLaws", "scaling-laws --quick --seeds 1.5 --out {d}/out", "--seeds"},
      {"FractionalThreadsOptimize", "optimize --threads 2.5 --out {d}/o.json", "--threads"},
      {"FractionalRepeatsBench", "bench --quick --repeats 2.5", "--repeats"},
      {"FractionalParallelTrialsBench", "bench --quick --parallel_trials 3.5", "--parallel_trials"},
      {"FractionalQuickStepIterations", run + " --stepper quick_step --quick_step_iterations 1.5", "--quick_step_iterations"},
      {"FractionalThreadsFidelity", "fidelity --threads 2.5 --out {d}", "--threads"},
      {"ControlStepNotAMultiple", run + " --control_dt_s 0.007", "control_dt_s"},
      {"ControlStepNotAMultipleReproduce", "reproduce --quick --control_dt_s 0.007 --out {d}/out", "control_dt_s"},
      {"OnlyEmpty", "reproduce --quick --only \"\" --out {d}/out", "--only"},
      {"OnlyCommas", "reproduce --quick --only ,, --out {d}/out", "--only"},
      {"OnlyTrailingComma", "reproduce --quick --only turning, --out {d}/out", "--only"},
      {"OnlyTwice", "reproduce --quick --only turning,turning --out {d}/out", "'turning' given twice"},
      {"OnlyUnknownTable", "reproduce --quick --only nosuch --out {d}/out", "'nosuch'"},
      {"RecordsOnlyEmpty", "records --quick --only \"\" --out {d}/out", "--only"},
      {"RecordsOnlyTwice", "records --quick --only highest_speed,highest_speed --out {d}/out", "'highest_speed' given twice"},
      {"RecordsOnlyUnknown", "records --quick --only fastest --out {d}/out", "'fastest'"},
      {"WrongSpecsFolder", "reproduce --quick --specs {d}/nospecs --out {d}/out", "{d}/nospecs"},
      {"BadStepperLeavesNoOutFolder", "reproduce --quick --stepper bogus --out {d}/out", "--stepper"},
      {"BadPhysicsProfile", "reproduce --quick --physics bogus --out {d}/out", "--physics"},
      {"ResumeAndForce", "reproduce --quick --resume --force --out {d}/out", "--resume"},
      {"BadReplays", "reproduce --quick --replays bogus --out {d}/out", "--replays"},
      {"MissingBesideFolder", "reproduce --quick --beside {d}/nobeside --out {d}/out", "{d}/nobeside"},
      {"IdleModelSetting", "reproduce --quick --only baseline_no_feedback --B_knee 200 --out {d}/out", "--B_knee"},
      {"SweepWithoutSpec", "sweep --quick", "spec file"},
      {"ReplaySpeedZero", "replay --speed 0", "--speed"},
      {"StandNegativeSeconds", "stand --seconds -1", "--seconds"},
      {"StandBadPhysics", "stand --physics bogus", "--physics"},
      {"OptimizeUnknownSpaceName", "optimize --space bogus:0:1 --out {d}/o.json", "'bogus'"},
      {"OptimizeBadConditionList", "optimize --speed 1,abc --out {d}/o.json", "--speed"},
      {"SweepBadStepper", "sweep {src}/experiments/data/examples/speed_with_scaled_gains.json --stepper bogus --out {d}/out",
       "--stepper"},
      // --- output paths: a missing parent is an error, nothing is created
      {"RunRecordMissingFolder", run + " --record {d}/missing/x.csv", "{d}/missing"},
      {"RunRecordIsAFolder", run + " --record {d}", "{d}"},
      {"RunViewMissingFolder", run + " --view {d}/missing/x.html", "{d}/missing"},
      {"OptimizeOutMissingFolder", "optimize --budget 1 --out {d}/missing/o.json", "{d}/missing"},
      {"OptimizeReplayMissingFolder", "optimize --budget 1 --ankle --space B_ankle:0:1 --replay {d}/missing/r.html --out {d}/o.json",
       "{d}/missing"},
      {"PhysicsStudyOutMissingFolder", "physics-study --quick --out {d}/missing/p.json", "{d}/missing"},
      {"BenchOutMissingFolder", "bench --quick --out {d}/missing/b.json", "{d}/missing"},
      {"LearnOutMissingFolder", "learn --csv {ref}/hoap2_walk.csv --out {d}/missing/g.json", "{d}/missing"},
      {"LearnFiguresMissingFolder", "learn --csv {ref}/hoap2_walk.csv --from_gait {src}/core/data/hoap2_gait.json --figures {d}/missing/f",
       "{d}/missing"},
      {"RecordsOutMissingFolder", "records --quick --out {d}/missing/r", "{d}/missing"},
      {"ScalingLawsOutMissingFolder", "scaling-laws --quick --out {d}/missing/s", "{d}/missing"},
      {"ReproduceOutMissingFolder", "reproduce --quick --out {d}/missing/r", "{d}/missing"},
      {"ReproduceOutIsAFile", "reproduce --quick --out {d}/file", "{d}/file", text_file("file", "x")},
      {"SweepOutMissingFolder", "sweep {src}/experiments/data/examples/speed_with_scaled_gains.json --out {d}/missing/s",
       "{d}/missing"},
      {"FidelityOutMissingFolder", "fidelity --out {d}/missing/f", "{d}/missing"},
      {"ViewNotARecording", "view {d}/rec.json --out {d}/v.html", "{d}/rec.json", text_file("rec.json", "{}")},
      {"ViewOutMissingFolder", "view {d}/rec.json --out {d}/missing/v.html", "{d}/missing", text_file("rec.json", "{}")},
      // --- config files
      {"ConfigMissingFile", "run --config {d}/none.json", "{d}/none.json"},
      {"ConfigSyntaxError", "run --config {d}/c.json", "{d}/c.json", text_file("c.json", "{\"gains\": {")},
      {"ConfigUnknownKey", "run --config {d}/c.json", "gains.B_kneee", text_file("c.json", R"({"gains": {"B_kneee": 1}})")},
      {"ConfigOutOfRange", "run --config {d}/c.json", "condition.speed", text_file("c.json", R"({"condition": {"speed": -3}})")},
      {"ConfigWrongType", "run --config {d}/c.json", "reflexes.knee", text_file("c.json", R"({"reflexes": {"knee": "yes"}})")},
      {"ConfigDuplicateKey", "run --config {d}/c.json", "speed",
       text_file("c.json", R"({"condition": {"speed": 1, "speed": 2}})")},
      {"ConfigOverflow", "run --config {d}/c.json", "speed", text_file("c.json", R"({"condition": {"speed": 1e999}})")},
      {"ConfigControlStep", "run --config {d}/c.json", "control_dt_s",
       text_file("c.json", R"({"controller": {"control_dt_s": 0.007}})")},
      {"ConfigBadPointer", "run --config {d}/c.json#/nope", "/nope", text_file("c.json", R"({"gains": {}})")},
      {"ConfigIsAGaitFile", "run --config {src}/core/data/hoap2_gait.json", "unknown key"},
      {"SpecIsNotASpec", "sweep {d}/spec.json --out {d}/out", "id", text_file("spec.json", "{}")},
      {"OptimizeConfigUnknownKey", "optimize --config {d}/c.json --out {d}/o.json", "budgett",
       text_file("c.json", R"({"budgett": 3})")},
      {"OptimizeConfigFractionalThreads", "optimize --config {d}/c.json --out {d}/o.json", "threads",
       text_file("c.json", R"({"threads": 2.5})")},
      // --- experiment specs
      {"SpecMissingFile", "sweep {d}/none.json --out {d}/out", "{d}/none.json"},
      {"SpecSyntaxError", spec, "{d}/spec.json", text_file("spec.json", "{\"id\": \"x\",")},
      {"SpecAlphaPlusBetaTooLarge", spec, "rows[0].alpha_plus_beta_rad",
       spec_edited([](ordered_json& j) { j["rows"][0]["alpha_plus_beta_rad"] = 5; })},
      {"SpecAlphaPlusBetaNegative", spec, "rows[0].alpha_plus_beta_rad",
       spec_edited([](ordered_json& j) { j["rows"][0]["alpha_plus_beta_rad"] = -1; })},
      {"SpecUnknownRowSetting", spec, "rows[1].B_kneee", spec_edited([](ordered_json& j) { j["rows"][1]["B_kneee"] = 1; })},
      {"SpecUnknownTopKey", spec, "bogus", spec_edited([](ordered_json& j) { j["bogus"] = 1; })},
      {"SpecFractionalRepeats", spec, "repeats", spec_edited([](ordered_json& j) { j["repeats"] = 2.5; })},
      {"SpecMissingId", spec, "id", spec_edited([](ordered_json& j) { j.erase("id"); })},
      {"SpecBadId", spec, "id", spec_edited([](ordered_json& j) { j["id"] = "../x"; })},
      {"SpecNoRows", spec, "rows", spec_edited([](ordered_json& j) { j["rows"] = ordered_json::array(); })},
      {"SpecBaseOutOfRange", spec, "base.condition.speed", spec_edited([](ordered_json& j) { j["base"]["condition"]["speed"] = 9; })},
      {"SpecRowControlStep", spec, "rows[0]", spec_edited([](ordered_json& j) { j["rows"][0]["control_dt_s"] = 0.007; })},
      {"SpecUnknownThesisTable", spec, "thesis.table", spec_edited([](ordered_json& j) { j["thesis"]["table"] = "nosuch"; })},
      {"ListReportsABrokenSpec", "reproduce --list --specs {d}/specs", "turning.json",
       [](const fs::path& d) {
         for (const auto& e : fs::directory_iterator(kSource + "/experiments/data/specs")) put(d / "specs" / e.path().filename(), slurp(e.path()));
         put(d / "specs" / "turning.json", "{\"id\": \"turning\",");
       }},
      // --- gait files
      {"GaitMissingFile", run + " --gait {d}/none.json", "{d}/none.json"},
      {"GaitNotJson", run + " --gait {d}/gait.json", "{d}/gait.json", text_file("gait.json", "not json")},
      {"GaitUnknownKey", run + " --gait {d}/gait.json", "periode_s", gait_edited([](ordered_json& j) { j["periode_s"] = 1; })},
      {"GaitUnknownOscillatorKey", run + " --gait {d}/gait.json", "dofs.r_knee.oscillators[0].phase",
       gait_edited([](ordered_json& j) { j["dofs"]["r_knee"]["oscillators"][0]["phase"] = 0; })},
      {"GaitMissingKey", run + " --gait {d}/gait.json", "period_s", gait_edited([](ordered_json& j) { j.erase("period_s"); })},
      {"GaitWrongType", run + " --gait {d}/gait.json", "dofs.l_hip1.offset_rad",
       gait_edited([](ordered_json& j) { j["dofs"]["l_hip1"]["offset_rad"] = "zero"; })},
      {"GaitBadForReproduce", "reproduce --quick --gait {d}/gait.json --out {d}/out", "periode_s",
       gait_edited([](ordered_json& j) { j["periode_s"] = 1; })},
      {"GaitBadForOptimize", "optimize --budget 1 --ankle --space B_ankle:0:1 --gait {d}/gait.json --out {d}/o.json", "{d}/gait.json",
       text_file("gait.json", "{}")},
      // --- checkpoints (a finished stand run, its checkpoint edited, then --resume)
      {"CheckpointNegativeRowIndex", resume, "row_index -1", checkpoint_edited(in_first_record("\"row_index\":0", "\"row_index\":-1"))},
      {"CheckpointFractionalRowIndex", resume, "line 2", checkpoint_edited(in_first_record("\"row_index\":0", "\"row_index\":0.5"))},
      {"CheckpointRecordWithoutResult", resume, "line 2",
       checkpoint_edited(in_first_record("\"result\":", "\"outcome\":"))},
      {"CheckpointDetailWithoutAField", resume, "sum_force_N", checkpoint_edited(in_first_record("\"sum_force_N\"", "\"sum_N\""))},
      {"CheckpointCorruptRecord", resume, "line 2", checkpoint_edited(in_first_record("{\"row_index\"", "#{\"row_index\""))},
      {"CheckpointOfAnotherGait", resume, "gait", checkpoint_edited([](std::string t) {
         const std::size_t at = t.find("\"gait\":\"") + 8;
         return t.replace(at, 4, "0000");
       })},
      {"CheckpointNeedsResumeOrForce", kStandRun, "--resume", checkpoint_edited([](std::string t) { return t; })},
      // --- earlier tables beside the run in --out
      {"NeighbourTableNotJson", std::string(kStandRun), "{d}/out/turning.json", text_file("out/turning.json", "[1, 2")},
      {"NeighbourTableWrongShape", std::string(kStandRun), "{d}/out/turning.json",
       text_file("out/turning.json", R"({"context": {}, "id": "turning", "rows": [{"compare": 1, "label": "x"}]})")},
      {"NeighbourTableWrongTypes", std::string(kStandRun), "{d}/out/turning.json",
       text_file("out/turning.json", R"({"context": {}, "id": "turning", "section": "4.2", "agreement": {"walks_on_agreement_share": "all"},
                 "assumptions": [], "rows": [{"row": 0, "label": "x", "values": {}, "compare": {"thesis": 1, "ours": 2}}]})")},
      // --- an option misspelt, a table row's trial, the CSV export
      {"UnknownOptionSuggestsTheOneMeant", run + " --slope 5", "did you mean --slope_deg?"},
      {"RepeatWithoutConfig", run + " --repeat 1", "--repeat"},
      {"RepeatOfNoTableRow", run + " --config {d}/c.json --repeat 1", "#/rows/N/setup", text_file("c.json", "{}")},
      {"RepeatOutOfRange", run + " --config {d}/t.json#/rows/0/setup --repeat 5", "rows[0].repeats",
       text_file("t.json", R"({"id": "t", "rows": [{"setup": {}, "repeats": [{"start_phase_rad": 0, "status": "fell"}]}]})")},
      {"RepeatOfARowPastTheEnd", run + " --config {d}/t.json#/rows/4/setup --repeat 0", "{d}/t.json",
       text_file("t.json", R"({"id": "t", "rows": [{"setup": {}, "repeats": [{"start_phase_rad": 0, "status": "fell"}]}]})")},
      {"ExportWithoutTable", "export --csv", "the table"},
      {"ExportWithoutFormat", "export {src}/results/turning.json", "--csv"},
      {"ExportMissingTable", "export {d}/none.json --csv", "{d}/none.json"},
      {"ExportNotJson", "export {d}/t.json --csv", "{d}/t.json", text_file("t.json", "[1, 2")},
      {"ExportNotATable", "export {d}/t.json --csv", "not a result table", text_file("t.json", R"({"budget": 3})")},
      {"ExportRowWithoutSetup", "export {d}/t.json --csv", "rows[0].setup",
       text_file("t.json", R"({"id": "t", "rows": [{"label": "a", "repeats": []}]})")},
      {"ExportUnknownSetting", "export {d}/t.json --csv", "rows[0].setup.gains.B_kneee",
       text_file("t.json", R"({"id": "t", "rows": [{"setup": {"gains": {"B_kneee": 1}}, "repeats": [{"status": "fell"}]}]})")},
      {"SweepEmptyOut", "sweep {src}/experiments/data/examples/speed_with_scaled_gains.json --quick --out \"\"", "--out: empty path"},
      {"ReproduceEmptyOut", "reproduce --quick --only turning --out \"\"", "--out: empty path"},
      {"ExportOutMissingFolder", "export {src}/results/turning.json --csv --out {d}/missing/t.csv", "{d}/missing"},
      // --- a spec's figure, snapped ranges, a measure of another kind of spec
      {"SpecFigureUnknownKey", spec, "figure.bogus", spec_edited([](ordered_json& j) { j["figure"] = {{"bogus", 1}}; })},
      {"SpecFigureXNotSwept", spec, "figure.x", spec_edited([](ordered_json& j) { j["figure"] = {{"x", "speed"}}; })},
      {"SpecFigureXNotANumber", spec, "figure.x", spec_edited([](ordered_json& j) {
         j["sweep"] = {{"ankle_c", {"foot", "body"}}};
         j["base"]["reflexes"]["ankle"] = true;
         j["figure"] = {{"x", "ankle_c"}};
       })},
      {"SpecFigureSeriesNotSwept", spec, "figure.series", spec_edited([](ordered_json& j) { j["figure"] = {{"series", "B_knee"}}; })},
      {"SpecFigureLogXAtZero", spec, "figure.log_x", spec_edited([](ordered_json& j) {
         j["rows"][0]["alpha_plus_beta_rad"] = 0;
         j["figure"] = {{"x", "alpha_plus_beta_rad"}, {"log_x", true}};
       })},
      {"SpecSnapBesideSteps", spec, "steps", spec_edited([](ordered_json& j) {
         j["sweep"] = {{"amplitude", {{"from", 0.5}, {"to", 1}, {"log", true}, {"snap", "1-2-5"}, {"steps", 3}}}};
       })},
      {"SpecSnapWithoutLog", spec, "snap", spec_edited([](ordered_json& j) {
         j["sweep"] = {{"amplitude", {{"from", 0.5}, {"to", 1}, {"snap", "1-2-5"}}}};
       })},
      {"SpecSnapUnknown", spec, "snap", spec_edited([](ordered_json& j) {
         j["sweep"] = {{"amplitude", {{"from", 0.5}, {"to", 1}, {"log", true}, {"snap", "1-3"}}}};
       })},
      {"SpecSnapNoRoundValue", spec, "amplitude", spec_edited([](ordered_json& j) {
         j["sweep"] = {{"amplitude", {{"from", 0.6}, {"to", 0.9}, {"log", true}, {"snap", "1-2-5"}}}};
       })},
      {"SpecMeasureOfAStandSpec", spec, "measure", spec_edited([](ordered_json& j) { j["measure"] = "sum_force_N"; })},
      {"SpecUnknownMeasure", spec, "measure", spec_edited([](ordered_json& j) { j["measure"] = "energy"; })},
  };
  return c;
}

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ExitTwoNameTheCulpritWriteNothing) {
  const BadInput& b = GetParam();
  const fs::path dir = walker::testing::fresh_dir("bad_" + b.name);
  if (b.prepare) b.prepare(dir);
  const auto before = snapshot(dir);
  auto fill = [&](const std::string& s) {
    return replace_all(replace_all(replace_all(s, "{d}", dir.string()), "{src}", kSource), "{ref}", WALKER_REFERENCE_DIR);
  };
  // Run inside {d}: an output that a default relative path (results/, sweeps/, optimize.json)
  // would put in the working folder is caught by the snapshot too.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const auto o = run_walker(fill(b.args));
  fs::current_path(cwd);
  EXPECT_EQ(o.code, 2) << fill(b.args) << "\n" << o.output;
  EXPECT_NE(o.output.find(fill(b.needle)), std::string::npos) << "the message must name " << fill(b.needle) << ":\n" << o.output;
  const auto after = snapshot(dir);
  for (const auto& [path, content] : after) {
    const auto it = before.find(path);
    EXPECT_TRUE(it != before.end()) << "written: " << path;
    if (it != before.end()) {
      EXPECT_TRUE(it->second == content) << "changed: " << path;
    }
  }
  EXPECT_EQ(before.size(), after.size()) << "files removed";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Battery, BadInputs, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

TEST(BadInputsBattery, HasAtLeastSixtyCases) { EXPECT_GE(cases().size(), 60u); }

}  // namespace
