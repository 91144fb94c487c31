#!/usr/bin/env bash
# srun_simulate.sh: run one `simulate` as one SLURM job, blocking, with its stdout passed through.
# The Makefile calls it through LAUNCH_SIMULATE (mk/launch.mk, LAUNCH=slurm); docs/SLURM.md.
#
#   tools/slurm/srun_simulate.sh [OPTIONS] -- SIMULATE --params RUN.json --out RUN.h5 --resume
#
# Options (an empty value means "not set"):
#   --partition=P        srun --partition (default: the cluster's default partition)
#   --account=A          srun --account
#   --time=T             srun --time (minutes, or [D-]HH:MM:SS); default: estimated, see below
#   --mem=M              srun --mem (e.g. 500M, 2G); default: estimated, see below
#   --retries=N          resubmissions after a job that ended early with a newer checkpoint (3)
#   --srun-opts="..."    more srun options, split on spaces (e.g. "--qos=long --constraint=x")
#   --events-per-particle=E  events per particle per time unit at d = 1 (60, see below)
#   --events-per-s=R     expected event rate of one core (8e5)
#   --time-factor=F      safety factor on the estimated time (2)
#   --min-time=M         lower bound of the estimated time limit in minutes (5)
#   --dry-run            print the estimate and the srun command, run nothing
#
# Estimate (from RUN.json: system.N, system.d, run.t_eq + run.t_meas):
#   events   = E * N * (t_eq + t_meas) / d
#   time     = max(min-time, F * events / R + 2 min for start-up and writing), whole minutes
# E = 60 and R = 8e5/s reproduce the paper study's measured costs on this machine within ~15 %
# (report/REPORT.md provenance: events per particle per time unit times d is 37-47 for the
# dissipative family and 57-62 for the quasi-elastic one; CPU seconds per simulated time unit:
# dissipative d = 1/4 0.4, 1/8 1.6, 1/16 5.5, quasi-elastic d = 1/4 0.8; 0.4-1.3 M events/s).
#   memory   = 128 MB + 4 x the in-memory record (time series every dt_ts, snapshots every
#              dt_snap, profile blocks) + 2 kB per particle, at least 256 MB
# (measured: 20 MB resident for N = 600; the factor 4 covers the checkpoint copy and HDF5).
#
# Resuming: simulate --resume continues from RUN.h5.ckpt, and simulate writes that checkpoint
# every 120 s and when it gets SIGTERM -- which SLURM sends at the time limit, at preemption and
# at scancel, KillWait seconds before SIGKILL. When a job ends unsuccessfully and the checkpoint
# is newer than before the job (progress was saved), this script submits it again, up to
# --retries times; the run then continues bit-identically. An input error (exit 2), a job that
# saved no progress, or an interrupt of this script (SIGINT/SIGTERM/SIGHUP, forwarded to the job
# as SIGTERM) ends it with the job's exit status, and make stops; rerunning make resubmits and
# resumes. (srun --requeue applies to batch jobs only, hence the loop here.)
set -uo pipefail

me=srun_simulate
log() { echo "$me: $*" >&2; }
die() {
  log "$*"
  exit 2
}

partition='' account='' time_limit='' mem='' retries=3 srun_opts='' dry_run=0
events_per_particle=60 events_per_s=8e5 time_factor=2 min_time=5
while [ $# -gt 0 ]; do
  case "$1" in
    --partition=*) partition=${1#*=} ;;
    --account=*) account=${1#*=} ;;
    --time=*) time_limit=${1#*=} ;;
    --mem=*) mem=${1#*=} ;;
    --retries=*) retries=${1#*=} ;;
    --srun-opts=*) srun_opts=${1#*=} ;;
    --events-per-particle=*) events_per_particle=${1#*=} ;;
    --events-per-s=*) events_per_s=${1#*=} ;;
    --time-factor=*) time_factor=${1#*=} ;;
    --min-time=*) min_time=${1#*=} ;;
    --dry-run) dry_run=1 ;;
    --) shift; break ;;
    -h | --help) sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown option '$1' (the simulate command follows '--'; see --help)" ;;
  esac
  shift
done
[ $# -gt 0 ] || die "no simulate command after '--' (see --help)"
[[ "$retries" =~ ^[0-9]+$ ]] || die "--retries='$retries' is not a whole number >= 0"

# The run file and the output (for the checkpoint path) from the simulate command line.
params='' out=''
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  case "${args[i]}" in
    --params) params=${args[i + 1]:-} ;;
    --params=*) params=${args[i]#*=} ;;
    --out) out=${args[i + 1]:-} ;;
    --out=*) out=${args[i]#*=} ;;
  esac
done
[ -n "$params" ] || die "the simulate command has no --params RUN.json"
[ -n "$out" ] || die "the simulate command has no --out RUN.h5"
[ -r "$params" ] || die "cannot read the run file '$params' (from --params)"
ckpt="$out.ckpt"

# Estimated resources (python3 with json only, the system interpreter).
estimate=$(/usr/bin/python3 - "$params" "$events_per_particle" "$events_per_s" "$time_factor" \
  "$min_time" <<'PY'
import json, math, sys
path, e_pp, rate, factor, min_time = sys.argv[1], *map(float, sys.argv[2:])
try:
    run = json.load(open(path))
    n, d = int(run["system"]["N"]), float(run["system"]["d"])
    r = run.get("run", {})
    t = float(r.get("t_eq", 0)) + float(r.get("t_meas", 0))
    if n <= 0 or d <= 0 or t < 0:
        raise ValueError(f"N = {n}, d = {d}, t_eq + t_meas = {t}")
except (OSError, ValueError, KeyError, TypeError) as e:
    sys.exit(f"srun_simulate: {path}: cannot estimate resources ({type(e).__name__}: {e}); "
             "without an estimate SLURM_TIME_LIMIT and SLURM_MEM must be given")
events = e_pp * n * t / d
minutes = max(min_time, math.ceil((factor * events / rate + 120) / 60))
def count(dt, span):
    return int(span / dt) + 2 if dt and dt > 0 else 2
samples = count(r.get("dt_ts", 0), t)
snaps = count(r.get("dt_snap", 0), t)
slabs = (float(r.get("z_top", 0)) + 1) / float(r.get("dz", 1)) if r.get("dz") else 0
blocks = count(r.get("dt_block", 0), float(r.get("t_meas", 0)))
record = 8 * (8 * samples + 6 * n * snaps + 10 * slabs * blocks)
mb = max(256, math.ceil(128 + 4 * record / 2**20 + 2048 * n / 2**20))
print(f"{int(minutes)} {mb} {events:.3g} {n} {d:g} {t:g}")
PY
) || { [ -n "$time_limit" ] && [ -n "$mem" ] || exit 2; estimate="- - ? ? ? ?"; }
read -r est_minutes est_mb est_events n d t <<< "$estimate"
time_limit=${time_limit:-$est_minutes}
mem=${mem:-${est_mb}M}

# Job name from the run directory: results/ci/dissipative/d1/seed1 -> sim-ci-dissipative-d1-seed1
run_dir=$(dirname "$params")
run_dir=${run_dir#./}
run_dir=${run_dir#results/}
name=$(echo "$run_dir" | awk -F/ '{s = ""; for (i = (NF > 4 ? NF - 3 : 1); i <= NF; i++) s = s (s == "" ? "" : "-") $i; print s}')
name="sim-${name//[^A-Za-z0-9_.-]/_}"

cmd=(srun --job-name="$name" --nodes=1 --ntasks=1 --cpus-per-task=1 --time="$time_limit"
  --mem="$mem" --input=none)
[ -n "$partition" ] && cmd+=(--partition="$partition")
[ -n "$account" ] && cmd+=(--account="$account")
# shellcheck disable=SC2206  # split on spaces on purpose
[ -n "$srun_opts" ] && cmd+=($srun_opts)
cmd+=("$@")

log "$name: N = $n, d = $d, t = $t, about $est_events events -> --time=$time_limit --mem=$mem"
if [ "$dry_run" = 1 ]; then
  printf '%q ' "${cmd[@]}"
  echo
  exit 0
fi
command -v srun > /dev/null || die "srun not found (install the SLURM client, e.g. slurm-client)"
# make exports its command-line variables: an empty SLURM_PARTITION=/SLURM_ACCOUNT= would reach
# srun (which reads them as --partition/--account) as an empty name.
[ -z "${SLURM_PARTITION-x}" ] && unset SLURM_PARTITION
[ -z "${SLURM_ACCOUNT-x}" ] && unset SLURM_ACCOUNT

# Inode, mtime and size: simulate rewrites the checkpoint by rename, so each save changes them.
stamp() { stat -c %i.%Y.%s "$1" 2> /dev/null || echo none; }
# On SIGINT/SIGTERM/SIGHUP (Ctrl-C on make, make killed) the job is cancelled the gentle way, as
# SLURM does at a time limit (SIGCONT, SIGTERM, SIGKILL after KillWait), so simulate saves its
# checkpoint. (srun itself turns a SIGTERM, or a second SIGINT, into SIGKILL for the job.) The
# job is found by its name: a job of its own, or a step of the allocation srun runs inside;
# if it is not found, srun gets SIGTERM.
interrupted=0
child=
user=$(id -un)
on_signal() {
  interrupted=1
  [ -n "$child" ] || return 0
  local id
  id=$(squeue -h -u "$user" -n "$name" -o %i 2> /dev/null | head -n 1)
  [ -n "$id" ] || id=$(squeue -h -s -u "$user" -o '%i %j' 2> /dev/null |
    awk -v n="$name" '$2 == n {print $1; exit}')
  if [ -n "$id" ]; then
    log "$name: interrupted; cancelling job $id (simulate saves its checkpoint)"
    scancel "$id" 2> /dev/null && return 0
  fi
  kill -TERM "$child" 2> /dev/null
}
trap on_signal INT TERM HUP

attempt=0
while true; do
  before=$(stamp "$ckpt")
  # In a session of its own: a Ctrl-C on make reaches this script (which cancels the job
  # gently, above) but not srun, which would turn it into SIGKILL for the job.
  setsid --wait "${cmd[@]}" &
  child=$!
  # wait returns early when a trapped signal arrives; wait again until srun has ended.
  while true; do
    wait "$child"
    rc=$?
    kill -0 "$child" 2> /dev/null || break
  done
  child=
  [ "$rc" = 0 ] && exit 0
  after=$(stamp "$ckpt")
  if [ "$interrupted" = 1 ]; then
    log "$name: interrupted (job exit $rc); rerun make to resume from $ckpt"
    exit "$rc"
  fi
  if [ "$rc" = 2 ]; then
    log "$name: simulate rejected its input (exit 2); not resubmitted"
    exit "$rc"
  fi
  if [ "$after" = none ] || [ "$after" = "$before" ]; then
    log "$name: job ended with exit $rc and saved no new checkpoint; not resubmitted"
    exit "$rc"
  fi
  if [ "$attempt" -ge "$retries" ]; then
    log "$name: job ended with exit $rc after $attempt resubmissions; rerun make to resume from $ckpt"
    exit "$rc"
  fi
  attempt=$((attempt + 1))
  log "$name: job ended with exit $rc (time limit, preemption or cancel) with a new checkpoint;" \
    "resubmitting ($attempt of $retries)"
done
