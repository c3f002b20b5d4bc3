// Low-level pieces of the MCAP container format (https://mcap.dev/spec): magic, record
// opcodes, CRC-32, and little-endian record field encoding/decoding with bounds checks.
// Shared by the writer and the reader; not needed by users of the recorder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace biped::recorder::mcap {

/// The 8 magic bytes that open and close every MCAP file (major version '0').
extern const std::uint8_t kMagic[8];
constexpr std::size_t kMagicSize = 8;
/// Size of a record's prefix: 1 byte opcode + uint64 content length.
constexpr std::size_t kRecordPrefixSize = 9;

/// Record opcodes of MCAP version 0.
enum class Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32), computed
/// incrementally: crc = crc32_update(crc, ...) starting from 0.
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t size);

/// Appends little-endian MCAP fields to a byte vector.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>* out) : out_(out) {}
  void u8(std::uint8_t v) { out_->push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(const void* data, std::size_t size);
  /// uint32 length + bytes.
  void str(const std::string& s);
  /// Map<string,string>: uint32 byte length + key/value strings (in key order).
  void str_map(const std::map<std::string, std::string>& m);
  /// Starts a record: opcode + placeholder length; returns the position to pass to end_record.
  std::size_t begin_record(Op op);
  /// Patches the content length of the record started at `start`.
  void end_record(std::size_t start);
  std::vector<std::uint8_t>& bytes() { return *out_; }

 private:
  void le(std::uint64_t v, int n);
  std::vector<std::uint8_t>* out_;
};

/// Reads little-endian MCAP fields from a byte range; every read is checked against the end
/// and throws biped::InputError (with `context` in the message) when it would run past it.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, std::string context)
      : data_(data), size_(size), context_(std::move(context)) {}
  /// The same without copying the context: `*context` must outlive the reader (for readers
  /// made per record in a loop).
  ByteReader(const std::uint8_t* data, std::size_t size, const std::string* context)
      : data_(data), size_(size), context_ref_(context) {}
  std::uint8_t u8();
  std::uint16_t u16();
  std::uint32_t u32();
  std::uint64_t u64();
  std::string str();
  /// uint32 length-prefixed bytes, returned as a pointer into the range.
  const std::uint8_t* bytes32(std::uint32_t* size);
  /// uint64 length-prefixed bytes, returned as a pointer into the range.
  const std::uint8_t* bytes64(std::uint64_t* size);
  std::map<std::string, std::string> str_map();
  /// Skips n bytes (checked).
  const std::uint8_t* skip(std::uint64_t n);
  std::size_t remaining() const { return size_ - pos_; }
  std::size_t position() const { return pos_; }

 private:
  void need(std::uint64_t n) const;
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string context_;
  const std::string* context_ref_ = nullptr;  ///< used instead of context_ when set
};

}  // namespace biped::recorder::mcap
