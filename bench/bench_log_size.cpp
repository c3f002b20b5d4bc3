// bench_log_size: what the writer's options and each channel cost in a walk log. Reads the
// messages of LOG (as `biped walk` wrote it) into memory once, then writes them again to a
// temporary MCAP file through recorder::McapWriter:
//  1. with every channel, for each zstd level and chunk size given: the file size per simulated
//     second and the writer's CPU time per simulated second (encoding is not included: the
//     messages are already bytes);
//  2. at the first level and chunk size, per channel: the file without that channel (what the
//     channel adds to the log) and with that channel alone.
// Metadata and attachments are copied as they are.
//
//   bench_log_size LOG [--levels 1,3,...] [--chunks-kib 1024,...] [--chunk-ms 500,...] [--repeats 3]
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_util.h"
#include "recorder/mcap_reader.h"
#include "recorder/mcap_writer.h"
#include "base/input_error.h"

namespace {

using namespace biped;

struct LoadedLog {
  std::map<std::uint16_t, recorder::ChannelInfo> channels;
  std::map<std::uint16_t, recorder::SchemaInfo> schemas;
  std::vector<recorder::MessageRecord> messages;
  std::vector<recorder::MetadataRecord> metadata;
  std::vector<recorder::AttachmentRecord> attachments;
  double duration_s = 0.0;
};

std::vector<long> parse_list(const std::string& s) {
  std::vector<long> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stol(item));
  return out;
}

struct Written {
  long long bytes = 0;
  double cpu_s = 0.0;  ///< best of the repeats
};

// Writes `log` without the channels in `drop` (or with only `only` when not empty).
Written write_log(const LoadedLog& log, const std::string& path, int level, std::uint64_t chunk_bytes,
                  std::uint64_t chunk_ns, const std::set<std::string>& drop, const std::string& only, int repeats) {
  Written w;
  w.cpu_s = 1e300;
  for (int r = 0; r < repeats; ++r) {
    recorder::McapWriterOptions o;
    o.zstd_level = level;
    o.chunk_size_bytes = chunk_bytes;
    o.chunk_duration_ns = chunk_ns;
    const double c0 = bench::thread_cpu_s();
    recorder::McapWriter writer(o);
    writer.open(path);
    std::map<std::uint16_t, std::uint16_t> schema_map, channel_map;
    for (const auto& [id, s] : log.schemas) schema_map[id] = writer.add_schema(s.name, s.encoding, s.data);
    for (const auto& [id, c] : log.channels) {
      if (drop.count(c.topic) || (!only.empty() && c.topic != only)) continue;
      channel_map[id] = writer.add_channel(c.schema_id ? schema_map[c.schema_id] : 0, c.topic, c.message_encoding, c.metadata);
    }
    for (const recorder::MetadataRecord& m : log.metadata) writer.add_metadata(m.name, m.values);
    for (const recorder::AttachmentRecord& a : log.attachments) {
      writer.add_attachment(a.name, a.media_type, a.data, a.log_time_ns, a.create_time_ns);
    }
    for (const recorder::MessageRecord& m : log.messages) {
      const auto it = channel_map.find(m.channel_id);
      if (it == channel_map.end()) continue;
      writer.write(it->second, m.log_time_ns, m.publish_time_ns, m.data);
    }
    writer.close();
    w.cpu_s = std::min(w.cpu_s, bench::thread_cpu_s() - c0);
    w.bytes = bench::file_size_bytes(path);
  }
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  const char* const usage =
      "usage: bench_log_size LOG [--levels 1,3] [--chunks-kib 1024] [--chunk-ms 500] [--repeats 3]\n";
  std::string log_path;
  std::vector<long> levels{1}, chunks_kib{1024}, chunk_ms{500};
  int repeats = 3;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--levels") == 0 && i + 1 < argc) levels = parse_list(argv[++i]);
      else if (std::strcmp(argv[i], "--chunks-kib") == 0 && i + 1 < argc) chunks_kib = parse_list(argv[++i]);
      else if (std::strcmp(argv[i], "--chunk-ms") == 0 && i + 1 < argc) chunk_ms = parse_list(argv[++i]);
      else if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) repeats = std::atoi(argv[++i]);
      else if (argv[i][0] != '-' && log_path.empty()) log_path = argv[i];
      else {
        std::fputs(usage, stderr);
        return 2;
      }
    }
    if (log_path.empty() || levels.empty() || chunks_kib.empty() || chunk_ms.empty() || repeats < 1) {
      std::fputs(usage, stderr);
      return 2;
    }
    LoadedLog log;
    {
      recorder::McapReader reader;
      reader.open(log_path);
      log.channels = reader.channels();
      log.schemas = reader.schemas();
      log.messages = reader.read_all_messages();
      log.metadata = reader.metadata();
      log.attachments = reader.attachments();
      const recorder::McapStatistics& st = reader.statistics();
      // Ticks of 5 ms: the last message's tick included.
      log.duration_s = 1e-9 * static_cast<double>(st.message_end_ns - st.message_start_ns) + 0.005;
    }
    const std::string tmp = (std::filesystem::temp_directory_path() /
                             ("biped_bench_log_size_" + std::to_string(getpid()) + ".mcap")).string();
    std::printf("bench_log_size: %s, %.3f simulated s, %zu messages, best of %d (load average %.2f)\n",
                log_path.c_str(), log.duration_s, log.messages.size(), repeats, bench::load_average_1min());
    std::printf("\n%6s %10s %9s %12s %20s\n", "level", "chunk KiB", "chunk ms", "kB/sim s", "writer CPU ms/sim s");
    for (long level : levels) {
      for (long kib : chunks_kib) {
        for (long ms : chunk_ms) {
          const Written w = write_log(log, tmp, static_cast<int>(level), static_cast<std::uint64_t>(kib) * 1024,
                                      static_cast<std::uint64_t>(ms) * 1000000, {}, "", repeats);
          const double kb = static_cast<double>(w.bytes) / 1e3 / log.duration_s;
          std::printf("%6ld %10ld %9ld %12.1f %20.2f\n", level, kib, ms, kb, 1e3 * w.cpu_s / log.duration_s);
          std::printf("RESULT log_options level=%ld chunk_kib=%ld chunk_ms=%ld kB_per_sim_s=%.1f "
                      "writer_cpu_ms_per_sim_s=%.2f\n", level, kib, ms, kb, 1e3 * w.cpu_s / log.duration_s);
        }
      }
    }
    const int level = static_cast<int>(levels.front());
    const std::uint64_t chunk = static_cast<std::uint64_t>(chunks_kib.front()) * 1024;
    const std::uint64_t chunk_ns = static_cast<std::uint64_t>(chunk_ms.front()) * 1000000;
    const Written all = write_log(log, tmp, level, chunk, chunk_ns, {}, "", 1);
    std::printf("\nper channel at level %d, %llu KiB / %llu ms chunks (all: %.1f kB/sim s)\n", level,
                static_cast<unsigned long long>(chunk / 1024), static_cast<unsigned long long>(chunk_ns / 1000000),
                static_cast<double>(all.bytes) / 1e3 / log.duration_s);
    std::printf("%-20s %9s %14s %16s %15s\n", "channel", "messages", "raw kB/sim s", "adds kB/sim s", "alone kB/sim s");
    for (const auto& [id, c] : log.channels) {
      std::uint64_t n = 0, raw = 0;
      for (const recorder::MessageRecord& m : log.messages) {
        if (m.channel_id != id) continue;
        ++n;
        raw += m.data.size();
      }
      const Written without = write_log(log, tmp, level, chunk, chunk_ns, {c.topic}, "", 1);
      const Written alone = write_log(log, tmp, level, chunk, chunk_ns, {}, c.topic, 1);
      std::printf("%-20s %9llu %14.1f %16.1f %15.1f\n", c.topic.c_str(), static_cast<unsigned long long>(n),
                  static_cast<double>(raw) / 1e3 / log.duration_s,
                  static_cast<double>(all.bytes - without.bytes) / 1e3 / log.duration_s,
                  static_cast<double>(alone.bytes) / 1e3 / log.duration_s);
    }
    std::filesystem::remove(tmp);
  } catch (const biped::InputError& e) {
    std::fprintf(stderr, "bench_log_size: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
