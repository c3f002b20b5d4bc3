// `biped sweep` run as a user would: the smoke suite end to end (sweep, report, expand and walk
// a case alone to the same command stream, dry-run submission), and bad input with exit 2.
#include <gtest/gtest.h>

#include "tests/support/run_biped.h"
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

using Result = biped::test_support::CommandResult;

Result run(const std::string& args) { return biped::test_support::run_biped(args); }

std::string temp(const std::string& name) {
  const std::string d = std::string(BIPED_BINARY_DIR) + "/cmd_sweep_test/" + name;
  fs::remove_all(d);
  fs::create_directories(fs::path(d).parent_path());
  return d;
}

void expect_bad(const Result& r, std::initializer_list<const char*> needles) {
  EXPECT_EQ(r.code, 2) << r.output;
  for (const char* n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << "missing '" << n << "' in: " << r.output;
}

TEST(SweepCommand, SmokeSuiteReportAndACaseWalkedAlone) {
  const std::string out = temp("smoke");
  const Result r = run("sweep data/suites/smoke.yaml --jobs 2 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("12 cases: 0 already done"), std::string::npos) << r.output;
  const Result rep = run("sweep report " + out);
  ASSERT_EQ(rep.code, 0) << rep.output;
  EXPECT_NE(rep.output.find("## Walked rate per variant"), std::string::npos);
  EXPECT_NE(rep.output.find("## Collision phase map"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/report.md"));
  EXPECT_TRUE(fs::exists(out + "/rates.png"));
  EXPECT_TRUE(fs::exists(out + "/phase_map_method.png"));
  // A case expanded and walked alone gives the command stream the sweep recorded.
  const std::string id = "fields/2/no_swing_replan";
  ASSERT_EQ(run("sweep expand data/suites/smoke.yaml --case " + id + " --out " + out + "/case.yaml").code, 0);
  const Result w = run("walk --scenario " + out + "/case.yaml --out " + out + "/alone --no-record --no-plots");
  ASSERT_TRUE(w.code == 0 || w.code == 3) << w.output;
  std::ifstream sj(out + "/alone/summary.json");
  const auto summary = nlohmann::json::parse(sj);
  // summary.json writes command_hash as the 16-hex-digit string sweep results use.
  ASSERT_TRUE(summary["command_hash"].is_string()) << summary["command_hash"];
  const std::string hex = summary["command_hash"].get<std::string>();
  EXPECT_EQ(hex.size(), 16u) << hex;
  std::ifstream rs(out + "/results.jsonl");
  std::string line;
  bool found = false;
  while (std::getline(rs, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j["id"] == id) {
      found = true;
      EXPECT_EQ(j["command_hash"], hex);
    }
  }
  EXPECT_TRUE(found);
  // The listing has every id.
  const Result ids = run("sweep expand data/suites/smoke.yaml");
  EXPECT_NE(ids.output.find("phase_map/right/h0.02/p0.6/clean/method\n"), std::string::npos) << ids.output;
  // Rerun without --resume: refused, nothing lost.
  expect_bad(run("sweep data/suites/smoke.yaml --out " + out), {"holds 12 results", "--resume"});
  EXPECT_EQ(run("sweep data/suites/smoke.yaml --resume --out " + out).code, 0);
  // Another suite into the same folder: refused.
  expect_bad(run("sweep data/suites/slurm_test.yaml --resume --out " + out), {"another suite", "'smoke'"});
}

TEST(SweepCommand, SubmitDryRunPrintsTheScripts) {
  const std::string out = temp("dry");
  const Result r = run("sweep submit data/suites/slurm_test.yaml --slurm --shards 3 --dry-run --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("#SBATCH --array=0-2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sweep merge"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/shards"));
  expect_bad(run("sweep submit data/suites/slurm_test.yaml --shards 3"), {"--slurm is required"});
}

TEST(SweepCommand, BadInput) {
  expect_bad(run("sweep no/such/suite.yaml"), {"no/such/suite.yaml: no such suite file"});
  expect_bad(run("sweep data/suites/smoke.yaml --shard 2/2"), {"--shard 2/2: expected I/N with 0 <= I < N"});
  expect_bad(run("sweep data/suites/smoke.yaml --shard x"), {"--shard x"});
  expect_bad(run("sweep data/suites/smoke.yaml --jobs 0"), {"--jobs"});
  expect_bad(run("sweep data/suites/smoke.yaml --set controller.reactive.swing_replann=false"), {"swing_replann"});
  expect_bad(run("sweep expand data/suites/smoke.yaml --case nope"), {"no case 'nope'"});
  expect_bad(run("sweep report /no/such/dir"), {"/no/such/dir: no such results folder"});
  expect_bad(run("sweep merge /no/such/dir"), {"no shards/ folder"});
  expect_bad(run("sweep"), {"a SUITE file is needed"});
}

}  // namespace
