#!/usr/bin/env bash
# make help is the default goal and lists every target and every variable, one line each. In a
# scratch tree (tree.sh):
#   1. `make` with no goal prints what `make help` prints, exit 0;
#   2. every target of make's database (read with a pipeline goal too, for the rules only
#      pipeline goals read) has a line, and every line names a target there;
#   3. every variable the makefiles let the command line set (VAR ?= ...) has a line, among
#      them those a newcomer needs (STUDY JOBS FORCE LAUNCH ROUNDS BASELINE PEER_EDMD FAMILY D V),
#      and every variable a target's line names in brackets has one;
#   4. no line is wider than 100 characters.
# usage: help.sh BIN_DIR SOURCE_DIR
set -euo pipefail
TEST_NAME=make_help
source "$(dirname "$0")/tree.sh"
make_tree "$1" "$2"

# ---- 1. the default goal
mk > /dev/null || fail "1. make: $(cat make.out)"
cp make.out default.out
mk help > /dev/null || fail "1. make help: $(cat make.out)"
cmp -s default.out make.out || fail "1. make and make help differ: $(diff default.out make.out | head)"
grep -q '^make <target> \[VARIABLE=value ...\]; the default target is help' make.out || fail "1. no header: $(head -3 make.out)"
cp make.out help.out

# ---- 2. every target, and only targets
listed=$(awk '/^Targets|Targets:$/ {t = 1; next} /^Variables/ {t = 0} t && /^  [^ ]/ {print $1}' help.out | sort)
database() {  # the targets make knows (not files, not patterns, not special targets)
  make -pq "$@" 2> /dev/null | awk '/^# Not a target/ {skip = 1; next}
    /^[A-Za-z0-9][^ :=#%]*:([^=]|$)/ {if (!skip) {sub(/:.*/, ""); print}} {skip = 0}' | grep -v / || true
}
known=$( { database help; database STUDY=tiny scale; } | sort -u)
[ -n "$known" ] || fail "2. no target read from make's database"
missing=$(comm -23 <(echo "$known") <(echo "$listed") | tr '\n' ' ')
[ -z "$missing" ] || fail "2. targets without a help line: $missing"
extra=$(comm -13 <(echo "$known") <(echo "$listed") | tr '\n' ' ')
[ -z "$extra" ] || fail "2. help lines for no target: $extra"
echo "$TEST_NAME: 2. $(wc -l <<< "$listed") targets, each with its line"

# ---- 3. every variable
vars=$(awk '/^Variables/ {v = 1; next} v && /^  [A-Z]/ {sub(/=.*/, "", $1); print $1}' help.out | sort -u)
settable=$(grep -hoE '^[A-Z_][A-Z0-9_]* \?=' Makefile mk/*.mk | awk '{print $1}' | sort -u)
missing=$(comm -23 <(echo "$settable") <(echo "$vars") | tr '\n' ' ')
[ -z "$missing" ] || fail "3. variables without a help line: $missing"
for v in STUDY JOBS FORCE LAUNCH ROUNDS BASELINE PEER_EDMD FAMILY D V; do
  grep -qx "$v" <<< "$vars" || fail "3. no help line for $v"
done
named=$(grep -oE '^  [^ ]+ +\[[^]]*\]' help.out | sed 's/.*\[//; s/\]//' | tr ' ' '\n' | grep -vx '\.\.\.' | sort -u)
for v in $named; do
  case "$v" in
    *\*) grep -q "^${v%\*}" <<< "$vars" || fail "3. $v named in brackets, no such variable line" ;;
    *) grep -qx "$v" <<< "$vars" || fail "3. $v named in brackets has no line of its own" ;;
  esac
done
echo "$TEST_NAME: 3. $(wc -l <<< "$vars") variables, each with its line"

# ---- 4. width
wide=$(awk 'length($0) > 100' help.out)
[ -z "$wide" ] || fail "4. lines wider than 100 characters: $wide"
echo "$TEST_NAME: PASS"
