// The reader on damaged input: truncation at 1000 seeded random offsets and random byte flips
// in 1000 copies. It never crashes, hangs or allocates without bound (run under ASan/UBSan
// too); it reads what is intact or reports a clear biped::InputError.
#include "recorder/mcap_reader.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <random>

#include "recorder/mcap_writer.h"
#include "base/input_error.h"
#include "sample_log.h"

namespace biped::recorder {
namespace {

using test::slurp;
using test::spit;

class McapReaderDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("reader_damage");
    original_ = dir_ + "/log.mcap";
    test::SampleLogOptions o;
    o.ticks = 400;  // 2 s: 4 chunks of 0.5 s
    total_ = test::write_sample_log(original_, o);
    bytes_ = slurp(original_);
    McapReader r;
    r.open(original_);
    chunks_ = r.chunks();
    ASSERT_EQ(chunks_.size(), 4u);
  }
  std::string dir_, original_;
  std::uint64_t total_ = 0;
  std::vector<std::uint8_t> bytes_;
  std::vector<ChunkInfo> chunks_;
};

TEST_F(McapReaderDamage, TruncationAtRandomOffsetsReadsAllCompleteChunks) {
  std::mt19937_64 rng(20240611);
  const std::string path = dir_ + "/cut.mcap";
  int errors = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const std::size_t cut = std::uniform_int_distribution<std::size_t>(0, bytes_.size() - 1)(rng);
    spit(path, bytes_, cut);
    McapReader r;
    try {
      r.open(path);
      std::uint64_t n = 0, last = 0;
      bool ordered = true;
      r.read_messages([&](const MessageView& m) {
        ordered = ordered && m.log_time_ns >= last;
        last = m.log_time_ns;
        ++n;
      });
      EXPECT_TRUE(ordered);
      EXPECT_FALSE(r.indexed()) << "cut at " << cut;
      // Exactly the messages of the chunks that end before the cut.
      std::size_t complete = 0;
      for (const ChunkInfo& c : chunks_) complete += c.offset + c.length <= cut ? 1 : 0;
      EXPECT_EQ(r.chunks().size(), complete) << "cut at " << cut;
      EXPECT_EQ(r.statistics().message_count, n);
      if (complete == chunks_.size()) {
        EXPECT_EQ(n, total_);
      } else {
        EXPECT_LT(n, total_);
      }
    } catch (const InputError& e) {
      // Only a file cut inside its magic/header, or before its channels, may be rejected.
      ++errors;
      EXPECT_LT(cut, chunks_[0].offset) << "cut at " << cut << ": " << e.what();
    }
  }
  EXPECT_LT(errors, 1000);
}

TEST_F(McapReaderDamage, RandomByteFlipsNeverCrash) {
  std::mt19937_64 rng(777);
  const std::string path = dir_ + "/flip.mcap";
  int ok = 0, errors = 0;
  std::vector<std::uint8_t> copy;
  for (int trial = 0; trial < 1000; ++trial) {
    copy = bytes_;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, copy.size() - 1)(rng);
      copy[at] ^= static_cast<std::uint8_t>(1u + rng() % 255u);
    }
    spit(path, copy, copy.size());
    McapReader r;
    try {
      r.open(path);
      std::uint64_t n = 0;
      r.read_messages([&](const MessageView&) { ++n; });
      (void)r.metadata();
      (void)r.attachments();
      EXPECT_LE(n, total_ + 1000);
      ++ok;
    } catch (const InputError& e) {
      EXPECT_GT(std::strlen(e.what()), 10u);
      ++errors;
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_GT(errors, 0);
}

TEST_F(McapReaderDamage, CrcMismatchNamesChunkAndOffset) {
  // Change one byte of the stored CRC of chunk 2.
  std::vector<std::uint8_t> copy = bytes_;
  copy[chunks_[2].offset + 9 + 24] ^= 0x01;
  const std::string path = dir_ + "/crc.mcap";
  spit(path, copy, copy.size());
  McapReader r;
  r.open(path);
  try {
    r.read_all_messages();
    FAIL();
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("chunk 2 at offset " + std::to_string(chunks_[2].offset)), std::string::npos)
        << w;
  }
  // With skip_bad_chunks the other three chunks are read.
  McapReaderOptions o;
  o.skip_bad_chunks = true;
  McapReader s(o);
  s.open(path);
  const auto msgs = s.read_all_messages();
  EXPECT_GT(msgs.size(), 0u);
  EXPECT_LT(msgs.size(), total_);
  ASSERT_FALSE(s.warnings().empty());
}

TEST_F(McapReaderDamage, HugeDeclaredChunkSizeIsRejectedBeforeAllocating) {
  std::vector<std::uint8_t> copy = bytes_;
  // uncompressed_size of chunk 1 := 2^40.
  const std::size_t at = chunks_[1].offset + 9 + 16;
  for (int i = 0; i < 8; ++i) copy[at + i] = i == 5 ? 1 : 0;
  const std::string path = dir_ + "/huge.mcap";
  spit(path, copy, copy.size());
  McapReader r;
  r.open(path);
  EXPECT_THROW(r.read_all_messages(), InputError);
}

// Byte ranges of the records of `bytes` outside chunks, by opcode (data section and summary).
struct RecordSpan {
  std::uint8_t op;
  std::size_t begin, end;
};
std::vector<RecordSpan> record_spans(const std::vector<std::uint8_t>& b) {
  std::vector<RecordSpan> out;
  std::size_t pos = 8;
  while (pos + 9 <= b.size() - 8) {
    std::uint64_t len = 0;
    for (int i = 0; i < 8; ++i) len |= static_cast<std::uint64_t>(b[pos + 1 + i]) << (8 * i);
    out.push_back({b[pos], pos, static_cast<std::size_t>(pos + 9 + len)});
    pos += 9 + len;
  }
  return out;
}

TEST_F(McapReaderDamage, DataSectionCrcProtectsMetadata) {
  // One changed byte inside a metadata value: no record of its own says so, the Data End's
  // CRC does; the metadata are refused, never returned with the changed value.
  std::vector<std::uint8_t> copy = bytes_;
  const std::string needle = "flat";
  const auto it = std::search(copy.begin(), copy.end(), needle.begin(), needle.end());
  ASSERT_NE(it, copy.end());
  *it = 'F';
  const std::string path = dir_ + "/meta.mcap";
  spit(path, copy, copy.size());
  McapReader r;
  r.open(path);
  try {
    r.metadata();
    FAIL() << "changed metadata read without error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("data section CRC mismatch"), std::string::npos) << w;
    EXPECT_NE(w.find("'scenario'"), std::string::npos) << w;
  }
  EXPECT_THROW(r.attachments(), InputError);
  // Tolerant readers (info, doctor, recover) see it and say so.
  McapReaderOptions o;
  o.require_data_crc = false;
  McapReader t(o);
  t.open(path);
  EXPECT_EQ(t.check_data_crc(), DataCrcStatus::kMismatch);
  EXPECT_EQ(t.metadata().size(), 2u);
  // The original checks out.
  McapReader good;
  good.open(original_);
  EXPECT_EQ(good.check_data_crc(), DataCrcStatus::kOk);
  EXPECT_EQ(good.metadata().size(), 2u);
}

TEST_F(McapReaderDamage, MutatedRecordsOutsideChunksAreRefusedOrReadIntact) {
  // Seeded mutations of the metadata, attachment, message index, summary and footer records: each
  // either raises InputError (exit 2 at the command) or reads exactly the original's metadata,
  // attachments and messages; never "fine" with changed data.
  McapReader ref;
  ref.open(original_);
  const std::vector<MetadataRecord> md0 = ref.metadata();
  const std::vector<AttachmentRecord> at0 = ref.attachments();
  const std::vector<MessageRecord> msg0 = ref.read_all_messages();
  const std::vector<RecordSpan> spans = record_spans(bytes_);
  std::vector<RecordSpan> targets;
  for (const RecordSpan& s : spans) {
    if (s.op == 0x0C || s.op == 0x09 || s.op == 0x07 || s.op == 0x08 || s.op == 0x0A || s.op == 0x0B ||
        s.op == 0x0D || s.op == 0x0E || s.op == 0x02 || s.op == 0x03 || s.op == 0x04 || s.op == 0x0F) {
      targets.push_back(s);
    }
  }
  targets.push_back({0xFF, bytes_.size() - 8, bytes_.size()});  // closing magic
  ASSERT_GT(targets.size(), 10u);
  std::mt19937_64 rng(31);
  const std::string path = dir_ + "/mutated.mcap";
  int refused = 0, intact = 0;
  std::map<int, int> per_op;
  for (int trial = 0; trial < 600; ++trial) {
    const RecordSpan& s = targets[rng() % targets.size()];
    std::vector<std::uint8_t> copy = bytes_;
    const std::size_t at = s.begin + rng() % (s.end - s.begin);
    copy[at] ^= static_cast<std::uint8_t>(1u + rng() % 255u);
    ++per_op[s.op];
    spit(path, copy, copy.size());
    try {
      McapReader r;
      r.open(path);
      const std::vector<MetadataRecord> md = r.metadata();
      const std::vector<AttachmentRecord> at1 = r.attachments();
      const std::vector<MessageRecord> msg = r.read_all_messages();
      ASSERT_EQ(md.size(), md0.size()) << "offset " << at;
      for (std::size_t i = 0; i < md.size(); ++i) {
        ASSERT_EQ(md[i].name, md0[i].name) << "offset " << at;
        ASSERT_EQ(md[i].values, md0[i].values) << "offset " << at;
      }
      ASSERT_EQ(at1.size(), at0.size()) << "offset " << at;
      for (std::size_t i = 0; i < at1.size(); ++i) {
        ASSERT_EQ(at1[i].name, at0[i].name) << "offset " << at;
        ASSERT_EQ(at1[i].media_type, at0[i].media_type) << "offset " << at;
        ASSERT_EQ(at1[i].data, at0[i].data) << "offset " << at;
      }
      ASSERT_EQ(msg.size(), msg0.size()) << "offset " << at;
      for (std::size_t i = 0; i < msg.size(); ++i) {
        ASSERT_EQ(msg[i].log_time_ns, msg0[i].log_time_ns) << "offset " << at;
        ASSERT_EQ(msg[i].data, msg0[i].data) << "offset " << at;
        ASSERT_EQ(r.channels().at(msg[i].channel_id).topic, ref.channels().at(msg0[i].channel_id).topic) << at;
      }
      ++intact;
    } catch (const InputError& e) {
      EXPECT_GT(std::strlen(e.what()), 10u);
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(intact, 0);  // e.g. a damaged summary: the data section, scanned, is intact
  EXPECT_GE(per_op.size(), 10u);
}

TEST(McapReader, NonRegularFilesAreRefusedAtOnce) {
  const std::string dir = test::scratch_dir("reader_fifo");
  const std::string fifo = dir + "/log.mcap";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& p : {fifo, dir, std::string("/dev/null")}) {
    McapReader r;
    try {
      r.open(p);  // before the fix: blocked forever on the FIFO
      FAIL() << p;
    } catch (const InputError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find(p), std::string::npos) << w;
      EXPECT_NE(w.find("expected a regular file"), std::string::npos) << w;
    }
  }
  McapWriter w;
  EXPECT_THROW(w.open(fifo), InputError);  // would block until a reader opened it
}

TEST(McapReader, MissingAndNonMcapFilesNameThePath) {
  const std::string dir = test::scratch_dir("reader_bad");
  const std::string missing = dir + "/missing.mcap";
  const std::string text = dir + "/notes.txt";
  {
    std::ofstream(text) << "this is not an MCAP file, just some text that is long enough\n";
  }
  for (const std::string& p : {missing, text}) {
    McapReader r;
    try {
      r.open(p);
      FAIL() << p;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace biped::recorder
