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

TEST(CmdPlot, UnreadableLogExitsTwo) {
  const std::string bad = temp_path("bad.mcap");
  std::ofstream(bad) << "garbage";
  EXPECT_EQ(run("plot " + bad + " --out " + temp_path("bad_out"), temp_path("bad.txt")), 2);
  EXPECT_NE(read(temp_path("bad.txt")).find("error"), std::string::npos);
  EXPECT_EQ(run("plot " + temp_path("missing.mcap"), temp_path("missing.txt")), 2);
}

}  // namespace
