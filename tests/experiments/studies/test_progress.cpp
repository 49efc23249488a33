#include "experiments/studies/progress.hpp"

#include <algorithm>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace walker {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Progress, PlainModePrintsThrottledLinesWithCountsAndEta) {
  std::ostringstream out;
  Progress p("sweep", 1000, out, ProgressStyle::plain);
  EXPECT_FALSE(p.is_bar());
  for (int i = 0; i < 1000; ++i) p.tick();
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
  p.finish();
  const auto lines = lines_of(out.str());
  // One line per 10 % (10..90), then the final line; not one per tick.
  ASSERT_EQ(lines.size(), 10u) << out.str();
  EXPECT_EQ(lines[0].rfind("sweep: 100/1000 (10%), ", 0), 0u) << lines[0];
  const std::regex progress_line(R"(sweep: \d+/1000 \(\d+%\), \S+ elapsed, ETA \S+)");
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) EXPECT_TRUE(std::regex_match(lines[i], progress_line)) << lines[i];
  EXPECT_EQ(lines[8].rfind("sweep: 900/1000 (90%)", 0), 0u) << lines[8];
  EXPECT_EQ(lines.back().rfind("sweep: 1000/1000 (100%) finished in ", 0), 0u) << lines.back();
}

TEST(Progress, SmallTotalsPrintEveryStepAndFinishOnce) {
  std::ostringstream out;
  Progress p("trials", 3, out, ProgressStyle::plain);
  p.tick();
  p.tick();
  p.tick();
  p.finish();
  p.finish();
  p.tick();  // after finish: counted, not printed
  EXPECT_EQ(p.done(), 4u);
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 3u) << out.str();
  EXPECT_EQ(lines[0].rfind("trials: 1/3 (33%)", 0), 0u);
  EXPECT_EQ(lines[1].rfind("trials: 2/3 (66%)", 0), 0u);
  EXPECT_EQ(lines[2].rfind("trials: 3/3 (100%) finished in", 0), 0u);
}

TEST(Progress, FinishBeforeTheEndSaysHowFarItGot) {
  std::ostringstream out;
  {
    Progress p("empty", 0, out, ProgressStyle::plain);
    p.finish();
  }
  {
    Progress p("cut", 10, out, ProgressStyle::plain);
    p.finish();
  }
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 2u) << out.str();
  EXPECT_EQ(lines[0].rfind("empty: 0/0 (100%) finished", 0), 0u);
  EXPECT_EQ(lines[1].rfind("cut: 0/10 (0%) finished", 0), 0u);
}

TEST(Progress, TicksFromManyThreadsAddUp) {
  std::ostringstream out;
  constexpr int kThreads = 8, kTicksEach = 20000;
  Progress p("par", kThreads * kTicksEach, out, ProgressStyle::plain);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < kTicksEach; ++i) p.tick();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(p.done(), static_cast<std::size_t>(kThreads * kTicksEach));
  p.finish();
  // Lines are whole (never interleaved) and counts only grow.
  const std::regex line_re(R"(par: (\d+)/160000 \(\d+%\)(, \S+ elapsed, ETA \S+| finished in \S+))");
  long last = -1;
  const auto lines = lines_of(out.str());
  ASSERT_FALSE(lines.empty());
  for (const auto& line : lines) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, line_re)) << line;
    const long count = std::stol(m[1]);
    EXPECT_GT(count, last);
    last = count;
  }
  EXPECT_EQ(last, kThreads * kTicksEach);
}

TEST(Progress, BarModeRedrawsOneLineAndEndsIt) {
  std::ostringstream out;
  Progress p("opt", 4, out, ProgressStyle::bar);
  EXPECT_TRUE(p.is_bar());
  p.tick(4);  // reaching the total always redraws
  p.finish();
  const std::string s = out.str();
  EXPECT_NE(s.find("\ropt [##############################] 4/4 (100%)"), std::string::npos) << s;
  EXPECT_EQ(s.back(), '\n');
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
}

TEST(Progress, AutomaticIsPlainWhenNotWritingToAStderrTerminal) {
  std::ostringstream out;
  Progress p("x", 1, out);
  EXPECT_FALSE(p.is_bar());
}

TEST(Progress, DestructorEndsAHalfDrawnBar) {
  std::ostringstream out;
  {
    Progress p("opt", 10, out, ProgressStyle::bar);
    p.tick(10);
  }
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(FormatDuration, ShortForms) {
  EXPECT_EQ(format_duration(0), "0.0s");
  EXPECT_EQ(format_duration(0.44), "0.4s");
  EXPECT_EQ(format_duration(9.9), "9.9s");
  EXPECT_EQ(format_duration(9.96), "10s");
  EXPECT_EQ(format_duration(59.4), "59s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(-1), "?");
}

}  // namespace
}  // namespace walker
