// `biped tune`: tuning the detection thresholds and the gains from recorded walks (issue 27).
// `biped tune record` walks a suite through the sweep engine with every case's log kept and the
// detection in observe-only mode (controller.reactive.observe_only): the logged admittance
// displacements and foot forces around each impact are free of the reaction they would trigger,
// and /truth says when and where each foot really touched something.
#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/config.h"
#include "base/input_error.h"
#include "cli/commands.h"
#include "sweep/runner.h"
#include "sweep/suite.h"

namespace biped::app {

void add_tune_command(CLI::App& cli, int& rc) {
  static std::string suite_path, out;
  static std::vector<std::string> sets;
  static int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  static bool resume = false;
  auto* cmd = cli.add_subcommand("tune", "Tune detection thresholds and gains from recorded walks (subcommands: record)");
  cmd->require_subcommand(1);
  auto* record = cmd->add_subcommand(
      "record", "Walk a suite with every case's log kept (DIR/logs) and the detection observing only, not acting");
  record->add_option("SUITE", suite_path, "suite YAML (data/suites/*.yaml)")->required();
  record->add_option("--out", out, "folder of the probe walks: results.jsonl and logs/")->required();
  record->add_option("--jobs", jobs, "cases at once (default: all cores)")->check(CLI::Range(1, 1024));
  record->add_option("--set", sets, "override key=value for every case (repeatable)");
  record->add_flag("--resume", resume, "keep the folder's walks and walk only the cases without one");
  record->callback([&rc] {
    std::vector<SetArg> overrides;
    for (const std::string& s : sets) overrides.push_back(parse_set_argument(s));
    overrides.push_back(parse_set_argument("controller.reactive.observe_only=true"));
    const sweep::Suite s = sweep::load_suite(suite_path, overrides);
    sweep::SweepOptions o;
    o.jobs = jobs;
    o.out_dir = out;
    o.resume = resume;
    o.log_dir = out + "/logs";
    std::printf("tune record %s: %zu probe walks (detection observing only), %d at once -> %s/logs\n", s.name.c_str(),
                s.cases.size(), jobs, out.c_str());
    std::fflush(stdout);
    const sweep::SweepRun r = sweep::run_sweep(s, o);
    std::printf("  %d walks: %d already done, %d walked, %d fell, %d time ran out, %d errors; logs %s/logs\n", r.total,
                r.skipped, r.walked, r.fell, r.timeout, r.error, out.c_str());
    rc = r.error > 0 ? 1 : 0;
  });
}

}  // namespace biped::app
