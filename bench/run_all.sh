#!/usr/bin/env bash
# Builds the benchmarks (Release, into ${BIPED_BUILD_DIR:-build}) and runs them all, then prints
# a Markdown table of the figures with the command that produced each.
#   bash bench/run_all.sh            # everything (bench_memory alone takes a few minutes)
#   bash bench/run_all.sh --quick    # without bench_memory and the 200-field sweep
# Every program prints its own detailed table too, kept in ${BIPED_BUILD_DIR:-build}/bench-NAME.txt.
# The figures depend on the machine's load: the load average is printed with each.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir=${BIPED_BUILD_DIR:-build}
quick=0
[[ "${1:-}" == "--quick" ]] && quick=1

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j2 --target biped bench_sim bench_controller bench_replay bench_memory bench_sweep bench_log_size bench_tune bench_mujoco

out="$build_dir/bench-results.txt"
: >"$out"
run() {  # run NAME ARGS...: runs one benchmark, shows its output, collects its RESULT lines
  local name=$1
  shift
  local cmd="$build_dir/bench/$name${*:+ $*}"
  echo "== $cmd  (load average $(cut -d' ' -f1-3 /proc/loadavg))"
  "$build_dir/bench/$name" "$@" | tee "$build_dir/bench-$name.txt"
  sed -n "s|^RESULT |CMD=$cmd\t|p" "$build_dir/bench-$name.txt" >>"$out"
}

run bench_sim --seconds 10 --repeats 3
# ODE against MuJoCo on the same model; a stub saying MuJoCo is absent when libmujoco-dev is not.
run bench_mujoco --seconds 10 --repeats 3
run bench_controller --repeats 3
run bench_replay --repeats 3
# The flat walk's log written again with other zstd levels (what the recorder's options would give).
"$build_dir/app/biped" walk --scenario data/scenarios/flat.yaml --out "$build_dir/bench-flat" --no-plots >/dev/null
run bench_log_size "$build_dir/bench-flat/walk.mcap" --levels -3,1,3,19 --repeats 3
run bench_sweep --suite data/suites/smoke.yaml --jobs 2
# The 200-field sweep of issue 32 (about 4 minutes; left out by --quick).
((quick)) || run bench_sweep --suite data/suites/throughput_fields.yaml --jobs 2
run bench_tune --repeats 3
((quick)) || run bench_memory

echo
echo "| figure | value | target | command |"
echo "| --- | --- | --- | --- |"
# Lines: CMD=<command>\t<figure> key=value key=value ...
awk -F'\t' 'BEGIN {
  title["sim_rtf"] = "simulation speed standing, sim s per wall s"
  title["sim_parts"] = "cost of the parts of one physics step standing, us"
  title["tick_us"] = "controller tick, us"
  title["walk_rtf"] = "flat walk closed loop, real-time factor"
  title["recorder"] = "flat walk log size (kB per simulated s) and recorder overhead (% of wall / CPU time)"
  title["replay"] = "replay of a flat walk, sim s per wall s"
  title["memory"] = "recording a 10-min walk"
  title["sweep_throughput"] = "sweep throughput, --jobs N against --jobs 1"
  title["log_options"] = "flat walk log written again (kB per simulated s, writer CPU ms per simulated s)"
  title["mujoco_ratio"] = "simulation speed standing, ODE / MuJoCo, same model, same run, sim s per wall s"
  title["tune"] = "biped tune thresholds over probe logs (paper_2cm / paper_3cm, noise seeds 101-105), best wall s"
  # Targets of issue 32 (and of the issues before it for the recorder and memory).
  target["sim_rtf"] = ">= 25 locked standing"
  target["sim_parts"] = "(where the step goes)"
  target["tick_us"] = "median <= 10, p99 <= 25 (locked)"
  target["walk_rtf"] = ">= 0.9 of bare stepping"
  target["recorder"] = "<= 250 kB per s (locked), overhead < 5 %"
  target["replay"] = ">= 400 on the flat walk"
  target["memory"] = "< 100 MB"
  target["sweep_throughput"] = "wall within 1.1x of walk CPU time / cores"
  target["mujoco_ratio"] = "informational"
}
{
  cmd = substr($1, 5); n = split($2, w, " "); fig = w[1]; tags = ""; vals = ""
  for (i = 2; i <= n; ++i) {
    if (split(w[i], kv, "=") < 2) { vals = vals (vals ? ", " : "") w[i]; continue }
    if (kv[1] == "upper_body" || kv[1] == "stepper" || kv[1] == "model") tags = tags (tags ? ", " : "") kv[2]
    else vals = vals (vals ? ", " : "") kv[1] " " kv[2]
  }
  label = ((fig in title) ? title[fig] : fig) (tags ? " (" tags ")" : "")
  printf "| %s | %s | %s | `%s` |\n", label, vals, ((fig in target) ? target[fig] : ""), cmd
}' "$out"
