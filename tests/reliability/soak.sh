#!/usr/bin/env bash
# The soak of issue 8, part 3: 10^9 events of the paper's dissipative d = 1/16 run (N = 4800)
# with a validation pass every 10^7 events (tests/reliability/soak.cpp). About 25 minutes on one
# idle core of the development machine (8e5 events/s).
# usage: soak.sh BIN_DIR WORK_DIR OUT_JSON [EVENTS] [EVERY]
set -euo pipefail
BIN=$1 WORK=$2 OUT=$3 EVENTS=${4:-1e9} EVERY=${5:-1e7}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$WORK" "$(dirname "$OUT")"
"$BIN/scale" --reference "$SRC/params/reference/dissipative.json" \
  --study "$SRC/params/study/paper.json" --out "$WORK" > /dev/null
RUN="$WORK/dissipative/d1_16/seed1/RUN.json"
"$BIN/reliability_soak" --params "$RUN" --events "$EVENTS" --every "$EVERY" 2> "$WORK/soak.log" \
  > "$OUT.tmp" || { tail -5 "$WORK/soak.log"; cat "$OUT.tmp"; rm -f "$OUT.tmp"; exit 1; }
mv "$OUT.tmp" "$OUT"
tail -1 "$WORK/soak.log"
cat "$OUT"
