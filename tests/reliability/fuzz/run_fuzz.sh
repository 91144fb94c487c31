#!/usr/bin/env bash
# Fuzzing: builds the two libFuzzer harnesses with Debian's clang
# (-fsanitize=fuzzer,address,undefined) straight from the sources they need, seeds their corpora
# from the repository's own JSON files and from small RUN.h5 files, and runs each for SECONDS.
# Crashes are written to OUT/<harness>_crash-*; a non-zero exit means a harness found one (or a
# kept regression input in fuzz/regressions/ still fails).
# usage: run_fuzz.sh OUT [SECONDS=180] [BIN_DIR=build/bin]
set -euo pipefail
OUT=$1 SECONDS_EACH=${2:-180} BIN=${3:-build/bin}
SRC=$(cd "$(dirname "$0")/../../.." && pwd)
mkdir -p "$OUT/corpus_params" "$OUT/corpus_run_h5"
# Absolute paths: the harnesses run inside OUT (make fuzz passes build/fuzz and build/bin).
OUT=$(cd "$OUT" && pwd) BIN=$(cd "$BIN" && pwd)
CXX=${CXX:-clang++}
FLAGS=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$SRC/stages" -I/usr/include/hdf5/serial)
echo "run_fuzz: building the harnesses with $CXX"
"$CXX" "${FLAGS[@]}" "$SRC/tests/reliability/fuzz/fuzz_params.cpp" "$SRC/stages/lib/io/json_reader.cpp" \
  "$SRC/stages/lib/io/params.cpp" "$SRC/stages/lib/io/errors.cpp" "$SRC/stages/lib/core/scaling.cpp" \
  "$SRC/stages/lib/core/run_params.cpp" -o "$OUT/fuzz_params"
"$CXX" "${FLAGS[@]}" "$SRC/tests/reliability/fuzz/fuzz_run_h5.cpp" "$SRC/stages/lib/io/run_h5.cpp" \
  "$SRC/stages/lib/io/h5_file.cpp" "$SRC/stages/lib/io/atomic_file.cpp" "$SRC/stages/lib/io/errors.cpp" \
  "$SRC/stages/lib/core/scaling.cpp" -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 \
  -o "$OUT/fuzz_run_h5"
cp "$SRC"/params/reference/*.json "$SRC"/params/study/*.json "$SRC"/tests/simulate/*.json \
   "$SRC"/tests/coarsegrain/*.json "$OUT/corpus_params/"
# Seeds of the RUN.h5 reader: two tiny real runs (60 particles; a box and a leidenfrost run),
# made again (and the corpus grown from older ones dropped) when simulate is newer than they are:
# a corpus of files of an older format would only test the reader's refusal of that format.
for f in mda_box mda_leidenfrost; do
  if [ ! -e "$OUT/corpus_run_h5/$f.h5" ] || [ "$BIN/simulate" -nt "$OUT/corpus_run_h5/$f.h5" ]; then
    find "$OUT/corpus_run_h5" -type f -delete
    break
  fi
done
for f in mda_box mda_leidenfrost; do
  [ -e "$OUT/corpus_run_h5/$f.h5" ] ||
    "$BIN/simulate" --params "$SRC/tests/simulate/$f.json" --out "$OUT/corpus_run_h5/$f.h5" --quiet > /dev/null
done
status=0
# LeakSanitizer: full malloc stacks (libhdf5 has no frame pointers) and the suppression of a
# leak inside libhdf5 (lsan.supp); first a check that a leak of ours is still reported.
export ASAN_OPTIONS=${ASAN_OPTIONS:-fast_unwind_on_malloc=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$SRC/tests/reliability/fuzz/lsan.supp}
if (cd "$OUT" && FUZZ_SELFTEST_LEAK=1 ./fuzz_run_h5 "$OUT/corpus_run_h5/mda_box.h5" > "$OUT/selftest.log" 2>&1) ||
   ! grep -q "detected memory leaks" "$OUT/selftest.log"; then
  echo "run_fuzz: a leaked variable-length string was not reported by LeakSanitizer (lsan.supp too broad?)"
  status=1
fi
# The seeds must be read without error (FUZZ_EXPECT_VALID makes the harness abort otherwise).
for f in mda_box mda_leidenfrost; do
  if ! (cd "$OUT" && FUZZ_EXPECT_VALID=1 ./fuzz_run_h5 "$OUT/corpus_run_h5/$f.h5" > "$OUT/seed.log" 2>&1); then
    echo "run_fuzz: seed $f.h5 is not read by io::read_run_h5:"
    grep -m1 "rejected" "$OUT/seed.log"
    status=1
  fi
done
# The inputs of crashes found before, once each (they pass once the bug is fixed).
for f in "$SRC"/tests/reliability/fuzz/regressions/*; do
  h=params; case "$f" in *.h5) h=run_h5 ;; esac
  if ! (cd "$OUT" && ./fuzz_$h "$f" > "$OUT/regression.log" 2>&1); then
    echo "run_fuzz: regression input $(basename "$f") still fails:"
    grep -m1 -E "what\(\)|SUMMARY" "$OUT/regression.log"
    status=1
  fi
done
for h in params run_h5; do
  echo "run_fuzz: fuzz_$h for $SECONDS_EACH s"
  opts=(-max_len=300000)
  [ $h = params ] && opts=(-max_len=8192 -dict="$SRC/tests/reliability/fuzz/json.dict")
  (cd "$OUT" && ./fuzz_$h "${opts[@]}" -max_total_time="$SECONDS_EACH" -timeout=20 \
     -artifact_prefix="$OUT/${h}_" "$OUT/corpus_$h" > "$OUT/fuzz_$h.log" 2>&1) || status=1
  grep -E "^#[0-9]+ *DONE|Done [0-9]+ runs|ERROR|SUMMARY" "$OUT/fuzz_$h.log" | tail -3
done
ls "$OUT"/*crash-* "$OUT"/*leak-* "$OUT"/*timeout-* 2> /dev/null && status=1
exit $status
