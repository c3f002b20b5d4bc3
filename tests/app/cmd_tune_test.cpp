// `biped tune` run as a user would: `tune record` walks a suite with every case's log kept and
// the detection observing only (issue 27, item 1); `tune validate` walks a suite with tuned
// values and with the current ones and pairs them (item 5).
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

// Two noise seeds of paper_2cm, each walked with the current horizontal threshold and with a
// "tuned" one so high that the block is never detected: the same cases both ways, paired.
TEST(TuneCommand, ValidateWalksEveryCaseWithAndWithoutTheTunedValuesAndPairsThem) {
  const std::string dir = temp("validate");
  std::ofstream(dir + "/tuned.yaml") << "controller:\n  reactive:\n    horizontal_detect_m: 0.2\n";
  std::ofstream(dir + "/suite.yaml") << "name: check\nseeds:\n  fresh: [6001, 6002]\nvariants:\n  - name: method\n"
                                        "cases:\n  - generator: scenarios\n    name: paper\n    files: ["
                                     << BIPED_SOURCE_DIR << "/data/scenarios/paper_2cm.yaml]\n    noise_seeds: fresh\n";
  const Result r = run("tune validate " + dir + "/tuned.yaml " + dir + "/suite.yaml --jobs 2 --out " + dir + "/out");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 walks, current and tuned"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tuned: controller.reactive.horizontal_detect_m = 0.2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| variant | both | current only | variant only | neither | McNemar p |"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/out/report.md"));
  EXPECT_TRUE(fs::exists(dir + "/out/rates.png"));
  // Each case twice, the tuned one with the threshold: it never detects the block.
  std::ifstream in(dir + "/out/results.jsonl");
  std::string line;
  int current = 0, tuned = 0;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    const bool is_tuned = j["variant"] == "tuned";
    (is_tuned ? tuned : current) += 1;
    EXPECT_EQ(j["horizontal_contacts"].get<int>() == 0, is_tuned) << line;
  }
  EXPECT_EQ(current, 2);
  EXPECT_EQ(tuned, 2);
}

TEST(TuneCommand, ValidateRefusesAMissingEmptyOrBadTunedFileNamingIt) {
  const std::string dir = temp("validate_bad");
  const std::string suite = dir + "/suite.yaml";
  std::ofstream(suite) << "name: check\ncases:\n  - generator: scenarios\n    files: [" << BIPED_SOURCE_DIR
                       << "/data/scenarios/flat.yaml]\n";
  std::ofstream(dir + "/empty.yaml") << "";
  std::ofstream(dir + "/key.yaml") << "controller:\n  reactive:\n    horizontal_detect_mm: 0.01\n";
  std::ofstream(dir + "/value.yaml") << "controller:\n  reactive:\n    horizontal_detect_m: banana\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"missing.yaml", "missing.yaml: cannot open tuned parameter file"},
      {"empty.yaml", "empty.yaml: no parameters"},
      {"key.yaml", "key.yaml:3 (tuned): unknown key 'controller.reactive.horizontal_detect_mm'"},
      {"value.yaml", "value.yaml:3 (tuned): controller.reactive.horizontal_detect_m = banana: expected a number"}};
  for (const auto& [file, message] : cases) {
    const Result r = run("tune validate " + dir + "/" + file + " " + suite + " --out " + dir + "/out");
    EXPECT_EQ(r.code, 2) << file << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir + "/out/results.jsonl"));  // nothing walked
}

}  // namespace
