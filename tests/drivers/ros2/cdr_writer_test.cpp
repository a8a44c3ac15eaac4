// CDR writing against layouts written out by hand.
#include "drivers/ros2/cdr_writer.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "drivers/ros2/message_codec.h"

namespace camstick::ros2 {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(CdrWriter, HeaderThenAlignedLittleEndianFields) {
  CdrWriter w;
  w.uint8(7);        // payload 0
  w.uint16(0x0102);  // padded to 2
  w.uint32(3);       // 4
  w.uint8(9);        // 8
  w.float64(1.0);    // padded to 16
  w.string("hi");    // 24: length 3, "hi\0"
  w.boolean(true);   // 31
  // clang-format off
  const Bytes expected{0x00, 0x01, 0x00, 0x00,         // CDR_LE
                       7, 0, 0x02, 0x01,               // uint8, pad, uint16
                       3, 0, 0, 0,                     // uint32
                       9, 0, 0, 0, 0, 0, 0, 0,         // uint8, pad to 16
                       0, 0, 0, 0, 0, 0, 0xF0, 0x3F,   // 1.0
                       3, 0, 0, 0, 'h', 'i', 0,        // "hi"
                       1};                             // true
  // clang-format on
  EXPECT_EQ(w.bytes(), expected);
}

TEST(CdrWriter, HeaderMessageAsRosWritesIt) {
  const Bytes expected{0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x02, 0x00,
                       0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 'a',  'b',  0x00};
  EXPECT_EQ(encode_cdr(msg::Header{{1, 2}, "ab"}), expected);
}

TEST(CdrWriter, RefusesWhatCdrCannotCarry) {
  CdrWriter w;
  EXPECT_THROW(w.string(std::string("a\0b", 3)), InputError);
}

}  // namespace
}  // namespace camstick::ros2
