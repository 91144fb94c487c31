#!/usr/bin/env bash
# The build behind one short line (the Makefile's build, build-asan and build/bin/<stage> rules).
#   mk/build.sh [--reconfigure] DIR [CMAKE_CONFIGURE_ARG ...] -- [TARGET ...]
# configures DIR with the given arguments (always with --reconfigure, otherwise only when DIR is
# not configured yet), then builds TARGET (all of them when none is given), two jobs, under a lock
# on DIR/.build.lock so that the rules of two stages (make -j) or two makes never build in DIR at
# once. cmake's output goes to DIR/build.log (V=1 in the environment: to the terminal as well);
# when the build fails, its messages are printed without cmake's progress lines, and the exit
# status is cmake's. With STAMP=FILE and NEWER="<files>" (make's $?), a target whose binary
# exists and whose stamp is newer than every file of NEWER is not built again: cmake judged those
# edits not to concern it the last time (e.g. a header it does not include), so the rule keeps
# quiet.
set -uo pipefail
reconfigure=0
[ "${1:-}" = --reconfigure ] && { reconfigure=1; shift; }
dir=$1
shift
configure=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do configure+=("$1"); shift; done
[ $# -gt 0 ] && shift
targets=("$@")
name=${targets[*]:-all}

if [ -n "${STAMP:-}" ] && [ -e "$STAMP" ] && [ ${#targets[@]} -eq 1 ] && [ -x "$dir/bin/${targets[0]}" ]; then
  stale=0
  for f in ${NEWER:-}; do [ "$f" -nt "$STAMP" ] && { stale=1; break; }; done
  [ $stale = 0 ] && exit 0
fi

# The make that runs this passes its flags on (MAKEFLAGS): under make -n, cmake's own make would
# only print what it would build. The build is its own, with its own two jobs.
unset MAKEFLAGS MFLAGS MAKELEVEL
mkdir -p "$dir"
exec 9> "$dir/.build.lock"
flock 9
log=$dir/build.log
echo "build $name (cmake in $dir, log $log)"
run() {  # the command's output into the log (and the terminal with V=1)
  if [ "${V:-0}" = 1 ]; then "$@" 2>&1 | tee -a "$log"; else "$@" >> "$log" 2>&1; fi
}
: > "$log"
s=$(date +%s)
rc=0
if [ $reconfigure = 1 ] || [ ! -e "$dir/CMakeCache.txt" ]; then
  run cmake -S . -B "$dir" "${configure[@]}" || rc=$?
fi
if [ $rc = 0 ]; then
  run cmake --build "$dir" -j2 ${targets[@]:+--target "${targets[@]}"} || rc=$?
fi
if [ $rc != 0 ]; then
  # The compiler's and cmake's messages, not the "[ 42%] Building ..." lines (V=1 showed them).
  [ "${V:-0}" = 1 ] || grep -v -E '^\[ *[0-9]+%\] |^(gmake|make)(\[[0-9]+\])?: (Entering|Leaving) directory' "$log" >&2
  echo "build $name: FAILED (exit $rc) after $(( $(date +%s) - s )) s; the full log: $log" >&2
  exit $rc
fi
[ -n "${STAMP:-}" ] && mkdir -p "$(dirname "$STAMP")" && touch "$STAMP"
[ $(( $(date +%s) - s )) -ge 5 ] && echo "build $name: done in $(( $(date +%s) - s )) s"
exit 0
