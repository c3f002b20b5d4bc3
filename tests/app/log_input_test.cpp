// Tests of app/log_input: reading a walk log back (channels, decoding, metadata, the robot
// model from the URDF attachment), on small logs written here with the recorder.
#include "app/log_input.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/param_migrations.h"
#include "recorder/mcap_writer.h"
#include "base/input_error.h"

namespace biped::app {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("biped_log_input_" + name)).string();
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A log with one /sensors frame, a params record and, when `urdf` is true, the robot model.
std::string write_log(const std::string& name, bool urdf) {
  const std::string path = temp_path(name);
  recorder::McapWriter w;
  w.open(path);
  const recorder::MessageSpec spec = sensors_spec();
  const std::uint16_t ch = w.add_channel(spec);
  SensorFrame frame;
  frame.tick = 7;
  frame.q_rad[3] = 0.25;
  recorder::MessageBuilder b(spec);
  w.write(ch, 5000000, 5000000, encode(b, frame, visit_sensors));
  w.add_metadata(MetadataNames::kParams, {{"controller.com_height_m", "0.79"}});
  if (urdf) {
    const std::string xml = read_file("data/hrp2/hrp2.urdf");
    w.add_attachment(MetadataNames::kUrdfAttachment, "application/xml", std::vector<std::uint8_t>(xml.begin(), xml.end()), 0);
  }
  w.close();
  return path;
}

TEST(LogInput, ChannelsDecodeTheirMessagesAndMissingOnesAreReported) {
  const std::string path = write_log("ok.mcap", true);
  recorder::McapReader r;
  r.open(path);
  const recorder::MessageSpec spec = sensors_spec();
  const InChannel c = open_channel(r, path, Topics::kSensors, &spec, true);
  ASSERT_NE(c.info, nullptr);
  EXPECT_TRUE(c.same_schema);
  // Without this binary's layout the schema decoder is used: the same values come out.
  const InChannel generic = open_channel(r, path, Topics::kSensors, nullptr, true);
  EXPECT_FALSE(generic.same_schema);
  int n = 0;
  r.read_messages([&](const recorder::MessageView& m) {
    SensorFrame a, b;
    decode_message_into(c, m, visit_sensors, path, a);
    decode_message_into(generic, m, visit_sensors, path, b);
    EXPECT_EQ(a.tick, 7u);
    EXPECT_EQ(a.q_rad[3], 0.25);
    EXPECT_EQ(b.tick, a.tick);
    EXPECT_EQ(b.q_rad[3], a.q_rad[3]);
    ++n;
  });
  EXPECT_EQ(n, 1);
  // An absent channel: empty when optional, an error naming the path and topic when required.
  EXPECT_EQ(open_channel(r, path, Topics::kCommand, nullptr, false).info, nullptr);
  try {
    open_channel(r, path, Topics::kCommand, nullptr, true);
    FAIL() << "no error for a missing required channel";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(Topics::kCommand), std::string::npos) << e.what();
  }
}

TEST(LogInput, MetadataAndTheRobotModelComeFromTheLog) {
  const std::string path = write_log("model.mcap", true);
  recorder::McapReader r;
  r.open(path);
  const std::vector<recorder::MetadataRecord> md = r.metadata();
  const recorder::MetadataRecord* p = find_metadata(md, MetadataNames::kParams);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->values.at("controller.com_height_m"), "0.79");
  EXPECT_EQ(find_metadata(md, "no such record"), nullptr);
  const RobotModel model = robot_model_from_log(r, path);
  EXPECT_GE(model.joints.size(), 30u);  // the 30 actuated joints (and any fixed ones)
  EXPECT_NEAR(model.total_mass_kg(), 56.9, 0.5);
}

TEST(LogInput, ALogWithoutTheModelIsAnErrorNamingTheFile) {
  const std::string path = write_log("nomodel.mcap", false);
  recorder::McapReader r;
  r.open(path);
  try {
    robot_model_from_log(r, path);
    FAIL() << "no error for a log without the URDF attachment";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(MetadataNames::kUrdfAttachment), std::string::npos) << e.what();
  }
}

// The parameter schema version of a log, and its parameters read through the migrations.
TEST(LogInput, TheParameterSchemaVersionComesFromItsRecordAndANewerOneIsRefused) {
  auto md = [](const std::string* version) {
    std::vector<recorder::MetadataRecord> m(1);
    m[0].name = MetadataNames::kParams;
    m[0].values = {{"controller.com_height_m", "0.79"}};
    if (version != nullptr) {
      recorder::MetadataRecord v;
      v.name = MetadataNames::kParamSchema;
      v.values = {{"version", *version}};
      m.push_back(v);
    }
    return m;
  };
  EXPECT_EQ(param_schema_version(md(nullptr), "old.mcap"), 0);  // written before versions
  const std::string now = std::to_string(kParamSchemaVersion);
  EXPECT_EQ(param_schema_version(md(&now), "new.mcap"), kParamSchemaVersion);
  auto error_of = [&](const std::string& v) {
    try {
      param_schema_version(md(&v), "x.mcap");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string newer = error_of(std::to_string(kParamSchemaVersion + 1));
  EXPECT_NE(newer.find("x.mcap: parameter schema version " + std::to_string(kParamSchemaVersion + 1) +
                       " is newer than this build's (" + now + ")"),
            std::string::npos)
      << newer;
  EXPECT_NE(error_of("one").find("x.mcap: metadata 'param_schema' version = 'one': expected a non-negative integer"),
            std::string::npos);
  EXPECT_NE(error_of("-1").find("expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of("").find("expected a non-negative integer"), std::string::npos);

  // Read: a log of no version is migrated (its one key kept, the other controller keys added).
  const LogParams old_log = read_log_params(md(nullptr), "old.mcap");
  EXPECT_EQ(old_log.schema_version, 0);
  EXPECT_TRUE(old_log.migrated);
  EXPECT_FALSE(old_log.notes.empty());
  EXPECT_EQ(old_log.params.value_text("controller.com_height_m"), "0.79");
  EXPECT_EQ(old_log.params.source("controller.com_height_m"), "old.mcap (params metadata)");
  EXPECT_EQ(old_log.params.value_text("controller.release.capture_gain"), "0");
  const LogParams new_log = read_log_params(md(&now), "new.mcap");
  EXPECT_FALSE(new_log.migrated);
  try {
    read_log_params({}, "none.mcap");
    FAIL() << "no error for a log without parameters";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.mcap: no 'params' metadata record"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace biped::app
