#include "plot/walk_log.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>

#include "recorder/mcap_reader.h"
#include "recorder/message.h"
#include "recorder/ros1_tf.h"
#include "base/input_error.h"

namespace biped::plot {

const FieldColumn& ChannelData::field(const std::string& name) const {
  const auto it = fields.find(name);
  if (it == fields.end()) throw MissingData("field '" + name + "' of channel " + topic);
  return it->second;
}

std::vector<double> ChannelData::column(const std::string& name, std::size_t index) const {
  const FieldColumn& f = field(name);
  if (index >= f.width) {
    throw MissingData("element " + std::to_string(index) + " of field '" + name + "' of channel " + topic);
  }
  std::vector<double> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = f.values[i * f.width + index];
  return out;
}

double ChannelData::at(const std::string& name, std::size_t row, std::size_t index) const {
  const FieldColumn& f = field(name);
  return f.values[row * f.width + index];
}

std::size_t ChannelData::nearest(double t) const {
  const auto it = std::lower_bound(t_s.begin(), t_s.end(), t);
  if (it == t_s.begin()) return 0;
  if (it == t_s.end()) return t_s.size() - 1;
  const std::size_t i = static_cast<std::size_t>(it - t_s.begin());
  return (t_s[i] - t < t - t_s[i - 1]) ? i : i - 1;
}

const char* event_kind_label(int kind) {
  static constexpr const char* kNames[] = {"lift_off",           "landing",       "horizontal_contact",
                                           "horizontal_release", "early_landing", "late_landing"};
  return kind >= 0 && kind < 6 ? kNames[kind] : "unknown";
}

const ChannelData& WalkLog::channel(const std::string& topic) const {
  const auto it = channels.find(topic);
  if (it == channels.end()) throw MissingData("channel " + topic);
  if (it->second.size() == 0) throw MissingData("channel " + topic + " (no messages)");
  return it->second;
}

bool WalkLog::has_channel(const std::string& topic) const {
  const auto it = channels.find(topic);
  return it != channels.end() && it->second.size() > 0;
}

std::vector<LoggedEvent> WalkLog::events() const {
  const auto it = channels.find("/events");
  if (it == channels.end()) throw MissingData("channel /events");
  const ChannelData& c = it->second;
  std::vector<LoggedEvent> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    LoggedEvent e;
    e.t_s = c.at("t_s", i);
    e.foot = static_cast<int>(c.at("foot", i));
    e.kind = static_cast<int>(c.at("kind", i));
    e.axis = static_cast<int>(c.at("axis", i));
    e.value = c.at("value", i);
    for (std::size_t k = 0; k < 3; ++k) {
      e.position_m[k] = c.at("position_m", i, k);
      e.target_m[k] = c.at("target_m", i, k);
    }
    out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(), [](const LoggedEvent& a, const LoggedEvent& b) { return a.t_s < b.t_s; });
  return out;
}

std::optional<std::string> WalkLog::meta(const std::string& record, const std::string& key) const {
  const auto r = metadata.find(record);
  if (r == metadata.end()) return std::nullopt;
  const auto k = r->second.find(key);
  if (k == r->second.end()) return std::nullopt;
  return k->second;
}

int TfLog::frame_index(const std::string& frame) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i] == frame) return static_cast<int>(i);
  return -1;
}

std::size_t TfLog::nearest(double t) const {
  const auto it = std::lower_bound(t_s.begin(), t_s.end(), t);
  if (it == t_s.begin()) return 0;
  if (it == t_s.end()) return t_s.size() - 1;
  const std::size_t i = static_cast<std::size_t>(it - t_s.begin());
  return (t_s[i] - t < t - t_s[i - 1]) ? i : i - 1;
}

const std::vector<std::string>& plotted_topics() {
  static const std::vector<std::string> kTopics{"/sensors", "/controller", "/truth", "/events"};
  return kTopics;
}

WalkLog read_walk_log(const std::string& path) {
  WalkLog log;
  log.path = path;
  recorder::McapReader reader;
  reader.open(path);
  for (const std::string& w : reader.warnings()) log.warnings.push_back(w);
  // One decoder per plotted channel.
  std::map<std::uint16_t, std::unique_ptr<recorder::MessageDecoder>> decoders;
  std::map<std::uint16_t, ChannelData*> target;
  const std::set<std::string> wanted(plotted_topics().begin(), plotted_topics().end());
  std::map<std::uint16_t, bool> tf_channels;  // channel id -> is /tf_static
  for (const auto& [id, ch] : reader.channels()) {
    const recorder::SchemaInfo* tf_schema = reader.schema_of(id);
    if ((ch.topic == "/tf" || ch.topic == "/tf_static") && tf_schema != nullptr &&
        tf_schema->name == recorder::kTfMessageSchema && ch.message_encoding == "ros1") {
      tf_channels[id] = ch.topic == "/tf_static";
      continue;
    }
    if (wanted.count(ch.topic) == 0) continue;
    const recorder::SchemaInfo* schema = reader.schema_of(id);
    if (schema == nullptr) throw InputError(path + ": channel " + ch.topic + " has no schema");
    auto dec = std::make_unique<recorder::MessageDecoder>(schema->data);
    ChannelData& cd = log.channels[ch.topic];
    cd.topic = ch.topic;
    for (const recorder::FieldSpec& f : dec->fields()) {
      if (f.type == recorder::FieldType::kString) continue;
      FieldColumn col;
      col.width = f.array_len == 0 ? 1 : f.array_len;
      col.unit = f.unit;
      cd.fields[f.name] = col;
    }
    decoders[id] = std::move(dec);
    target[id] = &cd;
  }
  TfLog& tf = log.tf;
  auto frame_of = [&tf](const recorder::TfTransform& x) {
    int f = tf.frame_index(x.child);
    if (f < 0) {
      f = static_cast<int>(tf.frames.size());
      tf.frames.push_back(x.child);
      tf.parents.push_back(x.parent);
      tf.static_pose.push_back({});
      tf.has_static.push_back(false);
    }
    tf.parents[static_cast<std::size_t>(f)] = x.parent;
    return static_cast<std::size_t>(f);
  };
  reader.read_messages([&](const recorder::MessageView& m) {
    const auto tfc = tf_channels.find(m.channel_id);
    if (tfc != tf_channels.end()) {
      std::vector<recorder::TfTransform> ts;
      try {
        ts = recorder::decode_tf_message(m.data, m.size);
      } catch (const InputError& e) {
        throw InputError(path + ": channel " + (tfc->second ? "/tf_static" : "/tf") + ", message at " +
                         std::to_string(m.log_time_ns) + " ns: " + e.what());
      }
      if (!tfc->second) {
        tf.t_s.push_back(static_cast<double>(m.log_time_ns) * 1e-9);
        tf.poses.emplace_back();
      }
      for (const recorder::TfTransform& x : ts) {
        const std::size_t f = frame_of(x);
        const std::array<double, 7> p = {x.translation_m[0], x.translation_m[1], x.translation_m[2], x.rotation_xyzw[0],
                                         x.rotation_xyzw[1], x.rotation_xyzw[2], x.rotation_xyzw[3]};
        if (tfc->second) {
          tf.static_pose[f] = p;
          tf.has_static[f] = true;
        } else {
          tf.poses.back().emplace_back(f, p);
        }
      }
      return;
    }
    const auto d = decoders.find(m.channel_id);
    if (d == decoders.end()) return;
    ChannelData& cd = *target[m.channel_id];
    recorder::DecodedMessage msg;
    try {
      msg = d->second->decode(m.data, m.size);
    } catch (const InputError& e) {
      throw InputError(path + ": channel " + cd.topic + ", message at " + std::to_string(m.log_time_ns) +
                       " ns: " + e.what());
    }
    cd.t_s.push_back(static_cast<double>(m.log_time_ns) * 1e-9);
    for (const recorder::DecodedField& f : msg.fields) {
      auto it = cd.fields.find(f.name);
      if (it == cd.fields.end()) continue;
      for (std::size_t k = 0; k < it->second.width; ++k) {
        it->second.values.push_back(k < f.raw.size() ? f.number(k) : std::nan(""));
      }
    }
  });
  for (const recorder::MetadataRecord& r : reader.metadata()) log.metadata[r.name] = r.values;
  for (const recorder::AttachmentRecord& a : reader.attachments()) {
    if (a.name == "robot.urdf") log.urdf_xml = std::string(a.data.begin(), a.data.end());
  }
  // Messages of one channel are in log-time order (read_messages); keep them sorted anyway.
  return log;
}

std::vector<std::string> default_run_labels(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> labels;
  for (const std::string& p : paths) {
    const fs::path fp(p);
    std::string l = fp.stem().string();
    if (fp.filename() == "walk.mcap" && !fp.parent_path().filename().empty()) l = fp.parent_path().filename().string();
    labels.push_back(l);
  }
  std::map<std::string, int> count;
  for (const std::string& l : labels) ++count[l];
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (count[labels[i]] > 1) labels[i] = paths[i];
  return labels;
}

}  // namespace biped::plot
