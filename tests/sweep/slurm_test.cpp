// The Slurm batch scripts: a job array whose task i runs shard i of N (resumable), a merge
// script, and shell quoting. The real cluster is exercised by slurm_sweep_test.sh.
#include "sweep/slurm.h"

#include <gtest/gtest.h>

namespace biped::sweep {
namespace {

SubmitOptions options() {
  SubmitOptions o;
  o.biped_path = "/opt/biped dir/biped";
  o.suite_path = "/work/suites/it's.yaml";
  o.out_dir = "/data/out";
  o.work_dir = "/work";
  o.shards = 3;
  o.cpus_per_task = 2;
  o.partition = "debug";
  o.time_limit = "10";
  o.sets = {"controller.reactive.phase_gains=false"};
  return o;
}

TEST(Slurm, ArrayTaskIRunsShardIOfNIntoItsOwnFolder) {
  const SlurmScripts s = slurm_scripts(options());
  EXPECT_NE(s.array.find("#SBATCH --array=0-2\n"), std::string::npos) << s.array;
  EXPECT_NE(s.array.find("#SBATCH --partition=debug\n"), std::string::npos);
  EXPECT_NE(s.array.find("#SBATCH --time=10\n"), std::string::npos);
  EXPECT_NE(s.array.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(s.array.find("#SBATCH --chdir=/work\n"), std::string::npos);
  EXPECT_NE(s.array.find("#SBATCH --output=/data/out/slurm/shard-%a.out\n"), std::string::npos);
  EXPECT_NE(s.array.find("exec '/opt/biped dir/biped' sweep '/work/suites/it'\\''s.yaml' --shard \"${SLURM_ARRAY_TASK_ID}/3\" "
                         "--out '/data/out/shards/'\"${SLURM_ARRAY_TASK_ID}\" --jobs \"${SLURM_CPUS_PER_TASK:-2}\" --resume "
                         "--set 'controller.reactive.phase_gains=false'\n"),
            std::string::npos)
      << s.array;
  EXPECT_NE(s.merge.find("exec '/opt/biped dir/biped' sweep merge '/data/out'\n"), std::string::npos) << s.merge;
  EXPECT_NE(s.merge.find("#SBATCH --output=/data/out/slurm/merge.out\n"), std::string::npos);
  EXPECT_EQ(s.merge.find("--array"), std::string::npos);
}

TEST(Slurm, NoPartitionOrTimeLeavesTheClustersDefaults) {
  SubmitOptions o = options();
  o.partition.clear();
  o.time_limit.clear();
  const SlurmScripts s = slurm_scripts(o);
  EXPECT_EQ(s.array.find("--partition"), std::string::npos);
  EXPECT_EQ(s.array.find("--time"), std::string::npos);
}

TEST(Slurm, ShellQuoteSurvivesQuotesAndBlanks) {
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
}

}  // namespace
}  // namespace biped::sweep
