#include "core/io/tum.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "tests/support/random_poses.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    io::parse_tum(text, "poses.tum");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Tum, WriteReadRoundTripIsExact) {
  testing::TempDir dir;
  std::mt19937_64 rng(31);
  Trajectory trajectory;
  for (int i = 0; i < 500; ++i) trajectory.push_back({i * 0.004, testing::random_pose(rng)});
  io::write_tum(dir.path() / "a/b.tum", trajectory, "two\nlines");
  const Trajectory back = io::read_tum(dir.path() / "a/b.tum");
  ASSERT_EQ(back.size(), trajectory.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_NEAR(back[i].t_s, trajectory[i].t_s, 1e-12);
    // 17 significant digits round-trip doubles; the quaternion is renormalised on read.
    EXPECT_LT((back[i].pose.matrix() - trajectory[i].pose.matrix()).norm(), 1e-15 * 10);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "a/b.tum.tmp"));
}

TEST(Tum, MalformedLinesNameFileAndLine) {
  EXPECT_THAT(error_of("# c\n0 1 2 3 0 0 0 1\n1 1 2 3 0 0 1\n"),
              HasSubstr("poses.tum:3: 7 fields (expected 8"));
  EXPECT_THAT(error_of("0 1 2 x 0 0 0 1\n"), HasSubstr("poses.tum:1: field 4 is 'x' (expected a number)"));
  EXPECT_THAT(error_of("0 1 2 3 0 0 0 2\n"), HasSubstr("poses.tum:1: quaternion norm 2"));
}

TEST(Tum, NanIsRejected) {
  EXPECT_THAT(error_of("0 1 2 3 0 0 0 1\n0.1 nan 2 3 0 0 0 1\n"),
              HasSubstr("poses.tum:2: field 2 is 'nan' (expected a finite number)"));
  EXPECT_THAT(error_of("0 1 2 3 0 0 0 inf\n"), HasSubstr("expected a finite number"));
}

TEST(Tum, DecreasingOrRepeatedTimestampsAreRejected) {
  EXPECT_THAT(error_of("1 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n"),
              HasSubstr("poses.tum:2: timestamp 0.500000000 after 1.000000000 (expected strictly increasing"));
  EXPECT_THAT(error_of("1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"), HasSubstr("poses.tum:2: timestamp"));
  testing::TempDir dir;
  EXPECT_THROW(io::write_tum(dir.path() / "x.tum", {{1.0, Pose::Identity()}, {0.5, Pose::Identity()}}),
               InputError);
}

TEST(Tum, MissingFileIsAnInputError) {
  try {
    io::read_tum("/nonexistent/controller_1.tum");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/controller_1.tum: cannot open"));
  }
}

TEST(AtomicFile, ReplacesTheTargetWhole) {
  testing::TempDir dir;
  io::write_file_atomically(dir.path() / "f.txt", "old content");
  io::write_file_atomically(dir.path() / "f.txt", "new");
  EXPECT_EQ(io::read_file(dir.path() / "f.txt"), "new");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

}  // namespace
}  // namespace camstick
