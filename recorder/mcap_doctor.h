// `biped doctor`: checks everything in an MCAP file that a reader may use, the way `mcap doctor`
// does, and says where each problem is and what it means: every record's framing, the chunks
// (compression, sizes, CRC, the records inside, message times within the chunk's range), the
// message indexes and chunk indexes against the chunks' contents, attachments (CRC), metadata,
// the data section CRC, the summary (its CRC, its schemas and channels against the data
// section's, statistics, metadata and attachment indexes, summary offsets), the footer and the
// closing magic, the time order of each channel and the tick sequence of each periodic channel
// (gaps, repeated ticks), and the metadata, attachments and channels a consumer needs.
// Reads the whole file into memory once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace biped::recorder {

/// What the file must hold besides a valid layout (what replay needs; empty: nothing).
struct DoctorOptions {
  std::vector<std::string> required_metadata;     ///< metadata record names
  std::vector<std::string> required_attachments;  ///< attachment names
  std::vector<std::string> required_topics;       ///< channels that must exist and have messages
  /// The channels written once per tick, checked for gaps and repeated ticks (their period is
  /// their most common log-time step). Empty: every channel at least periodic_fraction of whose
  /// message-to-message steps equal its most common step (for logs of unknown layout).
  std::vector<std::string> periodic_topics;
  /// See periodic_topics, [0.5, 1].
  double periodic_fraction = 0.9;
};

/// One problem, at a file offset.
struct DoctorProblem {
  std::uint64_t offset = 0;  ///< file offset of the record (or byte) concerned
  std::string what;          ///< what is wrong, e.g. "chunk 3: CRC mismatch (...)"
  std::string meaning;       ///< what it means for readers, e.g. "its messages cannot be trusted"
};

/// A missing stretch of a periodic channel.
struct DoctorGap {
  std::string topic;
  std::uint64_t period_ns = 0;
  std::uint64_t first_missing_ns = 0, last_missing_ns = 0;  ///< log times of the missing ticks
  std::uint64_t missing = 0;                                 ///< number of missing messages
};

/// What `biped doctor` found.
struct DoctorReport {
  std::string path;
  std::uint64_t file_size = 0;
  std::uint64_t records = 0;         ///< records read in the data section (chunks count as one)
  std::uint64_t chunks = 0, messages = 0, metadata = 0, attachments = 0;
  bool has_summary = false;          ///< a footer pointing to a summary section was found
  bool complete = false;             ///< data end, summary, footer and closing magic all intact
  std::vector<DoctorGap> gaps;
  std::vector<DoctorProblem> problems;  ///< in file order of discovery
  bool clean() const { return problems.empty(); }
};

/// Checks `path`. Throws biped::InputError (exit 2) when it cannot be read at all: missing, not a
/// regular file, not MCAP (bad magic). Every other defect is a problem in the report.
DoctorReport doctor(const std::string& path, const DoctorOptions& options = {});

/// "PATH: clean (...)" or one line per problem: "offset N: WHAT -- MEANING".
std::string format_doctor(const DoctorReport& report);

}  // namespace biped::recorder
