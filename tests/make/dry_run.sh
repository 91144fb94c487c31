#!/usr/bin/env bash
# `make -n` lists what would run, and editing a stage's source rebuilds that stage and reruns
# exactly what depends on it. In a scratch tree (tree.sh) with the tiny study made once, stage
# sources and a cmake that relinks a stage only when one of its sources is newer (fake_cmake):
#   1. up to date: `make -n pipeline` lists no run and no stage, and builds nothing;
#   2. one RUN.json newer than its RUN.h5: `make -n simulate` lists exactly that run;
#   3. stages/render/main.cpp edited: `make -n pipeline` lists render and nothing else (cmake
#      asked for render only), `make pipeline` reruns render alone; the same for
#      stages/lib/hydro/ (continuum only, then render, which reads its output);
#   4. a header no stage includes (cmake relinks nothing): one make asks cmake once, reruns
#      nothing, and the next make asks nothing and says nothing about a build;
#   5. the build line: one line per stage built, cmake's output in build/build.log; a failing
#      build prints the compiler's error, not cmake's progress lines, names the log, exit != 0;
#   6. stages/lib/core/ edited: every stage relinked, `make -n pipeline` lists all four runs.
# usage: dry_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
TEST_NAME=make_dry_run
source "$(dirname "$0")/tree.sh"
make_tree "$1" "$2"
add_fake_sources
fake_cmake
M=(STUDY=tiny -j2)

mk "${M[@]}" pipeline > /dev/null || fail "the first make: $(tail -20 make.out)"
[ -s "$R/report/REPORT.md" ] || fail "no report after the first make"

# ---- 1. up to date
rm -f cmake.calls
out=$(mk "${M[@]}" -n pipeline) || fail "make -n: $out"
[ -z "$(dry_runs <<< "$out")" ] || fail "1. up to date, make -n lists runs: $(dry_runs <<< "$out")"
grep -qE 'bin/(coarsegrain|lfo|fit|continuum|render) ' <<< "$out" && fail "1. make -n lists a stage: $out"
[ ! -e cmake.calls ] || fail "1. make -n built: $(cat cmake.calls)"
echo "$TEST_NAME: 1. up to date: make -n lists nothing ($(wc -l <<< "$out") lines)"

# ---- 2. one run's RUN.json newer than its RUN.h5
touch "$R/dissipative/d1/seed2/RUN.json"
got=$(mk "${M[@]}" -n simulate | dry_runs)
[ "$got" = "results/tiny/dissipative/d1/seed2/RUN.json" ] || fail "2. make -n simulate lists: $got"
n=$(timing_lines)
mk "${M[@]}" simulate > /dev/null || fail "2. make simulate: $(tail make.out)"
[ "$(ran_since $n)" = "simulate results/tiny/dissipative/d1/seed2/RUN.h5" ] || fail "2. make simulate ran: $(ran_since $n)"
mk "${M[@]}" pipeline > /dev/null || fail "2. make pipeline: $(tail make.out)"
echo "$TEST_NAME: 2. a RUN.json touched: make -n lists that run alone, make reruns it"

# ---- 3. a stage's source edited: that stage alone (and what reads its output)
edit_and_check() {  # $1 source file, $2 the stages cmake relinks, $3 the targets rerun
  echo "// edited" >> "$1"
  rm -f cmake.calls
  local out got n
  out=$(mk "${M[@]}" -n pipeline) || fail "$1: make -n: $out"
  got=$(awk '$1 == "relinked" {print $2}' cmake.calls | sort | tr '\n' ' ')
  [ "$got" = "$2" ] || fail "$1: make -n relinked '$got', expected '$2'"
  [ -z "$(dry_runs <<< "$out")" ] || fail "$1: make -n lists runs: $(dry_runs <<< "$out")"
  n=$(timing_lines)
  mk "${M[@]}" pipeline > /dev/null || fail "$1: make: $(tail make.out)"
  got=$(ran_since $n | awk '{print $1}' | sort | tr '\n' ' ')
  [ "$got" = "$3" ] || fail "$1: make reran '$got', expected '$3'"
  echo "$TEST_NAME: 3. $1 edited: relinked ${2% }; reran ${3% }"
}
edit_and_check stages/render/main.cpp "render " "render "
edit_and_check stages/lib/hydro/column.cpp "continuum " "continuum continuum render "

# ---- 4. a file no stage includes
echo "// edited" >> stages/lib/core/unused.h
rm -f cmake.calls
n=$(timing_lines)
mk "${M[@]}" pipeline > /dev/null || fail "4. make: $(tail make.out)"
[ -z "$(ran_since $n)" ] || fail "4. unused.h edited: make reran $(ran_since $n)"
[ "$(grep -c -- '--build' cmake.calls)" -ge 1 ] || fail "4. cmake was not asked"
grep -q relinked cmake.calls && fail "4. relinked: $(cat cmake.calls)"
rm -f cmake.calls
out=$(mk "${M[@]}" pipeline) || fail "4. make again: $out"
[ ! -e cmake.calls ] || fail "4. the next make asked cmake again: $(cat cmake.calls)"
grep -q '^build ' <<< "$out" && fail "4. the next make printed a build line: $out"
echo "$TEST_NAME: 4. a header no stage includes: cmake asked once, nothing reran, then quiet"

# ---- 5. the build's output: one line per stage, the log in build/build.log; a failure
echo "// edited" >> stages/lfo/main.cpp
out=$(mk STUDY=tiny lfo) || fail "5. make lfo: $out"
[ "$(grep -c "^build " <<< "$out")" -eq 1 ] || fail "5. build lines: $out"
grep -q '%\]' <<< "$out" && fail "5. cmake's progress lines in make's output: $out"
grep -q 'Built target lfo' build/build.log || fail "5. build/build.log lacks cmake's output"
echo "// edited" >> stages/fit/main.cpp
rc=0
out=$(FAKE_CMAKE_FAIL=1 mk STUDY=tiny fit) || rc=$?
[ $rc -ne 0 ] || fail "5. a failed build: make exit 0"
grep -q "stages/fit/main.cpp:3:1: error: expected ';'" <<< "$out" || fail "5. the compiler's error not shown: $out"
grep -q '%\] Building' <<< "$out" && fail "5. cmake's progress lines shown on failure: $out"
grep -q 'build/build.log' <<< "$out" || fail "5. the failure does not name build/build.log: $out"
grep -q '%\] Building' build/build.log || fail "5. build/build.log lacks the progress lines"
out=$(mk STUDY=tiny V=1 fit) || fail "5. make fit V=1: $out"
grep -q '%\] Building' <<< "$out" || fail "5. V=1 does not show cmake's output"
echo "$TEST_NAME: 5. one build line per stage; on failure the error and the log's name (exit $rc)"
# ---- 6. the core library edited: every stage relinked, every run listed
echo "// edited" >> stages/lib/core/engine.h
rm -f cmake.calls
got=$(mk "${M[@]}" -n pipeline | dry_runs | wc -l)
[ "$got" -eq 4 ] || fail "6. make -n after engine.h lists $got runs, expected 4"
[ "$(grep -c '^relinked' cmake.calls)" -eq 7 ] || fail "6. relinked: $(grep relinked cmake.calls)"
echo "$TEST_NAME: 6. stages/lib/core/engine.h edited: all 7 stages relinked, make -n lists all 4 runs"

echo "$TEST_NAME: PASS"
