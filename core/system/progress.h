#pragma once
/// Progress of a long command (import, simulate, fuse, fuse --smooth, export) for the person
/// who runs it. On a terminal one line on stderr, rewritten in place at most four times a
/// second: "fuse run1: 42 % | elapsed 0:03 | ETA 0:04". Anywhere else (a log, a pipe, a test)
/// nothing while it runs and one quiet line at the end when it took 2 s or more
/// ("fuse run1: done in 7.4 s"), so logs stay short.
///
/// The loops that do the work report through report_progress(fraction), a no-op unless a
/// ScopedProgress is active on the calling thread: the core takes no progress parameter,
/// and the experiments, whose runs share threads in a pool, report nothing. Progress only
/// prints; it never changes what a run computes.
#include <cstdio>
#include <functional>
#include <string>

namespace camstick::system {

class Progress {
 public:
  /// Progress of `what` on stderr, shown while it runs when stderr is a terminal.
  explicit Progress(std::string what);
  /// The same onto `out`, as a terminal or not, with `clock_s` (a monotonic clock, s).
  Progress(std::string what, std::FILE* out, bool terminal, std::function<double()> clock_s);
  /// Ends the terminal line; no "done" line when finish() was not called (an error unwinds).
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// The work is `count` parts of equal weight (datasets, passes) and part `index` (0-based)
  /// starts: later fractions are of that part.
  void begin_part(int index, int count);
  /// The fraction done (0..1) of the current part; cheap enough for every 1000th sample.
  /// The shown fraction never goes back.
  void update(double fraction);
  /// The work is done: the last line ("done in S s").
  void finish();
  /// Erases the line on a terminal before other output (the next update draws it again).
  void clear();

 private:
  void draw(double now_s, double fraction);

  std::string what_;
  std::FILE* out_;
  bool terminal_;
  std::function<double()> clock_s_;
  double start_s_ = 0, last_draw_s_ = -1e300, shown_ = 0;
  int part_ = 0, parts_ = 1;
  bool drawn_ = false, finished_ = false;
};

/// While it lives, report_progress on this thread goes to `progress`.
class ScopedProgress {
 public:
  explicit ScopedProgress(Progress& progress);
  ~ScopedProgress();
  ScopedProgress(const ScopedProgress&) = delete;
  ScopedProgress& operator=(const ScopedProgress&) = delete;

 private:
  Progress* previous_;
};

/// The fraction done (0..1) of the current work, for this thread's ScopedProgress, if any.
void report_progress(double fraction);

/// "m:ss" (or "h:mm:ss") of `seconds`, rounded.
std::string clock_text(double seconds);

}  // namespace camstick::system
