// The writer: round trip through the project's reader (every field bit for bit), chunking by
// log time and size, memory-bounded index state, and conformance with the reference
// TypeScript reader (@mcap/core indexed + stream readers, @foxglove/rosmsg-serialization).
#include "recorder/mcap_writer.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <set>

#include "recorder/mcap_reader.h"
#include "base/input_error.h"
#include "sample_log.h"

namespace biped::recorder {
namespace {

using test::scratch_dir;
using test::write_sample_log;

TEST(McapWriter, OpenFailureNamesThePath) {
  McapWriter w;
  const std::string bad = "/nonexistent_dir_for_test/x.mcap";
  try {
    w.open(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST(McapWriter, OptionsValidateNameTheField) {
  McapWriterOptions o;
  o.chunk_duration_ns = 0;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("chunk_duration_ns"), std::string::npos);
  }
  o = McapWriterOptions{};
  o.zstd_level = 40;
  EXPECT_THROW(o.validate(), InputError);
  o.zstd_level = -8;
  EXPECT_THROW(o.validate(), InputError);
  o.zstd_level = -3;  // zstd's fast mode, what biped walk writes
  EXPECT_NO_THROW(o.validate());
}

TEST(McapWriter, RoundTripEveryMessageBitForBit) {
  const std::string path = scratch_dir("writer_roundtrip") + "/log.mcap";
  // Re-generate the expected payloads exactly as write_sample_log does.
  const std::uint64_t n = write_sample_log(path);
  McapReader r;
  r.open(path);
  ASSERT_TRUE(r.indexed()) << r.scan_reason();
  EXPECT_EQ(r.statistics().message_count, n);
  MessageBuilder bs(test::sensors_spec()), ba(test::all_types_spec());
  const std::uint16_t sensors = r.find_channel("/sensors")->id;
  const std::uint16_t all = r.find_channel("/all")->id;
  std::uint64_t seen = 0, last_t = 0, ks = 0, ka = 0;
  r.read_messages([&](const MessageView& m) {
    EXPECT_GE(m.log_time_ns, last_t);
    last_t = m.log_time_ns;
    ++seen;
    if (m.channel_id == sensors) {
      test::build_sensors(bs, ks, 1.0);
      const auto& expect = bs.finish();
      ASSERT_EQ(m.size, expect.size());
      EXPECT_EQ(std::memcmp(m.data, expect.data(), m.size), 0) << "sensors " << ks;
      EXPECT_EQ(m.sequence, ks);
      EXPECT_EQ(m.log_time_ns, ks * 5000000ull);
      ++ks;
    } else if (m.channel_id == all) {
      test::build_all(ba, ka);
      const auto& expect = ba.finish();
      ASSERT_EQ(m.size, expect.size());
      EXPECT_EQ(std::memcmp(m.data, expect.data(), m.size), 0) << "all " << ka;
      EXPECT_EQ(m.publish_time_ns, m.log_time_ns + 1);
      ++ka;
    }
  });
  EXPECT_EQ(seen, n);
  EXPECT_EQ(ks, 1000u);
  EXPECT_EQ(ka, 250u);
  const auto md = r.metadata();
  ASSERT_EQ(md.size(), 2u);
  EXPECT_EQ(md[0].name, "scenario");
  EXPECT_EQ(md[0].values.at("text"), "a: 1\nb: [2, 3]\n");
  const auto at = r.attachments();
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(std::string(at[0].data.begin(), at[0].data.end()), "<robot name=\"test\"/>\n");
}

TEST(McapWriter, ChunksCloseEveryHalfSecondOfLogTime) {
  const std::string path = scratch_dir("writer_chunks") + "/log.mcap";
  write_sample_log(path);  // 1000 ticks = 5 s of log time, small messages (< 1 MiB a chunk)
  McapReader r;
  r.open(path);
  ASSERT_GE(r.chunks().size(), 9u);
  for (const ChunkInfo& c : r.chunks()) {
    EXPECT_LT(c.end_ns - c.start_ns, 500000000u) << "chunk " << c.ordinal;
  }
  for (std::size_t i = 1; i < r.chunks().size(); ++i) {
    EXPECT_GT(r.chunks()[i].start_ns, r.chunks()[i - 1].end_ns);
  }
}

TEST(McapWriter, ChunksCloseAtTheSizeLimit) {
  const std::string path = scratch_dir("writer_size") + "/log.mcap";
  test::SampleLogOptions o;
  o.writer.chunk_size_bytes = 4096;
  o.ticks = 200;
  write_sample_log(path, o);
  McapReader r;
  r.open(path);
  EXPECT_GE(r.chunks().size(), 200u * 300u / 4096u);
  for (const ChunkInfo& c : r.chunks()) EXPECT_LT(c.uncompressed_size, 4096u + 1024u);
}

TEST(McapWriter, FileIsReadableWhileWritingAfterEachChunk) {
  // A chunk is flushed as soon as it closes: a reader opened mid-recording sees it (this is
  // what bounds the loss of a killed process).
  const std::string path = scratch_dir("writer_live") + "/log.mcap";
  McapWriter w;
  w.open(path);
  const std::uint16_t ch = w.add_channel(test::sensors_spec());
  MessageBuilder b(test::sensors_spec());
  for (std::uint64_t k = 0; k <= 100; ++k) {  // 0 .. 0.5 s: the message at 0.5 s closes the chunk
    test::build_sensors(b, k);
    w.write(ch, k * 5000000ull, k * 5000000ull, b.finish());
  }
  EXPECT_EQ(w.chunk_count(), 1u);
  McapReader r;
  r.open(path);
  EXPECT_FALSE(r.indexed());
  EXPECT_EQ(r.statistics().message_count, 100u);
  w.close();
}

// ---- conformance with the reference reader ------------------------------------------------

void expect_matches_reference(const std::string& path) {
  int rc = 0;
  const std::string text = test::run_reference_reader(path, &rc);
  ASSERT_EQ(rc, 0);
  const nlohmann::json ref = nlohmann::json::parse(text);
  McapReader r;
  r.open(path);
  ASSERT_TRUE(r.indexed());
  // Summary accepted: same channels, chunks and statistics.
  ASSERT_EQ(ref["channels"].size(), r.channels().size());
  for (const auto& c : ref["channels"]) {
    const ChannelInfo& ours = r.channels().at(c["id"].get<std::uint16_t>());
    EXPECT_EQ(c["topic"], ours.topic);
    EXPECT_EQ(c["schema_name"], r.schema_of(ours.id)->name);
    EXPECT_EQ(c["message_encoding"], "ros1");
  }
  EXPECT_EQ(ref["chunk_count"].get<std::size_t>(), r.chunks().size());
  EXPECT_EQ(ref["statistics"]["message_count"], std::to_string(r.statistics().message_count));
  EXPECT_EQ(ref["statistics"]["chunk_count"].get<std::size_t>(), r.chunks().size());
  // Stream reader (CRC-validated, from the start) sees the same messages and the footer.
  EXPECT_EQ(ref["stream"]["messages"].get<std::uint64_t>(), r.statistics().message_count);
  EXPECT_TRUE(ref["stream"]["footer"].get<bool>());
  EXPECT_TRUE(ref["stream"]["done"].get<bool>());

  // Every message, by (channel, sequence), field by field exactly.
  std::map<std::pair<int, std::uint32_t>, const nlohmann::json*> by_key;
  std::uint64_t last = 0;
  for (const auto& m : ref["messages"]) {
    const std::uint64_t t = std::stoull(m["log_time"].get<std::string>());
    EXPECT_GE(t, last) << "reference order";
    last = t;
    by_key[{m["channel"].get<int>(), m["sequence"].get<std::uint32_t>()}] = &m;
  }
  ASSERT_EQ(by_key.size(), r.statistics().message_count);
  std::map<std::uint16_t, MessageDecoder> decoders;
  for (const auto& [id, c] : r.channels()) decoders.emplace(id, MessageDecoder(r.schema_of(id)->data));
  std::uint64_t compared = 0, values = 0;
  r.read_messages([&](const MessageView& m) {
    auto it = by_key.find({m.channel_id, m.sequence});
    ASSERT_NE(it, by_key.end());
    const nlohmann::json& j = *it->second;
    EXPECT_EQ(j["log_time"], std::to_string(m.log_time_ns));
    EXPECT_EQ(j["publish_time"], std::to_string(m.publish_time_ns));
    const DecodedMessage d = decoders.at(m.channel_id).decode(m.data, m.size);
    ASSERT_EQ(j["fields"].size(), d.fields.size());
    for (const DecodedField& f : d.fields) {
      const nlohmann::json& v = j["fields"][f.name];
      const auto scalar = [&](const nlohmann::json& e, std::size_t i) {
        char hex[32];
        switch (f.type) {
          case FieldType::kFloat64:
            std::snprintf(hex, sizeof(hex), "0x%016llx", static_cast<unsigned long long>(f.raw[i]));
            EXPECT_EQ(e.get<std::string>(), hex) << f.name << "[" << i << "]";
            break;
          case FieldType::kUint64:
          case FieldType::kInt64:
            EXPECT_EQ(e.get<std::string>(), f.to_string(i)) << f.name;
            break;
          case FieldType::kBool:
            EXPECT_EQ(e.get<bool>(), f.raw[i] != 0) << f.name;
            break;
          case FieldType::kString:
            EXPECT_EQ(e.get<std::string>(), f.text) << f.name;
            break;
          default:
            EXPECT_EQ(e.get<std::int64_t>(), static_cast<std::int64_t>(f.raw[i])) << f.name;
        }
        ++values;
      };
      if (f.array_len == 0) {
        scalar(v, 0);
      } else {
        ASSERT_EQ(v.size(), f.array_len) << f.name;
        for (std::size_t i = 0; i < f.array_len; ++i) scalar(v[i], i);
      }
    }
    ++compared;
  });
  EXPECT_EQ(compared, r.statistics().message_count);
  EXPECT_GT(values, compared);
  // Metadata and attachments.
  const auto md = r.metadata();
  ASSERT_EQ(ref["metadata"].size(), md.size());
  for (std::size_t i = 0; i < md.size(); ++i) {
    EXPECT_EQ(ref["metadata"][i]["name"], md[i].name);
    for (const auto& [k, v] : md[i].values) EXPECT_EQ(ref["metadata"][i]["values"][k], v);
  }
  const auto at = r.attachments();
  ASSERT_EQ(ref["attachments"].size(), at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    EXPECT_EQ(ref["attachments"][i]["name"], at[i].name);
    EXPECT_EQ(ref["attachments"][i]["media_type"], at[i].media_type);
    std::string hex;
    char b[3];
    for (std::uint8_t c : at[i].data) {
      std::snprintf(b, sizeof(b), "%02x", c);
      hex += b;
    }
    EXPECT_EQ(ref["attachments"][i]["data_hex"], hex);
  }
}

TEST(McapWriterConformance, ReferenceReaderDecodesEveryMessageExactly) {
  const std::string path = scratch_dir("writer_conformance") + "/log.mcap";
  write_sample_log(path);
  expect_matches_reference(path);
}

TEST(McapWriterConformance, ReferenceReaderRejectsACorruptedChunk) {
  // Cross-check that the reference reader really validates CRCs: flip a byte inside the
  // first chunk's compressed data... and fix nothing. Our reader must agree that it is broken.
  const std::string path = scratch_dir("writer_conformance_bad") + "/log.mcap";
  write_sample_log(path);
  McapReader r;
  r.open(path);
  const ChunkInfo c = r.chunks().at(0);
  std::vector<std::uint8_t> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Overwrite the stored CRC (offset: prefix 9 + start 8 + end 8 + usize 8).
  bytes[c.offset + 9 + 24] ^= 0x5A;
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  const std::string cmd = "node '" + std::string(BIPED_SOURCE_DIR) +
                          "/tests/recorder/node/read_mcap.js' '" + path + "' > /dev/null 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0) << "the reference reader accepted a bad chunk CRC";
  McapReader r2;
  r2.open(path);
  try {
    r2.read_all_messages();
    FAIL() << "our reader accepted a bad chunk CRC";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("chunk 0"), std::string::npos) << w;
    EXPECT_NE(w.find("offset " + std::to_string(c.offset)), std::string::npos) << w;
    EXPECT_NE(w.find("CRC"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace biped::recorder
