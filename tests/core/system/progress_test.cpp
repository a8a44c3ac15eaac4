#include "core/system/progress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace camstick::system {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// What a Progress wrote into a memory stream, on a clock the test moves.
class ProgressOutput {
 public:
  ProgressOutput() : file_(open_memstream(&buffer_, &size_)) {}
  ~ProgressOutput() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  std::FILE* file() { return file_; }
  std::string text() {
    std::fflush(file_);
    return std::string(buffer_, size_);
  }
  double now_s = 100.0;

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* file_;
};

TEST(Progress, OnATerminalRewritesOneLineWithTheFractionElapsedAndEta) {
  ProgressOutput out;
  {
    Progress progress("fuse run", out.file(), true, [&] { return out.now_s; });
    out.now_s += 10.0;
    progress.update(0.25);  // 10 s for a quarter: 30 s left
    EXPECT_EQ(out.text(), "\rfuse run: 25 % | elapsed 0:10 | ETA 0:30\x1b[K");
    out.now_s += 0.1;
    progress.update(0.3);  // within a quarter second of the last line: not drawn
    EXPECT_THAT(out.text(), Not(HasSubstr("30 %")));
    out.now_s += 70.0;
    progress.update(0.8);
    EXPECT_THAT(out.text(), HasSubstr("\rfuse run: 80 % | elapsed 1:20 | ETA 0:20\x1b[K"));
    progress.finish();
  }
  EXPECT_THAT(out.text(), HasSubstr("\rfuse run: done in 80.1 s\x1b[K\n"));
}

TEST(Progress, PartsOfEqualWeightMakeTheFractionOfTheWholeAndItNeverGoesBack) {
  ProgressOutput out;
  Progress progress("simulate", out.file(), true, [&] { return out.now_s; });
  progress.begin_part(1, 4);  // the second of four datasets starts: 25 %
  out.now_s += 1.0;
  progress.update(0.5);  // half of it: 37.5 %, drawn as 38 %
  EXPECT_THAT(out.text(), HasSubstr("simulate: 38 %"));
  out.now_s += 1.0;
  progress.begin_part(0, 4);  // a pass over an earlier part again: the line stays at 38 %
  EXPECT_THAT(out.text(), HasSubstr("simulate: 38 % | elapsed 0:02"));
  EXPECT_THAT(out.text(), Not(HasSubstr("simulate: 0 %")));
}

TEST(Progress, InALogOnlyOneLineAtTheEndAndOnlyForLongWork) {
  ProgressOutput quick;
  {
    Progress progress("import a.mcap", quick.file(), false, [&] { return quick.now_s; });
    quick.now_s += 1.5;
    progress.update(0.5);
    progress.finish();
  }
  EXPECT_EQ(quick.text(), "");  // 1.5 s: nothing in the log
  ProgressOutput slow;
  {
    Progress progress("import b.mcap", slow.file(), false, [&] { return slow.now_s; });
    for (int i = 1; i <= 10; ++i) {
      slow.now_s += 1.0;
      progress.update(i / 10.0);
    }
    progress.finish();
  }
  EXPECT_EQ(slow.text(), "import b.mcap: done in 10.0 s\n");
}

TEST(Progress, AnUnfinishedLineIsEndedWithoutADoneLine) {
  ProgressOutput out;
  {
    Progress progress("export", out.file(), true, [&] { return out.now_s; });
    out.now_s += 1.0;
    progress.update(0.5);
  }  // an error unwinds: the line ends, no "done"
  EXPECT_EQ(out.text(), "\rexport: 50 % | elapsed 0:01 | ETA 0:01\x1b[K\n");
}

TEST(Progress, ReportsGoToTheScopedProgressOfTheirThreadOnly) {
  ProgressOutput out;
  Progress progress("fuse", out.file(), true, [&] { return out.now_s; });
  report_progress(0.9);  // no scope yet: nothing
  EXPECT_EQ(out.text(), "");
  {
    const ScopedProgress reporting(progress);
    out.now_s += 2.0;
    report_progress(0.5);
  }
  EXPECT_THAT(out.text(), HasSubstr("fuse: 50 %"));
  out.now_s += 2.0;
  report_progress(0.9);  // the scope ended
  EXPECT_THAT(out.text(), Not(HasSubstr("90 %")));
}

TEST(Progress, ClockTextHasMinutesAndHours) {
  EXPECT_EQ(clock_text(0.4), "0:00");
  EXPECT_EQ(clock_text(59.6), "1:00");
  EXPECT_EQ(clock_text(3725.0), "1:02:05");
}

}  // namespace
}  // namespace camstick::system
