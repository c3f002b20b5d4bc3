#include "recorder/mcap_doctor.h"

#include <zstd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "recorder/mcap_format.h"
#include "base/input_error.h"
#include "base/input_file.h"

namespace biped::recorder {
namespace {

using mcap::ByteReader;
using mcap::Op;

constexpr std::uint64_t kFooterSize = mcap::kRecordPrefixSize + 20;
constexpr std::uint64_t kMaxChunkBytes = 1ull << 30;

std::uint64_t le(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

std::string hex32(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "%08x", v);
  return b;
}

std::string secs(std::uint64_t ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", static_cast<double>(ns) * 1e-9);
  return b;
}

const char* op_name(std::uint8_t op) {
  switch (static_cast<Op>(op)) {
    case Op::kHeader: return "Header";
    case Op::kFooter: return "Footer";
    case Op::kSchema: return "Schema";
    case Op::kChannel: return "Channel";
    case Op::kMessage: return "Message";
    case Op::kChunk: return "Chunk";
    case Op::kMessageIndex: return "Message Index";
    case Op::kChunkIndex: return "Chunk Index";
    case Op::kAttachment: return "Attachment";
    case Op::kAttachmentIndex: return "Attachment Index";
    case Op::kStatistics: return "Statistics";
    case Op::kMetadata: return "Metadata";
    case Op::kMetadataIndex: return "Metadata Index";
    case Op::kSummaryOffset: return "Summary Offset";
    case Op::kDataEnd: return "Data End";
  }
  return "unknown";
}

struct Schema {
  std::string name, encoding, data;
  bool operator==(const Schema& o) const { return name == o.name && encoding == o.encoding && data == o.data; }
};
struct Channel {
  std::uint16_t schema_id = 0;
  std::string topic, encoding;
  std::map<std::string, std::string> metadata;
  bool operator==(const Channel& o) const {
    return schema_id == o.schema_id && topic == o.topic && encoding == o.encoding && metadata == o.metadata;
  }
};
struct ChunkSeen {
  std::uint32_t ordinal = 0;
  std::uint64_t offset = 0, length = 0, start_ns = 0, end_ns = 0, csize = 0, usize = 0;
  std::string compression;
  bool readable = false;
  // Per channel: (log time, offset in the uncompressed records) of each message.
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> messages;
  std::map<std::uint16_t, std::uint64_t> index_offsets;  // message index records that follow it
  std::uint64_t index_start = 0, index_end = 0;
  bool has_index = false;
};
struct Located {
  std::uint64_t offset = 0, length = 0;
  std::string name, media_type;
  std::uint64_t log_time = 0, create_time = 0, data_size = 0;
};
struct Msg {
  std::uint64_t log_time_ns = 0, offset = 0;  // offset: of the chunk (or the loose message record)
};

class Doctor {
 public:
  Doctor(const std::string& path, const DoctorOptions& o) : o_(o) { rep_.path = path; }

  DoctorReport run() {
    const std::string& path = rep_.path;
    require_regular_input_file(path, "MCAP log");
    {
      std::ifstream in(path, std::ios::binary);
      if (!in) throw InputError(path + ": cannot open MCAP log");
      b_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    rep_.file_size = b_.size();
    if (b_.size() < mcap::kMagicSize || std::memcmp(b_.data(), mcap::kMagic, mcap::kMagicSize) != 0) {
      throw InputError(path + ": not an MCAP file (bad magic bytes at offset 0)");
    }
    const std::uint64_t data_end = data_section();
    if (data_end > 0) summary(data_end);
    sequences();
    requirements();
    return rep_;
  }

 private:
  void problem(std::uint64_t offset, const std::string& what, const std::string& meaning) {
    rep_.problems.push_back({offset, what, meaning});
  }

  // Walks the data section's records; returns the offset just past the Data End record (0 when
  // it was not reached).
  std::uint64_t data_section() {
    const std::uint64_t n = b_.size();
    std::uint64_t pos = mcap::kMagicSize;
    bool first = true;
    ChunkSeen* last_chunk = nullptr;
    std::uint8_t prev_op = 0;
    while (true) {
      if (n - pos < mcap::kRecordPrefixSize) {
        problem(pos, "the file ends after " + std::to_string(n - pos) + " bytes without a Data End record",
                "truncated (killed recording?): no summary; readers fall back to a scan, `biped recover` rebuilds it");
        return 0;
      }
      const std::uint8_t op = b_[pos];
      const std::uint64_t len = le((b_.data() + (pos + 1)), 8);
      const std::uint64_t body = pos + mcap::kRecordPrefixSize;
      if (len > n - body) {
        problem(pos, std::string(op_name(op)) + " record (opcode 0x" + hex32(op).substr(6) + ") of length " +
                         std::to_string(len) + " runs past the end of the file",
                "truncated or a damaged record length: what follows cannot be found; `biped recover` keeps what "
                "precedes");
        return 0;
      }
      ++rep_.records;
      const std::string where = std::string(op_name(op)) + " record";
      if (first && op != static_cast<std::uint8_t>(Op::kHeader)) {
        problem(pos, "the first record is " + where + " (opcode " + std::to_string(op) + "), not the Header",
                "not a valid MCAP file: readers refuse it");
      }
      try {
        ByteReader r((b_.data() + (body)), static_cast<std::size_t>(len), where + " at offset " + std::to_string(pos));
        switch (static_cast<Op>(op)) {
          case Op::kHeader:
            if (!first) problem(pos, "a second Header record", "damaged record: readers may stop here");
            r.str();
            r.str();
            exact(r, pos, where);
            break;
          case Op::kSchema: schema(r, pos, false); break;
          case Op::kChannel: channel(r, pos, false); break;
          case Op::kMessage: {
            const std::uint16_t ch = r.u16();
            r.u32();
            const std::uint64_t t = r.u64();
            r.u64();
            if (channels_.count(ch) == 0) {
              problem(pos, "message on unknown channel " + std::to_string(ch), "readers refuse it");
            }
            msgs_[ch].push_back({t, pos});
            ++rep_.messages;
            break;
          }
          case Op::kChunk:
            chunks_.emplace_back();
            chunk(r, pos, len, chunks_.back());
            last_chunk = &chunks_.back();
            break;
          case Op::kMessageIndex:
            if (last_chunk == nullptr || (prev_op != static_cast<std::uint8_t>(Op::kChunk) &&
                                          prev_op != static_cast<std::uint8_t>(Op::kMessageIndex))) {
              problem(pos, "a Message Index record that does not follow a chunk",
                      "indexed readers (Foxglove) may read the wrong messages");
            } else {
              message_index(r, pos, len, *last_chunk);
            }
            break;
          case Op::kAttachment: attachment(r, pos, len); break;
          case Op::kMetadata: {
            Located l;
            l.offset = pos;
            l.length = len + mcap::kRecordPrefixSize;
            l.name = r.str();
            r.str_map();
            exact(r, pos, where + " '" + l.name + "'");
            metadata_[pos] = l;
            ++rep_.metadata;
            break;
          }
          case Op::kDataEnd: {
            const std::uint32_t stored = r.u32();
            exact(r, pos, where);
            const std::uint32_t actual = mcap::crc32_update(0, b_.data(), static_cast<std::size_t>(pos));
            if (stored == 0) {
              problem(pos, "the data section CRC is 0 (not written)",
                      "metadata and schemas cannot be verified (biped's writer always writes it)");
            } else if (stored != actual) {
              problem(pos, "data section CRC mismatch (Data End says " + hex32(stored) + ", the bytes give " +
                               hex32(actual) + ")",
                      "some byte before offset " + std::to_string(pos) +
                          " changed; replay refuses the log; the problems above say where when a record's own check "
                          "caught it");
            }
            return body + len;
          }
          default:
            problem(pos, "unexpected " + where + " (opcode " + std::to_string(op) + ") in the data section",
                    "a damaged opcode: readers skip or misread it");
            break;
        }
      } catch (const InputError& e) {
        problem(pos, e.what(), "a damaged record: readers refuse or misread it");
      }
      first = false;
      prev_op = op;
      pos = body + len;
    }
  }

  void exact(ByteReader& r, std::uint64_t pos, const std::string& where) {
    if (r.remaining() != 0) {
      problem(pos, where + ": " + std::to_string(r.remaining()) + " bytes after its last field",
              "a damaged record length or field");
    }
  }

  void schema(ByteReader& r, std::uint64_t pos, bool in_summary) {
    const std::uint16_t id = r.u16();
    Schema s;
    s.name = r.str();
    s.encoding = r.str();
    std::uint32_t n = 0;
    const std::uint8_t* p = r.bytes32(&n);
    s.data.assign(reinterpret_cast<const char*>(p), n);
    exact(r, pos, "Schema record " + std::to_string(id));
    auto& m = in_summary ? summary_schemas_ : schemas_;
    const auto it = m.find(id);
    if (it != m.end() && !(it->second == s)) {
      problem(pos, "schema " + std::to_string(id) + " defined twice, differently", "readers decode with either");
    }
    m[id] = s;
  }

  void channel(ByteReader& r, std::uint64_t pos, bool in_summary) {
    const std::uint16_t id = r.u16();
    Channel c;
    c.schema_id = r.u16();
    c.topic = r.str();
    c.encoding = r.str();
    c.metadata = r.str_map();
    exact(r, pos, "Channel record " + std::to_string(id));
    auto& m = in_summary ? summary_channels_ : channels_;
    const auto it = m.find(id);
    if (it != m.end() && !(it->second == c)) {
      problem(pos, "channel " + std::to_string(id) + " defined twice, differently", "readers use either");
    }
    if (c.schema_id != 0 && (in_summary ? summary_schemas_ : schemas_).count(c.schema_id) == 0) {
      problem(pos, "channel " + std::to_string(id) + " (" + c.topic + ") refers to unknown schema " +
                       std::to_string(c.schema_id),
              "its messages cannot be decoded");
    }
    m[id] = c;
  }

  void chunk(ByteReader& r, std::uint64_t pos, std::uint64_t len, ChunkSeen& c) {
    c.ordinal = static_cast<std::uint32_t>(chunks_.size() - 1);
    c.offset = pos;
    c.length = len + mcap::kRecordPrefixSize;
    ++rep_.chunks;
    const std::string name = "chunk " + std::to_string(c.ordinal);
    c.start_ns = r.u64();
    c.end_ns = r.u64();
    c.usize = r.u64();
    const std::uint32_t crc = r.u32();
    c.compression = r.str();
    const std::uint8_t* data = r.bytes64(&c.csize);
    exact(r, pos, name);
    std::vector<std::uint8_t> records;
    if (c.usize > kMaxChunkBytes || (c.usize > (16ull << 20) && c.usize / 1000 > c.csize)) {
      problem(pos, name + ": uncompressed size " + std::to_string(c.usize) + " is implausible",
              "its messages are lost to readers; `biped recover` drops the chunk");
      return;
    }
    if (c.compression.empty()) {
      if (c.csize != c.usize) {
        problem(pos, name + ": uncompressed chunk of " + std::to_string(c.csize) + " bytes, header says " +
                         std::to_string(c.usize),
                "its messages are lost to readers; `biped recover` drops the chunk");
        return;
      }
      records.assign(data, data + c.csize);
    } else if (c.compression == "zstd") {
      records.resize(static_cast<std::size_t>(c.usize));
      const std::size_t got = ZSTD_decompress(records.data(), records.size(), data, static_cast<std::size_t>(c.csize));
      if (ZSTD_isError(got) || got != c.usize) {
        problem(pos, name + ": zstd decompression failed" +
                         (ZSTD_isError(got) ? std::string(" (") + ZSTD_getErrorName(got) + ")"
                                            : " (" + std::to_string(got) + " bytes, header says " +
                                                  std::to_string(c.usize) + ")"),
                "its messages (log time " + secs(c.start_ns) + "-" + secs(c.end_ns) +
                    " s by its header) are lost to readers; `biped recover` drops the chunk");
        return;
      }
    } else {
      problem(pos, name + ": unknown compression \"" + c.compression + "\"",
              "its messages are lost to readers; `biped recover` drops the chunk");
      return;
    }
    if (crc != 0 && mcap::crc32_update(0, records.data(), records.size()) != crc) {
      problem(pos, name + ": CRC mismatch (header says " + hex32(crc) + ", the records give " +
                       hex32(mcap::crc32_update(0, records.data(), records.size())) + ")",
              "its messages (log time " + secs(c.start_ns) + "-" + secs(c.end_ns) +
                  " s by its header) are refused by readers; `biped recover` drops the chunk");
      return;
    }
    if (crc == 0) problem(pos, name + ": no CRC (0)", "its messages cannot be verified");
    ByteReader all(records.data(), records.size(), name + " records");
    std::uint64_t lo = ~0ull, hi = 0;
    bool any = false;
    while (all.remaining() > 0) {
      const std::uint64_t at = all.position();
      const std::uint8_t op = all.u8();
      std::uint64_t n = 0;
      const std::uint8_t* p = all.bytes64(&n);
      ByteReader rr(p, static_cast<std::size_t>(n), name + " record at " + std::to_string(at));
      if (op == static_cast<std::uint8_t>(Op::kMessage)) {
        const std::uint16_t ch = rr.u16();
        rr.u32();
        const std::uint64_t t = rr.u64();
        rr.u64();
        if (channels_.count(ch) == 0) {
          problem(pos, name + ": message on unknown channel " + std::to_string(ch), "readers refuse the chunk");
        }
        c.messages[ch].push_back({t, at});
        msgs_[ch].push_back({t, pos});
        lo = std::min(lo, t);
        hi = std::max(hi, t);
        any = true;
        ++rep_.messages;
      } else if (op == static_cast<std::uint8_t>(Op::kSchema)) {
        schema(rr, pos, false);
      } else if (op == static_cast<std::uint8_t>(Op::kChannel)) {
        channel(rr, pos, false);
      }
    }
    if (any && (lo != c.start_ns || hi != c.end_ns)) {
      problem(pos, name + ": header says log time " + std::to_string(c.start_ns) + "-" + std::to_string(c.end_ns) +
                       " ns, its messages span " + std::to_string(lo) + "-" + std::to_string(hi) + " ns",
              "readers that seek by time miss or misorder messages");
    }
    c.readable = true;
  }

  void message_index(ByteReader& r, std::uint64_t pos, std::uint64_t len, ChunkSeen& c) {
    const std::uint16_t ch = r.u16();
    std::uint32_t n = 0;
    const std::uint8_t* p = r.bytes32(&n);
    exact(r, pos, "Message Index record");
    if (!c.has_index) c.index_start = pos;
    c.has_index = true;
    c.index_end = pos + mcap::kRecordPrefixSize + len;
    if (c.index_offsets.count(ch)) {
      problem(pos, "chunk " + std::to_string(c.ordinal) + ": second message index of channel " + std::to_string(ch),
              "indexed readers (Foxglove) may read messages twice");
    }
    c.index_offsets[ch] = pos;
    if (n % 16 != 0) {
      problem(pos, "message index of channel " + std::to_string(ch) + ": " + std::to_string(n) +
                       " bytes, not a multiple of 16",
              "indexed readers (Foxglove) fail on it");
      return;
    }
    if (!c.readable) return;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> idx;
    for (std::uint32_t i = 0; i < n; i += 16) idx.push_back({le(p + i, 8), le(p + i + 8, 8)});
    std::vector<std::pair<std::uint64_t, std::uint64_t>> actual = c.messages[ch];
    std::stable_sort(actual.begin(), actual.end());
    std::vector<std::pair<std::uint64_t, std::uint64_t>> sorted = idx;
    std::stable_sort(sorted.begin(), sorted.end());
    if (sorted != actual) {
      problem(pos, "chunk " + std::to_string(c.ordinal) + ": the message index of channel " + std::to_string(ch) +
                       " lists " + std::to_string(idx.size()) + " messages that do not match the chunk's " +
                       std::to_string(actual.size()),
              "indexed readers (Foxglove) read wrong or no messages, or throw, though biped reads the chunk");
    }
  }

  void attachment(ByteReader& r, std::uint64_t pos, std::uint64_t len) {
    Located a;
    a.offset = pos;
    a.length = len + mcap::kRecordPrefixSize;
    a.log_time = r.u64();
    a.create_time = r.u64();
    a.name = r.str();
    a.media_type = r.str();
    std::uint64_t n = 0;
    r.bytes64(&n);
    a.data_size = n;
    const std::size_t crc_end = r.position();
    const std::uint32_t crc = r.u32();
    exact(r, pos, "Attachment record '" + a.name + "'");
    const std::uint8_t* body = (b_.data() + (pos + mcap::kRecordPrefixSize));
    if (crc == 0) {
      problem(pos, "attachment '" + a.name + "': no CRC (0)", "its content cannot be verified");
    } else if (mcap::crc32_update(0, body, crc_end) != crc) {
      problem(pos, "attachment '" + a.name + "': CRC mismatch", "replay refuses it (the robot model cannot be rebuilt)");
    }
    attachments_[pos] = a;
    ++rep_.attachments;
  }

  void summary(std::uint64_t data_end) {
    const std::uint64_t n = b_.size();
    if (n < data_end + kFooterSize + mcap::kMagicSize) {
      problem(data_end, "no footer and closing magic after the Data End record",
              "truncated: readers fall back to a scan; `biped recover` rebuilds the summary");
      return;
    }
    const std::uint64_t foot = n - kFooterSize - mcap::kMagicSize;
    if (std::memcmp((b_.data() + (n - mcap::kMagicSize)), mcap::kMagic, mcap::kMagicSize) != 0) {
      problem(n - mcap::kMagicSize, "bad closing magic", "readers treat the file as truncated");
    }
    if (b_[foot] != static_cast<std::uint8_t>(Op::kFooter) || le((b_.data() + (foot + 1)), 8) != 20) {
      problem(foot, "no Footer record before the closing magic", "readers treat the file as truncated");
      return;
    }
    const std::uint64_t summary_start = le((b_.data() + (foot + 9)), 8);
    const std::uint64_t offsets_start = le((b_.data() + (foot + 17)), 8);
    const std::uint32_t crc = static_cast<std::uint32_t>(le((b_.data() + (foot + 25)), 4));
    rep_.has_summary = summary_start != 0;
    if (summary_start == 0) {
      problem(foot, "the footer points to no summary", "readers scan the whole file; `biped recover` adds one");
      return;
    }
    if (summary_start != data_end) {
      problem(foot + 9, "footer summary_start " + std::to_string(summary_start) + ", but the summary begins at " +
                            std::to_string(data_end),
              "readers read the summary from the wrong place");
      return;
    }
    if (offsets_start != 0 && (offsets_start < summary_start || offsets_start > foot)) {
      problem(foot + 17, "footer summary_offset_start " + std::to_string(offsets_start) + " is out of the summary",
              "readers that use summary offsets fail");
    }
    const std::uint32_t actual = mcap::crc32_update(
        mcap::crc32_update(0, (b_.data() + (summary_start)), static_cast<std::size_t>(foot - summary_start)), (b_.data() + (foot)), 25);
    if (crc == 0) {
      problem(foot + 25, "the summary CRC is 0 (not written)", "the summary cannot be verified");
    } else if (crc != actual) {
      problem(foot + 25, "summary CRC mismatch (footer says " + hex32(crc) + ", the bytes give " + hex32(actual) + ")",
              "biped reads the log by a scan; indexed readers (Foxglove) may use a damaged index");
    }
    std::vector<bool> chunk_indexed(chunks_.size(), false);
    std::map<std::uint64_t, int> md_indexed, at_indexed;
    std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> groups;  // opcode -> [first, end)
    bool have_stats = false;
    std::uint64_t pos = summary_start;
    while (pos < foot) {
      if (foot - pos < mcap::kRecordPrefixSize) {
        problem(pos, "a partial record at the end of the summary", "readers fail on the summary");
        break;
      }
      const std::uint8_t op = b_[pos];
      const std::uint64_t len = le((b_.data() + (pos + 1)), 8);
      if (len > foot - pos - mcap::kRecordPrefixSize) {
        problem(pos, std::string(op_name(op)) + " record in the summary runs past the footer",
                "readers fail on the summary");
        break;
      }
      const std::string where = std::string("summary ") + op_name(op) + " record";
      auto g = groups.find(op);
      if (g == groups.end()) {
        groups[op] = {pos, pos + mcap::kRecordPrefixSize + len};
      } else if (g->second.second != pos && op != static_cast<std::uint8_t>(Op::kSummaryOffset)) {
        problem(pos, where + " outside its group", "readers that use summary offsets miss it");
      } else {
        g->second.second = pos + mcap::kRecordPrefixSize + len;
      }
      if (offsets_start != 0 && (pos >= offsets_start) != (op == static_cast<std::uint8_t>(Op::kSummaryOffset))) {
        problem(pos, where + " on the wrong side of summary_offset_start", "readers misread the summary offsets");
      }
      try {
        ByteReader r((b_.data() + (pos + mcap::kRecordPrefixSize)), static_cast<std::size_t>(len),
                     where + " at offset " + std::to_string(pos));
        switch (static_cast<Op>(op)) {
          case Op::kSchema: {
            schema(r, pos, true);
            break;
          }
          case Op::kChannel: channel(r, pos, true); break;
          case Op::kChunkIndex: chunk_index(r, pos, &chunk_indexed); break;
          case Op::kMetadataIndex: {
            const std::uint64_t off = r.u64(), l = r.u64();
            const std::string name = r.str();
            exact(r, pos, where);
            const auto it = metadata_.find(off);
            if (it == metadata_.end() || it->second.length != l || it->second.name != name) {
              problem(pos, "metadata index '" + name + "' (offset " + std::to_string(off) + ", length " +
                               std::to_string(l) + ") does not match a metadata record",
                      "indexed readers read the wrong bytes as metadata or refuse the log");
            } else {
              ++md_indexed[off];
            }
            break;
          }
          case Op::kAttachmentIndex: {
            Located a;
            const std::uint64_t off = r.u64();
            a.length = r.u64();
            a.log_time = r.u64();
            a.create_time = r.u64();
            a.data_size = r.u64();
            a.name = r.str();
            a.media_type = r.str();
            exact(r, pos, where);
            const auto it = attachments_.find(off);
            if (it == attachments_.end() || it->second.length != a.length || it->second.name != a.name ||
                it->second.media_type != a.media_type || it->second.log_time != a.log_time ||
                it->second.create_time != a.create_time || it->second.data_size != a.data_size) {
              problem(pos, "attachment index '" + a.name + "' (offset " + std::to_string(off) +
                               ") does not match an attachment record",
                      "indexed readers read the wrong bytes as the attachment or refuse the log");
            } else {
              ++at_indexed[off];
            }
            break;
          }
          case Op::kStatistics: statistics(r, pos); have_stats = true; break;
          case Op::kSummaryOffset: {
            const std::uint8_t gop = r.u8();
            const std::uint64_t gs = r.u64(), gl = r.u64();
            exact(r, pos, where);
            summary_offsets_.push_back({pos, gop, gs, gl});
            break;
          }
          default:
            problem(pos, "unexpected " + where + " (opcode " + std::to_string(op) + ")",
                    "a damaged opcode: readers skip or misread it");
        }
      } catch (const InputError& e) {
        problem(pos, e.what(), "a damaged summary record: readers fall back to a scan or fail");
      }
      pos += mcap::kRecordPrefixSize + len;
    }
    for (const auto& s : summary_offsets_) {
      const auto g = groups.find(s.op);
      if (g == groups.end() || g->second.first != s.start || g->second.second - g->second.first != s.length) {
        problem(s.at, std::string("summary offset of the ") + op_name(s.op) + " group (" + std::to_string(s.start) +
                          ", " + std::to_string(s.length) + ") does not match the summary",
                "readers that use summary offsets read the wrong records");
      }
    }
    for (const auto& [id, c] : channels_) {
      const auto it = summary_channels_.find(id);
      if (it == summary_channels_.end() || !(it->second == c)) {
        problem(summary_start, "channel " + std::to_string(id) + " (" + c.topic + ") differs in the summary or is absent there",
                "indexed readers see another channel than the data section defines");
      }
    }
    for (const auto& [id, c] : summary_channels_) {
      if (channels_.count(id) == 0) {
        problem(summary_start, "summary channel " + std::to_string(id) + " (" + c.topic + ") is not in the data section",
                "indexed readers see a channel that does not exist");
      }
    }
    for (const auto& [id, s] : schemas_) {
      const auto it = summary_schemas_.find(id);
      if (it == summary_schemas_.end() || !(it->second == s)) {
        problem(summary_start, "schema " + std::to_string(id) + " (" + s.name + ") differs in the summary or is absent there",
                "indexed readers decode with another schema than the data section defines");
      }
    }
    for (std::size_t i = 0; i < chunks_.size(); ++i) {
      if (!chunk_indexed[i]) {
        problem(chunks_[i].offset, "chunk " + std::to_string(i) + " has no chunk index in the summary",
                "indexed readers (and biped) never read its messages");
      }
    }
    for (const auto& [off, m] : metadata_) {
      if (md_indexed[off] != 1) {
        problem(off, "metadata '" + m.name + "' is indexed " + std::to_string(md_indexed[off]) + " times in the summary",
                "indexed readers miss it or read it twice");
      }
    }
    for (const auto& [off, a] : attachments_) {
      if (at_indexed[off] != 1) {
        problem(off, "attachment '" + a.name + "' is indexed " + std::to_string(at_indexed[off]) + " times in the summary",
                "indexed readers miss it or read it twice");
      }
    }
    if (!have_stats) problem(summary_start, "no Statistics record in the summary", "message counts are unknown to readers");
    rep_.complete = true;
  }

  void chunk_index(ByteReader& r, std::uint64_t pos, std::vector<bool>* indexed) {
    const std::uint64_t start = r.u64(), end = r.u64(), off = r.u64(), length = r.u64();
    std::uint32_t map_len = 0;
    const std::uint8_t* map = r.bytes32(&map_len);
    const std::uint64_t index_length = r.u64();
    const std::string compression = r.str();
    const std::uint64_t csize = r.u64(), usize = r.u64();
    exact(r, pos, "summary Chunk Index record");
    const auto it = std::find_if(chunks_.begin(), chunks_.end(), [&](const ChunkSeen& c) { return c.offset == off; });
    if (it == chunks_.end()) {
      problem(pos, "chunk index (offset " + std::to_string(off) + ") points to no chunk",
              "readers fail on this index or read garbage");
      return;
    }
    const ChunkSeen& c = *it;
    const std::string name = "chunk index of chunk " + std::to_string(c.ordinal);
    if ((*indexed)[c.ordinal]) problem(pos, name + ": indexed twice", "readers read its messages twice");
    (*indexed)[c.ordinal] = true;
    if (length != c.length || start != c.start_ns || end != c.end_ns || compression != c.compression ||
        csize != c.csize || usize != c.usize) {
      problem(pos, name + ": its length, time range, compression or sizes differ from the chunk's",
              "readers seek or decompress wrongly, or miss its messages");
    }
    std::map<std::uint16_t, std::uint64_t> offsets;
    if (map_len % 10 != 0) {
      problem(pos, name + ": message index offsets of " + std::to_string(map_len) + " bytes, not a multiple of 10",
              "indexed readers fail");
    } else {
      for (std::uint32_t i = 0; i < map_len; i += 10) {
        offsets[static_cast<std::uint16_t>(le(map + i, 2))] = le(map + i + 2, 8);
      }
    }
    const std::uint64_t real_len = c.has_index ? c.index_end - c.index_start : 0;
    if (offsets != c.index_offsets || index_length != real_len) {
      problem(pos, name + ": the message index offsets or length differ from the message indexes after the chunk",
              "indexed readers (Foxglove) read wrong message indexes or throw");
    }
  }

  void statistics(ByteReader& r, std::uint64_t pos) {
    const std::uint64_t count = r.u64();
    const std::uint16_t schemas = r.u16();
    const std::uint32_t channels = r.u32(), attachments = r.u32(), metadata = r.u32(), chunks = r.u32();
    const std::uint64_t start = r.u64(), end = r.u64();
    std::uint32_t n = 0;
    const std::uint8_t* p = r.bytes32(&n);
    exact(r, pos, "summary Statistics record");
    std::map<std::uint16_t, std::uint64_t> per;
    for (std::uint32_t i = 0; i + 10 <= n; i += 10) per[static_cast<std::uint16_t>(le(p + i, 2))] = le(p + i + 2, 8);
    std::map<std::uint16_t, std::uint64_t> real;
    std::uint64_t lo = ~0ull, hi = 0;
    for (const auto& [ch, v] : msgs_) {
      real[ch] = v.size();
      for (const Msg& m : v) {
        lo = std::min(lo, m.log_time_ns);
        hi = std::max(hi, m.log_time_ns);
      }
    }
    if (rep_.messages == 0) lo = hi = 0;
    std::map<std::uint16_t, std::uint64_t> per_nz;
    for (const auto& [ch, v] : per) {
      if (v) per_nz[ch] = v;
    }
    if (count != rep_.messages || schemas != schemas_.size() || channels != channels_.size() ||
        attachments != rep_.attachments || metadata != rep_.metadata || chunks != rep_.chunks || start != lo ||
        end != hi || per_nz != real || n % 10 != 0) {
      problem(pos, "statistics (" + std::to_string(count) + " messages, " + std::to_string(chunks) +
                       " chunks, per-channel counts, time range) differ from the file's (" +
                       std::to_string(rep_.messages) + " messages, " + std::to_string(rep_.chunks) + " chunks)",
              "readers report wrong counts and durations (`biped info`, replay's tick count)");
    }
  }

  // Time order and tick sequence of every channel.
  void sequences() {
    for (const auto& [ch, v] : msgs_) {
      const std::string topic = channels_.count(ch) ? channels_.at(ch).topic : "channel " + std::to_string(ch);
      std::map<std::uint64_t, std::size_t> steps;
      for (std::size_t i = 1; i < v.size(); ++i) {
        if (v[i].log_time_ns < v[i - 1].log_time_ns) {
          problem(v[i].offset, topic + ": log time " + secs(v[i].log_time_ns) + " s after " +
                                   secs(v[i - 1].log_time_ns) + " s (out of order)",
                  "readers deliver it out of order; replay reports damage there");
        } else if (v[i].log_time_ns > v[i - 1].log_time_ns) {
          ++steps[v[i].log_time_ns - v[i - 1].log_time_ns];
        }
      }
      if (v.size() < 10 || steps.empty()) continue;
      const auto mode = std::max_element(steps.begin(), steps.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
      const std::uint64_t period = mode->first;
      if (o_.periodic_topics.empty()) {
        if (static_cast<double>(mode->second) < o_.periodic_fraction * static_cast<double>(v.size() - 1)) continue;
      } else if (std::find(o_.periodic_topics.begin(), o_.periodic_topics.end(), topic) == o_.periodic_topics.end()) {
        continue;
      }
      for (std::size_t i = 1; i < v.size(); ++i) {
        const std::uint64_t a = v[i - 1].log_time_ns, b = v[i].log_time_ns;
        if (b == a) {
          problem(v[i].offset, topic + ": two messages at log time " + secs(a) + " s (a repeated tick)",
                  "replay stops there: the controller would be fed a frame twice");
        } else if (b > a && b - a != period) {
          if ((b - a) % period == 0) {
            const std::uint64_t missing = (b - a) / period - 1;
            rep_.gaps.push_back({topic, period, a + period, b - period, missing});
            problem(v[i].offset, topic + ": " + std::to_string(missing) + " messages missing, log time " +
                                     secs(a + period) + "-" + secs(b - period) + " s (every " + secs(period) + " s)",
                    "a gap (a dropped chunk?): replay stops at it");
          } else {
            problem(v[i].offset, topic + ": log time steps from " + secs(a) + " to " + secs(b) + " s, not a multiple of " +
                                     secs(period) + " s",
                    "a damaged time stamp or tick");
          }
        }
      }
    }
  }

  void requirements() {
    std::map<std::string, bool> md, at;
    for (const auto& [off, m] : metadata_) md[m.name] = true;
    for (const auto& [off, a] : attachments_) at[a.name] = true;
    for (const std::string& m : o_.required_metadata) {
      if (!md[m]) problem(0, "no metadata record '" + m + "'", "replay cannot rebuild the controller from this log");
    }
    for (const std::string& a : o_.required_attachments) {
      if (!at[a]) problem(0, "no attachment '" + a + "'", "replay cannot rebuild the robot model from this log");
    }
    for (const std::string& t : o_.required_topics) {
      std::uint64_t count = 0;
      bool found = false;
      for (const auto& [id, c] : channels_) {
        if (c.topic != t) continue;
        found = true;
        const auto it = msgs_.find(id);
        count += it == msgs_.end() ? 0 : it->second.size();
      }
      if (!found || count == 0) {
        problem(0, found ? "no messages on " + t : "no channel " + t, "replay has nothing to re-feed or compare");
      }
    }
  }

  struct SummaryOffset {
    std::uint64_t at;
    std::uint8_t op;
    std::uint64_t start, length;
  };

  DoctorOptions o_;
  DoctorReport rep_;
  std::vector<std::uint8_t> b_;
  std::map<std::uint16_t, Schema> schemas_, summary_schemas_;
  std::map<std::uint16_t, Channel> channels_, summary_channels_;
  std::vector<ChunkSeen> chunks_;
  std::map<std::uint64_t, Located> metadata_, attachments_;
  std::map<std::uint16_t, std::vector<Msg>> msgs_;
  std::vector<SummaryOffset> summary_offsets_;
};

}  // namespace

DoctorReport doctor(const std::string& path, const DoctorOptions& options) {
  if (!(options.periodic_fraction >= 0.5 && options.periodic_fraction <= 1.0)) {
    throw InputError("DoctorOptions.periodic_fraction = " + std::to_string(options.periodic_fraction) +
                     " (allowed [0.5, 1])");
  }
  return Doctor(path, options).run();
}

std::string format_doctor(const DoctorReport& r) {
  std::ostringstream o;
  o << r.path << ": " << r.file_size << " bytes, " << r.records << " records, " << r.chunks << " chunks, "
    << r.messages << " messages, " << r.metadata << " metadata, " << r.attachments << " attachments; "
    << (r.complete ? "complete (data end, summary, footer)" : "INCOMPLETE (no valid summary and footer)") << "\n";
  if (r.problems.empty()) {
    o << "clean: no problems found\n";
    return o.str();
  }
  o << r.problems.size() << " problem" << (r.problems.size() == 1 ? "" : "s") << ":\n";
  for (const DoctorProblem& p : r.problems) {
    o << "  offset " << p.offset << ": " << p.what << "\n      means: " << p.meaning << "\n";
  }
  return o.str();
}

}  // namespace biped::recorder
