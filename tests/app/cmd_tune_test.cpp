// `biped tune` run as a user would: `tune record` walks a suite with every case's log kept and
// the detection observing only (issue 27, item 1).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_biped.h"

namespace {

namespace fs = std::filesystem;

using Result = biped::test_support::CommandResult;

Result run(const std::string& args) { return biped::test_support::run_biped(args); }

std::string temp(const std::string& name) {
  const std::string d = std::string(BIPED_BINARY_DIR) + "/cmd_tune_test/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(TuneCommand, RecordKeepsEachProbeWalksLogWithTheDetectionObservingOnly) {
  const std::string dir = temp("record");
  const std::string suite = dir + "/probe.yaml";
  std::ofstream(suite) << "name: probe\nvariants:\n  - name: method\ncases:\n  - generator: scenarios\n    name: paper\n"
                          "    files: [" << BIPED_SOURCE_DIR << "/data/scenarios/paper_2cm.yaml]\n";
  const Result r = run("tune record " + suite + " --jobs 1 --out " + dir + "/walks");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 walks: 0 already done"), std::string::npos) << r.output;
  const std::string log = dir + "/walks/logs/paper__paper_2cm__method.mcap";
  ASSERT_TRUE(fs::exists(log)) << r.output;
  EXPECT_EQ(run("doctor " + log).code, 0);
  // The block is hit and logged, and nothing reacts: the landing keeps its place (no stop at
  // the block, no early landing), unlike the method's walk of the same scenario.
  std::ifstream in(dir + "/walks/results.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_GE(j["horizontal_contacts"].get<int>(), 1) << line;
  EXPECT_EQ(j["early_landings"].get<int>(), 0) << line;
  const Result p = run("params controller.reactive.observe_only");
  EXPECT_EQ(p.code, 0) << p.output;
}

TEST(TuneCommand, RecordWithoutAnOutputFolderIsRefused) {
  const Result r = run("tune record data/suites/smoke.yaml");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

}  // namespace
