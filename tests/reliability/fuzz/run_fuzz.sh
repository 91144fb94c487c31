#!/usr/bin/env bash
# Fuzzing (issue 8, part 4): builds the two libFuzzer harnesses with Debian's clang
# (-fsanitize=fuzzer,address,undefined) straight from the sources they need, seeds their corpora
# from the repository's own JSON files and from small RUN.h5 files, and runs each for SECONDS.
# Crashes are written to OUT/crash-*; a non-zero exit means a harness found one.
# usage: run_fuzz.sh OUT [SECONDS=180] [BIN_DIR=build/bin]
set -euo pipefail
OUT=$1 SECONDS_EACH=${2:-180} BIN=${3:-build/bin}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$OUT/corpus_params" "$OUT/corpus_run_h5"
CXX=${CXX:-clang++}
FLAGS=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$SRC/stages" -I/usr/include/hdf5/serial)
echo "run_fuzz: building the harnesses with $CXX"
"$CXX" "${FLAGS[@]}" "$SRC/tests/reliability/fuzz/fuzz_params.cpp" "$SRC/stages/io/json_reader.cpp" \
  "$SRC/stages/io/params.cpp" "$SRC/stages/io/errors.cpp" "$SRC/stages/core/scaling.cpp" \
  "$SRC/stages/core/run_params.cpp" -o "$OUT/fuzz_params"
"$CXX" "${FLAGS[@]}" "$SRC/tests/reliability/fuzz/fuzz_run_h5.cpp" "$SRC/stages/io/run_h5.cpp" \
  "$SRC/stages/io/h5_file.cpp" "$SRC/stages/io/atomic_file.cpp" "$SRC/stages/io/errors.cpp" \
  "$SRC/stages/core/scaling.cpp" -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 \
  -o "$OUT/fuzz_run_h5"
cp "$SRC"/params/reference/*.json "$SRC"/params/study/*.json "$SRC"/tests/engine/*.json \
   "$SRC"/tests/fields/*.json "$OUT/corpus_params/"
# Seeds of the RUN.h5 reader: two tiny real runs (60 particles; a box and a leidenfrost run).
for f in mda_box mda_leidenfrost; do
  [ -e "$OUT/corpus_run_h5/$f.h5" ] ||
    "$BIN/simulate" --params "$SRC/tests/engine/$f.json" --out "$OUT/corpus_run_h5/$f.h5" --quiet > /dev/null
done
status=0
for h in params run_h5; do
  echo "run_fuzz: fuzz_$h for $SECONDS_EACH s"
  dict=(); [ $h = params ] && dict=(-dict="$SRC/tests/reliability/fuzz/json.dict")
  (cd "$OUT" && ./fuzz_$h "${dict[@]}" -max_total_time="$SECONDS_EACH" -max_len=65536 -timeout=20 \
     -artifact_prefix="$OUT/${h}_" "$OUT/corpus_$h" > "$OUT/fuzz_$h.log" 2>&1) || status=1
  grep -E "^#[0-9]+ *DONE|Done [0-9]+ runs|ERROR|SUMMARY" "$OUT/fuzz_$h.log" | tail -3
done
ls "$OUT"/*crash-* "$OUT"/*leak-* "$OUT"/*timeout-* 2> /dev/null && status=1
exit $status
