// info, recover, export_csv and diff on small logs; recovery of a log cut as a killed process
// leaves it, checked with the reference reader; bad input.
#include "recorder/log_tools.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "recorder/mcap_reader.h"
#include "base/input_error.h"
#include "sample_log.h"

namespace biped::recorder {
namespace {

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

TEST(LogTools, InfoReportsChannelsCountsDurationMetadataChunks) {
  const std::string path = test::scratch_dir("tools_info") + "/log.mcap";
  const std::uint64_t n = test::write_sample_log(path);
  const LogInfo i = info(path);
  EXPECT_TRUE(i.indexed);
  EXPECT_EQ(i.message_count, n);
  ASSERT_EQ(i.channels.size(), 3u);
  EXPECT_EQ(i.channels[0].topic, "/sensors");
  EXPECT_EQ(i.channels[0].message_count, 1000u);
  EXPECT_EQ(i.channels[1].message_count, 250u);
  EXPECT_EQ(i.channels[2].message_count, 10u);
  EXPECT_DOUBLE_EQ(i.duration_s, 999 * 0.005);
  EXPECT_EQ(i.chunk_count, 10u);
  EXPECT_GT(i.compression_ratio, 1.0);
  ASSERT_EQ(i.metadata.size(), 2u);
  ASSERT_EQ(i.attachments.size(), 1u);
  const std::string text = format_info(i);
  EXPECT_NE(text.find("/sensors"), std::string::npos);
  EXPECT_NE(text.find("robot.urdf"), std::string::npos);
  EXPECT_NE(text.find("seed = 42"), std::string::npos);
}

TEST(LogTools, RecoverAKilledRecordingKeepsAllCompleteChunks) {
  const std::string dir = test::scratch_dir("tools_recover");
  const std::string live = dir + "/live.mcap", cut = dir + "/killed.mcap",
                    out = dir + "/recovered.mcap";
  // Record 3.7 s and copy the file as it is on disk at that moment: what a SIGKILL leaves.
  std::uint64_t last_written_ns = 0;
  {
    McapWriter w;
    w.open(live);
    const std::uint16_t ch = w.add_channel(test::sensors_spec());
    w.add_metadata("params", {{"gain", "1"}});
    w.add_attachment("robot.urdf", "application/xml", {'<', '/', '>'}, 0);
    MessageBuilder b(test::sensors_spec());
    for (std::uint64_t k = 0; k < 740; ++k) {
      test::build_sensors(b, k);
      last_written_ns = k * 5000000ull;
      w.write(ch, last_written_ns, last_written_ns, b.finish());
    }
    std::filesystem::copy_file(live, cut, std::filesystem::copy_options::overwrite_existing);
    // A killed process also leaves a half-written chunk: append garbage of a partial record.
    std::ofstream app(cut, std::ios::binary | std::ios::app);
    const char partial[] = {0x06, 0x10, 0x27, 0, 0, 0, 0, 0, 0, 1, 2, 3};
    app.write(partial, sizeof(partial));
  }  // the writer's destructor completes `live`; `cut` stays truncated
  const RecoverReport rep = recover(cut, out);
  EXPECT_FALSE(rep.input_complete);
  EXPECT_EQ(rep.bytes_dropped, 12u);
  EXPECT_EQ(rep.metadata, 1u);
  EXPECT_EQ(rep.attachments, 1u);
  EXPECT_EQ(rep.chunks_read, 7u);  // 7 complete chunks of 0.5 s
  EXPECT_GE(rep.end_ns + 500000000ull, last_written_ns) << "lost more than 0.5 s";
  EXPECT_EQ(rep.messages, rep.end_ns / 5000000ull + 1);
  EXPECT_NE(format_recover(rep).find("recovered"), std::string::npos);

  // The recovered log is complete: indexed, and the reference reader accepts it.
  McapReader r;
  r.open(out);
  EXPECT_TRUE(r.indexed()) << r.scan_reason();
  EXPECT_EQ(r.statistics().message_count, rep.messages);
  int rc = 0;
  const std::string text = test::run_reference_reader(out, &rc);
  ASSERT_EQ(rc, 0);
  const nlohmann::json ref = nlohmann::json::parse(text);
  EXPECT_EQ(ref["messages"].size(), rep.messages);
  EXPECT_EQ(ref["metadata"].size(), 1u);
  EXPECT_EQ(ref["attachments"].size(), 1u);
  EXPECT_TRUE(ref["stream"]["footer"].get<bool>());
  // Payloads are unchanged: compare with the complete log's first messages.
  McapReader full;
  full.open(live);
  const auto a = full.read_all_messages();
  const auto b = r.read_all_messages();
  ASSERT_LE(b.size(), a.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    ASSERT_EQ(a[i].data, b[i].data) << i;
    ASSERT_EQ(a[i].log_time_ns, b[i].log_time_ns) << i;
  }
}

TEST(LogTools, ExportCsvOneFilePerChannelWithUnitsAndExactDoubles) {
  const std::string dir = test::scratch_dir("tools_export");
  const std::string path = dir + "/log.mcap";
  test::SampleLogOptions o;
  o.ticks = 80;
  test::write_sample_log(path, o);
  const ExportReport rep = export_csv(path, dir + "/csv");
  ASSERT_EQ(rep.files.size(), 3u);
  EXPECT_EQ(rep.rows.at("/sensors"), 80u);
  EXPECT_EQ(rep.rows.at("/all"), 20u);
  const auto sensors = read_lines(dir + "/csv/sensors.csv");
  ASSERT_EQ(sensors.size(), 81u);
  const auto head = split_csv(sensors[0]);
  ASSERT_EQ(head.size(), 1u + 1u + 1u + 30u + 6u);
  EXPECT_EQ(head[0], "log_time_ns");
  EXPECT_EQ(head[2], "time_s (s)");
  EXPECT_EQ(head[3 + 3], "q_rad[3] (rad)");
  EXPECT_EQ(head[33 + 5], "force_n[5] (N)");
  // Every double parses back to the same bits.
  MessageBuilder b(test::sensors_spec());
  MessageDecoder d(test::sensors_spec().schema_text());
  for (std::uint64_t k = 0; k < 80; ++k) {
    test::build_sensors(b, k);
    const auto& bytes = b.finish();
    const DecodedMessage m = d.decode(bytes.data(), bytes.size());
    const auto row = split_csv(sensors[k + 1]);
    ASSERT_EQ(row.size(), head.size());
    EXPECT_EQ(row[0], std::to_string(k * 5000000ull));
    const DecodedField* q = m.find("q_rad");
    for (std::size_t i = 0; i < 30; ++i) {
      EXPECT_EQ(test::to_bits(std::strtod(row[3 + i].c_str(), nullptr)), q->raw[i]);
    }
  }
  // Strings with quotes, commas and newlines survive CSV quoting; specials are spelled out.
  const std::string all = [&] {
    std::ifstream in(dir + "/csv/all.csv");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  EXPECT_NE(all.find("\"label \"\"1\"\", ok\n"), std::string::npos);
  EXPECT_NE(all.find(",nan"), std::string::npos);
  EXPECT_NE(all.find(",-inf"), std::string::npos);
  EXPECT_NE(all.find("18446744073709551615"), std::string::npos);
}

TEST(LogTools, DiffIdenticalAndChanged) {
  const std::string dir = test::scratch_dir("tools_diff");
  const std::string a = dir + "/a.mcap", a2 = dir + "/a2.mcap", b = dir + "/b.mcap";
  test::SampleLogOptions o;
  o.ticks = 300;
  test::write_sample_log(a, o);
  o.writer.chunk_size_bytes = 8192;  // other chunking, same content
  test::write_sample_log(a2, o);
  o.gain = 1.5;
  test::write_sample_log(b, o);

  const DiffReport same = diff(a, a2);
  EXPECT_TRUE(same.identical) << format_diff(same);

  const DiffReport d = diff(a, b);
  EXPECT_FALSE(d.identical);
  const ChannelDiff* sensors = nullptr;
  for (const ChannelDiff& c : d.channels) {
    if (c.topic == "/sensors") sensors = &c;
    else EXPECT_TRUE(c.identical) << c.topic;
  }
  ASSERT_NE(sensors, nullptr);
  EXPECT_FALSE(sensors->identical);
  // Expected from the generator: q_rad[i] differs by 0.5 sin(0.01 k + 0.1 i).
  ASSERT_EQ(sensors->fields.size(), 29u + 1u);  // q_rad[0] is 0 at k = 0 only, so all 30 differ
  for (const FieldDiff& f : sensors->fields) {
    const std::size_t i = std::stoul(f.field.substr(6));
    double expect_max = 0.0;
    std::uint64_t first = ~0ull;
    for (std::uint64_t k = 0; k < 300; ++k) {
      const double x = std::sin(0.01 * k + 0.1 * i);
      const double dd = std::fabs(x - 1.5 * x);
      if (1.5 * x != x && first == ~0ull) first = k;
      expect_max = std::max(expect_max, dd);
    }
    EXPECT_DOUBLE_EQ(f.max_abs_diff, expect_max) << f.field;
    EXPECT_EQ(f.first_diff_ns, first * 5000000ull) << f.field;
  }
  EXPECT_EQ(sensors->fields[0].field, "q_rad[0]");
  EXPECT_EQ(sensors->fields[0].first_diff_ns, 5000000u);
  EXPECT_NE(format_diff(d).find("q_rad[1]"), std::string::npos);
}

TEST(LogTools, DiffReportsMissingChannelsAndCounts) {
  const std::string dir = test::scratch_dir("tools_diff_counts");
  test::SampleLogOptions o;
  o.ticks = 100;
  test::write_sample_log(dir + "/a.mcap", o);
  o.ticks = 120;
  test::write_sample_log(dir + "/b.mcap", o);
  const DiffReport d = diff(dir + "/a.mcap", dir + "/b.mcap");
  EXPECT_FALSE(d.identical);
  EXPECT_NE(format_diff(d).find("message counts differ: 100 in A, 120 in B"), std::string::npos)
      << format_diff(d);
}

TEST(LogTools, BadInputNamesThePath) {
  const std::string dir = test::scratch_dir("tools_bad");
  const std::string missing = dir + "/none.mcap";
  const std::string text = dir + "/text.mcap";
  std::ofstream(text) << "definitely not an MCAP file, but long enough to have a header\n";
  const std::string good = dir + "/good.mcap";
  test::SampleLogOptions o;
  o.ticks = 10;
  test::write_sample_log(good, o);
  for (const std::string& p : {missing, text}) {
    const auto names = [&](const std::function<void()>& f) {
      try {
        f();
        ADD_FAILURE() << "accepted " << p;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
      }
    };
    names([&] { info(p); });
    names([&] { recover(p, dir + "/out.mcap"); });
    names([&] { export_csv(p, dir + "/csv"); });
    names([&] { diff(p, good); });
    names([&] { diff(good, p); });
  }
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(LogTools, RecoverRefusesToWriteOverItsInput) {
  // Before the fix `recover X X` truncated X to a 6.5 kB file without messages and exited 0.
  const std::string dir = test::scratch_dir("tools_recover_same");
  const std::string in = dir + "/log.mcap";
  test::write_sample_log(in);
  const std::vector<std::uint8_t> before = file_bytes(in);
  std::filesystem::create_symlink(in, dir + "/link.mcap");
  std::filesystem::create_hard_link(in, dir + "/hard.mcap");
  for (const std::string& out : {in, dir + "/link.mcap", dir + "/hard.mcap", dir + "/./log.mcap",
                                 dir + "/../tools_recover_same/log.mcap"}) {
    try {
      recover(in, out);
      ADD_FAILURE() << "recover wrote over its input through " << out;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("the same file"), std::string::npos) << e.what();
    }
    ASSERT_EQ(file_bytes(in), before) << "input changed through " << out;
  }
  EXPECT_THROW(recover(dir + "/link.mcap", in), InputError);
}

TEST(LogTools, RecoverWritesATemporaryFileAndRenames) {
  const std::string dir = test::scratch_dir("tools_recover_tmp");
  const std::string in = dir + "/log.mcap", out = dir + "/out.mcap", bad = dir + "/bad.mcap";
  test::write_sample_log(in);
  std::ofstream(out) << "the previous contents of OUT";
  std::ofstream(bad) << "not an MCAP log, long enough to have a header record";
  EXPECT_THROW(recover(bad, out), InputError);
  std::ifstream keep(out);
  std::string kept((std::istreambuf_iterator<char>(keep)), std::istreambuf_iterator<char>());
  EXPECT_EQ(kept, "the previous contents of OUT");  // a failed recover leaves OUT as it was
  const RecoverReport r = recover(in, out);
  EXPECT_EQ(r.messages, 1260u);
  EXPECT_FALSE(std::filesystem::exists(out + ".recover-tmp"));
  McapReader check;
  check.open(out);
  EXPECT_TRUE(check.indexed());
  EXPECT_EQ(check.statistics().message_count, 1260u);
  // OUT a directory: refused.
  EXPECT_THROW(recover(in, dir), InputError);
}

TEST(LogTools, RecoverReportsDroppedChunksAndKeptTimeRanges) {
  const std::string dir = test::scratch_dir("tools_recover_gap");
  const std::string in = dir + "/log.mcap", bad = dir + "/bad.mcap", out = dir + "/out.mcap";
  const std::uint64_t total = test::write_sample_log(in);
  McapReader r;
  r.open(in);
  const ChunkInfo c = r.chunks().at(3);
  std::vector<std::uint8_t> b = file_bytes(in);
  b[c.offset + c.length - 20] ^= 0x11;  // inside chunk 3's compressed records
  std::ofstream(bad, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  const RecoverReport rep = recover(bad, out);
  ASSERT_EQ(rep.dropped_chunks.size(), 1u);
  EXPECT_EQ(rep.dropped_chunks[0].ordinal, 3u);
  EXPECT_EQ(rep.dropped_chunks[0].offset, c.offset);
  EXPECT_EQ(rep.dropped_chunks[0].time.start_ns, 1500000000u);
  EXPECT_EQ(rep.input_messages, total);
  EXPECT_LT(rep.messages, total);
  ASSERT_EQ(rep.kept_ranges.size(), 2u);
  EXPECT_EQ(rep.kept_ranges[0].end_ns, 1495000000u);
  EXPECT_EQ(rep.kept_ranges[1].start_ns, 2000000000u);
  EXPECT_TRUE(rep.data_crc_mismatch);
  const std::string text = format_recover(rep);
  EXPECT_NE(text.find("dropped chunk 3 at offset " + std::to_string(c.offset)), std::string::npos) << text;
  EXPECT_NE(text.find("dropped " + std::to_string(total - rep.messages) + " of " + std::to_string(total)),
            std::string::npos) << text;
  EXPECT_NE(text.find("0.000000000-1.495000000 s 2.000000000-4.995000000 s"), std::string::npos) << text;
  // The output says its metadata was copied unverified.
  McapReader o;
  o.open(out);
  bool noted = false;
  for (const MetadataRecord& m : o.metadata()) noted = noted || m.name == "recover";
  EXPECT_TRUE(noted);
}

TEST(LogTools, InfoSaysWhetherTheLogIsComplete) {
  const std::string dir = test::scratch_dir("tools_info_complete");
  const std::string in = dir + "/log.mcap", cut = dir + "/cut.mcap", bad = dir + "/bad.mcap";
  test::write_sample_log(in);
  const LogInfo whole = info(in);
  EXPECT_TRUE(whole.complete);
  EXPECT_NE(format_info(whole).find("complete:    complete"), std::string::npos) << format_info(whole);
  std::vector<std::uint8_t> b = file_bytes(in);
  std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size() / 2));
  const LogInfo half = info(cut);
  EXPECT_FALSE(half.complete);
  EXPECT_NE(format_info(half).find("complete:    INCOMPLETE"), std::string::npos) << format_info(half);
  const std::string needle = "flat";
  const auto it = std::search(b.begin(), b.end(), needle.begin(), needle.end());
  ASSERT_NE(it, b.end());
  *it = 'f' ^ 0x20;
  std::ofstream(bad, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  const LogInfo damaged = info(bad);
  EXPECT_FALSE(damaged.complete);
  EXPECT_NE(format_info(damaged).find("complete:    DAMAGED"), std::string::npos) << format_info(damaged);
}

}  // namespace
}  // namespace biped::recorder
