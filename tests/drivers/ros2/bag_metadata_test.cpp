// metadata.yaml: what rosbag2 versions wrote is read; what camstick writes is version 5.
#include "drivers/ros2/bag_metadata.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"

namespace camstick::ros2 {
namespace {

using ::testing::HasSubstr;

// The layout of a Humble recording (version 5), values made up.
const char* kHumble = R"(rosbag2_bagfile_information:
  version: 5
  storage_identifier: sqlite3
  duration:
    nanoseconds: 9500166674
  starting_time:
    nanoseconds_since_epoch: 1630486321838886148
  message_count: 52
  topics_with_message_count:
    - topic_metadata:
        name: /tf
        type: tf2_msgs/msg/TFMessage
        serialization_format: cdr
        offered_qos_profiles: "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2"
      message_count: 52
  compression_format: ""
  compression_mode: ""
  relative_file_paths:
    - bag_0.db3
    - bag_1.db3
  files:
    - path: bag_0.db3
      starting_time:
        nanoseconds_since_epoch: 1630486321838886148
      duration:
        nanoseconds: 9500166674
      message_count: 20
    - path: bag_1.db3
      starting_time:
        nanoseconds_since_epoch: 1630486331839194483
      duration:
        nanoseconds: 9499955003
      message_count: 32
)";

TEST(BagMetadata, ReadsHumblesLayout) {
  const BagMetadata md = parse_bag_metadata(kHumble, "metadata.yaml");
  EXPECT_EQ(md.version, 5);
  EXPECT_EQ(md.storage_identifier, "sqlite3");
  EXPECT_EQ(md.relative_file_paths, (std::vector<std::string>{"bag_0.db3", "bag_1.db3"}));
  EXPECT_EQ(md.duration_ns, 9500166674);
  EXPECT_EQ(md.starting_time_ns, 1630486321838886148);
  ASSERT_EQ(md.topics.size(), 1u);
  EXPECT_EQ(md.topics[0].topic.type_name, "tf2_msgs/msg/TFMessage");
  EXPECT_EQ(md.topics[0].topic.offered_qos_profiles, "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2");
  ASSERT_EQ(md.files.size(), 2u);
  EXPECT_EQ(md.files[1].message_count, 32u);
  EXPECT_TRUE(md.warnings.empty());
}

TEST(BagMetadata, ReadsJazzysQosListsAndHashes) {
  const std::string jazzy = R"(rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration: {nanoseconds: 1}
  starting_time: {nanoseconds_since_epoch: 2}
  message_count: 1
  topics_with_message_count:
    - topic_metadata:
        name: /tf_static
        type: tf2_msgs/msg/TFMessage
        serialization_format: cdr
        offered_qos_profiles:
          - history: keep_last
            depth: 1
            durability: transient_local
        type_description_hash: RIHS01_e1
      message_count: 1
  compression_format: ""
  compression_mode: ""
  relative_file_paths: [b_0.mcap]
  files: []
  custom_data: {}
  ros_distro: jazzy
)";
  const BagMetadata md = parse_bag_metadata(jazzy, "metadata.yaml");
  EXPECT_EQ(md.ros_distro, "jazzy");
  EXPECT_EQ(md.topics[0].topic.type_description_hash, "RIHS01_e1");
  EXPECT_THAT(md.topics[0].topic.offered_qos_profiles, HasSubstr("transient_local"));
}

TEST(BagMetadata, UnknownKeysOfAKnownVersionAreErrors) {
  std::string typo = kHumble;
  const std::string key = "  message_count: 52\n  topics";
  typo.replace(typo.find(key), 19, "  message_cnt: 52\n");
  try {
    parse_bag_metadata(typo, "metadata.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("metadata.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("message_c"));
  }
}

TEST(BagMetadata, WritesVersion5ThatReadsBack) {
  BagMetadata md;
  md.storage_identifier = "sqlite3";
  md.relative_file_paths = {"out_0.db3"};
  md.duration_ns = 600'000'000'000;
  md.starting_time_ns = 1'703'549'740'000'000'000;
  md.message_count = 3;
  TopicInfo tf{"/tf", "tf2_msgs/msg/TFMessage", "cdr", offered_qos_profiles_text(QosProfile{}), "", ""};
  md.topics = {{tf, 3}};
  md.files = {{"out_0.db3", md.starting_time_ns, md.duration_ns, 3}};
  const std::string yaml = bag_metadata_yaml(md);
  EXPECT_THAT(yaml, HasSubstr("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"));
  EXPECT_THAT(yaml, HasSubstr("offered_qos_profiles: \"- history: 1\\n  depth: 10\\n  reliability: 1\\n  "
                              "durability: 2\\n  deadline:\\n    sec: 9223372036\\n    nsec: 854775807"));
  EXPECT_THAT(yaml, HasSubstr("compression_format: \"\""));
  const BagMetadata back = parse_bag_metadata(yaml, "out/metadata.yaml");
  EXPECT_EQ(back.duration_ns, md.duration_ns);
  EXPECT_EQ(back.starting_time_ns, md.starting_time_ns);
  EXPECT_EQ(back.topics[0].topic.offered_qos_profiles, tf.offered_qos_profiles);
  EXPECT_EQ(back.files[0].path, "out_0.db3");
  EXPECT_EQ(back.relative_file_paths, md.relative_file_paths);
}

}  // namespace
}  // namespace camstick::ros2
