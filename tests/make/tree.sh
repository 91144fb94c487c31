# Sourced by the tests of tests/make/: a scratch copy of the tree for running make, as
# tests/reliability/make_concurrent.sh builds one, and the checks they share.
#   source tree.sh; make_tree BIN_DIR SOURCE_DIR
# makes $W (removed on exit) with the Makefile, mk/, tools/, docs/schema/, params/reference/ and
# params/study/ of SOURCE_DIR, a study "tiny" (dissipative d = 2 and 1, two seeds, chained:
# four runs of about a second), and build/bin/<stage> a two-line script that runs BIN_DIR's
# binary (a file of its own, whose time a test can change: "relink" it). There are no
# sources in $W: the binaries are up to date, and nothing is built unless a test adds sources
# (add_fake_sources) and a cmake (fake_cmake) to build them with.
# `mk` runs make in $W with the arguments given (stdout and stderr together, the exit status
# kept); `fail` ends the test.
STAGES="scale simulate coarsegrain lfo fit continuum render"

fail() { echo "$TEST_NAME: FAIL: $*" >&2; exit 1; }

make_tree() {
  BIN=$(cd "$1" && pwd)
  SRC=$(cd "$2" && pwd)
  for tool in make python3 gawk h5ls; do
    command -v $tool > /dev/null || { echo "$TEST_NAME: SKIP: $tool not installed"; exit 77; }
  done
  W=$(mktemp -d "${TMPDIR:-/tmp}/test_make_XXXXXX")
  trap 'rm -rf "$W"' EXIT
  mkdir -p "$W/params" "$W/docs" "$W/build/bin"
  cp "$SRC/Makefile" "$W/"
  cp -r "$SRC/mk" "$SRC/tools" "$W/"
  cp -r "$SRC/docs/schema" "$W/docs/"
  cp -r "$SRC/params/reference" "$SRC/params/study" "$W/params/"
  for b in $STAGES; do write_stage "$b"; done
  mkdir -p "$W/stages/render"
  ln -s "$SRC/stages/render/gnuplot" "$W/stages/render/gnuplot"
  touch "$W/build/.deps-ok"
  cat > "$W/params/study/tiny.json" <<'EOF'
{
  "name": "tiny",
  "start": "chained",
  "families": {"dissipative": {"diameters": [2, 1], "t_eq": 20}},
  "seeds": [1, 2],
  "run": {"T0": 1, "t_eq": 20, "t_meas": 60, "dt_ts": 0.01, "dt_prof": 0.1, "dt_snap": 20,
          "dz": 0.05, "dt_block": 5},
  "lfo_segment": 30
}
EOF
  R="$W/results/tiny"
  cd "$W"
}

write_stage() {  # build/bin/$1: runs the binary under test
  printf '#!/bin/sh\nexec "%s/%s" "$@"\n' "$BIN" "$1" > "$W/build/bin/$1.new"
  chmod +x "$W/build/bin/$1.new"
  mv -f "$W/build/bin/$1.new" "$W/build/bin/$1"
}

mk() {  # make in $W; output in $W/make.out (also on stdout), exit status returned
  local rc=0
  make --no-print-directory "$@" > "$W/make.out" 2>&1 || rc=$?
  cat "$W/make.out"
  return $rc
}

# The runs the output of `make -n` would start (their RUN.json), sorted.
dry_runs() { grep -oE -- '--params [^ ]+/RUN\.json' | sed 's/--params //' | sort -u; }

# Every stage run appends a line to the study's timing.log: the lines after line $1.
ran_since() { tail -n +$(($1 + 1)) "$R/timing.log" | awk '{print $1, $2}'; }
timing_lines() { if [ -e "$R/timing.log" ]; then wc -l < "$R/timing.log"; else echo 0; fi; }

# Sources for the stage rules (empty files, older than the binaries) and a cmake on PATH that
# "builds" like cmake would: a stage whose sources (stages/<stage>/, stages/lib/{core,analysis,io}
# and hydro for continuum, the CMake files) include one newer than its binary is relinked
# (build/bin/<stage> rewritten), except for files named unused*, which no stage includes. It
# logs each call to $W/cmake.calls; FAKE_CMAKE_FAIL=1 makes it fail like a compile error. Like
# cmake's make, it only pretends when the MAKEFLAGS it is given say -n.
add_fake_sources() {
  local f
  for f in CMakeLists.txt stages/CMakeLists.txt cmake/code_version.cmake \
           stages/lib/core/engine.h stages/lib/core/unused.h stages/lib/analysis/fields.cpp \
           stages/lib/io/run_h5.cpp stages/lib/hydro/column.cpp; do
    mkdir -p "$W/$(dirname "$f")"; : > "$W/$f"
  done
  for b in $STAGES; do mkdir -p "$W/stages/$b"; : > "$W/stages/$b/main.cpp"; done
  find "$W/stages" "$W/cmake" "$W/CMakeLists.txt" -type f -exec touch -d '-1 hour' {} +
}

fake_cmake() {
  mkdir -p "$W/fakebin"
  cat > "$W/fakebin/cmake" <<'EOF'
#!/usr/bin/env bash
echo "cmake $*" >> cmake.calls
if [ "$1" != --build ]; then  # configure: cmake -S . -B DIR ...
  while [ $# -gt 0 ]; do [ "$1" = -B ] && dir=$2; shift; done
  mkdir -p "$dir" && touch "$dir/CMakeCache.txt"; echo "-- Configuring done"; exit 0
fi
dir=$2; shift 2
# cmake's make takes the flags of a make above it: -n there would build nothing here
case "${MAKEFLAGS%% *}" in *n*) dry=1 ;; *) dry=0 ;; esac
targets=()
while [ $# -gt 0 ]; do
  case "$1" in --target) shift; while [ $# -gt 0 ] && [[ "$1" != -* ]]; do targets+=("$1"); shift; done ;;
               *) shift ;; esac
done
[ ${#targets[@]} -gt 0 ] || targets=(scale simulate coarsegrain lfo fit continuum render)
for t in "${targets[@]}"; do
  for i in $(seq 1 30); do echo "[ $i%] Building CXX object stages/$t/CMakeFiles/$t.dir/file$i.cpp.o"; done
  if [ -n "${FAKE_CMAKE_FAIL:-}" ]; then
    echo "stages/$t/main.cpp:3:1: error: expected ';' before '}' token"; exit 2
  fi
  libs="stages/lib/core stages/lib/analysis stages/lib/io"
  [ "$t" = continuum ] && libs="$libs stages/lib/hydro"
  newer=$(find stages/$t $libs CMakeLists.txt stages/CMakeLists.txt cmake -type f ! -name 'unused*' \
            -newer "$dir/bin/$t" 2> /dev/null | head -1)
  if [ -n "$newer" ] && [ $dry = 0 ]; then
    echo "[ 99%] Linking CXX executable ../bin/$t"
    touch "$dir/bin/$t"; echo "relinked $t" >> cmake.calls
  fi
  echo "[100%] Built target $t"
done
EOF
  chmod +x "$W/fakebin/cmake"
  export PATH="$W/fakebin:$PATH"
}
