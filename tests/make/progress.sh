#!/usr/bin/env bash
# The progress lines of `make simulate` count this make's runs only, and the first one comes
# before the first run. In a scratch tree (tree.sh), the tiny study (four runs, the d = 1 pair
# chained from d = 2):
#   1. the first make -j2: "4 runs to do (this make), about T with 2 jobs" once, before the first
#      run starts, from the built-in speed (no run measured); then after each run "k of 4 runs
#      done", k the runs ended by then, each k once (runs ending together print one line), up
#      to 4;
#   2. the two d = 1 RUN.json touched: "2 runs to do (this make)", from the runs measured in 1,
#      about the wall time those two took there (both at once on the 2 jobs, the cost of the
#      same d measured: their mean); "2 of 2" once, no count of 4;
#   3. up to date: no progress line at all;
#   4. with -j1 the same two runs are estimated one after the other (the sum).
# usage: progress.sh BIN_DIR SOURCE_DIR
set -euo pipefail
TEST_NAME=make_progress
source "$(dirname "$0")/tree.sh"
make_tree "$1" "$2"

count() { grep -c -- "$1" make.out || true; }
first_line() { grep -n -m1 -- "$1" make.out | cut -d: -f1; }

# ---- 1. a fresh study
mk STUDY=tiny -j2 simulate > /dev/null || fail "1. make: $(tail -20 make.out)"
[ "$(count 'runs to do')" -eq 1 ] || fail "1. plan lines: $(grep 'runs to do' make.out)"
plan=$(grep 'runs to do' make.out)
[[ "$plan" =~ ^pipeline:\ 4\ runs\ to\ do\ \(this\ make\),\ about\ [0-9.]+\ s\ with\ 2\ jobs\ \(cost\ model:\ the\ paper\ study.s\ speed,\ no\ run\ measured\ here\ yet\)$ ]] ||
  fail "1. the plan line: $plan"
[ "$(first_line 'runs to do')" -lt "$(first_line '^simulate results/')" ] || fail "1. the plan came after the first run: $(cat make.out)"
# after each run the count of the runs ended by then, each count once (two runs ending together
# print one line): growing, up to "4 of 4"
counts=$(grep -oE '^pipeline: [0-9]+ of 4 runs done \(this make\)' make.out | awk '{print $2}' | tr '\n' ' ')
[ "$(count 'runs done')" -ge 2 ] || fail "1. progress lines: $(grep 'runs done' make.out)"
awk '{for (i = 2; i <= NF; i++) if ($i <= $(i - 1)) exit 1; exit $NF != 4}' <<< "$counts" ||
  fail "1. the counts $counts do not grow to 4, each once"
grep -q '^pipeline: 4 of 4 runs done (this make), in ' make.out || fail "1. the last line: $(grep 'runs done' make.out)"
echo "$TEST_NAME: 1. $plan"

# ---- 2. two of the four again: counted alone, estimated from the measured runs
mean=$(python3 -c 'import json, sys; w = [json.loads(open(p).read().splitlines()[-1])["wall_s"] for p in sys.argv[1:]]; print(sum(w) / len(w))' \
  "$R"/dissipative/d1/seed{1,2}/simulate.json)
touch "$R"/dissipative/d1/seed{1,2}/RUN.json
mk STUDY=tiny -j2 simulate > /dev/null || fail "2. make: $(tail -20 make.out)"
plan=$(grep 'runs to do' make.out) || fail "2. no plan line: $(cat make.out)"
[[ "$plan" =~ ^pipeline:\ 2\ runs\ to\ do\ \(this\ make\),\ about\ ([0-9.]+)\ s\ with\ 2\ jobs\ \(cost\ model:\ 4\ measured\ runs\)$ ]] ||
  fail "2. the plan line: $plan"
est=${BASH_REMATCH[1]}
python3 -c "import sys; e, m = $est, $mean; sys.exit(abs(e - m) > 0.05 + 0.02 * m)" ||
  fail "2. estimated $est s for two runs at once whose cost was measured as $mean s each"
grep -q ' of 4 ' make.out && fail "2. a count of all four runs: $(grep 'runs done' make.out)"
[ "$(count '^pipeline: 2 of 2 runs done (this make), in ')" -eq 1 ] || fail "2. '2 of 2': $(grep 'runs done' make.out)"
[ "$(count '^pipeline: 1 of 2 runs done (this make); about')" -le 1 ] || fail "2. '1 of 2': $(grep 'runs done' make.out)"
echo "$TEST_NAME: 2. $plan (measured: $mean s each)"

# ---- 3. nothing to do: no progress line
mk STUDY=tiny -j2 simulate > /dev/null || fail "3. make: $(tail -20 make.out)"
grep -q '^pipeline:' make.out && fail "3. up to date, yet: $(grep '^pipeline:' make.out)"
echo "$TEST_NAME: 3. up to date: no progress line"

# ---- 4. one job: the two runs one after the other
mean=$(python3 -c 'import json, sys; w = [json.loads(open(p).read().splitlines()[-1])["wall_s"] for p in sys.argv[1:]]; print(sum(w) / len(w))' \
  "$R"/dissipative/d1/seed{1,2}/simulate.json)
touch "$R"/dissipative/d1/seed{1,2}/RUN.json
mk STUDY=tiny simulate > /dev/null || fail "4. make: $(tail -20 make.out)"
plan=$(grep 'runs to do' make.out) || fail "4. no plan line: $(cat make.out)"
[[ "$plan" =~ about\ ([0-9.]+)\ s\ with\ 1\ job\ \( ]] || fail "4. the plan line: $plan"
est=${BASH_REMATCH[1]}
python3 -c "import sys; e, m = $est, $mean; sys.exit(abs(e - 2 * m) > 0.05 + 0.04 * m)" ||
  fail "4. estimated $est s for two runs in turn whose cost was measured as $mean s each"
echo "$TEST_NAME: 4. $plan (measured: $mean s each)"
echo "$TEST_NAME: PASS"
