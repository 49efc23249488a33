#include "experiments/studies/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace walker {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[32];
  if (seconds < 9.95) {  // tenths while they matter
    std::snprintf(buf, sizeof buf, "%.1fs", seconds);
    return buf;
  }
  const long s = std::lround(seconds);
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%lds", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  }
  return buf;
}

Progress::Progress(std::string label, std::size_t total, std::ostream& out, ProgressStyle style)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      bar_(style == ProgressStyle::bar ||
           (style == ProgressStyle::automatic && &out == &std::cerr && ::isatty(STDERR_FILENO))),
      start_(Clock::now()) {}

Progress::~Progress() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) out_ << "\n" << std::flush;  // so later output starts on a fresh line
}

double Progress::elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

std::size_t Progress::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

std::string Progress::counts() const {
  const std::size_t percent = total_ == 0 ? 100 : std::min<std::size_t>(100, done_ * 100 / total_);
  return std::to_string(done_) + "/" + std::to_string(total_) + " (" + std::to_string(percent) + "%)";
}

std::string Progress::eta(double elapsed) const {
  if (done_ == 0) return "ETA ?";
  const double left = done_ >= total_ ? 0.0 : static_cast<double>(total_ - done_);
  // Assumes the remaining items take as long on average as the finished ones.
  return "ETA " + format_duration(elapsed * left / static_cast<double>(done_));
}

void Progress::draw_bar(double elapsed, bool final) {
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total_ == 0 ? kWidth : std::min(kWidth, done_ * kWidth / total_);
  // "\r" returns to the line start, "\033[K" clears what a longer line left behind.
  out_ << "\r" << label_ << " [" << std::string(filled, '#') << std::string(kWidth - filled, '-') << "] "
       << counts() << "  " << format_duration(elapsed) << " elapsed"
       << (final ? std::string() : "  " + eta(elapsed)) << "\033[K" << (final ? "\n" : "") << std::flush;
  drawn_ = !final;
}

void Progress::tick(std::size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  if (finished_) return;
  const double now = elapsed_s();
  if (bar_) {
    if (now - last_print_s_ >= kBarRedrawInterval_s || done_ >= total_) {
      draw_bar(now, false);
      last_print_s_ = now;
    }
    return;
  }
  if (done_ >= total_) return;  // finish() prints the last line
  const std::size_t percent = total_ == 0 ? 100 : done_ * 100 / total_;
  if (percent >= next_percent_ || now - last_print_s_ >= kPlainInterval_s) {
    out_ << label_ << ": " << counts() << ", " << format_duration(now) << " elapsed, " << eta(now) << "\n"
         << std::flush;
    last_print_s_ = now;
    next_percent_ = (percent / kPlainStepPercent + 1) * kPlainStepPercent;
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  const double now = elapsed_s();
  if (bar_) {
    draw_bar(now, true);
  } else {
    out_ << label_ << ": " << counts() << " finished in " << format_duration(now) << "\n" << std::flush;
  }
}

}  // namespace walker
