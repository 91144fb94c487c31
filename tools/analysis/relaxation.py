#!/usr/bin/python3
"""Relaxation times of the Leidenfrost column, per S_d, from runs that start far from the steady state.

  relaxation.py --study results/<study> --out DIR [--block 1] [--t-skip 5] [--d-max 0.25]

For every finished RUN.h5 of the study (results/<study>/<family>/<d>/seed<k>/RUN.h5) the
centre-of-mass height z_cm(t) and the total energy E(t) = K + U (both sampled every dt_ts from
t = 0, the equilibration included) are averaged over blocks of --block time units, which
removes the floor's period and most of the low-frequency oscillation, and fitted for
t >= --t-skip (past the launch from the lattice) by

    y(t) = y_inf + B exp(-(t - t_skip) / tau)

(least squares, scipy's curve_fit; a tau below two blocks or beyond the fitted stretch counts as
a failed fit). tau is the relaxation time of the slow approach; each S_d
gets the mean of its seeds' tau with the standard error of that mean (the fit's own error
ignores the correlated residuals of the oscillation and is printed only for one seed). Beside
it the energy time tau_K = <K> / (dD/dt) over the second half of the run (kinetic energy over
its dissipation rate), which grows like 1/d by the family's construction (K per base area is
invariant, I_d ~ d).

Per family, over the runs with d <= --d-max: the constant tau * d (its mean and range) and a
power-law fit tau ~ d^(-s) (log-log least squares over the runs, the error of s from their
scatter), with the verdict on the 1/d law: supported when the t95 interval of s lies within
1 +- 0.15, not supported when it lies wholly outside, inconclusive otherwise. The law sets the
windows of a study (params/study/*.json, `relaxation`; docs/PHYSICS.md).

Writes DIR/relaxation.csv (one row per run) and DIR/RELAXATION.md; exit 2 on bad input.
"""
import argparse
import glob
import json
import math
import os

import h5py
import numpy as np
from scipy.optimize import curve_fit
from scipy.stats import t as t_dist

from tool_io import die, write_atomic  # tools/analysis/tool_io.py

# The band of the exponent s around 1 inside which the 1/d law is supported (fixed before the
# relaxation study was run).
LAW_BAND = 0.15


def series(f, path, name):
    key = f"observables/{name}"
    if key not in f:
        die(f"{path}: no dataset /{key}")
    return f[f"{key}/time"][:], f[f"{key}/value"][:]


def block_means(t, y, block):
    n = int(round(block / (t[1] - t[0])))
    if n < 1:
        die(f"--block {block} is shorter than the sampling interval {t[1] - t[0]}")
    m = len(t) // n
    return t[: m * n].reshape(m, n).mean(1), y[: m * n].reshape(m, n).mean(1)


def fit_relaxation(tb, yb, t_skip):
    """(tau, its fit error, B, y_inf) of y = y_inf + B exp(-(t - t_skip)/tau) over t >= t_skip."""
    sel = tb >= t_skip
    t, y = tb[sel], yb[sel]
    if len(t) < 10:
        return None
    tail = y[-max(3, len(y) // 10):].mean()
    # Start: the time at which the block means first come within 1/e of the tail.
    dev = np.abs(y - tail)
    crossed = np.nonzero(dev < dev[0] / math.e)[0]
    tau0 = max(t[crossed[0]] - t_skip, 1.0) if len(crossed) else (t[-1] - t_skip) / 3

    def model(tt, a, b, tau):
        return a + b * np.exp(-(tt - t_skip) / tau)

    try:
        p, cov = curve_fit(model, t, y, p0=(tail, y[0] - tail, tau0), maxfev=20000)
    except RuntimeError:
        return None
    # A time shorter than two blocks is the oscillation, not the approach; one longer than the
    # fitted stretch is not measured by it: both count as failed fits.
    if not (2 * (tb[1] - tb[0]) <= p[2] <= t[-1] - t_skip and np.isfinite(cov[2, 2])):
        return None
    return p[2], math.sqrt(cov[2, 2]), p[1], p[0]


def read_run(path, block, t_skip):
    run_json = os.path.join(os.path.dirname(path), "RUN.json")
    try:
        rj = json.load(open(run_json))
        d, n = float(rj["system"]["d"]), int(rj["system"]["N"])
    except (OSError, ValueError, KeyError) as e:
        die(f"{run_json}: cannot read system.d and system.N ({e})")
    with h5py.File(path, "r") as f:
        prov = {k: f.attrs[k] for k in ("code_version", "wall_s") if k in f.attrs}
        t, z = series(f, path, "z_cm")
        _, k = series(f, path, "kinetic_energy")
        _, u = series(f, path, "potential_energy")
        _, diss = series(f, path, "dissipated_energy")
    if len(t) < 20:
        die(f"{path}: only {len(t)} samples")
    half = len(t) // 2
    rate = (diss[-1] - diss[half]) / (t[-1] - t[half])
    row = {"path": path, "d": d, "N": n, "t_end": float(t[-1]),
           "seed": rj.get("run", {}).get("seed", "?"),
           "code_version": str(np.asarray(prov.get("code_version", b"?")).astype(str)),
           "wall_s": float(prov.get("wall_s", float("nan"))),
           "tau_K": float(k[half:].mean() / rate) if rate > 0 else float("nan")}
    for name, y in (("z_cm", z), ("E", k + u)):
        res = fit_relaxation(*block_means(t, y, block), t_skip)
        row[f"tau_{name}"], row[f"tau_{name}_fit_err"], row[f"amp_{name}"] = (
            res[:3] if res else (float("nan"),) * 3)
    return row


def mean_err(xs):
    xs = [x for x in xs if np.isfinite(x)]
    if not xs:
        return float("nan"), float("nan"), 0
    m = float(np.mean(xs))
    return m, (float(np.std(xs, ddof=1) / math.sqrt(len(xs))) if len(xs) > 1 else float("nan")), len(xs)


def power_law(ds, taus):
    """tau = c d^-s by least squares in log-log over runs: (s, its standard error, c, dof)."""
    x, y = np.log(ds), np.log(taus)
    a = np.vstack([np.ones_like(x), -x]).T
    p, *_ = np.linalg.lstsq(a, y, rcond=None)
    dof = len(ds) - 2
    if dof < 1:
        return float(p[1]), float("nan"), float(math.exp(p[0])), dof
    resid = y - a @ p
    cov = np.linalg.inv(a.T @ a) * float(resid @ resid) / dof
    return float(p[1]), float(math.sqrt(cov[1, 1])), float(math.exp(p[0])), dof


def law_verdict(s, s_err, dof):
    """The 1/d law (docs/PHYSICS.md, windows): supported when the t95 interval of s lies in
    [1 - LAW_BAND, 1 + LAW_BAND], not supported when it lies wholly outside, else inconclusive."""
    if dof < 1 or not np.isfinite(s_err):
        return "inconclusive (fewer than 3 runs)"
    k = float(t_dist.ppf(0.975, dof))
    lo, hi = s - k * s_err, s + k * s_err
    if lo >= 1 - LAW_BAND and hi <= 1 + LAW_BAND:
        return f"supported (t95 interval [{lo:.3f}, {hi:.3f}])"
    if hi < 1 - LAW_BAND or lo > 1 + LAW_BAND:
        return f"not supported (t95 interval [{lo:.3f}, {hi:.3f}])"
    return f"inconclusive (t95 interval [{lo:.3f}, {hi:.3f}])"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", required=True, help="results/<study>")
    ap.add_argument("--out", required=True)
    ap.add_argument("--block", type=float, default=1.0)
    ap.add_argument("--t-skip", type=float, default=5.0)
    ap.add_argument("--d-max", type=float, default=0.25)
    a = ap.parse_args()
    if not (a.block > 0 and a.t_skip >= 0 and a.d_max > 0):
        die("--block and --d-max must be > 0, --t-skip >= 0")
    # simulate writes RUN.h5 under a temporary name and renames it when the run has ended, so
    # every RUN.h5 found is a finished run.
    runs = sorted(glob.glob(os.path.join(a.study, "*", "d*", "seed*", "RUN.h5")))
    if not runs:
        die(f"{a.study}: no <family>/<d>/seed*/RUN.h5")
    rows = []
    for path in runs:
        row = read_run(path, a.block, a.t_skip)
        row["family"] = os.path.relpath(path, a.study).split(os.sep)[0]
        rows.append(row)

    os.makedirs(a.out, exist_ok=True)
    cols = ["family", "d", "N", "seed", "t_end", "tau_z_cm", "tau_z_cm_fit_err", "amp_z_cm", "tau_E",
            "tau_E_fit_err", "amp_E", "tau_K", "wall_s", "code_version", "path"]
    lines = [",".join(cols)]
    for r in rows:
        r = dict(r, path=os.path.relpath(r["path"], a.study))
        lines.append(",".join(f"{r[c]:.6g}" if isinstance(r[c], float) else str(r[c]) for c in cols))
    write_atomic(os.path.join(a.out, "relaxation.csv"), "\n".join(lines) + "\n")

    md = ["# Relaxation times per S_d", "",
          f"Study: {a.study}; blocks of {a.block:g}, fit from t = {a.t_skip:g} "
          "(tools/analysis/relaxation.py). tau: mean over seeds +- its standard error; tau_K = "
          "<K> / (dD/dt) over the second half.",
          f"Runs: {len(rows)} (seeds {sorted({str(r['seed']) for r in rows})}), code version(s) "
          f"{sorted({r['code_version'] for r in rows})}, {sum(r['wall_s'] for r in rows):.0f} s of "
          "simulate wall time in all; per run in relaxation.csv.", "",
          "| family | d | seeds | fitted window | tau(z_cm) | tau(z_cm) d | tau(E) | tau(E) d | window / tau(E) | tau_K d |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    laws = []
    for fam in sorted({r["family"] for r in rows}):
        fr = [r for r in rows if r["family"] == fam]
        per_d = []
        for d in sorted({r["d"] for r in fr}, reverse=True):
            rs = [r for r in fr if r["d"] == d]
            tz, ez, n = mean_err([r["tau_z_cm"] for r in rs])
            te, ee, _ = mean_err([r["tau_E"] for r in rs])
            tk, _, _ = mean_err([r["tau_K"] for r in rs])
            per_d.append((d, te, ee, tz, ez))
            win = min(r["t_end"] for r in rs) - a.t_skip
            md.append(f"| {fam} | {d:g} | {len(rs)} | {win:g} | {tz:.3g} +- {ez:.2g} ({n} fits) | "
                      f"{tz * d:.3g} | {te:.3g} +- {ee:.2g} | {te * d:.3g} | {win / te:.3g} | "
                      f"{tk * d:.3g} |")
        small = [r for r in fr if r["d"] <= a.d_max * (1 + 1e-9)]
        for label in ("E", "z_cm"):
            pts = [(r["d"], r[f"tau_{label}"]) for r in small if np.isfinite(r[f"tau_{label}"])]
            if len({d for d, _ in pts}) < 2:
                continue
            s, s_err, c, dof = power_law([d for d, _ in pts], [t for _, t in pts])
            cd = [t * d for d, t in pts]
            laws.append(f"- {fam}, tau({label}) over d <= {a.d_max:g} ({len(pts)} runs): tau ~ d^-s "
                        f"with s = {s:.3f} +- {s_err:.2g}; tau d = {np.mean(cd):.3g} (runs from "
                        f"{min(cd):.3g} to {max(cd):.3g}); 1/d law: {law_verdict(s, s_err, dof)}")
    md += ["", "Laws:"] + (laws or ["- fewer than two S_d with d <= d_max in every family"])
    write_atomic(os.path.join(a.out, "RELAXATION.md"), "\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
