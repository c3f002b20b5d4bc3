// Streaming MCAP writer: zstd-compressed chunks written and flushed while recording, a message
// index after each chunk, and a summary section (schemas, channels, chunk indexes, statistics,
// metadata and attachment indexes, summary offsets) written by close(). Memory stays bounded
// whatever the log length: only the open chunk and one small index entry per closed chunk,
// metadata record and attachment are kept.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "recorder/message.h"

namespace biped::recorder {

/// Writer options.
struct McapWriterOptions {
  /// Close the open chunk once its uncompressed records reach this many bytes [1 KiB, 256 MiB].
  std::uint64_t chunk_size_bytes = 1024 * 1024;
  /// A message whose log time is this far (ns) past the open chunk's first message closes and
  /// flushes the chunk first [1, 3600 s]: a chunk spans less than this much log time, which
  /// bounds what a killed process loses.
  std::uint64_t chunk_duration_ns = 500000000;
  /// zstd compression level [-7, 19] (negative: zstd's fast modes).
  int zstd_level = 3;
  /// Written to the Header record.
  std::string profile;
  std::string library = "biped-recorder 0.1";

  /// Throws biped::InputError naming the field, value and allowed range.
  void validate() const;
};

/// Writes one MCAP file. Not copyable. Any I/O failure throws biped::InputError naming the path.
class McapWriter {
 public:
  explicit McapWriter(McapWriterOptions options = {});
  ~McapWriter();  ///< closes the file if still open (errors are swallowed; call close() to see them)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Creates/truncates `path` and writes magic + header. Throws biped::InputError naming the
  /// path when it cannot be opened.
  void open(const std::string& path);
  bool is_open() const { return file_ != nullptr; }

  /// Registers a schema (written at once to the data section); returns its id (1, 2, ...).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  /// Registers a channel on `schema_id` (0 = no schema); returns its id (1, 2, ...).
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  /// Registers spec's schema ("ros1msg", spec.schema_text()) and a "ros1" channel on spec.topic;
  /// returns the channel id.
  std::uint16_t add_channel(const MessageSpec& spec);

  /// Appends one message (log/publish time in ns). The sequence number is the per-channel count.
  /// Closes and flushes the chunk when it reaches the size or duration limit.
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             const std::uint8_t* data, std::size_t size);
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             const std::vector<std::uint8_t>& data) {
    write(channel_id, log_time_ns, publish_time_ns, data.data(), data.size());
  }

  /// Writes a Metadata record (outside chunks) at once and flushes.
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& values);
  /// Writes an Attachment record (outside chunks, with CRC) at once and flushes.
  void add_attachment(const std::string& name, const std::string& media_type,
                      const std::vector<std::uint8_t>& data, std::uint64_t log_time_ns,
                      std::uint64_t create_time_ns = 0);

  /// Closes the open chunk (if any), writes it and its message indexes, and flushes the file.
  void flush_chunk();
  /// Flushes, writes data end, summary, footer and closing magic, and closes the file.
  void close();

  /// Messages written so far.
  std::uint64_t message_count() const { return message_count_; }
  /// Chunks written so far.
  std::uint32_t chunk_count() const { return static_cast<std::uint32_t>(chunk_indexes_.size()); }

 private:
  struct SchemaRec {
    std::uint16_t id;
    std::string name, encoding, data;
  };
  struct ChannelRec {
    std::uint16_t id, schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
    std::uint64_t count = 0;
  };
  struct ChunkIndexRec {
    std::uint64_t start_ns, end_ns, offset, length;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length, compressed_size, uncompressed_size;
  };
  struct MetadataIndexRec {
    std::uint64_t offset, length;
    std::string name;
  };
  struct AttachmentIndexRec {
    std::uint64_t offset, length, log_time, create_time, data_size;
    std::string name, media_type;
  };

  void emit(const std::vector<std::uint8_t>& bytes, bool data_section);
  void require_open(const char* what) const;
  void fail(const std::string& what);

  McapWriterOptions options_;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;

  std::vector<SchemaRec> schemas_;
  std::vector<ChannelRec> channels_;
  std::vector<ChunkIndexRec> chunk_indexes_;
  std::vector<MetadataIndexRec> metadata_indexes_;
  std::vector<AttachmentIndexRec> attachment_indexes_;

  // The open chunk.
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  bool chunk_has_messages_ = false;

  std::vector<std::uint8_t> scratch_;
  std::vector<std::uint8_t> compressed_;
  void* zstd_ctx_ = nullptr;

  std::uint64_t message_count_ = 0;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;
};

}  // namespace biped::recorder
