#!/usr/bin/env bash
# The soak: 10^9 events of the paper's dissipative d = 1/16 run (N = 4800) with a validation
# pass every 10^7 events (tests/reliability/soak.cpp). About 25 minutes on one idle core of the
# development machine (8e5 events/s).
# usage: soak.sh BIN_DIR WORK_DIR OUT_JSON [EVENTS] [EVERY]
# The soak runs inside WORK_DIR, so OUT_JSON names the run file relative to it (no path of the
# machine it ran on).
set -euo pipefail
BIN=$1 WORK=$2 OUT=$3 EVENTS=${4:-1e9} EVERY=${5:-1e7}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$WORK" "$(dirname "$OUT")"
BIN=$(cd "$BIN" && pwd)
OUT=$(cd "$(dirname "$OUT")" && pwd)/$(basename "$OUT")
"$BIN/scale" --reference "$SRC/params/reference/dissipative.json" \
  --study "$SRC/params/study/paper.json" --out "$WORK" > /dev/null
cd "$WORK"
RUN=dissipative/d1_16/seed101/RUN.json  # the first seed of params/study/paper.json
"$BIN/reliability_soak" --params "$RUN" --events "$EVENTS" --every "$EVERY" 2> soak.log \
  > "$OUT.tmp" || { tail -5 soak.log; cat "$OUT.tmp"; rm -f "$OUT.tmp"; exit 1; }
mv "$OUT.tmp" "$OUT"
tail -1 soak.log
cat "$OUT"
