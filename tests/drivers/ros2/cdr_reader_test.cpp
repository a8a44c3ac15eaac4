// CDR reading against byte layouts written out by hand (XCDR1: alignment to the
// primitive's size counted from the end of the 4-byte encapsulation header).
#include "drivers/ros2/cdr_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "drivers/ros2/message_codec.h"

namespace camstick::ros2 {
namespace {

using ::testing::HasSubstr;
using Bytes = std::vector<std::uint8_t>;

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(CdrReader, LittleEndianHeaderWithStringPaddingBeforeDoubles) {
  // geometry_msgs/PoseStamped {stamp {1, 2}, "w", position (1, 2, 0.5), orientation (0, 0, 0, 1)}
  // clang-format off
  const Bytes bytes{0x00, 0x01, 0x00, 0x00,                          // CDR_LE
                    0x01, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00,  // sec, nanosec (payload 0..7)
                    0x02, 0x00, 0x00, 0x00, 'w',  0x00,              // frame_id "w" + NUL (8..13)
                    0x00, 0x00,                                      // padding to 16 for float64
                    0, 0, 0, 0, 0, 0, 0xF0, 0x3F,                    // x = 1.0
                    0, 0, 0, 0, 0, 0, 0x00, 0x40,                    // y = 2.0
                    0, 0, 0, 0, 0, 0, 0xE0, 0x3F,                    // z = 0.5
                    0, 0, 0, 0, 0, 0, 0, 0,                          // qx = 0
                    0, 0, 0, 0, 0, 0, 0, 0,                          // qy = 0
                    0, 0, 0, 0, 0, 0, 0, 0,                          // qz = 0
                    0, 0, 0, 0, 0, 0, 0xF0, 0x3F};                   // qw = 1.0
  // clang-format on
  const msg::PoseStamped m = decode_cdr<msg::PoseStamped>(bytes, "test");
  EXPECT_EQ(m.header.stamp.sec, 1);
  EXPECT_EQ(m.header.stamp.nanosec, 2u);
  EXPECT_EQ(m.header.frame_id, "w");
  EXPECT_EQ(m.pose.position.x, 1.0);
  EXPECT_EQ(m.pose.position.y, 2.0);
  EXPECT_EQ(m.pose.position.z, 0.5);
  EXPECT_EQ(m.pose.orientation.w, 1.0);
  EXPECT_EQ(m.pose.orientation.x, 0.0);
}

TEST(CdrReader, BigEndianTransformStamped) {
  // A TFMessage of one transform, big-endian: counts, stamps and doubles most significant byte first.
  // clang-format off
  const Bytes bytes{0x00, 0x00, 0x00, 0x00,                          // CDR_BE
                    0x00, 0x00, 0x00, 0x01,                          // 1 transform (payload 0..3)
                    0x65, 0x8A, 0x1B, 0x2C, 0x00, 0x00, 0x03, 0xE8,  // sec 1703549740, nanosec 1000 (4..11)
                    0x00, 0x00, 0x00, 0x02, 'm',  0x00,              // frame_id "m" (12..17)
                    0x00, 0x00,                                      // padding to 20
                    0x00, 0x00, 0x00, 0x03, 'c',  '1',  0x00,        // child "c1" (20..26)
                    0x00, 0x00, 0x00, 0x00, 0x00,                    // padding to 32
                    0x3F, 0xF0, 0, 0, 0, 0, 0, 0,                    // x = 1.0 (32..39)
                    0xBF, 0xF0, 0, 0, 0, 0, 0, 0,                    // y = -1.0
                    0x40, 0x00, 0, 0, 0, 0, 0, 0,                    // z = 2.0
                    0x3F, 0xE0, 0, 0, 0, 0, 0, 0,                    // qx = 0.5
                    0x3F, 0xE0, 0, 0, 0, 0, 0, 0,                    // qy = 0.5
                    0x3F, 0xE0, 0, 0, 0, 0, 0, 0,                    // qz = 0.5
                    0x3F, 0xE0, 0, 0, 0, 0, 0, 0};                   // qw = 0.5
  // clang-format on
  const msg::TFMessage m = decode_cdr<msg::TFMessage>(bytes, "test");
  ASSERT_EQ(m.transforms.size(), 1u);
  const msg::TransformStamped& t = m.transforms[0];
  EXPECT_EQ(t.header.stamp.sec, 1703549740);
  EXPECT_EQ(t.header.stamp.nanosec, 1000u);
  EXPECT_EQ(t.header.frame_id, "m");
  EXPECT_EQ(t.child_frame_id, "c1");
  EXPECT_EQ(t.transform.translation.x, 1.0);
  EXPECT_EQ(t.transform.translation.y, -1.0);
  EXPECT_EQ(t.transform.translation.z, 2.0);
  EXPECT_EQ(t.transform.rotation.x, 0.5);
  EXPECT_EQ(t.transform.rotation.w, 0.5);
}

TEST(CdrReader, BigEndianAndLittleEndianOfOneMessageDecodeEqual) {
  msg::Imu imu;
  imu.header = {{12, 345}, "imu"};
  imu.angular_velocity = {0.1, -0.2, 0.3};
  imu.linear_acceleration = {0.0, 0.0, 9.81};
  imu.orientation_covariance[0] = -1;
  const Bytes le = encode_cdr(imu);
  // Rewrite as big-endian by hand: each primitive's bytes reversed at its own offset.
  Bytes be = le;
  be[1] = 0x00;
  const auto swap = [&](std::size_t payload_offset, std::size_t size) {
    std::reverse(be.begin() + 4 + payload_offset, be.begin() + 4 + payload_offset + size);
  };
  swap(0, 4);
  swap(4, 4);
  swap(8, 4);                                                                   // frame_id length 4 ("imu\0" at 12..15)
  for (std::size_t off = 16; off + 8 <= le.size() - 4; off += 8) swap(off, 8);  // 4 + 9 + 3 + 9 + 3 + 9 doubles
  EXPECT_EQ(decode_cdr<msg::Imu>(be, "be"), imu);
  EXPECT_EQ(decode_cdr<msg::Imu>(le, "le"), imu);
}

TEST(CdrReader, RefusesOtherEncapsulationsByName) {
  EXPECT_THAT(error_of([] {
                decode_cdr<msg::Time>(Bytes{0x00, 0x07, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0}, "m.mcap");
              }),
              HasSubstr("m.mcap: CDR encapsulation CDR2_LE (0x0007; expected CDR_LE 0x0001 or CDR_BE 0x0000"));
  EXPECT_THAT(error_of([] { decode_cdr<msg::Time>(Bytes{0x00, 0x03, 0, 0}, "m"); }), HasSubstr("PL_CDR_LE"));
  EXPECT_THAT(error_of([] {
                decode_cdr<msg::Time>(Bytes{0x00, 0x01}, "m");
              }),
              HasSubstr("CDR message of 2 bytes (expected at least the 4-byte encapsulation header)"));
}

TEST(CdrReader, BadLengthsNameTheFieldAndAllocateNothing) {
  // A string claiming 4 GB in a 20-byte message.
  const Bytes huge_string{0x00, 0x01, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 'x', 0};
  EXPECT_THAT(error_of([&] { decode_cdr<msg::Header>(huge_string, "f"); }),
              HasSubstr("f: CDR field 'frame_id': string length 4294967295 exceeds the 2 bytes left"));
  // A TFMessage claiming 10^9 transforms.
  const Bytes huge_sequence{0x00, 0x01, 0, 0, 0x00, 0xCA, 0x9A, 0x3B};
  EXPECT_THAT(error_of([&] { decode_cdr<msg::TFMessage>(huge_sequence, "f"); }),
              HasSubstr("CDR field 'transforms': sequence of 1000000000 elements of at least 72 bytes each exceeds "
                        "the 0 bytes left"));
  // The message ends inside the second transform's header: the field path names it.
  msg::TFMessage two;
  two.transforms.resize(2);
  Bytes cut = encode_cdr(two);
  cut.resize(cut.size() - 20);
  EXPECT_THAT(error_of([&] { decode_cdr<msg::TFMessage>(cut, "f"); }),
              HasSubstr("'transforms[1].transform.rotation.y'"));
}

TEST(CdrReader, StringsAndBooleansAreChecked) {
  const Bytes no_nul{0x00, 0x01, 0, 0, 2, 0, 0, 0, 'a', 'b'};
  EXPECT_THAT(error_of([&] { decode_cdr<msg::KeyValue>(no_nul, "f"); }),
              HasSubstr("'key': string of length 2 without its terminating NUL"));
  msg::RegionOfInterest roi;
  Bytes bad_bool = encode_cdr(roi);
  bad_bool.back() = 2;
  EXPECT_THAT(error_of([&] { decode_cdr<msg::RegionOfInterest>(bad_bool, "f"); }),
              HasSubstr("'do_rectify': boolean byte 2 (expected 0 or 1)"));
  // An empty string written as a bare zero length (no NUL) is accepted.
  const Bytes bare_empty{0x00, 0x01, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0};
  const msg::KeyValue kv = decode_cdr<msg::KeyValue>(bare_empty, "f");
  EXPECT_EQ(kv.key, "");
  EXPECT_EQ(kv.value, "");
}

}  // namespace
}  // namespace camstick::ros2
