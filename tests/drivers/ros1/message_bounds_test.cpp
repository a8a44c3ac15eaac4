// The array-length check of serialised messages (drivers/ros1/message_bounds.h) on real
// roscpp serialisations: an intact message passes, the same message with its array count
// damaged, or cut short, is an InputError naming the field; other types pass unread.
#include "drivers/ros1/message_bounds.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ros/serialization.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <vector>

#include "core/errors.h"

namespace camstick::drivers {
namespace {

using ::testing::HasSubstr;

template <class M>
std::vector<std::uint8_t> serialised(const M& message) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(message));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, message);
  return bytes;
}

void set_u32(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint32_t value) {
  std::memcpy(bytes.data() + offset, &value, 4);
}

std::string error_of(const std::string& type, const std::vector<std::uint8_t>& bytes) {
  try {
    check_message_array_lengths(type, bytes.data(), bytes.size(), "bag.bag: message");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MessageBounds, ATransformCountBeyondTheMessageIsRefused) {
  tf2_msgs::TFMessage tf;
  tf.transforms.resize(2);
  tf.transforms[0].header.frame_id = "world";
  tf.transforms[0].child_frame_id = "controller_1";
  std::vector<std::uint8_t> bytes = serialised(tf);
  EXPECT_EQ(error_of("tf2_msgs/TFMessage", bytes), "");
  // Empty frame names: the smallest transforms, which must still pass.
  tf.transforms.assign(3, geometry_msgs::TransformStamped());
  EXPECT_EQ(error_of("tf2_msgs/TFMessage", serialised(tf)), "");
  set_u32(bytes, 0, 587202562);  // the fuzzer's count: 80 GB of transforms
  EXPECT_THAT(error_of("tf2_msgs/TFMessage", bytes), HasSubstr("bag.bag: message: transforms claims 587202562"));
}

TEST(MessageBounds, AnImageWhoseDataOutgrowsItOrThatEndsEarlyIsRefused) {
  sensor_msgs::Image image;
  image.header.frame_id = "camera";
  image.encoding = "mono8";
  image.height = 2;
  image.width = 3;
  image.step = 3;
  image.data.assign(6, 7);
  std::vector<std::uint8_t> bytes = serialised(image);
  EXPECT_EQ(error_of("sensor_msgs/Image", bytes), "");
  // data's count sits right before its 6 bytes.
  set_u32(bytes, bytes.size() - 6 - 4, 7);
  EXPECT_THAT(error_of("sensor_msgs/Image", bytes), HasSubstr("data claims 7 elements"));
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + 10);
  EXPECT_THAT(error_of("sensor_msgs/Image", cut), HasSubstr("the message ends inside header"));
}

TEST(MessageBounds, CameraInfoDistortionCountAndOtherTypes) {
  sensor_msgs::CameraInfo info;
  info.distortion_model = "equidistant";
  info.D = {0.1, 0.2, 0.3, 0.4};
  std::vector<std::uint8_t> bytes = serialised(info);
  EXPECT_EQ(error_of("sensor_msgs/CameraInfo", bytes), "");
  // D's count follows the header (4 + 8 + 4, empty frame_id), height, width and the model.
  set_u32(bytes, 16 + 8 + 4 + info.distortion_model.size(), 1u << 30);
  EXPECT_THAT(error_of("sensor_msgs/CameraInfo", bytes), HasSubstr("D claims 1073741824 elements of at least 8 bytes"));
  // A type without such arrays is not read at all.
  EXPECT_EQ(error_of("geometry_msgs/PoseStamped", {}), "");
}

}  // namespace
}  // namespace camstick::drivers
