#include "replay/replay.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "app/log_input.h"
#include "app/log_schema.h"
#include "app/param_migrations.h"
#include "app/params.h"
#include "app/scenario.h"
#include "controller/walking_controller.h"
#include "recorder/mcap_reader.h"
#include "recorder/mcap_writer.h"
#include "recorder/message.h"
#include "base/input_error.h"

#ifndef BIPED_VERSION
#define BIPED_VERSION "0.0.0"
#endif
#ifndef BIPED_GIT_REV
#define BIPED_GIT_REV "unknown"
#endif

namespace biped::replay {
namespace {

using app::decode_message_into;
using app::find_metadata;
using app::InChannel;
using app::open_channel;

using recorder::format_double;

double bits_to_double(std::uint64_t u) {
  double x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}
std::uint64_t double_to_bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// ---- flattening a visited struct into raw 64-bit values -------------------------------------

enum class Kind { kDouble, kUnsigned, kSigned };

// One element of a flattened struct: field, array index, kind.
struct Layout {
  std::vector<std::string> names;  // per field
  std::vector<std::string> units;  // per field
  std::vector<std::size_t> field;  // per element: index into names
  std::vector<std::size_t> index;  // per element: array index (0 for scalars)
  std::vector<bool> is_array;      // per field
  std::vector<Kind> kind;          // per element
};

template <class T, class V>
Layout make_layout(const T& prototype, V visit) {
  Layout l;
  visit(prototype, [&](const char* name, const char* unit, const auto& f) {
    using F = std::decay_t<decltype(f)>;
    const std::size_t fi = l.names.size();
    l.names.push_back(name);
    l.units.push_back(unit);
    auto add = [&](Kind k, std::size_t i) {
      l.field.push_back(fi);
      l.index.push_back(i);
      l.kind.push_back(k);
    };
    if constexpr (std::is_same_v<F, double>) {
      l.is_array.push_back(false);
      add(Kind::kDouble, 0);
    } else if constexpr (std::is_integral_v<F>) {
      l.is_array.push_back(false);
      add(std::is_signed_v<F> ? Kind::kSigned : Kind::kUnsigned, 0);
    } else {
      l.is_array.push_back(true);
      for (std::size_t i = 0; i < f.size(); ++i) add(Kind::kDouble, i);
    }
  });
  return l;
}

template <class T, class V>
void flatten(const T& x, V visit, std::vector<std::uint64_t>* out) {
  out->clear();
  visit(x, [&](const char*, const char*, const auto& f) {
    using F = std::decay_t<decltype(f)>;
    if constexpr (std::is_same_v<F, double>) {
      out->push_back(double_to_bits(f));
    } else if constexpr (std::is_integral_v<F>) {
      if constexpr (std::is_signed_v<F>) {
        out->push_back(static_cast<std::uint64_t>(static_cast<std::int64_t>(f)));
      } else {
        out->push_back(static_cast<std::uint64_t>(f));
      }
    } else {
      for (double d : f) out->push_back(double_to_bits(d));
    }
  });
}

double as_number(std::uint64_t raw, Kind k) {
  switch (k) {
    case Kind::kDouble: return bits_to_double(raw);
    case Kind::kSigned: return static_cast<double>(static_cast<std::int64_t>(raw));
    case Kind::kUnsigned: break;
  }
  return static_cast<double>(raw);
}

std::string as_text(std::uint64_t raw, Kind k) {
  switch (k) {
    case Kind::kDouble: return format_double(bits_to_double(raw));
    case Kind::kSigned: return std::to_string(static_cast<std::int64_t>(raw));
    case Kind::kUnsigned: break;
  }
  return std::to_string(raw);
}

std::string element_name(const Layout& l, std::size_t e) {
  const std::size_t f = l.field[e];
  return l.is_array[f] ? l.names[f] + "[" + std::to_string(l.index[e]) + "]" : l.names[f];
}

// Per-field statistics of the differences between logged and replayed values of one channel.
struct FieldStats {
  double max_abs_diff = 0.0;
  std::size_t element = 0;
  double time_s = 0.0;
  std::uint64_t changed_ticks = 0;
  double first_time_s = -1.0;
  std::uint64_t last_tick_counted = ~0ull;
  bool any = false;
};

// Compares logged against replayed values of a struct type, bit for bit.
template <class T, class V>
class Comparator {
 public:
  explicit Comparator(V visit) : visit_(visit), layout_(make_layout(T{}, visit)), stats_(layout_.names.size()) {}

  /// Compares; returns the first differing element or -1. Updates the per-field statistics.
  long compare(const T& logged, const T& replayed, std::uint64_t tick, double time_s) {
    flatten(logged, visit_, &a_);
    flatten(replayed, visit_, &b_);
    long first = -1;
    if (a_.size() != b_.size()) return 0;
    for (std::size_t e = 0; e < a_.size(); ++e) {
      if (a_[e] == b_[e]) continue;
      if (first < 0) first = static_cast<long>(e);
      const double x = as_number(a_[e], layout_.kind[e]);
      const double y = as_number(b_[e], layout_.kind[e]);
      double d = std::fabs(y - x);
      if (std::isnan(d)) d = std::numeric_limits<double>::infinity();
      FieldStats& s = stats_[layout_.field[e]];
      if (s.last_tick_counted != tick) {
        s.last_tick_counted = tick;
        ++s.changed_ticks;
        if (s.first_time_s < 0) s.first_time_s = time_s;
      }
      if (!s.any || d > s.max_abs_diff) {
        s.any = true;
        s.max_abs_diff = d;
        s.element = layout_.index[e];
        s.time_s = time_s;
      }
    }
    return first;
  }
  std::string logged_text(long e) const { return as_text(a_[static_cast<std::size_t>(e)], layout_.kind[static_cast<std::size_t>(e)]); }
  std::string replayed_text(long e) const { return as_text(b_[static_cast<std::size_t>(e)], layout_.kind[static_cast<std::size_t>(e)]); }
  std::string name(long e) const { return element_name(layout_, static_cast<std::size_t>(e)); }
  const Layout& layout() const { return layout_; }
  const std::vector<FieldStats>& stats() const { return stats_; }

 private:
  V visit_;
  Layout layout_;
  std::vector<FieldStats> stats_;
  std::vector<std::uint64_t> a_, b_;
};

template <class T, class V>
T decode_message(const InChannel& c, const recorder::MessageView& m, V visit, const std::string& path) {
  T value{};
  decode_message_into(c, m, visit, path, value);
  return value;
}

bool same_bytes(const recorder::MessageView& m, const std::vector<std::uint8_t>& b) {
  return m.size == b.size() && (m.size == 0 || std::memcmp(m.data, b.data(), m.size) == 0);
}


std::string value_or(const std::map<std::string, std::string>& m, const std::string& key, const std::string& dflt) {
  const auto it = m.find(key);
  return it == m.end() ? dflt : it->second;
}

// Events of both sides for the summary.
struct EventKey {
  int kind, foot;
  bool operator<(const EventKey& o) const { return kind != o.kind ? kind < o.kind : foot < o.foot; }
};

std::string kind_text(int kind) { return controller::event_kind_name(static_cast<controller::EventKind>(kind)); }

}  // namespace

void ReplayOptions::validate() const {
  if (log_path.empty()) throw InputError("replay: no log given");
  if (!out_path.empty() && out_path == log_path) {
    throw InputError("replay: --out " + out_path + " is the log being replayed; choose another path");
  }
}

std::string build_identity() {
  return std::string(BIPED_VERSION) + " rev " + BIPED_GIT_REV + ", compiler " + __VERSION__;
}

ReplayResult replay_log(const ReplayOptions& options) {
  options.validate();
  const std::string& path = options.log_path;
  ReplayResult res;
  res.log_path = path;
  res.what_if = !options.sets.empty();

  recorder::McapReader reader;
  reader.open(path);  // InputError naming the path: missing file, not MCAP

  // ---- the controller, from the log alone --------------------------------------------------
  const std::vector<recorder::MetadataRecord> metadata = reader.metadata();
  const recorder::MetadataRecord* md_params = find_metadata(metadata, app::MetadataNames::kParams);
  if (md_params == nullptr || md_params->values.empty()) {
    throw InputError(path + ": no '" + std::string(app::MetadataNames::kParams) +
                     "' metadata record (every parameter after overrides): the controller cannot be rebuilt from this log");
  }
  const std::string& scenario_yaml = app::log_scenario_yaml(metadata, path);
  if (const recorder::MetadataRecord* rec = find_metadata(metadata, "recover")) {
    const std::string v = value_or(rec->values, "metadata_verified", "");
    if (v.rfind("no", 0) == 0) {
      res.warnings.push_back("`biped recover` copied this log's metadata from a damaged log without verifying it (" + v +
                             "): the parameters replayed may not be those of the walk");
    }
  }
  if (const recorder::MetadataRecord* run = find_metadata(metadata, app::MetadataNames::kRun)) {
    const auto it = run->values.find("control_period_ns");
    if (it != run->values.end() && it->second != std::to_string(kControlPeriod_ns)) {
      throw InputError(path + ": metadata '" + std::string(app::MetadataNames::kRun) + "' control_period_ns = '" +
                       it->second + "': expected " + std::to_string(kControlPeriod_ns) +
                       " (this controller's period); the log is damaged or not from this controller");
    }
  }
  const RobotModel model = app::robot_model_from_log(reader, path);

  // Split the sets: scenario keys change the scenario (the walk plan), the others are parameters.
  std::vector<app::SetArg> scenario_sets, param_sets;
  for (const app::SetArg& s : options.sets) {
    const std::string first = s.key.substr(0, s.key.find('.'));
    if (first == "params" && s.key.size() > 7) {
      param_sets.push_back({s.key.substr(7), s.value_text, s.source});
    } else if (std::find(app::scenario_keys().begin(), app::scenario_keys().end(), first) != app::scenario_keys().end()) {
      scenario_sets.push_back(s);
      if (first != "walk") {
        res.warnings.push_back("--set " + s.key + ": the controller does not read it (open-loop replay re-feeds the logged sensors): no effect");
      }
    } else {
      param_sets.push_back(s);
    }
  }
  const std::string scenario_source = path + " (scenario metadata)";
  const app::Scenario scenario =
      app::scenario_from_text(scenario_yaml, scenario_source, scenario_sets);
  app::LogParams log_params = app::read_log_params(metadata, path);
  app::ParamSet& params = log_params.params;
  res.param_schema_version = log_params.schema_version;
  res.params_migrated = log_params.migrated;
  if (log_params.migrated) {
    // The parameters say what the older build did only as far as its keys go; its code was
    // another: compared as a what-if replay.
    res.what_if = true;
    res.params_note = "the log's parameters are of schema version " + std::to_string(log_params.schema_version) +
                      (log_params.schema_version == 0 ? " (written before versions)" : "") + ", migrated to " +
                      std::to_string(app::kParamSchemaVersion) +
                      " (app/param_migrations.h; each change is a warning): a what-if replay, bit-exactness is not "
                      "expected across builds";
  }
  for (const std::string& w : log_params.notes) res.warnings.push_back(w);
  params.apply(param_sets);
  const controller::ControllerParams ctrl_params = app::bind_controller_params(params);
  const controller::WalkPlanParams plan = app::walk_plan(scenario);
  {
    const std::vector<std::string> unused = params.unused_keys();
    for (const app::SetArg& s : param_sets) {
      if (std::binary_search(unused.begin(), unused.end(), s.key)) {
        res.warnings.push_back("--set " + s.key + ": the controller does not read it (open-loop replay re-feeds the logged sensors): no effect");
      }
    }
  }
  controller::WalkingController ctrl(model, ctrl_params, plan);

  // ---- build identity ----------------------------------------------------------------------
  if (const recorder::MetadataRecord* b = find_metadata(metadata, app::MetadataNames::kBuild)) {
    const std::string logged = value_or(b->values, "version", "?") + " rev " + value_or(b->values, "git_revision", "?") +
                               ", compiler " + value_or(b->values, "compiler", "?");
    res.same_build = logged == build_identity();
    const std::string id = value_or(b->values, "build_id", "");
    res.build_note = res.same_build
                         ? "same build identity as the log (" + logged + (id.empty() ? "" : "; build " + id) +
                               "): bit-exact replay expected"
                         : "the log comes from another build (" + logged + "; this binary: " + build_identity() +
                               "): bit-exactness is not expected across builds; differences may come from the build, "
                               "not the parameters";
  } else {
    res.same_build = false;
    res.build_note = "the log has no 'build' metadata: its build is unknown (this binary: " + build_identity() + ")";
  }

  // ---- channels ----------------------------------------------------------------------------
  const recorder::MessageSpec spec_sensors = app::sensors_spec();
  const recorder::MessageSpec spec_command = app::command_spec();
  const recorder::MessageSpec spec_tel = app::telemetry_spec();
  const recorder::MessageSpec spec_event = app::event_spec();
  const InChannel in_sensors = open_channel(reader, path, app::Topics::kSensors, &spec_sensors, true);
  const InChannel in_command = open_channel(reader, path, app::Topics::kCommand, &spec_command, true);
  const InChannel in_tel = open_channel(reader, path, app::Topics::kController, &spec_tel, true);
  const InChannel in_events = open_channel(reader, path, app::Topics::kEvents, &spec_event, false);
  {
    const auto& counts = reader.statistics().channel_message_counts;
    const auto it = counts.find(in_sensors.id);
    res.log_ticks = it == counts.end() ? 0 : it->second;
    if (res.log_ticks == 0) {
      throw InputError(path + ": no " + std::string(app::Topics::kSensors) +
                       " messages: nothing to replay (an empty or damaged log; `biped doctor " + path + "`)");
    }
  }
  if (!reader.indexed() && reader.data_end_offset() == 0) {
    res.truncated = true;  // no Data End record: the recording stopped before close()
    res.truncation_note = "the log is truncated (" + reader.scan_reason() + ")";
  } else if (!reader.indexed()) {
    res.warnings.push_back("the log's summary is unusable (" + reader.scan_reason() +
                           "): read by a scan of its data section, which is complete");
  }

  // ---- the new log -------------------------------------------------------------------------
  std::unique_ptr<recorder::McapWriter> writer;
  std::map<std::uint16_t, std::uint16_t> out_id;  // log channel id -> new channel id (copied channels)
  std::uint16_t out_command = 0, out_tel = 0, out_events = 0;
  if (!options.out_path.empty()) {
    recorder::McapWriterOptions wo;
    wo.profile = reader.profile();
    wo.library = reader.library().empty() ? std::string("biped ") + BIPED_VERSION : reader.library();
    writer = std::make_unique<recorder::McapWriter>(wo);
    writer->open(options.out_path);
    for (const auto& [id, ch] : reader.channels()) {
      if (id == in_command.id) {
        out_command = writer->add_channel(spec_command);
      } else if (id == in_tel.id) {
        out_tel = writer->add_channel(spec_tel);
      } else if (in_events.info != nullptr && id == in_events.id) {
        out_events = writer->add_channel(spec_event);
      } else {
        std::uint16_t schema = 0;
        if (const recorder::SchemaInfo* s = reader.schema_of(id)) schema = writer->add_schema(s->name, s->encoding, s->data);
        out_id[id] = writer->add_channel(schema, ch.topic, ch.message_encoding, ch.metadata);
      }
    }
    if (in_events.info == nullptr) out_events = writer->add_channel(spec_event);
    for (const recorder::MetadataRecord& m : metadata) {
      if (m.name == app::MetadataNames::kParams) {
        // The parameters replayed: migrated, in this build's schema.
        std::map<std::string, std::string> pm;
        for (const app::ParamEntry& e : params.entries()) pm[e.key] = e.value_text;
        writer->add_metadata(m.name, pm);
        writer->add_metadata(app::MetadataNames::kParamSchema, {{"version", std::to_string(app::kParamSchemaVersion)}});
      } else if (m.name == app::MetadataNames::kParamSchema) {
        continue;
      } else if (m.name == app::MetadataNames::kScenario && !scenario_sets.empty()) {
        std::map<std::string, std::string> v = m.values;
        v["effective_yaml"] = scenario.effective_yaml;
        writer->add_metadata(m.name, v);
      } else {
        writer->add_metadata(m.name, m.values);
      }
    }
    std::string sets_text;
    for (const app::SetArg& s : options.sets) sets_text += (sets_text.empty() ? "" : " ") + s.key + "=" + s.value_text;
    writer->add_metadata("replay", {{"source_log", path},
                                    {"mode", res.what_if ? "what-if, open loop: the source log's sensors re-fed" : "replay"},
                                    {"sets", sets_text},
                                    {"build", build_identity()}});
    for (const recorder::AttachmentRecord& a : reader.attachments()) {
      writer->add_attachment(a.name, a.media_type, a.data, a.log_time_ns, a.create_time_ns);
    }
    res.out_path = options.out_path;
  }

  // ---- replay loop -------------------------------------------------------------------------
  recorder::MessageBuilder b_command(spec_command), b_tel(spec_tel), b_event(spec_event);
  Comparator<JointCommand, decltype(app::visit_command)> cmp_command(app::visit_command);
  Comparator<controller::Telemetry, decltype(app::visit_telemetry)> cmp_tel(app::visit_telemetry);
  Comparator<controller::Event, decltype(app::visit_event)> cmp_event(app::visit_event);
  SensorFrame frame{};
  // This tick's outputs encoded, in the builders' own buffers (valid until the next encode).
  const std::vector<std::uint8_t>* enc_command = nullptr;
  const std::vector<std::uint8_t>* enc_tel = nullptr;

  struct Tick {
    bool active = false;
    std::uint64_t index = 0, time_ns = 0;
    const controller::ControllerOutput* out = nullptr;
    int command_seen = 0, tel_seen = 0;
    std::vector<controller::Event> logged_events;
    bool diverged = false;
  } tick;
  std::map<EventKey, std::vector<double>> ev_logged, ev_replayed;
  std::vector<std::pair<double, EventKey>> ev_order;  // logged events in time order
  bool stop = false;
  bool dropped_last = false;

  auto diverge = [&](const std::string& channel, const std::string& field, const std::string& logged,
                     const std::string& replayed) {
    if (!tick.diverged) {
      tick.diverged = true;
      ++res.divergent_ticks;
    }
    res.identical = false;
    if (!res.first_divergence.found) {
      Divergence& d = res.first_divergence;
      d.found = true;
      d.tick = tick.index;
      d.time_s = static_cast<double>(tick.time_ns) * 1e-9;
      d.channel = channel;
      d.field = field;
      d.logged = logged;
      d.replayed = replayed;
      if (options.stop_at_first_divergence && !res.what_if) stop = true;
    }
  };

  auto finish_tick = [&](bool at_end) {
    if (!tick.active) return;
    const controller::ControllerOutput& out = *tick.out;
    const double t = static_cast<double>(tick.time_ns) * 1e-9;
    if (at_end && tick.command_seen == 0 && tick.tel_seen == 0) {
      res.warnings.push_back("the last /sensors frame (tick " + std::to_string(tick.index) +
                             ") has no logged outputs (truncated log?): not compared");
      dropped_last = true;
    } else {
      if (tick.command_seen != 1) diverge(app::Topics::kCommand, "count", std::to_string(tick.command_seen), "1");
      if (tick.tel_seen != 1) diverge(app::Topics::kController, "count", std::to_string(tick.tel_seen), "1");
      const std::size_t n = std::min<std::size_t>(tick.logged_events.size(), static_cast<std::size_t>(out.event_count));
      for (std::size_t i = 0; i < n; ++i) {
        const long e = cmp_event.compare(tick.logged_events[i], out.events[i], tick.index, t);
        if (e >= 0) {
          diverge(app::Topics::kEvents, "event[" + std::to_string(i) + "]." + cmp_event.name(e), cmp_event.logged_text(e),
                  cmp_event.replayed_text(e));
        }
      }
      if (tick.logged_events.size() != static_cast<std::size_t>(out.event_count)) {
        diverge(app::Topics::kEvents, "count", std::to_string(tick.logged_events.size()), std::to_string(out.event_count));
      }
    }
    for (const controller::Event& e : tick.logged_events) {
      ev_logged[{e.kind, e.foot}].push_back(e.t_s);
      ev_order.push_back({e.t_s, {e.kind, e.foot}});
    }
    for (int i = 0; i < out.event_count; ++i) {
      const controller::Event& e = out.events[static_cast<std::size_t>(i)];
      ev_replayed[{e.kind, e.foot}].push_back(e.t_s);
      if (writer) {
        writer->write(out_events, tick.time_ns, tick.time_ns, app::encode(b_event, e, app::visit_event));
        ++res.messages_written;
      }
    }
    res.logged_event_count += tick.logged_events.size();
    res.replayed_event_count += static_cast<std::uint64_t>(out.event_count);
    tick.active = false;
  };

  std::vector<recorder::MessageView> batch;
  std::uint64_t index = 0;
  std::uint64_t last_sensor_ns = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  while (!stop && reader.next_batch_views(&batch)) {
    for (const recorder::MessageView& m : batch) {
      if (stop) break;
      const double t = static_cast<double>(m.log_time_ns) * 1e-9;
      if (m.channel_id == in_sensors.id) {
        finish_tick(false);
        if (stop) break;
        if (index > 0 && m.log_time_ns != last_sensor_ns + kControlPeriod_ns) {
          // Missing or repeated frames: replay up to them, and say so.
          Gap& g = res.gap;
          g.found = true;
          g.duplicate = m.log_time_ns <= last_sensor_ns;
          g.first_tick = g.duplicate ? m.log_time_ns / kControlPeriod_ns : last_sensor_ns / kControlPeriod_ns + 1;
          g.last_tick = g.duplicate ? g.first_tick : m.log_time_ns / kControlPeriod_ns - 1;
          g.first_s = static_cast<double>(g.first_tick) * kControlPeriod_s;
          g.last_s = static_cast<double>(g.last_tick) * kControlPeriod_s;
          stop = true;
          break;
        }
        last_sensor_ns = m.log_time_ns;
        decode_message_into(in_sensors, m, app::visit_sensors, path, frame);
        const controller::ControllerOutput& out = ctrl.step(frame);
        tick.active = true;
        tick.index = index++;
        tick.time_ns = m.log_time_ns;
        tick.out = &out;
        tick.command_seen = tick.tel_seen = 0;
        tick.logged_events.clear();
        tick.diverged = false;
        enc_command = &app::encode(b_command, out.command, app::visit_command);
        enc_tel = &app::encode(b_tel, out.telemetry, app::visit_telemetry);
        if (writer) {
          writer->write(out_id.at(m.channel_id), m.log_time_ns, m.publish_time_ns, m.data, m.size);
          writer->write(out_command, m.log_time_ns, m.log_time_ns, *enc_command);
          writer->write(out_tel, m.log_time_ns, m.log_time_ns, *enc_tel);
          res.messages_written += 3;
        }
        continue;
      }
      const bool is_command = m.channel_id == in_command.id;
      const bool is_tel = m.channel_id == in_tel.id;
      const bool is_event = in_events.info != nullptr && m.channel_id == in_events.id;
      if (!is_command && !is_tel && !is_event) {
        if (writer) {
          writer->write(out_id.at(m.channel_id), m.log_time_ns, m.publish_time_ns, m.data, m.size);
          ++res.messages_written;
        }
        continue;
      }
      const std::string& topic = (is_command ? in_command : is_tel ? in_tel : in_events).info->topic;
      if (!tick.active || m.log_time_ns != tick.time_ns) {
        // An output without a /sensors frame of the same tick: the log is not a walk log.
        if (!tick.active) {
          tick.index = index;
          tick.time_ns = m.log_time_ns;
          tick.diverged = false;
        }
        diverge(topic, "count", "a message at " + format_double(t) + " s without a /sensors frame of that tick", "none");
        continue;
      }
      const controller::ControllerOutput& out = *tick.out;
      if (is_command) {
        if (++tick.command_seen > 1) continue;
        if (in_command.same_schema && same_bytes(m, *enc_command)) continue;
        const JointCommand logged = decode_message<JointCommand>(in_command, m, app::visit_command, path);
        const long e = cmp_command.compare(logged, out.command, tick.index, t);
        if (e >= 0) diverge(topic, cmp_command.name(e), cmp_command.logged_text(e), cmp_command.replayed_text(e));
      } else if (is_tel) {
        if (++tick.tel_seen > 1) continue;
        if (in_tel.same_schema && same_bytes(m, *enc_tel)) continue;
        const controller::Telemetry logged = decode_message<controller::Telemetry>(in_tel, m, app::visit_telemetry, path);
        const long e = cmp_tel.compare(logged, out.telemetry, tick.index, t);
        if (e >= 0) diverge(topic, cmp_tel.name(e), cmp_tel.logged_text(e), cmp_tel.replayed_text(e));
      } else {
        tick.logged_events.push_back(decode_message<controller::Event>(in_events, m, app::visit_event, path));
      }
    }
  }
  if (!stop) finish_tick(true);
  if (res.gap.found) finish_tick(false);  // the tick before the gap is complete
  res.ticks = index - (dropped_last ? 1 : 0);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.simulated_s = static_cast<double>(res.ticks) * kControlPeriod_s;
  res.speed = res.wall_s > 0 ? res.simulated_s / res.wall_s : 0.0;
  if (writer) writer->close();

  // ---- what changed ------------------------------------------------------------------------
  // Events matched per (kind, foot) in order of occurrence.
  std::map<EventKey, std::size_t> seen;
  std::stable_sort(ev_order.begin(), ev_order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t_s, key] : ev_order) {
    const std::size_t i = seen[key]++;
    const std::vector<double>& rep = ev_replayed[key];
    if (i < rep.size()) {
      if (double_to_bits(rep[i]) != double_to_bits(t_s)) res.moved_events.push_back({key.kind, key.foot, t_s, rep[i]});
    } else {
      res.removed_events.push_back({key.kind, key.foot, t_s});
    }
  }
  for (const auto& [key, rep] : ev_replayed) {
    for (std::size_t i = seen[key]; i < rep.size(); ++i) res.added_events.push_back({key.kind, key.foot, rep[i]});
  }
  std::stable_sort(res.added_events.begin(), res.added_events.end(),
                   [](const EventOnly& a, const EventOnly& b) { return a.t_s < b.t_s; });

  // Field changes: key fields always, then the largest other /controller changes.
  auto field_change = [](const std::string& channel, const Layout& l, const std::vector<FieldStats>& st, std::size_t f) {
    FieldChange c;
    c.channel = channel;
    c.field = l.names[f];
    c.unit = l.units[f];
    c.array = l.is_array[f];
    c.element = st[f].element;
    c.max_abs_diff = st[f].max_abs_diff;
    c.time_s = st[f].time_s;
    c.changed_ticks = st[f].changed_ticks;
    c.first_time_s = st[f].first_time_s;
    return c;
  };
  const char* key_fields[] = {"desired_zmp_m", "ref_zmp_m", "sole_command_m"};
  std::vector<FieldChange> others;
  for (std::size_t f = 0; f < cmp_tel.layout().names.size(); ++f) {
    const bool key = std::find_if(std::begin(key_fields), std::end(key_fields),
                                  [&](const char* k) { return cmp_tel.layout().names[f] == k; }) != std::end(key_fields);
    const FieldChange c = field_change(app::Topics::kController, cmp_tel.layout(), cmp_tel.stats(), f);
    if (key) {
      res.key_changes.push_back(c);
    } else if (c.changed_ticks > 0 && c.field != "tick" && c.field != "time_s") {
      others.push_back(c);
    }
  }
  res.key_changes.push_back(field_change(app::Topics::kCommand, cmp_command.layout(), cmp_command.stats(), 0));
  std::stable_sort(others.begin(), others.end(), [](const FieldChange& a, const FieldChange& b) {
    return a.changed_ticks != b.changed_ticks ? a.changed_ticks > b.changed_ticks : a.max_abs_diff > b.max_abs_diff;
  });
  for (std::size_t i = 0; i < others.size() && i < 5; ++i) res.key_changes.push_back(others[i]);
  for (const FieldStats& s : cmp_tel.stats()) res.changed_fields += s.changed_ticks > 0 ? 1 : 0;
  for (const FieldStats& s : cmp_command.stats()) res.changed_fields += s.changed_ticks > 0 ? 1 : 0;
  return res;
}

int replay_exit_code(const ReplayResult& r) {
  if (!r.what_if && !r.identical) return 4;
  if (r.gap.found || r.truncated) return 5;
  return 0;
}

std::string format_replay(const ReplayResult& r) {
  std::ostringstream o;
  char buf[512];
  if (r.gap.found) {
    const Gap& g = r.gap;
    if (g.duplicate) {
      std::snprintf(buf, sizeof buf, "INCOMPLETE LOG: tick %llu (%.3f s) repeated or out of order in /sensors: replayed up to it\n",
                    static_cast<unsigned long long>(g.first_tick), g.first_s);
    } else {
      std::snprintf(buf, sizeof buf, "INCOMPLETE LOG: ticks %llu-%llu missing, %.3f-%.3f s: replayed up to the gap\n",
                    static_cast<unsigned long long>(g.first_tick), static_cast<unsigned long long>(g.last_tick),
                    g.first_s, g.last_s);
    }
    o << buf;
  }
  if (r.truncated) {
    std::snprintf(buf, sizeof buf, "INCOMPLETE LOG: %s: it holds %llu ticks, up to t = %.3f s; replayed those\n",
                  r.truncation_note.c_str(), static_cast<unsigned long long>(r.ticks),
                  r.ticks > 0 ? static_cast<double>(r.ticks - 1) * kControlPeriod_s : 0.0);
    o << buf;
  }
  if (!r.what_if) {
    if (r.identical && (r.gap.found || r.truncated)) {
      std::snprintf(buf, sizeof buf, "bit-identical over the %llu ticks replayed (%.3f s simulated), of a damaged log\n",
                    static_cast<unsigned long long>(r.ticks), r.simulated_s);
      o << buf;
    } else if (r.identical) {
      std::snprintf(buf, sizeof buf, "bit-identical over %llu ticks (%.3f s simulated)\n",
                    static_cast<unsigned long long>(r.ticks), r.simulated_s);
      o << buf;
    } else {
      const Divergence& d = r.first_divergence;
      std::snprintf(buf, sizeof buf, "DIVERGED at tick %llu (t = %.3f s): channel %s, field %s\n",
                    static_cast<unsigned long long>(d.tick), d.time_s, d.channel.c_str(), d.field.c_str());
      o << buf;
      o << "  logged   " << d.logged << "\n  replayed " << d.replayed << "\n";
      std::snprintf(buf, sizeof buf, "  %llu of %llu ticks replayed%s\n", static_cast<unsigned long long>(r.ticks),
                    static_cast<unsigned long long>(r.log_ticks),
                    r.ticks < r.log_ticks ? " (stopped at the first divergence)" : "");
      o << buf;
      if (r.ticks >= r.log_ticks && r.divergent_ticks > 0) {
        o << "  " << r.divergent_ticks << " ticks with differing outputs\n";
      }
    }
  } else {
    std::snprintf(buf, sizeof buf, "what-if replay (open loop: the logged sensors re-fed) over %llu ticks (%.3f s simulated)\n",
                  static_cast<unsigned long long>(r.ticks), r.simulated_s);
    o << buf;
    if (r.identical) {
      o << "  outputs unchanged: bit-identical to the log\n";
    } else {
      const Divergence& d = r.first_divergence;
      std::snprintf(buf, sizeof buf, "  outputs changed on %llu ticks, %zu /controller and /command fields; first at tick %llu (t = %.3f s) on %s %s: %s -> %s\n",
                    static_cast<unsigned long long>(r.divergent_ticks), r.changed_fields,
                    static_cast<unsigned long long>(d.tick), d.time_s, d.channel.c_str(), d.field.c_str(),
                    d.logged.c_str(), d.replayed.c_str());
      o << buf;
    }
    std::snprintf(buf, sizeof buf, "  events: %llu logged, %llu replayed; %zu moved, %zu added, %zu removed\n",
                  static_cast<unsigned long long>(r.logged_event_count),
                  static_cast<unsigned long long>(r.replayed_event_count), r.moved_events.size(), r.added_events.size(),
                  r.removed_events.size());
    o << buf;
    for (const EventShift& e : r.moved_events) {
      std::snprintf(buf, sizeof buf, "    moved   %-18s %-5s %9.3f s -> %9.3f s  (%+.1f ms)\n", kind_text(e.kind).c_str(),
                    foot_name(e.foot), e.old_t_s, e.new_t_s, (e.new_t_s - e.old_t_s) * 1e3);
      o << buf;
    }
    for (const EventOnly& e : r.added_events) {
      std::snprintf(buf, sizeof buf, "    added   %-18s %-5s %9.3f s\n", kind_text(e.kind).c_str(), foot_name(e.foot), e.t_s);
      o << buf;
    }
    for (const EventOnly& e : r.removed_events) {
      std::snprintf(buf, sizeof buf, "    removed %-18s %-5s %9.3f s\n", kind_text(e.kind).c_str(), foot_name(e.foot), e.t_s);
      o << buf;
    }
    o << "  largest changes (replayed - logged):\n";
    for (const FieldChange& c : r.key_changes) {
      if (c.changed_ticks == 0) {
        std::snprintf(buf, sizeof buf, "    %-11s %-26s unchanged\n", c.channel.c_str(), c.field.c_str());
      } else {
        const std::string name = c.array ? c.field + "[" + std::to_string(c.element) + "]" : c.field;
        std::snprintf(buf, sizeof buf, "    %-11s %-26s %.3g %s at t = %.3f s (changed on %llu ticks from t = %.3f s)\n",
                      c.channel.c_str(), name.c_str(), c.max_abs_diff, c.unit.c_str(), c.time_s,
                      static_cast<unsigned long long>(c.changed_ticks), c.first_time_s);
      }
      o << buf;
    }
  }
  if (!r.params_note.empty()) o << "  parameters: " << r.params_note << "\n";
  for (const std::string& w : r.warnings) o << "  warning: " << w << "\n";
  o << "  build: " << r.build_note << "\n";
  if (!r.out_path.empty()) {
    o << "  wrote " << r.out_path << " (" << r.messages_written << " messages)\n";
  }
  std::snprintf(buf, sizeof buf, "  replay speed: %.1f simulated s per wall s (%.3f s wall)\n", r.speed, r.wall_s);
  o << buf;
  return o.str();
}

}  // namespace biped::replay
