// biped doctor's checks: clean logs pass; each of 500 seeded one-byte mutations outside chunk
// payloads is flagged; damaged chunks, message indexes, gaps, truncation and missing required
// records are named with their offset; unreadable files raise InputError.
#include "recorder/mcap_doctor.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <random>

#include "recorder/log_tools.h"
#include "recorder/mcap_reader.h"
#include "base/input_error.h"
#include "sample_log.h"

namespace biped::recorder {
namespace {

using test::slurp;
using test::spit;

std::uint64_t le64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return v;
}

bool mentions(const DoctorReport& r, const std::string& text) {
  for (const DoctorProblem& p : r.problems) {
    if (p.what.find(text) != std::string::npos) return true;
  }
  return false;
}

class Doctor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("doctor");
    original_ = dir_ + "/log.mcap";
    test::SampleLogOptions o;
    o.ticks = 400;
    test::write_sample_log(original_, o);
    bytes_ = slurp(original_);
    McapReader r;
    r.open(original_);
    chunks_ = r.chunks();
  }
  std::string dir_, original_;
  std::vector<std::uint8_t> bytes_;
  std::vector<ChunkInfo> chunks_;
};

TEST_F(Doctor, CleanLogsPass) {
  const DoctorReport r = doctor(original_);
  EXPECT_TRUE(r.clean()) << format_doctor(r);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.chunks, 4u);
  EXPECT_EQ(r.metadata, 2u);
  EXPECT_EQ(r.attachments, 1u);
  EXPECT_NE(format_doctor(r).find("clean"), std::string::npos);
  // A longer log with small chunks, and a recovered one.
  const std::string many = dir_ + "/many.mcap";
  test::SampleLogOptions o;
  o.ticks = 3000;
  o.writer.chunk_size_bytes = 4096;
  test::write_sample_log(many, o);
  const DoctorReport m = doctor(many);
  EXPECT_TRUE(m.clean()) << format_doctor(m);
  EXPECT_GT(m.chunks, 20u);
  recover(original_, dir_ + "/recovered.mcap");
  const DoctorReport rc = doctor(dir_ + "/recovered.mcap");
  EXPECT_TRUE(rc.clean()) << format_doctor(rc);
}

TEST_F(Doctor, FlagsEveryMutationOutsideChunkPayloads) {
  // The bytes outside the chunks' compressed records: everything a reader uses besides the
  // payloads (which the chunk CRCs already guard).
  std::vector<std::pair<std::size_t, std::size_t>> payloads;
  for (const ChunkInfo& c : chunks_) {
    const std::size_t records_at = static_cast<std::size_t>(c.offset + c.length - c.compressed_size);
    payloads.push_back({records_at, static_cast<std::size_t>(c.offset + c.length)});
  }
  std::vector<std::size_t> outside;
  for (std::size_t i = 0; i < bytes_.size(); ++i) {
    bool in = false;
    for (const auto& [a, b] : payloads) in = in || (i >= a && i < b);
    if (!in) outside.push_back(i);
  }
  std::mt19937_64 rng(500);
  const std::string path = dir_ + "/mutated.mcap";
  int flagged = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<std::uint8_t> copy = bytes_;
    const std::size_t at = outside[rng() % outside.size()];
    copy[at] ^= static_cast<std::uint8_t>(1u + rng() % 255u);
    spit(path, copy, copy.size());
    try {
      const DoctorReport r = doctor(path);
      EXPECT_FALSE(r.clean()) << "byte " << at << " changed, doctor says clean";
      flagged += r.clean() ? 0 : 1;
    } catch (const InputError&) {
      ++flagged;  // unreadable (the magic): exit 2
    }
  }
  EXPECT_EQ(flagged, 500);
}

TEST_F(Doctor, NamesADamagedChunkAndTheGapItLeaves) {
  std::vector<std::uint8_t> copy = bytes_;
  copy[chunks_[1].offset + chunks_[1].length - 10] ^= 0x40;  // inside chunk 1's compressed records
  const std::string path = dir_ + "/chunk.mcap";
  spit(path, copy, copy.size());
  const DoctorReport r = doctor(path);
  ASSERT_FALSE(r.clean());
  EXPECT_EQ(r.problems[0].offset, chunks_[1].offset) << format_doctor(r);
  EXPECT_NE(r.problems[0].what.find("chunk 1"), std::string::npos) << format_doctor(r);
  EXPECT_TRUE(mentions(r, "data section CRC mismatch")) << format_doctor(r);
  // The chunk's 100 ticks are a gap of /sensors.
  bool gap = false;
  for (const DoctorGap& g : r.gaps) gap = gap || (g.topic == "/sensors" && g.missing == 100);
  EXPECT_TRUE(gap) << format_doctor(r);
}

TEST_F(Doctor, MessageIndexAgainstTheChunk) {
  // Change a message offset inside the first message index (after chunk 0): biped reads the
  // chunk itself, Foxglove's indexed reader trips on it. Doctor names the index, not only the CRC.
  std::vector<std::uint8_t> copy = bytes_;
  const std::size_t mi = static_cast<std::size_t>(chunks_[0].offset + chunks_[0].length);
  ASSERT_EQ(copy[mi], 0x07);
  copy[mi + 9 + 2 + 4 + 8] ^= 0x01;  // first entry's offset
  const std::string path = dir_ + "/index.mcap";
  spit(path, copy, copy.size());
  const DoctorReport r = doctor(path);
  EXPECT_TRUE(mentions(r, "message index of channel")) << format_doctor(r);
  bool at_index = false;
  for (const DoctorProblem& p : r.problems) at_index = at_index || p.offset == mi;
  EXPECT_TRUE(at_index) << format_doctor(r);
}

TEST_F(Doctor, SummaryAndFooterDamage) {
  std::vector<std::uint8_t> copy = bytes_;
  const std::size_t footer = bytes_.size() - 8 - 29;
  const std::size_t summary_start = static_cast<std::size_t>(le64(bytes_, footer + 9));
  copy[summary_start + 20] ^= 0x01;
  const std::string path = dir_ + "/summary.mcap";
  spit(path, copy, copy.size());
  const DoctorReport r = doctor(path);
  EXPECT_TRUE(mentions(r, "summary CRC mismatch")) << format_doctor(r);
}

TEST_F(Doctor, TruncatedAndMissingRecords) {
  const std::string path = dir_ + "/cut.mcap";
  spit(path, bytes_, static_cast<std::size_t>(chunks_[2].offset + 100));
  const DoctorReport r = doctor(path);
  EXPECT_FALSE(r.clean());
  EXPECT_FALSE(r.complete);
  EXPECT_NE(format_doctor(r).find("INCOMPLETE"), std::string::npos);
  EXPECT_TRUE(mentions(r, "runs past the end of the file")) << format_doctor(r);
  DoctorOptions o;
  o.required_metadata = {"params"};
  o.required_attachments = {"robot.urdf"};
  o.required_topics = {"/sensors", "/command"};
  const DoctorReport m = doctor(original_, o);
  EXPECT_TRUE(mentions(m, "no metadata record 'params'")) << format_doctor(m);
  EXPECT_TRUE(mentions(m, "no channel /command")) << format_doctor(m);
  EXPECT_FALSE(mentions(m, "robot.urdf")) << format_doctor(m);
}

TEST(DoctorInput, UnreadableFilesRaise) {
  const std::string dir = test::scratch_dir("doctor_bad");
  const std::string text = dir + "/notes.txt", fifo = dir + "/fifo.mcap";
  std::ofstream(text) << "not an MCAP file at all, but long enough\n";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& p : {text, fifo, dir, dir + "/missing.mcap"}) {
    EXPECT_THROW(doctor(p), InputError) << p;
  }
}

}  // namespace
}  // namespace biped::recorder
