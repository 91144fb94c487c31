#!/usr/bin/env python3
"""tools/analysis/timings.py: the cost table of a synthetic report adds up, the committed paper
report's runs add up to its own "Simulation total" line, and bad input exits 2 writing nothing."""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.path.join(ROOT, "tools", "analysis", "timings.py")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


REPORT = """# Macroscopically identical granular systems: report of the `toy` study

## Provenance

- Code version of the simulations (RUN.h5): `abc1234`

Runs (from the attributes of each RUN.h5):

| family | d [d_1] | seed | N | events | t_end [sqrt(d_1/g)] | wall [s] |
|---|---|---|---|---|---|---|
| dissipative | 1 | 1 | 300 | 1000 | 100 | 2 |
| dissipative | 1 | 2 | 300 | 3000 | 100 | 6 |
| dissipative | 0.5 | 1 | 600 | 8000 | 200 | 10 |

Wall time per stage (timing.log; summed):

| stage | runs | wall time [s] |
|---|---|---|
| simulate | 3 | 18.5 |
"""
MAKE_TIMES = ("date,target,code_version,elapsed_s,machine_state,note\n"
              "2026-01-01,make toy,abc1234,3725,idle,a note\n")

with tempfile.TemporaryDirectory() as tmp:
    rep, times, out = (os.path.join(tmp, n) for n in ("REPORT.md", "times.csv", "TIMINGS.md"))
    open(rep, "w").write(REPORT)
    open(times, "w").write(MAKE_TIMES)
    r = run("--out", out, "--make-times", times, rep)
    check(r.returncode == 0, f"a synthetic report: exit 0 ({r.stderr.strip()})")
    page = open(out).read() if os.path.exists(out) else ""
    # d = 1: 2 runs, mean 2000 events, mean wall 4 s, 4000 / 8 = 500 events/s, 0.04 s per unit
    check("| dissipative | 1 | 2 | 300 | 100 | 2e+03 | 4 | 500 | 0.04 |" in page, "the d = 1 row's means")
    check("| dissipative | 1/2 | 1 | 600 | 200 | 8e+03 | 10 | 800 | 0.05 |" in page, "the d = 1/2 row")
    check("3 runs, 1.2e+04 events in 18 s" in page, "the study total")
    check("| 2026-01-01 | `make toy` | `abc1234` | 1 h 2 min 5 s | idle | a note |" in page,
          "the make-times row (3725 s = 1 h 2 min 5 s)")
    check("| simulate | 3 | 18.5 |" in page, "the stage table copied")

    # the committed paper report: the runs add up to its own total line
    paper = os.path.join(ROOT, "report", "REPORT.md")
    r = run("--out", out, "--make-times", times, paper)
    check(r.returncode == 0, "the committed paper report: exit 0")
    total = re.search(r"Simulation total: (\d+) events", open(paper).read())
    page = open(out).read()
    got = re.search(r"(\d+) runs, ([0-9.e+]+) events", page)
    check(total is not None and got is not None and
          abs(float(got.group(2)) - int(total.group(1))) <= 5e-4 * int(total.group(1)),
          "the paper report's events add up to its 'Simulation total' line")

    # bad input: exit 2, the file named, nothing written
    os.remove(out)
    open(rep, "w").write("# Macroscopically identical granular systems: report of the `toy` study\n")
    r = run("--out", out, "--make-times", times, rep)
    check(r.returncode == 2 and "no runs table" in r.stderr and rep in r.stderr,
          f"a report without a runs table: exit 2 naming it ({r.stderr.strip()})")
    check(not os.path.exists(out), "nothing written on bad input")
    open(rep, "w").write(REPORT)
    open(times, "w").write("date,target,code_version,elapsed_s,machine_state,note\n"
                           "2026-01-01,make toy,abc1234,soon,idle,\n")
    r = run("--out", out, "--make-times", times, rep)
    check(r.returncode == 2 and "elapsed_s" in r.stderr and "line 2" in r.stderr,
          f"a non-numeric elapsed time: exit 2 naming line and column ({r.stderr.strip()})")
    open(rep, "w").write("not a report\n")
    r = run("--out", out, "--make-times", times, rep)
    check(r.returncode == 2 and "not a study report" in r.stderr, "a file that is no report")
    check(not os.path.exists(out), "still nothing written")

print(f"{len(failures)} failed" if failures else "all checks passed")
sys.exit(1 if failures else 0)
