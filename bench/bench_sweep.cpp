// Sweep throughput: the same suite run with --jobs 1 and with --jobs N (default 2) in one run of
// this program, the wall times and their ratio, and the sum of the cases' wall times against
// the sweep's (the serial overhead). Also checks that both runs give the same results.
//   build/bench/bench_sweep [--suite data/suites/smoke.yaml] [--jobs 2]
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "bench/bench_util.h"
#include "sweep/runner.h"
#include "sweep/suite.h"

int main(int argc, char** argv) {
  using namespace biped;
  std::string suite_path = "data/suites/smoke.yaml";
  int jobs = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--suite")) suite_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--jobs")) jobs = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_sweep [--suite FILE] [--jobs N]\n");
      return 2;
    }
  }
  const sweep::Suite suite = sweep::load_suite(suite_path);
  const std::string base = std::filesystem::temp_directory_path().string() + "/bench_sweep";
  double wall[2] = {0, 0}, case_sum[2] = {0, 0};
  std::vector<std::string> lines[2];
  const int runs[2] = {1, jobs};
  for (int k = 0; k < 2; ++k) {
    const std::string dir = base + "/jobs" + std::to_string(runs[k]);
    std::filesystem::remove_all(dir);
    sweep::SweepOptions o;
    o.jobs = runs[k];
    o.out_dir = dir;
    const double t0 = bench::now_s();
    sweep::run_sweep(suite, o);
    wall[k] = bench::now_s() - t0;
    for (auto& r : sweep::read_results(dir)) {
      case_sum[k] += r["wall_time_s"].get<double>();
      r.erase("wall_time_s");
      lines[k].push_back(r.dump());
    }
    std::printf("  --jobs %d: %zu cases in %.2f s wall (cases' own wall time summed: %.2f s)\n", runs[k], suite.cases.size(), wall[k],
                case_sum[k]);
  }
  const bool same = lines[0] == lines[1];
  std::printf("| sweep of %s (%zu cases) | --jobs 1 %.2f s, --jobs %d %.2f s | throughput ratio %.2f | serial overhead at --jobs 1: %.1f %% | results %s |\n",
              suite_path.c_str(), suite.cases.size(), wall[0], jobs, wall[1], wall[0] / wall[1],
              100.0 * (wall[0] - case_sum[0]) / wall[0], same ? "identical" : "DIFFER");
  std::printf("RESULT sweep_throughput jobs=%d ratio=%.2f jobs1_s=%.2f jobsN_s=%.2f same=%s\n", jobs, wall[0] / wall[1], wall[0], wall[1],
              same ? "yes" : "no");
  return same ? 0 : 1;
}
