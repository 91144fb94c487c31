#!/usr/bin/python3
"""report/SPEED_ERROR.md and the figures of report/speed_error/ from the CSVs that
speed_error.py measured (every number in the text is read from those files).

  report.py --csv report/speed_error --plan params/speed_error/plan.json \
            --md report/SPEED_ERROR.md --plotdir results/speed_error/plot
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def shown_dir(p):
    """p relative to the repository root, or DIR when it lies outside the repository."""
    rel = os.path.relpath(os.path.abspath(p), ROOT)
    return "DIR" if rel == ".." or rel.startswith("../") else rel
FAM_SHORT = {"dissipative": "diss.", "quasi_elastic": "q.-el."}


def read(path):
    """CSV with a '# a,b,c' header -> list of dicts (numbers as float where they parse)."""
    with open(path) as f:
        lines = f.read().splitlines()
    head = [h.split(" [")[0] for h in lines[0].lstrip("# ").split(",")]
    rows = []
    for line in lines[1:]:
        vals = next(csv.reader([line]))
        r = {}
        for h, v in zip(head, vals):
            try:
                r[h] = float(v)
            except ValueError:
                r[h] = v
        rows.append(r)
    return rows


def dname(d):
    return "%g" % d if d >= 1 else "1/%d" % round(1 / d)


def tagd(d):
    return "d%g" % d if d >= 1 else "d1_%d" % round(1 / d)


def pct(x, digits=1):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return "%.*f %%" % (digits, 100 * x)


def g3(x):
    if isinstance(x, float) and math.isnan(x):
        return "n/a"
    return "%.3g" % x


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(x) for x in r) + " |")
    return "\n".join(out) + "\n"


def gnuplot(script, path):
    with open(path, "w") as f:
        f.write(script)
    subprocess.run(["gnuplot", path], check=True)


def dat(plotdir, name, rows):
    p = os.path.join(plotdir, name)
    with open(p, "w") as f:
        for r in rows:
            f.write(" ".join("%.8g" % x for x in r) + "\n")
    return p


COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def fit_C(points, key, floor):
    """err = C (t_total)^-1/2: C from the points above twice the reference's noise floor
    (geometric mean of err sqrt(t)); also the free slope fit over the same points."""
    pts = [p for p in points if not math.isnan(p[key]) and p[key] > 0 and
           p[key] > 2 * floor]
    if not pts:
        return float("nan"), float("nan"), float("nan"), 0
    lc = [math.log(p[key]) + 0.5 * math.log(p["t_total"]) for p in pts]
    C = math.exp(sum(lc) / len(lc))
    if len(pts) >= 3:
        lx = np.log([p["t_total"] for p in pts])
        ly = np.log([p[key] for p in pts])
        A = np.vstack([np.ones(len(lx)), lx]).T
        coef, *_ = np.linalg.lstsq(A, ly, rcond=None)
        s2 = float(np.sum((ly - A @ coef) ** 2)) / (len(lx) - 2)
        b, berr = float(coef[1]), math.sqrt(s2 * np.linalg.inv(A.T @ A)[1, 1])
    else:
        b = berr = float("nan")
    return C, b, berr, len(pts)


def t_required(pts, col, target):
    """Smallest measured t_total with RMS error <= target; else extrapolated."""
    if not target:
        return float("nan"), ""
    good = [p for p in pts if not math.isnan(p[col])]
    if not good:
        return float("nan"), ""
    ok = sorted(p["t_total"] for p in good if p[col] <= target)
    if ok:
        tmin = min(p["t_total"] for p in good)
        return ok[0], " (< min)" if ok[0] <= tmin else ""
    # extrapolate from the longest measurement(s) with the free slope, clamped to [-0.5, -0.05]
    tmax = max(p["t_total"] for p in good)
    last = [p for p in good if p["t_total"] == tmax]
    e = math.sqrt(sum(p[col] ** 2 for p in last) / len(last))
    lx = np.log([p["t_total"] for p in good])
    ly = np.log([p[col] for p in good])
    b = np.polyfit(lx, ly, 1)[0] if len(set(lx)) > 1 else -0.5
    b = min(max(b, -0.5), -0.25)
    return tmax * (target / e) ** (1 / b), " (extrap.)"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv", required=True)
    ap.add_argument("--plan", required=True)
    ap.add_argument("--md", required=True)
    ap.add_argument("--plotdir", required=True)
    ap.add_argument("--make-args", default="make speed-error")
    a = ap.parse_args()
    C = a.csv
    os.makedirs(a.plotdir, exist_ok=True)
    plan = json.load(open(a.plan))
    meta = json.load(open(os.path.join(C, "meta.json")))
    mt = os.path.join(C, "make_time.json")
    make_wall = json.load(open(mt))["make_wall_s"] if os.path.exists(mt) else float("nan")
    agg = read(os.path.join(C, "error_vs_cpu.csv"))
    refs = read(os.path.join(C, "references.csv"))
    floor = read(os.path.join(C, "floor_compare.csv"))
    fspeed = read(os.path.join(C, "floor_speed.csv"))
    tc = read(os.path.join(C, "tc.csv"))
    cost = read(os.path.join(C, "cost_vs_d.csv"))
    cfit = read(os.path.join(C, "cost_fit.csv"))
    scost = read(os.path.join(C, "study_cost.csv"))
    sims = read(os.path.join(C, "simulations.csv"))
    version = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT,
                             stdout=subprocess.PIPE, text=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--short", "stages"], cwd=ROOT,
                           stdout=subprocess.PIPE, text=True).stdout.strip()
    targets = plan["targets"]
    obs = [("phi", "<phi(z)>_t", "rms_err_phi", "noise_phi"),
           ("T", "<T*(z)>_t", "rms_err_T", "noise_T"),
           ("a_0", "a_0", "rms_err_a_0", None), ("omega_0", "omega_0", "rms_err_omega_0", None),
           ("I_d", "I_d", "rms_err_I_d", None)]
    fams = list(dict.fromkeys(r["family"] for r in agg))

    # ---------------------------------------------------------------- figure 1: error vs CPU
    figs = []
    for fam in fams:
        ds = sorted({r["d"] for r in agg if r["family"] == fam}, reverse=True)
        plots = []
        for ip, (key, label, col, _) in enumerate(obs[:4]):
            lines = []
            for i, d in enumerate(ds):
                pts = [r for r in agg if r["family"] == fam and r["d"] == d and
                       not math.isnan(r[col])]
                for n, pt in ((1, 7), (2, 5), (4, 9)):
                    sel = sorted([r for r in pts if r["seeds"] == n], key=lambda r: r["cpu_meas"])
                    if not sel:
                        continue
                    f = dat(a.plotdir, "e_%s_%s_%s_%d.dat" % (fam, key, tagd(d), n),
                            [(r["cpu_meas"], r[col]) for r in sel])
                    title = ("d = %s, %d seed%s" % (dname(d), n, "s" if n > 1 else ""))
                    lines.append("'%s' u 1:2 w lp lw 1.5 pt %d ps 1.1 lc rgb '%s' t '%s'" %
                                 (f, pt, COLORS[i % 6], title))
                rf = [r for r in refs if r["family"] == fam and r["d"] == d]
                if rf and key in ("phi", "T", "a_0"):
                    fl = (rf[0]["noise_" + key] if key != "a_0" else
                          rf[0]["a_0_err"] / rf[0]["a_0"])
                    lines.append("%g w l dt 3 lw 1 lc rgb '%s' t 'd = %s: reference noise'" %
                                 (fl, COLORS[i % 6], dname(d)))
                n1 = sorted([r for r in pts if r["seeds"] == 1], key=lambda r: r["cpu_meas"])
                if n1:
                    x0, y0 = n1[0]["cpu_meas"], n1[0][col]
                    lines.append("%g*(x/%g)**-0.5 w l dt 2 lc rgb '%s' notitle" % (y0, x0,
                                                                                  COLORS[i % 6]))
            plots.append("set title '%s: relative error of %s vs CPU (dashed: 1/sqrt)'\n"
                         "plot %s\n" % (fam.replace("_", "-"), label, ", \\\n  ".join(lines)))
        png = "error_vs_cpu_%s.png" % fam
        gnuplot("set terminal pngcairo size 1700,1000 font 'sans,10'\n"
                "set output '%s'\nset logscale xy\nset grid\nset key outside right top font ',8'\n"
                "set xlabel 'CPU seconds of the measurement (seeds x window)'\n"
                "set ylabel 'RMS relative error vs reference'\n"
                "set multiplot layout 2,2\n%sunset multiplot\n" %
                (os.path.join(C, png), "".join(plots)),
                os.path.join(a.plotdir, "error_%s.gp" % fam))
        figs.append(png)

    # ---------------------------------------------------------------- figure 2: t_c
    tcfams = sorted({(r["family"], r["d"]) for r in tc}, key=lambda x: -x[1])
    lines1, lines2 = [], []
    for i, (fam, d) in enumerate(tcfams):
        sel = sorted([r for r in tc if r["family"] == fam and r["d"] == d],
                     key=lambda r: r["t_c_factor"])
        base = [r for r in sel if r["t_c_factor"] == 1]
        b = base[0] if base else sel[0]
        f = dat(a.plotdir, "tc_%s.dat" % tagd(d),
                [(r["t_c_factor"], r["err_phi_vs_ref"], r["err_T_vs_ref"],
                  r["noise_err_phi_same_window"], r["noise_err_T_same_window"],
                  r["cpu_per_t"] / b["cpu_per_t"], r["events_per_t"] / b["events_per_t"],
                  max(r["elastic_tc_per_pair"], 1e-9), r["err_a_0_vs_ref"],
                  r["err_I_d_vs_ref"]) for r in sel])
        c = COLORS[i % 6]
        lines1 += ["'%s' u 1:2 w lp pt 7 lc rgb '%s' t 'phi, d = %s'" % (f, c, dname(d)),
                   "'%s' u 1:3 w lp pt 5 dt 3 lc rgb '%s' t 'T*, d = %s'" % (f, c, dname(d)),
                   "'%s' u 1:4 w l dt 2 lc rgb '%s' t 'phi noise (same window)'" % (f, c),
                   "'%s' u 1:5 w l dt 4 lc rgb '%s' t 'T* noise (same window)'" % (f, c),
                   "'%s' u 1:9 w lp pt 9 dt 5 lc rgb '%s' t 'a_0, d = %s'" % (f, c, dname(d))]
        lines2 += ["'%s' u 1:6 w lp pt 7 lc rgb '%s' t 'CPU per time unit, d = %s'" %
                   (f, c, dname(d)),
                   "'%s' u 1:7 w lp pt 5 dt 3 lc rgb '%s' t 'events per time unit, d = %s'" %
                   (f, c, dname(d)),
                   "'%s' u 1:8 axes x1y2 w lp pt 9 dt 2 lc rgb '%s' t 'TC-elastic / pair "
                   "collisions (right)'" % (f, c)]
    if tc:
      gnuplot("set terminal pngcairo size 1400,560 font 'sans,10'\nset output '%s'\n"
            "set logscale x\nset grid\nset key top left font ',8'\n"
            "set xlabel 't_c / default t_c'\nset multiplot layout 1,2\n"
            "set logscale y\nset ylabel 'relative error vs reference'\n"
            "set title 'TC model: profiles and a_0 against the long reference'\nplot %s\n"
            "unset logscale y\nset ylabel 'relative to t_c x 1'\nset logscale y2\n"
            "set y2label 'fraction of pair collisions made elastic'\nset y2tics\n"
            "set title 'TC model: cost (same seed, side by side)'\nplot %s\n"
            "unset multiplot\n" % (os.path.join(C, "tc.png"), ", \\\n  ".join(lines1),
                                    ", \\\n  ".join(lines2)),
            os.path.join(a.plotdir, "tc.gp"))
      figs.append("tc.png")

    # ---------------------------------------------------------------- figure 3: floor
    fds = sorted({r["d"] for r in floor}, reverse=True)
    plots = []
    zmax = 0.0
    for d in fds:
        for kind in ("exact", "flat"):
            pr = read(os.path.join(C, "floor_profiles_%s_%s.csv" % (tagd(d), kind)))
            zs = [r["z"] for r in pr if r["phi"] > 1e-3]
            zmax = max(zmax, max(zs) if zs else 0.0)
    for d in fds:
        fe = os.path.join(C, "floor_profiles_%s_exact.csv" % tagd(d))
        ff = os.path.join(C, "floor_profiles_%s_flat.csv" % tagd(d))
        for col, lab in ((2, "phi"), (4, "T*")):
            plots.append(
                "set title 'd = %s: %s(z), exact vs flat floor'\nset xlabel 'z [d_1]'\n"
                "set ylabel '%s'\nplot '%s' u 1:%d w l lw 2 lc rgb '#1f77b4' t 'exact', "
                "'%s' u 1:%d w l lw 1.5 dt 2 lc rgb '#d62728' t 'flat'\n" %
                (dname(d), lab, lab, fe, col, ff, col))
    gnuplot("set terminal pngcairo size 1400,%d font 'sans,10'\nset output '%s'\n"
            "set datafile separator ','\nset grid\nset key top right\n"
            "set xrange [-0.2:%g]\nset multiplot layout %d,2\n%sunset multiplot\n" %
            (330 * len(fds), os.path.join(C, "floor.png"), 1.15 * zmax, len(fds),
             "".join(plots)),
            os.path.join(a.plotdir, "floor.gp"))
    figs.append("floor.png")

    # ---------------------------------------------------------------- figure 4: cost vs d
    lines = []
    cfams = list(dict.fromkeys(r["family"] for r in cost))
    for i, fam in enumerate(cfams):
        sel = sorted([r for r in cost if r["family"] == fam], key=lambda r: r["d"])
        f = dat(a.plotdir, "cost_%s.dat" % fam,
                [(r["d"], r["cpu_per_t"], r["events_per_t"], r["in_fit"]) for r in sel])
        fr = [r for r in cfit if r["family"] == fam and r["quantity"] == "cpu_per_t"][0]
        fe = [r for r in cfit if r["family"] == fam and r["quantity"] == "events_per_t"][0]
        c = COLORS[i % 6]
        lines += ["'%s' u 1:2 w p pt 7 ps 1.4 lc rgb '%s' t '%s: CPU s per time unit'" %
                  (f, c, fam.replace("_", "-")),
                  "%g*x**%g w l lc rgb '%s' t 'fit d^{%.2f}'" % (fr["C"], fr["exponent b"], c,
                                                               fr["exponent b"]),
                  "'%s' u 1:($3/1e6) w p pt 4 ps 1.4 lc rgb '%s' t '%s: 10^6 events per time "
                  "unit'" % (f, c, fam.replace("_", "-")),
                  "%g*x**%g/1e6 w l dt 2 lc rgb '%s' t 'fit d^{%.2f}'" % (fe["C"],
                                                                        fe["exponent b"], c,
                                                                        fe["exponent b"])]
        ex = dat(a.plotdir, "costx_%s.dat" % fam,
                 [(1 / 32, fr["predicted_d1_32"]), (1 / 64, fr["predicted_d1_64"])])
        lines.append("'%s' u 1:2 w p pt 6 ps 2 lc rgb '%s' t 'extrapolated'" % (ex, c))
    gnuplot("set terminal pngcairo size 1000,700 font 'sans,10'\nset output '%s'\n"
            "set logscale xy\nset grid\nset key bottom left font ',9'\nset xrange [1/80.:3]\n"
            "set xlabel 'd [d_1]'\nset ylabel 'per simulated time unit'\n"
            "set title 'Cost per simulated time unit vs d (fit over d = %s .. %s)'\n"
            "plot %s\n" % (os.path.join(C, "cost_vs_d.png"), dname(plan["cost_fit_range"][0]),
                           dname(plan["cost_fit_range"][1]), ", \\\n  ".join(lines)),
            os.path.join(a.plotdir, "cost.gp"))
    figs.append("cost_vs_d.png")

    # ---------------------------------------------------------------- the text
    L = []
    L.append("# Speed against error\n")
    L.append("Generated by `%s` (mk/speed_error.mk: tools/speed_error/speed_error.py, then "
             "tools/speed_error/report.py) from the files in report/speed_error/; every number "
             "below is read from them. Plan: `%s`.\n" %
             (re.sub(r"SE_BIN=(\S+)", lambda m: "SE_BIN=" + shown_dir(m.group(1)), a.make_args),
              a.plan))
    L.append("- Code: `git describe --always --dirty` = `%s` when the report was written; the "
             "simulations' RUN.h5 record code version%s %s.%s\n" %
             (version, "s" if len(meta["code_versions"]) > 1 else "",
              ", ".join("`%s`" % v for v in meta["code_versions"]),
              " Uncommitted changes under stages/ at report time: `%s`." %
              dirty.replace("\n", "; ") if dirty else ""))
    if meta.get("bin_note"):
        where = "`%s`" % meta["bin"] if meta.get("bin") else "a folder outside the repository"
        L.append("- Stage binaries: %s (%s).\n" % (meta["bin_note"], where))
    L.append("- Started %s; %d simulations, one at a time under `nice -n 10`: %.0f s of wall "
             "time, %.0f CPU s (user + sys from `/usr/bin/time`); %d coarsegrain/lfo calls "
             "took %.0f s; `make speed-error` took %s s of wall time after the build."
             "\n" % (meta["started"], meta["n_simulations"], meta["sim_wall_s_total"],
                     meta["sim_cpu_s_total"], meta["stage_calls"], meta["analysis_wall_s"],
                     "%.0f" % make_wall if not math.isnan(make_wall) else "n/a"))
    L.append("- The machine (2 cores) was shared with other builds and runs, so wall "
             "times are inflated and noisy; CPU seconds are less so, and the events per time "
             "unit do not depend on the machine at all. Speed ratios are always between runs "
             "made one after the other in the same invocation.\n")
    L.append("- Every simulation (family, d, seed, t_eq, t_meas, t_c, floor model, events, "
             "wall and CPU seconds, the command) is listed in "
             "[simulations.csv](speed_error/simulations.csv).\n")

    # ---- method
    L.append("\n## Method\n")
    L.append("Each S_d is run with the pipeline's stages: `scale` writes its RUN.json "
             "(params/speed_error/study.json), the script writes variants of it (seed, t_eq, "
             "t_meas, `system.t_c`, `system.floor.model`, `start.profile`) and `simulate`, "
             "`coarsegrain` and `lfo --segment %g` produce the observables. A chain of short "
             "runs per family (d = 2 from the lattice, each smaller d from the FIELDS.h5 of the "
             "one before, as the studies' chained starts) gives the cost per time unit against "
             "d and the start profile of every other run of the same d.\n" % plan["lfo_segment"])
    L.append("Neither coarsegrain nor lfo takes a time window, so windows are cut from the "
             "RUN.h5 files: a copy that keeps the profile blocks (dt_block = 5) and the time "
             "series inside [t0, t1] and sets the root attributes t_eq = t0, t_meas = t1 - t0; "
             "coarsegrain and lfo then read it as any run, so each window's numbers are exactly "
             "the pipeline's.\n")
    L.append("Error of a measurement = its distance from a long reference run of the same S_d "
             "(its own seed, so independent of the test data): relative L2 distance "
             "||X - X_ref||_2 / ||X_ref||_2 of <phi(z)>_t and of <T*(z)>_t (T* only where both "
             "phi >= 0.01), as render measures profile distances (here the raw distance: the "
             "error a user gets), and |x - x_ref| / x_ref for a_0, omega_0 and I_d. A "
             "measurement is n seeds (n = 1, 2, 4 of the test seeds) with the same window of "
             "length t each; errors are the RMS over up to %d such measurements (different "
             "windows and seed groups) per (t, n), so each RMS has a relative uncertainty of "
             "roughly 1/sqrt(2 x count) (about 25 %% for 8). CPU cost of a measurement = n t "
             "times the CPU seconds per time unit of the test runs; each extra seed also costs "
             "its t_eq (listed below). The reference's own noise (its blocked-jackknife error "
             "from coarsegrain, ||err||/||X||) bounds the smallest error that can be seen.\n" %
             plan.get("max_combos", 8))

    # ---- 1. error vs CPU
    L.append("\n## 1. Error against CPU time\n")
    for f in figs[:len(fams)]:
        L.append("![%s](speed_error/%s)\n" % (f, f))
    L.append("Data: [error_vs_cpu.csv](speed_error/error_vs_cpu.csv) (RMS errors per window "
             "and seed count), [window_errors.csv](speed_error/window_errors.csv) (every "
             "measurement), [references.csv](speed_error/references.csv).\n\n")
    rows = []
    for r in refs:
        rows.append([r["family"], dname(r["d"]), "%g" % r["t_meas"], pct(r["noise_phi"], 2),
                     pct(r["noise_T"], 2), "%.4g +- %.2g" % (r["I_d"], r["I_d_err"]),
                     "%.4g +- %.2g" % (r["a_0"], r["a_0_err"]),
                     "%.4g +- %.2g" % (r["omega_0"], r["omega_0_err"]), "%.3g" % r["Q"],
                     "%.0f" % r["cpu_s"]])
    L.append("References (one seed each; the errors are coarsegrain's and lfo's own: blocked "
             "jackknife, and for a_0 block averaging; lfo gives omega_0 no error for one "
             "seed):\n\n")
    L.append(table(["family", "d", "t_meas", "noise phi", "noise T*", "I_d", "a_0", "omega_0",
                    "Q", "CPU s"], rows))
    # fits with slope -1/2
    fitrows, Cs, Treq = [], {}, {}
    alltargets = dict(targets)
    alltargets.update(plan.get("targets_reported_only", {}))
    for fam in fams:
        ds = sorted({r["d"] for r in agg if r["family"] == fam}, reverse=True)
        for d in ds:
            ref = [r for r in refs if r["family"] == fam and r["d"] == d][0]
            pts = [r for r in agg if r["family"] == fam and r["d"] == d]
            cpt = pts[0]["cpu_meas"] / pts[0]["t_total"]
            for key, label, col, nkey in obs:
                if key == "omega_0" or key == "a_0" or key == "I_d":
                    fl = 0.0 if key == "omega_0" else (
                        ref["a_0_err"] / ref["a_0"] if key == "a_0" else
                        ref["I_d_err"] / ref["I_d"])
                else:
                    fl = ref[nkey]
                pp = [{"t_total": r["t_total"], "e": r[col]} for r in pts]
                Cv, b, berr, npts = fit_C(pp, "e", fl)
                p1 = [{"t_total": r["t_total"], "e": r[col]} for r in pts if r["seeds"] == 1]
                C1, b1, b1err, _ = fit_C(p1, "e", fl)
                p4 = [{"t_total": r["t_total"], "e": r[col]} for r in pts if r["seeds"] == 4]
                C4, _, _, _ = fit_C(p4, "e", fl)
                Cs[(fam, d, key)] = Cv
                tg = alltargets.get(key)
                treq, how = t_required(pts, col, tg)
                tfit = (Cv / tg) ** 2 if tg and Cv == Cv else float("nan")
                if tfit == tfit and (treq != treq or tfit > treq):
                    treq, how = tfit, " (fit)"
                Treq[(fam, d, key)] = (treq, how)
                fitrows.append([fam, dname(d), label, npts, "%.3g" % Cv,
                                "%.3g" % C1 if C1 == C1 else "n/a",
                                "%.3g" % C4 if C4 == C4 else "n/a",
                                "%.2f +- %.2f" % (b1, b1err) if b1 == b1 else "n/a",
                                "%.2f +- %.2f" % (b, berr) if b == b else "n/a",
                                pct(tg if tg else float("nan"), 0),
                                ("n/a" if treq != treq else "> 1e5" if treq > 1e5 else
                                 "%.0f" % treq) + how,
                                "%.0f" % (treq * cpt) if treq == treq else "n/a"])
    L.append("\nFits. C: err = C (n t)^-1/2 fitted to the points above twice the reference's "
             "noise (C_1: one seed only, C_4: four seeds only; C_1 = C_4 means a seed and a "
             "window are worth the same simulated time); slope: the free log-log slope against "
             "n t (1/sqrt(t) is -0.5); t_req: the smallest measured simulated time n t (all "
             "seeds together, any n) whose RMS error is at or below the target; '(extrap.)' "
             "where no measured point reaches it: then t_req is extrapolated from the longest "
             "measurement with the measured slope (clamped to -0.5 .. -0.25; shown as > 1e5 beyond that), '(< min)' "
             "where the shortest already does; '(fit)' where (C / target)^2 from the fit is larger "
             "and is used instead (the conservative of the two); and its CPU seconds at that "
             "d:\n\n")
    L.append(table(["family", "d", "observable", "points", "C", "C_1", "C_4", "slope (n=1)",
                    "slope (all)", "target", "t_req", "CPU s for t_req"], fitrows))
    werr = read(os.path.join(C, "window_errors.csv"))
    rows = []
    for fam in fams:
        for d in sorted({r["d"] for r in werr if r["family"] == fam}, reverse=True):
            for tw in sorted({r["t_window"] for r in werr if r["family"] == fam and
                              r["d"] == d and not math.isnan(r["err_omega_0"])}):
                sel = [r for r in werr if r["family"] == fam and r["d"] == d and
                       r["t_window"] == tw and r["seeds"] == 1]
                if not sel:
                    continue
                ew = [r["err_omega_0"] for r in sel]
                ea = [r["err_a_0"] for r in sel]
                rows.append([FAM_SHORT.get(fam, fam), dname(d), "%g" % tw, len(sel),
                             pct(float(np.median(ew)), 1), pct(max(ew), 0),
                             "%d / %d" % (sum(1 for x in ew if x > 0.3), len(ew)),
                             pct(float(np.median(ea)), 1), pct(max(ea), 0)])
    L.append("\nLFO errors of single-seed windows: median and largest, and how often omega_0 "
             "is off by more than 30 % (the Welch peak of a short window jumps to another "
             "bump of a broad spectrum; the RMS errors above are dominated by such jumps):\n\n")
    L.append(table(["fam.", "d", "window", "windows", "omega_0 median", "omega_0 max",
                    "omega_0 > 30 %", "a_0 median", "a_0 max"], rows))
    teq = {(fam, c["d"]): c["t_eq"] for fam, cs in plan["error"].items() for c in cs}
    L.append("\nEach extra seed costs its equilibration as well: t_eq = %s time units from "
             "the chain's profile of the same d here (the studies use t_eq = 100-200 from the "
             "next larger d's profile).\n" % ", ".join(
                 "%g (%s d = %s)" % (v, FAM_SHORT.get(k[0], k[0]), dname(k[1]))
                 for k, v in teq.items()))

    # ---- 2. t_c
    L.append("\n## 2. The TC model's t_c\n")
    L.append("![tc](speed_error/tc.png)\n")
    L.append("One seed per S_d, the same seed, window and start for every t_c, run one after "
             "the other (data: [tc.csv](speed_error/tc.csv)). Profile errors against the "
             "long reference, beside the RMS error of the exact-floor, default-t_c windows of "
             "the same length (pure statistical noise); corrected distance: render's "
             "noise-corrected L2 distance from the reference with its error.\n\n")
    rows = []
    for r in sorted(tc, key=lambda r: (-r["d"], r["t_c_factor"])):
        base = [b for b in tc if b["family"] == r["family"] and b["d"] == r["d"] and
                b["t_c_factor"] == 1]
        b = base[0] if base else r
        rows.append([FAM_SHORT.get(r["family"], r["family"]), dname(r["d"]),
                     "%g" % r["t_c_factor"], "%.3g" % r["t_c"], "%g" % r["t_meas"],
                     pct(r["err_phi_vs_ref"], 2), pct(r["noise_err_phi_same_window"], 2),
                     pct(r["err_T_vs_ref"], 2), pct(r["noise_err_T_same_window"], 2),
                     "%s +- %s" % (pct(r["dist_phi_L2_corrected"], 2),
                                   pct(r["dist_phi_L2_err"], 2)),
                     pct(r["err_I_d_vs_ref"], 1), pct(r["err_a_0_vs_ref"], 1),
                     pct(r["err_omega_0_vs_ref"], 1), "%.2g" % r["elastic_tc_per_pair"],
                     "%.3g" % r["cpu_per_t"], "%.3f" % (r["cpu_per_t"] / b["cpu_per_t"]),
                     "%.4f" % (r["events_per_t"] / b["events_per_t"]),
                     "%.3g" % r["events_per_cpu_s"]])
    L.append(table(["fam.", "d", "t_c factor", "t_c", "t_meas", "err phi", "noise phi",
                    "err T*", "noise T*", "corrected dist. phi", "err I_d", "err a_0",
                    "err omega_0", "TC-elastic / pair coll.", "CPU s / time unit",
                    "CPU ratio", "events ratio", "events / CPU s"], rows))

    # ---- 3. floor
    L.append("\n## 3. Exact moving floor against the flat approximation\n")
    L.append("![floor](speed_error/floor.png)\n")
    L.append("`system.floor.model = \"flat\"` (core/floor.h): a plane fixed at z = 0 that "
             "gives particles the exact floor's velocity. Same seeds, t_eq, t_meas and start "
             "as the exact test runs, each flat run made right after its exact twin (data: "
             "[floor_compare.csv](speed_error/floor_compare.csv), "
             "[floor_speed.csv](speed_error/floor_speed.csv)). Distances: render's "
             "noise-corrected relative L2 distance of the flat pooled profiles from the exact "
             "pooled ones (raw and noise floor beside it); differences of I_d, T*_tot, a_0, "
             "omega_0 relative to exact, with the combined standard errors.\n\n")
    rows = []
    for r in floor:
        rows.append([dname(r["d"]), "%d x %g" % (r["seeds"], r["t_meas"]),
                     "%s +- %s (raw %s, noise %s)" % (pct(r["dist_phi_L2"], 2),
                                                      pct(r["dist_phi_L2_err"], 2),
                                                      pct(r["dist_phi_L2_raw"], 2),
                                                      pct(r["noise_phi"], 2)),
                     "%s +- %s (raw %s, noise %s)" % (pct(r["dist_T_L2"], 2),
                                                      pct(r["dist_T_L2_err"], 2),
                                                      pct(r["dist_T_L2_raw"], 2),
                                                      pct(r["noise_T"], 2)),
                     "%s / %s" % (pct(r["err_phi_exact_vs_ref"], 2),
                                  pct(r["err_phi_flat_vs_ref"], 2)),
                     "%s / %s" % (pct(r["err_T_exact_vs_ref"], 2),
                                  pct(r["err_T_flat_vs_ref"], 2))] +
                    ["%s +- %s" % (pct(r[q + "_rel_diff"], 1), pct(r[q + "_rel_diff_err"], 1))
                     for q in ("I_d", "T_tot", "a_0", "omega_0")])
    L.append(table(["d", "seeds x t_meas", "dist. phi flat vs exact", "dist. T* flat vs exact",
                    "phi vs ref: exact / flat", "T* vs ref: exact / flat",
                    "I_d flat-exact", "T*_tot", "a_0", "omega_0"], rows))
    rows = []
    for d in sorted({r["d"] for r in fspeed}, reverse=True):
        e = [r for r in fspeed if r["d"] == d and r["floor"] == "exact"]
        f = [r for r in fspeed if r["d"] == d and r["floor"] == "flat"]
        def tot(rs, k):
            return sum(r[k] for r in rs)
        ce, cf = tot(e, "cpu_s") / tot(e, "t_end"), tot(f, "cpu_s") / tot(f, "t_end")
        we, wf = tot(e, "wall_s") / tot(e, "t_end"), tot(f, "wall_s") / tot(f, "t_end")
        ee, ef = tot(e, "events") / tot(e, "t_end"), tot(f, "events") / tot(f, "t_end")
        pe, pf = tot(e, "events") / tot(e, "cpu_s"), tot(f, "events") / tot(f, "cpu_s")
        re_ = [r["cpu_s"] / r["t_end"] for r in e]
        rf = [r["cpu_s"] / r["t_end"] for r in f]
        ratios = [x / y for x, y in zip(re_, rf)]
        rows.append([dname(d), len(e), "%.3g / %.3g" % (pe, pf), "%.3f" % (pf / pe),
                     "%.3g / %.3g" % (we, wf), "%.4g / %.4g" % (ce, cf), "%.3f" % (ce / cf),
                     "%.3f .. %.3f" % (min(ratios), max(ratios)), "%.4g / %.4g" % (ee, ef)])
    L.append("\nSpeed (sums over the seeds; exact / flat):\n\n")
    L.append(table(["d", "seeds", "events per CPU s", "ratio flat/exact", "wall s per time unit",
                    "CPU s per time unit", "speed-up (CPU)", "speed-up range over seeds",
                    "events per time unit"], rows))

    # ---- 4. cost vs d
    L.append("\n## 4. Cost against d\n")
    L.append("![cost](speed_error/cost_vs_d.png)\n")
    L.append("The chain runs (data: [cost_vs_d.csv](speed_error/cost_vs_d.csv), "
             "[cost_fit.csv](speed_error/cost_fit.csv)): cost per simulated time unit = "
             "(wall or CPU seconds, or events) / (t_eq + t_meas) of each run, which starts from "
             "the next larger d's profile, so its bed is close to steady throughout. Power law "
             "fitted over d = %s .. %s and extrapolated.\n\n" %
             (dname(plan["cost_fit_range"][0]), dname(plan["cost_fit_range"][1])))
    rows = []
    for r in cost:
        rows.append([r["family"], dname(r["d"]), "%d" % r["N"], "%g" % r["t_end"],
                     "%.4g" % r["events_per_t"], "%.3g" % r["cpu_per_t"],
                     "%.3g" % r["wall_per_t"], "%.3g" % r["events_per_cpu_s"],
                     "yes" if r["in_fit"] else "no: tests the extrapolation"])
    L.append(table(["family", "d", "N", "t_end", "events / time unit", "CPU s / time unit",
                    "wall s / time unit", "events / CPU s", "in fit"], rows))
    rows = []
    for r in cfit:
        rows.append([r["family"], r["quantity"], "%.3g" % r["C"],
                     "%.2f +- %.2f" % (r["exponent b"], r["exponent_err"]),
                     g3(r["measured_d1_16"]), g3(r["predicted_d1_16"]),
                     g3(r["predicted_d1_32"]), g3(r["predicted_d1_64"])])
    L.append("\nFits q = C d^b (C = the value at d = 1):\n\n")
    L.append(table(["family", "quantity", "C", "b", "measured d = 1/16", "fit d = 1/16",
                    "fit d = 1/32", "fit d = 1/64"], rows))
    rows = []
    for r in scost:
        if r["study"] == "quick+extension":
            continue
        if r["family"] == "total":
            rows.append([r["study"], "**total**", "", "", "", "**%.0f s = %.2f h**" % (
                r["predicted_cpu_s"], r["predicted_cpu_s"] / 3600)])
        else:
            rows.append([r["study"], r["family"], dname(r["d"]), "%d" % r["seeds"],
                         "%g" % r["t_per_seed"], "%.0f" % r["predicted_cpu_s"]])
    L.append("\nThe studies priced with the CPU fit (seeds x (t_eq + t_meas) x C d^b, one core; "
             "'+extension' rows: what adding d = 1/32 and 1/64 with the study's windows and "
             "seeds would cost):\n\n")
    L.append(table(["study", "family", "d", "seeds", "t_eq + t_meas", "predicted CPU s"], rows))

    small = {}
    for fam in cfams:
        sel = [r for r in cost if r["family"] == fam and r["d"] <= 0.5 + 1e-12 and r["in_fit"]]
        if len(sel) >= 2:
            lx = np.log([r["d"] for r in sel])
            ly = np.log([r["cpu_per_t"] for r in sel])
            b, lc = np.polyfit(lx, ly, 1)
            small[fam] = (math.exp(lc), b, len(sel), min(r["d"] for r in sel))
    def price(fam, d):
        m = [r for r in cost if r["family"] == fam and abs(r["d"] - d) < 1e-12]
        if m:
            return m[0]["cpu_per_t"], "measured"
        c, b, _, _ = small[fam]
        return c * d ** b, "fit d <= 1/2"
    rows = []
    for fam, (c, b, n, dmin) in small.items():
        m16 = [r["cpu_per_t"] for r in cost if r["family"] == fam and abs(r["d"] - 1 / 16) < 1e-12]
        rows.append([fam, n, "%s .. 1/2" % dname(dmin), "%.3g" % c, "%.2f" % b,
                     g3(m16[0]) if m16 else "n/a", g3(c / 16 ** b), g3(c / 32 ** b),
                     g3(c / 64 ** b)])
    L.append("\nThe fit over d = 2 .. 1/8 is pulled flat by d = 2 and 1 (dilute, few layers); "
             "over the small diameters alone (d <= 1/2, CPU s per time unit) the exponent is "
             "closer to the predicted -2, and it is the one used to extrapolate below:\n\n")
    L.append(table(["family", "points", "d range", "C", "b", "measured d = 1/16",
                    "fit d = 1/16", "fit d = 1/32", "fit d = 1/64"], rows))
    def study_price(st):
        tot, parts = 0.0, []
        for fam, f in st["families"].items():
            t_eq = f.get("t_eq", st["run"]["t_eq"])
            t_meas = f.get("t_meas", st["run"]["t_meas"])
            for d in f["diameters"]:
                seeds = f.get("seeds_by_d", {}).get("%g" % d, st["seeds"])
                c, how = price(fam, d)
                tot += len(seeds) * (t_eq + t_meas) * c
        return tot
    paper = json.load(open(os.path.join(ROOT, "params", "study", "paper.json")))
    rows = [["paper (params/study/paper.json)", "%.0f" % study_price(paper)]]
    for dx in (1 / 32, 1 / 64):
        ext = json.loads(json.dumps(paper))
        for fam in ext["families"]:
            if fam in small:
                ext["families"][fam]["diameters"] = ext["families"][fam]["diameters"] + [dx]
        rows.append(["paper + d = %s appended to each family (its seeds and windows)" % dname(dx),
                     "%.0f" % study_price(ext)])
        ext2 = json.loads(json.dumps(paper))
        ext2["families"] = {"dissipative": dict(paper["families"]["dissipative"])}
        ext2["families"]["dissipative"]["diameters"] = [dx]
        ext2["families"]["dissipative"].pop("seeds_by_d", None)
        ext2["seeds"] = paper["seeds"][:2]
        rows.append(["dissipative d = %s alone, 2 seeds x 300" % dname(dx),
                     "%.0f" % study_price(ext2)])
    L.append("\nPriced with the measured CPU s per time unit of each d where it was measured "
             "and the small-d fit beyond (one core; `make -j2` halves the wall time at best):\n\n")
    L.append(table(["study", "CPU s"], [[r[0], "%s (%.2f h)" % (r[1], float(r[1]) / 3600)]
                                         for r in rows]))

    # ---- 5. recommendation
    L.append("\n## 5. Recommendation\n")
    L.append("Targets (fixed before the runs, params/speed_error/plan.json): %s. From section "
             "1, the simulated time n t a measurement needs (t_req, the fit table); "
             "the recommendation takes the largest t_req over the observables and diameters "
             "measured per family (the smallest d measured stands for the smaller ones, whose "
             "relative errors the scaling keeps similar; that is an assumption, checked only "
             "down to the smallest d here).\n\n" %
             ", ".join("%s %s" % (k, pct(v, 0)) for k, v in targets.items()))
    qstudy = json.load(open(os.path.join(ROOT, plan["quick"]["study"])))
    rec_rows, proposal = [], {}
    for fam in fams:
        worst, worst_key = 0.0, ""
        for (f, d, key), (t, how) in Treq.items():
            if f != fam or key not in targets or t != t:
                continue
            if t > worst:
                worst, worst_key = t, "%s at d = %s%s" % (key, dname(d), how)
        seeds = max(plan["quick"]["min_seeds"], 1)
        seg = plan["lfo_segment"]
        per_seed = max(2 * seg, math.ceil(worst / seeds / seg) * seg)
        proposal[fam] = (seeds, per_seed, worst, worst_key)
        rec_rows.append([fam, "%.0f" % worst, worst_key, seeds, "%g" % per_seed])
    L.append(table(["family", "t_req (largest)", "set by", "seeds", "t_meas per seed"],
                   rec_rows))
    # t_c and floor verdicts, from the measured numbers
    tc_ok = []
    for r in tc:
        if r["t_c_factor"] <= 1:
            continue
        ok = (r["err_phi_vs_ref"] <= 2 * r["noise_err_phi_same_window"] and
              r["err_T_vs_ref"] <= 2 * r["noise_err_T_same_window"])
        tc_ok.append((r["family"], r["d"], r["t_c_factor"], ok,
                      r["cpu_per_t"] / [b for b in tc if b["family"] == r["family"] and
                                        b["d"] == r["d"] and b["t_c_factor"] == 1][0]
                      ["cpu_per_t"]))
    L.append("\nt_c: the profile error against the reference stays within twice the same "
             "window's statistical error for t_c factors %s and exceeds it for %s; CPU per "
             "time unit relative to the default: %s.\n" % (
                 ", ".join("%g (d = %s)" % (x[2], dname(x[1])) for x in tc_ok if x[3]) or
                 "none",
                 ", ".join("%g (d = %s)" % (x[2], dname(x[1])) for x in tc_ok if not x[3]) or
                 "none",
                 ", ".join("x%g at d = %s: %.3f" % (x[2], dname(x[1]), x[4]) for x in tc_ok)))
    fl_lines = []
    for r in floor:
        sig = []
        for q in ("I_d", "T_tot", "a_0", "omega_0"):
            if abs(r[q + "_rel_diff"]) > 2 * r[q + "_rel_diff_err"]:
                sig.append("%s %s" % (q, pct(r[q + "_rel_diff"], 1)))
        fl_lines.append("d = %s: phi distance %s +- %s, T* %s +- %s; beyond two standard "
                        "errors: %s" % (dname(r["d"]), pct(r["dist_phi_L2"], 2),
                                         pct(r["dist_phi_L2_err"], 2), pct(r["dist_T_L2"], 2),
                                         pct(r["dist_T_L2_err"], 2),
                                         ", ".join(sig) if sig else "none"))
    L.append("\nFlat floor: %s.\n" % "; ".join(fl_lines))
    L.append("\n### Proposal for params/study/quick.json\n")
    L.append("The current quick study: seeds %s, t_meas %g, t_eq %s. Proposed from the "
             "measured t_req above (windows a multiple of the LFO segment, at least two "
             "segments):\n\n" % (
                 qstudy["seeds"], qstudy["run"]["t_meas"],
                 ", ".join("%s %g" % (f, v.get("t_eq", qstudy["run"]["t_eq"]))
                           for f, v in qstudy["families"].items())))
    prop = json.loads(json.dumps(qstudy))
    for fam, (seeds, per_seed, worst, key) in proposal.items():
        if fam in prop["families"]:
            prop["families"][fam]["t_meas"] = per_seed
    nseeds = max(p[0] for p in proposal.values())
    prop["seeds"] = list(range(1, nseeds + 1))
    L.append("```json\n" + json.dumps(prop, indent=2) + "\n```\n")
    L.append("\nPriced as in section 4: the current quick study %.0f CPU s, the proposal %.0f "
             "CPU s (one core).\n" % (study_price(qstudy), study_price(prop)))
    om = [(f, d, t) for (f, d, k), (t, how) in Treq.items() if k == "omega_0"]
    if om:
        L.append("\nNot covered by these targets: omega_0. Its t_req for 20 %% is %s; a "
                 "window of a few hundred time units does not pin omega_0 down at Q ~ 2-3, so "
                 "the quick study cannot test the omega_0 claims; the paper study needs its "
                 "longer windows for them.\n" % ", ".join(
                     "%s at %s d = %s" % ("n/a" if t != t else "> 1e5" if t > 1e5 else
                                         "%.0f" % t, FAM_SHORT.get(f, f), dname(d))
                     for f, d, t in om))
    L.append("\nNot measured here: t_eq (every run here starts from a profile of its own d; "
             "the proposal keeps the quick study's t_eq), and quasi-elastic d < 1.\n")
    missing = [f for f in prop["families"] if f not in proposal]
    L.append("\nPer-family t_meas overrides the study's run.t_meas (scale reads "
             "families.<f>.t_meas). %s t_c and the floor model stay at their defaults unless "
             "the two verdicts above say a change costs no accuracy; RUN.json's "
             "system.floor.model is not a study key, so the flat floor would need a scale "
             "option first.\n" % (
                 ("Family %s was not measured here; it keeps the quick study's t_meas." %
                  ", ".join(missing)) if missing else ""))
    with open(a.md, "w") as f:
        f.write("\n".join(L))
    print("report: wrote", a.md)


if __name__ == "__main__":
    main()
