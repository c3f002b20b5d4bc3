// `biped sweep submit --slurm`: a sweep as a Slurm job array (task i runs shard i of N into
// DIR/shards/i) and a merge job that runs after every task succeeded (afterok).
#pragma once

#include <string>
#include <vector>

namespace biped::sweep {

/// What to submit.
struct SubmitOptions {
  std::string biped_path;   ///< absolute path of the biped binary the tasks run
  std::string suite_path;   ///< absolute path of the suite
  std::string out_dir;      ///< absolute results folder
  std::string work_dir;     ///< the tasks' working directory (absolute)
  int shards = 1;           ///< array tasks, >= 1
  int cpus_per_task = 1;    ///< cases at once in each task
  std::string partition;    ///< empty: the cluster's default
  std::string time_limit;   ///< sbatch --time (minutes, or D-HH:MM:SS); empty: the partition's
  std::vector<std::string> sets;  ///< `--set` arguments of every task
};

/// The two batch scripts.
struct SlurmScripts {
  std::string array;  ///< the job array: task i runs `biped sweep SUITE --shard i/N --out DIR/shards/i --resume`
  std::string merge;  ///< `biped sweep merge DIR`
};

/// The scripts for these options (outputs in DIR/slurm/).
SlurmScripts slurm_scripts(const SubmitOptions& options);

/// A word quoted for bash (single quotes).
std::string shell_quote(const std::string& word);

/// Writes DIR/slurm/sweep.sbatch and merge.sbatch, submits the array with `sbatch --parsable`,
/// then the merge with --dependency=afterok:ARRAY; returns the two job ids. Throws InputError
/// with sbatch's message when a submission fails.
std::pair<std::string, std::string> submit_to_slurm(const SubmitOptions& options);

}  // namespace biped::sweep
