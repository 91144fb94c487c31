#!/usr/bin/env bash
# Bad input to make: exit 2, a message naming the file (or variable), the key and the rule, and
# nothing changed in the tree. In a scratch tree (tree.sh):
#   1. a study that does not exist (pipeline, scale, simulate): the missing params/study/<name>.json
#      named and the studies listed, before anything runs (no results/);
#   2. FORCE, JOBS and V with values they cannot have;
#   3. make check on a study with a misspelt key (t_mesa), an unknown top-level key
#      (lfo_segmnet), a diameter of 0, a family without a reference and a reference with r > 1:
#      every problem in one message each, with the file, the key path, the rule and, for the
#      unknown keys, the key meant; make check of a good study, and of every study, passes;
#   4. clean-results of a study with no folder, and of a name that is not a study's.
# usage: bad_input.sh BIN_DIR SOURCE_DIR
set -euo pipefail
TEST_NAME=make_bad_input
source "$(dirname "$0")/tree.sh"
make_tree "$1" "$2"

# every file with its size and time, every folder (whose time make.out changes) by name
snapshot() { find "$W" ! -name make.out \( -type d -printf '%p/\n' -o -printf '%p %s %T@\n' \) | sort; }
expect_refused() {  # $1 what, then make's arguments; make must exit 2 and change nothing
  local what=$1 before rc=0
  shift
  before=$(snapshot)
  mk "$@" > /dev/null || rc=$?
  [ $rc -eq 2 ] || fail "$what: make $* exit $rc, expected 2: $(cat make.out)"
  [ "$(snapshot)" = "$before" ] || fail "$what: make $* changed the tree: $(diff <(echo "$before") <(snapshot) | head)"
}
has() { grep -qF -- "$1" make.out || fail "$2: the message lacks '$1': $(cat make.out)"; }

# ---- 1. no such study
# every study of the scratch tree, by name in the order ls sorts them (the list make must give)
studies=$(cd "$W/params/study" && ls -- *.json | sed 's/\.json$//' | LC_ALL=C sort | tr '\n' ' ')
studies=${studies% }
for goal in pipeline scale simulate; do
  expect_refused "1. STUDY=nosuch $goal" STUDY=nosuch $goal
  has "params/study/nosuch.json" "1. $goal"
  has "the studies: $studies." "1. $goal"
done
[ ! -e results ] || fail "1. results/ was made"
echo "$TEST_NAME: 1. $(grep -o 'STUDY=nosuch.*' make.out)"

# ---- 2. variables
expect_refused "2. FORCE=yes" STUDY=tiny FORCE=yes scale
has "FORCE=yes: use FORCE=1" "2. FORCE"
expect_refused "2. JOBS=0" JOBS=0 ci
has "JOBS=0: a number of jobs >= 1" "2. JOBS"
expect_refused "2. V=2" V=2 help
has "V=2: use V=1" "2. V"
echo "$TEST_NAME: 2. FORCE=yes, JOBS=0, V=2 refused"

# ---- 3. make check
python3 - <<'EOF'
import json
s = json.load(open("params/study/tiny.json"))
s["run"]["t_mesa"] = s["run"].pop("t_meas")
s["lfo_segmnet"] = s.pop("lfo_segment")
s["families"]["dissipative"]["diameters"] = [2, 0]
s["families"]["bad_ref"] = {"diameters": [1]}
s["families"]["quasi_elastik"] = {"diameters": [1]}
json.dump(s, open("params/study/typos.json", "w"), indent=1)
r = json.load(open("params/reference/dissipative.json"))
r.update(family="bad_ref", r=1.5)
json.dump(r, open("params/reference/bad_ref.json", "w"), indent=1)
EOF
expect_refused "3. check" STUDY=typos check
f=params/study/typos.json
has "$f: key run.t_mesa: unknown key (additionalProperties: the keys of run are T0, dt_block, dt_prof, dt_snap, dt_tick, dt_ts, dz, t_eq, t_meas, z_top); did you mean t_meas?" "3."
has "$f: key run.t_meas: missing (required)" "3."
has "$f: key lfo_segmnet: unknown key (additionalProperties: the keys of the file are" "3."
has "did you mean lfo_segment?" "3."
has "$f: key families.dissipative.diameters[1]: 0: " "3."
has "$f: key families.quasi_elastik: no reference system params/reference/quasi_elastik.json" "3."
has "did you mean quasi_elastic?" "3."
has "params/reference/bad_ref.json: key r: 1.5: 1.5 is greater than the maximum of 1 (maximum 1)" "3."
has "check: 6 problem(s)" "3."
mk STUDY=tiny check > /dev/null || fail "3. make check STUDY=tiny: $(cat make.out)"
has "check: params/study/tiny.json: valid" "3. tiny"
rm params/study/typos.json params/reference/bad_ref.json
mk check > /dev/null || fail "3. make check (every study): $(cat make.out)"
[ "$(grep -c ': valid (study.schema.json)' make.out)" -eq "$(ls params/study/*.json | wc -l)" ] ||
  fail "3. make check did not check every study: $(cat make.out)"
expect_refused "3. check nosuch" STUDY=nosuch check
has "params/study/nosuch.json: no such study file" "3. nosuch"
echo "$TEST_NAME: 3. make check: 6 problems, one line each; every study of params/study/ valid"

# ---- 4. clean-results of what is not there
mkdir -p results/tiny && echo data > results/tiny/keep
expect_refused "4. clean-results STUDY=nosuch" STUDY=nosuch clean-results
has "there is no results/nosuch to remove; in results/: tiny" "4."
expect_refused "4. clean-results STUDY=../params" STUDY=../params clean-results
has "STUDY=../params: not a study name" "4."
[ -e params/reference/dissipative.json ] || fail "4. params/ removed"
echo "$TEST_NAME: 4. clean-results of no study / not a study's name refused"
echo "$TEST_NAME: PASS"
