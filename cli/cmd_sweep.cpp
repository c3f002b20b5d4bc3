// `biped sweep`: closed-loop robustness sweeps of a suite (data/suites/*.yaml), N walks at once,
// resumable and shardable; `expand` (a case's scenario), `report` (Markdown and PNGs), `merge`
// (shards) and `submit --slurm` (a job array and its merge job). Bad input is an InputError
// (exit 2, handled by main).
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "base/input_error.h"
#include "sweep/report.h"
#include "sweep/runner.h"
#include "sweep/slurm.h"
#include "sweep/suite.h"

namespace biped::app {
namespace {

namespace fs = std::filesystem;

std::pair<int, int> parse_shard(const std::string& text) {
  int i = -1, n = -1;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &extra) != 2 || n < 1 || i < 0 || i >= n) {
    throw InputError("--shard " + text + ": expected I/N with 0 <= I < N (e.g. 0/2)");
  }
  return {i, n};
}

std::string default_out(const sweep::Suite& s) { return "runs/sweep/" + s.name; }

std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the path of the biped binary (/proc/self/exe): " + ec.message());
  return p.string();
}

}  // namespace

void add_sweep_command(CLI::App& cli, int& rc) {
  static std::string suite_path, out, shard = "0/1";
  static std::vector<std::string> sets;
  static int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  static bool resume = false, record = false;
  static double case_timeout = 0.0;
  auto* cmd = cli.add_subcommand(
      "sweep",
      "Walk every case of a suite closed loop, N at once, one JSON line per case in DIR/results.jsonl "
      "(subcommands: expand, report, merge, submit)");
  cmd->add_option("SUITE", suite_path, "suite YAML (data/suites/*.yaml)");
  cmd->add_option("--jobs", jobs, "cases at once (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", out, "results folder (default: runs/sweep/<suite name>)");
  cmd->add_option("--set", sets, "override key=value for every case, before each variant's own (repeatable)");
  cmd->add_option("--shard", shard, "run only shard I of N: the cases whose index % N == I (default 0/1)");
  cmd->add_flag("--resume", resume, "keep the folder's results and walk only the cases without one");
  cmd->add_flag("--record", record, "also write each case's walk log, DIR/logs/<case id, / as __>.mcap");
  cmd->add_option("--case-timeout", case_timeout,
                  "wall-clock limit of one case, s (default 30 + 10 x its simulated duration); past it the case is an error")
      ->check(CLI::Range(0.0, 1e6));
  cmd->callback([cmd, &rc] {
    if (!cmd->get_subcommands().empty()) return;
    if (suite_path.empty()) throw InputError("biped sweep: a SUITE file is needed (see biped sweep --help)");
    const auto [i, n] = parse_shard(shard);
    const sweep::Suite s = sweep::load_suite(suite_path, parse_set_arguments(sets));
    sweep::SweepOptions o;
    o.jobs = jobs;
    o.out_dir = out.empty() ? default_out(s) : out;
    o.shard_index = i;
    o.shard_count = n;
    o.resume = resume;
    o.case_timeout_s = case_timeout;
    o.progress = isatty(fileno(stderr)) != 0;
    if (record) o.log_dir = o.out_dir + "/logs";
    std::printf("sweep %s: %zu cases (%zu variants)%s, %d at once -> %s\n", s.name.c_str(), s.cases.size(), s.variants.size(),
                n > 1 ? (", shard " + shard).c_str() : "", jobs, o.out_dir.c_str());
    std::fflush(stdout);
    const sweep::SweepRun r = sweep::run_sweep(s, o);
    std::printf("  %d cases: %d already done, %d walked, %d fell, %d time ran out, %d errors; results %s/results.jsonl\n", r.total,
                r.skipped, r.walked, r.fell, r.timeout, r.error, o.out_dir.c_str());
    rc = 0;
  });

  static std::string case_id, expand_out;
  auto* expand = cmd->add_subcommand("expand", "List a suite's case ids, or write one case's scenario YAML (--case ID)");
  expand->add_option("SUITE", suite_path, "suite YAML")->required();
  expand->add_option("--case", case_id, "the case whose complete scenario to print (walk it with biped walk --scenario)");
  expand->add_option("--out", expand_out, "write the scenario to this file instead of stdout");
  expand->add_option("--set", sets, "override key=value for every case (as biped sweep)");
  expand->callback([&rc] {
    const sweep::Suite s = sweep::load_suite(suite_path, parse_set_arguments(sets));
    if (case_id.empty()) {
      for (const sweep::Case& c : s.cases) std::printf("%s\n", c.id.c_str());
      rc = 0;
      return;
    }
    const sweep::Case& c = sweep::find_case(s, case_id);
    if (expand_out.empty()) {
      std::fputs(c.scenario_yaml.c_str(), stdout);
    } else {
      std::ofstream f(expand_out);
      f << c.scenario_yaml;
      f.close();
      if (!f) throw InputError(expand_out + ": cannot write the scenario");
      std::printf("%s -> %s\n", c.id.c_str(), expand_out.c_str());
    }
    rc = 0;
  });

  static std::string report_dir, compare_dir, report_out;
  auto* report = cmd->add_subcommand(
      "report", "Markdown tables (rates with 95 % Wilson intervals, paired McNemar, falls, phase map) and PNGs of a results folder");
  report->add_option("DIR", report_dir, "results folder of biped sweep")->required();
  report->add_option("--compare", compare_dir, "a second results folder: paired comparison on the case ids both ran");
  report->add_option("--out", report_out, "folder for report.md and the PNGs (default: DIR)");
  report->callback([&rc] {
    const sweep::ReportInput a = sweep::read_report_input(report_dir);
    sweep::ReportInput b;
    if (!compare_dir.empty()) b = sweep::read_report_input(compare_dir);
    const std::string dir = report_out.empty() ? report_dir : report_out;
    const std::vector<std::string> figs = sweep::write_report_figures(a, dir);
    const std::string md = sweep::report_markdown(a, compare_dir.empty() ? nullptr : &b, figs);
    std::ofstream f(dir + "/report.md");
    f << md;
    f.close();
    if (!f) throw InputError(dir + "/report.md: cannot write");
    std::fputs(md.c_str(), stdout);
    rc = 0;
  });

  static std::string merge_dir;
  auto* merge = cmd->add_subcommand("merge", "Join the shards of DIR/shards/* into DIR/results.jsonl");
  merge->add_option("DIR", merge_dir, "results folder of biped sweep submit")->required();
  merge->callback([&rc] {
    const int n = sweep::merge_shards(merge_dir);
    std::printf("merged %d results into %s/results.jsonl\n", n, merge_dir.c_str());
    rc = 0;
  });

  static bool slurm = false, dry_run = false;
  static int shards = 1, cpus = 1;
  static std::string partition, time_limit, submit_out;
  auto* submit = cmd->add_subcommand(
      "submit", "Submit the sweep to Slurm: a job array (task i runs shard i of N) and a merge job after it (afterok)");
  submit->add_option("SUITE", suite_path, "suite YAML")->required();
  submit->add_flag("--slurm", slurm, "submit with sbatch (the only scheduler supported)");
  submit->add_option("--shards", shards, "array tasks")->check(CLI::Range(1, 100000));
  submit->add_option("--out", submit_out, "results folder (default: runs/sweep/<suite name>)");
  submit->add_option("--partition", partition, "Slurm partition (default: the cluster's)");
  submit->add_option("--time", time_limit, "time limit of each task (sbatch --time)");
  submit->add_option("--cpus-per-task", cpus, "cases at once in each task (default 1)")->check(CLI::Range(1, 1024));
  submit->add_option("--set", sets, "override key=value for every case (as biped sweep)");
  submit->add_flag("--dry-run", dry_run, "print the two batch scripts, submit nothing");
  submit->callback([&rc] {
    if (!slurm) throw InputError("biped sweep submit: --slurm is required (Slurm is the only scheduler supported)");
    const sweep::Suite s = sweep::load_suite(suite_path, parse_set_arguments(sets));  // checks the suite before anything is submitted
    sweep::SubmitOptions o;
    o.biped_path = self_path();
    o.suite_path = s.path;
    o.out_dir = fs::absolute(submit_out.empty() ? default_out(s) : submit_out).lexically_normal().string();
    o.work_dir = fs::current_path().string();
    o.shards = shards;
    o.cpus_per_task = cpus;
    o.partition = partition;
    o.time_limit = time_limit;
    o.sets = sets;
    std::error_code ec;
    if (!dry_run && (fs::exists(o.out_dir + "/shards", ec) || fs::exists(o.out_dir + "/results.jsonl", ec))) {
      throw InputError(o.out_dir + ": holds results already; use another --out (nothing was submitted or changed)");
    }
    if (dry_run) {
      const sweep::SlurmScripts sc = sweep::slurm_scripts(o);
      std::printf("# %s/slurm/sweep.sbatch\n%s\n# %s/slurm/merge.sbatch (sbatch --dependency=afterok:ARRAY_JOB)\n%s",
                  o.out_dir.c_str(), sc.array.c_str(), o.out_dir.c_str(), sc.merge.c_str());
      rc = 0;
      return;
    }
    const auto [array_id, merge_id] = sweep::submit_to_slurm(o);
    std::printf("sweep %s: %zu cases in %d shards -> %s\narray job %s\nmerge job %s\n", s.name.c_str(), s.cases.size(), shards,
                o.out_dir.c_str(), array_id.c_str(), merge_id.c_str());
    rc = 0;
  });
}

}  // namespace biped::app
