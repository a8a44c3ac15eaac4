// The MCAP reader on hand-assembled files: order, unknown records, damage, cut files.
#include "drivers/ros2/mcap_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <lz4frame.h>

#include <cstring>

#include "core/errors.h"
#include "tests/drivers/ros2/mcap_test_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

using testing::Bytes;
using ::testing::HasSubstr;
using testing::RawMcap;

const std::string kVector3 = "geometry_msgs/msg/Vector3";

RawMcap with_channel() {
  RawMcap f;
  f.add(testing::ros2_schema(1, kVector3)).add(testing::cdr_channel(1, 1, "/v"));
  return f;
}

/// (log time, x) of every message, in delivery order.
std::vector<std::pair<std::int64_t, double>> read_all(McapReader& reader) {
  std::vector<std::pair<std::int64_t, double>> out;
  while (const BagMessage* m = reader.next()) {
    out.emplace_back(m->log_time_ns, std::get<msg::Vector3>(m->decode()).x);
  }
  return out;
}

std::string error_reading(const std::filesystem::path& path) {
  try {
    McapReader reader(path);
    while (reader.next() != nullptr) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(McapReader, UnchunkedMessagesComeInFileOrder) {
  ::camstick::testing::TempDir dir;
  RawMcap f = with_channel();
  for (auto [t, x] : {std::pair{30, 3.0}, {10, 1.0}, {20, 2.0}}) f.raw(testing::vector3_message(1, t, x));
  McapReader reader(f.close().write(dir.path() / "a.mcap"));
  EXPECT_EQ(read_all(reader), (std::vector<std::pair<std::int64_t, double>>{{30, 3}, {10, 1}, {20, 2}}));
  EXPECT_EQ(reader.report().out_of_order, 1u);
  EXPECT_TRUE(reader.complete());
  EXPECT_TRUE(reader.report().warnings.empty());
  ASSERT_EQ(reader.topics().size(), 1u);
  EXPECT_EQ(reader.topics()[0].type_name, kVector3);
}

TEST(McapReader, OverlappingChunksAreMergedInLogTimeOrder) {
  ::camstick::testing::TempDir dir;
  const auto records = [](std::initializer_list<std::uint64_t> times) {
    Bytes r;
    for (std::uint64_t t : times) {
      const Bytes m = testing::vector3_message(1, t, static_cast<double>(t));
      r.insert(r.end(), m.begin(), m.end());
    }
    return r;
  };
  RawMcap f = with_channel();
  f.raw(testing::chunk_of(records({1, 7, 4}), 1, 7, "zstd"));  // unsorted inside
  f.raw(testing::chunk_of(records({2, 5, 8}), 2, 8));
  f.raw(testing::chunk_of(records({10, 11}), 10, 11, "zstd"));
  McapReader reader(f.close().write(dir.path() / "a.mcap"));
  std::vector<std::int64_t> times;
  for (const auto& [t, x] : read_all(reader)) {
    times.push_back(t);
    EXPECT_EQ(x, static_cast<double>(t));
  }
  EXPECT_EQ(times, (std::vector<std::int64_t>{1, 2, 4, 5, 7, 8, 10, 11}));
  EXPECT_EQ(reader.report().out_of_order, 0u);
}

TEST(McapReader, UnknownOpcodesAreSkippedAndLz4ChunksRead) {
  ::camstick::testing::TempDir dir;
  RawMcap f = with_channel();
  Bytes reserved{0x42, 3, 0, 0, 0, 0, 0, 0, 0, 'x', 'y', 'z'};
  Bytes private_record{0x99, 0, 0, 0, 0, 0, 0, 0, 0};
  f.raw(testing::vector3_message(1, 1, 1.0)).raw(reserved).raw(private_record);
  Bytes records = testing::vector3_message(1, 2, 2.0);
  records.insert(records.end(), reserved.begin(), reserved.end());
  const Bytes more = testing::vector3_message(1, 3, 3.0);
  records.insert(records.end(), more.begin(), more.end());
  // An LZ4 frame (liblz4's frame API), as MCAP's lz4 chunks hold.
  Bytes frame(LZ4F_compressFrameBound(records.size(), nullptr));
  frame.resize(LZ4F_compressFrame(frame.data(), frame.size(), records.data(), records.size(), nullptr));
  mcap::Chunk c{2, 3, records.size(), mcap::crc32(records), "lz4", frame};
  f.add(c);
  McapReader reader(f.close().write(dir.path() / "a.mcap"));
  EXPECT_EQ(read_all(reader), (std::vector<std::pair<std::int64_t, double>>{{1, 1}, {2, 2}, {3, 3}}));
}

TEST(McapReader, RefusesOpcodeZeroNotMcapAndForeignEncodings) {
  ::camstick::testing::TempDir dir;
  RawMcap zero = with_channel();
  zero.raw({0x00, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_THAT(error_reading(zero.close().write(dir.path() / "z.mcap")), HasSubstr("opcode 0x00"));

  testing::write_file(dir.path() / "not.mcap", Bytes{'#', 'R', 'O', 'S', 'B', 'A', 'G', ' ', 'V', '2', '.', '0'});
  EXPECT_THAT(error_reading(dir.path() / "not.mcap"), HasSubstr("not an MCAP file"));

  RawMcap json;
  json.add(mcap::Schema{1, "Vector3", "jsonschema", "{}"}).add(testing::cdr_channel(1, 1, "/j"));
  const std::string e = error_reading(json.close().write(dir.path() / "j.mcap"));
  EXPECT_THAT(e, HasSubstr("j.mcap: Channel at offset"));
  EXPECT_THAT(e, HasSubstr("channel 1 on '/j': schema 'Vector3' has encoding 'jsonschema' (expected ros2msg or "
                           "ros2idl)"));

  RawMcap protobuf;
  protobuf.add(testing::ros2_schema(1, kVector3)).add(mcap::Channel{1, 1, "/p", "protobuf", {}});
  EXPECT_THAT(error_reading(protobuf.close().write(dir.path() / "p.mcap")),
              HasSubstr("message encoding 'protobuf' (expected cdr"));

  RawMcap no_schema;
  no_schema.add(mcap::Channel{1, 0, "/n", "cdr", {}});
  EXPECT_THAT(error_reading(no_schema.close().write(dir.path() / "n.mcap")), HasSubstr("no schema"));

  RawMcap undefined = with_channel();
  undefined.raw(testing::vector3_message(7, 1, 1.0));
  EXPECT_THAT(error_reading(undefined.close().write(dir.path() / "u.mcap")),
              HasSubstr("channel 7 is not defined before it"));
}

TEST(McapReader, DamagedChunksBadCrcsAndUnknownCompressionNameTheChunk) {
  ::camstick::testing::TempDir dir;
  Bytes records = testing::vector3_message(1, 5, 1.0);
  const std::size_t chunk_offset = with_channel().bytes().size();
  const std::string where = "Chunk at offset " + std::to_string(chunk_offset);

  RawMcap bad_crc = with_channel();
  Bytes chunk = testing::chunk_of(records, 5, 5);
  chunk[chunk.size() - 1] ^= 0x40;  // a bit of the message's payload
  bad_crc.raw(chunk);
  const std::string e1 = error_reading(bad_crc.close().write(dir.path() / "crc.mcap"));
  EXPECT_THAT(e1, HasSubstr(where + ": CRC of the uncompressed records"));
  EXPECT_THAT(e1, HasSubstr("damaged chunk"));

  RawMcap damaged = with_channel();
  Bytes zchunk = testing::chunk_of(records, 5, 5, "zstd");
  for (std::size_t i = zchunk.size() - 12; i < zchunk.size(); ++i) zchunk[i] ^= 0xA5;
  damaged.raw(zchunk);
  const std::string e2 = error_reading(damaged.close().write(dir.path() / "damaged.mcap"));
  EXPECT_THAT(e2, HasSubstr(where + ": "));
  EXPECT_THAT(e2, ::testing::AnyOf(HasSubstr("zstd chunk does not decompress"), HasSubstr("damaged chunk")));

  RawMcap brotli = with_channel();
  brotli.add(mcap::Chunk{5, 5, records.size(), mcap::crc32(records), "brotli", records});
  EXPECT_THAT(error_reading(brotli.close().write(dir.path() / "b.mcap")),
              HasSubstr(where + ": chunk compression 'brotli' (expected \"\", \"zstd\" or \"lz4\")"));

  RawMcap huge = with_channel();
  huge.add(mcap::Chunk{5, 5, std::uint64_t{1} << 40, 0, "zstd", records});
  EXPECT_THAT(error_reading(huge.close().write(dir.path() / "h.mcap")),
              HasSubstr(where + ": uncompressed_size 1099511627776 bytes (more than max_chunk_bytes"));

  RawMcap bad_data_crc = with_channel();
  bad_data_crc.raw(testing::vector3_message(1, 1, 1.0));
  bad_data_crc.add(mcap::DataEnd{0x12345678});
  bad_data_crc.add(mcap::Footer{0, 0, 0}).raw(Bytes(mcap::kMagic.begin(), mcap::kMagic.end()));
  EXPECT_THAT(error_reading(bad_data_crc.write(dir.path() / "d.mcap")), HasSubstr("Data End at offset"));
}

TEST(McapReader, ACutFileDeliversItsCompleteMessagesAndCountsTheBytesLost) {
  ::camstick::testing::TempDir dir;
  RawMcap f = with_channel();
  std::vector<std::size_t> offsets;
  for (int i = 0; i < 5; ++i) {
    offsets.push_back(f.bytes().size());
    f.raw(testing::vector3_message(1, 10 + i, i));
  }
  const std::size_t chunk_offset = f.bytes().size();
  Bytes records;
  for (int i = 5; i < 9; ++i) {
    const Bytes m = testing::vector3_message(1, 10 + i, i);
    records.insert(records.end(), m.begin(), m.end());
  }
  f.raw(testing::chunk_of(records, 15, 18, "zstd"));
  const Bytes whole = f.bytes();  // no Data End, no Footer: the recorder was killed

  // Cut inside the fourth message record: three messages, the rest lost.
  const std::size_t cut = offsets[3] + 15;
  testing::write_file(dir.path() / "cut.mcap", Bytes(whole.begin(), whole.begin() + static_cast<long>(cut)));
  McapReader reader(dir.path() / "cut.mcap");
  EXPECT_EQ(read_all(reader).size(), 3u);
  EXPECT_EQ(reader.report().bytes_lost, cut - offsets[3]);
  ASSERT_EQ(reader.report().warnings.size(), 1u);
  EXPECT_THAT(reader.report().warnings[0], HasSubstr("cut recording"));
  EXPECT_THAT(reader.report().warnings[0], HasSubstr(std::to_string(cut - offsets[3]) + " bytes lost"));
  EXPECT_FALSE(reader.complete());

  // Cut inside the chunk: the five messages before it.
  const std::size_t cut2 = chunk_offset + 40;
  testing::write_file(dir.path() / "cut2.mcap", Bytes(whole.begin(), whole.begin() + static_cast<long>(cut2)));
  McapReader reader2(dir.path() / "cut2.mcap");
  EXPECT_EQ(read_all(reader2).size(), 5u);
  EXPECT_EQ(reader2.report().bytes_lost, cut2 - chunk_offset);

  // Cut inside a record prefix.
  testing::write_file(dir.path() / "cut3.mcap",
                      Bytes(whole.begin(), whole.begin() + static_cast<long>(offsets[1] + 4)));
  McapReader reader3(dir.path() / "cut3.mcap");
  EXPECT_EQ(read_all(reader3).size(), 1u);
  EXPECT_EQ(reader3.report().bytes_lost, 4u);

  // Not cut at all but never closed: everything, 0 bytes lost, a warning.
  testing::write_file(dir.path() / "open.mcap", whole);
  McapReader reader4(dir.path() / "open.mcap");
  EXPECT_EQ(read_all(reader4).size(), 9u);
  EXPECT_EQ(reader4.report().bytes_lost, 0u);
  ASSERT_EQ(reader4.report().warnings.size(), 1u);
  EXPECT_THAT(reader4.report().warnings[0], HasSubstr("without a Footer"));
}

TEST(McapReader, InAClosedFileARecordPastTheEndIsDamageNotACut) {
  ::camstick::testing::TempDir dir;
  RawMcap f = with_channel();
  f.raw(testing::vector3_message(1, 1, 1.0));
  Bytes& b = f.close().bytes();
  // Make the message record claim 1000 more bytes than it has.
  const std::size_t at = with_channel().bytes().size();
  std::uint64_t length;
  std::memcpy(&length, b.data() + at + 1, 8);
  length += 1000;
  std::memcpy(b.data() + at + 1, &length, 8);
  const std::string e = error_reading(f.write(dir.path() / "a.mcap"));
  EXPECT_THAT(e, HasSubstr("Message record at offset " + std::to_string(at)));
  EXPECT_THAT(e, HasSubstr("this is damage, not a cut recording"));
}

TEST(McapReader, TheSummaryMustAgreeWithTheData) {
  ::camstick::testing::TempDir dir;
  RawMcap f = with_channel();
  f.raw(testing::vector3_message(1, 1, 1.0));
  f.add(mcap::DataEnd{0});
  mcap::Statistics s;
  s.message_count = 2;
  f.add(s).add(mcap::Footer{0, 0, 0}).raw(Bytes(mcap::kMagic.begin(), mcap::kMagic.end()));
  EXPECT_THAT(error_reading(f.write(dir.path() / "s.mcap")), HasSubstr("Statistics at offset"));
  EXPECT_THAT(error_reading(f.write(dir.path() / "s.mcap")),
              HasSubstr("message_count 2, the data section holds 1 messages (expected equal)"));

  RawMcap g = with_channel();
  g.add(mcap::DataEnd{0});
  mcap::ChunkIndex ci;
  ci.chunk_start_offset = 8;
  ci.chunk_length = 100;
  g.add(ci).add(mcap::Footer{0, 0, 0}).raw(Bytes(mcap::kMagic.begin(), mcap::kMagic.end()));
  EXPECT_THAT(error_reading(g.write(dir.path() / "c.mcap")),
              HasSubstr("points to a Chunk of 100 bytes at offset 8, the data section has none there"));
}

}  // namespace
}  // namespace camstick::ros2
