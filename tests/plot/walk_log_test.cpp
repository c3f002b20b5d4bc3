// Reading walk logs for plotting: columns by field name, events, metadata, attachments, missing
// channels reported by name, unreadable files rejected with InputError.
#include "plot/walk_log.h"

#include <gtest/gtest.h>

#include <fstream>

#include "base/input_error.h"
#include "synthetic_log.h"

namespace biped::plot {
namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "walk_log_test_" + name; }

TEST(WalkLog, ReadsColumnsEventsMetadataAndUrdf) {
  const std::string path = temp_path("full.mcap");
  testing::write_synthetic_log(path);
  const WalkLog log = read_walk_log(path);
  const ChannelData& tel = log.channel("/controller");
  ASSERT_EQ(tel.size(), 800u);
  EXPECT_DOUBLE_EQ(tel.t_s[200], 1.0);
  const std::vector<double> cog_y = tel.column("ref_cog_m", 1);
  for (double v : cog_y) ASSERT_DOUBLE_EQ(v, 0.2);
  EXPECT_DOUBLE_EQ(tel.at("measured_cog_m", 400, 0), 0.1 * 2.0);
  EXPECT_EQ(tel.field("support_polygon_m").width, 16u);
  EXPECT_DOUBLE_EQ(log.channel("/sensors").at("right_force_n", 3, 2), 300.0);
  const std::vector<LoggedEvent> ev = log.events();
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_DOUBLE_EQ(ev[1].t_s, 2.0);
  EXPECT_EQ(ev[1].kind, 1);
  EXPECT_EQ(ev[2].foot, 1);
  EXPECT_EQ(ev[2].axis, 0);
  EXPECT_STREQ(event_kind_label(ev[2].kind), "horizontal_contact");
  EXPECT_NEAR(ev[1].target_m[0], 0.25, 1e-12);
  EXPECT_EQ(log.meta("params", "controller.com_height_m").value_or(""), "0.79");
  EXPECT_FALSE(log.meta("params", "nope").has_value());
  ASSERT_TRUE(log.urdf_xml.has_value());
  EXPECT_NE(log.urdf_xml->find("R_SOLE"), std::string::npos);
  EXPECT_EQ(log.channels.count("/command"), 0u);  // not plotted, not decoded
}

TEST(WalkLog, NearestSample) {
  ChannelData c;
  c.t_s = {0.0, 0.005, 0.010};
  EXPECT_EQ(c.nearest(-1.0), 0u);
  EXPECT_EQ(c.nearest(0.0051), 1u);
  EXPECT_EQ(c.nearest(0.0074), 1u);
  EXPECT_EQ(c.nearest(0.0076), 2u);
  EXPECT_EQ(c.nearest(9.0), 2u);
}

TEST(WalkLog, MissingChannelAndFieldAreNamed) {
  const std::string path = temp_path("no_truth.mcap");
  testing::SyntheticLog o;
  o.omit = {"/truth", "/events"};
  testing::write_synthetic_log(path, o);
  const WalkLog log = read_walk_log(path);
  EXPECT_FALSE(log.has_channel("/truth"));
  try {
    log.channel("/truth");
    FAIL() << "no MissingData";
  } catch (const MissingData& e) {
    EXPECT_EQ(e.missing(), "channel /truth");
  }
  EXPECT_THROW(log.events(), MissingData);
  try {
    log.channel("/controller").column("no_such_field");
    FAIL() << "no MissingData";
  } catch (const MissingData& e) {
    EXPECT_EQ(e.missing(), "field 'no_such_field' of channel /controller");
  }
  EXPECT_THROW(log.channel("/controller").column("ref_cog_m", 2), MissingData);
}

TEST(WalkLog, UnreadableFilesAreInputErrors) {
  EXPECT_THROW(read_walk_log(temp_path("does_not_exist.mcap")), InputError);
  const std::string text = temp_path("not_mcap.mcap");
  std::ofstream(text) << "this is not an MCAP file, just some text\n";
  EXPECT_THROW(read_walk_log(text), InputError);
}

TEST(WalkLog, RunLabels) {
  EXPECT_EQ(default_run_labels({"runs/a/walk.mcap", "runs/b/walk.mcap"}), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(default_run_labels({"x/one.mcap", "two.mcap"}), (std::vector<std::string>{"one", "two"}));
  EXPECT_EQ(default_run_labels({"p/a/walk.mcap", "q/a/walk.mcap"}),
            (std::vector<std::string>{"p/a/walk.mcap", "q/a/walk.mcap"}));
}

}  // namespace
}  // namespace biped::plot
