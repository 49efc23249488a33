// The records study as library code: one quick record run, its typed result and the records.json
// it writes (no replays).
#include "experiments/studies/records_study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/config_reader.hpp"
#include "core/gait_file.hpp"
#include "experiments/studies/record_spec.hpp"
#include "experiments/report/records_report.hpp"

namespace walker {
namespace {

TEST(RecordsStudy, QuickRecordIsTypedAndWritten) {
  const TrialContext ctx{load_gait(default_gait_path())};
  RecordsRequest request;
  request.settings = quick_record_settings();
  request.settings.check_phases = {0.5};
  request.settings.threads = 1;
  request.progress = false;
  request.command = "test";
  request.defs = {record_def(read_record_spec(std::string(WALKER_SOURCE_DIR) + "/experiments/data/records/lowest_gravity.json"),
                             true, TrialSetup{})};
  RecordsResult r = run_records_study(request, ctx);
  ASSERT_EQ(r.runs.size(), 1u);
  ASSERT_EQ(r.table["records"].size(), 1u);
  const auto& rec = r.table["records"][0];
  EXPECT_EQ(rec["id"], "lowest_gravity");
  EXPECT_EQ(rec["thesis"]["value"], 1.635);
  EXPECT_EQ(rec["levels"].size(), r.runs[0].levels.size());
  std::size_t evaluations = 0;
  for (const RecordLevel& L : r.runs[0].levels) evaluations += L.outcome.optimization.evaluations + L.screen_evaluations;
  EXPECT_EQ(r.evaluations, evaluations);
  EXPECT_EQ(r.table["timing"]["evaluations"], evaluations);
  EXPECT_EQ(r.table["command"], "test");

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("walker_test_records_study_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  write_records(request, r, ctx, dir.string(), "");
  const nlohmann::json back = load_json_file((dir / "records.json").string());
  EXPECT_EQ(back["records"][0]["id"], "lowest_gravity");
  EXPECT_FALSE(std::filesystem::exists(dir / "replays"));
  // The report names each level by its level setting's value (9.81, 5 m/s^2), whatever the id.
  const std::string md = render_records_section(dir.string());
  EXPECT_NE(md.find("| 9.81 "), std::string::npos) << md;
  EXPECT_NE(records_summary(r.table).find("lowest_gravity: ours "), std::string::npos);
  EXPECT_NE(records_summary(r.table).find("(thesis 1.635)"), std::string::npos) << records_summary(r.table);
  std::filesystem::remove_all(dir);

  // "thesis" is optional in a record spec: a record without it (null in the table) is summed up
  // and reported, not a type_error after the whole ladder (seen: walker records, issue 23).
  r.table["records"][0]["thesis"] = nullptr;
  EXPECT_NE(records_summary(r.table).find("(thesis none)"), std::string::npos) << records_summary(r.table);
  write_records(request, r, ctx, dir.string(), "");
  EXPECT_NO_THROW(render_records_section(dir.string()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace walker
