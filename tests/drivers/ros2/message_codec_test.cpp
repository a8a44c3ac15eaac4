// Every message type round trips exactly through CDR, by itself and through the
// decoder chosen by type name.
#include "drivers/ros2/message_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "drivers/ros2/decoded_message.h"

namespace camstick::ros2 {
namespace {

msg::Header header(const char* frame) { return {{1700000000, 123456789}, frame}; }

std::vector<DecodedMessage> samples() {
  msg::TransformStamped t{header("libsurvive_world"), "LHR-0DFD3E1E", {{0.1, -2.5, 3e-9}, {0.5, -0.5, 0.5, -0.5}}};
  msg::PoseWithCovarianceStamped pc;
  pc.header = header("world");
  pc.pose.pose = {{1, 2, 3}, {0, 0, std::sqrt(0.5), std::sqrt(0.5)}};
  for (int i = 0; i < 36; ++i) pc.pose.covariance[i] = i == 0 ? std::numeric_limits<double>::denorm_min() : i * 1e-7;
  msg::Imu imu;
  imu.header = header("imu");
  imu.orientation_covariance[0] = -1;
  imu.angular_velocity = {0.01, -0.02, 0.03};
  imu.linear_acceleration = {0.1, 0.2, 9.81};
  imu.angular_velocity_covariance[4] = 1e-6;
  msg::CameraInfo info;
  info.header = header("camera");
  info.height = 1200;
  info.width = 1600;
  info.distortion_model = "equidistant";
  info.d = {-0.01, 0.002, -0.0003, 0.00004};
  info.k = {800, 0, 800, 0, 801, 600, 0, 0, 1};
  info.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.p = {800, 0, 800, 0, 0, 801, 600, 0, 0, 0, 1, 0};
  info.binning_x = 2;
  info.roi = {1, 2, 3, 4, true};
  msg::Image image{header("camera"), 2, 3, "mono8", 0, 3, {1, 2, 3, 4, 5, 6}};
  msg::CompressedImage jpeg{header("camera"), "jpeg", {0xFF, 0xD8, 0xFF, 0xD9}};
  msg::DiagnosticArray diag;
  diag.header = header("");
  diag.status = {{msg::DiagnosticStatus::kWarn, "camstick: fusion", "controller 2 lost", "vive", {{"rate_hz", "250"}}},
                 {msg::DiagnosticStatus::kOk, "camstick: calibration", "", "", {}}};
  return {msg::Time{-5, 999999999},
          header("frame with spaces and ü"),
          msg::String{"time_origin_ns: 1\ndataset_yaml: |\n  source: simulation\n"},
          msg::Vector3{1e300, -0.0, 5e-324},
          msg::Point{1, 2, 3},
          msg::Quaternion{0.1, 0.2, 0.3, 0.9},
          msg::Pose{{1, 2, 3}, {0, 0, 0, 1}},
          msg::PoseStamped{header("world"), {{4, 5, 6}, {1, 0, 0, 0}}},
          pc.pose,
          pc,
          t.transform,
          t,
          msg::TFMessage{{t, t, msg::TransformStamped{header("a"), "b", {}}}},
          imu,
          info.roi,
          info,
          image,
          jpeg,
          msg::KeyValue{"k", "v"},
          diag.status[0],
          diag};
}

TEST(MessageCodec, EveryTypeRoundTripsExactly) {
  const std::vector<DecodedMessage> all = samples();
  ASSERT_EQ(all.size(), std::variant_size_v<DecodedMessage>);
  for (const DecodedMessage& m : all) {
    SCOPED_TRACE(std::string(type_name_of(m)));
    const std::vector<std::uint8_t> bytes = encode_message(m);
    EXPECT_EQ(decode_message(type_name_of(m), bytes, "test"), m);
    EXPECT_EQ(encode_message(decode_message(type_name_of(m), bytes, "test")), bytes);
  }
}

TEST(MessageCodec, NonFiniteValuesDecodeUnjudged) {
  const msg::Vector3 v{std::nan(""), INFINITY, -INFINITY};
  const msg::Vector3 back = decode_cdr<msg::Vector3>(encode_cdr(v), "t");
  EXPECT_TRUE(std::isnan(back.x));
  EXPECT_EQ(back.y, INFINITY);
  EXPECT_EQ(back.z, -INFINITY);
}

TEST(DecodedMessage, KnowsItsTypesAndRefusesOthersListingThem) {
  EXPECT_TRUE(is_decodable_type("tf2_msgs/msg/TFMessage"));
  EXPECT_FALSE(is_decodable_type("tf2_msgs/TFMessage"));
  try {
    decode_message("sensor_msgs/msg/PointCloud2", std::vector<std::uint8_t>{0, 1, 0, 0}, "bag.mcap: Message at 9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bag.mcap: Message at 9: message type 'sensor_msgs/msg/PointCloud2' is not "
                                         "one camstick decodes (expected one of builtin_interfaces/msg/Time"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace camstick::ros2
