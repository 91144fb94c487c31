#!/usr/bin/env bash
# Make-level faults: in a scratch copy of the tree (the Makefile, params/ and
# mk/, with build/bin linked to the stage binaries under test and the `build` rule replaced by
# a no-op), a tiny study (dissipative d = 2 and 1, two seeds, 4 short runs) is made by
#   1. `make -j2 pipeline` started twice at once in the same tree: both end with exit 0, every
#      target exists and is a readable, complete file, one more make runs nothing,
#      and no temporary file is left;
#   2. the d = 1 runs and everything after them are removed and `make -j2` is killed (SIGKILL of
#      its whole process group) while the first d = 1 run is going; no RUN.h5 is left that is
#      not complete, and the rerun of the same make target resumes, ends with exit 0, and gives
#      RUN.h5 files whose datasets are bit-identical (h5diff) to those of round 1.
# After each round every stage summary (<stage>.json, written by the Makefile's `timed` macro
# through a temporary and a rename) is one complete JSON object, and the report's timing table
# counts each target once although both makes ran, and appended a timing.log line for, each
# stage. Last, render reads a timing.log with a repeated target and a line cut short: the target
# counts once with its last time, and the cut line is reported as skipped.
# usage: make_concurrent.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
W=$(mktemp -d "${TMPDIR:-/tmp}/reliability_make_XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "make_concurrent: FAIL: $*" >&2; exit 1; }
for tool in make h5ls h5diff gnuplot setsid python3; do
  command -v $tool > /dev/null || { echo "make_concurrent: SKIP: $tool not installed"; exit 77; }
done

mkdir -p "$W/params/study" "$W/build/bin"
cp "$SRC/Makefile" "$W/"
cp -r "$SRC/params/reference" "$W/params/"
[ -d "$SRC/mk" ] && cp -r "$SRC/mk" "$W/"
for b in scale simulate coarsegrain lfo fit continuum render; do ln -s "$BIN/$b" "$W/build/bin/$b"; done
# render finds its gnuplot scripts beside its binary's source tree or in ./stages/render/gnuplot
# (a build folder outside the source tree has no ../../stages).
mkdir -p "$W/stages/render"
ln -s "$SRC/stages/render/gnuplot" "$W/stages/render/gnuplot"
touch "$W/build/.deps-ok"
# `build` would run cmake on the scratch tree: the binaries are given, so it does nothing here.
printf 'build:\n\t@true\n' > "$W/no_build.mk"
cat > "$W/params/study/tiny.json" <<'EOF'
{
  "name": "tiny",
  "families": {"dissipative": {"diameters": [2, 1], "t_eq": 20}},
  "seeds": [1, 2],
  "run": {"T0": 1, "t_eq": 20, "t_meas": 60, "dt_ts": 0.01, "dt_prof": 0.1, "dt_snap": 20,
          "dz": 0.05, "dt_block": 5},
  "lfo_segment": 30
}
EOF
MAKE_ARGS=(-f Makefile -f no_build.mk STUDY=tiny FAMILIES=dissipative)
R="$W/results/tiny"
cd "$W"

targets() {
  echo "$R/dissipative/runs.mk"
  for d in d2 d1; do
    for s in 1 2; do echo "$R/dissipative/$d/seed$s/RUN.h5"; done
    echo "$R/dissipative/$d/FIELDS.h5"
    echo "$R/dissipative/$d/LFO.h5"
    echo "$R/dissipative/$d/CONTINUUM.h5"
  done
  echo "$R/dissipative/FIT.h5"
  echo "$R/report/REPORT.md"
}

summaries() {  # the JSON summary of every stage run (stdout of the stage, via `timed`)
  for d in d2 d1; do
    for s in 1 2; do echo "$R/dissipative/$d/seed$s/simulate.json"; done
    for st in coarsegrain lfo continuum; do echo "$R/dissipative/$d/$st.json"; done
  done
  echo "$R/dissipative/fit.json"
  echo "$R/render.json"
}

check_summary() {  # $1 context, $2 file: one line, one JSON object
  [ "$(wc -l < "$2")" -eq 1 ] || fail "$1: $2 has $(wc -l < "$2") lines, expected one"
  python3 -c 'import json, sys; o = json.load(open(sys.argv[1])); sys.exit(not isinstance(o, dict))' \
    "$2" 2> /dev/null || fail "$1: $2 is not one complete JSON object: $(head -c 200 "$2")"
}

# The report's timing table row of stage $2 must count $3 runs (each target once).
check_timing_row() {
  grep -qE "^\| $2 \| $3 \|" "$1" || fail "timing table of $1: want '| $2 | $3 |', got: $(grep -E "^\| $2 \|" "$1")"
}

check_complete() {  # every target exists; every HDF5 target opens and has its datasets
  for t in $(targets); do
    [ -s "$t" ] || fail "$1: $t missing or empty"
    case "$t" in
      *.h5) h5ls -r "$t" > /dev/null 2>&1 || fail "$1: $t is not a readable HDF5 file" ;;
    esac
  done
  for t in "$R"/dissipative/d*/seed*/RUN.h5; do
    h5ls -r "$t" | grep -q "profiles/volume " || fail "$1: $t lacks profiles/volume"
  done
  for j in $(summaries); do
    [ -e "$j" ] || fail "$1: summary $j missing"
    check_summary "$1" "$j"
  done
  left=$(find "$W/results" -name '*.tmp*' -o -name '.*.render-*' -o -name '*.ckpt' | head -5)
  [ -z "$left" ] || fail "$1: temporaries left: $left"
  # each target once in the report, however many timing.log lines it has
  for row in "simulate 4" "coarsegrain 2" "lfo 2" "continuum 2" "fit 1"; do
    check_timing_row "$R/report/REPORT.md" $row
  done
  # up to date: one more make runs no stage (each stage run appends a line to timing.log)
  n=$(wc -l < "$R/timing.log")
  make "${MAKE_ARGS[@]}" -j2 pipeline > make_again.log 2>&1 || fail "$1: make again failed"
  [ "$(wc -l < "$R/timing.log")" -eq "$n" ] || fail "$1: make again ran: $(tail -n +$((n + 1)) "$R/timing.log")"
}

# ---- 1. two make -j2 at once
t0=$(date +%s.%N)
make "${MAKE_ARGS[@]}" -j2 pipeline > make_a.log 2>&1 & a=$!
make "${MAKE_ARGS[@]}" -j2 pipeline > make_b.log 2>&1 & b=$!
ra=0; rb=0
wait $a || ra=$?
wait $b || rb=$?
echo "make_concurrent: two make -j2 at once: exit $ra and $rb, $(awk "BEGIN{print $(date +%s.%N) - $t0}") s"
[ $ra -eq 0 ] || { tail -20 make_a.log; fail "first make exit $ra"; }
[ $rb -eq 0 ] || { tail -20 make_b.log; fail "second make exit $rb"; }
check_complete "after two concurrent makes"
lines=$(wc -l < "$R/timing.log")
targets_timed=$(awk '{print $2}' "$R/timing.log" | sort -u | wc -l)
echo "make_concurrent: timing.log after two makes: $lines lines for $targets_timed targets"
mkdir -p round1
for s in 1 2; do cp "$R/dissipative/d1/seed$s/RUN.h5" "round1/d1_seed$s.h5"; done

# ---- 2. make killed during a run, then the same make target again
rm -f "$R"/dissipative/d1/seed*/RUN.h5 "$R"/dissipative/d1/*.h5 "$R/dissipative/FIT.h5" \
      "$R/report/REPORT.md"
# LAUNCH_SIMULATE (the Makefile's launcher prefix) adds frequent checkpoints to every run.
printf '#!/bin/sh\nexec "$@" --checkpoint-every 0.05\n' > "$W/ckpt_often.sh"
chmod +x "$W/ckpt_often.sh"
setsid make "${MAKE_ARGS[@]}" LAUNCH_SIMULATE="$W/ckpt_often.sh" -j2 pipeline > make_c.log 2>&1 &
c=$!
# Killed as soon as d1/seed1 has a checkpoint (a later kill could come after the run ended and
# removed it, leaving nothing to resume).
for _ in $(seq 1 6000); do
  [ -e "$R/dissipative/d1/seed1/RUN.h5.ckpt" ] && break
  kill -0 $c 2> /dev/null || fail "make ended before the first checkpoint of d1/seed1"
  sleep 0.01
done
kill -KILL -- -$c 2> /dev/null || true
wait $c 2> /dev/null || true
# Until no process of the killed group runs: its recipe shells may stay zombies (state Z) where no
# init reaps them, and the Makefile's staleness check must take those for dead.
live_in_group() { ps -e -o pgid=,stat= | awk -v g="$1" '$1 == g && $2 !~ /^Z/ {n++} END {print n + 0}'; }
for _ in $(seq 1 1000); do
  [ "$(live_in_group $c)" -eq 0 ] && break
  sleep 0.01
done
[ "$(live_in_group $c)" -eq 0 ] || fail "the killed make's group still runs after 10 s"
[ -e "$R/dissipative/d1/seed1/RUN.h5" ] && fail "d1/seed1 finished before the kill: nothing to resume"
echo "make_concurrent: make killed; checkpoints: $(ls "$R"/dissipative/d1/seed*/RUN.h5.ckpt 2> /dev/null | wc -l)"
# A summary that is there is complete (the killed runs' output went to temporaries).
for j in $(summaries); do
  [ ! -e "$j" ] || check_summary "after the kill" "$j"
done
echo "make_concurrent: summary temporaries of the killed make: $(find "$R" -name '*.json.tmp*' | wc -l)"
for s in 1 2; do
  f="$R/dissipative/d1/seed$s/RUN.h5"
  if [ -e "$f" ]; then
    for g in /observables /particles /profiles; do
      h5diff -q "round1/d1_seed$s.h5" "$f" $g $g || fail "after the kill: $f exists but differs in $g"
    done
  fi
done
# A temporary whose shell is a zombie (dead, never reaped: what a container without an init
# reaper leaves of a killed recipe) is stale as well: plant one for d1/seed2's summary.
bash -c 'sleep 0.01 & echo $! > zombie.pid; exec sleep 60' & zombie_parent=$!
for _ in $(seq 1 200); do
  [ -s zombie.pid ] && [[ "$(cat /proc/"$(cat zombie.pid)"/stat 2> /dev/null)" =~ \)\ Z ]] && break
  sleep 0.01
done
zpid=$(cat zombie.pid)
kill -0 "$zpid" 2> /dev/null || fail "the planted zombie $zpid does not answer kill -0"
: > "$R/dissipative/d1/seed2/simulate.json.tmp$zpid"
make "${MAKE_ARGS[@]}" -j2 pipeline > make_d.log 2>&1 || { tail -20 make_d.log; fail "rerun after the kill"; }
kill "$zombie_parent" 2> /dev/null || true
grep -q "simulate: results/tiny/dissipative/d1/seed1/RUN.h5: resumed from results/tiny/dissipative/d1/seed1/RUN.h5.ckpt" make_d.log ||
  fail "the rerun did not resume d1/seed1 from its checkpoint"
echo "make_concurrent: the rerun: $(grep "resumed from" make_d.log | tr '\n' ';')"
check_complete "after the kill and rerun"
for s in 1 2; do
  for g in /observables /particles /profiles; do
    h5diff -q "round1/d1_seed$s.h5" "$R/dissipative/d1/seed$s/RUN.h5" $g $g ||
      fail "d1 seed$s: $g differs from round 1 after kill and resume"
  done
done
# ---- 3. render on a timing.log with a target repeated (the last time counts) and a cut line
cp "$R/timing.log" timing.keep
fit_target=$(awk '$1 == "fit" {print $2}' "$R/timing.log" | tail -1)
echo "fit $fit_target 1000" >> "$R/timing.log"
printf 'simulate %s 99' "$R/dissipative/d1/seed1/RUN.h5" >> "$R/timing.log"  # no newline
"$BIN/render" --study "$R" --out "$W/report3" --params params/study/tiny.json > render3.json ||
  fail "render on the edited timing.log"
check_timing_row "$W/report3/REPORT.md" fit "1 \\| 1000"
check_timing_row "$W/report3/REPORT.md" simulate 4
grep -q "^1 line(s) of timing.log were not of the form" "$W/report3/REPORT.md" ||
  fail "render did not report the line cut short as skipped"
cp timing.keep "$R/timing.log"
echo "make_concurrent: PASS"
