// `biped plot` end to end through the real binary: exit 0 with the figures written, exit 2 for
// an unreadable log, exit 0 with a message when a channel is missing.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "synthetic_log.h"

namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "cmd_plot_test_" + name; }

int run(const std::string& args, const std::string& out_file) {
  const std::string cmd = std::string(BIPED_BINARY_DIR) + "/app/biped " + args + " > " + out_file + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string read(const std::string& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(CmdPlot, WritesTheFiguresAndExitsZero) {
  const std::string log = temp_path("ok.mcap"), out = temp_path("ok_out");
  biped::plot::testing::write_synthetic_log(log);
  ASSERT_EQ(run("plot " + log + " --out " + out, temp_path("ok.txt")), 0) << read(temp_path("ok.txt"));
  for (const char* f : {"cog_zmp.png", "sole_xz.png", "footprints.png", "contact.png", "snapshots.png"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  // --compare of two logs.
  const std::string log2 = temp_path("ok2.mcap");
  biped::plot::testing::SyntheticLog o;
  o.cog_y_m = 0.1;
  biped::plot::testing::write_synthetic_log(log2, o);
  EXPECT_EQ(run("plot " + log + " --compare " + log2 + " --out " + out + "_cmp", temp_path("cmp.txt")), 0)
      << read(temp_path("cmp.txt"));
  EXPECT_TRUE(fs::exists(out + "_cmp/snapshots.png"));
}

TEST(CmdPlot, MissingChannelExitsZeroAndSaysWhich) {
  const std::string log = temp_path("nos.mcap");
  biped::plot::testing::SyntheticLog o;
  o.omit = {"/sensors"};
  biped::plot::testing::write_synthetic_log(log, o);
  EXPECT_EQ(run("plot " + log + " --out " + temp_path("nos_out"), temp_path("nos.txt")), 0);
  EXPECT_NE(read(temp_path("nos.txt")).find("has no channel /sensors"), std::string::npos) << read(temp_path("nos.txt"));
}

TEST(CmdPlot, VideoIsWrittenAndBadInputExitsTwo) {
  const std::string log = temp_path("video.mcap"), video = temp_path("walk.mp4"), png = temp_path("frame.png");
  biped::plot::testing::write_synthetic_log(log);
  fs::remove(video);
  ASSERT_EQ(run("plot " + log + " --video " + video + " --speed 2 --fps 10 --frame-png " + png + " --frame-time 2.5",
                temp_path("video.txt")),
            0)
      << read(temp_path("video.txt"));
  EXPECT_GT(fs::file_size(video), 1000u);
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_NE(read(temp_path("video.txt")).find("(20 frames of 1280x720"), std::string::npos) << read(temp_path("video.txt"));
  // Unwritable path, unknown codec, a log without what the video needs: exit 2 with the reason.
  EXPECT_EQ(run("plot " + log + " --video /nonexistent_h30v/walk.mp4", temp_path("v1.txt")), 2);
  EXPECT_NE(read(temp_path("v1.txt")).find("/nonexistent_h30v/walk.mp4"), std::string::npos) << read(temp_path("v1.txt"));
  EXPECT_EQ(run("plot " + log + " --video " + temp_path("c.mp4") + " --codec QQQQ", temp_path("v2.txt")), 2);
  EXPECT_NE(read(temp_path("v2.txt")).find("codec 'QQQQ'"), std::string::npos) << read(temp_path("v2.txt"));
  const std::string nolog = temp_path("video_nocontroller.mcap");
  biped::plot::testing::SyntheticLog o;
  o.omit = {"/controller"};
  biped::plot::testing::write_synthetic_log(nolog, o);
  EXPECT_EQ(run("plot " + nolog + " --video " + temp_path("n.mp4"), temp_path("v3.txt")), 2);
  EXPECT_NE(read(temp_path("v3.txt")).find("has no channel /controller"), std::string::npos) << read(temp_path("v3.txt"));
}

TEST(CmdPlot, UnreadableLogExitsTwo) {
  const std::string bad = temp_path("bad.mcap");
  std::ofstream(bad) << "garbage";
  EXPECT_EQ(run("plot " + bad + " --out " + temp_path("bad_out"), temp_path("bad.txt")), 2);
  EXPECT_NE(read(temp_path("bad.txt")).find("error"), std::string::npos);
  EXPECT_EQ(run("plot " + temp_path("missing.mcap"), temp_path("missing.txt")), 2);
}

}  // namespace
