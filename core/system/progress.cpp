#include "core/system/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace camstick::system {
namespace {

thread_local Progress* t_progress = nullptr;

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// At most four redraws a second: a terminal needs no more, and a redraw costs a write.
constexpr double kRedrawPeriodS = 0.25;
// A step shorter than this gets no line in a log.
constexpr double kQuietBelowS = 2.0;

}  // namespace

std::string clock_text(double seconds) {
  const long total = std::max(0L, std::lround(seconds));
  if (total >= 3600) return fmt::format("{}:{:02d}:{:02d}", total / 3600, (total / 60) % 60, total % 60);
  return fmt::format("{}:{:02d}", total / 60, total % 60);
}

Progress::Progress(std::string what) : Progress(std::move(what), stderr, isatty(STDERR_FILENO) == 1, steady_seconds) {}

Progress::Progress(std::string what, std::FILE* out, bool terminal, std::function<double()> clock_s)
    : what_(std::move(what)), out_(out), terminal_(terminal), clock_s_(std::move(clock_s)) {
  start_s_ = clock_s_();
}

Progress::~Progress() {
  if (terminal_ && drawn_ && !finished_) {
    std::fputc('\n', out_);
    std::fflush(out_);
  }
}

void Progress::begin_part(int index, int count) {
  parts_ = std::max(1, count);
  part_ = std::clamp(index, 0, parts_ - 1);
  update(0.0);
}

void Progress::update(double fraction) {
  if (!terminal_ || finished_) return;
  const double now = clock_s_();
  if (now - last_draw_s_ < kRedrawPeriodS) return;
  const double overall = (part_ + std::clamp(fraction, 0.0, 1.0)) / parts_;
  draw(now, std::max(shown_, overall));
}

void Progress::draw(double now_s, double fraction) {
  last_draw_s_ = now_s;
  shown_ = fraction;
  const double elapsed = now_s - start_s_;
  const std::string eta = fraction > 0.01 ? clock_text(elapsed * (1.0 - fraction) / fraction) : "-";
  // \r and "erase to the end of the line": the line is rewritten in place.
  fmt::print(out_, "\r{}: {:.0f} % | elapsed {} | ETA {}\x1b[K", what_, 100.0 * fraction, clock_text(elapsed), eta);
  std::fflush(out_);
  drawn_ = true;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  const double elapsed = clock_s_() - start_s_;
  if (terminal_) {
    fmt::print(out_, "\r{}: done in {:.1f} s\x1b[K\n", what_, elapsed);
  } else if (elapsed >= kQuietBelowS) {
    fmt::print(out_, "{}: done in {:.1f} s\n", what_, elapsed);
  }
  std::fflush(out_);
}

void Progress::clear() {
  if (!terminal_ || !drawn_ || finished_) return;
  std::fputs("\r\x1b[K", out_);
  std::fflush(out_);
  last_draw_s_ = -1e300;
}

ScopedProgress::ScopedProgress(Progress& progress) : previous_(t_progress) { t_progress = &progress; }

ScopedProgress::~ScopedProgress() { t_progress = previous_; }

void report_progress(double fraction) {
  if (t_progress) t_progress->update(fraction);
}

}  // namespace camstick::system
