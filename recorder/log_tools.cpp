#include "recorder/log_tools.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "recorder/mcap_writer.h"
#include "recorder/message.h"
#include "base/input_error.h"
#include "base/input_file.h"

namespace biped::recorder {
namespace {

std::string ns_to_s(std::uint64_t ns) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9f", static_cast<double>(ns) * 1e-9);
  return buf;
}

bool is_ros1(const McapReader& r, std::uint16_t channel_id) {
  const SchemaInfo* s = r.schema_of(channel_id);
  return s && s->encoding == "ros1msg" && r.channels().at(channel_id).message_encoding == "ros1";
}

std::string element_name(const DecodedField& f, std::size_t i) {
  return f.array_len == 0 ? f.name : f.name + "[" + std::to_string(i) + "]";
}

}  // namespace

LogInfo info(const std::string& path) {
  McapReaderOptions ro;
  ro.require_data_crc = false;  // info shows a damaged log, and says it is damaged
  McapReader r(ro);
  r.open(path);
  LogInfo out;
  out.path = path;
  out.file_size_bytes = r.file_size();
  out.indexed = r.indexed();
  out.scan_reason = r.scan_reason();
  out.warnings = r.warnings();
  const McapStatistics& st = r.statistics();
  for (const auto& [id, c] : r.channels()) {
    ChannelSummary s;
    s.id = id;
    s.topic = c.topic;
    const SchemaInfo* sc = r.schema_of(id);
    s.schema_name = sc ? sc->name : "";
    s.message_encoding = c.message_encoding;
    auto n = st.channel_message_counts.find(id);
    s.message_count = n == st.channel_message_counts.end() ? 0 : n->second;
    out.channels.push_back(s);
  }
  out.message_count = st.message_count;
  out.start_ns = st.message_start_ns;
  out.end_ns = st.message_end_ns;
  out.duration_s = static_cast<double>(st.message_end_ns - st.message_start_ns) * 1e-9;
  const DataCrcStatus crc = r.check_data_crc();
  out.complete = r.indexed() && r.truncated_bytes() == 0 && crc != DataCrcStatus::kMismatch;
  if (out.complete) {
    out.completeness = std::string("complete (summary and footer intact") +
                       (crc == DataCrcStatus::kOk ? ", data section CRC matches)" : "; no data section CRC)");
  } else if (crc == DataCrcStatus::kMismatch) {
    out.completeness = "DAMAGED: the data section CRC does not match; run `biped doctor " + path + "`";
  } else {
    out.completeness = "INCOMPLETE: " + r.scan_reason() +
                       (r.truncated_bytes() ? ", " + std::to_string(r.truncated_bytes()) + " bytes of a partial record at the end" : "") +
                       "; `biped recover " + path + " OUT` rewrites it complete";
  }
  out.metadata = r.metadata();
  for (const AttachmentRecord& a : r.attachments()) {
    out.attachments.push_back(a.name + " (" + a.media_type + ", " + std::to_string(a.data.size()) +
                              " bytes)");
  }
  out.chunk_count = static_cast<std::uint32_t>(r.chunks().size());
  for (const ChunkInfo& c : r.chunks()) {
    out.compressed_bytes += c.compressed_size;
    out.uncompressed_bytes += c.uncompressed_size;
  }
  out.compression_ratio = out.compressed_bytes
                              ? static_cast<double>(out.uncompressed_bytes) /
                                    static_cast<double>(out.compressed_bytes)
                              : 0.0;
  return out;
}

std::string format_info(const LogInfo& i) {
  std::ostringstream o;
  o << "file:        " << i.path << " (" << i.file_size_bytes << " bytes)\n";
  o << "complete:    " << i.completeness << "\n";
  o << "index:       " << (i.indexed ? "summary" : "none, scanned (" + i.scan_reason + ")") << "\n";
  o << "messages:    " << i.message_count << "\n";
  o << "time:        " << ns_to_s(i.start_ns) << " s .. " << ns_to_s(i.end_ns) << " s (duration "
    << format_double(i.duration_s) << " s)\n";
  char ratio[32];
  std::snprintf(ratio, sizeof(ratio), "%.2f", i.compression_ratio);
  o << "chunks:      " << i.chunk_count << " (zstd, " << i.uncompressed_bytes << " -> "
    << i.compressed_bytes << " bytes, ratio " << ratio << ")\n";
  o << "channels:\n";
  for (const ChannelSummary& c : i.channels) {
    o << "  " << c.id << " " << c.topic << "  [" << c.schema_name << ", " << c.message_encoding
      << "]  " << c.message_count << " messages\n";
  }
  o << "metadata:\n";
  for (const MetadataRecord& m : i.metadata) {
    o << "  " << m.name << " (" << m.values.size() << " keys)\n";
    for (const auto& [k, v] : m.values) {
      std::string shown = v.substr(0, std::min<std::size_t>(v.size(), 60));
      std::replace(shown.begin(), shown.end(), '\n', ' ');
      o << "    " << k << " = " << shown << (v.size() > 60 ? "..." : "") << "\n";
    }
  }
  o << "attachments:\n";
  for (const std::string& a : i.attachments) o << "  " << a << "\n";
  for (const std::string& w : i.warnings) o << "warning: " << w << "\n";
  return o.str();
}

RecoverReport recover(const std::string& in, const std::string& out) {
  namespace fs = std::filesystem;
  {
    std::error_code ec;
    if (fs::exists(out, ec) && fs::equivalent(in, out, ec)) {
      throw InputError("recover: OUT " + out + " is the input log " + in +
                       " (the same file): recover never writes over its input; choose another path");
    }
  }
  require_regular_output_file(out, "the recovered log");
  McapReaderOptions ro;
  ro.skip_bad_chunks = true;
  ro.require_data_crc = false;
  McapReader r(ro);
  r.open(in);
  RecoverReport rep;
  rep.in_path = in;
  rep.out_path = out;
  rep.input_complete = r.indexed();
  rep.bytes_dropped = r.truncated_bytes();
  if (r.indexed()) rep.input_messages = r.statistics().message_count;
  rep.data_crc_mismatch = r.check_data_crc() == DataCrcStatus::kMismatch;

  // Written beside OUT, renamed over it once complete: a failure leaves OUT as it was.
  const std::string tmp = out + ".recover-tmp";
  std::vector<std::uint64_t> times;
  try {
    McapWriter w;
    w.open(tmp);
    std::map<std::uint16_t, std::uint16_t> schema_map, channel_map;
    for (const auto& [id, s] : r.schemas()) schema_map[id] = w.add_schema(s.name, s.encoding, s.data);
    for (const auto& [id, c] : r.channels()) {
      const std::uint16_t sid = c.schema_id == 0 ? 0 : schema_map.at(c.schema_id);
      channel_map[id] = w.add_channel(sid, c.topic, c.message_encoding, c.metadata);
    }
    try {
      for (const MetadataRecord& m : r.metadata()) {
        w.add_metadata(m.name, m.values);
        ++rep.metadata;
      }
    } catch (const InputError& e) {
      rep.warnings.push_back(std::string("metadata: ") + e.what());
    }
    if (rep.data_crc_mismatch) {
      // The new file gets a fresh data CRC: say in it that its metadata was not verified.
      w.add_metadata("recover", {{"source_log", in},
                                 {"metadata_verified", "no: the source's data section CRC did not match"}});
    }
    try {
      for (const AttachmentRecord& a : r.attachments()) {
        w.add_attachment(a.name, a.media_type, a.data, a.log_time_ns, a.create_time_ns);
        ++rep.attachments;
      }
    } catch (const InputError& e) {
      rep.warnings.push_back(std::string("attachments: ") + e.what());
    }
    r.read_messages([&](const MessageView& m) {
      w.write(channel_map.at(m.channel_id), m.log_time_ns, m.publish_time_ns, m.data, m.size);
      ++rep.messages;
      times.push_back(m.log_time_ns);
    });
    w.close();
    std::error_code ec;
    fs::rename(tmp, out, ec);
    if (ec) throw InputError("recover: cannot rename " + tmp + " to " + out + ": " + ec.message());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  for (const std::string& s : r.warnings()) {
    if (s.rfind("skipped:", 0) != 0) rep.warnings.push_back(s);
  }
  for (const BadChunk& b : r.bad_chunks()) {
    rep.dropped_chunks.push_back({b.chunk.ordinal, b.chunk.offset, {b.chunk.start_ns, b.chunk.end_ns}, b.reason});
  }
  rep.chunks_skipped = static_cast<std::uint32_t>(rep.dropped_chunks.size());
  const std::uint32_t total = static_cast<std::uint32_t>(r.chunks().size());
  rep.chunks_read = total >= rep.chunks_skipped ? total - rep.chunks_skipped : 0;
  // Kept time: split wherever a dropped chunk's time range falls between two kept messages.
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    rep.start_ns = times.front();
    rep.end_ns = times.back();
    TimeRange cur{times.front(), times.front()};
    for (std::size_t i = 1; i < times.size(); ++i) {
      bool hole = false;
      for (const DroppedChunk& d : rep.dropped_chunks) {
        hole = hole || (d.time.end_ns > cur.end_ns && d.time.start_ns < times[i]);
      }
      if (hole) {
        rep.kept_ranges.push_back(cur);
        cur = {times[i], times[i]};
      } else {
        cur.end_ns = times[i];
      }
    }
    rep.kept_ranges.push_back(cur);
  }
  return rep;
}

std::string format_recover(const RecoverReport& r) {
  std::ostringstream o;
  o << (r.input_complete ? "input was complete (had a summary); rewritten\n"
                         : "input had no valid summary; rebuilt from a scan\n");
  o << "recovered " << r.messages << " messages from " << r.chunks_read << " chunks, log time "
    << ns_to_s(r.start_ns) << " s .. " << ns_to_s(r.end_ns) << " s; " << r.metadata
    << " metadata, " << r.attachments << " attachments -> " << r.out_path << "\n";
  if (r.kept_ranges.size() > 1) {
    o << "kept log time:";
    for (const TimeRange& t : r.kept_ranges) o << " " << ns_to_s(t.start_ns) << "-" << ns_to_s(t.end_ns) << " s";
    o << " (holes between them)\n";
  }
  if (r.input_messages > 0) {
    o << "dropped " << (r.input_messages > r.messages ? r.input_messages - r.messages : 0) << " of "
      << r.input_messages << " messages\n";
  }
  for (const DroppedChunk& d : r.dropped_chunks) {
    o << "dropped chunk " << d.ordinal << " at offset " << d.offset << " (log time " << ns_to_s(d.time.start_ns)
      << " s .. " << ns_to_s(d.time.end_ns) << " s, from its header): " << d.reason << "\n";
  }
  if (r.bytes_dropped) {
    o << "dropped a truncated tail of " << r.bytes_dropped << " bytes (what was recorded after "
      << ns_to_s(r.end_ns) << " s is lost)\n";
  }
  if (r.data_crc_mismatch) {
    o << "warning: the input's data section CRC did not match: the metadata copied could not be verified\n";
  }
  if (r.messages == 0) o << "error: the recovered log has no messages\n";
  for (const std::string& w : r.warnings) o << "warning: " << w << "\n";
  return o.str();
}

namespace {

// The decoder of a channel's flat biped layout; null for a ros1msg layout it cannot read as a
// flat row (variable-length arrays, nested messages), whose reason goes to `why`.
std::unique_ptr<MessageDecoder> flat_decoder(const McapReader& r, std::uint16_t id, std::string* why) {
  try {
    return std::make_unique<MessageDecoder>(r.schema_of(id)->data);
  } catch (const InputError& e) {
    if (why) *why = e.what();
    return nullptr;
  }
}

}  // namespace

ExportReport export_csv(const std::string& path, const std::string& dir) {
  McapReader r;
  r.open(path);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("cannot create export folder " + dir + ": " + ec.message());
  struct Out {
    std::unique_ptr<MessageDecoder> decoder;
    std::unique_ptr<std::ofstream> file;
    std::string topic;
  };
  std::map<std::uint16_t, Out> outs;
  std::map<std::string, int> used_names;
  ExportReport rep;
  for (const auto& [id, c] : r.channels()) {
    if (!is_ros1(r, id)) continue;
    std::string why;
    std::unique_ptr<MessageDecoder> decoder = flat_decoder(r, id, &why);
    if (!decoder) {
      rep.skipped.push_back(c.topic + ": not a flat layout (" + why + ")");
      continue;
    }
    std::string base = c.topic;
    while (!base.empty() && base[0] == '/') base.erase(0, 1);
    for (char& ch : base) {
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
    }
    if (base.empty()) base = "channel" + std::to_string(id);
    if (used_names[base]++ > 0) base += "_" + std::to_string(id);
    const std::string file = (std::filesystem::path(dir) / (base + ".csv")).string();
    Out o;
    o.decoder = std::move(decoder);
    o.file = std::make_unique<std::ofstream>(file);
    o.topic = c.topic;
    if (!*o.file) throw InputError("cannot write " + file);
    *o.file << "log_time_ns";
    for (const FieldSpec& f : o.decoder->fields()) {
      const std::string unit = f.unit.empty() ? "" : " (" + f.unit + ")";
      if (f.array_len == 0) {
        *o.file << "," << f.name << unit;
      } else {
        for (std::size_t i = 0; i < f.array_len; ++i) *o.file << "," << f.name << "[" << i << "]" << unit;
      }
    }
    *o.file << "\n";
    rep.files.push_back(file);
    rep.rows[c.topic] = 0;
    outs.emplace(id, std::move(o));
  }
  r.read_messages([&](const MessageView& m) {
    auto it = outs.find(m.channel_id);
    if (it == outs.end()) return;
    const DecodedMessage msg = it->second.decoder->decode(m.data, m.size);
    std::ofstream& f = *it->second.file;
    f << m.log_time_ns;
    for (const DecodedField& d : msg.fields) {
      for (std::size_t i = 0; i < d.size(); ++i) {
        f << ",";
        if (d.type == FieldType::kString) {
          std::string q = "\"";
          for (char ch : d.text) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
          f << q << "\"";
        } else {
          f << d.to_string(i);
        }
      }
    }
    f << "\n";
    ++rep.rows[it->second.topic];
  });
  for (auto& [id, o] : outs) {
    o.file->flush();
    if (!*o.file) throw InputError("write error in export of " + o.topic + " to " + dir);
  }
  return rep;
}

namespace {

struct TopicState {
  ChannelDiff result;
  std::unique_ptr<MessageDecoder> dec_a, dec_b;
  std::deque<MessageRecord> qa, qb;
  std::map<std::string, std::size_t> field_slot;  // element name -> index in result.fields
  std::map<std::string, std::uint64_t> field_order;
};

void note_diff(TopicState& t, const std::string& name, std::uint64_t order, double d,
               const MessageRecord& a, std::uint64_t index, const std::string& va,
               const std::string& vb) {
  auto it = t.field_slot.find(name);
  if (it == t.field_slot.end()) {
    FieldDiff f;
    f.field = name;
    f.max_abs_diff = d;
    f.first_diff_ns = a.log_time_ns;
    f.first_index = index;
    f.first_a = va;
    f.first_b = vb;
    t.field_slot[name] = t.result.fields.size();
    t.field_order[name] = order;
    t.result.fields.push_back(f);
  } else {
    FieldDiff& f = t.result.fields[it->second];
    if (d > f.max_abs_diff || std::isnan(d)) f.max_abs_diff = std::isnan(d) ? f.max_abs_diff : d;
  }
  t.result.identical = false;
}

void compare_pair(TopicState& t, const MessageRecord& a, const MessageRecord& b,
                  std::uint64_t index) {
  if (a.log_time_ns != b.log_time_ns) {
    const double d = std::fabs(static_cast<double>(a.log_time_ns) - static_cast<double>(b.log_time_ns));
    note_diff(t, "log_time_ns", 0, d, a, index, std::to_string(a.log_time_ns),
              std::to_string(b.log_time_ns));
  }
  if (!t.dec_a || !t.dec_b) {
    if (a.data != b.data) {
      note_diff(t, "(bytes)", 1, std::numeric_limits<double>::infinity(), a, index, "", "");
    }
    return;
  }
  const DecodedMessage ma = t.dec_a->decode(a.data.data(), a.data.size());
  const DecodedMessage mb = t.dec_b->decode(b.data.data(), b.data.size());
  for (std::size_t fi = 0; fi < ma.fields.size(); ++fi) {
    const DecodedField& fa = ma.fields[fi];
    const DecodedField* fb = mb.find(fa.name);
    if (!fb || fb->type != fa.type || fb->size() != fa.size()) continue;  // noted at setup
    if (fa.type == FieldType::kString) {
      if (fa.text != fb->text) {
        note_diff(t, fa.name, (fi + 1) << 32, std::numeric_limits<double>::infinity(), a, index,
                  fa.text, fb->text);
      }
      continue;
    }
    for (std::size_t i = 0; i < fa.raw.size(); ++i) {
      if (fa.raw[i] == fb->raw[i]) continue;
      const double x = fa.number(i), y = fb->number(i);
      double d = std::fabs(x - y);
      if (std::isnan(x) || std::isnan(y)) d = std::numeric_limits<double>::infinity();
      if (d == 0.0) d = std::numeric_limits<double>::denorm_min();  // -0 vs +0, NaN payloads
      note_diff(t, element_name(fa, i), ((fi + 1) << 32) + i, d, a, index, fa.to_string(i),
                fb->to_string(i));
    }
  }
}

}  // namespace

DiffReport diff(const std::string& path_a, const std::string& path_b) {
  McapReader ra, rb;
  ra.open(path_a);
  rb.open(path_b);
  std::map<std::string, TopicState> topics;
  std::map<std::uint16_t, std::string> topic_a, topic_b;
  for (const auto& [id, c] : ra.channels()) topic_a[id] = c.topic;
  for (const auto& [id, c] : rb.channels()) topic_b[id] = c.topic;
  for (const auto& [id, c] : ra.channels()) topics[c.topic].result.topic = c.topic;
  for (const auto& [id, c] : rb.channels()) topics[c.topic].result.topic = c.topic;
  for (auto& [topic, t] : topics) {
    const ChannelInfo* ca = ra.find_channel(topic);
    const ChannelInfo* cb = rb.find_channel(topic);
    if (!ca || !cb) {
      t.result.notes.push_back(std::string("only in ") + (ca ? "A" : "B"));
      t.result.identical = false;
      continue;
    }
    if (is_ros1(ra, ca->id) && is_ros1(rb, cb->id)) {
      t.dec_a = flat_decoder(ra, ca->id, nullptr);
      t.dec_b = flat_decoder(rb, cb->id, nullptr);
      if (!t.dec_a || !t.dec_b) {
        // Not a flat layout (the 3D scene's messages): compared message by message as bytes.
        t.dec_a.reset();
        t.dec_b.reset();
        t.result.notes.push_back("not a flat layout: messages compared as bytes");
        if (ra.schema_of(ca->id)->data != rb.schema_of(cb->id)->data) {
          t.result.notes.push_back("schemas differ");
          t.result.identical = false;
        }
      } else if (ra.schema_of(ca->id)->data != rb.schema_of(cb->id)->data) {
        t.result.notes.push_back("schemas differ; fields compared by name");
        t.result.identical = false;
        for (const FieldSpec& f : t.dec_a->fields()) {
          bool found = false;
          for (const FieldSpec& g : t.dec_b->fields()) {
            found = found || (g.name == f.name && g.type == f.type && g.array_len == f.array_len);
          }
          if (!found) t.result.notes.push_back("field " + f.name + " not comparable (missing or retyped in B)");
        }
      }
    }
  }
  std::vector<MessageRecord> batch;
  bool more_a = true, more_b = true;
  std::uint64_t time_a = 0, time_b = 0;
  std::map<std::string, std::uint64_t> index;
  while (more_a || more_b) {
    const bool load_a = more_a && (!more_b || time_a <= time_b);
    McapReader& r = load_a ? ra : rb;
    bool& more = load_a ? more_a : more_b;
    more = r.next_batch(&batch);
    for (MessageRecord& m : batch) {
      const std::string& topic = (load_a ? topic_a : topic_b).at(m.channel_id);
      (load_a ? time_a : time_b) = std::max(load_a ? time_a : time_b, m.log_time_ns);
      TopicState& t = topics[topic];
      (load_a ? t.result.count_a : t.result.count_b)++;
      (load_a ? t.qa : t.qb).push_back(std::move(m));
    }
    if (!more) (load_a ? time_a : time_b) = std::numeric_limits<std::uint64_t>::max();
    for (auto& [topic, t] : topics) {
      while (!t.qa.empty() && !t.qb.empty()) {
        compare_pair(t, t.qa.front(), t.qb.front(), index[topic]++);
        t.qa.pop_front();
        t.qb.pop_front();
      }
    }
  }
  DiffReport rep;
  for (auto& [topic, t] : topics) {
    if (t.result.count_a != t.result.count_b) {
      t.result.notes.push_back("message counts differ: " + std::to_string(t.result.count_a) +
                               " in A, " + std::to_string(t.result.count_b) + " in B");
      t.result.identical = false;
    }
    std::sort(t.result.fields.begin(), t.result.fields.end(),
              [&](const FieldDiff& x, const FieldDiff& y) {
                return t.field_order[x.field] < t.field_order[y.field];
              });
    rep.identical = rep.identical && t.result.identical;
    rep.channels.push_back(std::move(t.result));
  }
  return rep;
}

std::string format_diff(const DiffReport& r) {
  std::ostringstream o;
  o << (r.identical ? "identical\n" : "logs differ\n");
  for (const ChannelDiff& c : r.channels) {
    o << c.topic << ": " << (c.identical ? "identical" : "differs") << " (" << c.count_a << " / "
      << c.count_b << " messages)\n";
    for (const std::string& n : c.notes) o << "  note: " << n << "\n";
    for (const FieldDiff& f : c.fields) {
      o << "  " << f.field << ": max |a-b| = " << format_double(f.max_abs_diff) << ", first at t = "
        << ns_to_s(f.first_diff_ns) << " s (message " << f.first_index << "): " << f.first_a
        << " vs " << f.first_b << "\n";
    }
  }
  return o.str();
}

}  // namespace biped::recorder
