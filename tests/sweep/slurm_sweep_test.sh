#!/usr/bin/env bash
#
# slurm_sweep_test.sh BIPED_BINARY - end-to-end test of `biped sweep submit --slurm`.
#
# Run from the repository root (ctest does: bash tests/sweep/slurm_sweep_test.sh build/app/biped).
# 1. Starts a real one-node Slurm cluster under a temporary folder
#    (tests/support/slurm_cluster.sh); it is stopped and the folder removed on any exit.
# 2. Submits data/suites/slurm_test.yaml as a 3-shard array job plus a merge job
#    (`biped sweep submit ... --slurm --shards 3`), parses `array job <ID>` and
#    `merge job <ID>` from its output, and waits (at most 300 s) until both have left the queue.
#    Every job must end COMPLETED; the merge job must have written results.jsonl and
#    slurm/merge.out.
# 3. Runs the same suite locally (`biped sweep ... --jobs 2`).
# 4. Requires the two results.jsonl to hold the same cases (by "id") with the same values, bit
#    for bit as text after json.dumps(sort_keys=True), ignoring only "wall_time_s".
# Prints `slurm_sweep_test: PASS (N cases)` and exits 0, or says what failed and exits non-zero.
# Slurm or munge missing, or not being root, is a failure, not a skip.

set -euo pipefail

readonly SUITE=data/suites/slurm_test.yaml
readonly SHARDS=3
readonly WAIT_S=300

log() { echo "slurm_sweep_test: $*"; }
fail() {
    echo "slurm_sweep_test: FAIL: $*" >&2
    exit 1
}

if (($# != 1)); then
    echo "usage: bash tests/sweep/slurm_sweep_test.sh BIPED_BINARY (from the repository root)" >&2
    exit 2
fi
[[ -f $1 && -x $1 ]] || fail "biped binary '$1' is not an executable file"
# Absolute, since the Slurm jobs run it too.
BIPED=$(cd "$(dirname "$1")" && pwd -P)/$(basename "$1")
[[ -f $SUITE ]] || fail "$SUITE not found (run from the repository root; cwd is $PWD)"
command -v python3 >/dev/null || fail "python3 not found (needed to compare the results)"

# shellcheck source=tests/support/slurm_cluster.sh
source "$(dirname "${BASH_SOURCE[0]}")/../support/slurm_cluster.sh"

tmp=$(mktemp -d)
cleanup() {
    local rc=$?
    if ! slurm_cluster_stop; then
        echo "slurm_sweep_test: FAIL: could not stop the Slurm cluster under $tmp" >&2
        ((rc != 0)) || rc=1
    fi
    rm -rf "$tmp"
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# What the cluster did: job states, the jobs' output files, the daemons' logs.
print_cluster_diagnostics() {
    local f
    echo "----- job states (squeue -t all) -----" >&2
    squeue -h -t all --jobs="$array_id,$merge_id" -o '%i %T %r' >&2 || true
    for f in "$tmp"/cluster/slurm/*.out "$tmp"/cluster/slurm/*.err; do
        [[ -f $f ]] || continue
        echo "----- $f -----" >&2
        tail -n 100 "$f" >&2
    done
    slurm_cluster_print_logs
}

# --- 1. cluster -------------------------------------------------------------------------------
start_s=$SECONDS
slurm_cluster_start "$tmp" || fail "could not start the Slurm cluster (see above)"
log "Slurm cluster up in $((SECONDS - start_s)) s (SLURM_CONF=$SLURM_CONF)"

# --- 2. submit and wait -----------------------------------------------------------------------
array_id='' merge_id=''
set +e
submit_out=$("$BIPED" sweep submit "$SUITE" --slurm --shards "$SHARDS" --out "$tmp/cluster" \
    --partition debug --time 10 2>&1)
submit_rc=$?
set -e
printf '%s\n' "$submit_out" | sed 's/^/  submit| /'
((submit_rc == 0)) || fail "biped sweep submit exited $submit_rc"
array_id=$(sed -nE 's/^array job ([0-9]+)[[:space:]]*$/\1/p' <<<"$submit_out")
merge_id=$(sed -nE 's/^merge job ([0-9]+)[[:space:]]*$/\1/p' <<<"$submit_out")
[[ $array_id =~ ^[0-9]+$ ]] || fail "no single 'array job <ID>' line in the submit output"
[[ $merge_id =~ ^[0-9]+$ ]] || fail "no single 'merge job <ID>' line in the submit output"
log "array job $array_id, merge job $merge_id submitted; waiting (at most $WAIT_S s)"

# The ids go as --jobs=LIST: squeue documents -j's argument as optional (`-jLIST`, not
# `-j LIST`). Without -t, squeue lists only jobs not yet finished (pending, running, ...).
wait_start_s=$SECONDS
while :; do
    if ! queued=$(squeue -h --jobs="$array_id,$merge_id" -o '%i %T %r' 2>&1); then
        # Once slurmctld has purged finished jobs (MinJobAge, 300 s) their ids are invalid.
        [[ $queued == *"Invalid job id"* ]] && break
        print_cluster_diagnostics
        fail "squeue failed: $queued"
    fi
    [[ -z $queued ]] && break
    if [[ $queued == *DependencyNeverSatisfied* ]]; then
        print_cluster_diagnostics
        fail "a job's dependency can never be satisfied (a job it waits for failed)"
    fi
    if ((SECONDS - wait_start_s >= WAIT_S)); then
        print_cluster_diagnostics
        fail "jobs still queued after $WAIT_S s: $(tr '\n' ' ' <<<"$queued")"
    fi
    sleep 2
done
log "jobs left the queue after $((SECONDS - wait_start_s)) s"

states=$(squeue -h -t all --jobs="$array_id,$merge_id" -o '%i %T' 2>/dev/null || true)
printf '%s\n' "$states" | sed '/^$/d; s/^/  job| /'
not_completed=$(awk '$2 != "COMPLETED"' <<<"$states")
if [[ -n $not_completed ]]; then
    print_cluster_diagnostics
    fail "jobs that did not complete: $(tr '\n' ' ' <<<"$not_completed")"
fi
if [[ ! -s $tmp/cluster/results.jsonl || ! -f $tmp/cluster/slurm/merge.out ]]; then
    print_cluster_diagnostics
    [[ -f $tmp/cluster/slurm/merge.out ]] ||
        fail "the merge job's output $tmp/cluster/slurm/merge.out is missing"
    fail "the merge job did not write $tmp/cluster/results.jsonl (missing or empty)"
fi

# --- 3. the same suite locally ----------------------------------------------------------------
set +e
local_out=$("$BIPED" sweep "$SUITE" --jobs 2 --out "$tmp/local" 2>&1)
local_rc=$?
set -e
if ((local_rc != 0)); then
    printf '%s\n' "$local_out" | tail -n 50 | sed 's/^/  local| /' >&2
    fail "local biped sweep exited $local_rc"
fi
[[ -s $tmp/local/results.jsonl ]] || fail "the local sweep did not write $tmp/local/results.jsonl"

# --- 4. compare -------------------------------------------------------------------------------
cases=$(python3 - "$tmp/cluster/results.jsonl" "$tmp/local/results.jsonl" <<'PY'
import difflib, json, sys

def load(path):
    """{id: json.dumps(case without wall_time_s, sort_keys=True)}; exits on a malformed file."""
    cases = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            where = f"{path}:{n}"
            try:
                case = json.loads(line)
            except ValueError as e:
                sys.exit(f"{where}: not a JSON line: {e}")
            if not isinstance(case, dict) or "id" not in case:
                sys.exit(f"{where}: not a JSON object with an \"id\"")
            if "wall_time_s" not in case:
                sys.exit(f"{where}: case {case['id']!r} has no \"wall_time_s\"")
            del case["wall_time_s"]
            key = json.dumps(case["id"], sort_keys=True)
            if key in cases:
                sys.exit(f"{where}: case {case['id']!r} appears twice")
            cases[key] = json.dumps(case, sort_keys=True)
    return cases

cluster_path, local_path = sys.argv[1:3]
cluster, local = load(cluster_path), load(local_path)
if not cluster:
    sys.exit(f"{cluster_path}: no cases")
only_cluster = sorted(set(cluster) - set(local))
only_local = sorted(set(local) - set(cluster))
if only_cluster or only_local:
    msg = [f"the cluster has {len(cluster)} cases, the local run {len(local)}"]
    if only_cluster:
        msg.append("only on the cluster: " + ", ".join(only_cluster))
    if only_local:
        msg.append("only in the local run: " + ", ".join(only_local))
    sys.exit("\n".join(msg))
differing = [k for k in sorted(cluster) if cluster[k] != local[k]]
if differing:
    first = differing[0]
    a, b = json.loads(cluster[first]), json.loads(local[first])
    out = [f"{len(differing)} of {len(cluster)} cases differ; the first is {first}:"]
    for key in sorted(set(a) | set(b)):
        va = json.dumps(a[key], sort_keys=True) if key in a else "(missing)"
        vb = json.dumps(b[key], sort_keys=True) if key in b else "(missing)"
        if va != vb:
            out.append(f"  {key}: cluster {va[:300]}  local {vb[:300]}")
    out.extend(difflib.unified_diff(
        json.dumps(a, sort_keys=True, indent=1).splitlines(),
        json.dumps(b, sort_keys=True, indent=1).splitlines(),
        fromfile=f"cluster {first}", tofile=f"local {first}", lineterm="", n=2))
    if len(differing) > 1:
        out.append("other differing cases: " + ", ".join(differing[1:20])
                   + (" ..." if len(differing) > 20 else ""))
    sys.exit("\n".join(out))
print(len(cluster))
PY
) || fail "the cluster's and the local results differ (see above)"

log "PASS ($cases cases)"
