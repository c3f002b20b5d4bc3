// Tests of app/log_input: reading a walk log back (channels, decoding, metadata, the robot
// model from the URDF attachment), on small logs written here with the recorder.
#include "app/log_input.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace
}  // namespace biped::app
