#!/usr/bin/env bash
# The SLURM test (docs/SLURM.md): the ci study through a real single-node SLURM on this
# machine gives the local run's results bit for bit, including two jobs the scheduler kills.
#
#   tests/slurm/run_slurm_test.sh [--build=DIR] [--local-results=DIR] [--jobs=N] [--keep]
#   tests/slurm/run_slurm_test.sh --exec='COMMAND'
#
#   --build=DIR          the build directory both runs use (BUILD= of the Makefile; default build)
#   --local-results=DIR  an existing local run of the ci study to compare with, as the R= it was
#                        made with (CI: results/ci after `make ci`); it is brought up to date with
#                        `make ci` (nothing reruns when it is). Default: a fresh local run in the
#                        temporary directory.
#   --jobs=N             make -j for both runs (default 2, the node's CPUs)
#   --keep               keep the temporary directory (configuration, logs, both trees)
#   --exec='COMMAND'     no test: start the cluster, run COMMAND (bash -c, with SLURM_CONF set,
#                        e.g. --exec='make ci LAUNCH=slurm -j2' or --exec=bash), stop the cluster
#
# Needs root (the daemons run as root) and the Debian packages slurm-wlm slurm-client munge
# (installed with apt-get when missing) and python3-h5py. Steps:
#  1. a temporary directory with a munge key, a minimal slurm.conf (one node named
#     `hostname -s` with CPUs=2, proctrack/linuxproc, task/none, select/cons_tres, no
#     accounting, its own ports and sockets) and munged, slurmctld and slurmd started in the
#     foreground as background jobs of this script; every exit path cancels the test cluster's
#     jobs and stops the three daemons by their PIDs (trap);
#  2. the local reference: make ci R=<local tree>;
#  3. make ci LAUNCH=slurm R=<temporary tree>, every simulate one SLURM job: first interrupted
#     (SIGINT to make's process group, as Ctrl-C) once the job dissipative/d1_2/seed1 has run
#     1 s (see below), which must cancel the
#     running jobs with checkpoints and leave the queue empty; then make again, while a monitor
#     a) scancels the job quasi_elastic/d1_2/seed1 3 s after it started (as a preemption
#        would: SIGTERM, then SIGKILL after KillWait), and
#     b) sets the time limit of quasi_elastic/d1_2/seed2 to 1 minute 3 s after it started and
#        stops (SIGSTOP) its process, so that SLURM's time limit ends it (SIGCONT, SIGTERM);
#     the wrapper must resubmit both and they must resume from their checkpoints, as must the
#     runs the interrupt stopped;
#  4. checks on the logs: one SLURM job per run not done plus the two resubmissions, the
#     estimated resources (--time=5, --mem=256M, 1 CPU) in the job record, "DUE TO TIME
#     LIMIT", two "stopped by signal 15", a "resumed from ... at t > 0" per checkpoint;
#  5. tests/slurm/compare_trees.py: every RUN.h5, FIELDS.h5, LFO.h5, FIT.h5 (all datasets and
#     attributes but wall_s), every CSV and every simulate.json summary identical;
#  6. a negative control: the comparison must fail on a copy with one changed value.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
cd "$repo"
start=$(date +%s)
say() { echo "slurm-test: $*"; }
fail() {
  echo "slurm-test: FAIL: $*" >&2
  exit 1
}
elapsed() { echo $(($(date +%s) - start)); }

build=build local_r='' jobs=2 keep=0 exec_cmd=''
for a in "$@"; do
  case "$a" in
    --exec=*) exec_cmd=${a#*=} ;;
    --build=*) build=${a#*=} ;;
    --local-results=*) local_r=${a#*=} ;;
    --jobs=*) jobs=${a#*=} ;;
    --keep) keep=1 ;;
    *) echo "usage: $0 [--build=DIR] [--local-results=DIR] [--jobs=N] [--keep] | --exec=COMMAND" >&2; exit 2 ;;
  esac
done
[ "$(id -u)" = 0 ] || fail "needs root (it starts munged, slurmctld and slurmd)"

# Packages: nothing is installed when they are present.
missing=
for c in munged munge slurmctld slurmd srun squeue scancel scontrol sinfo; do
  command -v "$c" > /dev/null || missing=1
done
if [ -n "$missing" ]; then
  say "installing slurm-wlm slurm-client munge"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update > /dev/null && apt-get install -y --no-install-recommends slurm-wlm slurm-client munge > /dev/null
fi
/usr/bin/python3 -c 'import h5py' 2> /dev/null || fail "/usr/bin/python3 lacks h5py (python3-h5py)"

tmp=$(mktemp -d /tmp/slurm-test.XXXXXX)
chmod 755 "$tmp" # munged wants its socket's directories searchable by all
pids=()           # daemons, stopped in reverse order
monitor_pid=
make_pid=
cleanup() {
  local rc=$?
  set +e
  [ -n "$monitor_pid" ] && kill "$monitor_pid" 2> /dev/null
  if [ -e "$tmp/slurm.conf" ] && [ ${#pids[@]} -ge 2 ]; then
    # Only this test cluster's jobs (SLURM_CONF points at it).
    scancel --quiet --user=root 2> /dev/null
    for _ in $(seq 20); do
      [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.5
    done
  fi
  [ -n "$make_pid" ] && kill "$make_pid" 2> /dev/null
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill -TERM "${pids[i]}" 2> /dev/null
    for _ in $(seq 20); do
      kill -0 "${pids[i]}" 2> /dev/null || break
      sleep 0.25
    done
    kill -KILL "${pids[i]}" 2> /dev/null
    wait "${pids[i]}" 2> /dev/null
  done
  if [ "$rc" != 0 ]; then
    for f in "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log; do
      [ -s "$f" ] && { echo "--- last lines of $f" >&2; tail -n 15 "$f" >&2; }
    done
  fi
  if [ "$keep" = 1 ] || [ "$rc" != 0 ]; then
    say "kept $tmp (configuration, logs, results trees)"
  else
    rm -rf "$tmp"
  fi
  if [ -n "$exec_cmd" ]; then
    say "cluster stopped; the command exited with $rc after $(elapsed) s"
  else
    say "$([ "$rc" = 0 ] && echo passed || echo failed) after $(elapsed) s"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

# --- 1. The cluster: one node, this machine. -------------------------------------------------
host=$(hostname -s)
mem_mb=$(awk '/^MemTotal/ {print int($2 / 1024)}' /proc/meminfo)
port=${SLURM_TEST_PORT:-16817}
for p in "$port" $((port + 1)); do
  if (echo > /dev/tcp/127.0.0.1/"$p") 2> /dev/null; then
    fail "port $p is in use (another SLURM?); set SLURM_TEST_PORT to a free pair of ports"
  fi
done
mkdir -p "$tmp"/{munge,run,state,spool,log}
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
cat > "$tmp/slurm.conf" << EOF
# Minimal single-node SLURM for tests/slurm/run_slurm_test.sh (no systemd, no cgroups).
ClusterName=granulartest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/run/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
KillWait=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
# The daemons run in sessions of their own, so that a Ctrl-C (in --exec mode) reaches the make
# and its jobs, which need the daemons to cancel gently, and not the daemons; the trap stops them.
# Nothing of an outer SLURM job or cluster may leak in.
while read -r v; do unset "$v"; done < <(compgen -e | grep '^SLURM_' || true)
export SLURM_CONF="$tmp/slurm.conf"

setsid munged -F --socket="$tmp/run/munge.sock" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/run/munged.pid" --seed-file="$tmp/munge/seed" \
  --log-file="$tmp/log/munged.log" > "$tmp/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 40); do [ -S "$tmp/run/munge.sock" ] && break; sleep 0.25; done
munge -S "$tmp/run/munge.sock" -n | unmunge -S "$tmp/run/munge.sock" > /dev/null ||
  fail "munged does not answer ($tmp/log/munged.out)"
setsid slurmctld -D -i > "$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
setsid slurmd -D > "$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
for i in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %T 2> /dev/null || true)
  [ "$state" = idle ] && break
  [ "$i" = 120 ] && fail "node $host not idle after 60 s (state '$state'; logs in $tmp/log)"
  sleep 0.5
done
cluster_s=$(elapsed)
say "munged, slurmctld, slurmd running (PIDs ${pids[*]}), node $host idle after $cluster_s s"
if [ -n "$exec_cmd" ]; then
  say "SLURM_CONF=$SLURM_CONF; running: $exec_cmd"
  bash -c "$exec_cmd"
  exit $?
fi

# --- 2. The local reference. ------------------------------------------------------------------
local_r=${local_r:-$tmp/local/ci}
slurm_r=$tmp/slurm/ci
t=$(date +%s)
nice -n 19 make -j"$jobs" ci BUILD="$build" R="$local_r" > "$tmp/local.log" 2>&1 ||
  { tail -n 30 "$tmp/local.log" >&2; fail "make ci (local) failed; log $tmp/local.log"; }
local_s=$(($(date +%s) - t))
say "local run: make ci R=$local_r, $local_s s (nothing reruns when it is up to date)"

# --- 3. The SLURM run, with one job cancelled and one ended by its time limit. ---------------
# The two jobs are chosen after the interrupt (3a): the two longest runs not done by then, which
# the rerun must therefore submit (make's order across the families is not fixed).
cancel_job=
limit_job=
monitor() {
  local cancel_t0='' limit_t0='' cancel_done=0 limit_done=0 now id name state
  while [ $cancel_done = 0 ] || [ $limit_done = 0 ]; do
    now=$(date +%s)
    while read -r id name state; do
      [ "$state" = RUNNING ] || continue
      if [ "$name" = "$cancel_job" ] && [ $cancel_done = 0 ]; then
        cancel_t0=${cancel_t0:-$now}
        if [ $((now - cancel_t0)) -ge 1 ]; then
          scontrol show job "$id" > "$tmp/cancelled-job.txt"
          scancel "$id" && echo "monitor: scancel job $id ($name)"
          cancel_done=1
        fi
      elif [ "$name" = "$limit_job" ] && [ $limit_done = 0 ]; then
        limit_t0=${limit_t0:-$now}
        if [ $((now - limit_t0)) -ge 1 ]; then
          local p pids_of_job
          pids_of_job=$(scontrol listpids "$id" 2> /dev/null | awk 'NR > 1 && $1 ~ /^[0-9]+$/ {print $1}')
          if [ -n "$pids_of_job" ]; then # else: not started yet, next round
            scontrol update JobId="$id" TimeLimit=1
            for p in $pids_of_job; do
              kill -STOP "$p" && echo "monitor: job $id ($name): time limit 1 min, pid $p stopped"
            done
            limit_done=1
          fi
        fi
      fi
    done < <(squeue -h -o '%i %j %T' 2> /dev/null)
    sleep 0.5
  done
}
count() { grep -E -c "$1" "$2" || true; }
t=$(date +%s)
# 3a. Ctrl-C on make (SIGINT to its process group) once the first of the d = 1/2 seed-1 jobs of
# either family (among the longest, and not the last to start) has run 1 s; rerunning make must
# resume the interrupted runs. (Waiting for any job to run 3 s raced with the end of make on a
# loaded machine: the first job seen that old was one of the last, and make finished before the
# SIGINT.)
interrupt_jobs=sim-ci-dissipative-d1_2-seed1,sim-ci-quasi_elastic-d1_2-seed1
# Job control on (set -m) gives make a process group of its own; env --default-signal=INT undoes
# the SIGINT-ignored disposition a shell without job control (CI, setsid) hands its background
# jobs, with which make ran to the end through the Ctrl-C.
set -m
env --default-signal=INT nice -n 19 make -j"$jobs" ci LAUNCH=slurm BUILD="$build" R="$slurm_r" \
  > "$tmp/interrupt.log" 2>&1 &
make_pid=$!
set +m
for i in $(seq 2400); do # 20 minutes: it comes after the d = 2 and d = 1 runs of its family
  [ -n "$(squeue -h -t RUNNING -n "$interrupt_jobs" -o %M 2> /dev/null | awk -F: '$NF + 0 >= 1 || NF > 1 && $1 + 0 > 0')" ] && break
  kill -0 "$make_pid" 2> /dev/null || fail "make ended before one of $interrupt_jobs ran 1 s ($tmp/interrupt.log)"
  [ "$i" = 2400 ] && fail "none of $interrupt_jobs ran 1 s within 1200 s ($tmp/interrupt.log)"
  sleep 0.5
done
kill -INT -- -"$make_pid"
wait "$make_pid" && fail "make ci LAUNCH=slurm ended successfully after SIGINT"
make_pid=
for i in $(seq 20); do # completing jobs may show for a moment
  [ -z "$(squeue -h -o %i)" ] && break
  [ "$i" = 20 ] && fail "jobs left in the queue 10 s after the interrupt: $(squeue)"
  sleep 0.5
done
ckpts_a=$(find "$slurm_r" -name 'RUN.h5.ckpt' | wc -l)
done_a=$(find "$slurm_r" -name 'RUN.h5' | wc -l)
# The cancelled and the time-limited job: the two runs not done with the most particles times
# simulated time (job names as tools/slurm/srun_simulate.sh gives them).
read -r cancel_job limit_job < <(/usr/bin/python3 - "$slurm_r" <<'PY'
import json, os, sys
root = sys.argv[1]
todo = []
for fam in ("dissipative", "quasi_elastic"):
    for dirpath, _, files in os.walk(os.path.join(root, fam)):
        if "RUN.json" in files and "RUN.h5" not in files:
            j = json.load(open(os.path.join(dirpath, "RUN.json")))
            cost = j["system"]["N"] * (j["run"]["t_eq"] + j["run"]["t_meas"])
            rel = os.path.relpath(dirpath, root).replace(os.sep, "-")
            todo.append((cost, "sim-ci-" + rel))
todo.sort(reverse=True)
print(" ".join(name for _, name in todo[:2]))
PY
)
[ -n "$limit_job" ] || fail "fewer than two runs left after the interrupt (done: $done_a)"
[ "$ckpts_a" -ge 1 ] || fail "no checkpoint after the interrupt ($tmp/interrupt.log)"
[ "$(count 'simulate: .*: stopped by signal 15' "$tmp/interrupt.log")" = "$ckpts_a" ] ||
  fail "interrupt: not every stopped simulate left a checkpoint ($tmp/interrupt.log)"
say "interrupt: SIGINT to make after $(($(date +%s) - t)) s: $ckpts_a jobs cancelled with" \
  "checkpoints (SIGTERM), queue empty; runs already done: $done_a; in the rerun $cancel_job" \
  "will be cancelled and $limit_job ended by its time limit"

# 3b. make again, the monitor at work.
monitor > "$tmp/monitor.log" 2>&1 &
monitor_pid=$!
nice -n 19 make -j"$jobs" ci LAUNCH=slurm BUILD="$build" R="$slurm_r" > "$tmp/slurm.log" 2>&1 &
make_pid=$!
wait "$make_pid" || { tail -n 40 "$tmp/slurm.log" >&2; fail "make ci LAUNCH=slurm failed; log $tmp/slurm.log"; }
make_pid=
slurm_s=$(($(date +%s) - t))
kill "$monitor_pid" 2> /dev/null || true
monitor_pid=
say "SLURM run: make ci LAUNCH=slurm R=$slurm_r, interrupted and rerun, $slurm_s s in all"
cat "$tmp/monitor.log"

# --- 4. What the logs must show. --------------------------------------------------------------
runs=$(find "$slurm_r" -name RUN.json | wc -l)
submitted_a=$(count '^srun_simulate: sim-.*: N = ' "$tmp/interrupt.log")
submitted=$(count '^srun_simulate: sim-.*: N = ' "$tmp/slurm.log")
resubmitted=$(count 'resubmitting \(1 of' "$tmp/slurm.log")
allocated=$(count '_slurm_rpc_allocate_resources JobId=' "$tmp/log/slurmctld.log")
stopped=$(count 'simulate: .*: stopped by signal 15' "$tmp/slurm.log")
resumed=$(count 'simulate: .*: resumed from .* at t = [0-9.]*[1-9]' "$tmp/slurm.log")
check() { # what, got, want
  [ "$2" = "$3" ] || fail "$1: $2, expected $3 (logs: $tmp/slurm.log, $tmp/log/slurmctld.log)"
  say "  $1: $2"
}
[ "$runs" -gt 0 ] || fail "no runs under $slurm_r"
check "simulate runs through the wrapper after the interrupt (runs not done)" "$submitted" \
  $((runs - done_a))
check "SLURM jobs allocated (both makes, + 2 resubmissions)" "$allocated" \
  $((submitted_a + submitted + 2))
check "jobs resubmitted by the wrapper" "$resubmitted" 2
check "simulate stopped by SIGTERM (scancel, time limit)" "$stopped" 2
check "simulate resumed from a checkpoint at t > 0 (interrupted + 2)" "$resumed" $((ckpts_a + 2))
grep -q 'CANCELLED AT .* DUE TO TIME LIMIT' "$tmp/slurm.log" ||
  fail "no job ended by its time limit (monitor: $(cat "$tmp/monitor.log"))"
say "  a job ended by SLURM's time limit: yes"
[ -s "$tmp/cancelled-job.txt" ] || fail "the monitor did not record the cancelled job"
for want in 'TimeLimit=00:05:00' 'NumCPUs=1' 'MinMemoryNode=256M' "JobName=$cancel_job"; do
  grep -q "$want" "$tmp/cancelled-job.txt" || fail "job record lacks $want ($tmp/cancelled-job.txt)"
done
say "  estimated resources in the job record: TimeLimit=00:05:00 NumCPUs=1 MinMemoryNode=256M"
grep -E 'resumed from|resubmitting|TIME LIMIT|CANCELLED' "$tmp/slurm.log" | sed 's/^/    /'

# --- 5. Bit for bit. ----------------------------------------------------------------------------
/usr/bin/python3 tests/slurm/compare_trees.py "$local_r" "$slurm_r" ||
  fail "the SLURM results differ from the local run's"

# --- 6. The comparison can fail: one value of one RUN.h5 changed by one ulp. -------------------
victim="$slurm_r/dissipative/d1/seed1/RUN.h5"
cp -p "$victim" "$tmp/RUN.h5.orig"
dataset=$(/usr/bin/python3 - "$victim" << 'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    ds = f["observables/z_cm/value"] if "observables/z_cm/value" in f else None
    if ds is None:
        names = []
        f["observables"].visititems(lambda n, o: names.append("observables/" + n)
                                    if isinstance(o, h5py.Dataset) and o.dtype.kind == "f"
                                    and o.size > 1 else None)
        ds = f[names[0]]
    v = ds[()]
    k = v.size // 2
    v.flat[k] = np.nextafter(v.flat[k], np.inf)
    ds[...] = v
    print(ds.name.lstrip("/"))
PY
)
if /usr/bin/python3 tests/slurm/compare_trees.py "$local_r" "$slurm_r" > "$tmp/negative.log" 2>&1; then
  fail "negative control: a one-ulp change in $victim:$dataset was not detected"
fi
grep -q "RUN.h5:$dataset: contents differ" "$tmp/negative.log" ||
  fail "negative control: unexpected report: $(cat "$tmp/negative.log")"
[ "$(wc -l < "$tmp/negative.log")" = 1 ] ||
  fail "negative control: more than the one difference: $(cat "$tmp/negative.log")"
cp -p "$tmp/RUN.h5.orig" "$victim"
say "negative control: a one-ulp change of one element of $dataset is detected"
say "times: cluster start $cluster_s s, local run $local_s s, SLURM run $slurm_s s, total $(elapsed) s"
