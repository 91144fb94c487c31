#!/usr/bin/python3
"""Speed against error: runs, window analysis, CSV tables.

  speed_error.py --bin BUILD/bin --plan params/speed_error/plan.json --out results/speed_error \
                 --csv report/speed_error

Every observable comes from the pipeline's own stages: scale writes the base RUN.json of each
S_d, this script writes variants of it (seed, t_eq, t_meas, system.t_c, system.floor.model,
start.profile), simulate runs them one at a time under `nice -n 10` and `/usr/bin/time`
(CPU seconds = user + sys), and coarsegrain / lfo reduce them. Measurement windows shorter
than a run are cut from its RUN.h5 (window_run): a copy that keeps the profile blocks inside
[t0, t1) and the time series inside [t0, t1], with the root attributes t_eq = t0 and
t_meas = t1 - t0, which coarsegrain and lfo then read like any run.

A finished run is not rerun when its RUN.json is unchanged (delete --out to start afresh).
Needs /usr/bin/python3 with h5py and numpy.
"""
import argparse
import itertools
import json
import math
import os
import shutil
import subprocess
import sys
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def shown_path(p):
    """p relative to the repository root, or "" when it lies outside the repository (a folder of
    one machine, which the committed tables do not record)."""
    rel = os.path.relpath(os.path.abspath(p), ROOT)
    return "" if rel == ".." or rel.startswith("../") else rel


def tag(d):
    """io::diameter_tag: d2, d1, d1_2, d1_4, ..."""
    if d >= 1:
        return "d%g" % d
    return "d1_%d" % round(1 / d)


def log(*a):
    print("speed_error:", *a, file=sys.stderr, flush=True)


class Runner:
    def __init__(self, bin_dir, out, plan):
        self.bin = bin_dir
        self.out = out
        self.plan = plan
        self.runs = {}  # key -> info dict
        self.tmp = os.path.join(out, "tmp")
        os.makedirs(self.tmp, exist_ok=True)
        self.stage_calls = 0
        self.sim_log = []

    # ---- run files --------------------------------------------------------------------------
    def base_run(self, family, d):
        with open(os.path.join(self.out, "scale", family, tag(d), "seed1", "RUN.json")) as f:
            return json.load(f)

    def run_dir(self, family, d, name):
        return os.path.join(self.out, family, tag(d), name)

    def simulate(self, family, d, name, seed, t_eq, t_meas, start, tc_factor=1.0,
                 floor_model="exact"):
        """Writes and runs one RUN.json; returns its info (summary, cpu, paths)."""
        j = self.base_run(family, d)
        j["run"].update({"seed": seed, "t_eq": float(t_eq), "t_meas": float(t_meas),
                         "dt_snap": 0.0})
        j["system"]["t_c"] = j["system"]["t_c"] * tc_factor
        if floor_model != "exact":
            j["system"]["floor"]["model"] = floor_model
        if start:
            j["start"] = {"profile": start}
        else:
            j.pop("start", None)
        j["provenance"]["study"] = "speed_error"
        j["provenance"]["variant"] = name
        rd = self.run_dir(family, d, name)
        os.makedirs(rd, exist_ok=True)
        text = json.dumps(j, indent=2, sort_keys=True) + "\n"
        pj, h5 = os.path.join(rd, "RUN.json"), os.path.join(rd, "RUN.h5")
        meta = os.path.join(rd, "run_meta.json")
        if os.path.exists(meta) and os.path.exists(h5) and open(pj).read() == text:
            info = json.load(open(meta))
            log("reuse", rd)
        else:
            with open(pj, "w") as f:
                f.write(text)
            tfile = os.path.join(rd, "time.txt")
            cmd = ["nice", "-n", "10", "/usr/bin/time", "-f", "%U %S %e", "-o", tfile,
                   os.path.join(self.bin, "simulate"), "--params", pj, "--out", h5, "--quiet"]
            log("simulate", rd)
            started = time.time()
            res = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
            if res.returncode != 0:
                sys.exit("simulate failed (%d): %s" % (res.returncode, " ".join(cmd)))
            summary = json.loads(res.stdout.strip().splitlines()[-1])
            u, s, e = (float(x) for x in open(tfile).read().split()[-3:])
            info = {"summary": summary, "cpu_s": u + s, "elapsed_s": e,
                    "started": time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(started))}
            with open(meta, "w") as f:
                json.dump(info, f, indent=1)
        info.update({"family": family, "d": d, "name": name, "seed": seed, "t_eq": t_eq,
                     "t_meas": t_meas, "tc_factor": tc_factor, "floor": floor_model,
                     "t_c": j["system"]["t_c"], "N": j["system"]["N"], "h5": h5, "dir": rd,
                     "cmd": "simulate --params %s --out %s" % (pj, h5)})
        with h5py.File(h5, "r") as f:
            info["events_elastic_tc"] = int(f.attrs.get("events_elastic_tc", 0))
            info["events_pair"] = int(f.attrs.get("events_pair", 0))
            info["code_version"] = f.attrs["code_version"]
            if isinstance(info["code_version"], bytes):
                info["code_version"] = info["code_version"].decode()
        t_end = t_eq + t_meas
        sm = info["summary"]
        info["t_end"] = t_end
        info["cpu_per_t"] = info["cpu_s"] / t_end
        info["wall_per_t"] = sm["wall_s"] / t_end
        info["events_per_t"] = sm["events"] / t_end
        info["events_per_s"] = sm["events_per_s"]
        info["events_per_cpu_s"] = sm["events"] / info["cpu_s"]
        self.sim_log.append(info)
        return info

    # ---- stages on (windows of) runs ----------------------------------------------------------
    def stage(self, name, args):
        self.stage_calls += 1
        res = subprocess.run([os.path.join(self.bin, name)] + args, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        if res.returncode != 0:
            sys.exit("%s failed (%d): %s\n%s" % (name, res.returncode, " ".join(args),
                                                res.stderr[-2000:]))
        return json.loads(res.stdout.strip().splitlines()[-1])

    def coarsegrain(self, files, keep=None):
        d = keep or os.path.join(self.tmp, "cg")
        os.makedirs(d, exist_ok=True)
        out = os.path.join(d, "FIELDS.h5")
        s = self.stage("coarsegrain", ["--out", out] + files)
        with h5py.File(out, "r") as f:
            s["profiles"] = {k: f["profiles/" + k][()] for k in ("z", "phi", "phi_err", "T",
                                                               "T_err")}
        return s

    def lfo(self, files, keep=None):
        d = keep or os.path.join(self.tmp, "lfo")
        os.makedirs(d, exist_ok=True)
        return self.stage("lfo", ["--segment", str(self.plan["lfo_segment"]), "--out",
                                  os.path.join(d, "LFO.h5")] + files)


def copy_attrs(src, dst):
    for k in src.attrs:
        aid = src.attrs.get_id(k)
        dst.attrs.create(k, src.attrs[k], dtype=aid.dtype)


def window_run(src, dst, t0, t1):
    """RUN.h5 restricted to the measurement window [t0, t1] (see the module docstring)."""
    tol = 1e-9 * max(1.0, t1)
    with h5py.File(src, "r") as f, h5py.File(dst + ".part", "w", libver="latest") as g:
        copy_attrs(f, g)
        g.attrs.modify("t_eq", float(t0))
        g.attrs.modify("t_meas", float(t1 - t0))
        f.copy(f["h5md"], g, "h5md")
        f.copy(f["particles"], g, "particles")
        obs = g.create_group("observables")
        copy_attrs(f["observables"], obs)
        for name in f["observables"]:
            src_el = f["observables"][name]
            t = src_el["time"][()]
            keep = (t >= t0 - tol) & (t <= t1 + tol)
            el = obs.create_group(name)
            copy_attrs(src_el, el)
            for ds in src_el:
                x = src_el[ds]
                v = x[()][keep] if x.shape and x.shape[0] == t.shape[0] else x[()]
                y = el.create_dataset(ds, data=v, dtype=x.dtype)
                copy_attrs(x, y)
        p = f["profiles"]
        b0, bd = p["block_t0"][()], p["block_duration"][()]
        keep = (b0 >= t0 - tol) & (b0 + bd <= t1 + tol)
        if not keep.any():
            raise ValueError("%s: no profile block in [%g, %g]" % (src, t0, t1))
        gp = g.create_group("profiles")
        copy_attrs(p, gp)
        nb = b0.shape[0]
        for ds in p:
            x = p[ds]
            v = x[()][keep] if x.shape and x.shape[0] == nb else x[()]
            y = gp.create_dataset(ds, data=v, dtype=x.dtype)
            copy_attrs(x, y)
    os.replace(dst + ".part", dst)


# ---- distances ------------------------------------------------------------------------------
PHI_MIN_FOR_T = 0.01  # render's kPhiMinForT: T* compared where both phi >= 0.01


def rel_l2(a, ref, mask=None):
    if mask is None:
        mask = np.ones_like(ref, dtype=bool)
    return float(np.sqrt(np.sum((a[mask] - ref[mask]) ** 2) / np.sum(ref[mask] ** 2)))


def profile_errors(p, ref):
    """Relative L2 distances of phi and T* (render's raw distance, same grid)."""
    n = min(len(p["phi"]), len(ref["phi"]))
    phi, rphi = p["phi"][:n], ref["phi"][:n]
    m = (phi >= PHI_MIN_FOR_T) & (rphi >= PHI_MIN_FOR_T)
    return rel_l2(phi, rphi), rel_l2(p["T"][:n], ref["T"][:n], m)


def noise_floor(p):
    """The reference's own relative noise: ||err||_2 / ||X||_2 (phi; T* where phi >= 0.01)."""
    m = p["phi"] >= PHI_MIN_FOR_T
    return (float(np.sqrt(np.sum(p["phi_err"] ** 2) / np.sum(p["phi"] ** 2))),
            float(np.sqrt(np.sum(p["T_err"][m] ** 2) / np.sum(p["T"][m] ** 2))))


def corrected_distance(a, b):
    """render's profile_distance: noise-corrected relative L2 distance of a from b, and its
    noise floor, for phi and T* (where both phi >= 0.01)."""
    out = []
    n = min(len(a["phi"]), len(b["phi"]))
    m_t = (a["phi"][:n] >= PHI_MIN_FOR_T) & (b["phi"][:n] >= PHI_MIN_FOR_T)
    for k, m in (("phi", np.ones(n, dtype=bool)), ("T", m_t)):
        x, y = a[k][:n][m], b[k][:n][m]
        s2 = a[k + "_err"][:n][m] ** 2 + b[k + "_err"][:n][m] ** 2
        dd = np.sum((x - y) ** 2)
        r = math.sqrt(np.sum(y ** 2))
        d2 = max(dd - np.sum(s2), 0.0)
        sd = math.sqrt(np.sum(4 * (x - y) ** 2 * s2 + 2 * s2 ** 2))
        err = sd / (2 * math.sqrt(d2) * r) if d2 > sd else math.sqrt(sd) / r
        out.append((math.sqrt(d2) / r, err, math.sqrt(dd) / r, math.sqrt(np.sum(s2)) / r))
    return out


def rel(x, ref):
    return abs(x - ref) / abs(ref)


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write("# " + ",".join(header) + "\n")
        for r in rows:
            f.write(",".join(fmt(x) for x in r) + "\n")


def fmt(x):
    if isinstance(x, str):
        return x
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    return "%.6g" % x


def loglog_fit(x, y):
    """Least squares log y = a + b log x; returns (a, b, b_err)."""
    lx, ly = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    n = len(lx)
    A = np.vstack([np.ones(n), lx]).T
    coef, res, *_ = np.linalg.lstsq(A, ly, rcond=None)
    if n > 2:
        s2 = float(np.sum((ly - A @ coef) ** 2)) / (n - 2)
        cov = s2 * np.linalg.inv(A.T @ A)
        berr = math.sqrt(cov[1, 1])
    else:
        berr = float("nan")
    return float(coef[0]), float(coef[1]), berr


# ---- the study ------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--plan", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--bin-note", default="", help="where the binaries come from (report)")
    args = ap.parse_args()
    plan = json.load(open(args.plan))
    os.makedirs(args.csv, exist_ok=True)
    R = Runner(args.bin, args.out, plan)
    t_start = time.time()
    meta = {"plan": args.plan, "bin": shown_path(args.bin), "bin_note": args.bin_note, "out": args.out,
            "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}

    # scale: the base RUN.json of every S_d (one seed; variants are written from it).
    for fam in plan["chain"]:
        subprocess.run([os.path.join(args.bin, "scale"), "--reference",
                        os.path.join(ROOT, "params", "reference", fam + ".json"), "--study",
                        os.path.join(ROOT, plan["study"]), "--out",
                        os.path.join(args.out, "scale")], check=True, stdout=subprocess.DEVNULL)

    # 1. the chain (cost per unit time vs d; start profiles of every other run).
    chain = {}
    for fam, steps in plan["chain"].items():
        prev = None
        for st in steps:
            start = None if prev is None else "../../%s/chain/FIELDS.h5" % tag(prev)
            info = R.simulate(fam, st["d"], "chain", 1, st["t_eq"], st["t_meas"], start)
            R.coarsegrain([info["h5"]], keep=info["dir"])
            chain[(fam, st["d"])] = info
            prev = st["d"]

    # 2. reference, test seeds and the flat floor side by side; 3. t_c variants.
    floor_ds = set(plan["floor"]["diameters"]) if plan.get("floor") else set()
    refs, tests, flats = {}, {}, {}
    for fam, cases in plan["error"].items():
        for c in cases:
            d = c["d"]
            start = "../chain/FIELDS.h5"
            refs[(fam, d)] = R.simulate(fam, d, "ref", c["ref_seed"], c["ref_t_eq"],
                                        c["ref_t_meas"], start)
            tests[(fam, d)], flats[(fam, d)] = [], []
            for s in c["seeds"]:
                tests[(fam, d)].append(R.simulate(fam, d, "seed%d" % s, s, c["t_eq"],
                                                  c["t_meas"], start))
                fseeds = plan["floor"].get("seeds_by_d", {}).get("%g" % d, c["seeds"])
                if fam == plan["floor"]["family"] and d in floor_ds and s in fseeds:
                    flats[(fam, d)].append(R.simulate(fam, d, "flat_seed%d" % s, s, c["t_eq"],
                                                      c["t_meas"], start, floor_model="flat"))
    tcs = []
    for c in plan["tc"]:
        for fac in c["factors"]:
            tcs.append(R.simulate(c["family"], c["d"], "tc%g_seed%d" % (fac, c["seed"]),
                                  c["seed"], c["t_eq"], c["t_meas"], "../chain/FIELDS.h5",
                                  tc_factor=fac))
    meta["simulate_wall_s"] = time.time() - t_start
    log("simulations done in %.0f s" % meta["simulate_wall_s"])

    # ---- reference values
    refval = {}
    for key, info in refs.items():
        cg = R.coarsegrain([info["h5"]], keep=info["dir"])
        lf = R.lfo([info["h5"]], keep=info["dir"])
        refval[key] = {"cg": cg, "lfo": lf, "noise": noise_floor(cg["profiles"])}

    # ---- errors of windows against the reference
    wdir = os.path.join(args.out, "windows")
    os.makedirs(wdir, exist_ok=True)
    err_rows, agg_rows, fit_rows = [], [], []
    max_combos = plan.get("max_combos", 8)
    for fam, cases in plan["error"].items():
        for c in cases:
            d = c["d"]
            key = (fam, d)
            rv = refval[key]
            runs = tests[key]
            cpu_per_t = sum(r["cpu_s"] for r in runs) / sum(r["t_end"] for r in runs)
            wall_per_t = sum(r["summary"]["wall_s"] for r in runs) / sum(r["t_end"] for r in runs)
            nseeds = len(runs)
            t = c["t_meas"]
            lengths = []
            while t >= plan["window_min"] - 1e-9:
                lengths.append(t)
                t /= 2
            ns = [n for n in (1, 2, 4, 8, 16) if n <= nseeds]
            for tw in sorted(lengths):
                nwin = int(round(c["t_meas"] / tw))
                for n in ns:
                    groups = [runs[i:i + n] for i in range(0, nseeds - n + 1, n)]
                    combos = [(g, w) for w in range(nwin) for g in groups]
                    # spread the kept combinations over windows and seed groups
                    if len(combos) > max_combos:
                        idx = np.linspace(0, len(combos) - 1, max_combos).round().astype(int)
                        combos = [combos[i] for i in sorted(set(idx))]
                    for g, w in combos:
                        t0 = c["t_eq"] + w * tw
                        t1 = t0 + tw
                        files = []
                        for r in g:
                            wf = os.path.join(wdir, "%s_%s_s%d_%g_%g.h5" % (fam, tag(d),
                                                                             r["seed"], t0, t1))
                            if not os.path.exists(wf):
                                window_run(r["h5"], wf, t0, t1)
                            files.append(wf)
                        cg = R.coarsegrain(files)
                        e_phi, e_T = profile_errors(cg["profiles"], rv["cg"]["profiles"])
                        e_I = rel(cg["I_d"], rv["cg"]["I_d"])
                        e_a = e_w = float("nan")
                        if tw >= plan["lfo_window_min"] - 1e-9:
                            lf = R.lfo(files)
                            e_a = rel(lf["a_0"], rv["lfo"]["a_0"])
                            e_w = rel(lf["omega_0"], rv["lfo"]["omega_0"])
                        err_rows.append([fam, d, tw, n, w, "+".join(str(r["seed"]) for r in g),
                                         n * tw, n * tw * cpu_per_t, e_phi, e_T, e_I, e_a, e_w])
                    sel = [r for r in err_rows if r[0] == fam and r[1] == d and r[2] == tw and
                           r[3] == n]
                    rms = lambda k: float(np.sqrt(np.nanmean([r[k] ** 2 for r in sel]))) \
                        if any(not math.isnan(r[k]) for r in sel) else float("nan")
                    agg_rows.append([fam, d, tw, n, len(sel), n * tw, n * tw * cpu_per_t,
                                     n * (tw + c["t_eq"]) * cpu_per_t, rms(8), rms(9), rms(10),
                                     rms(11), rms(12)])
            # fits of err = C (n t)^b, n = 1 (window) and all (n, t)
            sel = [r for r in agg_rows if r[0] == fam and r[1] == d]
            for obs, k in (("phi", 8), ("T", 9), ("I_d", 10), ("a_0", 11), ("omega_0", 12)):
                for which in ("n=1", "all"):
                    pts = [r for r in sel if (which == "all" or r[3] == 1) and
                           not math.isnan(r[k]) and r[k] > 0]
                    if len(pts) < 2:
                        continue
                    a, b, berr = loglog_fit([r[5] for r in pts], [r[k] for r in pts])
                    fit_rows.append([fam, d, obs, which, len(pts), math.exp(a), b, berr,
                                     cpu_per_t, wall_per_t])
    write_csv(os.path.join(args.csv, "window_errors.csv"),
              ["family", "d [d_1]", "t_window [sqrt(d_1/g)]", "seeds", "window_index",
               "seed_list", "t_total [sqrt(d_1/g)]", "cpu_meas [s]", "err_phi [1]", "err_T [1]",
               "err_I_d [1]", "err_a_0 [1]", "err_omega_0 [1]"], err_rows)
    write_csv(os.path.join(args.csv, "error_vs_cpu.csv"),
              ["family", "d [d_1]", "t_window [sqrt(d_1/g)]", "seeds", "combinations",
               "t_total [sqrt(d_1/g)]", "cpu_meas [s]", "cpu_with_t_eq [s]", "rms_err_phi [1]",
               "rms_err_T [1]", "rms_err_I_d [1]", "rms_err_a_0 [1]", "rms_err_omega_0 [1]"],
              agg_rows)
    write_csv(os.path.join(args.csv, "error_fits.csv"),
              ["family", "d [d_1]", "observable", "points", "n_points", "C [1]", "slope b [1]",
               "slope_err [1]", "cpu_per_t [s]", "wall_per_t [s]"], fit_rows)
    ref_rows = []
    for (fam, d), rv in refval.items():
        cg, lf, info = rv["cg"], rv["lfo"], refs[(fam, d)]
        ref_rows.append([fam, d, info["t_meas"], info["seed"], rv["noise"][0], rv["noise"][1],
                         cg["I_d"], cg["I_d_err"], cg["T_tot"], cg["T_tot_err"], lf["a_0"],
                         lf["a_0_err"], lf["omega_0"], lf["omega_0_err"], lf["Q"],
                         lf.get("drift_over_a0", float("nan")), info["cpu_s"],
                         info["summary"]["wall_s"], info["summary"]["events"]])
    write_csv(os.path.join(args.csv, "references.csv"),
              ["family", "d [d_1]", "t_meas [sqrt(d_1/g)]", "seed", "noise_phi [1]",
               "noise_T [1]", "I_d", "I_d_err", "T_tot", "T_tot_err", "a_0 [d_1]",
               "a_0_err [d_1]", "omega_0 [sqrt(g/d_1)]", "omega_0_err [sqrt(g/d_1)]", "Q [1]",
               "drift_over_a0 [1]", "cpu_s [s]", "wall_s [s]", "events"], ref_rows)

    # ---- floor: flat against exact, side by side, same seeds and windows
    floor_rows, floor_speed = [], []
    for key, fl in flats.items():
        if not fl:
            continue
        fam, d = key
        fs_ = {r["seed"] for r in fl}
        ex = [r for r in tests[key] if r["seed"] in fs_]
        rv = refval[key]
        cge = R.coarsegrain([r["h5"] for r in ex], keep=os.path.join(args.out, fam, tag(d),
                                                                       "exact_pooled"))
        cgf = R.coarsegrain([r["h5"] for r in fl], keep=os.path.join(args.out, fam, tag(d),
                                                                       "flat_pooled"))
        lfe = R.lfo([r["h5"] for r in ex], keep=os.path.join(args.out, fam, tag(d),
                                                             "exact_pooled"))
        lff = R.lfo([r["h5"] for r in fl], keep=os.path.join(args.out, fam, tag(d),
                                                             "flat_pooled"))
        (dp, dp_err, dp_raw, dp_noise), (dT, dT_err, dT_raw, dT_noise) = \
            corrected_distance(cgf["profiles"], cge["profiles"])
        e_phi_e, e_T_e = profile_errors(cge["profiles"], rv["cg"]["profiles"])
        e_phi_f, e_T_f = profile_errors(cgf["profiles"], rv["cg"]["profiles"])

        def diff(q, a, b):
            x, y = a[q], b[q]
            ex_, ey = a.get(q + "_err", 0.0), b.get(q + "_err", 0.0)
            return (x - y) / y, math.sqrt(ex_ ** 2 + ey ** 2) / abs(y)
        row = [fam, d, len(fl), fl[0]["t_meas"], dp, dp_err, dp_raw, dp_noise, dT, dT_err,
               dT_raw, dT_noise, e_phi_e, e_phi_f, e_T_e, e_T_f]
        for q, a, b in (("I_d", cgf, cge), ("T_tot", cgf, cge), ("a_0", lff, lfe),
                        ("omega_0", lff, lfe)):
            row += [b[q], b.get(q + "_err", 0.0), a[q], a.get(q + "_err", 0.0)]
            row += list(diff(q, a, b))
        floor_rows.append(row)
        for kind, rs in (("exact", ex), ("flat", fl)):
            for r in rs:
                floor_speed.append([fam, d, kind, r["seed"], r["t_end"], r["summary"]["events"],
                                    r["summary"]["wall_s"], r["cpu_s"], r["events_per_s"],
                                    r["events_per_cpu_s"], r["wall_per_t"], r["cpu_per_t"],
                                    r["events_per_t"], r["started"]])
        # flat-floor profile files for the figure
        for kind, cg in (("exact", cge), ("flat", cgf)):
            p = cg["profiles"]
            write_csv(os.path.join(args.csv, "floor_profiles_%s_%s.csv" % (tag(d), kind)),
                      ["z [d_1]", "phi [1]", "phi_err [1]", "T [g d_1]", "T_err [g d_1]"],
                      zip(p["z"], p["phi"], p["phi_err"], p["T"], p["T_err"]))
    hdr = ["family", "d [d_1]", "seeds", "t_meas [sqrt(d_1/g)]", "dist_phi_L2 [1]",
           "dist_phi_L2_err [1]", "dist_phi_L2_raw [1]", "noise_phi [1]", "dist_T_L2 [1]",
           "dist_T_L2_err [1]", "dist_T_L2_raw [1]", "noise_T [1]", "err_phi_exact_vs_ref [1]",
           "err_phi_flat_vs_ref [1]", "err_T_exact_vs_ref [1]", "err_T_flat_vs_ref [1]"]
    for q in ("I_d", "T_tot", "a_0", "omega_0"):
        hdr += [q + "_exact", q + "_exact_err", q + "_flat", q + "_flat_err",
                q + "_rel_diff [1]", q + "_rel_diff_err [1]"]
    write_csv(os.path.join(args.csv, "floor_compare.csv"), hdr, floor_rows)
    write_csv(os.path.join(args.csv, "floor_speed.csv"),
              ["family", "d [d_1]", "floor", "seed", "t_end [sqrt(d_1/g)]", "events", "wall_s [s]",
               "cpu_s [s]", "events_per_wall_s [1/s]", "events_per_cpu_s [1/s]",
               "wall_per_t [s]", "cpu_per_t [s]", "events_per_t", "started"], floor_speed)

    # ---- t_c
    tc_rows = []
    for info in tcs:
        key = (info["family"], info["d"])
        rv = refval[key]
        cg = R.coarsegrain([info["h5"]], keep=info["dir"])
        lf = R.lfo([info["h5"]], keep=info["dir"])
        e_phi, e_T = profile_errors(cg["profiles"], rv["cg"]["profiles"])
        (dp, dp_err, _, _), (dT, dT_err, _, _) = corrected_distance(cg["profiles"],
                                                                      rv["cg"]["profiles"])
        # the same window's pure-noise error, from the exact-floor windows of the test seeds
        noise = [r for r in agg_rows if r[0] == key[0] and r[1] == key[1] and r[3] == 1 and
                 abs(r[2] - info["t_meas"]) < 1e-9]
        nphi = noise[0][8] if noise else float("nan")
        nT = noise[0][9] if noise else float("nan")
        tc_rows.append([info["family"], info["d"], info["tc_factor"], info["t_c"], info["seed"],
                        info["t_meas"], e_phi, e_T, nphi, nT, dp, dp_err, dT, dT_err,
                        cg["I_d"], cg["I_d_err"], rel(cg["I_d"], rv["cg"]["I_d"]), lf["a_0"],
                        rel(lf["a_0"], rv["lfo"]["a_0"]), lf["omega_0"],
                        rel(lf["omega_0"], rv["lfo"]["omega_0"]), info["events_elastic_tc"],
                        info["events_elastic_tc"] / max(info["events_pair"], 1),
                        info["summary"]["events"], info["summary"]["wall_s"], info["cpu_s"],
                        info["events_per_s"], info["events_per_cpu_s"], info["cpu_per_t"],
                        info["events_per_t"], info["started"]])
    write_csv(os.path.join(args.csv, "tc.csv"),
              ["family", "d [d_1]", "t_c_factor [1]", "t_c [sqrt(d_1/g)]", "seed",
               "t_meas [sqrt(d_1/g)]", "err_phi_vs_ref [1]", "err_T_vs_ref [1]",
               "noise_err_phi_same_window [1]", "noise_err_T_same_window [1]",
               "dist_phi_L2_corrected [1]", "dist_phi_L2_err [1]", "dist_T_L2_corrected [1]",
               "dist_T_L2_err [1]", "I_d", "I_d_err", "err_I_d_vs_ref [1]", "a_0 [d_1]",
               "err_a_0_vs_ref [1]", "omega_0", "err_omega_0_vs_ref [1]", "events_elastic_tc",
               "elastic_tc_per_pair [1]", "events", "wall_s [s]", "cpu_s [s]",
               "events_per_wall_s [1/s]", "events_per_cpu_s [1/s]", "cpu_per_t [s]",
               "events_per_t"], tc_rows)

    # ---- cost vs d: the chain runs, fitted over cost_fit_range, extrapolated
    cost_rows, cfit_rows = [], []
    lo, hi = plan["cost_fit_range"]
    fits = {}
    for fam in plan["chain"]:
        rs = [chain[(fam, st["d"])] for st in plan["chain"][fam]]
        for r in rs:
            cost_rows.append([fam, r["d"], r["N"], r["t_end"], r["summary"]["events"],
                              r["summary"]["wall_s"], r["cpu_s"], r["events_per_t"],
                              r["wall_per_t"], r["cpu_per_t"], r["events_per_s"],
                              r["events_per_cpu_s"], int(lo - 1e-12 <= r["d"] <= hi + 1e-12)])
        sel = [r for r in rs if lo - 1e-12 <= r["d"] <= hi + 1e-12]
        for q in ("cpu_per_t", "events_per_t", "wall_per_t"):
            a, b, berr = loglog_fit([r["d"] for r in sel], [r[q] for r in sel])
            fits[(fam, q)] = (a, b, berr)
            row = [fam, q, len(sel), min(r["d"] for r in sel), max(r["d"] for r in sel),
                   math.exp(a), b, berr]
            for dx in (1 / 16, 1 / 32, 1 / 64):
                row.append(math.exp(a) * dx ** b)
            meas16 = [r[q] for r in rs if abs(r["d"] - 1 / 16) < 1e-12]
            row.append(meas16[0] if meas16 else float("nan"))
            cfit_rows.append(row)
    write_csv(os.path.join(args.csv, "cost_vs_d.csv"),
              ["family", "d [d_1]", "N", "t_end [sqrt(d_1/g)]", "events", "wall_s [s]",
               "cpu_s [s]", "events_per_t", "wall_per_t [s]", "cpu_per_t [s]",
               "events_per_wall_s [1/s]", "events_per_cpu_s [1/s]", "in_fit"], cost_rows)
    write_csv(os.path.join(args.csv, "cost_fit.csv"),
              ["family", "quantity", "n_points", "d_min", "d_max", "C [value at d = 1]",
               "exponent b", "exponent_err", "predicted_d1_16", "predicted_d1_32",
               "predicted_d1_64", "measured_d1_16"], cfit_rows)

    # the paper study and its extensions, priced with the CPU fit
    study_rows = []
    for sname in ("paper", "quick"):
        st = json.load(open(os.path.join(ROOT, "params", "study", sname + ".json")))
        total = 0.0
        for fam, f in st["families"].items():
            run = dict(st["run"])
            t_eq = f.get("t_eq", run["t_eq"])
            t_meas = f.get("t_meas", run["t_meas"])
            a, b, _ = fits[(fam, "cpu_per_t")]
            for d in f["diameters"]:
                seeds = f.get("seeds_by_d", {}).get(("%g" % d), st["seeds"])
                cost = len(seeds) * (t_eq + t_meas) * math.exp(a) * d ** b
                total += cost
                study_rows.append([sname, fam, d, len(seeds), t_eq + t_meas, cost])
            for dx in ((1 / 32, 1 / 64) if sname == "paper" else ()):
                cost = len(st["seeds"]) * (t_eq + t_meas) * math.exp(a) * dx ** b
                study_rows.append([sname + "+extension", fam, dx, len(st["seeds"]),
                                   t_eq + t_meas, cost])
        study_rows.append([sname, "total", 0, 0, 0, total])
    write_csv(os.path.join(args.csv, "study_cost.csv"),
              ["study", "family", "d [d_1]", "seeds", "t_per_seed [sqrt(d_1/g)]",
               "predicted_cpu_s [s]"], study_rows)

    # ---- the list of every simulation (provenance)
    sims = []
    for r in R.sim_log:
        sims.append([r["family"], r["d"], r["name"], r["seed"], r["t_eq"], r["t_meas"],
                     r["t_c"], r["floor"], r["summary"]["events"], r["summary"]["wall_s"],
                     r["cpu_s"], r["summary"].get("energy_balance_rel_err", float("nan")),
                     r["code_version"], r["started"], r["cmd"]])
    write_csv(os.path.join(args.csv, "simulations.csv"),
              ["family", "d [d_1]", "name", "seed", "t_eq", "t_meas", "t_c", "floor", "events",
               "wall_s [s]", "cpu_s [s]", "energy_balance_rel_err", "code_version", "started",
               "command"], sims)
    meta["stage_calls"] = R.stage_calls
    meta["analysis_wall_s"] = time.time() - t_start - meta["simulate_wall_s"]
    meta["sim_cpu_s_total"] = sum(r["cpu_s"] for r in R.sim_log)
    meta["sim_wall_s_total"] = sum(r["summary"]["wall_s"] for r in R.sim_log)
    meta["n_simulations"] = len(R.sim_log)
    meta["code_versions"] = sorted(set(r["code_version"] for r in R.sim_log))
    with open(os.path.join(args.csv, "meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
    shutil.rmtree(R.tmp, ignore_errors=True)
    log("done: %d simulations, %d stage calls" % (len(R.sim_log), R.stage_calls))


if __name__ == "__main__":
    main()
