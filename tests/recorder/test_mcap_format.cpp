// Low-level MCAP pieces: CRC-32 against its published check value, field encoding round trip,
// and bounds checks of the byte reader.
#include "recorder/mcap_format.h"

#include <gtest/gtest.h>

#include <cstring>

#include "base/input_error.h"

namespace biped::recorder::mcap {
namespace {

TEST(Crc32, MatchesTheStandardCheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32_update(0, s, 9), 0xCBF43926u);
  EXPECT_EQ(crc32_update(0, s, 0), 0u);
}

TEST(Crc32, IsIncremental) {
  const char* s = "The quick brown fox jumps over the lazy dog";
  const std::size_t n = std::strlen(s);
  EXPECT_EQ(crc32_update(0, s, n), 0x414FA339u);
  for (std::size_t cut = 0; cut <= n; ++cut) {
    EXPECT_EQ(crc32_update(crc32_update(0, s, cut), s + cut, n - cut), 0x414FA339u);
  }
}

TEST(ByteWriterReader, RoundTrip) {
  std::vector<std::uint8_t> buf;
  ByteWriter w(&buf);
  const std::size_t r = w.begin_record(Op::kMetadata);
  w.u8(7);
  w.u16(0xBEEF);
  w.u32(0xDEADBEEF);
  w.u64(0x0123456789ABCDEFull);
  w.str("name");
  w.str_map({{"b", "2"}, {"a", "1"}});
  w.end_record(r);
  ASSERT_EQ(buf[0], 0x0C);
  EXPECT_EQ(buf[1], buf.size() - kRecordPrefixSize);  // little-endian length, low byte first
  EXPECT_EQ(buf[9], 7);
  EXPECT_EQ(buf[10], 0xEF);  // little-endian
  ByteReader rd(buf.data() + kRecordPrefixSize, buf.size() - kRecordPrefixSize, "test");
  EXPECT_EQ(rd.u8(), 7);
  EXPECT_EQ(rd.u16(), 0xBEEF);
  EXPECT_EQ(rd.u32(), 0xDEADBEEFu);
  EXPECT_EQ(rd.u64(), 0x0123456789ABCDEFull);
  EXPECT_EQ(rd.str(), "name");
  const auto m = rd.str_map();
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m.at("a"), "1");
  EXPECT_EQ(rd.remaining(), 0u);
  EXPECT_THROW(rd.u8(), InputError);
}

TEST(ByteReader, HugeLengthsThrowInsteadOfAllocating) {
  const std::uint8_t data[] = {0xFF, 0xFF, 0xFF, 0xFF, 'a'};
  ByteReader r(data, sizeof(data), "ctx");
  try {
    r.str();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ctx"), std::string::npos);
  }
  const std::uint8_t d64[] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  ByteReader r64(d64, sizeof(d64), "ctx");
  std::uint64_t n = 0;
  EXPECT_THROW(r64.bytes64(&n), InputError);
}

}  // namespace
}  // namespace biped::recorder::mcap
