// Log tools behind the `biped info`, `biped recover`, `biped export` and `biped diff` commands.
// Each takes paths, throws biped::InputError naming the path for missing or non-MCAP files,
// and returns a plain struct plus a text formatter.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "recorder/mcap_reader.h"

namespace biped::recorder {

/// One channel in `info`.
struct ChannelSummary {
  std::uint16_t id = 0;
  std::string topic;
  std::string schema_name;
  std::string message_encoding;
  std::uint64_t message_count = 0;
};

/// What `biped info` prints.
struct LogInfo {
  std::string path;
  std::uint64_t file_size_bytes = 0;
  bool indexed = false;           ///< summary used (false: truncated/fallback scan)
  std::string scan_reason;        ///< why the scan was used
  std::vector<std::string> warnings;
  /// The file is whole: a valid summary, nothing after the last record, the data section CRC
  /// matching (or absent). `completeness` says it in one line (why not, and what to run).
  bool complete = false;
  std::string completeness;
  std::vector<ChannelSummary> channels;  ///< by channel id
  std::uint64_t message_count = 0;
  std::uint64_t start_ns = 0, end_ns = 0;  ///< log time of the first and last message
  double duration_s = 0.0;                 ///< (end - start) in seconds
  std::vector<MetadataRecord> metadata;
  std::vector<std::string> attachments;    ///< "name (media type, N bytes)"
  std::uint32_t chunk_count = 0;
  std::uint64_t compressed_bytes = 0;      ///< sum of chunk compressed sizes
  std::uint64_t uncompressed_bytes = 0;    ///< sum of chunk uncompressed sizes
  double compression_ratio = 0.0;          ///< uncompressed / compressed (0 without chunks)
};

/// Reads the summary (or scans) of `path`.
LogInfo info(const std::string& path);
/// Human-readable text of `info` (one item a line).
std::string format_info(const LogInfo& info);

/// A log-time range, ns (inclusive).
struct TimeRange {
  std::uint64_t start_ns = 0, end_ns = 0;
};

/// A chunk `recover` could not read and left out.
struct DroppedChunk {
  std::uint32_t ordinal = 0;  ///< position of the chunk in the input
  std::uint64_t offset = 0;   ///< its file offset in the input
  TimeRange time;             ///< the log time its header claims
  std::string reason;         ///< why it could not be read
};

/// What `biped recover` did.
struct RecoverReport {
  std::string in_path, out_path;
  bool input_complete = false;       ///< the input had a valid summary already
  std::uint64_t messages = 0;        ///< messages copied (kept)
  /// Messages the input's statistics claim (indexed input only; 0 when unknown).
  std::uint64_t input_messages = 0;
  std::uint32_t chunks_read = 0;     ///< intact chunks copied
  std::uint32_t chunks_skipped = 0;  ///< damaged chunks dropped
  std::vector<DroppedChunk> dropped_chunks;
  std::uint64_t metadata = 0, attachments = 0;
  std::uint64_t start_ns = 0, end_ns = 0;  ///< log-time range recovered
  /// The log time kept, split where dropped chunks left a hole (one range without holes).
  std::vector<TimeRange> kept_ranges;
  std::uint64_t bytes_dropped = 0;   ///< truncated tail that formed no complete record
  bool data_crc_mismatch = false;    ///< the input's data section CRC did not match
  std::vector<std::string> warnings;
};

/// Rewrites `in` (possibly truncated, or with damaged chunks) as a complete log `out`: schemas,
/// channels, all messages of intact chunks, metadata and attachments. The output is written to a
/// temporary file next to `out` and renamed over it at the end, so a failure leaves `out` as it
/// was. Throws biped::InputError when `in` is missing, not a regular file or not MCAP, when
/// `out` is `in` (the same file, also through links or another path), or `out` cannot be written.
RecoverReport recover(const std::string& in, const std::string& out);
/// The report: kept and dropped messages, chunks and time ranges.
std::string format_recover(const RecoverReport& report);

/// What `biped export` wrote.
struct ExportReport {
  std::vector<std::string> files;              ///< CSV paths, one per channel
  std::map<std::string, std::uint64_t> rows;   ///< topic -> data rows
  /// Channels not exported, with why (a ros1msg layout that is not flat: /tf, /scene, ...).
  std::vector<std::string> skipped;
};

/// Writes one CSV per ros1 channel into `dir` (created if missing), named after the topic
/// ("/sensors" -> sensors.csv). Columns: log_time_ns, then one per field (arrays expanded as
/// name[i]); the header row carries units, e.g. `q_rad[3] (rad)`; doubles with 17 significant
/// digits. Channels without a ros1msg schema, or whose layout is not flat (variable-length arrays
/// and nested messages: the 3D scene's /tf, /scene, /robot_description), are skipped and listed in
/// ExportReport::skipped.
ExportReport export_csv(const std::string& path, const std::string& dir);

/// One field (array element) that differs between two logs.
struct FieldDiff {
  std::string field;            ///< e.g. "q_rad[3]", or "log_time_ns"
  double max_abs_diff = 0.0;    ///< largest |a - b| (inf when one side is NaN or text differs)
  std::uint64_t first_diff_ns = 0;  ///< log time (of A) of the first differing message
  std::uint64_t first_index = 0;    ///< index of that message on the channel
  std::string first_a, first_b;     ///< values at the first difference
};

/// Comparison of one topic.
struct ChannelDiff {
  std::string topic;
  std::uint64_t count_a = 0, count_b = 0;
  bool identical = true;
  std::vector<FieldDiff> fields;   ///< differing fields only, in schema order
  std::vector<std::string> notes;  ///< missing channel, schema change, count mismatch
};

/// What `biped diff` reports.
struct DiffReport {
  bool identical = true;
  std::vector<ChannelDiff> channels;  ///< by topic name
};

/// Compares two logs message by message per topic (the n-th message of a topic in A against
/// the n-th in B), field by field and bit for bit. Reads both logs chunk group by chunk group.
DiffReport diff(const std::string& a, const std::string& b);
std::string format_diff(const DiffReport& report);

}  // namespace biped::recorder
