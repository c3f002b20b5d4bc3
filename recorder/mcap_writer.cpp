#include "recorder/mcap_writer.h"

#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "recorder/mcap_format.h"
#include "base/input_error.h"
#include "base/input_file.h"

namespace biped::recorder {

using mcap::ByteWriter;
using mcap::Op;

void McapWriterOptions::validate() const {
  if (chunk_size_bytes < 1024 || chunk_size_bytes > 256ull * 1024 * 1024) {
    throw InputError("McapWriterOptions.chunk_size_bytes = " + std::to_string(chunk_size_bytes) +
                     " (allowed [1024, 268435456])");
  }
  if (chunk_duration_ns < 1 || chunk_duration_ns > 3600ull * 1000000000ull) {
    throw InputError("McapWriterOptions.chunk_duration_ns = " + std::to_string(chunk_duration_ns) +
                     " (allowed [1, 3600e9])");
  }
  if (zstd_level < -7 || zstd_level > 19) {
    throw InputError("McapWriterOptions.zstd_level = " + std::to_string(zstd_level) +
                     " (allowed [-7, 19]: negative levels are zstd's fast modes)");
  }
}

McapWriter::McapWriter(McapWriterOptions options) : options_(std::move(options)) {
  options_.validate();
}

McapWriter::~McapWriter() {
  try {
    if (file_) close();
  } catch (...) {
    // Destructors must not throw; close() explicitly to see errors.
  }
  if (file_) std::fclose(file_);
  if (zstd_ctx_) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_ctx_));
}

void McapWriter::fail(const std::string& what) {
  const int e = errno;
  std::string msg = "MCAP writer " + path_ + ": " + what + " (" + std::strerror(e) + ")";
  if (e == ENOSPC || e == EFBIG || e == EDQUOT) {
    msg += ": the disk is full or a file-size limit was reached; the log is cut there, and `biped recover " + path_ +
           " OUT` keeps everything up to its last complete chunk";
  }
  if (file_) std::fclose(file_);
  file_ = nullptr;
  throw InputError(msg);
}

void McapWriter::require_open(const char* what) const {
  if (!file_) throw std::logic_error(std::string("McapWriter::") + what + ": no open file");
}

void McapWriter::open(const std::string& path) {
  if (file_) throw std::logic_error("McapWriter::open: already open (" + path_ + ")");
  path_ = path;
  require_regular_output_file(path, "MCAP log");  // a FIFO would block fopen
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) {
    throw InputError("cannot open MCAP log " + path + " for writing: " + std::strerror(errno));
  }
  offset_ = 0;
  data_crc_ = 0;
  schemas_.clear();
  channels_.clear();
  chunk_indexes_.clear();
  metadata_indexes_.clear();
  attachment_indexes_.clear();
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
  message_count_ = 0;
  start_ns_ = end_ns_ = 0;
  if (!zstd_ctx_) zstd_ctx_ = ZSTD_createCCtx();
  if (!zstd_ctx_) fail("cannot create a zstd context");

  scratch_.clear();
  ByteWriter w(&scratch_);
  w.raw(mcap::kMagic, mcap::kMagicSize);
  const std::size_t h = w.begin_record(Op::kHeader);
  w.str(options_.profile);
  w.str(options_.library);
  w.end_record(h);
  emit(scratch_, true);
  if (std::fflush(file_) != 0) fail("flush failed");
}

void McapWriter::emit(const std::vector<std::uint8_t>& bytes, bool data_section) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("write failed");
  if (data_section) data_crc_ = mcap::crc32_update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  require_open("add_schema");
  if (schemas_.size() >= 0xFFFF) throw std::logic_error("McapWriter: too many schemas");
  SchemaRec s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  scratch_.clear();
  ByteWriter w(&scratch_);
  const std::size_t r = w.begin_record(Op::kSchema);
  w.u16(s.id);
  w.str(s.name);
  w.str(s.encoding);
  w.str(s.data);
  w.end_record(r);
  emit(scratch_, true);
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  require_open("add_channel");
  if (schema_id > schemas_.size()) {
    throw std::logic_error("McapWriter::add_channel " + topic + ": unknown schema id " +
                           std::to_string(schema_id));
  }
  if (channels_.size() >= 0xFFFF) throw std::logic_error("McapWriter: too many channels");
  ChannelRec c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic,
               message_encoding, metadata, 0};
  scratch_.clear();
  ByteWriter w(&scratch_);
  const std::size_t r = w.begin_record(Op::kChannel);
  w.u16(c.id);
  w.u16(c.schema_id);
  w.str(c.topic);
  w.str(c.encoding);
  w.str_map(c.metadata);
  w.end_record(r);
  emit(scratch_, true);
  channels_.push_back(std::move(c));
  return channels_.back().id;
}

std::uint16_t McapWriter::add_channel(const MessageSpec& spec) {
  spec.validate();
  const std::uint16_t schema = add_schema(spec.schema_name, "ros1msg", spec.schema_text());
  return add_channel(schema, spec.topic, "ros1");
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  require_open("write");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::logic_error("McapWriter::write: unknown channel id " + std::to_string(channel_id));
  }
  // A message at or past the open chunk's time limit starts a new chunk, so messages of one
  // tick stay together and a chunk spans less than chunk_duration_ns of log time.
  if (chunk_has_messages_ && log_time_ns >= chunk_start_ns_ &&
      log_time_ns - chunk_start_ns_ >= options_.chunk_duration_ns) {
    flush_chunk();
  }
  ChannelRec& ch = channels_[channel_id - 1];
  const std::uint64_t offset_in_chunk = chunk_.size();
  ByteWriter w(&chunk_);
  const std::size_t r = w.begin_record(Op::kMessage);
  w.u16(channel_id);
  w.u32(static_cast<std::uint32_t>(ch.count));
  w.u64(log_time_ns);
  w.u64(publish_time_ns);
  w.raw(data, size);
  w.end_record(r);
  chunk_index_[channel_id].emplace_back(log_time_ns, offset_in_chunk);
  if (!chunk_has_messages_) {
    chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
    chunk_has_messages_ = true;
  } else {
    chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
    chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  }
  if (message_count_ == 0) {
    start_ns_ = end_ns_ = log_time_ns;
  } else {
    start_ns_ = std::min(start_ns_, log_time_ns);
    end_ns_ = std::max(end_ns_, log_time_ns);
  }
  ++ch.count;
  ++message_count_;
  if (chunk_.size() >= options_.chunk_size_bytes) {
    flush_chunk();
  }
}

void McapWriter::flush_chunk() {
  require_open("flush_chunk");
  if (chunk_.empty()) {
    if (std::fflush(file_) != 0) fail("flush failed");
    return;
  }
  auto* cctx = static_cast<ZSTD_CCtx*>(zstd_ctx_);
  compressed_.resize(ZSTD_compressBound(chunk_.size()));
  const std::size_t csize = ZSTD_compressCCtx(cctx, compressed_.data(), compressed_.size(),
                                              chunk_.data(), chunk_.size(), options_.zstd_level);
  if (ZSTD_isError(csize)) {
    throw InputError("MCAP writer " + path_ + ": zstd compression failed: " +
                     ZSTD_getErrorName(csize));
  }
  ChunkIndexRec idx{};
  idx.start_ns = chunk_has_messages_ ? chunk_start_ns_ : 0;
  idx.end_ns = chunk_has_messages_ ? chunk_end_ns_ : 0;
  idx.offset = offset_;
  idx.compressed_size = csize;
  idx.uncompressed_size = chunk_.size();

  scratch_.clear();
  ByteWriter w(&scratch_);
  const std::size_t r = w.begin_record(Op::kChunk);
  w.u64(idx.start_ns);
  w.u64(idx.end_ns);
  w.u64(chunk_.size());
  w.u32(mcap::crc32_update(0, chunk_.data(), chunk_.size()));
  w.str("zstd");
  w.u64(csize);
  w.raw(compressed_.data(), csize);
  w.end_record(r);
  idx.length = scratch_.size();
  const std::uint64_t index_start = offset_ + scratch_.size();
  for (auto& [channel, entries] : chunk_index_) {
    if (entries.empty()) continue;
    idx.index_offsets[channel] = offset_ + scratch_.size();
    const std::size_t m = w.begin_record(Op::kMessageIndex);
    w.u16(channel);
    w.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      w.u64(t);
      w.u64(off);
    }
    w.end_record(m);
    entries.clear();  // keeps capacity for the next chunk
  }
  idx.index_length = offset_ + scratch_.size() - index_start;
  emit(scratch_, true);
  if (std::fflush(file_) != 0) fail("flush failed");
  chunk_indexes_.push_back(std::move(idx));
  chunk_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::add_metadata(const std::string& name,
                              const std::map<std::string, std::string>& values) {
  require_open("add_metadata");
  scratch_.clear();
  ByteWriter w(&scratch_);
  const std::size_t r = w.begin_record(Op::kMetadata);
  w.str(name);
  w.str_map(values);
  w.end_record(r);
  metadata_indexes_.push_back({offset_, scratch_.size(), name});
  emit(scratch_, true);
  if (std::fflush(file_) != 0) fail("flush failed");
}

void McapWriter::add_attachment(const std::string& name, const std::string& media_type,
                                const std::vector<std::uint8_t>& data, std::uint64_t log_time_ns,
                                std::uint64_t create_time_ns) {
  require_open("add_attachment");
  scratch_.clear();
  ByteWriter w(&scratch_);
  const std::size_t r = w.begin_record(Op::kAttachment);
  w.u64(log_time_ns);
  w.u64(create_time_ns);
  w.str(name);
  w.str(media_type);
  w.u64(data.size());
  w.raw(data.data(), data.size());
  const std::size_t crc_from = r + mcap::kRecordPrefixSize;
  w.u32(mcap::crc32_update(0, scratch_.data() + crc_from, scratch_.size() - crc_from));
  w.end_record(r);
  attachment_indexes_.push_back(
      {offset_, scratch_.size(), log_time_ns, create_time_ns, data.size(), name, media_type});
  emit(scratch_, true);
  if (std::fflush(file_) != 0) fail("flush failed");
}

void McapWriter::close() {
  if (!file_) return;
  flush_chunk();
  scratch_.clear();
  ByteWriter w(&scratch_);
  std::size_t r = w.begin_record(Op::kDataEnd);
  w.u32(data_crc_);
  w.end_record(r);
  emit(scratch_, false);

  // Summary section, grouped by opcode; summary offsets after it.
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> summary;
  ByteWriter s(&summary);
  struct Group {
    Op op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](Op op, std::size_t from) {
    if (summary.size() > from) groups.push_back({op, summary_start + from, summary.size() - from});
  };
  std::size_t from = summary.size();
  for (const SchemaRec& sc : schemas_) {
    r = s.begin_record(Op::kSchema);
    s.u16(sc.id);
    s.str(sc.name);
    s.str(sc.encoding);
    s.str(sc.data);
    s.end_record(r);
  }
  group(Op::kSchema, from);
  from = summary.size();
  for (const ChannelRec& c : channels_) {
    r = s.begin_record(Op::kChannel);
    s.u16(c.id);
    s.u16(c.schema_id);
    s.str(c.topic);
    s.str(c.encoding);
    s.str_map(c.metadata);
    s.end_record(r);
  }
  group(Op::kChannel, from);
  from = summary.size();
  r = s.begin_record(Op::kStatistics);
  s.u64(message_count_);
  s.u16(static_cast<std::uint16_t>(schemas_.size()));
  s.u32(static_cast<std::uint32_t>(channels_.size()));
  s.u32(static_cast<std::uint32_t>(attachment_indexes_.size()));
  s.u32(static_cast<std::uint32_t>(metadata_indexes_.size()));
  s.u32(static_cast<std::uint32_t>(chunk_indexes_.size()));
  s.u64(message_count_ ? start_ns_ : 0);
  s.u64(message_count_ ? end_ns_ : 0);
  {
    const std::size_t len_pos = summary.size();
    s.u32(0);
    for (const ChannelRec& c : channels_) {
      s.u16(c.id);
      s.u64(c.count);
    }
    const std::uint32_t len = static_cast<std::uint32_t>(summary.size() - len_pos - 4);
    for (int i = 0; i < 4; ++i) summary[len_pos + i] = static_cast<std::uint8_t>(len >> (8 * i));
  }
  s.end_record(r);
  group(Op::kStatistics, from);
  from = summary.size();
  for (const ChunkIndexRec& c : chunk_indexes_) {
    r = s.begin_record(Op::kChunkIndex);
    s.u64(c.start_ns);
    s.u64(c.end_ns);
    s.u64(c.offset);
    s.u64(c.length);
    s.u32(static_cast<std::uint32_t>(c.index_offsets.size() * 10));
    for (const auto& [ch, off] : c.index_offsets) {
      s.u16(ch);
      s.u64(off);
    }
    s.u64(c.index_length);
    s.str("zstd");
    s.u64(c.compressed_size);
    s.u64(c.uncompressed_size);
    s.end_record(r);
  }
  group(Op::kChunkIndex, from);
  from = summary.size();
  for (const MetadataIndexRec& m : metadata_indexes_) {
    r = s.begin_record(Op::kMetadataIndex);
    s.u64(m.offset);
    s.u64(m.length);
    s.str(m.name);
    s.end_record(r);
  }
  group(Op::kMetadataIndex, from);
  from = summary.size();
  for (const AttachmentIndexRec& a : attachment_indexes_) {
    r = s.begin_record(Op::kAttachmentIndex);
    s.u64(a.offset);
    s.u64(a.length);
    s.u64(a.log_time);
    s.u64(a.create_time);
    s.u64(a.data_size);
    s.str(a.name);
    s.str(a.media_type);
    s.end_record(r);
  }
  group(Op::kAttachmentIndex, from);

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    r = s.begin_record(Op::kSummaryOffset);
    s.u8(static_cast<std::uint8_t>(g.op));
    s.u64(g.start);
    s.u64(g.length);
    s.end_record(r);
  }
  // Footer: the summary CRC covers the summary, the summary offsets and the footer's own
  // opcode, length, summary_start and summary_offset_start.
  s.u8(static_cast<std::uint8_t>(Op::kFooter));
  s.u64(20);
  s.u64(summary_start);
  s.u64(summary_offset_start);
  s.u32(mcap::crc32_update(0, summary.data(), summary.size()));
  s.raw(mcap::kMagic, mcap::kMagicSize);
  emit(summary, false);
  if (std::fflush(file_) != 0) fail("flush failed");
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) {
    throw InputError("MCAP writer " + path_ + ": close failed: " + std::strerror(errno));
  }
}

}  // namespace biped::recorder
