// camstick's MCAP writer read back by its reader, and its index checked record by record.
#include "drivers/ros2/mcap_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/errors.h"
#include "drivers/ros2/chunk_compression.h"
#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/message_checks.h"
#include "tests/drivers/ros2/mcap_test_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

using testing::Bytes;

struct Written {
  std::string topic;
  std::int64_t t;
  Bytes cdr;
};

std::vector<Written> write_recording(const std::filesystem::path& path, McapWriterOptions options, int n) {
  McapWriter w(path, options);
  w.add_topic({"/tf_static", "tf2_msgs/msg/TFMessage", QosProfile::static_broadcaster()});
  w.add_topic({"/tf", "tf2_msgs/msg/TFMessage", QosProfile::publisher_default()});
  w.add_topic({"/imu", "sensor_msgs/msg/Imu", QosProfile::publisher_default()});
  std::vector<Written> written;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::int64_t origin = 1'703'549'740'000'000'000;
  const auto put = [&](const std::string& topic, std::int64_t t, Bytes cdr) {
    w.write(topic, t, cdr);
    written.push_back({topic, t, std::move(cdr)});
  };
  put("/tf_static", origin,
      encode_cdr(msg::TFMessage{{msg::TransformStamped{{time_from_ns(origin), "world"}, "libsurvive_world", {}}}}));
  for (int i = 0; i < n; ++i) {
    const std::int64_t t = origin + i * 1'000'000;  // 1 kHz
    msg::Imu imu;
    imu.header = {time_from_ns(t), "imu"};
    imu.angular_velocity = {noise(rng), noise(rng), noise(rng)};
    put("/imu", t, encode_cdr(imu));
    if (i % 4 == 0) {
      msg::TransformStamped tf{{time_from_ns(t), "libsurvive_world"}, "LHR-1", {{noise(rng), 0, 0}, {0, 0, 0, 1}}};
      put("/tf", t + 1, encode_cdr(msg::TFMessage{{tf}}));
    }
  }
  w.close();
  return written;
}

void expect_reads_back(const std::filesystem::path& path, const std::vector<Written>& written) {
  McapReader reader(path);
  std::size_t i = 0;
  while (const BagMessage* m = reader.next()) {
    ASSERT_LT(i, written.size());
    EXPECT_EQ(m->topic, written[i].topic);
    EXPECT_EQ(m->log_time_ns, written[i].t);
    EXPECT_EQ(m->publish_time_ns, written[i].t);
    EXPECT_TRUE(std::equal(m->cdr.begin(), m->cdr.end(), written[i].cdr.begin(), written[i].cdr.end()));
    ++i;
  }
  EXPECT_EQ(i, written.size());
  EXPECT_TRUE(reader.complete());
  EXPECT_TRUE(reader.report().warnings.empty());
  EXPECT_EQ(reader.header().profile, "ros2");
  const std::vector<TopicInfo> topics = reader.topics();
  ASSERT_EQ(topics.size(), 3u);
  EXPECT_EQ(topics[0].name, "/tf_static");
  EXPECT_EQ(topics[0].offered_qos_profiles, offered_qos_profiles_text(QosProfile::static_broadcaster()));
  EXPECT_EQ(topics[2].type_name, "sensor_msgs/msg/Imu");
  EXPECT_EQ(topics[2].message_definition, full_message_definition("sensor_msgs/msg/Imu"));
}

TEST(McapWriter, ZstdAndUncompressedChunksRoundTripExactly) {
  ::camstick::testing::TempDir dir;
  for (McapCompression c : {McapCompression::kZstd, McapCompression::kNone}) {
    McapWriterOptions options;
    options.compression = c;
    options.chunk_bytes = 16 * 1024;
    const auto path = dir.path() / (c == McapCompression::kZstd ? "z.mcap" : "n.mcap");
    expect_reads_back(path, write_recording(path, options, 2000));
  }
}

TEST(McapWriter, MessageIndexesPointAtTheirMessages) {
  ::camstick::testing::TempDir dir;
  McapWriterOptions options;
  options.chunk_bytes = 8 * 1024;
  const auto path = dir.path() / "i.mcap";
  write_recording(path, options, 500);
  const Bytes file = testing::read_file(path);
  std::size_t pos = 8, chunks = 0, indexed = 0;
  Bytes records;
  while (pos + 9 <= file.size() - 8) {
    std::uint64_t length;
    std::memcpy(&length, file.data() + pos + 1, 8);
    const std::span<const std::uint8_t> content(file.data() + pos + 9, length);
    if (file[pos] == 0x06) {
      const mcap::Chunk c = mcap::parse_chunk(content, "t");
      mcap::decompress_chunk(c.compression, c.records, c.uncompressed_size, records, "t");
      ++chunks;
    } else if (file[pos] == 0x07) {
      for (const auto& [time, offset] : mcap::parse_message_index(content, "t").records) {
        ASSERT_LT(offset + 9, records.size());
        EXPECT_EQ(records[offset], 0x05);
        std::uint64_t inner;
        std::memcpy(&inner, records.data() + offset + 9 + 6, 8);  // channel (2) + sequence (4), then log_time
        EXPECT_EQ(inner, time);
        ++indexed;
      }
    }
    pos += 9 + length;
  }
  EXPECT_GT(chunks, 3u);
  EXPECT_EQ(indexed, 1u + 500u + 125u);
}

TEST(McapWriter, AWriterNeverClosedLeavesWhatEveryReaderTakesForACutRecording) {
  ::camstick::testing::TempDir dir;
  const auto path = dir.path() / "open.mcap";
  {
    McapWriterOptions options;
    options.chunk_bytes = 1024;
    McapWriter w(path, options);
    w.add_topic({"/v", "geometry_msgs/msg/Vector3", {}});
    for (int i = 0; i < 100; ++i) w.write("/v", i, encode_cdr(msg::Vector3{double(i), 0, 0}));
  }
  McapReader reader(path);
  std::size_t n = 0;
  while (reader.next() != nullptr) ++n;
  EXPECT_GT(n, 0u);
  EXPECT_LT(n, 100u);  // the open chunk was never written
  EXPECT_FALSE(reader.complete());
  ASSERT_EQ(reader.report().warnings.size(), 1u);
}

TEST(McapWriter, RefusesUndeclaredTopicsTypesWithoutDefinitionAndNegativeTimes) {
  ::camstick::testing::TempDir dir;
  McapWriter w(dir.path() / "r.mcap");
  EXPECT_THROW(w.add_topic({"/p", "sensor_msgs/msg/PointCloud2", {}}), InputError);
  w.add_topic({"/v", "geometry_msgs/msg/Vector3", {}});
  EXPECT_THROW(w.add_topic({"/v", "geometry_msgs/msg/Vector3", {}}), InputError);
  const Bytes cdr = encode_cdr(msg::Vector3{});
  EXPECT_THROW(w.write("/w", 1, cdr), InputError);
  EXPECT_THROW(w.write("/v", -1, cdr), InputError);
}

}  // namespace
}  // namespace camstick::ros2
