#!/usr/bin/python3
"""The drive's time scale and the dissipative downturn (docs/CLAIMS.md, "Tests of our own").

  drive.py --study results/drive --paper report/figures --out DIR

Reads, for each drive of the drive study (params/study/drive.json: the paper's dissipative S_1/4
and the slow, fast and amplitude drives at d = 1/4), its FIELDS.h5 (coarsegrain: T*_tot, I_d/d
and the T*(z) profile over all seeds), and from the paper report's figure data (fig3.csv: the
totals per S_d; fig2.csv: the profiles) the downturn Delta_X = X(d = 1/16) - X(d = 1/4) of the
dissipative family, for X = T*_tot, I_d/d and max T* (the largest T* over the slabs with
phi >= 0.01, near the floor). The response of each drive is delta_X = X(drive) - X(S_1/4); the
verdict on the slow drive (omega / 2, 2 A) is the one CLAIMS.md fixes: supported when the t95
interval of delta_X / Delta_X lies in [0.5, 2], not supported when it lies wholly below 0.5 or
wholly above 2, inconclusive otherwise (nu = seeds - 1 of the drive study).

Writes DIR/drive.csv and DIR/DRIVE.md (temporary files renamed); exit 2 on bad input.
"""
import argparse
import csv
import glob
import json
import math
import os

import h5py
import numpy as np
from scipy.stats import t as t_dist

from tool_io import die, write_atomic  # tools/analysis/tool_io.py

DRIVES = [  # (family folder, label, omega factor, A factor)
    ("dissipative", "S_1/4 (the paper's drive)", 1, 1),
    ("dissipative_drive_slow", "slow: omega / 2, 2 A", 0.5, 2),
    ("dissipative_drive_fast", "fast: 2 omega, A / 2", 2, 0.5),
    ("dissipative_drive_amp", "amplitude: 2 A", 1, 2),
]
PHI_MIN = 0.01  # slabs where max T* is looked for
BAND = (0.5, 2.0)  # delta_X / Delta_X for "the size of the downturn"
QUANTITIES = [("T_tot", "T*_tot [g d_1]"), ("I_d_over_d", "I_d/d"), ("T_max", "max T* [g d_1]")]


def max_T(phi, T, T_err):
    sel = np.nonzero(np.asarray(phi) >= PHI_MIN)[0]
    if len(sel) == 0:
        return float("nan"), float("nan")
    i = sel[np.argmax(np.asarray(T)[sel])]
    return float(T[i]), float(T_err[i])


def read_fields(path):
    if not os.path.exists(path):
        die(f"{path}: missing (run make drive, or coarsegrain the drive study)")
    with h5py.File(path, "r") as f:
        a = f["totals"].attrs
        p = f["profiles"]
        out = {"seeds": len(np.atleast_1d(f.attrs["seeds"])),
               "code_version": str(np.asarray(f.attrs["code_version"]).astype(str)),
               "T_max": max_T(p["phi"][:], p["T"][:], p["T_err"][:])}
        for key in ("T_tot", "I_d_over_d"):
            if key not in a:
                die(f"{path}: /totals has no attribute {key}")
            out[key] = (float(a[key]), float(a[key + "_err"]))
    return out


def read_csv(path):
    try:
        rows = [r for r in csv.reader(open(path)) if r and not r[0].startswith("#")]
    except OSError as e:
        die(f"{path}: {e}")
    head = [h.split(" [")[0] for h in rows[0]]
    return [dict(zip(head, map(float, r))) for r in rows[1:]]


def paper_version(figures):
    """The render line of fig3.csv's header ("# render <version> from study folder ...")."""
    with open(os.path.join(figures, "fig3.csv")) as f:
        for line in f:
            if line.startswith("# render "):
                return line[2:].strip()
            if not line.startswith("#"):
                break
    return "unknown"


def paper_downturn(figures):
    """X(1/4), X(1/16) of the dissipative family (index 0) from the paper report's figure data."""
    out = {}
    tot = [r for r in read_csv(os.path.join(figures, "fig3.csv")) if r["family"] == 0]
    prof = [r for r in read_csv(os.path.join(figures, "fig2.csv")) if r["family"] == 0]
    for d in (0.25, 0.0625):
        row = [r for r in tot if abs(r["d"] - d) < 1e-12]
        if len(row) != 1:
            die(f"{figures}/fig3.csv: no dissipative row at d = {d}")
        pr = [r for r in prof if abs(r["d"] - d) < 1e-12]
        if not pr:
            die(f"{figures}/fig2.csv: no dissipative profile at d = {d}")
        out[d] = {"T_tot": (row[0]["T_tot"], row[0]["T_tot_err"]),
                  "I_d_over_d": (row[0]["I_d_over_d"], row[0]["I_d_over_d_err"]),
                  "T_max": max_T([r["phi"] for r in pr], [r["T"] for r in pr],
                                 [r["T_err"] for r in pr])}
    return out


def verdict(ratio, err, dof):
    if not (np.isfinite(ratio) and np.isfinite(err)) or dof < 1:
        return "inconclusive", float("nan"), float("nan")
    k = float(t_dist.ppf(0.975, dof))
    lo, hi = ratio - k * err, ratio + k * err
    if lo >= BAND[0] and hi <= BAND[1]:
        return "supported", lo, hi
    if hi < BAND[0] or lo > BAND[1]:
        return "not supported", lo, hi
    return "inconclusive", lo, hi


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", required=True, help="results/drive")
    ap.add_argument("--paper", required=True, help="the paper report's figures folder")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    paper = paper_downturn(a.paper)
    fields = {fam: read_fields(os.path.join(a.study, fam, "d1_4", "FIELDS.h5")) for fam, *_ in DRIVES}
    base = fields["dissipative"]
    dof = base["seeds"] - 1
    summaries = glob.glob(os.path.join(a.study, "*", "d1_4", "seed*", "simulate.json"))
    wall = sum(json.load(open(p)).get("wall_s", 0) for p in summaries)

    rows, md = [], ["# The drive's time scale and the dissipative downturn (d = 1/4)", "",
                    f"Drive study: {a.study} ({base['seeds']} seeds per drive, code version(s) "
                    f"{sorted({f['code_version'] for f in fields.values()})}); the downturn from "
                    f"{a.paper}/fig3.csv and fig2.csv (the paper report: {paper_version(a.paper)}). "
                    "Criteria: docs/CLAIMS.md, "
                    "\"Tests of our own\". Values +- one standard error.",
                    f"Command: `make drive`; {len(summaries)} runs, {wall:.0f} s of simulate wall "
                    "time in all (their simulate.json).", "",
                    "| drive | omega / omega_paper | A / A_paper | "
                    + " | ".join(f"{label} | delta" for _, label in QUANTITIES) + " |",
                    "|---|---|---|" + "---|---|" * len(QUANTITIES)]
    for fam, label, wf, af in DRIVES:
        f = fields[fam]
        cells = [label, f"{wf:g}", f"{af:g}"]
        for key, _ in QUANTITIES:
            (x, e), (x0, e0) = f[key], base[key]
            dx, de = x - x0, math.hypot(e, e0) if fam != "dissipative" else 0.0
            cells += [f"{x:.4g} +- {e:.2g}", "-" if fam == "dissipative" else f"{dx:+.3g} +- {de:.2g}"]
            rows.append({"drive": fam, "quantity": key, "value": x, "err": e, "delta": dx, "delta_err": de})
        md.append("| " + " | ".join(cells) + " |")

    md += ["", "Verdicts on the slow drive (the ratio of the floor's period to the collision time "
           "doubled at fixed A omega, as from d = 1/4 to 1/16):", "",
           "| quantity | downturn Delta = X(1/16) - X(1/4) (paper report) | response delta (slow drive) | "
           "delta / Delta | t95 interval | verdict |", "|---|---|---|---|---|---|"]
    for key, label in QUANTITIES:
        (x16, e16), (x4, e4) = paper[0.0625][key], paper[0.25][key]
        big, big_e = x16 - x4, math.hypot(e16, e4)
        (xs, es), (x0, e0) = fields["dissipative_drive_slow"][key], base[key]
        small, small_e = xs - x0, math.hypot(es, e0)
        ratio = small / big
        ratio_e = math.hypot(small_e / big, small * big_e / big**2)  # first order
        v, lo, hi = verdict(ratio, ratio_e, dof)
        md.append(f"| {label} | {big:+.3g} +- {big_e:.2g} | {small:+.3g} +- {small_e:.2g} | "
                  f"{ratio:.3g} +- {ratio_e:.2g} | [{lo:.3g}, {hi:.3g}] | **{v}** |")
        rows.append({"drive": "verdict", "quantity": key, "value": ratio, "err": ratio_e,
                     "delta": big, "delta_err": big_e})
    os.makedirs(a.out, exist_ok=True)
    cols = ["drive", "quantity", "value", "err", "delta", "delta_err"]
    write_atomic(os.path.join(a.out, "drive.csv"), ",".join(cols) + "\n" + "".join(
        ",".join(str(r[c]) for c in cols) + "\n" for r in rows))
    write_atomic(os.path.join(a.out, "DRIVE.md"), "\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
