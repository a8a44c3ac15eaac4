// The IMU stream file (core/io/imu_csv.h) and its place in the dataset directory.
#include "core/io/imu_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/tum.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    io::parse_imu_csv(text, 1, "imu_1.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kHeader = "t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2\n";

TEST(ImuCsv, RoundTripKeepsTwelveSignificantDigits) {
  const std::vector<ImuSample> samples = {{0.001, 2, {0.1, -0.2, 0.3}, {0.01, 0.02, 9.81}},
                                          {0.002, 2, {1e-7, 2.5, -3.25}, {-1.5, 0.0, 9.7}}};
  const auto back = io::parse_imu_csv(io::format_imu_csv(samples, "test"), 2, "imu_2.csv");
  ASSERT_EQ(back.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back[k].device, 2);
    EXPECT_NEAR(back[k].t_s, samples[k].t_s, 1e-12);
    EXPECT_TRUE(back[k].gyro_rad_s.isApprox(samples[k].gyro_rad_s, 1e-11));
    EXPECT_TRUE(back[k].accel_m_s2.isApprox(samples[k].accel_m_s2, 1e-11));
  }
}

TEST(ImuCsv, ReadsBomCrlfPlusSignsAndComments) {
  const std::string text = std::string("\xEF\xBB\xBF# from elsewhere\r\n") +
                           "t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2\r\n" +
                           "+0.5, 0.1,0.2,0.3, 0,0,+9.81\r\n";
  const auto samples = io::parse_imu_csv(text, 1, "imu_1.csv");
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].t_s, 0.5);
  EXPECT_EQ(samples[0].accel_m_s2.z(), 9.81);
}

TEST(ImuCsv, BadInputNamesFileLineAndWhatWasExpected) {
  EXPECT_THAT(error_of("t,gx\n"), HasSubstr("imu_1.csv:1: header 't,gx'"));
  EXPECT_THAT(error_of(""), HasSubstr("imu_1.csv:1: no header"));
  EXPECT_THAT(error_of(std::string(kHeader) + "0.1,1,2,3,4,5\n"),
              HasSubstr("imu_1.csv:2: '0.1,1,2,3,4,5' (expected 7"));
  EXPECT_THAT(error_of(std::string(kHeader) + "0.1,1,2,3,4,5,6,7\n"), HasSubstr("(expected 7"));
  EXPECT_THAT(error_of(std::string(kHeader) + "0.1,1,2,x,4,5,6\n"), HasSubstr("imu_1.csv:2: field 4 'x'"));
  EXPECT_THAT(error_of(std::string(kHeader) + "0.1,1,2,nan,4,5,6\n"), HasSubstr("expected a finite number"));
  EXPECT_THAT(error_of(std::string(kHeader) + "0.2,1,2,3,4,5,6\n0.2,1,2,3,4,5,6\n"),
              HasSubstr("imu_1.csv:3: t_s 0.200000000 after 0.200000000 (expected strictly increasing)"));
}

TEST(DatasetImu, StreamsRoundTripThroughTheDatasetDirectoryInTimeOrder) {
  testing::TempDir dir;
  Dataset d;
  d.controller_1 = d.controller_2 = {{0.0, Pose::Identity()}};
  d.imu[1] = {{0.0, 1, {0.1, 0, 0}, {0, 0, 9.81}}, {0.002, 1, {0.2, 0, 0}, {0, 0, 9.81}}};
  d.imu[2] = {{0.0, 2, {0.3, 0, 0}, {0, 0, 9.81}}, {0.001, 2, {0.4, 0, 0}, {0, 0, 9.81}}};
  io::write_dataset(d, dir.path(), "test");
  const Dataset back = io::load_dataset(dir.path());
  ASSERT_EQ(back.imu.size(), 2u);
  const std::vector<ImuSample> stream = back.imu_stream();
  ASSERT_EQ(stream.size(), 4u);
  const std::vector<std::pair<double, int>> expected = {{0.0, 1}, {0.0, 2}, {0.001, 2}, {0.002, 1}};
  for (size_t k = 0; k < stream.size(); ++k) {
    EXPECT_NEAR(stream[k].t_s, expected[k].first, 1e-12);
    EXPECT_EQ(stream[k].device, expected[k].second);
  }
}

TEST(DatasetImu, AStreamOfAnUnknownDeviceIsAnErrorNotDropped) {
  testing::TempDir dir;
  Dataset d;
  d.controller_1 = d.controller_2 = {{0.0, Pose::Identity()}};
  io::write_dataset(d, dir.path(), "test");
  EXPECT_TRUE(io::load_dataset(dir.path()).imu.empty());
  io::write_file_atomically(dir.path() / "tracking/imu_3.csv", kHeader);
  try {
    io::load_dataset(dir.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("imu_3.csv: unknown IMU stream (expected imu_0.csv, imu_1.csv or imu_2.csv)"));
  }
}

}  // namespace
}  // namespace camstick
