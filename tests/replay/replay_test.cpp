// Replay on real logs: a short flat walk recorded by app::run_walk, replayed bit for bit, twice,
// with changed parameters (what-if), tampered with by one ulp, and bad input (library and CLI).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "app/log_input.h"
#include "app/log_schema.h"
#include "app/param_migrations.h"
#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "recorder/log_tools.h"
#include "recorder/mcap_reader.h"
#include "recorder/mcap_writer.h"
#include "replay/replay.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"

namespace biped::replay {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const std::string dir = std::string(BIPED_BINARY_DIR) + "/tests/replay/scratch/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Recorded {
  std::string log;
  app::WalkSummary summary;
};

// The flat walk of 3 steps over 6 s, recorded once for the whole test program.
const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded x;
    const std::string dir = scratch("walk");
    const app::Scenario sc = app::load_scenario(std::string(BIPED_SOURCE_DIR) + "/data/scenarios/flat.yaml",
                                                {app::parse_set_argument("walk.steps=3"),
                                                 app::parse_set_argument("duration_s=6")});
    const app::ParamSet params = app::load_params_for(sc);
    const RobotModel model = load_urdf_file(sc.robot.urdf_path);
    app::WalkOptions o;
    o.log_path = dir + "/walk.mcap";
    x.summary = app::run_walk(sc, params, model, o);
    x.log = o.log_path;
    return x;
  }();
  return r;
}

ReplayOptions opts(const std::string& log, std::vector<std::string> sets = {}, const std::string& out = "") {
  ReplayOptions o;
  o.log_path = log;
  for (const std::string& s : sets) o.sets.push_back(app::parse_set_argument(s));
  o.out_path = out;
  return o;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Copies a log with the project's writer: every schema, channel, message (optionally edited),
// metadata record (optionally dropped) and attachment.
void copy_log(const std::string& in, const std::string& out,
              const std::function<void(const std::string& topic, std::uint64_t index, std::vector<std::uint8_t>& data)>& edit,
              const std::string& drop_metadata = "") {
  recorder::McapReader r;
  r.open(in);
  recorder::McapWriterOptions wo;
  wo.profile = r.profile();
  recorder::McapWriter w(wo);
  w.open(out);
  std::map<std::uint16_t, std::uint16_t> ids;
  for (const auto& [id, ch] : r.channels()) {
    const recorder::SchemaInfo* s = r.schema_of(id);
    const std::uint16_t sid = s ? w.add_schema(s->name, s->encoding, s->data) : 0;
    ids[id] = w.add_channel(sid, ch.topic, ch.message_encoding, ch.metadata);
  }
  for (const recorder::MetadataRecord& m : r.metadata()) {
    if (m.name != drop_metadata) w.add_metadata(m.name, m.values);
  }
  for (const recorder::AttachmentRecord& a : r.attachments()) {
    w.add_attachment(a.name, a.media_type, a.data, a.log_time_ns, a.create_time_ns);
  }
  std::map<std::uint16_t, std::uint64_t> count;
  std::vector<recorder::MessageRecord> batch;
  while (r.next_batch(&batch)) {
    for (recorder::MessageRecord& m : batch) {
      edit(r.channels().at(m.channel_id).topic, count[m.channel_id]++, m.data);
      w.write(ids.at(m.channel_id), m.log_time_ns, m.publish_time_ns, m.data);
    }
  }
  w.close();
}

// Runs the CLI; returns its exit code, stdout+stderr in *output.
int run_cli(const std::string& args, std::string* output) {
  const std::string out_file = std::string(BIPED_BINARY_DIR) + "/tests/replay/scratch/cli_output.txt";
  const std::string cmd = "'" + std::string(BIPED_BINARY_DIR) + "/app/biped' " + args + " > '" + out_file + "' 2>&1";
  const int st = std::system(cmd.c_str());
  *output = file_bytes(out_file);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// ---- determinism -------------------------------------------------------------------------------

TEST(Replay, RecordedWalkReplaysBitIdenticalOverAllTicks) {
  const Recorded& rec = recorded();
  ASSERT_TRUE(rec.summary.walk_completed);
  const ReplayResult r = replay_log(opts(rec.log));
  EXPECT_TRUE(r.identical) << format_replay(r);
  EXPECT_FALSE(r.first_divergence.found);
  EXPECT_EQ(r.ticks, rec.summary.ticks);
  EXPECT_EQ(r.log_ticks, rec.summary.ticks);
  EXPECT_EQ(r.ticks, 1200u);
  EXPECT_DOUBLE_EQ(r.simulated_s, 6.0);
  EXPECT_EQ(r.divergent_ticks, 0u);
  EXPECT_EQ(r.changed_fields, 0u);
  // Events: the same as the walk's summary, none moved.
  EXPECT_GT(r.logged_event_count, 0u);
  EXPECT_EQ(r.logged_event_count, rec.summary.events.size());
  EXPECT_EQ(r.replayed_event_count, r.logged_event_count);
  EXPECT_TRUE(r.moved_events.empty());
  EXPECT_TRUE(r.added_events.empty());
  EXPECT_TRUE(r.removed_events.empty());
  EXPECT_TRUE(r.same_build) << r.build_note;
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_GT(r.speed, 0.0);
  EXPECT_NE(format_replay(r).find("bit-identical over 1200 ticks"), std::string::npos) << format_replay(r);
}

TEST(Replay, ReplayingTwiceGivesIdenticalResultsAndLogs) {
  const Recorded& rec = recorded();
  const std::string dir = scratch("twice");
  const ReplayResult a = replay_log(opts(rec.log, {}, dir + "/a.mcap"));
  const ReplayResult b = replay_log(opts(rec.log, {}, dir + "/b.mcap"));
  EXPECT_TRUE(a.identical);
  EXPECT_TRUE(b.identical);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.messages_written, b.messages_written);
  // The two replayed logs are the same bytes, and their messages equal the original's.
  EXPECT_EQ(file_bytes(dir + "/a.mcap"), file_bytes(dir + "/b.mcap"));
  const recorder::DiffReport d = recorder::diff(rec.log, dir + "/a.mcap");
  EXPECT_TRUE(d.identical) << recorder::format_diff(d);
  recorder::McapReader orig, rep;
  orig.open(rec.log);
  rep.open(dir + "/a.mcap");
  EXPECT_EQ(rep.statistics().message_count, orig.statistics().message_count);
  EXPECT_EQ(a.messages_written, orig.statistics().message_count);
}

TEST(Replay, WhatIfWithAChangedStabilizerGainChangesTheOutputsAndDiffReportsIt) {
  const Recorded& rec = recorded();
  const std::string dir = scratch("whatif_gain");
  const std::string out = dir + "/whatif.mcap";
  const ReplayResult r = replay_log(opts(rec.log, {"controller.stabilizer.cog_position_gain=2.5"}, out));
  EXPECT_TRUE(r.what_if);
  EXPECT_FALSE(r.identical);
  EXPECT_GT(r.divergent_ticks, 100u);
  EXPECT_GT(r.changed_fields, 0u);
  EXPECT_EQ(r.ticks, 1200u);
  bool desired_zmp_changed = false;
  for (const FieldChange& c : r.key_changes) {
    if (c.field == "desired_zmp_m") desired_zmp_changed = c.max_abs_diff > 1e-4 && c.changed_ticks > 100;
  }
  EXPECT_TRUE(desired_zmp_changed) << format_replay(r);

  // diff: /command and /controller differ (desired_zmp_m among the fields), the copied
  // channels do not; the original against itself is identical.
  const recorder::DiffReport d = recorder::diff(rec.log, out);
  EXPECT_FALSE(d.identical);
  std::map<std::string, const recorder::ChannelDiff*> by_topic;
  for (const recorder::ChannelDiff& c : d.channels) by_topic[c.topic] = &c;
  ASSERT_TRUE(by_topic.count("/command") && by_topic.count("/controller") && by_topic.count("/sensors"));
  EXPECT_FALSE(by_topic["/command"]->identical);
  EXPECT_FALSE(by_topic["/controller"]->identical);
  EXPECT_TRUE(by_topic["/sensors"]->identical);
  EXPECT_TRUE(by_topic["/truth"]->identical);
  bool diff_names_desired_zmp = false;
  for (const recorder::FieldDiff& f : by_topic["/controller"]->fields) {
    diff_names_desired_zmp = diff_names_desired_zmp || f.field.rfind("desired_zmp_m[", 0) == 0;
  }
  EXPECT_TRUE(diff_names_desired_zmp) << recorder::format_diff(d);
  EXPECT_TRUE(recorder::diff(rec.log, rec.log).identical);

  // The new log carries the new parameter and replays bit-identical from its own metadata.
  recorder::McapReader w;
  w.open(out);
  bool found = false;
  for (const recorder::MetadataRecord& m : w.metadata()) {
    if (m.name == "params") {
      found = true;
      EXPECT_EQ(m.values.at("controller.stabilizer.cog_position_gain"), "2.5");
    }
  }
  EXPECT_TRUE(found);
  const ReplayResult again = replay_log(opts(out));
  EXPECT_TRUE(again.identical) << format_replay(again);
  EXPECT_EQ(again.ticks, 1200u);
}

TEST(Replay, WhatIfWithALaterWalkStartMovesTheFirstLiftOffByTheDelay) {
  // Open loop: the first lift-off follows the plan (standing until walk.start_s), so starting
  // 0.2 s later moves it by exactly 0.2 s; later events may change kind (the reactive
  // controller then sees the logged contacts at other phases), which the summary lists as
  // added and removed.
  const ReplayResult r = replay_log(opts(recorded().log, {"walk.start_s=1.2"}));
  EXPECT_FALSE(r.identical);
  ASSERT_FALSE(r.moved_events.empty()) << format_replay(r);
  const EventShift& first = r.moved_events.front();
  EXPECT_EQ(first.kind, static_cast<int>(controller::EventKind::kLiftOff)) << format_replay(r);
  EXPECT_NEAR(first.new_t_s - first.old_t_s, 0.2, 1e-9) << format_replay(r);
  for (std::size_t i = 1; i < r.moved_events.size(); ++i) {
    EXPECT_GE(r.moved_events[i].old_t_s, r.moved_events[i - 1].old_t_s) << "moved events not in time order";
  }
  // Bookkeeping: every logged event is matched or removed, every replayed one matched or added.
  EXPECT_EQ(r.logged_event_count - r.removed_events.size(), r.replayed_event_count - r.added_events.size());
  EXPECT_LE(r.moved_events.size(), r.logged_event_count - r.removed_events.size());
  const std::string text = format_replay(r);
  EXPECT_NE(text.find("moved   lift_off"), std::string::npos) << text;
  EXPECT_NE(text.find("(+200.0 ms)"), std::string::npos) << text;
}

TEST(Replay, WhatIfWarnsAboutKeysTheControllerDoesNotRead) {
  const ReplayResult r = replay_log(opts(recorded().log, {"sim.sensor_noise=true"}));
  EXPECT_TRUE(r.identical);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("sim.sensor_noise"), std::string::npos);
}

TEST(Replay, OneUlpChangeInOneSensorValueIsReportedAtThatTick) {
  const std::string dir = scratch("tampered");
  const std::string bad = dir + "/tampered.mcap";
  const std::uint64_t target = 300;
  double before = 0, after = 0;
  copy_log(recorded().log, bad, [&](const std::string& topic, std::uint64_t index, std::vector<std::uint8_t>& data) {
    if (topic != "/sensors" || index != target) return;
    recorder::MessageDecoder dec(app::sensors_spec().schema_text());
    SensorFrame f;
    app::decode(dec.decode(data.data(), data.size()), f, app::visit_sensors, topic);
    before = f.ankle_ft[0].force_n[2];
    f.ankle_ft[0].force_n[2] = std::nextafter(before, std::numeric_limits<double>::infinity());
    after = f.ankle_ft[0].force_n[2];
    recorder::MessageBuilder b(app::sensors_spec());
    data = app::encode(b, f, app::visit_sensors);
  });
  ASSERT_NE(before, after);
  const ReplayResult r = replay_log(opts(bad));
  EXPECT_FALSE(r.identical);
  ASSERT_TRUE(r.first_divergence.found);
  EXPECT_EQ(r.first_divergence.tick, target) << format_replay(r);
  EXPECT_DOUBLE_EQ(r.first_divergence.time_s, 1.5);
  EXPECT_NE(r.first_divergence.logged, r.first_divergence.replayed);
  EXPECT_FALSE(r.first_divergence.channel.empty());
  EXPECT_FALSE(r.first_divergence.field.empty());

  // An untouched copy replays identical: the copying itself is faithful.
  const std::string faithful = dir + "/copy.mcap";
  copy_log(recorded().log, faithful, [](const std::string&, std::uint64_t, std::vector<std::uint8_t>&) {});
  EXPECT_TRUE(replay_log(opts(faithful)).identical);

  // CLI: exit 4 and the divergence printed.
  std::string output;
  EXPECT_EQ(run_cli("replay '" + bad + "'", &output), 4) << output;
  EXPECT_NE(output.find("tick 300"), std::string::npos) << output;
  EXPECT_NE(output.find(r.first_divergence.field), std::string::npos) << output;
  EXPECT_NE(output.find(r.first_divergence.logged), std::string::npos) << output;
  EXPECT_NE(output.find(r.first_divergence.replayed), std::string::npos) << output;
  EXPECT_EQ(run_cli("replay '" + recorded().log + "'", &output), 0) << output;
  EXPECT_NE(output.find("bit-identical over 1200 ticks"), std::string::npos) << output;
}

// ---- damaged logs ---------------------------------------------------------------------------

void expect_input_error_naming(const std::string& path, const std::string& what);  // below

// Copies a log without the messages whose log time is in [from_ns, to_ns) (every channel): what
// `recover` leaves after dropping a damaged chunk. Metadata `run` gets `run_values` when given.
void copy_log_without(const std::string& in, const std::string& out, std::uint64_t from_ns, std::uint64_t to_ns,
                      const std::map<std::string, std::string>& run_values = {}) {
  recorder::McapReader r;
  r.open(in);
  recorder::McapWriterOptions wo;
  wo.profile = r.profile();
  recorder::McapWriter w(wo);
  w.open(out);
  std::map<std::uint16_t, std::uint16_t> ids;
  for (const auto& [id, ch] : r.channels()) {
    const recorder::SchemaInfo* s = r.schema_of(id);
    ids[id] = w.add_channel(s ? w.add_schema(s->name, s->encoding, s->data) : 0, ch.topic, ch.message_encoding, ch.metadata);
  }
  for (const recorder::MetadataRecord& m : r.metadata()) {
    std::map<std::string, std::string> v = m.values;
    if (m.name == app::MetadataNames::kRun) {
      for (const auto& [k, x] : run_values) v[k] = x;
    }
    w.add_metadata(m.name, v);
  }
  for (const recorder::AttachmentRecord& a : r.attachments()) w.add_attachment(a.name, a.media_type, a.data, a.log_time_ns);
  r.read_messages([&](const recorder::MessageView& m) {
    if (m.log_time_ns >= from_ns && m.log_time_ns < to_ns) return;
    w.write(ids.at(m.channel_id), m.log_time_ns, m.publish_time_ns, m.data, m.size);
  });
  w.close();
}

TEST(ReplayDamagedLog, AGapIsReportedAsAGapNotADivergence) {
  // Before the fix: "DIVERGED at tick 200", exit 4.
  const std::string dir = scratch("gap");
  const std::string gap = dir + "/gap.mcap";
  copy_log_without(recorded().log, gap, 1000000000ull, 1500000000ull);  // ticks 200-299
  const ReplayResult r = replay_log(opts(gap));
  ASSERT_TRUE(r.gap.found) << format_replay(r);
  EXPECT_EQ(r.gap.first_tick, 200u);
  EXPECT_EQ(r.gap.last_tick, 299u);
  EXPECT_TRUE(r.identical) << format_replay(r);
  EXPECT_EQ(r.ticks, 200u);
  EXPECT_EQ(replay_exit_code(r), 5);
  const std::string text = format_replay(r);
  EXPECT_NE(text.find("ticks 200-299 missing, 1.000-1.495 s: replayed up to the gap"), std::string::npos) << text;
  std::string output;
  EXPECT_EQ(run_cli("replay '" + gap + "'", &output), 5) << output;
  EXPECT_EQ(output.find("DIVERGED"), std::string::npos) << output;
}

TEST(ReplayDamagedLog, ATruncatedLogSaysItIsTruncatedAndHowFarItGot) {
  // Before the fix: "bit-identical over N ticks", exit 0, nothing about the truncation.
  const std::string dir = scratch("truncated");
  const std::string cut = dir + "/cut.mcap";
  const std::string bytes = file_bytes(recorded().log);
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const ReplayResult r = replay_log(opts(cut));
  EXPECT_TRUE(r.truncated);
  EXPECT_TRUE(r.identical) << format_replay(r);
  EXPECT_GT(r.ticks, 0u);
  EXPECT_LT(r.ticks, 1200u);
  EXPECT_EQ(replay_exit_code(r), 5);
  const std::string text = format_replay(r);
  EXPECT_NE(text.find("truncated"), std::string::npos) << text;
  EXPECT_NE(text.find("it holds " + std::to_string(r.ticks) + " ticks"), std::string::npos) << text;
  std::string output;
  EXPECT_EQ(run_cli("replay '" + cut + "'", &output), 5) << output;
}

TEST(ReplayDamagedLog, NoMessagesIsAnErrorNotBitIdentical) {
  // Before the fix: "bit-identical over 0 ticks", exit 0.
  const std::string dir = scratch("empty");
  const std::string empty = dir + "/empty.mcap";
  copy_log_without(recorded().log, empty, 0, ~0ull);
  expect_input_error_naming(empty, "no /sensors messages");
}

TEST(ReplayDamagedLog, CorruptMetadataIsRefusedNamingTheRecord) {
  // One byte of a parameter key changed: before the fix the key was replaced by its default,
  // with a warning about an "older build", and the replay said bit-identical, exit 0.
  const std::string dir = scratch("metadata");
  std::string bytes = file_bytes(recorded().log);
  const std::size_t at = bytes.find("controller.stabilizer.");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 12] ^= 0x01;
  const std::string bad = dir + "/bad_key.mcap";
  std::ofstream(bad, std::ios::binary) << bytes;
  expect_input_error_naming(bad, "data section CRC mismatch");
  // A log whose run metadata has a damaged control period (rewritten with a fresh CRC).
  const std::string period = dir + "/period.mcap";
  copy_log_without(recorded().log, period, 0, 0, {{"control_period_ns", "500&000"}});
  expect_input_error_naming(period, "control_period_ns = '500&000'");
}

// ---- logs of other parameter schema versions --------------------------------------------------

// Copies a log with its metadata records edited (every message, schema, channel and attachment as
// they are).
void copy_log_with_metadata(const std::string& in, const std::string& out,
                            const std::function<void(std::vector<recorder::MetadataRecord>&)>& edit) {
  recorder::McapReader r;
  r.open(in);
  recorder::McapWriterOptions wo;
  wo.profile = r.profile();
  recorder::McapWriter w(wo);
  w.open(out);
  std::map<std::uint16_t, std::uint16_t> ids;
  for (const auto& [id, ch] : r.channels()) {
    const recorder::SchemaInfo* s = r.schema_of(id);
    ids[id] = w.add_channel(s ? w.add_schema(s->name, s->encoding, s->data) : 0, ch.topic, ch.message_encoding, ch.metadata);
  }
  std::vector<recorder::MetadataRecord> md = r.metadata();
  edit(md);
  for (const recorder::MetadataRecord& m : md) w.add_metadata(m.name, m.values);
  for (const recorder::AttachmentRecord& a : r.attachments()) w.add_attachment(a.name, a.media_type, a.data, a.log_time_ns);
  r.read_messages([&](const recorder::MessageView& m) { w.write(ids.at(m.channel_id), m.log_time_ns, m.publish_time_ns, m.data, m.size); });
  w.close();
}

// The parameter names of schema versions 0 and 1 (before the additions had groups of their own).
void use_version_0_names(std::map<std::string, std::string>& values) {
  for (const app::KeyRenamed& r : app::param_migrations()[1].renamed) {
    const auto it = values.find(r.to);
    if (it == values.end()) continue;
    values[r.from] = it->second;
    values.erase(r.to);
  }
}

std::string version_0_name(const std::string& key) {
  for (const app::KeyRenamed& r : app::param_migrations()[1].renamed) {
    if (r.to == key) return r.from;
  }
  return key;
}

TEST(ReplayParamSchema, ALogOfThisVersionReplaysPlainlyAndSaysNothingOfMigrations) {
  recorder::McapReader r;
  r.open(recorded().log);
  const recorder::MetadataRecord* v = app::find_metadata(r.metadata(), app::MetadataNames::kParamSchema);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->values.at("version"), std::to_string(app::kParamSchemaVersion));
  const ReplayResult res = replay_log(opts(recorded().log));
  EXPECT_EQ(res.param_schema_version, app::kParamSchemaVersion);
  EXPECT_FALSE(res.params_migrated);
  EXPECT_FALSE(res.what_if);
  EXPECT_TRUE(res.params_note.empty());
  EXPECT_EQ(format_replay(res).find("parameters:"), std::string::npos) << format_replay(res);
}

TEST(ReplayParamSchema, ALogFromBeforeVersionsIsMigratedAndReplayedAsAWhatIf) {
  // A log as builds before versions wrote it: no param_schema record, and (older still) without
  // a key whose default keeps the behaviour.
  const std::string dir = scratch("unversioned");
  const std::string old_log = dir + "/old.mcap";
  const std::string key = "controller.landing.edge_pivot";
  copy_log_with_metadata(recorded().log, old_log, [&](std::vector<recorder::MetadataRecord>& md) {
    md.erase(std::remove_if(md.begin(), md.end(), [](const auto& m) { return m.name == app::MetadataNames::kParamSchema; }),
             md.end());
    for (recorder::MetadataRecord& m : md) {
      if (m.name != app::MetadataNames::kParams) continue;
      m.values.erase(key);
      use_version_0_names(m.values);
    }
  });
  const ReplayResult r = replay_log(opts(old_log, {}, dir + "/migrated.mcap"));
  EXPECT_EQ(r.param_schema_version, 0);
  EXPECT_TRUE(r.params_migrated);
  EXPECT_TRUE(r.what_if);
  EXPECT_TRUE(r.identical) << format_replay(r);  // the default kept the behaviour: same outputs
  ASSERT_EQ(r.warnings.size(), 1u) << format_replay(r);
  EXPECT_NE(r.warnings[0].find(old_log + ": parameter " + key + " is not in the log"), std::string::npos) << r.warnings[0];
  const std::string text = format_replay(r);
  EXPECT_NE(text.find("what-if replay"), std::string::npos) << text;
  EXPECT_NE(text.find("parameters: the log's parameters are of schema version 0 (written before versions), migrated to " +
                      std::to_string(app::kParamSchemaVersion)),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("bit-exactness is not expected across builds"), std::string::npos) << text;
  EXPECT_EQ(replay_exit_code(r), 0);
  std::string output;
  EXPECT_EQ(run_cli("replay '" + old_log + "'", &output), 0) << output;
  EXPECT_NE(output.find("migrated to"), std::string::npos) << output;

  // The replayed log holds the parameters read, in this build's schema: it replays plainly.
  recorder::McapReader w;
  w.open(dir + "/migrated.mcap");
  const std::vector<recorder::MetadataRecord> md = w.metadata();
  ASSERT_NE(app::find_metadata(md, app::MetadataNames::kParamSchema), nullptr);
  EXPECT_EQ(app::find_metadata(md, app::MetadataNames::kParamSchema)->values.at("version"),
            std::to_string(app::kParamSchemaVersion));
  EXPECT_EQ(app::find_metadata(md, app::MetadataNames::kParams)->values.at(key), "true");
  const ReplayResult again = replay_log(opts(dir + "/migrated.mcap"));
  EXPECT_FALSE(again.params_migrated);
  EXPECT_FALSE(again.what_if);
  EXPECT_TRUE(again.identical) << format_replay(again);
}

TEST(ReplayParamSchema, AnUnversionedZeroMeaningTheStanceValueReplaysAsInherit) {
  // Before versions `off_plan_damping_nms_rad: 0` meant the stance damping for every foot: the
  // log of such a walk replays bit for bit through the migration to `inherit`.
  const std::string dir = scratch("zero");
  const std::string k = "controller.off_plan.damping_nms_rad";
  const std::string stiff = dir + "/stiff.mcap";
  {
    const app::Scenario sc = app::load_scenario(std::string(BIPED_SOURCE_DIR) + "/data/scenarios/flat.yaml",
                                                {app::parse_set_argument("walk.steps=2"), app::parse_set_argument("duration_s=4"),
                                                 app::parse_set_argument(k + "=inherit")});
    app::WalkOptions o;
    o.log_path = dir + "/walk.mcap";
    (void)app::run_walk(sc, app::load_params_for(sc), load_urdf_file(sc.robot.urdf_path), o);
    copy_log_with_metadata(o.log_path, stiff, [&](std::vector<recorder::MetadataRecord>& md) {
      md.erase(std::remove_if(md.begin(), md.end(), [](const auto& m) { return m.name == app::MetadataNames::kParamSchema; }),
               md.end());
      for (recorder::MetadataRecord& m : md) {
        if (m.name != app::MetadataNames::kParams) continue;
        use_version_0_names(m.values);
        m.values[version_0_name(k)] = "0";
      }
    });
  }
  const ReplayResult r = replay_log(opts(stiff));
  EXPECT_TRUE(r.params_migrated);
  EXPECT_TRUE(r.identical) << format_replay(r);
  ASSERT_EQ(r.warnings.size(), 1u) << format_replay(r);
  EXPECT_NE(r.warnings[0].find(version_0_name(k) + " = 0 meant the stabilizer's damping_nms_rad"), std::string::npos)
      << r.warnings[0];
}

TEST(ReplayParamSchema, ALogOfANewerSchemaIsRefusedNamingTheLog) {
  const std::string dir = scratch("newer");
  const std::string future = dir + "/future.mcap";
  copy_log_with_metadata(recorded().log, future, [](std::vector<recorder::MetadataRecord>& md) {
    for (recorder::MetadataRecord& m : md) {
      if (m.name == app::MetadataNames::kParamSchema) m.values["version"] = std::to_string(app::kParamSchemaVersion + 1);
    }
  });
  expect_input_error_naming(future, "parameter schema version " + std::to_string(app::kParamSchemaVersion + 1) + " is newer");
}

// ---- bad input -----------------------------------------------------------------------------

void expect_input_error_naming(const std::string& path, const std::string& what) {
  try {
    replay_log(opts(path));
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
  std::string output;
  EXPECT_EQ(run_cli("replay '" + path + "'", &output), 2) << output;
  EXPECT_NE(output.find(path), std::string::npos) << output;
}

TEST(ReplayBadInput, MissingFileNonMcapFileAndLogWithoutParams) {
  const std::string dir = scratch("bad");
  expect_input_error_naming(dir + "/no_such.mcap", "");
  {
    std::ofstream(dir + "/text.mcap") << "this is not an MCAP file, just some text long enough to be read\n";
  }
  expect_input_error_naming(dir + "/text.mcap", "");
  const std::string no_params = dir + "/no_params.mcap";
  copy_log(recorded().log, no_params, [](const std::string&, std::uint64_t, std::vector<std::uint8_t>&) {}, "params");
  expect_input_error_naming(no_params, "params");
  const std::string no_scenario = dir + "/no_scenario.mcap";
  copy_log(recorded().log, no_scenario, [](const std::string&, std::uint64_t, std::vector<std::uint8_t>&) {}, "scenario");
  expect_input_error_naming(no_scenario, "scenario");
}

TEST(ReplayBadInput, UnknownOrMistypedSetIsAnInputError) {
  EXPECT_THROW(replay_log(opts(recorded().log, {"controller.stabilizer.cog_position_gian=2"})), InputError);
  EXPECT_THROW(replay_log(opts(recorded().log, {"controller.stabilizer.cog_position_gain=true"})), InputError);
  EXPECT_THROW(replay_log(opts(recorded().log, {}, recorded().log)), InputError);
  std::string output;
  EXPECT_EQ(run_cli("replay '" + recorded().log + "' --set controller.nope=1", &output), 2) << output;
}

}  // namespace
}  // namespace biped::replay
