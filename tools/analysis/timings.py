#!/usr/bin/env python3
"""report/TIMINGS.md: what the committed studies cost, written from their own provenance.

Reads each report's provenance (the runs table render writes from the attributes of every
RUN.h5, the stage table from timing.log, the code versions) and the dated elapsed times of whole
make targets (report/make_times.csv, one line per measured `make` invocation), and writes one
page: per study the cost per S_d (runs, N, time units, events, wall seconds per run, events per
second), the stage totals, and the measured elapsed times.

  tools/analysis/timings.py --out report/TIMINGS.md --make-times report/make_times.csv \
      report/REPORT.md report/extended/REPORT.md

Exit 2 (with the file and what is wrong) on a report without a runs table or a malformed
make_times.csv; the page is written whole or not at all.
"""
import argparse
import csv
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_io import die, write_atomic  # noqa: E402

RUNS_HEADER = "Runs (from the attributes of each RUN.h5):"
STAGES_HEADER = "Wall time per stage"
MAKE_TIMES_COLUMNS = ["date", "target", "code_version", "elapsed_s", "machine_state", "note"]


def table_after(lines, header, path):
    """The rows (lists of cells) of the first markdown table after the line starting with header."""
    start = next((i for i, line in enumerate(lines) if line.startswith(header)), None)
    if start is None:
        return None
    rows = []
    for line in lines[start + 1:]:
        if not line.startswith("|"):
            if rows:
                break
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if all(set(c) <= set("-: ") for c in cells):
            continue  # the separator line
        rows.append(cells)
    if len(rows) < 2:
        die(f"{path}: the table after '{header}' has no rows")
    return rows


def read_report(path):
    """The study name, code version of the runs, the runs (dicts) and the stage rows of a REPORT.md."""
    try:
        lines = open(path, encoding="utf-8").read().splitlines()
    except OSError as e:
        die(f"{path}: cannot read ({e.strerror})")
    title = re.match(r"# .*report of the `([^`]+)` study", lines[0]) if lines else None
    if not title:
        die(f"{path}: not a study report (its first line names no study)")
    runs = table_after(lines, RUNS_HEADER, path)
    if runs is None:
        die(f"{path}: no runs table ('{RUNS_HEADER}')")
    head = runs[0]
    need = ["family", "d [d_1]", "seed", "N", "events", "wall [s]"]
    missing = [c for c in need if c not in head]
    if missing:
        die(f"{path}: the runs table lacks the column(s) {', '.join(missing)}")
    t_col = next((c for c in head if c.startswith("t_end")), None)
    if t_col is None:
        die(f"{path}: the runs table lacks the t_end column")
    records = []
    for row in runs[1:]:
        r = dict(zip(head, row))
        try:
            records.append({"family": r["family"], "d": float(r["d [d_1]"]), "seed": int(r["seed"]),
                            "N": int(r["N"]), "events": int(r["events"]), "t_end": float(r[t_col]),
                            "wall": float(r["wall [s]"])})
        except (KeyError, ValueError):
            die(f"{path}: runs table row not numeric where it must be: {' | '.join(row)}")
    version = next((re.search(r"`([^`]+)`", line).group(1) for line in lines
                    if line.startswith("- Code version of the simulations")), "unknown")
    stages = table_after(lines, STAGES_HEADER, path) or []
    return {"study": title.group(1), "path": path, "version": version, "runs": records,
            "stages": stages}


def read_make_times(path):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != MAKE_TIMES_COLUMNS:
                die(f"{path}: columns must be {','.join(MAKE_TIMES_COLUMNS)}, got "
                    f"{','.join(reader.fieldnames or [])}")
            rows = list(reader)
    except OSError as e:
        die(f"{path}: cannot read ({e.strerror})")
    for i, row in enumerate(rows, start=2):
        try:
            if float(row["elapsed_s"]) <= 0:
                raise ValueError
        except (TypeError, ValueError):
            die(f"{path}: line {i}: elapsed_s must be a positive number of seconds, got "
                f"'{row['elapsed_s']}'")
    return rows


def minutes(seconds):
    s = int(round(seconds))
    if s >= 3600:
        return f"{s // 3600} h {s % 3600 // 60} min {s % 60} s"
    return f"{s // 60} min {s % 60} s"


def fraction(d):
    return f"1/{round(1 / d)}" if d < 1 else f"{d:g}"


def study_section(rep):
    runs = rep["runs"]
    groups = {}
    for r in runs:
        groups.setdefault((r["family"], r["d"]), []).append(r)
    out = [f"## `{rep['study']}` ({rep['path']}, simulations at code version `{rep['version']}`)", "",
           "| family | d | runs | N | time units per run | events per run | wall per run [s] | "
           "events/s | wall per time unit [s] |",
           "|---|---|---|---|---|---|---|---|---|"]
    for (family, d), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], -kv[0][1])):
        n = len(rs)
        wall = sum(r["wall"] for r in rs) / n
        events = sum(r["events"] for r in rs) / n
        t_end = sum(r["t_end"] for r in rs) / n
        rate = sum(r["events"] for r in rs) / sum(r["wall"] for r in rs)
        out.append(f"| {family} | {fraction(d)} | {n} | {rs[0]['N']} | {t_end:g} | {events:.3g} | "
                   f"{wall:.4g} | {rate:.3g} | {wall / t_end:.3g} |")
    total_wall = sum(r["wall"] for r in runs)
    total_events = sum(r["events"] for r in runs)
    out += ["", f"{len(runs)} runs, {total_events:.4g} events in {total_wall:.0f} s of run wall time "
            f"({minutes(total_wall)} of one core; {total_events / total_wall:.3g} events/s)."]
    if rep["stages"]:
        out += ["", "Summed wall time per stage (timing.log):", "",
                "| " + " | ".join(rep["stages"][0]) + " |",
                "|" + "---|" * len(rep["stages"][0])]
        out += ["| " + " | ".join(row) + " |" for row in rep["stages"][1:]]
    return out


def make_times_section(rows, path):
    out = [f"## Elapsed time of whole make targets ({path})", "",
           "| date | target | code version | elapsed | machine | note |", "|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['date']} | `{r['target']}` | `{r['code_version']}` | "
                   f"{minutes(float(r['elapsed_s']))} | {r['machine_state']} | {r['note']} |")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("reports", nargs="+", help="REPORT.md files of studies")
    ap.add_argument("--make-times", required=True, help="CSV of measured make targets")
    ap.add_argument("--out", required=True, help="the page to write (report/TIMINGS.md)")
    args = ap.parse_args()
    reports = [read_report(p) for p in args.reports]
    make_rows = read_make_times(args.make_times)
    text = ["# What the studies cost on a 2-core machine", "",
            "Written by tools/analysis/timings.py from the reports' own provenance (each run's "
            "RUN.h5 attributes and timing.log, as render copied them) and from "
            f"{args.make_times}; do not edit by hand.", ""]
    text += make_times_section(make_rows, args.make_times) + [""]
    for rep in reports:
        text += study_section(rep) + [""]
    write_atomic(args.out, "\n".join(text))


if __name__ == "__main__":
    main()
