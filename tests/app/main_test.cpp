// The `biped` command line, run as a user would: bad input gives a clear message naming the
// file, key and value, exit code 2, and no crash.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

struct Result {
  int code = -1;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(BIPED_BINARY_DIR) + "/app/biped " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = std::string(BIPED_BINARY_DIR) + "/main_test_" + name;
  std::ofstream(path) << text;
  return path;
}

void expect_bad(const Result& r, std::initializer_list<const char*> needles) {
  EXPECT_EQ(r.code, 2) << r.output;
  for (const char* n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << "missing '" << n << "' in: " << r.output;
}

TEST(CommandLine, HelpListsTheSubcommands) {
  const Result r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"sim", "walk", "replay", "diff", "export", "info", "recover", "plot"}) {
    EXPECT_NE(r.output.find(c), std::string::npos) << c;
  }
}

TEST(CommandLine, SimStandsAndReports) {
  const Result r = run("sim --scenario data/scenarios/stand.yaml --duration 1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("waist height drift"), std::string::npos);
}

TEST(CommandLine, MissingScenarioFile) {
  expect_bad(run("sim --scenario no/such/file.yaml"), {"no/such/file.yaml"});
}

TEST(CommandLine, NegativeDuration) {
  expect_bad(run("sim --scenario data/scenarios/stand.yaml --set duration_s=-1"), {"duration_s", "-1"});
}

TEST(CommandLine, UnknownSetKey) {
  expect_bad(run("sim --scenario data/scenarios/stand.yaml --set sim.contact.stifness_n_m=3"),
             {"sim.contact.stifness_n_m", "stiffness_n_m"});
}

TEST(CommandLine, TileWithNonPositiveSizeOrWrongCorners) {
  const std::string bad_size = write_temp("tile_size.yaml",
                                          "name: t\nduration_s: 1\nterrain:\n  tiles:\n    - center_xy_m: [0.5, 0]\n"
                                          "      size_m: 0.0\n      corner_heights_m: [0, 0, 0, 0]\n");
  expect_bad(run("sim --scenario " + bad_size), {"main_test_tile_size.yaml", "size_m"});
  const std::string bad_corners = write_temp("tile_corners.yaml",
                                             "name: t\nduration_s: 1\nterrain:\n  tiles:\n    - center_xy_m: [0.5, 0]\n"
                                             "      size_m: 0.3\n      corner_heights_m: [0, 0, 0]\n");
  expect_bad(run("sim --scenario " + bad_corners), {"main_test_tile_corners.yaml", "corner_heights_m"});
}

TEST(CommandLine, MissingOrBrokenUrdf) {
  const std::string missing = write_temp("urdf_missing.yaml", "name: t\nduration_s: 1\nrobot:\n  urdf: /no/robot.urdf\n");
  const Result a = run("sim --scenario " + missing);
  EXPECT_EQ(a.code, 2) << a.output;
  EXPECT_NE(a.output.find("robot.urdf"), std::string::npos) << a.output;
  const std::string urdf = write_temp("broken.urdf", "<robot name='x'><link name='a'></robot");
  const std::string broken = write_temp("urdf_broken.yaml", "name: t\nduration_s: 1\nrobot:\n  urdf: " + urdf + "\n");
  expect_bad(run("sim --scenario " + broken), {"broken.urdf"});
}

TEST(CommandLine, WalkRecordsAndReplaysBitIdentical) {
  const std::string out = std::string(BIPED_BINARY_DIR) + "/main_test_walk";
  const Result w = run("walk --scenario data/scenarios/flat.yaml --set walk.steps=1 --set duration_s=5 --no-plots --out " + out);
  ASSERT_EQ(w.code, 0) << w.output;
  std::ifstream summary(out + "/summary.json");
  EXPECT_TRUE(summary.good());
  const Result r = run("replay " + out + "/walk.mcap");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("bit-identical over 1000 ticks"), std::string::npos) << r.output;
}

}  // namespace
