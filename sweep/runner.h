// Running a suite's cases closed loop, N at once, into a results folder:
//
//   DIR/sweep.json     the suite, its fingerprint, the shard, the build (checked on --resume)
//   DIR/results.jsonl  one JSON line per finished case (appended as cases finish; sorted by the
//                      case order once every case of the shard is done)
//
// Each case runs in a child process (fork), so a crash, a hang past the case time limit or a
// simulator abort is that case's `error` and the sweep goes on; a killed sweep rerun with resume
// redoes only the cases without a line. A case's result depends only on the case and the binary:
// not on the number of jobs, the shard or the order of finishing.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/walk_loop.h"
#include "sweep/suite.h"

namespace biped::sweep {

/// How to run a sweep.
struct SweepOptions {
  int jobs = 1;                 ///< cases at once, >= 1
  std::string out_dir;          ///< results folder
  int shard_index = 0;          ///< this run walks the cases with index % shard_count == shard_index
  int shard_count = 1;
  bool resume = false;          ///< keep DIR's results and walk only the cases without one
  /// Wall-clock limit of one case, s; 0: 30 s + 10 x the scenario's simulated duration.
  double case_timeout_s = 0.0;
  bool progress = false;        ///< a progress line on stderr
  /// Each case's walk log (MCAP) into this folder, as case_log_name(id); empty: no logs (the
  /// results are the same either way).
  std::string log_dir;
  /// /truth (and /tf) in those logs every this many control ticks [1, 200]
  /// (app::WalkOptions::truth_period_ticks); probe walks for tuning take 1, so that the true
  /// contact times are known to the control tick.
  int truth_period_ticks = app::WalkOptions{}.truth_period_ticks;
};

/// The log file name of case `id` in SweepOptions::log_dir: the id with '/' as "__", ".mcap".
std::string case_log_name(const std::string& id);

/// What a run did.
struct SweepRun {
  int total = 0;      ///< cases of the shard
  int skipped = 0;    ///< already in the results (resume)
  int walked = 0, fell = 0, timeout = 0, error = 0;  ///< of the cases run now
};

/// The identity line of a results folder (sweep.json).
nlohmann::ordered_json manifest(const Suite& suite, int shard_index, int shard_count);

/// Checks that `dir` holds results of this suite and shard (sweep.json); throws InputError naming
/// the folder and what differs. A folder without sweep.json passes.
void check_manifest(const std::string& dir, const nlohmann::ordered_json& expected);

/// Runs the cases of the shard; throws InputError for a bad folder (another suite's results, results
/// present without resume, unwritable).
SweepRun run_sweep(const Suite& suite, const SweepOptions& options);

/// Walks one case in this process and returns its result line (without wall_time_s). `summary`
/// receives the walk's summary when not null.
nlohmann::ordered_json walk_case(const Case& c, app::WalkSummary* summary = nullptr, const std::string& log_path = "",
                                 int truth_period_ticks = app::WalkOptions{}.truth_period_ticks);

/// The result line of a case from its walk's summary: id, variant, outcome (walked / fell /
/// timeout), the summary's figures, the first collision and, for the phase map, its cell.
nlohmann::ordered_json result_line(const Case& c, const app::WalkSummary& s);

/// A result line for a case that did not finish: outcome error with the message.
nlohmann::ordered_json error_line(const Case& c, const std::string& message);

/// Reads DIR/results.jsonl: every complete line (a line cut by a kill is dropped). Throws
/// InputError for a line that is not a result (naming the file and line number).
std::vector<nlohmann::ordered_json> read_results(const std::string& dir);

/// Writes results sorted by their "index" to DIR/results.jsonl (through a temporary file).
void write_results(const std::string& dir, std::vector<nlohmann::ordered_json> results);

/// Joins DIR/shards/*/ into DIR (sweep.json and sorted results.jsonl). Throws InputError when a
/// shard is missing, incomplete or of another suite. Returns the number of results.
int merge_shards(const std::string& dir);

}  // namespace biped::sweep
