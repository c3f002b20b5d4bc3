// The `biped` command line, run as a user would: bad input gives a clear message naming the
// file, key and value, exit code 2, and no crash.
#include <gtest/gtest.h>

#include "tests/support/run_biped.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

using Result = biped::test_support::CommandResult;

Result run(const std::string& args) { return biped::test_support::run_biped(args); }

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

TEST(CommandLine, DurationOptionIsValidated) {
  // Before the fix -1 and nan ran the scenario's duration and exited 0.
  for (const char* d : {"-1", "nan", "0", "inf", "1e9", "abc"}) {
    expect_bad(run(std::string("sim --scenario data/scenarios/stand.yaml --duration ") + d), {"--duration", d});
  }
}

TEST(CommandLine, UnknownSubcommandIsNamedWithTheValidOnes) {
  const Result r = run("wlak --scenario data/scenarios/flat.yaml");
  expect_bad(r, {"unknown command 'wlak'", "walk", "replay", "doctor", "recover"});
}

TEST(CommandLine, NonRegularFilesAreRefusedAtOnce) {
  // Before the fix `biped info FIFO` blocked forever (the test's timeout would catch it).
  const std::string fifo = std::string(BIPED_BINARY_DIR) + "/main_test_fifo.mcap";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& cmd : {"info " + fifo, "doctor " + fifo, "replay " + fifo, "diff " + fifo + " " + fifo,
                                 "export " + fifo + " --csv " + std::string(BIPED_BINARY_DIR) + "/main_test_csv",
                                 "recover " + fifo + " " + std::string(BIPED_BINARY_DIR) + "/main_test_rec.mcap",
                                 "plot " + fifo, "calib " + fifo, "sim --scenario " + fifo}) {
    expect_bad(run(cmd), {"main_test_fifo.mcap", "FIFO", "expected a regular file"});
  }
  expect_bad(run(std::string("info ") + BIPED_BINARY_DIR), {"a directory", "expected a regular file"});
  std::remove(fifo.c_str());
}

TEST(CommandLine, BrokenUrdfMessageComesFirst) {
  // urdfdom's own console output used to come before biped's message.
  const std::string urdf = write_temp("broken_first.urdf", "<robot name='x'><link name='a'></robot");
  const std::string sc = write_temp("urdf_broken_first.yaml", "name: t\nduration_s: 1\nrobot:\n  urdf: " + urdf + "\n");
  const Result r = run("sim --scenario " + sc);
  expect_bad(r, {"broken_first.urdf", "urdfdom"});
  EXPECT_EQ(r.output.rfind("biped: error:", 0), 0u) << r.output;
}

// A short walk recorded once for the log commands' tests.
const std::string& short_walk() {
  static const std::string out = [] {
    const std::string dir = std::string(BIPED_BINARY_DIR) + "/main_test_short_walk";
    const Result w = run("walk --scenario data/scenarios/flat.yaml --set walk.steps=1 --set duration_s=3 --no-plots --out " + dir);
    EXPECT_TRUE(w.code == 0 || w.code == 1) << w.output;  // 1: 3 s end before the plan (exit 1), fine here
    return dir;
  }();
  return out;
}

TEST(CommandLine, SummaryCommandHashIsAHexString) {
  std::ifstream in(short_walk() + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["command_hash"].is_string()) << j["command_hash"];
  const std::string h = j["command_hash"].get<std::string>();
  EXPECT_EQ(h.size(), 16u) << h;
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos) << h;
}

TEST(CommandLine, DoctorInfoAndRecoverOnAWalkLog) {
  const std::string log = short_walk() + "/walk.mcap";
  const Result d = run("doctor " + log);
  EXPECT_EQ(d.code, 0) << d.output;
  EXPECT_NE(d.output.find("clean"), std::string::npos) << d.output;
  const Result i = run("info " + log);
  EXPECT_EQ(i.code, 0) << i.output;
  EXPECT_NE(i.output.find("complete:    complete"), std::string::npos) << i.output;
  // recover X X: refused, X intact (before the fix: X emptied, exit 0).
  const auto size = std::filesystem::file_size(log);
  expect_bad(run("recover " + log + " " + log), {"the same file"});
  EXPECT_EQ(std::filesystem::file_size(log), size);
  const std::string out = short_walk() + "/recovered.mcap";
  const Result r = run("recover " + log + " " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  // A log cut before its first chunk: no messages, exit 1, and what is missing.
  const std::string cut = short_walk() + "/cut.mcap", cut_out = short_walk() + "/cut_recovered.mcap";
  {
    std::ifstream a(log, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 5000);
  }
  const Result e = run("recover " + cut + " " + cut_out);
  EXPECT_EQ(e.code, 1) << e.output;
  EXPECT_NE(e.output.find("no messages"), std::string::npos) << e.output;
  const Result di = run("doctor " + cut);
  EXPECT_EQ(di.code, 1) << di.output;
  const Result ne = run("doctor " + short_walk() + "/summary.json");
  EXPECT_EQ(ne.code, 2) << ne.output;
}

TEST(CommandLine, FileSizeLimitWhileRecordingStopsTheWalkRecoverably) {
  // A walk whose log hits RLIMIT_FSIZE (SIGXFSZ ignored, so write() fails with EFBIG, as on a
  // full disk): a clear error, a non-zero exit, and the log recoverable up to its last chunk.
  const std::string dir = std::string(BIPED_BINARY_DIR) + "/main_test_fsize";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string cmd = std::string(BIPED_BINARY_DIR) +
                          "/app/biped walk --scenario data/scenarios/flat.yaml --set walk.steps=1 --set duration_s=3 "
                          "--no-plots --out " + dir + " > " + dir + "/../main_test_fsize.txt 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim {600 * 1024, 600 * 1024};
    setrlimit(RLIMIT_FSIZE, &lim);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  std::ifstream o(dir + "/../main_test_fsize.txt");
  const std::string text((std::istreambuf_iterator<char>(o)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << text;
  EXPECT_NE(WEXITSTATUS(status), 0) << text;
  EXPECT_NE(text.find("file-size limit"), std::string::npos) << text;
  const Result r = run("recover " + dir + "/walk.mcap " + dir + "/recovered.mcap");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("recovered 0 messages"), std::string::npos) << r.output;
  // 600 kB hold the first 2 chunks of 0.5 s (200 ticks), which replay bit for bit.
  const Result rep = run("replay " + dir + "/recovered.mcap");
  EXPECT_EQ(rep.code, 0) << rep.output;
  EXPECT_NE(rep.output.find("bit-identical over"), std::string::npos) << rep.output;
}

}  // namespace
