# shellcheck shell=bash
#
# slurm_cluster.sh - a throw-away, one-node Slurm cluster on localhost, for tests.
#
# Source this file, then:
#
#     tmp=$(mktemp -d)
#     trap 'slurm_cluster_stop; rm -rf "$tmp"' EXIT
#     slurm_cluster_start "$tmp" || exit 1
#     sbatch ...; squeue ...; scancel ...        # SLURM_CONF is exported
#
# slurm_cluster_start DIR
#     Starts munged, slurmctld and slurmd, as root, with EVERYTHING under DIR (a fresh
#     folder): munge's key, pid and seed files (DIR/munge, mode 700) and socket
#     (DIR/munge-socket), DIR/slurm.conf, the controller's state (DIR/slurmctld), the node's
#     spool (DIR/slurmd), pid files (DIR/run) and logs (DIR/log). Nothing under /etc, /run or
#     /var is read or written. munged insists that every folder above its socket be
#     searchable by all, so DIR gets go+x (mktemp -d makes it 700).
#     SlurmctldPort and SlurmdPort are picked at random among free ports, so two runs, even at
#     the same time, do not collide. The settings are those checked in
#     /work/shared/notes/slurm-single-node.md: SlurmUser/SlurmdUser root, munge for auth and
#     credentials, no cgroups (proctrack/linuxproc, task/none), no accounting, one node
#     (`hostname -s` at 127.0.0.1, `nproc` CPUs) in one default partition `debug`. Added:
#     DependencyParameters=kill_invalid_depend (a job whose dependency can never be
#     satisfied, e.g. afterok on a failed job, is cancelled instead of pending forever) and
#     SchedulerParameters=batch_sched_delay=0 (batch jobs start within a second, not every 3 s).
#     Checks munge (munge -n | unmunge) before starting Slurm, exports SLURM_CONF (for sinfo,
#     sbatch, squeue, scancel, scontrol) and returns 0 once the node is `idle`, at most
#     SLURM_CLUSTER_TIMEOUT_S seconds (default 60) after the daemons started. On any failure
#     it prints why, and the daemons' logs, to stderr, stops whatever it had started and
#     returns non-zero. A missing program or not being root is a failure, not a skip.
#
# slurm_cluster_stop
#     Cancels the cluster's jobs, then stops slurmd, slurmctld and munged by the pids in their
#     pid files under DIR (never by name), waiting for each to exit: SIGKILL after
#     SLURM_CLUSTER_STOP_TIMEOUT_S seconds (default 20). Idempotent: safe to call twice,
#     without a start, or after a start that failed half-way. Returns non-zero only if a
#     daemon could not be stopped.
#
# slurm_cluster_print_logs
#     The daemons' logs (last SLURM_CLUSTER_LOG_LINES lines each, default 60) to stderr.
#
# Also set by start: SLURM_CLUSTER_DIR, SLURM_CLUSTER_NODE, SLURM_CLUSTER_MUNGE_SOCKET
# (exported, for information). The cluster that stop stops is kept in an unexported
# variable, so a child process that sources this file cannot stop its parent's cluster.

_slurm_cluster_dir=${_slurm_cluster_dir:-}

_slurm_cluster_err() { echo "slurm_cluster: $*" >&2; }

# The binaries this library runs, and root: Slurm's daemons must run as root here.
_slurm_cluster_check_prerequisites() {
    local missing=() bin
    for bin in mungekey munged munge unmunge slurmctld slurmd sinfo sbatch squeue scancel \
        hostname nproc timeout; do
        command -v "$bin" >/dev/null 2>&1 || missing+=("$bin")
    done
    if ((${#missing[@]})); then
        _slurm_cluster_err "missing required program(s): ${missing[*]}" \
            "(install the Debian packages slurm-wlm, slurm-client and munge)"
        return 1
    fi
    if [[ $(id -u) != 0 ]]; then
        _slurm_cluster_err "must run as root (slurmd runs jobs as root; SlurmUser=root)"
        return 1
    fi
}

# A TCP port in [20000, 32767] (below Linux's ephemeral range) that nothing listens on and
# that is not one of the ports given as arguments.
_slurm_cluster_free_port() {
    local port used='' attempt
    if command -v ss >/dev/null 2>&1; then
        used=$(ss -Htln 2>/dev/null | awk '{ n = split($4, a, ":"); print a[n] }')
    fi
    for ((attempt = 0; attempt < 200; attempt++)); do
        port=$((20000 + RANDOM % 12768))
        [[ " $* " == *" $port "* ]] && continue
        grep -qx "$port" <<<"$used" && continue
        # Belt and braces: nothing accepts a connection there either.
        (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null && continue
        echo "$port"
        return 0
    done
    _slurm_cluster_err "found no free TCP port"
    return 1
}

# True if process $1 is alive (not a zombie) and is the program $2 (/proc/PID/comm guards
# against a stale pid whose number was reused).
_slurm_cluster_pid_is() {
    local pid=$1 name=$2 comm state
    comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
    [[ $comm == "$name" ]] || return 1
    state=$(awk '{ print $3 }' "/proc/$pid/stat" 2>/dev/null)
    [[ $state != Z ]]
}

# The pid in pid file $1 if that process is alive and is the program $2.
_slurm_cluster_live_pid() {
    local pidfile=$1 name=$2 pid
    pid=$({ tr -dc '0-9' <"$pidfile"; } 2>/dev/null) || return 1
    [[ -n $pid ]] && _slurm_cluster_pid_is "$pid" "$name" || return 1
    echo "$pid"
}

# Wait up to $3 seconds for pid file $1 to name a live $2.
_slurm_cluster_wait_pidfile() {
    local pidfile=$1 name=$2 timeout_s=$3 i
    for ((i = 0; i < timeout_s * 10; i++)); do
        _slurm_cluster_live_pid "$pidfile" "$name" >/dev/null && return 0
        sleep 0.1
    done
    return 1
}

slurm_cluster_print_logs() {
    local dir=$_slurm_cluster_dir f
    [[ -n $dir ]] || return 0
    for f in "$dir"/log/*.stderr "$dir"/log/{munged,slurmctld,slurmd}.log; do
        [[ -s $f ]] || continue
        echo "----- $f (last ${SLURM_CLUSTER_LOG_LINES:-60} lines) -----" >&2
        tail -n "${SLURM_CLUSTER_LOG_LINES:-60}" "$f" >&2
    done
    echo "----- end of logs -----" >&2
}

_slurm_cluster_write_conf() {
    local dir=$1 node=$2 cpus=$3 ctld_port=$4 d_port=$5
    : >"$dir/plugstack.conf" # keep /etc/slurm/plugstack.conf out of it
    cat >"$dir/slurm.conf" <<EOF
# Generated by tests/support/slurm_cluster.sh: a one-node test cluster under $dir
ClusterName=biped-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge-socket/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0
DependencyParameters=kill_invalid_depend
MailProg=/bin/true
PlugStackConfig=$dir/plugstack.conf
StateSaveLocation=$dir/slurmctld
SlurmdSpoolDir=$dir/slurmd
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

slurm_cluster_start() {
    local dir=${1:-} timeout_s=${SLURM_CLUSTER_TIMEOUT_S:-60}
    local node cpus ctld_port d_port sock state='' deadline
    if [[ -z $dir || ! -d $dir ]]; then
        _slurm_cluster_err "usage: slurm_cluster_start DIR (an existing, fresh folder)"
        return 2
    fi
    _slurm_cluster_check_prerequisites || return 1
    if _slurm_cluster_running; then
        _slurm_cluster_err "a cluster is already running under $_slurm_cluster_dir; stop it first"
        return 1
    fi
    dir=$(cd "$dir" && pwd -P) || return 1
    if [[ -e $dir/slurm.conf || -e $dir/munge ]]; then
        _slurm_cluster_err "$dir already held a cluster; give a fresh folder"
        return 1
    fi
    _slurm_cluster_dir=$dir
    SLURM_CLUSTER_DIR=$dir
    export SLURM_CLUSTER_DIR

    if ! mkdir -p "$dir"/{munge,munge-socket,run,log,slurmctld,slurmd} || ! chmod go+x "$dir" ||
        ! chmod 700 "$dir/munge" || ! chmod 755 "$dir/munge-socket"; then
        _slurm_cluster_err "could not make the folders under $dir"
        return 1
    fi

    # munge: own key, socket, pid, log and seed files.
    sock=$dir/munge-socket/munge.socket
    SLURM_CLUSTER_MUNGE_SOCKET=$sock
    export SLURM_CLUSTER_MUNGE_SOCKET
    if ! mungekey -c -k "$dir/munge/munge.key" 2>"$dir/log/mungekey.stderr"; then
        _slurm_cluster_err "mungekey failed"; slurm_cluster_print_logs
        slurm_cluster_stop; return 1
    fi
    if ! munged --key-file="$dir/munge/munge.key" --socket="$sock" \
        --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
        --seed-file="$dir/munge/munged.seed" 2>"$dir/log/munged.stderr" ||
        ! _slurm_cluster_wait_pidfile "$dir/munge/munged.pid" munged 10; then
        _slurm_cluster_err "munged did not start"; slurm_cluster_print_logs
        slurm_cluster_stop; return 1
    fi
    if ! munge -n --socket="$sock" 2>"$dir/log/munge-check.stderr" |
        unmunge --socket="$sock" >/dev/null 2>>"$dir/log/munge-check.stderr"; then
        _slurm_cluster_err "munge authentication does not work (munge -n | unmunge on $sock)"
        slurm_cluster_print_logs; slurm_cluster_stop; return 1
    fi

    # slurm.conf with two free ports.
    if ! node=$(hostname -s) || ! cpus=$(nproc) ||
        ! ctld_port=$(_slurm_cluster_free_port) ||
        ! d_port=$(_slurm_cluster_free_port "$ctld_port") ||
        ! _slurm_cluster_write_conf "$dir" "$node" "$cpus" "$ctld_port" "$d_port"; then
        _slurm_cluster_err "could not write $dir/slurm.conf"
        slurm_cluster_stop; return 1
    fi
    SLURM_CONF=$dir/slurm.conf
    SLURM_CLUSTER_NODE=$node
    export SLURM_CONF SLURM_CLUSTER_NODE

    # slurmctld, then slurmd; both daemonize and write their pid files.
    if ! slurmctld -f "$SLURM_CONF" 2>"$dir/log/slurmctld.stderr" ||
        ! _slurm_cluster_wait_pidfile "$dir/run/slurmctld.pid" slurmctld 15; then
        _slurm_cluster_err "slurmctld did not start (port $ctld_port)"; slurm_cluster_print_logs
        slurm_cluster_stop; return 1
    fi
    if ! slurmd -f "$SLURM_CONF" 2>"$dir/log/slurmd.stderr" ||
        ! _slurm_cluster_wait_pidfile "$dir/run/slurmd.pid" slurmd 15; then
        _slurm_cluster_err "slurmd did not start (port $d_port)"; slurm_cluster_print_logs
        slurm_cluster_stop; return 1
    fi

    # Ready when the node is idle.
    deadline=$((SECONDS + timeout_s))
    while ((SECONDS < deadline)); do
        state=$(timeout 5 sinfo -h -o %t 2>/dev/null)
        [[ $state == idle ]] && return 0
        if ! _slurm_cluster_live_pid "$dir/run/slurmctld.pid" slurmctld >/dev/null ||
            ! _slurm_cluster_live_pid "$dir/run/slurmd.pid" slurmd >/dev/null; then
            break
        fi
        sleep 0.5
    done
    _slurm_cluster_err "node $node not idle after ${timeout_s} s (sinfo state: '${state:-none}'," \
        "slurmctld port $ctld_port, slurmd port $d_port)"
    slurm_cluster_print_logs
    slurm_cluster_stop
    return 1
}

# True if any of this cluster's daemons is alive.
_slurm_cluster_running() {
    local dir=$_slurm_cluster_dir
    [[ -n $dir ]] || return 1
    _slurm_cluster_live_pid "$dir/run/slurmd.pid" slurmd >/dev/null ||
        _slurm_cluster_live_pid "$dir/run/slurmctld.pid" slurmctld >/dev/null ||
        _slurm_cluster_live_pid "$dir/munge/munged.pid" munged >/dev/null
}

# Stop the daemon named $2 whose pid is in pid file $1: SIGTERM, wait, SIGKILL, wait.
# The wait is on the pid itself: Slurm's daemons remove their pid file as they begin to
# shut down, well before they exit.
_slurm_cluster_stop_daemon() {
    local pidfile=$1 name=$2 timeout_s=${SLURM_CLUSTER_STOP_TIMEOUT_S:-20} pid i
    pid=$(_slurm_cluster_live_pid "$pidfile" "$name") || { rm -f "$pidfile"; return 0; }
    kill -TERM "$pid" 2>/dev/null
    for ((i = 0; i < timeout_s * 10; i++)); do
        _slurm_cluster_pid_is "$pid" "$name" || break
        sleep 0.1
    done
    if _slurm_cluster_pid_is "$pid" "$name"; then
        _slurm_cluster_err "$name (pid $pid) still running after ${timeout_s} s; sending SIGKILL"
        kill -KILL "$pid" 2>/dev/null
        for ((i = 0; i < 50; i++)); do
            _slurm_cluster_pid_is "$pid" "$name" || break
            sleep 0.1
        done
        if _slurm_cluster_pid_is "$pid" "$name"; then
            _slurm_cluster_err "could not stop $name (pid $pid)"
            return 1
        fi
    fi
    rm -f "$pidfile"
}

# The ids of the jobs pending, running or completing on the cluster under $1.
_slurm_cluster_queued_jobs() {
    SLURM_CONF=$1/slurm.conf timeout 5 squeue -h -o %A 2>/dev/null
}

slurm_cluster_stop() {
    local dir=$_slurm_cluster_dir rc=0 job_ids deadline
    [[ -n $dir ]] || return 0
    # Cancel the cluster's jobs first so that no slurmstepd or job script outlives slurmd.
    if _slurm_cluster_live_pid "$dir/run/slurmctld.pid" slurmctld >/dev/null; then
        job_ids=$(_slurm_cluster_queued_jobs "$dir" | sort -u)
        if [[ -n $job_ids ]]; then
            # shellcheck disable=SC2086 # one argument per job id
            SLURM_CONF=$dir/slurm.conf timeout 5 scancel $job_ids 2>/dev/null
            deadline=$((SECONDS + 15))
            while ((SECONDS < deadline)) && [[ -n $(_slurm_cluster_queued_jobs "$dir") ]]; do
                sleep 0.5
            done
        fi
    fi
    _slurm_cluster_stop_daemon "$dir/run/slurmd.pid" slurmd || rc=1
    _slurm_cluster_stop_daemon "$dir/run/slurmctld.pid" slurmctld || rc=1
    _slurm_cluster_stop_daemon "$dir/munge/munged.pid" munged || rc=1
    return "$rc"
}
