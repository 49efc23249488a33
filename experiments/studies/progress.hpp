#pragma once
// Progress of a long run, on stderr: a redrawn bar with an ETA on a terminal,
// plain periodic lines otherwise (logs, CI), so logs stay readable.
//
//   Progress progress("sweep", rows.size());
//   ... progress.tick();   // from any thread, once per finished row
//   progress.finish();     // "sweep: 500/500 (100%) finished in 1m12s"
#include <chrono>
#include <cstddef>
#include <iostream>
#include <mutex>
#include <string>

namespace walker {

enum class ProgressStyle {
  automatic,  // bar when `out` is std::cerr and stderr is a terminal, else plain
  bar,
  plain,
};

class Progress {
 public:
  static constexpr double kBarRedrawInterval_s = 0.1;  // at most ~10 redraws a second
  static constexpr double kPlainInterval_s = 5.0;      // a plain line at least this often...
  static constexpr std::size_t kPlainStepPercent = 10;  // ...and at every 10 %

  Progress(std::string label, std::size_t total, std::ostream& out = std::cerr,
           ProgressStyle style = ProgressStyle::automatic);
  ~Progress();  // ends a half-drawn bar line; prints no "finished" line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Counts n more items done. Thread-safe (e.g. from OpenMP workers); prints only
  // when a redraw or line is due, so it is cheap to call often.
  void tick(std::size_t n = 1);
  // Prints the final line. Later calls do nothing.
  void finish();

  std::size_t done() const;
  bool is_bar() const { return bar_; }

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed_s() const;
  std::string counts() const;  // "45/100 (45%)"
  std::string eta(double elapsed) const;
  void draw_bar(double elapsed, bool final);

  const std::string label_;
  const std::size_t total_;
  std::ostream& out_;
  bool bar_;
  const Clock::time_point start_;

  mutable std::mutex mutex_;  // guards everything below, and the writes to out_
  std::size_t done_ = 0;
  double last_print_s_ = 0.0;
  std::size_t next_percent_ = kPlainStepPercent;
  bool drawn_ = false;  // a bar line is on screen without its newline
  bool finished_ = false;
};

// "0.4s", "59s", "3m05s", "1h02m": short enough for a status line.
std::string format_duration(double seconds);

}  // namespace walker
