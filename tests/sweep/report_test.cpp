// Sweep reports from synthetic results: rates with Wilson intervals, the paired McNemar table
// within a sweep and against another folder, falls by class, the phase map, and the figures.
#include "sweep/report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/input_error.h"
#include "sweep/runner.h"

namespace biped::sweep {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

json line(std::size_t index, const std::string& group, const std::string& variant, const std::string& outcome) {
  json j;
  j["id"] = group + "/" + variant;
  j["index"] = index;
  j["group"] = group;
  j["entry"] = "fields";
  j["generator"] = "random_tiles";
  j["variant"] = variant;
  j["seed_set"] = "fresh";
  j["seed"] = 1;
  j["outcome"] = outcome;
  j["message"] = outcome == "error" ? "killed by signal 11" : "";
  j["collision"] = nullptr;
  if (outcome == "fell") {
    j["fall"] = {{"direction", "left"}, {"start_phase", "single support (right swings)"}, {"after_last_step", false}};
    j["fall_time_s"] = 5.0;
  } else {
    j["fall"] = nullptr;
  }
  return j;
}

// 10 fields: A walks 9 of them, B 4 (B walks one that A does not), one error for B.
ReportInput sample() {
  ReportInput in;
  in.dir = "sample";
  in.manifest = {{"kind", "biped sweep results"}, {"suite", "sample"}, {"cases", 20}};
  for (int i = 0; i < 10; ++i) {
    const std::string g = "fields/" + std::to_string(i);
    in.results.push_back(line(2 * i, g, "A", i == 0 ? "fell" : "walked"));
    in.results.push_back(line(2 * i + 1, g, "B", i == 9 ? "error" : (i < 4 ? "walked" : (i == 0 ? "walked" : "fell"))));
  }
  in.results[1]["outcome"] = "walked";  // field 0: B walks where A fell
  in.results[1]["fall"] = nullptr;
  return in;
}

TEST(Report, RatesWithIntervalsAndThePairedTable) {
  const std::string md = report_markdown(sample(), nullptr, {});
  EXPECT_NE(md.find("| A | all | 9 / 10 | 1 | 0 | 0 | 90.0 % (59.6-98.2 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | all | 4 / 9 | 5 | 0 | 1 |"), std::string::npos) << md;
  // Paired on the 9 fields both ran: both 3 (1-3), A only 5 (4-8), B only 1 (0), neither 0.
  EXPECT_NE(md.find("| B | 3 | 5 | 1 | 0 | 0.219 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| A | sideways in single support, over the stance foot's outer edge | 1 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("`fields/9/B`: killed by signal 11"), std::string::npos);
  EXPECT_NE(md.find("20 of 20 cases"), std::string::npos);
}

TEST(Report, PairedPerGeneratorEntry) {
  ReportInput in = sample();
  for (json& r : in.results) {
    if (r["group"].get<std::string>() >= "fields/5") r["entry"] = "maps";
  }
  const std::string md = report_markdown(in, nullptr, {});
  // fields 0-4: both 3 (1-3), A only 1 (4), B only 1 (0); fields 5-8: A only 4 (9 is B's error).
  EXPECT_NE(md.find("| fields | B | 3 | 1 | 1 | 0 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| maps | B | 0 | 4 | 0 | 0 | 0.125 |"), std::string::npos) << md;
}

TEST(Report, ComparedWithAnotherFolderOnTheIdsBothRan) {
  ReportInput a = sample(), b = sample();
  b.dir = "other";
  for (json& r : b.results) {
    if (r["variant"] == "A") r["outcome"] = "walked";
  }
  const std::string md = report_markdown(a, &b, {});
  // A: this folder walks 9 of 10, the other 10: the other walks field 0 alone.
  EXPECT_NE(md.find("| A | 10 | 9 | 10 | 9 | 0 | 1 | 0 | 1 |"), std::string::npos) << md;
}

TEST(Report, PhaseMapTableAndFigures) {
  ReportInput in;
  in.dir = ::testing::TempDir() + "sweep_report_test";
  fs::create_directories(in.dir);
  in.manifest = {{"kind", "biped sweep results"}, {"suite", "pm"}, {"cases", 4}};
  std::size_t i = 0;
  for (double h : {0.02, 0.03}) {
    for (double p : {0.2, 0.6}) {
      json j = line(i++, "phase_map/right/h/p", "method", h > 0.025 && p < 0.5 ? "fell" : "walked");
      j["generator"] = "phase_map";
      j["entry"] = "phase_map";
      j["phase_map"] = {{"foot", "right"}, {"block_height_m", h}, {"phase", p}, {"noise", false}};
      j["collision"] = p < 0.5 ? json{{"released", h < 0.025}} : json(nullptr);
      in.results.push_back(j);
    }
  }
  const std::string md = report_markdown(in, nullptr, {"phase_map_method.png"});
  EXPECT_NE(md.find("| 2.0 | 1/1 r1 | 1/1 n1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3.0 | 0/1 h1 | 1/1 n1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("![phase_map_method.png](phase_map_method.png)"), std::string::npos);
  const std::vector<std::string> figs = write_report_figures(in, in.dir);
  ASSERT_EQ(figs.size(), 2u);
  EXPECT_EQ(figs[0], "rates.png");
  EXPECT_EQ(figs[1], "phase_map_method.png");
  for (const std::string& f : figs) EXPECT_GT(fs::file_size(in.dir + "/" + f), 1000u);
}

TEST(Report, FallClasses) {
  json j;
  j["fall"] = {{"direction", "forward"}, {"start_phase", "double support"}};
  EXPECT_EQ(fall_class(j), "forward");
  j["fall"] = {{"direction", "right"}, {"start_phase", "single support (right swings)"}};
  EXPECT_EQ(fall_class(j), "sideways in single support, toward the swinging foot");
  j["fall"] = {{"direction", "left"}, {"start_phase", "double support"}};
  EXPECT_EQ(fall_class(j), "sideways, started in double support");
  j["fall"] = nullptr;
  EXPECT_EQ(fall_class(j), "");
}

TEST(Report, AFolderWithoutResultsIsNamed) {
  const std::string dir = ::testing::TempDir() + "sweep_report_empty";
  fs::create_directories(dir);
  try {
    read_report_input(dir);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.json: missing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_report_input(dir + "/nope"), InputError);
}

}  // namespace
}  // namespace biped::sweep
