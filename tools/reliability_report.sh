#!/usr/bin/env bash
# Fills the soak section of report/RELIABILITY.md (between the lines "<!-- soak:begin -->" and
# "<!-- soak:end -->") from report/soak.json, the summary `make soak` writes
# (tests/reliability/soak.sh). Without soak.json the section says so. Run it after `make soak`:
#   tools/reliability_report.sh [SOAK_JSON=report/soak.json] [REPORT=report/RELIABILITY.md]
# Exit 1 if the soak failed a validation pass (the section is written all the same).
set -euo pipefail
SOAK=${1:-report/soak.json}
REPORT=${2:-report/RELIABILITY.md}
python3 - "$SOAK" "$REPORT" << 'EOF'
import datetime, json, os, sys

soak_file, report = sys.argv[1], sys.argv[2]
begin, end = "<!-- soak:begin -->", "<!-- soak:end -->"
text = open(report).read()
if begin not in text or end not in text:
    sys.exit(f"{report}: no {begin} ... {end} section")
status = 0
if not os.path.exists(soak_file):
    body = (f"No `{soak_file}` yet: the 10^9-event soak has not been run at this version. "
            "Run `make soak` (about 25 min of one core), then `tools/reliability_report.sh`.\n")
else:
    s = json.load(open(soak_file))
    need = ["events", "passes", "failures", "max_energy_balance_rel_err", "wall_s", "t", "N", "d"]
    missing = [k for k in need if k not in s]
    if missing:
        sys.exit(f"{soak_file}: missing keys {missing}")
    when = datetime.datetime.fromtimestamp(os.path.getmtime(soak_file)).strftime("%Y-%m-%d %H:%M")
    ok = s["failures"] == 0 and s["passes"] > 0
    status = 0 if ok else 1
    rows = [
        ("run", f"`{s.get('params', '?')}` in the soak's work folder (N = {s['N']}, d = {s['d']:g})"),
        ("events", f"{s['events']:,}".replace(",", " ")),
        ("simulated time t", f"{s['t']:.4g}"),
        ("validation passes", f"{s['passes']}"),
        ("failed passes", f"{s['failures']}" +
         (f" (first: {s['first_failure']})" if s.get("first_failure") else "")),
        ("largest energy balance error (relative)", f"{s['max_energy_balance_rel_err']:.3g}"),
        ("wall time", f"{s['wall_s']:.0f} s ({s['wall_s'] / 3600:.2f} h)"),
        ("events per second (wall)", f"{s.get('events_per_s', s['events'] / s['wall_s']):.3g}"),
        ("soak.json written", when),
    ]
    body = "| quantity | value |\n|---|---|\n" + "".join(f"| {k} | {v} |\n" for k, v in rows)
    body += ("\nResult: " + ("**passed**: every pass found no overlap beyond 1e-10 d, no particle "
             "below the floor by more than 1e-10 d and an energy balance error below the soak's "
             "--max-energy-error (1e-9 as `make soak` runs it)."
             if ok else "**FAILED** (see the first failure above).") + "\n")
    body += f"\n(From `{soak_file}` by `tools/reliability_report.sh`.)\n"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
tmp = report + ".tmp"
with open(tmp, "w") as f:
    f.write(head + begin + "\n" + body + end + tail)
os.replace(tmp, report)
print(f"{report}: soak section from {soak_file if os.path.exists(soak_file) else '(none)'}")
sys.exit(status)
EOF
