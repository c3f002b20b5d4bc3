#include "sweep/slurm.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base/input_error.h"

namespace biped::sweep {
namespace {

namespace fs = std::filesystem;

std::string header(const std::string& name, const SubmitOptions& o) {
  std::string s = "#!/bin/bash\n#SBATCH --job-name=" + name + "\n#SBATCH --chdir=" + o.work_dir + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time_limit.empty()) s += "#SBATCH --time=" + o.time_limit + "\n";
  return s;
}

// Runs a command, returns (exit status, stdout + stderr).
std::pair<int, std::string> run(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {-1, "cannot run " + cmd};
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

std::string shell_quote(const std::string& w) {
  std::string s = "'";
  for (char c : w) {
    if (c == '\'') s += "'\\''";
    else s += c;
  }
  return s + "'";
}

SlurmScripts slurm_scripts(const SubmitOptions& o) {
  SlurmScripts s;
  const std::string n = std::to_string(o.shards);
  s.array = header("biped-sweep", o);
  s.array += "#SBATCH --array=0-" + std::to_string(o.shards - 1) + "\n";
  s.array += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  s.array += "#SBATCH --output=" + o.out_dir + "/slurm/shard-%a.out\n";
  s.array += "# Shard i of " + n + " of the sweep, into " + o.out_dir + "/shards/i; rerun safely (--resume).\n";
  s.array += "set -euo pipefail\n";
  s.array += "exec " + shell_quote(o.biped_path) + " sweep " + shell_quote(o.suite_path) + " --shard \"${SLURM_ARRAY_TASK_ID}/" + n +
             "\" --out " + shell_quote(o.out_dir + "/shards/") + "\"${SLURM_ARRAY_TASK_ID}\" --jobs \"${SLURM_CPUS_PER_TASK:-" +
             std::to_string(o.cpus_per_task) + "}\" --resume";
  for (const std::string& set : o.sets) s.array += " --set " + shell_quote(set);
  s.array += "\n";
  s.merge = header("biped-sweep-merge", o);
  s.merge += "#SBATCH --cpus-per-task=1\n";
  s.merge += "#SBATCH --output=" + o.out_dir + "/slurm/merge.out\n";
  s.merge += "# Joins the shards into " + o.out_dir + "/results.jsonl once every array task succeeded.\n";
  s.merge += "set -euo pipefail\n";
  s.merge += "exec " + shell_quote(o.biped_path) + " sweep merge " + shell_quote(o.out_dir) + "\n";
  return s;
}

std::pair<std::string, std::string> submit_to_slurm(const SubmitOptions& o) {
  const SlurmScripts s = slurm_scripts(o);
  std::error_code ec;
  fs::create_directories(o.out_dir + "/slurm", ec);
  if (ec) throw InputError(o.out_dir + "/slurm: cannot create (" + ec.message() + ")");
  const std::string array_path = o.out_dir + "/slurm/sweep.sbatch", merge_path = o.out_dir + "/slurm/merge.sbatch";
  for (const auto& [path, text] : {std::pair{array_path, s.array}, std::pair{merge_path, s.merge}}) {
    std::ofstream out(path);
    out << text;
    if (!out) throw InputError(path + ": cannot write");
  }
  auto job_id = [](const std::string& out) {
    const std::string t = trim(out);
    const std::size_t nl = t.find_last_of('\n');
    std::string last = nl == std::string::npos ? t : t.substr(nl + 1);
    const std::size_t semi = last.find(';');
    if (semi != std::string::npos) last = last.substr(0, semi);
    for (char c : last) {
      if (c < '0' || c > '9') return std::string();
    }
    return last;
  };
  const auto [rc1, out1] = run("sbatch --parsable " + shell_quote(array_path));
  const std::string id1 = job_id(out1);
  if (rc1 != 0 || id1.empty()) throw InputError("sbatch " + array_path + " failed (exit " + std::to_string(rc1) + "): " + trim(out1));
  const auto [rc2, out2] = run("sbatch --parsable --dependency=afterok:" + id1 + " " + shell_quote(merge_path));
  const std::string id2 = job_id(out2);
  if (rc2 != 0 || id2.empty()) {
    throw InputError("sbatch " + merge_path + " failed (exit " + std::to_string(rc2) + "): " + trim(out2) + " (array job " + id1 +
                     " is submitted: scancel " + id1 + " to withdraw it)");
  }
  return {id1, id2};
}

}  // namespace biped::sweep
