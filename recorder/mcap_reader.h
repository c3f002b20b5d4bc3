// MCAP reader: indexed reading through the summary (footer -> summary -> chunk indexes), with a
// fallback linear scan of the complete records when the footer or summary is missing or broken
// (a truncated file). Every length is checked against the file size before anything is
// allocated; corrupt input raises biped::InputError, never a crash or an unbounded allocation.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace biped::recorder {

/// A Schema record.
struct SchemaInfo {
  std::uint16_t id = 0;
  std::string name;      ///< e.g. "biped/SensorFrame"
  std::string encoding;  ///< e.g. "ros1msg"
  std::string data;      ///< schema text
};

/// A Channel record.
struct ChannelInfo {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  ///< 0 = no schema
  std::string topic;
  std::string message_encoding;  ///< e.g. "ros1"
  std::map<std::string, std::string> metadata;
};

/// One message, valid only during the callback that receives it.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;      ///< log time, ns (simulated time in biped logs)
  std::uint64_t publish_time_ns = 0;  ///< publish time, ns
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// One message with its own copy of the bytes.
struct MessageRecord {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

/// A Metadata record.
struct MetadataRecord {
  std::string name;
  std::map<std::string, std::string> values;
};

/// An Attachment record.
struct AttachmentRecord {
  std::string name;
  std::string media_type;
  std::uint64_t log_time_ns = 0;
  std::uint64_t create_time_ns = 0;
  std::vector<std::uint8_t> data;
};

/// File statistics (from the Statistics record, or counted by the fallback scan).
struct McapStatistics {
  std::uint64_t message_count = 0;
  std::uint32_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_ns = 0;  ///< earliest log time (0 without messages)
  std::uint64_t message_end_ns = 0;    ///< latest log time (0 without messages)
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

/// Where a chunk is and what it holds (from its chunk index or its header).
struct ChunkInfo {
  std::uint32_t ordinal = 0;       ///< 0-based position of the chunk in the file
  std::uint64_t offset = 0;        ///< file offset of the chunk record
  std::uint64_t length = 0;        ///< record length including the 9-byte prefix
  std::uint64_t start_ns = 0;      ///< earliest message log time
  std::uint64_t end_ns = 0;        ///< latest message log time
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

/// Reader options and safety limits.
struct McapReaderOptions {
  /// Largest accepted uncompressed chunk, bytes [1 MiB, 4 GiB].
  std::uint64_t max_chunk_bytes = 1ull << 30;
  /// Largest accepted uncompressed/compressed size ratio of a chunk above 16 MiB [1, 1e6].
  double max_compression_ratio = 1000.0;
  /// When true a chunk that fails (CRC, decompression, bad records) is skipped and reported in
  /// warnings() instead of raising an error (used by recover()).
  bool skip_bad_chunks = false;
  /// When true (the default) metadata() and attachments() first check the data section's CRC
  /// (the Data End record's, when present and non-zero) and throw biped::InputError when it
  /// does not match, naming what the damage can be (a chunk failing its own CRC, or a record
  /// without a CRC of its own: metadata, schema, channel, message index). When false the
  /// mismatch is only reported by check_data_crc() and warnings() (info, doctor, recover).
  bool require_data_crc = true;

  /// Throws biped::InputError naming the field, value and allowed range.
  void validate() const;
};

/// The data section's CRC (Data End record) against its bytes.
enum class DataCrcStatus {
  kUnchecked,  ///< not computed yet
  kAbsent,     ///< no Data End record reached (truncated file) or its CRC is 0 (not written)
  kOk,         ///< matches
  kMismatch,   ///< differs: some byte of the data section changed
};

/// A chunk that could not be read (CRC, decompression, records), with why.
struct BadChunk {
  ChunkInfo chunk;      ///< where it is and the log time range its header claims
  std::string reason;   ///< the reader's error message
};

/// Reads one MCAP file.
class McapReader {
 public:
  explicit McapReader(McapReaderOptions options = {});
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  /// Opens `path`, reads the header and the summary (or scans the file when the summary is
  /// missing or broken). Throws biped::InputError naming the path for a missing file, a file
  /// that is not MCAP, or a structural error.
  void open(const std::string& path);

  /// True when the summary section was used; false after a fallback scan.
  bool indexed() const { return indexed_; }
  /// Why the fallback scan was used (empty when indexed), e.g. "no footer (truncated file?)".
  const std::string& scan_reason() const { return scan_reason_; }
  /// Problems found and tolerated (a truncated tail, skipped chunks), in file order.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Bytes at the end of the file not covered by complete records (0 for a complete file).
  std::uint64_t truncated_bytes() const { return truncated_bytes_; }
  /// Computes (once) the data section's CRC and compares it with the Data End record's.
  DataCrcStatus check_data_crc();
  /// File offset of the Data End record (0 when none was found).
  std::uint64_t data_end_offset() const { return data_end_offset_; }
  /// The Data End record's CRC and the one computed by check_data_crc().
  std::uint32_t data_crc_stored() const { return data_crc_stored_; }
  std::uint32_t data_crc_computed() const { return data_crc_computed_; }
  /// Chunks skipped (skip_bad_chunks) so far: during the scan, or while reading messages.
  const std::vector<BadChunk>& bad_chunks() const { return bad_chunks_; }

  const std::string& path() const { return path_; }
  std::uint64_t file_size() const { return file_size_; }
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  /// Schemas and channels by id.
  const std::map<std::uint16_t, SchemaInfo>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, ChannelInfo>& channels() const { return channels_; }
  /// The channel on `topic`, or nullptr.
  const ChannelInfo* find_channel(const std::string& topic) const;
  /// The schema of channel `channel_id`, or nullptr.
  const SchemaInfo* schema_of(std::uint16_t channel_id) const;
  const std::vector<ChunkInfo>& chunks() const { return chunks_; }
  const McapStatistics& statistics() const { return statistics_; }

  /// All metadata records, in file order.
  std::vector<MetadataRecord> metadata();
  /// All attachments, in file order (their CRC is checked when non-zero).
  std::vector<AttachmentRecord> attachments();

  /// Calls `fn` for every message in log-time order (ties keep file order, so each channel's
  /// order is stable). Chunk CRCs are checked; a mismatch throws biped::InputError naming the
  /// chunk ordinal and file offset (or is skipped with a warning when skip_bad_chunks).
  /// Memory: one group of time-overlapping chunks at a time.
  void read_messages(const std::function<void(const MessageView&)>& fn);
  /// Pull-style iteration in the same order as read_messages(): fills `batch` with the next
  /// group of messages (one group of time-overlapping chunks); returns false at the end.
  bool next_batch(std::vector<MessageRecord>* batch);
  /// next_batch() without copying the messages: the views point into the reader's buffers and
  /// stay valid until the next call of next_batch_views(), next_batch(), rewind() or
  /// read_messages() (no allocation once the buffers have grown).
  bool next_batch_views(std::vector<MessageView>* batch);
  /// Restarts next_batch() from the first message.
  void rewind();
  /// read_messages() collected into records (the whole log in memory: for small logs/tests).
  std::vector<MessageRecord> read_all_messages();

 private:
  struct LooseMessage {
    MessageRecord record;
    std::uint64_t file_order;
  };
  struct Located {
    std::uint64_t offset, length;
    std::string name;  ///< the metadata index's name (empty when scanned)
    bool indexed = false;
  };

  void read_at(std::uint64_t offset, std::size_t size, std::uint8_t* out);
  std::vector<std::uint8_t> read_vec(std::uint64_t offset, std::uint64_t size);
  /// Reads an indexed record and checks its opcode and length; `where` names it for errors.
  std::vector<std::uint8_t> read_located(const Located& l, std::uint8_t opcode, const char* kind, std::string* where);
  bool try_summary(std::uint64_t header_end);
  void scan(std::uint64_t header_end);
  /// Decompresses the chunk record at `info` into `out`, checking sizes and CRC.
  void load_chunk(const ChunkInfo& info, std::vector<std::uint8_t>* out,
                  std::uint64_t* compressed_size);
  /// Parses the records of an uncompressed chunk; calls fn per message.
  void parse_chunk_records(const ChunkInfo& info, const std::vector<std::uint8_t>& records,
                           bool register_defs,
                           const std::function<void(const MessageView&)>& fn);
  void add_schema(SchemaInfo s);
  void add_channel(ChannelInfo c);
  std::string chunk_name(const ChunkInfo& info) const;
  /// Throws when require_data_crc and the data section's CRC does not match.
  void require_data_crc();
  void skip_chunk(const ChunkInfo& info, const std::string& reason);

  McapReaderOptions options_;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t file_size_ = 0;
  bool indexed_ = false;
  std::string scan_reason_;
  std::vector<std::string> warnings_;
  std::uint64_t truncated_bytes_ = 0;
  std::string profile_, library_;
  std::map<std::uint16_t, SchemaInfo> schemas_;
  std::map<std::uint16_t, ChannelInfo> channels_;
  std::vector<ChunkInfo> chunks_;
  std::vector<Located> metadata_at_;
  std::vector<Located> attachments_at_;
  std::vector<LooseMessage> loose_;
  McapStatistics statistics_;
  std::vector<bool> bad_chunk_;  ///< chunks found bad during the scan (skipped)
  std::vector<BadChunk> bad_chunks_;
  std::uint64_t data_end_offset_ = 0;
  std::uint32_t data_crc_stored_ = 0, data_crc_computed_ = 0;
  DataCrcStatus data_crc_status_ = DataCrcStatus::kUnchecked;
  // next_batch() cursor.
  bool cursor_ready_ = false;
  std::vector<std::size_t> cursor_order_, loose_order_;
  std::size_t cursor_chunk_ = 0, cursor_loose_ = 0;
  std::vector<std::vector<std::uint8_t>> group_records_;  ///< decompressed chunks of the group
  std::vector<MessageView> views_;                         ///< next_batch()'s views
  std::vector<std::uint8_t> compressed_;                   ///< compressed bytes of one chunk
  void* zstd_dctx_ = nullptr;                              ///< ZSTD_DCtx, made on first use
};

}  // namespace biped::recorder
