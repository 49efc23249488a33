#include "search/checkpoint.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "core/config_reader.hpp"
#include "search/sweep_runner.hpp"

namespace walker {
namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "walker_ckpt_" + std::to_string(::getpid()) + "_" + name + ".jsonl";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

std::string replace_first(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

std::vector<ParamRow> make_rows(std::size_t n) {
  std::vector<ParamRow> rows(n);
  for (std::size_t i = 0; i < n; ++i)
    rows[i].values = {{"B_ankle", 0.1 * i + 1.0 / 3.0}, {"B_knee", std::exp(-0.3 * i)}};
  return rows;
}

// Pure, with awkward doubles and non-finite scores to exercise the round trip.
struct CountingFn {
  std::atomic<int>* calls;
  Evaluation operator()(const ParamRow& row, std::size_t i) const {
    ++*calls;
    Evaluation e;
    e.score = std::sin(row.at("B_ankle")) * row.at("B_knee");
    if (i == 4) e.score = std::nan("");
    if (i == 5) e.score = -HUGE_VAL;
    if (i == 6) throw std::runtime_error("bad gains");
    e.detail = {{"walk_time_s", row.at("B_knee") / 3.0}, {"steps", static_cast<int>(i)}};
    return e;
  }
};

bool same(const Evaluation& a, const Evaluation& b) {
  const bool scores =
      std::memcmp(&a.score, &b.score, sizeof a.score) == 0 || (std::isnan(a.score) && std::isnan(b.score));
  return scores && a.status == b.status && a.detail == b.detail;
}

RunOptions opts(const std::string& path, bool resume) {
  RunOptions o;
  o.threads = 2;
  o.checkpoint_path = path;
  o.resume = resume;
  o.spec = {{"experiment", "test"}, {"duration_s", 10}};
  return o;
}

TEST(Checkpoint, ResumeOfACompleteRunRedoesNothing) {
  const std::string path = temp_path("complete");
  std::remove(path.c_str());
  const auto rows = make_rows(16);
  std::atomic<int> calls{0};
  const RunResult first = run_rows(rows, CountingFn{&calls}, opts(path, false));
  EXPECT_EQ(calls.load(), 16);
  EXPECT_EQ(first.evaluated, 16u);

  calls = 0;
  const RunResult again = run_rows(rows, CountingFn{&calls}, opts(path, true));
  EXPECT_EQ(calls.load(), 0);
  EXPECT_EQ(again.resumed, 16u);
  EXPECT_EQ(again.evaluated, 0u);
  ASSERT_EQ(again.results.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_TRUE(same(first.results[i], again.results[i])) << i;
  EXPECT_TRUE(std::isnan(again.results[4].score));
  EXPECT_EQ(again.results[5].score, -HUGE_VAL);
  EXPECT_EQ(again.results[6].status, "error: bad gains");
  std::remove(path.c_str());
}

TEST(Checkpoint, KilledRunResumesOnlyMissingRowsAndIgnoresTruncatedLine) {
  const std::string path = temp_path("killed");
  std::remove(path.c_str());
  const auto rows = make_rows(20);
  std::atomic<int> calls{0};
  const RunResult full = run_rows(rows, CountingFn{&calls}, opts(path, false));

  // Simulate a kill: header + 7 complete records + half of the 8th.
  const std::string text = read_file(path);
  std::size_t cut = 0;
  for (int line = 0; line < 8; ++line) cut = text.find('\n', cut) + 1;
  const std::size_t next_end = text.find('\n', cut);
  write_file(path, text.substr(0, cut + (next_end - cut) / 2));

  calls = 0;
  const RunResult resumed = run_rows(rows, CountingFn{&calls}, opts(path, true));
  EXPECT_EQ(calls.load(), 20 - 7);
  EXPECT_EQ(resumed.resumed, 7u);
  ASSERT_EQ(resumed.warnings.size(), 1u);
  EXPECT_NE(resumed.warnings[0].find("truncated"), std::string::npos);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_TRUE(same(full.results[i], resumed.results[i])) << i;

  // The half line was cut off before appending: the file is clean again.
  const CheckpointContents c = load_checkpoint(path, run_spec_hash(opts(path, true).spec, rows), &rows);
  EXPECT_EQ(c.finished.size(), 20u);
  EXPECT_TRUE(c.warnings.empty());
  std::remove(path.c_str());
}

TEST(Checkpoint, SpecMismatchIsAClearError) {
  const std::string path = temp_path("mismatch");
  std::remove(path.c_str());
  const auto rows = make_rows(4);
  std::atomic<int> calls{0};
  run_rows(rows, CountingFn{&calls}, opts(path, false));

  RunOptions other = opts(path, true);
  other.spec["duration_s"] = 20;
  try {
    run_rows(rows, CountingFn{&calls}, other);
    FAIL() << "resuming another spec's checkpoint must fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("different spec"), std::string::npos) << e.what();
  }
  // Different rows are a different spec too.
  EXPECT_THROW(run_rows(make_rows(5), CountingFn{&calls}, opts(path, true)), std::runtime_error);
  std::remove(path.c_str());
}

TEST(Checkpoint, ExistingFileIsNotOverwrittenByAccident) {
  const std::string path = temp_path("exists");
  std::remove(path.c_str());
  const auto rows = make_rows(3);
  std::atomic<int> calls{0};
  run_rows(rows, CountingFn{&calls}, opts(path, false));
  EXPECT_THROW(run_rows(rows, CountingFn{&calls}, opts(path, false)), std::runtime_error);
  RunOptions o = opts(path, false);
  o.overwrite = true;
  calls = 0;
  run_rows(rows, CountingFn{&calls}, o);
  EXPECT_EQ(calls.load(), 3);
  std::remove(path.c_str());
}

TEST(Checkpoint, ResumeWithoutFileStartsFreshAndRedoErrorsRetries) {
  const std::string path = temp_path("fresh");
  std::remove(path.c_str());
  const auto rows = make_rows(8);
  std::atomic<int> calls{0};
  run_rows(rows, CountingFn{&calls}, opts(path, true));
  EXPECT_EQ(calls.load(), 8);

  RunOptions o = opts(path, true);
  o.redo_errors = true;
  calls = 0;
  const RunResult r = run_rows(rows, CountingFn{&calls}, o);
  EXPECT_EQ(calls.load(), 1);  // only row 6, which threw
  EXPECT_EQ(r.results[6].status, "error: bad gains");
  std::remove(path.c_str());
}

TEST(Checkpoint, CorruptMiddleLineIsAnError) {
  const std::string path = temp_path("corrupt");
  const std::string hash = "0123456789abcdef";
  {
    auto w = CheckpointWriter::create(path, hash);
    ParamRow r;
    r.values = {{"a", 1.0}};
    w->append(0, r, Evaluation{});
    w->append(1, r, Evaluation{});
  }
  std::string text = read_file(path);
  const std::size_t second = text.find('\n') + 1;
  text[second] = '#';  // a complete line that is not JSON
  write_file(path, text);
  EXPECT_THROW(load_checkpoint(path, hash), std::runtime_error);
  std::remove(path.c_str());
}

// A record line whose text `edit` changed must be refused naming the file and its line.
std::string bad_record_error(const std::string& name, const std::string& from, const std::string& to,
                             const RecordCheck& check = {}) {
  const std::string path = temp_path(name);
  const std::string hash = "0123456789abcdef";
  {
    auto w = CheckpointWriter::create(path, hash);
    ParamRow r;
    r.values = {{"a", 1.0}};
    Evaluation e;
    e.score = 1.5;
    e.detail = {{"walk_time_s", 1.5}};
    w->append(0, r, e);
  }
  std::string text = read_file(path);
  const std::size_t at = text.find(from);
  if (at == std::string::npos) return "test bug: no '" + from + "' in " + text;
  text.replace(at, from.size(), to);
  write_file(path, text);
  std::string message;
  try {
    load_checkpoint(path, hash, nullptr, {}, check);
    message = "accepted";
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

TEST(Checkpoint, RecordsWithAFieldMissingOrABadRowIndexAreErrorsNamingFileAndLine) {
  for (const auto& [from, to, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"\"row_index\":0", "\"row_index\":-1", "row_index -1 is not a row index"},
           {"\"row_index\":0", "\"row_index\":1.5", "row_index 1.5 is not a row index"},
           {"\"row_index\":0", "\"row_index\":\"0\"", "row_index \"0\""},
           {"\"row_index\":0,", "", "row_index"},
           {"\"params\":{\"a\":1.0},", "", "params"},
           {"\"status\":\"ok\"", "\"state\":\"ok\"", "status"},
           {"\"score\":1.5", "\"points\":1.5", "score"},
           {"\"detail\":{\"walk_time_s\":1.5},", "", "detail"}}) {
    const std::string e = bad_record_error("field", from, to);
    EXPECT_NE(e.find("walker_ckpt_"), std::string::npos) << from << " -> " << to << ": " << e;
    EXPECT_NE(e.find("line 2"), std::string::npos) << from << " -> " << to << ": " << e;
    EXPECT_NE(e.find(needle), std::string::npos) << from << " -> " << to << ": " << e;
    EXPECT_EQ(e.find("18446744073709551615"), std::string::npos) << e;
  }
}

TEST(Checkpoint, ACallersRecordCheckIsAppliedWithFileAndLine) {
  const RecordCheck needs_distance = [](std::size_t row, const Evaluation& e) {
    if (!e.detail.contains("distance_m")) throw std::runtime_error("row " + std::to_string(row) + " lacks distance_m");
  };
  const std::string e = bad_record_error("check", "\"walk_time_s\"", "\"walk_time_s\"", needs_distance);
  EXPECT_NE(e.find("line 2: row 0 lacks distance_m"), std::string::npos) << e;
}

TEST(Checkpoint, RunRowsPassesItsWarningsOn) {
  const std::string path = temp_path("warnings");
  std::atomic<int> calls{0};
  const auto rows = make_rows(3);
  run_rows(rows, CountingFn{&calls}, opts(path, false));
  std::string text = read_file(path);
  write_file(path, text + text.substr(text.find('\n') + 1, 20));  // a truncated copy of record 1
  const RunResult r = run_rows(rows, CountingFn{&calls}, opts(path, true));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("ignoring truncated last line"), std::string::npos) << r.warnings[0];
  std::remove(path.c_str());
}

// The integrity check of each line (issue 23: an edited walk time became the table's value, and
// a header claiming 999 rows for 160 passed).
TEST(Checkpoint, AnEditedOrForeignRecordFailsItsIntegrityCheck) {
  const auto rows = make_rows(3);
  std::atomic<int> calls{0};
  const std::string path = temp_path("integrity"), other_path = temp_path("integrity_other");
  run_rows(rows, CountingFn{&calls}, opts(path, false));
  RunOptions other = opts(other_path, false);
  other.spec["duration_s"] = 11;  // another run: its lines are keyed by another spec hash
  run_rows(rows, CountingFn{&calls}, other);
  const std::string hash = run_spec_hash(opts(path, true).spec, rows);
  const std::string text = read_file(path), foreign = read_file(other_path);
  auto refusal = [&](const std::string& changed) {
    write_file(path, changed);
    try {
      load_checkpoint(path, hash, &rows);
      return std::string("accepted");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
  };
  const std::size_t line2 = text.find('\n') + 1, line3 = text.find('\n', line2) + 1;
  // A value changed by hand: the record still parses, its check does not hold.
  std::string edited = text;
  const std::size_t score = edited.find("\"score\":", line2);
  ASSERT_LT(score, line3);
  edited.insert(score + 8, "1");
  EXPECT_NE(refusal(edited).find("line 2: the record fails its integrity check"), std::string::npos) << refusal(edited);
  // The same line of another run's checkpoint (same row, same params).
  std::string mixed = text;
  for (std::size_t k = foreign.find('\n') + 1; k < foreign.size();) {
    const std::size_t end = foreign.find('\n', k) + 1;
    const std::string line = foreign.substr(k, end - k);
    if (line.rfind("{\"row_index\":" + std::to_string(0) + ",", 0) == 0) mixed.replace(line2, text.find('\n', line2) + 1 - line2, line);
    k = end;
  }
  ASSERT_NE(mixed, text);
  EXPECT_NE(refusal(mixed).find("fails its integrity check"), std::string::npos) << refusal(mixed);
  // Without its check: not a line this walker wrote.
  std::string bare = text;
  bare.erase(bare.find(",\"check\":\"", line2), 27);
  EXPECT_NE(refusal(bare).find("line 2: the record has no integrity check"), std::string::npos) << refusal(bare);
  // The header's row count must be this run's, and the header has a check of its own.
  EXPECT_NE(refusal(replace_first(text, "\"rows\":3,", "\"rows\":999,")).find("the header claims 999 rows, this run has 3"),
            std::string::npos);
  const std::string header_edited = replace_first(text, "\"command\":[]", "\"command\":[\"x\"]");
  ASSERT_NE(header_edited, text);
  EXPECT_NE(refusal(header_edited).find("line 1: the header fails its integrity check"), std::string::npos) << refusal(header_edited);
  // Unchanged, it loads.
  EXPECT_EQ(refusal(text), "accepted");
  std::remove(path.c_str());
  std::remove(other_path.c_str());
}

// One writer per checkpoint: the second is refused while the first holds the lock, and nothing of
// the file is truncated by the refused one.
TEST(Checkpoint, ASecondWriterIsRefusedWhileTheFirstHoldsTheLock) {
  const std::string path = temp_path("lock");
  std::remove(path.c_str());
  auto first = CheckpointWriter::create(path, "0123456789abcdef");
  ParamRow r;
  r.values = {{"a", 1.0}};
  Evaluation e;
  e.score = 1.0;
  first->append(0, r, e);
  const std::string written = read_file(path);
  try {
    CheckpointWriter::create(path, "0123456789abcdef");
    FAIL() << "a second writer was let in";
  } catch (const ConfigError& ex) {
    EXPECT_NE(std::string(ex.what()).find("another walker process is writing"), std::string::npos) << ex.what();
  }
  EXPECT_THROW(CheckpointWriter::lock(path), ConfigError);
  EXPECT_EQ(read_file(path), written);
  first.reset();  // released
  EXPECT_NO_THROW(CheckpointWriter::lock(path));
  std::remove(path.c_str());
}

// A checkpoint path that is a link or a FIFO is never opened for writing (a FIFO would block).
TEST(Checkpoint, ALinkOrAFifoIsNotACheckpoint) {
  const std::string target = temp_path("link_target"), link = temp_path("link"), fifo = temp_path("fifo");
  for (const auto& p : {target, link, fifo}) std::remove(p.c_str());
  write_file(target, "keep");
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_THROW(CheckpointWriter::create(link, "0123456789abcdef"), ConfigError);
  EXPECT_THROW(CheckpointWriter::create(fifo, "0123456789abcdef"), ConfigError);
  EXPECT_EQ(read_file(target), "keep");
  for (const auto& p : {target, link, fifo}) std::remove(p.c_str());
}

TEST(Checkpoint, RecordLineIsOneLineWithRowIndexFirst) {
  ParamRow r;
  r.values = {{"B_knee", 0.5}, {"B_ankle", 0.1}};
  Evaluation e;
  e.score = 1.5;
  e.status = "error: bad \xff byte";  // invalid UTF-8 must not throw
  const std::string line = checkpoint_record_line(3, r, e, "0123456789abcdef");
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  EXPECT_EQ(line.rfind("{\"row_index\":3,\"params\":{\"B_knee\":0.5,\"B_ankle\":0.1}", 0), 0u) << line;
}

}  // namespace
}  // namespace walker
