// The full ros2msg texts: the composition rosbag2 writes (depth first, sorted, once each).
#include "drivers/ros2/message_definitions.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "drivers/ros2/decoded_message.h"

namespace camstick::ros2 {
namespace {

const std::string kRule(80, '=');

TEST(MessageDefinitions, PoseStampedComposesItsDependenciesDepthFirstInSortedOrder) {
  // PoseStamped uses Pose (-> geometry_msgs/Point, geometry_msgs/Quaternion) and std_msgs/Header
  // (-> builtin_interfaces/Time); "geometry_msgs/Pose" sorts before "std_msgs/Header".
  const std::string expected =
      "std_msgs/Header header\nPose pose\n\n" + kRule +
      "\nMSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n\n" + kRule +
      "\nMSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n\n" + kRule +
      "\nMSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n\n" + kRule +
      "\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n\n" + kRule +
      "\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";
  EXPECT_EQ(full_message_definition("geometry_msgs/msg/PoseStamped"), expected);
}

TEST(MessageDefinitions, EachDependencyOnce) {
  const std::string tf = full_message_definition("tf2_msgs/msg/TFMessage");
  EXPECT_EQ(tf.find("MSG: geometry_msgs/Quaternion"), tf.rfind("MSG: geometry_msgs/Quaternion"));
  EXPECT_NE(tf.find("MSG: geometry_msgs/TransformStamped"), std::string::npos);
  EXPECT_NE(tf.find("MSG: builtin_interfaces/Time"), std::string::npos);
}

TEST(MessageDefinitions, DependenciesIgnorePrimitivesConstantsAndComments) {
  EXPECT_EQ(message_dependencies("byte OK=0\n# Header h\nstring<=5 s\nKeyValue[] values\nstd_msgs/Header[3] h\n",
                                 "diagnostic_msgs"),
            (std::vector<std::string>{"diagnostic_msgs/KeyValue", "std_msgs/Header"}));
}

TEST(MessageDefinitions, EveryDecodableTypeHasOne) {
  for (std::string_view type : decodable_types()) {
    SCOPED_TRACE(std::string(type));
    EXPECT_FALSE(full_message_definition(type).empty());
  }
  EXPECT_THROW(full_message_definition("sensor_msgs/msg/PointCloud2"), InputError);
}

}  // namespace
}  // namespace camstick::ros2
