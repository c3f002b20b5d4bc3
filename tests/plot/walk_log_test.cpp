// Reading walk logs for plotting: columns by field name, events, metadata, attachments, missing
// channels reported by name, unreadable files rejected with InputError.
#include "plot/walk_log.h"

#include <gtest/gtest.h>

#include <fstream>

#include "plot/walk_scene.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"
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

// The link poses of a log from /tf and /tf_static, of a log from before /tf (/truth's
// link_poses) and of a log with neither (the kinematics of /sensors' joint angles, here zero, at
// /truth's waist pose): the first two agree.
TEST(WalkLog, LinkPosesFromTfMatchTheLegacyTruthField) {
  const std::string tf_path = temp_path("tf.mcap"), legacy_path = temp_path("legacy.mcap"), none_path = temp_path("none.mcap");
  testing::write_synthetic_log(tf_path);
  testing::SyntheticLog legacy;
  legacy.legacy_link_poses = true;
  testing::write_synthetic_log(legacy_path, legacy);
  testing::SyntheticLog none;
  none.omit = {"/tf"};
  testing::write_synthetic_log(none_path, none);
  const WalkLog a = read_walk_log(tf_path), b = read_walk_log(legacy_path), c = read_walk_log(none_path);
  EXPECT_EQ(a.tf.t_s.size(), 800u);
  EXPECT_TRUE(b.tf.t_s.empty());
  EXPECT_FALSE(a.channel("/truth").has("link_poses"));
  EXPECT_TRUE(b.channel("/truth").has("link_poses"));
  const RobotModel model = parse_urdf(*a.urdf_xml, "robot.urdf");
  const scene::LinkPoses pa(a, model), pb(b, model), pc(c, model);
  EXPECT_STREQ(pa.source(), "/tf");
  EXPECT_STREQ(pb.source(), "/truth link_poses");
  EXPECT_STREQ(pc.source(), "joint angles");
  for (double t : {0.0, 1.2345, 3.995}) {
    const std::vector<Eigen::Isometry3d> xa = pa.at(t), xb = pb.at(t), xc = pc.at(t);
    ASSERT_EQ(xa.size(), model.links.size());
    for (std::size_t l = 0; l < xa.size(); ++l) {
      EXPECT_LT((xa[l].matrix() - xb[l].matrix()).cwiseAbs().maxCoeff(), 1e-12) << model.links[l].name << " at " << t;
      EXPECT_TRUE(xc[l].translation().allFinite());
    }
    EXPECT_NEAR(xa[0].translation().x(), 0.1 * t, 0.0026);  // the nearest 5-ms sample
  }
  // Neither the link poses nor the joint angles: named.
  testing::SyntheticLog bare;
  bare.omit = {"/tf", "/sensors"};
  const std::string bare_path = temp_path("bare.mcap");
  testing::write_synthetic_log(bare_path, bare);
  const WalkLog d = read_walk_log(bare_path);
  try {
    scene::LinkPoses pd(d, model);
    FAIL() << "no MissingData";
  } catch (const MissingData& e) {
    EXPECT_NE(e.missing().find("channel /tf"), std::string::npos) << e.missing();
  }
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
