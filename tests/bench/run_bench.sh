#!/usr/bin/env bash
# make bench: single-thread events and collisions per second of `simulate`, measured here.
#   tests/bench/run_bench.sh BIN_DIR OUT.md
# Elastic hard spheres in the box scene (N = 10976, FCC start, kT = m = d = 1) at phi = 0.30 and
# 0.45, with the pressure each run measured, and the Leidenfrost S_d at d = 1/8 of both families
# (params/bench/leidenfrost_d1_8.json: the paper's S_1/8, t = 0..30). Runs one at a time; numbers vary with load.
set -euo pipefail
bin=$1
out=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3
field() { $py -c "import json,sys; d=json.loads(open(sys.argv[1]).read().splitlines()[-1]); print(d.get(sys.argv[2],''))" "$1" "$2"; }

rows=""
for phi in 030 045; do
  "$bin/simulate" --quiet --params params/bench/box_phi$phi.json --out "$work/box$phi.h5" > "$work/box$phi.json"
  s="$work/box$phi.json"
  rows+="| box, phi = 0.${phi:1}, N = 10976 | $(field $s events_per_s) | $($py -c "import json;d=json.load(open('$s'));print(d['collisions_pair']/d['wall_s'])") | Z = $(field $s Z) +- $(field $s Z_err) | $(field $s wall_s) |"$'\n'
done
for fam in dissipative quasi_elastic; do
  "$bin/scale" --reference params/reference/$fam.json --study params/bench/leidenfrost_d1_8.json \
    --out "$work/study" > /dev/null
  run="$work/study/$fam/d1_8/seed1/RUN.json"
  "$bin/simulate" --quiet --params "$run" --out "$work/$fam.h5" > "$work/$fam.json"
  s="$work/$fam.json"
  rows+="| leidenfrost $fam, d = 1/8, t = 0..30 | $(field $s events_per_s) | $($py -c "import json;d=json.load(open('$s'));print(d['collisions_pair']/d['wall_s'])") | energy balance $(field $s energy_balance_rel_err) | $(field $s wall_s) |"$'\n'
done
# Cost per event against N (box, phi = 0.30, FCC start N = 4 k^3, about 9 events per particle
# and time unit: t_meas ~ 2.5e5 / N, at least 1, for 2-9 million events per run; the tick stays
# 1, as in the studies: every tick re-predicts all N), and peak memory per particle (max RSS / N).
scan=""
for k in 7 14 28 64; do
  n=$((4 * k * k * k))
  tm=$($py -c "print(max(1, round(2.5e5 / $n)))")
  $py - "$n" "$tm" "$work/scan$n.json" <<'PY'
import json, math, sys
n, tm, out = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
j = json.load(open("params/bench/box_phi030.json"))
j["system"]["N"] = n
j["system"]["L"] = (n * math.pi / 6 / 0.30) ** (1 / 3)
j["run"].update(t_eq=0, t_meas=tm, dt_ts=0.5, dt_prof=0.5, dt_block=1)
j["provenance"]["purpose"] = "make bench: cost per event against N"
json.dump(j, open(out, "w"), indent=2)
PY
  /usr/bin/time -f "%M" -o "$work/rss$n" "$bin/simulate" --quiet --params "$work/scan$n.json" \
    --out "$work/scan$n.h5" > "$work/scan$n.out"
  s="$work/scan$n.out"
  rss_kb=$(cat "$work/rss$n")
  scan+="| $n | $(field $s events_per_s) | $($py -c "import json;d=json.loads(open('$s').read().splitlines()[-1]);print(f\"{1e9 * d['wall_s'] / d['events']:.0f}\")") | $($py -c "print(f'{$rss_kb * 1024 / $n:.0f}')") | $(field $s wall_s) |"$'\n'
  rm -f "$work/scan$n.h5"
done
{
  echo "# Benchmark (make bench)"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load before start: $(cut -d' ' -f1 /proc/loadavg)."
  echo "Code version: $(git describe --always --dirty 2>/dev/null || echo unknown). Date: $(date -u +%Y-%m-%dT%H:%MZ)."
  echo "Command: \`make bench\` (tests/bench/run_bench.sh), one simulate at a time, single thread."
  echo
  echo "| case | events/s | pair collisions/s | physics check | wall s |"
  echo "|---|---|---|---|---|"
  printf "%s" "$rows"
  echo
  echo "Cost per event against N: elastic box, phi = 0.30, FCC start, t_meas ~ 2.5e5 / N; peak RSS"
  echo "(max resident set of the whole process, so small N is dominated by the program itself)."
  echo
  echo "| N | events/s | ns per event | peak RSS bytes per particle | wall s |"
  echo "|---|---|---|---|---|"
  printf "%s" "$scan"
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
