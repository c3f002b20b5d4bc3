// The sweep runner with real closed-loop walks in child processes: results independent of the
// number of jobs and of sharding, resume after a kill, errors and time limits recorded without
// stopping the sweep, and results folders never overwritten.
#include "sweep/runner.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "base/input_error.h"

namespace biped::sweep {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// A fresh folder of this test's own (ctest runs the tests of this file in parallel, and other
// checkouts may run the same test at the same time: the process id keeps them apart).
std::string temp_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "sweep_runner_test/" + std::to_string(::getpid()) + "/" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + "/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Four short walks: two random fields of two steps, with and without the swing replanning.
Suite small_suite() {
  const std::string path = temp_dir("suite") + "/small.yaml";
  std::ofstream(path) << "name: small\nvariants:\n  - name: method\n  - name: no_replan\n"
                         "    set: {controller.reactive.swing_replan: false}\n"
                         "cases:\n  - generator: random_tiles\n    name: fields\n    seeds: [1, 2]\n    steps: 2\n";
  return load_suite(path);
}

// The results without their wall times, in case order.
std::vector<std::string> canonical(const std::string& dir) {
  std::vector<json> rs = read_results(dir);
  std::sort(rs.begin(), rs.end(), [](const json& a, const json& b) { return a["index"] < b["index"]; });
  std::vector<std::string> out;
  for (json& r : rs) {
    r.erase("wall_time_s");
    out.push_back(r.dump());
  }
  return out;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Runner, ResultsDoNotDependOnJobsOrShards) {
  const Suite s = small_suite();
  SweepOptions o;
  const std::string one = temp_dir("jobs1");
  o.out_dir = one;
  const SweepRun r1 = run_sweep(s, o);
  EXPECT_EQ(r1.total, 4);
  EXPECT_EQ(r1.walked + r1.fell + r1.timeout, 4);
  EXPECT_EQ(r1.error, 0);
  o.jobs = 2;
  o.out_dir = temp_dir("jobs2");
  run_sweep(s, o);
  EXPECT_EQ(canonical(one), canonical(o.out_dir));
  const std::string sharded = temp_dir("sharded");
  for (int i = 0; i < 2; ++i) {
    SweepOptions so;
    so.out_dir = sharded + "/shards/" + std::to_string(i);
    so.shard_index = i;
    so.shard_count = 2;
    EXPECT_EQ(run_sweep(s, so).total, 2);
  }
  EXPECT_EQ(merge_shards(sharded), 4);
  EXPECT_EQ(canonical(sharded), canonical(o.out_dir));
  // The same case walked in this process gives the same line (the command streams agree).
  json here = walk_case(s.cases[3]);
  EXPECT_EQ(here["command_hash"], json::parse(canonical(o.out_dir)[3])["command_hash"]);
  EXPECT_EQ(json::parse(canonical(o.out_dir)[3])["id"], "fields/2/no_replan");
}

TEST(Runner, ResumeAfterAKillWalksOnlyTheCasesWithoutAResult) {
  const Suite s = small_suite();
  SweepOptions ref;
  ref.out_dir = temp_dir("reference");
  ref.jobs = 2;
  run_sweep(s, ref);
  const std::string dir = temp_dir("killed");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    SweepOptions o;
    o.out_dir = dir;
    o.jobs = 1;
    try {
      run_sweep(s, o);
    } catch (...) {
    }
    _exit(0);
  }
  // Kill the sweep (SIGKILL: no clean-up) once its first result is written.
  const auto t0 = std::chrono::steady_clock::now();
  while (read_results(dir).empty() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const std::size_t kept = read_results(dir).size();
  ASSERT_GE(kept, 1u);
  ASSERT_LT(kept, 4u);
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  EXPECT_THROW(run_sweep(s, o), InputError);  // results there, no --resume: refused, kept
  EXPECT_EQ(read_results(dir).size(), kept);
  o.resume = true;
  const SweepRun r = run_sweep(s, o);
  EXPECT_EQ(r.skipped, static_cast<int>(kept));
  EXPECT_EQ(r.walked + r.fell + r.timeout + r.error, 4 - static_cast<int>(kept));
  EXPECT_EQ(canonical(dir), canonical(ref.out_dir));
  // Resumed once more: nothing left to walk.
  EXPECT_EQ(run_sweep(s, o).skipped, 4);
}

TEST(Runner, ALineCutByAKillIsDroppedAndWalkedAgain) {
  const Suite s = small_suite();
  SweepOptions o;
  o.out_dir = temp_dir("cut");
  o.jobs = 2;
  run_sweep(s, o);
  const std::vector<std::string> whole = canonical(o.out_dir);
  const std::string text = file_text(o.out_dir + "/results.jsonl");
  const std::size_t second = text.find('\n') + 1;
  std::ofstream(o.out_dir + "/results.jsonl", std::ios::trunc) << text.substr(0, second + 40);  // line 2 cut
  ASSERT_EQ(read_results(o.out_dir).size(), 1u);
  o.resume = true;
  const SweepRun r = run_sweep(s, o);
  EXPECT_EQ(r.skipped, 1);
  EXPECT_EQ(canonical(o.out_dir), whole);
}

TEST(Runner, CrashesAndTimeLimitsAreErrorsAndTheSweepGoesOn) {
  const std::string dir = temp_dir("errors");
  const std::string scen = dir + "/broken.yaml";
  // A URDF that exists but is not a robot: the walk fails in its process, the sweep goes on.
  std::ofstream(dir + "/broken.urdf") << "<robot name='x'><link name='a'>\n";
  std::ofstream(scen) << "name: broken\nduration_s: 3\nrobot:\n  urdf: " << dir << "/broken.urdf\nwalk:\n  steps: 1\n";
  const std::string path = dir + "/errors.yaml";
  std::ofstream(path) << "name: errors\ncases:\n  - generator: scenarios\n    files: [" << scen
                      << "]\n  - generator: random_tiles\n    seeds: [1, 1]\n    steps: 2\n";
  const Suite s = load_suite(path);
  ASSERT_EQ(s.cases.size(), 2u);
  SweepOptions o;
  o.out_dir = dir + "/out";
  const SweepRun r = run_sweep(s, o);
  EXPECT_EQ(r.error, 1);
  EXPECT_EQ(r.walked + r.fell, 1);
  const std::vector<json> rs = read_results(o.out_dir);
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(rs[0]["outcome"], "error");
  EXPECT_NE(rs[0]["message"].get<std::string>().find("broken.urdf"), std::string::npos) << rs[0]["message"];
  // A time limit far below a walk's wall time: every case is killed and recorded as an error.
  o.out_dir = dir + "/slow";
  o.case_timeout_s = 0.05;
  EXPECT_EQ(run_sweep(s, o).error, 2);
  for (const json& j : read_results(o.out_dir)) {
    EXPECT_EQ(j["outcome"], "error");
  }
  EXPECT_NE(read_results(o.out_dir)[1]["message"].get<std::string>().find("no result within 0.05 s (the case time limit)"),
            std::string::npos);
}

TEST(Runner, AResultsFolderOfAnotherSuiteIsRefusedAndLeftAsItWas) {
  const Suite s = small_suite();
  SweepOptions o;
  o.out_dir = temp_dir("other");
  o.jobs = 2;
  run_sweep(s, o);
  const std::string before = file_text(o.out_dir + "/results.jsonl");
  const std::string manifest = file_text(o.out_dir + "/sweep.json");
  const std::string path = temp_dir("suite2") + "/other.yaml";
  std::ofstream(path) << "name: other\ncases:\n  - generator: random_tiles\n    seeds: [5, 5]\n    steps: 2\n";
  o.resume = true;
  try {
    run_sweep(load_suite(path), o);
    ADD_FAILURE() << "accepted another suite's folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds results of another suite or other settings (suite 'small'"), std::string::npos)
        << e.what();
  }
  // Another shard of the same suite is refused too.
  o.shard_count = 2;
  EXPECT_THROW(run_sweep(s, o), InputError);
  EXPECT_EQ(file_text(o.out_dir + "/results.jsonl"), before);
  EXPECT_EQ(file_text(o.out_dir + "/sweep.json"), manifest);
  // Merging a folder whose shard is unfinished names it.
  const std::string sharded = temp_dir("unfinished");
  SweepOptions so;
  so.out_dir = sharded + "/shards/0";
  so.shard_count = 2;
  run_sweep(s, so);
  try {
    merge_shards(sharded);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 of 2 shards present"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace biped::sweep

namespace biped::sweep {
namespace {

// The command streams of a fixed set of walks (data/suites/command_hashes.yaml) against the hashes
// recorded in tests/sweep/data/command_hashes.tsv: a change meant to keep the controller's
// behaviour keeps them bit for bit. A change that is not meant to updates the file in a commit of
// its own, with the reason; on a mismatch this test prints the new file.
TEST(Runner, TheReferenceWalksKeepTheirCommandStreams) {
  const Suite s = load_suite(std::string(BIPED_SOURCE_DIR) + "/data/suites/command_hashes.yaml");
  std::map<std::string, std::string> want;
  std::ifstream in(std::string(BIPED_SOURCE_DIR) + "/tests/sweep/data/command_hashes.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    want[line.substr(0, tab)] = line.substr(tab + 1);
  }
  ASSERT_EQ(want.size(), s.cases.size()) << "the file and the suite list different walks";
  SweepOptions o;
  o.out_dir = temp_dir("hashes");
  o.jobs = 2;
  const SweepRun r = run_sweep(s, o);
  EXPECT_EQ(r.error, 0);
  std::string now;
  int differ = 0;
  for (const json& j : read_results(o.out_dir)) {
    const std::string id = j["id"].get<std::string>(), hash = j.value("command_hash", std::string("none"));
    now += id + "\t" + hash + "\n";
    if (want[id] != hash) {
      ++differ;
      ADD_FAILURE() << id << ": command_hash " << hash << ", recorded " << want[id];
    }
  }
  if (differ > 0) std::cout << "The walks' hashes now (tests/sweep/data/command_hashes.tsv):\n" << now;
}

}  // namespace
}  // namespace biped::sweep
