// A battery of bad inputs, as a hostile user would type them: CLI options, config files, specs,
// gait files, checkpoints, recordings, output paths and corrupt earlier tables in --out. The
// rule each case must keep (exit 2, the culprit named, nothing written) and the helpers are in
// bad_input_battery.hpp; what may be at an output path is test_bad_output_paths.cpp.
#include <gtest/gtest.h>

#include "tests/experiments/cli/bad_input_battery.hpp"
#include "tests/experiments/walker_process.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using namespace walker::testing;

const std::string kSource = WALKER_SOURCE_DIR;
const std::string kStandRun = stand_run();

// A recording of a short trial in {d}/rec.json, then `edit` applied to it.
std::function<void(const fs::path&)> recording_edited(const std::function<void(ordered_json&)>& edit) {
  return [=](const fs::path& d) {
    run_for_case("run --duration_s 0.3 --record {d}/rec.json", d);
    ordered_json j = ordered_json::parse(file_text(d / "rec.json"));
    edit(j);
    put(d / "rec.json", j.dump());
  };
}

// A spec of one's own in {d}/spec.json: the ankle reflex on, `sweep` its rows.
std::function<void(const fs::path&)> ankle_spec(const std::string& sweep, const std::string& id = "mine") {
  return text_file("spec.json", R"({"id": ")" + id + R"(", "base": {"condition": {"duration_s": 1}, "reflexes": {"ankle": true}},
                                   "sweep": )" + sweep + "}");
}

// The committed lowest_gravity record spec, changed, as the only spec in {d}/recs.
std::function<void(const fs::path&)> record_spec_edited(const std::function<void(ordered_json&)>& edit) {
  return edited("experiments/data/records/lowest_gravity.json", "recs/lowest_gravity.json", edit);
}

// The two shards of the stand table in {d}/s (one trial each).
void stand_shards(const fs::path& d) {
  for (const char* k : {"1/2", "2/2"}) run_for_case(std::string(kStandRun).replace(kStandRun.find("{d}/out"), 7, "{d}/s") + " --shard " + k, d);
}
const std::string kStandShards = "{d}/s/reproduce.checkpoint.shard-1-of-2.jsonl {d}/s/reproduce.checkpoint.shard-2-of-2.jsonl";

// A copy of a committed full result in {d}/out.
std::function<void(const fs::path&)> committed_result(const std::string& name) {
  return [=](const fs::path& d) { put(d / "out" / name, file_text(kSource + "/results/" + name)); };
}

std::vector<BadInput> cases() {
  const std::string spec = "sweep {d}/spec.json --quick --out {d}/out";
  const std::string run = "run --duration_s 0.1";
  const std::string resume = kStandRun + " --resume";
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
         for (const auto& e : fs::directory_iterator(kSource + "/experiments/data/specs")) put(d / "specs" / e.path().filename(), file_text(e.path()));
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
      {"NeighbourTableNotJson", kStandRun, "{d}/out/turning.json", text_file("out/turning.json", "[1, 2")},
      {"NeighbourTableWrongShape", kStandRun, "{d}/out/turning.json",
       text_file("out/turning.json", R"({"context": {}, "id": "turning", "rows": [{"compare": 1, "label": "x"}]})")},
      {"NeighbourTableWrongTypes", kStandRun, "{d}/out/turning.json",
       text_file("out/turning.json", R"({"context": {}, "id": "turning", "section": "4.2", "agreement": {"walks_on_agreement_share": "all"},
                 "assumptions": [], "rows": [{"row": 0, "label": "x", "values": {}, "compare": {"thesis": 1, "ours": 2}}]})")},

      // === issue 23 ===
      // 2. outputs that would overwrite inputs or each other
      {"ViewOutIsTheRecording", "view {d}/rec.json --out {d}/rec.json", "is also the recording",
       recording_edited([](ordered_json&) {})},
      {"RunRecordIsTheView", run + " --record {d}/x.html --view {d}/x.html", "--record and --view name the same file"},
      {"RunRecordIsTheConfig", "run --config {d}/c.json --record {d}/c.json", "is also --config",
       text_file("c.json", R"({"condition": {"duration_s": 0.1}})")},
      {"RunRecordIsTheGait", run + " --gait {d}/gait.json --record {d}/gait.json", "is also --gait",
       edited("core/data/hoap2_gait.json", "gait.json", [](ordered_json&) {})},
      {"OptimizeOutIsTheConfig", "optimize --config {d}/c.json --out {d}/c.json", "is also --config",
       text_file("c.json", R"({"budget": 1, "reflexes": {"ankle": true}, "space": "B_ankle:0:1"})")},
      {"OptimizeReplayIsTheOut", "optimize --budget 1 --ankle --space B_ankle:0:1 --out {d}/o.html --replay {d}/o.html",
       "--out and --replay name the same file"},
      // 3. results overwritten silently
      {"QuickOverAFullTable", "reproduce --quick --only turning --replays none --no_figures --out {d}/out",
       "{d}/out/turning.json' holds a full run's result", committed_result("turning.json")},
      {"FinishedOutNeedsForce", kStandRun, "{d}/out/REPORT.md' holds the result of an earlier run",
       [](const fs::path& d) { run_for_case(kStandRun, d); }},
      {"SweepOverAnEarlierTable", spec, "{d}/out/mine.json' holds the result of an earlier run",
       all_of({spec_edited([](ordered_json&) {}), text_file("out/mine.json", "{}")})},
      {"SweepQuickOverAFullTable", "sweep {d}/spec.json --quick --out {d}/out", "{d}/out/turning.json' holds a full run's result",
       all_of({edited("experiments/data/specs/turning.json", "spec.json", [](ordered_json& j) { j.erase("findings"); }),
               committed_result("turning.json")})},
      {"RecordsQuickOverFull", "records --quick --out {d}/out", "{d}/out/records.json' holds a full run's result",
       committed_result("records.json")},
      {"ScalingLawsQuickOverFull", "scaling-laws --quick --out {d}/out", "{d}/out/scaling_laws.json' holds a full run's result",
       committed_result("scaling_laws.json")},
      {"FidelityQuickOverFull", "fidelity --quick --out {d}/out", "{d}/out/fidelity.json' holds a full run's result",
       committed_result("fidelity.json")},
      {"SpecIdIsReport", spec, "'REPORT' is reserved", spec_edited([](ordered_json& j) { j["id"] = "REPORT"; })},
      {"SpecIdIsReportInLowerCase", spec, "'report' is reserved", spec_edited([](ordered_json& j) { j["id"] = "report"; })},
      {"SpecIdIsRecords", spec, "'records' is reserved", spec_edited([](ordered_json& j) { j["id"] = "records"; })},
      {"SpecIdIsReproduce", spec, "'reproduce' is reserved", spec_edited([](ordered_json& j) { j["id"] = "reproduce"; })},
      // 4. nesting deeper than the stated limit, in every reader
      {"SweepDeeplyNestedSpec", spec, "{d}/spec.json: rows", text_file("spec.json", deep_json(100000, R"({"id": "x", "rows": )", "}"))},
      {"RunDeeplyNestedConfig", "run --config {d}/c.json", "nested deeper than 64",
       text_file("c.json", deep_json(100000, R"({"gains": {"B_ankle": )", "}}"))},
      {"OptimizeDeeplyNestedConfig", "optimize --config {d}/c.json --out {d}/o.json", "{d}/c.json",
       text_file("c.json", deep_json(100000, R"({"budget": )", "}"))},
      {"RecordSpecDeeplyNested", "records --quick --records {d}/recs --out {d}/out", "{d}/recs/x.json",
       text_file("recs/x.json", deep_json(100000, R"({"id": "x", "space": )", "}"))},
      {"ViewDeeplyNestedRecording", "view {d}/rec.json --out {d}/v.html", "{d}/rec.json",
       text_file("rec.json", deep_json(100000, R"({"format": )", "}"))},
      {"CheckpointDeeplyNestedRecord", resume, "line 2",
       checkpoint_edited(in_first_record("\"params\":{", "\"params\":{\"deep\":" + deep_json(100000) + ","))},
      {"NeighbourTableDeeplyNested", kStandRun, "{d}/out/turning.json", text_file("out/turning.json", deep_json(100000))},
      {"SpecRowValueDeeplyNested", spec, "rows[0]",
       spec_edited([](ordered_json& j) { j["rows"][0]["alpha_plus_beta_rad"] = ordered_json::parse(deep_json(60)); })},
      // 6. constraints between settings, checked with the settings
      {"RunSupportFractionsCross", run + " --support_on_fraction 0.1 --support_off_fraction 0.5",
       "support_off_fraction: 0.5 must be below support_on_fraction (0.1)"},
      {"ReproduceSupportFractionsCross", "reproduce --quick --support_off_fraction 0.5 --support_on_fraction 0.1 --out {d}/out",
       "support_off_fraction: 0.5 must be below support_on_fraction (0.1)"},
      {"OptimizeSupportFractionsCross",
       "optimize --ankle --space B_ankle:0:1 --support_off_fraction 0.5 --support_on_fraction 0.1 --out {d}/o.json",
       "support_off_fraction: 0.5 must be below support_on_fraction (0.1)"},
      {"ConfigSupportFractionsCross", "run --config {d}/c.json", "support_off_fraction: 0.5 must be below support_on_fraction (0.1)",
       text_file("c.json", R"({"controller": {"support_on_fraction": 0.1, "support_off_fraction": 0.5}})")},
      {"SpecRowSupportFractionsCross", spec, "rows[0]: support_off_fraction: 0.5 must be below support_on_fraction",
       spec_edited([](ordered_json& j) {
         j["rows"][0]["support_on_fraction"] = 0.1;
         j["rows"][0]["support_off_fraction"] = 0.5;
       })},
      {"SpecBaseSupportFractionsCross", spec, "support_off_fraction: 0.5 must be below support_on_fraction",
       spec_edited([](ordered_json& j) { j["base"]["controller"] = {{"support_on_fraction", 0.1}, {"support_off_fraction", 0.5}}; })},
      {"SpecProductOfTwoLongRanges", spec, "sweep.product: makes 25000000 rows, more than the 10000",
       ankle_spec(R"({"product": [{"B_ankle": {"from": 0, "to": 1, "steps": 5000}}, {"speed": {"from": 1, "to": 2, "steps": 5000}}]})")},
      {"SpecRangeLongerThanTheRowLimit", spec, "100000 values, more than the 10000",
       ankle_spec(R"({"B_ankle": {"from": 0, "to": 1, "steps": 100000}})")},
      // 7. specs that would mean something else than they say
      {"SpecSameSettingSweptTwiceInAProduct", spec, "'B_ankle' is swept by two nodes of this product",
       ankle_spec(R"({"product": [{"B_ankle": [0.1, 0.2]}, {"B_ankle": [0.3, 0.4]}]})")},
      {"SpecSameSettingSweptTwiceInAZip", spec, "sweep.zip[1]: 'B_ankle' is swept by two nodes of this zip",
       ankle_spec(R"({"zip": [{"B_ankle": [0.1, 0.2]}, {"B_ankle": [0.3, 0.4]}]})")},
      {"SpecThesisKeyNotInTheTable", spec, "thesis.key", spec_edited([](ordered_json& j) { j["thesis"]["key"] = "nokey"; })},
      {"SpecRowsUnlikeTheThesisTable", spec, "thesis table 'turning' has 4 rows, this spec 3",
       spec_edited([](ordered_json& j) { j["rows"].erase(j["rows"].size() - 1); })},
      {"SpecSweepMatchedToAThesisTable", spec, "has 4 rows, this spec 40",
       spec_edited([](ordered_json& j) {
         j.erase("rows");
         j["sweep"] = {{"alpha_plus_beta_rad", {{"from", 0.0}, {"to", 0.3}, {"steps", 40}}}};
       })},
      // 8. checkpoints that are not what this run wrote
      {"CheckpointEditedResult", resume, "line 2: the record fails its integrity check",
       checkpoint_edited(in_first_record("\"sum_force_N\":", "\"sum_force_N\":1"))},
      {"CheckpointEditedStatus", resume, "line 2: the record fails its integrity check",
       checkpoint_edited(in_first_record("\"status\":\"standing\"", "\"status\":\"diverged\""))},
      {"CheckpointHeaderClaimsMoreRows", resume, "the header claims 999 rows, this run has 2",
       checkpoint_edited([](std::string t) { return replace_all(t, "\"rows\":2,", "\"rows\":999,"); })},
      {"CheckpointHeaderEdited", resume, "line 1: the header fails its integrity check",
       checkpoint_edited([](std::string t) { return replace_all(t, "\"command\":[\"reproduce\"", "\"command\":[\"sweep\""); })},
      {"CheckpointRecordWithoutCheck", resume, "line 2: the record has no integrity check",
       checkpoint_edited([](std::string t) {
         const std::size_t line2 = t.find('\n') + 1, at = t.find(",\"check\":\"", line2);
         return t.erase(at, 27);  // ,"check":"<16 hex digits>"
       })},
      {"CheckpointLineOfAnotherRun", resume, "line 2: the record fails its integrity check",
       [](const fs::path& d) {
         // The same row of the same table, run under another physics: a foreign line.
         run_for_case(replace_all(kStandRun, "{d}/out", "{d}/other") + " --physics webots --keep_checkpoint", d);
         const std::string other = file_text(d / "other" / "reproduce.checkpoint.jsonl");
         fs::remove_all(d / "other");
         checkpoint_edited([&](std::string t) {
           const std::size_t a = t.find('\n') + 1, b = t.find('\n', a) + 1;
           const std::size_t oa = other.find('\n') + 1, ob = other.find('\n', oa) + 1;
           return t.replace(a, b - a, other.substr(oa, ob - oa));
         })(d);
       }},
      // 9. merge
      {"MergeOutIsAFile", "merge " + kStandShards + " --out {d}/file", "--out: '{d}/file' exists and is not a folder",
       all_of({stand_shards, text_file("file", "x")})},
      {"MergeIntoAFolderWithResults", "merge " + kStandShards + " --out {d}/m", "{d}/m/turning.json' holds a result",
       all_of({stand_shards, text_file("m/turning.json", "{}")})},
      {"MergeWhoseFinishingRunFailsLeavesNothing", "merge {d}/s/mine.checkpoint.shard-1-of-2.jsonl {d}/s/mine.checkpoint.shard-2-of-2.jsonl --out {d}/m",
       "checkpoint made by a different run",
       [](const fs::path& d) {
         // Shards of a sweep, then its spec changed: the finishing run refuses the merged checkpoint.
         spec_edited([](ordered_json& j) { j["quick_duration_s"] = 0.5; })(d);
         for (const char* k : {"1/2", "2/2"}) run_for_case(std::string("sweep {d}/spec.json --quick --out {d}/s --shard ") + k, d);
         spec_edited([](ordered_json& j) { j["quick_duration_s"] = 0.6; })(d);
       }},
      // 10. silent acceptances
      {"FindingOfATableNotRun", spec, "findings[0].all[0].walks_on[0].table: no table 'nosuch' in this run",
       spec_edited([](ordered_json& j) {
         j["findings"] = ordered_json::parse(R"([{"id": "f", "claim": "c", "all": [{"walks_on": [{"table": "nosuch", "row": "x"}]}]}])");
       })},
      {"StandSpecWithAGainRow", "sweep {d}/spec.json --quick --out {d}/out", "does nothing: a stand spec reads only",
       edited("experiments/data/specs/static_foot_force_sum.json", "spec.json", [](ordered_json& j) {
         j["rows"][0]["ankle"] = true;
         j["rows"][0]["B_ankle"] = 0.1;
       })},
      {"BestFrequencySpecWithASpeedRow", "sweep {d}/spec.json --quick --out {d}/out", "rows[0].speed: does nothing",
       edited("experiments/data/specs/reduced_gravity.json", "spec.json", [](ordered_json& j) { j["rows"][0]["speed"] = 1.2; })},
      {"PoseInATrialsRow", spec, "rows[0].pose", spec_edited([](ordered_json& j) { j["rows"][0]["pose"] = {{"torso", 0.1}}; })},
      {"FragileRepeatsNotAboveRepeats", "reproduce --quick --only turning --repeats 4 --fragile_repeats 2 --out {d}/out",
       "--fragile_repeats 2 does nothing"},
      {"RecordHzWithoutRecord", run + " --record_hz 10", "--record_hz does nothing without --record or --view"},
      {"RecordEmptyPath", run + " --record \"\"", "--record: an empty value"},
      {"ViewEmptyPath", run + " --view \"\"", "--view: an empty value"},
      {"OptimizeCheckPhasesEmpty", "optimize --check_phases_rad \"\" --out {d}/o.json", "--check_phases_rad: an empty value"},
      {"OptimizeConfigEmptySpeedList", "optimize --config {d}/c.json --out {d}/o.json", "conditions.speed: an empty list",
       text_file("c.json", R"({"conditions": {"speed": []}})")},
      {"OptimizeConfigSpeedTwice", "optimize --config {d}/c.json --out {d}/o.json", "conditions.speed[1]: the value appears twice",
       text_file("c.json", R"({"conditions": {"speed": [1.1, 1.1]}})")},
      {"OptimizeSpeedTwice", "optimize --speed 1.1,1.1 --out {d}/o.json", "--speed: '1.1' given twice"},
      {"RecordsCheckPhasesTwice", "records --quick --check_phases_rad 0.5,0.5 --out {d}/out", "--check_phases_rad: '0.5' given twice"},
      {"RecordSpecDuplicateLevels", "records --quick --records {d}/recs --out {d}/out", "levels[2]: 7 appears twice",
       record_spec_edited([](ordered_json& j) { j["levels"] = {9.81, 7.0, 7.0}; })},
      {"RecordSpecDuplicateQuickLevels", "records --quick --records {d}/recs --out {d}/out", "quick_levels[1]: 9.81 appears twice",
       record_spec_edited([](ordered_json& j) { j["quick_levels"] = {9.81, 9.81}; })},
      {"RecordSpecDuplicateLevelsInARange", "records --quick --records {d}/recs --out {d}/out", "levels[1]",
       record_spec_edited([](ordered_json& j) { j["levels"] = {{"from", 9.81}, {"to", 9.8100001}, {"step", 0.00000001}}; })},
      {"RecordSpecBaseSetsTheLevelSetting", "records --quick --records {d}/recs --out {d}/out",
       "base.condition.gravity_mps2: does nothing: every level sets gravity_mps2",
       record_spec_edited([](ordered_json& j) { j["base"]["condition"] = {{"gravity_mps2", 5.0}}; })},
      {"SpecTwoRowsRunTheSameTrials", spec, "rows[1]: row 'B_ankle=-0' runs the same trials as rows[0]", ankle_spec(R"({"B_ankle": [0, -0.0]})")},
      {"SpecOneStepRangeToElsewhere", spec, "steps 1 gives only 'from'",
       ankle_spec(R"({"B_ankle": {"from": 0.1, "to": 0.5, "steps": 1}})")},
      {"SpecIdStartsWithADot", spec, "id", ankle_spec(R"({"B_ankle": [0.1]})", ".hidden")},
      {"HexFloatOption", run + " --speed 0x1.2p0", "--speed: '0x1.2p0' is not a finite decimal number"},
      {"HexFloatInAList", "optimize --speed 0x1.2p0 --out {d}/o.json", "--speed: '0x1.2p0' is not a finite decimal number"},
      {"HexFloatInASpace", "optimize --space B_ankle:0x0p0:1 --ankle --out {d}/o.json", "lower bound '0x0p0'"},
      {"NumberWithLeadingSpace", run + " --speed \" 1.1\"", "--speed: ' 1.1' is not a finite decimal number"},
      {"SpecLabelWithANewline", spec, "rows[0].label", spec_edited([](ordered_json& j) { j["rows"][0]["label"] = "a\nb"; })},
      {"SpecLabelWithAPipe", spec, "rows[0].label", spec_edited([](ordered_json& j) { j["rows"][0]["label"] = "a | b"; })},
      {"SpecTitleWithAPipe", spec, "title", spec_edited([](ordered_json& j) { j["title"] = "a | b"; })},
      {"ViewNegativeMass", "view {d}/rec.json --out {d}/v.html", "geometry.bodies[0].mass_kg: a mass must be positive",
       recording_edited([](ordered_json& j) { j["geometry"]["bodies"][0]["mass_kg"] = -1.0; })},
      {"ViewNegativeTotalMass", "view {d}/rec.json --out {d}/v.html", "geometry.total_mass_kg",
       recording_edited([](ordered_json& j) { j["geometry"]["total_mass_kg"] = -5.0; })},
      {"ViewSpeed99", "view {d}/rec.json --out {d}/v.html", "setup.condition.speed",
       recording_edited([](ordered_json& j) { j["setup"]["condition"]["speed"] = 99; })},
      {"ViewUnknownSetupKey", "view {d}/rec.json --out {d}/v.html", "setup.gains.B_kneee",
       recording_edited([](ordered_json& j) { j["setup"]["gains"] = {{"B_kneee", 1}}; })},
      {"ViewEventLongAfterTheEnd", "view {d}/rec.json --out {d}/v.html", "events[0].t_s: t = 1e+09 s is outside the recorded frames",
       recording_edited([](ordered_json& j) {
         const ordered_json late = {{"t_s", 1e9}, {"kind", "landed"}, {"foot", "left"}};
         j["events"].insert(j["events"].begin(), late);
       })},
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
      {"SweepEmptyOut", "sweep {src}/experiments/data/examples/speed_with_scaled_gains.json --quick --out \"\"", "--out: an empty value"},
      {"ReproduceEmptyOut", "reproduce --quick --only turning --out \"\"", "--out: an empty value"},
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
  const fs::path dir = fresh_dir("bad_" + b.name);
  if (b.prepare) b.prepare(dir);
  expect_refused_and_nothing_written(b, dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Battery, BadInputs, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

// A checkpoint that another process is writing (it holds the lock, here the test itself): a
// --resume is refused, naming the file, and nothing changes (issue 23: it was accepted, and two
// runs wrote one checkpoint).
TEST(BadInputsBattery, ACheckpointLockedByAnotherProcessIsRefused) {
  const fs::path dir = fresh_dir("bad_locked_checkpoint");
  checkpoint_edited([](std::string t) { return t; })(dir);
  const fs::path ck = dir / "out" / "reproduce.checkpoint.jsonl";
  const int fd = ::open(ck.c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  for (const std::string& args : {kStandRun + " --resume", kStandRun + " --force"}) {
    SCOPED_TRACE(args);
    expect_refused_and_nothing_written({"Locked", args, "{d}/out/reproduce.checkpoint.jsonl: another walker process is writing"}, dir);
  }
  ::close(fd);
  // Released, the same resume goes through.
  EXPECT_EQ(run_walker(fill_case(kStandRun + " --resume", dir)).code, 0);
  fs::remove_all(dir);
}

TEST(BadInputsBattery, HasAtLeastOneHundredAndEightyCases) { EXPECT_GE(cases().size(), 180u); }

}  // namespace
