#include "recorder/mcap_reader.h"

#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "recorder/mcap_format.h"
#include "base/input_error.h"
#include "base/input_file.h"

namespace biped::recorder {

using mcap::ByteReader;
using mcap::Op;

namespace {
constexpr std::uint64_t kFooterRecordSize = mcap::kRecordPrefixSize + 20;
constexpr std::uint64_t kMaxHeaderBytes = 1ull << 20;
constexpr std::uint64_t kSmallChunkBytes = 16ull << 20;

std::uint64_t le_at(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}
}  // namespace

void McapReaderOptions::validate() const {
  if (max_chunk_bytes < (1ull << 20) || max_chunk_bytes > (4ull << 30)) {
    throw InputError("McapReaderOptions.max_chunk_bytes = " + std::to_string(max_chunk_bytes) +
                     " (allowed [1 MiB, 4 GiB])");
  }
  if (!(max_compression_ratio >= 1.0 && max_compression_ratio <= 1e6)) {
    throw InputError("McapReaderOptions.max_compression_ratio = " +
                     std::to_string(max_compression_ratio) + " (allowed [1, 1e6])");
  }
}

McapReader::McapReader(McapReaderOptions options) : options_(options) { options_.validate(); }

McapReader::~McapReader() {
  if (file_) std::fclose(file_);
  if (zstd_dctx_) ZSTD_freeDCtx(static_cast<ZSTD_DCtx*>(zstd_dctx_));
}

void McapReader::read_at(std::uint64_t offset, std::size_t size, std::uint8_t* out) {
  if (offset > file_size_ || size > file_size_ - offset) {
    throw InputError(path_ + ": read of " + std::to_string(size) + " bytes at offset " +
                     std::to_string(offset) + " runs past the end of the file (" +
                     std::to_string(file_size_) + " bytes)");
  }
  if (size == 0) return;
  if (fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0 ||
      std::fread(out, 1, size, file_) != size) {
    throw InputError(path_ + ": read error at offset " + std::to_string(offset));
  }
}

std::vector<std::uint8_t> McapReader::read_vec(std::uint64_t offset, std::uint64_t size) {
  if (offset > file_size_ || size > file_size_ - offset) {
    throw InputError(path_ + ": record of " + std::to_string(size) + " bytes at offset " +
                     std::to_string(offset) + " runs past the end of the file (" +
                     std::to_string(file_size_) + " bytes)");
  }
  std::vector<std::uint8_t> v(static_cast<std::size_t>(size));
  read_at(offset, v.size(), v.data());
  return v;
}

const ChannelInfo* McapReader::find_channel(const std::string& topic) const {
  for (const auto& [id, c] : channels_) {
    if (c.topic == topic) return &c;
  }
  return nullptr;
}

const SchemaInfo* McapReader::schema_of(std::uint16_t channel_id) const {
  auto c = channels_.find(channel_id);
  if (c == channels_.end()) return nullptr;
  auto s = schemas_.find(c->second.schema_id);
  return s == schemas_.end() ? nullptr : &s->second;
}

std::string McapReader::chunk_name(const ChunkInfo& info) const {
  return path_ + ": chunk " + std::to_string(info.ordinal) + " at offset " +
         std::to_string(info.offset);
}

void McapReader::add_schema(SchemaInfo s) {
  if (s.id == 0) return;  // invalid per spec; ignored
  schemas_[s.id] = std::move(s);
}

void McapReader::add_channel(ChannelInfo c) { channels_[c.id] = std::move(c); }

namespace {
SchemaInfo parse_schema(ByteReader& r) {
  SchemaInfo s;
  s.id = r.u16();
  s.name = r.str();
  s.encoding = r.str();
  std::uint32_t n = 0;
  const std::uint8_t* p = r.bytes32(&n);
  s.data.assign(reinterpret_cast<const char*>(p), n);
  return s;
}

ChannelInfo parse_channel(ByteReader& r) {
  ChannelInfo c;
  c.id = r.u16();
  c.schema_id = r.u16();
  c.topic = r.str();
  c.message_encoding = r.str();
  c.metadata = r.str_map();
  return c;
}
}  // namespace

void McapReader::open(const std::string& path) {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  path_ = path;
  indexed_ = false;
  scan_reason_.clear();
  warnings_.clear();
  truncated_bytes_ = 0;
  profile_.clear();
  library_.clear();
  schemas_.clear();
  channels_.clear();
  chunks_.clear();
  metadata_at_.clear();
  attachments_at_.clear();
  loose_.clear();
  statistics_ = McapStatistics{};
  bad_chunk_.clear();
  bad_chunks_.clear();
  data_end_offset_ = 0;
  data_crc_stored_ = data_crc_computed_ = 0;
  data_crc_status_ = DataCrcStatus::kUnchecked;
  cursor_ready_ = false;

  // A FIFO would block fopen until a writer appears, a directory fails with an unclear error.
  require_regular_input_file(path, "MCAP log");
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw InputError("cannot open MCAP log " + path + ": " + std::strerror(errno));
  if (fseeko(file_, 0, SEEK_END) != 0) throw InputError(path + ": cannot seek");
  const off_t end = ftello(file_);
  if (end < 0) throw InputError(path + ": cannot determine the file size");
  file_size_ = static_cast<std::uint64_t>(end);

  std::uint8_t magic[mcap::kMagicSize];
  if (file_size_ < mcap::kMagicSize + mcap::kRecordPrefixSize) {
    throw InputError(path + ": not an MCAP file (only " + std::to_string(file_size_) + " bytes)");
  }
  read_at(0, mcap::kMagicSize, magic);
  if (std::memcmp(magic, mcap::kMagic, mcap::kMagicSize) != 0) {
    throw InputError(path + ": not an MCAP file (bad magic bytes at offset 0)");
  }
  std::uint8_t prefix[mcap::kRecordPrefixSize];
  read_at(mcap::kMagicSize, sizeof(prefix), prefix);
  const std::uint64_t header_len = le_at(prefix + 1, 8);
  if (prefix[0] != static_cast<std::uint8_t>(Op::kHeader)) {
    throw InputError(path + ": not an MCAP file (first record has opcode " +
                     std::to_string(prefix[0]) + ", expected the Header 0x01)");
  }
  const std::uint64_t header_start = mcap::kMagicSize + mcap::kRecordPrefixSize;
  if (header_len > kMaxHeaderBytes || header_len > file_size_ - header_start) {
    throw InputError(path + ": Header record length " + std::to_string(header_len) +
                     " exceeds the file");
  }
  {
    const std::vector<std::uint8_t> h = read_vec(header_start, header_len);
    ByteReader r(h.data(), h.size(), path + ": Header");
    profile_ = r.str();
    library_ = r.str();
  }
  const std::uint64_t header_end = header_start + header_len;
  if (!try_summary(header_end)) {
    schemas_.clear();
    channels_.clear();
    chunks_.clear();
    metadata_at_.clear();
    attachments_at_.clear();
    statistics_ = McapStatistics{};
    scan(header_end);
  }
}

bool McapReader::try_summary(std::uint64_t header_end) {
  if (file_size_ < header_end + kFooterRecordSize + mcap::kMagicSize) {
    scan_reason_ = "no footer (truncated file?)";
    return false;
  }
  std::uint8_t tail[kFooterRecordSize + mcap::kMagicSize];
  const std::uint64_t footer_offset = file_size_ - sizeof(tail);
  read_at(footer_offset, sizeof(tail), tail);
  if (std::memcmp(tail + kFooterRecordSize, mcap::kMagic, mcap::kMagicSize) != 0 ||
      tail[0] != static_cast<std::uint8_t>(Op::kFooter) || le_at(tail + 1, 8) != 20) {
    scan_reason_ = "no footer and closing magic (truncated file?)";
    return false;
  }
  const std::uint64_t summary_start = le_at(tail + 9, 8);
  const std::uint64_t summary_offset_start = le_at(tail + 17, 8);
  const std::uint32_t summary_crc = static_cast<std::uint32_t>(le_at(tail + 25, 4));
  (void)summary_offset_start;
  if (summary_start == 0) {
    scan_reason_ = "the file has no summary section";
    return false;
  }
  if (summary_start < header_end || summary_start > footer_offset) {
    scan_reason_ = "footer summary_start " + std::to_string(summary_start) + " is out of range";
    return false;
  }
  try {
    const std::vector<std::uint8_t> summary =
        read_vec(summary_start, footer_offset - summary_start);
    if (summary_crc != 0) {
      std::uint32_t crc = mcap::crc32_update(0, summary.data(), summary.size());
      crc = mcap::crc32_update(crc, tail, 25);
      if (crc != summary_crc) {
        scan_reason_ = "summary CRC mismatch";
        return false;
      }
    }
    ByteReader all(summary.data(), summary.size(), path_ + ": summary");
    bool have_stats = false;
    while (all.remaining() > 0) {
      const std::uint64_t rec_offset = summary_start + all.position();
      const std::uint8_t op = all.u8();
      std::uint64_t len = 0;
      const std::uint8_t* body = all.bytes64(&len);
      ByteReader r(body, len, path_ + ": summary record at offset " + std::to_string(rec_offset));
      switch (static_cast<Op>(op)) {
        case Op::kSchema: add_schema(parse_schema(r)); break;
        case Op::kChannel: add_channel(parse_channel(r)); break;
        case Op::kChunkIndex: {
          ChunkInfo c;
          c.ordinal = static_cast<std::uint32_t>(chunks_.size());
          c.start_ns = r.u64();
          c.end_ns = r.u64();
          c.offset = r.u64();
          c.length = r.u64();
          std::uint32_t map_len = 0;
          r.bytes32(&map_len);
          r.u64();  // message index length
          r.str();  // compression
          c.compressed_size = r.u64();
          c.uncompressed_size = r.u64();
          if (c.offset < header_end || c.offset > summary_start ||
              c.length > summary_start - c.offset || c.length < mcap::kRecordPrefixSize) {
            throw InputError(path_ + ": chunk index " + std::to_string(c.ordinal) +
                             " points outside the data section (offset " +
                             std::to_string(c.offset) + ", length " + std::to_string(c.length) +
                             ")");
          }
          chunks_.push_back(c);
          break;
        }
        case Op::kMetadataIndex: {
          Located l;
          l.offset = r.u64();
          l.length = r.u64();
          l.name = r.str();
          l.indexed = true;
          if (l.offset < header_end || l.offset > summary_start ||
              l.length > summary_start - l.offset) {
            throw InputError(path_ + ": metadata index points outside the data section");
          }
          metadata_at_.push_back(l);
          break;
        }
        case Op::kAttachmentIndex: {
          Located l;
          l.offset = r.u64();
          l.length = r.u64();
          if (l.offset < header_end || l.offset > summary_start ||
              l.length > summary_start - l.offset) {
            throw InputError(path_ + ": attachment index points outside the data section");
          }
          attachments_at_.push_back(l);
          break;
        }
        case Op::kStatistics: {
          McapStatistics& s = statistics_;
          s.message_count = r.u64();
          s.schema_count = r.u16();
          s.channel_count = r.u32();
          s.attachment_count = r.u32();
          s.metadata_count = r.u32();
          s.chunk_count = r.u32();
          s.message_start_ns = r.u64();
          s.message_end_ns = r.u64();
          std::uint32_t n = 0;
          const std::uint8_t* p = r.bytes32(&n);
          ByteReader m(p, n, path_ + ": statistics channel counts");
          while (m.remaining() > 0) {
            const std::uint16_t ch = m.u16();
            s.channel_message_counts[ch] = m.u64();
          }
          have_stats = true;
          break;
        }
        default: break;  // summary offsets and unknown records
      }
    }
    for (const auto& [id, c] : channels_) {
      if (c.schema_id != 0 && schemas_.count(c.schema_id) == 0) {
        throw InputError(path_ + ": channel " + std::to_string(id) + " refers to unknown schema " +
                         std::to_string(c.schema_id));
      }
    }
    if (!have_stats) {
      statistics_.schema_count = static_cast<std::uint32_t>(schemas_.size());
      statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
      statistics_.chunk_count = static_cast<std::uint32_t>(chunks_.size());
      statistics_.metadata_count = static_cast<std::uint32_t>(metadata_at_.size());
      statistics_.attachment_count = static_cast<std::uint32_t>(attachments_at_.size());
    }
  } catch (const InputError& e) {
    scan_reason_ = std::string("broken summary: ") + e.what();
    return false;
  }
  // The Data End record sits just before the summary (the writer puts it there).
  constexpr std::uint64_t kDataEndSize = mcap::kRecordPrefixSize + 4;
  if (summary_start >= header_end + kDataEndSize) {
    std::uint8_t de[kDataEndSize];
    read_at(summary_start - kDataEndSize, sizeof(de), de);
    if (de[0] == static_cast<std::uint8_t>(Op::kDataEnd) && le_at(de + 1, 8) == 4) {
      data_end_offset_ = summary_start - kDataEndSize;
      data_crc_stored_ = static_cast<std::uint32_t>(le_at(de + 9, 4));
    }
  }
  indexed_ = true;
  return true;
}

void McapReader::scan(std::uint64_t header_end) {
  warnings_.push_back("linear scan: " + scan_reason_);
  std::uint64_t pos = header_end;
  std::uint64_t order = 0;
  std::vector<std::uint8_t> records;
  McapStatistics& st = statistics_;
  bool have_time = false;
  const auto count_message = [&](std::uint16_t ch, std::uint64_t t) {
    ++st.message_count;
    ++st.channel_message_counts[ch];
    if (!have_time) {
      st.message_start_ns = st.message_end_ns = t;
      have_time = true;
    } else {
      st.message_start_ns = std::min(st.message_start_ns, t);
      st.message_end_ns = std::max(st.message_end_ns, t);
    }
  };
  while (true) {
    if (file_size_ - pos < mcap::kRecordPrefixSize) break;
    std::uint8_t prefix[mcap::kRecordPrefixSize];
    read_at(pos, sizeof(prefix), prefix);
    const std::uint8_t op = prefix[0];
    const std::uint64_t len = le_at(prefix + 1, 8);
    const std::uint64_t body = pos + mcap::kRecordPrefixSize;
    if (len > file_size_ - body) break;  // incomplete record: the truncated tail
    const std::uint64_t next = body + len;
    if (op == static_cast<std::uint8_t>(Op::kDataEnd) && len >= 4) {
      std::uint8_t c4[4];
      read_at(body, 4, c4);
      data_end_offset_ = pos;
      data_crc_stored_ = static_cast<std::uint32_t>(le_at(c4, 4));
    }
    if (op == static_cast<std::uint8_t>(Op::kDataEnd) ||
        op == static_cast<std::uint8_t>(Op::kFooter)) {
      pos = file_size_;
      break;
    }
    const std::string where = path_ + ": record at offset " + std::to_string(pos);
    switch (static_cast<Op>(op)) {
      case Op::kSchema:
      case Op::kChannel:
      case Op::kMessage:
      case Op::kMetadata: {
        if (len > (64ull << 20)) throw InputError(where + ": record too large");
        const std::vector<std::uint8_t> b = read_vec(body, len);
        ByteReader r(b.data(), b.size(), where);
        if (op == static_cast<std::uint8_t>(Op::kSchema)) {
          add_schema(parse_schema(r));
        } else if (op == static_cast<std::uint8_t>(Op::kChannel)) {
          add_channel(parse_channel(r));
        } else if (op == static_cast<std::uint8_t>(Op::kMetadata)) {
          r.str();
          r.str_map();
          metadata_at_.push_back({pos, next - pos});
        } else {
          LooseMessage m;
          m.record.channel_id = r.u16();
          m.record.sequence = r.u32();
          m.record.log_time_ns = r.u64();
          m.record.publish_time_ns = r.u64();
          const std::size_t n = r.remaining();
          const std::uint8_t* d = r.skip(n);
          m.record.data.assign(d, d + n);
          if (channels_.count(m.record.channel_id) == 0) {
            throw InputError(where + ": message on unknown channel " +
                             std::to_string(m.record.channel_id));
          }
          count_message(m.record.channel_id, m.record.log_time_ns);
          m.file_order = order++;
          loose_.push_back(std::move(m));
        }
        break;
      }
      case Op::kAttachment:
        attachments_at_.push_back({pos, next - pos});
        break;
      case Op::kChunk: {
        std::uint8_t head[8 + 8 + 8 + 4 + 4];
        if (len < sizeof(head)) throw InputError(where + ": chunk record too short");
        read_at(body, sizeof(head), head);
        ChunkInfo c;
        c.ordinal = static_cast<std::uint32_t>(chunks_.size());
        c.offset = pos;
        c.length = next - pos;
        c.start_ns = le_at(head, 8);
        c.end_ns = le_at(head + 8, 8);
        c.uncompressed_size = le_at(head + 16, 8);
        bool ok = true;
        try {
          load_chunk(c, &records, &c.compressed_size);
          parse_chunk_records(c, records, true, [&](const MessageView& m) {
            count_message(m.channel_id, m.log_time_ns);
          });
        } catch (const InputError& e) {
          if (!options_.skip_bad_chunks) throw;
          skip_chunk(c, e.what());
          ok = false;
        }
        chunks_.push_back(c);
        bad_chunk_.push_back(!ok);
        break;
      }
      default:
        break;  // message indexes and unknown records are skipped
    }
    pos = next;
  }
  if (pos < file_size_) {
    truncated_bytes_ = file_size_ - pos;
    warnings_.push_back(path_ + ": " + std::to_string(truncated_bytes_) +
                        " bytes at offset " + std::to_string(pos) +
                        " do not form a complete record (truncated file); ignored");
  }
  st.schema_count = static_cast<std::uint32_t>(schemas_.size());
  st.channel_count = static_cast<std::uint32_t>(channels_.size());
  st.chunk_count = static_cast<std::uint32_t>(chunks_.size());
  st.metadata_count = static_cast<std::uint32_t>(metadata_at_.size());
  st.attachment_count = static_cast<std::uint32_t>(attachments_at_.size());
  for (const auto& [id, c] : channels_) {
    if (c.schema_id != 0 && schemas_.count(c.schema_id) == 0) {
      throw InputError(path_ + ": channel " + std::to_string(id) + " refers to unknown schema " +
                       std::to_string(c.schema_id));
    }
  }
}

void McapReader::load_chunk(const ChunkInfo& info, std::vector<std::uint8_t>* out,
                            std::uint64_t* compressed_size) {
  const std::string name = chunk_name(info);
  std::uint8_t prefix[mcap::kRecordPrefixSize];
  read_at(info.offset, sizeof(prefix), prefix);
  if (prefix[0] != static_cast<std::uint8_t>(Op::kChunk) ||
      le_at(prefix + 1, 8) != info.length - mcap::kRecordPrefixSize) {
    throw InputError(name + ": no chunk record there");
  }
  // Fixed fields + the compression string (short) first, then the records.
  const std::uint64_t body = info.offset + mcap::kRecordPrefixSize;
  const std::uint64_t body_len = info.length - mcap::kRecordPrefixSize;
  std::uint8_t head[8 + 8 + 8 + 4 + 4];
  if (body_len < sizeof(head)) throw InputError(name + ": chunk record too short");
  read_at(body, sizeof(head), head);
  const std::uint64_t usize = le_at(head + 16, 8);
  const std::uint32_t crc = static_cast<std::uint32_t>(le_at(head + 24, 4));
  const std::uint64_t comp_len = le_at(head + 28, 4);
  if (comp_len > 64 || comp_len + sizeof(head) + 8 > body_len) {
    throw InputError(name + ": bad compression name length " + std::to_string(comp_len));
  }
  std::string compression(comp_len, '\0');
  read_at(body + sizeof(head), comp_len, reinterpret_cast<std::uint8_t*>(&compression[0]));
  std::uint8_t len8[8];
  read_at(body + sizeof(head) + comp_len, 8, len8);
  const std::uint64_t csize = le_at(len8, 8);
  const std::uint64_t data_at = body + sizeof(head) + comp_len + 8;
  if (csize != body + body_len - data_at) {
    throw InputError(name + ": compressed size " + std::to_string(csize) +
                     " exceeds the chunk record");
  }
  if (compressed_size) *compressed_size = csize;
  if (usize > options_.max_chunk_bytes) {
    throw InputError(name + ": uncompressed size " + std::to_string(usize) + " exceeds the limit " +
                     std::to_string(options_.max_chunk_bytes));
  }
  if (usize > kSmallChunkBytes &&
      static_cast<double>(usize) > options_.max_compression_ratio * static_cast<double>(csize)) {
    throw InputError(name + ": uncompressed size " + std::to_string(usize) +
                     " is implausible for " + std::to_string(csize) + " compressed bytes");
  }
  if (compression == "") {
    if (csize != usize) {
      throw InputError(name + ": uncompressed chunk with records size " + std::to_string(csize) +
                       " != uncompressed_size " + std::to_string(usize));
    }
    out->resize(usize);
    read_at(data_at, usize, out->data());
  } else if (compression == "zstd") {
    // The compressed bytes go to a reused buffer (csize is within the file: checked above).
    compressed_.resize(static_cast<std::size_t>(csize));
    read_at(data_at, compressed_.size(), compressed_.data());
    out->resize(usize);
    if (!zstd_dctx_) zstd_dctx_ = ZSTD_createDCtx();
    if (!zstd_dctx_) throw InputError(name + ": cannot create a zstd decompression context");
    const std::size_t got = ZSTD_decompressDCtx(static_cast<ZSTD_DCtx*>(zstd_dctx_), out->data(), out->size(),
                                                compressed_.data(), compressed_.size());
    if (ZSTD_isError(got)) {
      throw InputError(name + ": zstd decompression failed: " + ZSTD_getErrorName(got));
    }
    if (got != usize) {
      throw InputError(name + ": decompressed " + std::to_string(got) + " bytes, header says " +
                       std::to_string(usize));
    }
  } else {
    throw InputError(name + ": unsupported compression \"" + compression +
                     "\" (supported: zstd, none)");
  }
  if (crc != 0) {
    const std::uint32_t actual = mcap::crc32_update(0, out->data(), out->size());
    if (actual != crc) {
      throw InputError(name + ": CRC mismatch (records CRC-32 " + std::to_string(actual) +
                       ", chunk header says " + std::to_string(crc) + ")");
    }
  }
}

void McapReader::parse_chunk_records(const ChunkInfo& info,
                                     const std::vector<std::uint8_t>& records, bool register_defs,
                                     const std::function<void(const MessageView&)>& fn) {
  const std::string name = chunk_name(info);
  const std::string record_name = name + " record";
  ByteReader all(records.data(), records.size(), &name);
  while (all.remaining() > 0) {
    const std::uint8_t op = all.u8();
    std::uint64_t len = 0;
    const std::uint8_t* body = all.bytes64(&len);
    ByteReader r(body, len, &record_name);
    if (op == static_cast<std::uint8_t>(Op::kMessage)) {
      MessageView m;
      m.channel_id = r.u16();
      m.sequence = r.u32();
      m.log_time_ns = r.u64();
      m.publish_time_ns = r.u64();
      m.size = r.remaining();
      m.data = r.skip(m.size);
      if (channels_.count(m.channel_id) == 0) {
        throw InputError(name + ": message on unknown channel " + std::to_string(m.channel_id));
      }
      fn(m);
    } else if (op == static_cast<std::uint8_t>(Op::kSchema)) {
      SchemaInfo s = parse_schema(r);
      if (register_defs) add_schema(std::move(s));
    } else if (op == static_cast<std::uint8_t>(Op::kChannel)) {
      ChannelInfo c = parse_channel(r);
      if (register_defs) add_channel(std::move(c));
    }
  }
}

std::vector<std::uint8_t> McapReader::read_located(const Located& l, std::uint8_t opcode, const char* kind,
                                                   std::string* where) {
  *where = path_ + ": " + kind + " record at offset " + std::to_string(l.offset);
  if (l.length < mcap::kRecordPrefixSize) throw InputError(*where + ": too short");
  std::vector<std::uint8_t> b = read_vec(l.offset, l.length);
  if (b[0] != opcode || le_at(b.data() + 1, 8) != l.length - mcap::kRecordPrefixSize) {
    throw InputError(*where + ": not " + (kind[0] == 'a' ? "an " : "a ") + kind + " record");
  }
  return b;
}

void McapReader::skip_chunk(const ChunkInfo& info, const std::string& reason) {
  warnings_.push_back("skipped: " + reason);
  bad_chunks_.push_back({info, reason});
}

DataCrcStatus McapReader::check_data_crc() {
  if (data_crc_status_ != DataCrcStatus::kUnchecked) return data_crc_status_;
  if (data_end_offset_ == 0 || data_crc_stored_ == 0) {
    data_crc_status_ = DataCrcStatus::kAbsent;
    return data_crc_status_;
  }
  std::vector<std::uint8_t> block(std::min<std::uint64_t>(data_end_offset_, 1ull << 20));
  std::uint32_t crc = 0;
  for (std::uint64_t at = 0; at < data_end_offset_;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(block.size(), data_end_offset_ - at));
    read_at(at, n, block.data());
    crc = mcap::crc32_update(crc, block.data(), n);
    at += n;
  }
  data_crc_computed_ = crc;
  data_crc_status_ = crc == data_crc_stored_ ? DataCrcStatus::kOk : DataCrcStatus::kMismatch;
  if (data_crc_status_ == DataCrcStatus::kMismatch) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  ": data section CRC mismatch (Data End record at offset %llu says %08x, the bytes give %08x)",
                  static_cast<unsigned long long>(data_end_offset_), data_crc_stored_, crc);
    warnings_.push_back(path_ + buf);
  }
  return data_crc_status_;
}

void McapReader::require_data_crc() {
  if (!options_.require_data_crc || check_data_crc() != DataCrcStatus::kMismatch) return;
  // Say what the damage can be: a chunk or an attachment that fails its own CRC, else a record
  // without a CRC of its own.
  std::string found;
  std::vector<std::uint8_t> records;
  for (const ChunkInfo& c : chunks_) {
    if (c.ordinal < bad_chunk_.size() && bad_chunk_[c.ordinal]) continue;
    try {
      load_chunk(c, &records, nullptr);
    } catch (const InputError& e) {
      found = std::string("; ") + e.what();
      break;
    }
  }
  std::string names;
  for (const Located& l : metadata_at_) names += (names.empty() ? "" : ", ") + (l.name.empty() ? "?" : "'" + l.name + "'");
  char buf[160];
  std::snprintf(buf, sizeof buf, ": data section CRC mismatch (Data End record at offset %llu says %08x, the bytes give %08x)",
                static_cast<unsigned long long>(data_end_offset_), data_crc_stored_, data_crc_computed_);
  throw InputError(path_ + buf + (found.empty()
                                      ? ": a record without a CRC of its own is damaged (header, schema, channel, "
                                        "message index, or one of the metadata records " + names +
                                            "), so the metadata cannot be trusted; refused (`biped doctor` locates "
                                            "what it can)"
                                      : found + " (the metadata " + names +
                                            " cannot be verified either; `biped recover` rewrites the intact chunks)"));
}

std::vector<MetadataRecord> McapReader::metadata() {
  require_data_crc();
  std::vector<MetadataRecord> out;
  for (const Located& l : metadata_at_) {
    std::string where;
    const std::vector<std::uint8_t> b = read_located(l, static_cast<std::uint8_t>(Op::kMetadata), "metadata", &where);
    ByteReader r(b.data() + mcap::kRecordPrefixSize, b.size() - mcap::kRecordPrefixSize, where);
    MetadataRecord m;
    m.name = r.str();
    m.values = r.str_map();
    if (r.remaining() != 0) {
      throw InputError(where + " (\"" + m.name + "\"): " + std::to_string(r.remaining()) +
                       " bytes after its key/value map");
    }
    if (l.indexed && m.name != l.name) {
      throw InputError(where + ": named \"" + m.name + "\" but the metadata index says \"" + l.name + "\"");
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<AttachmentRecord> McapReader::attachments() {
  require_data_crc();
  std::vector<AttachmentRecord> out;
  for (const Located& l : attachments_at_) {
    std::string where;
    const std::vector<std::uint8_t> b = read_located(l, static_cast<std::uint8_t>(Op::kAttachment), "attachment", &where);
    ByteReader r(b.data() + mcap::kRecordPrefixSize, b.size() - mcap::kRecordPrefixSize, where);
    AttachmentRecord a;
    a.log_time_ns = r.u64();
    a.create_time_ns = r.u64();
    a.name = r.str();
    a.media_type = r.str();
    std::uint64_t n = 0;
    const std::uint8_t* d = r.bytes64(&n);
    a.data.assign(d, d + n);
    const std::size_t crc_end = mcap::kRecordPrefixSize + r.position();
    const std::uint32_t crc = r.u32();
    if (crc != 0) {
      const std::uint32_t actual = mcap::crc32_update(0, b.data() + mcap::kRecordPrefixSize,
                                                      crc_end - mcap::kRecordPrefixSize);
      if (actual != crc) throw InputError(where + " (\"" + a.name + "\"): CRC mismatch");
    }
    out.push_back(std::move(a));
  }
  return out;
}

void McapReader::rewind() {
  cursor_order_.resize(chunks_.size());
  for (std::size_t i = 0; i < cursor_order_.size(); ++i) cursor_order_[i] = i;
  std::stable_sort(cursor_order_.begin(), cursor_order_.end(), [&](std::size_t a, std::size_t b) {
    if (chunks_[a].start_ns != chunks_[b].start_ns) return chunks_[a].start_ns < chunks_[b].start_ns;
    return chunks_[a].offset < chunks_[b].offset;
  });
  loose_order_.resize(loose_.size());
  for (std::size_t i = 0; i < loose_order_.size(); ++i) loose_order_[i] = i;
  std::stable_sort(loose_order_.begin(), loose_order_.end(), [&](std::size_t a, std::size_t b) {
    return loose_[a].record.log_time_ns < loose_[b].record.log_time_ns;
  });
  cursor_chunk_ = 0;
  cursor_loose_ = 0;
  cursor_ready_ = true;
}

bool McapReader::next_batch_views(std::vector<MessageView>* batch) {
  if (!file_) throw std::logic_error("McapReader::next_batch_views: no open file");
  if (!cursor_ready_) rewind();
  batch->clear();
  const auto loose_view = [&](std::size_t i) {
    const MessageRecord& r = loose_[loose_order_[i]].record;
    MessageView v;
    v.channel_id = r.channel_id;
    v.sequence = r.sequence;
    v.log_time_ns = r.log_time_ns;
    v.publish_time_ns = r.publish_time_ns;
    v.data = r.data.data();
    v.size = r.data.size();
    return v;
  };
  if (cursor_chunk_ >= cursor_order_.size()) {
    for (; cursor_loose_ < loose_order_.size(); ++cursor_loose_) batch->push_back(loose_view(cursor_loose_));
    return !batch->empty();
  }
  // One group of chunks whose log-time ranges overlap, merged by log time (ties: file order).
  // Each chunk of the group is decompressed into its own reused buffer, which the views point
  // into until the next call.
  std::uint64_t group_end = chunks_[cursor_order_[cursor_chunk_]].end_ns;
  std::size_t j = cursor_chunk_;
  std::size_t buffers_used = 0;
  while (j < cursor_order_.size() &&
         (j == cursor_chunk_ || chunks_[cursor_order_[j]].start_ns <= group_end)) {
    const ChunkInfo& c = chunks_[cursor_order_[j]];
    group_end = std::max(group_end, c.end_ns);
    ++j;
    if (c.ordinal < bad_chunk_.size() && bad_chunk_[c.ordinal]) continue;
    if (group_records_.size() <= buffers_used) group_records_.emplace_back();
    std::vector<std::uint8_t>& records = group_records_[buffers_used];
    try {
      load_chunk(c, &records, nullptr);
    } catch (const InputError& e) {
      if (!options_.skip_bad_chunks) throw;
      skip_chunk(c, e.what());
      continue;
    }
    parse_chunk_records(c, records, false, [&](const MessageView& m) { batch->push_back(m); });
    ++buffers_used;
  }
  cursor_chunk_ = j;
  while (cursor_loose_ < loose_order_.size() &&
         loose_[loose_order_[cursor_loose_]].record.log_time_ns <= group_end) {
    batch->push_back(loose_view(cursor_loose_));
    ++cursor_loose_;
  }
  const auto by_time = [](const MessageView& a, const MessageView& b) { return a.log_time_ns < b.log_time_ns; };
  if (!std::is_sorted(batch->begin(), batch->end(), by_time)) {
    std::stable_sort(batch->begin(), batch->end(), by_time);
  }
  return true;
}

namespace {

// An owning copy of a message view.
MessageRecord to_record(const MessageView& m) {
  MessageRecord r;
  r.channel_id = m.channel_id;
  r.sequence = m.sequence;
  r.log_time_ns = m.log_time_ns;
  r.publish_time_ns = m.publish_time_ns;
  r.data.assign(m.data, m.data + m.size);
  return r;
}

}  // namespace

bool McapReader::next_batch(std::vector<MessageRecord>* batch) {
  if (!file_) throw std::logic_error("McapReader::next_batch: no open file");
  batch->clear();
  if (!next_batch_views(&views_)) return false;
  batch->reserve(views_.size());
  for (const MessageView& m : views_) batch->push_back(to_record(m));
  return true;
}

void McapReader::read_messages(const std::function<void(const MessageView&)>& fn) {
  rewind();
  std::vector<MessageView> batch;
  while (next_batch_views(&batch)) {
    for (const MessageView& v : batch) fn(v);
  }
  rewind();
}

std::vector<MessageRecord> McapReader::read_all_messages() {
  std::vector<MessageRecord> out;
  read_messages([&](const MessageView& m) { out.push_back(to_record(m)); });
  return out;
}

}  // namespace biped::recorder
