#!/usr/bin/python3
"""Floor collisions of leidenfrost runs, block by block, and the particles that ride the floor.

  floor_collisions.py RUN.h5 [RUN.h5 ...] [--block 5] [--csv-dir DIR]
                      [--simulate build/bin/simulate [--snap-dt 0.01] [--work DIR]]

From the stored RUN.h5 alone (always), per block of --block time units over the whole run
[0, t_end]: the net floor work dW and the pair dissipation dD (from /observables), the number
of dt_ts sampling intervals in which the floor work changed (a lower bound of the floor
collisions: several collisions in one interval count once), the mean and minimum of z_cm, and
for the blocks of the measurement window the gas near the floor from /profiles: the mean
packing fraction over 0 <= z < d and the lower edge of the bed (the lowest slab centre where
phi >= 0.3).

The stored run holds only the total number of floor collisions (attribute events_floor). With
--simulate the run is repeated by the engine that wrote it (the RUN.json is the run_json
attribute; its start.profile is resolved beside the RUN.h5) to count them per block: the runs
are deterministic and neither the end time nor the snapshot interval changes the trajectory
(checked: every repetition must reproduce the stored floor_work series exactly, else the
script stops). It runs:
  1. one repetition ending at each block edge (end times must be multiples of run.dt_tick):
     collisions_floor and collisions_pair at each edge give the counts per block;
  2. one full repetition with snapshots every --snap-dt: a particle "rides" the floor while its
     gap to the floor z - d/2 - z_w(t) stays below --gap d and its velocity relative to the
     floor below --vrel u_b (u_b = A omega) in at least --min-samples consecutive snapshots;
     each such episode is listed (particle, start, end, smallest gap).
Repetitions run under `nice -n 10`, one at a time, in --work (a temporary folder by default,
removed at the end; the dense-snapshot file is large: 48 N t_end / snap_dt bytes).

Outputs: per run a CSV <family>_<dtag>_seed<k>_floor.csv (one row per block) and, with
--simulate, <...>_riding.csv (one row per episode) in --csv-dir; on stdout one JSON object per
run (the last line: a list of them) with totals, the block statistics and the outlier blocks
(more than 6 robust standard deviations, 1.4826 MAD, above the median).
Exit code 0 on success, 2 for bad input (message names the file), 1 for a failure while running.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
except ImportError as e:  # pragma: no cover
    sys.stderr.write("floor_collisions.py: needs numpy and h5py (%s)\n" % e)
    sys.exit(1)


class BadInput(Exception):
    pass


def run_tag(path):
    parts = os.path.abspath(path).split(os.sep)
    try:
        return "%s_%s_%s" % (parts[-4], parts[-3], parts[-2])
    except IndexError:
        return os.path.splitext(os.path.basename(path))[0]


def read_run(path):
    if not os.path.isfile(path):
        raise BadInput("%s: no such file" % path)
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise BadInput("%s: not an HDF5 file (%s)" % (path, e))
    with f:
        a = f.attrs
        for k in ("d", "l", "N", "t_eq", "t_meas", "t_end", "events_floor", "events_pair", "run_json"):
            if k not in a:
                raise BadInput("%s: root attribute %s missing (not a RUN.h5 of simulate?)" % (path, k))
        r = {k: a[k] for k in a.keys()}
        for k, v in list(r.items()):
            if isinstance(v, bytes):
                r[k] = v.decode()
        r["run"] = json.loads(r["run_json"])
        obs = {}
        for name in ("floor_work", "dissipated_energy", "z_cm", "floor_z"):
            g = "observables/%s" % name
            if g not in f:
                raise BadInput("%s: /%s missing" % (path, g))
            obs[name] = f[g + "/value"][:]
            obs["time"] = f[g + "/time"][:]
        r["obs"] = obs
        if "profiles" not in f:
            raise BadInput("%s: /profiles missing (leidenfrost runs only)" % path)
        p = f["profiles"]
        r["prof"] = {"z_lo": float(p.attrs["z_lo"]), "dz": float(p.attrs["dz"]),
                     "t0": p["block_t0"][:], "dur": p["block_duration"][:],
                     "ns": p["block_samples"][:], "vol": p["volume"][:]}
    d, l = float(r["d"]), float(r["l"])
    if not (d > 0 and l > 0):
        raise BadInput("%s: d = %g, l = %g must be > 0" % (path, d, l))
    return r


def stored_blocks(r, block):
    t = r["obs"]["time"]
    W, D, Z = r["obs"]["floor_work"], r["obs"]["dissipated_energy"], r["obs"]["z_cm"]
    t_end = float(r["t_end"])
    nb = int(round(t_end / block))
    if nb < 1 or abs(nb * block - t_end) > 1e-9 * max(1.0, t_end):
        raise BadInput("run t_end = %g is not a multiple of --block %g" % (t_end, block))
    hit = np.r_[False, np.diff(W) != 0]
    d, l = float(r["d"]), float(r["l"])
    P = r["prof"]
    zc = P["z_lo"] + (np.arange(P["vol"].shape[1]) + 0.5) * P["dz"]
    rows = []
    for b in range(nb):
        t0, t1 = b * block, (b + 1) * block
        i0, i1 = np.searchsorted(t, t0 - 1e-9), np.searchsorted(t, t1 + 1e-9) - 1
        m = (t > t0 + 1e-9) & (t <= t1 + 1e-9)
        inb = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
        row = {"t0": t0, "t1": t1, "floor_work": W[i1] - W[i0], "dissipated": D[i1] - D[i0],
               "intervals_with_floor_hits": int(hit[m].sum()), "z_cm_mean": float(Z[inb].mean()),
               "z_cm_min": float(Z[inb].min()), "phi_floor": np.nan, "bed_lower_edge": np.nan}
        sel = (P["t0"] >= t0 - 1e-9) & (P["t0"] + P["dur"] <= t1 + 1e-9)
        if sel.any():
            ns = P["ns"][sel].sum()
            phi = P["vol"][sel].sum(0) / (l * l * P["dz"] * ns)
            near = (zc > 0) & (zc < d)
            row["phi_floor"] = float(phi[near].mean())
            dense = np.where((zc > 0) & (phi >= 0.3))[0]
            row["bed_lower_edge"] = float(zc[dense[0]]) if len(dense) else np.nan
        rows.append(row)
    return rows


def run_engine(sim, rj, work, tag):
    fn = os.path.join(work, tag + ".json")
    out = os.path.join(work, tag + ".h5")
    with open(fn, "w") as f:
        json.dump(rj, f)
    res = subprocess.run(["nice", "-n", "10", sim, "--params", fn, "--out", out, "--quiet"],
                         capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError("simulate failed on %s: %s" % (fn, res.stderr.strip()[-500:]))
    return json.loads(res.stdout.strip().splitlines()[-1]), out


def engine_json(r, path):
    rj = json.loads(json.dumps(r["run"]))
    if "start" in rj and "profile" in rj["start"]:
        prof = os.path.join(os.path.dirname(os.path.abspath(path)), rj["start"]["profile"])
        if not os.path.isfile(prof):
            raise BadInput("%s: start.profile %s not found beside the run" % (path, prof))
        rj["start"]["profile"] = prof
    return rj


def check_same(out, W_ref, what):
    with h5py.File(out, "r") as g:
        W = g["observables/floor_work/value"][:]
    n = min(len(W), len(W_ref))
    dev = float(np.abs(W[:n] - W_ref[:n]).max())
    if dev != 0.0:
        raise RuntimeError("%s does not reproduce the stored floor_work (max deviation %g): "
                           "the engine differs from the run's" % (what, dev))


def counts_per_block(r, path, sim, work, block):
    base = engine_json(r, path)
    run = base["run"]
    t_eq, t_end = float(run["t_eq"]), float(r["t_end"])
    tick = float(run.get("dt_tick", 1.0))
    W_ref = r["obs"]["floor_work"]
    edges = [(b + 1) * block for b in range(int(round(t_end / block)))]
    cum = []
    for T in edges:
        if abs(T / tick - round(T / tick)) > 1e-9:
            raise BadInput("block edge %g is not a multiple of run.dt_tick = %g" % (T, tick))
        rj = json.loads(json.dumps(base))
        if T > t_eq + 1e-9:
            rj["run"]["t_meas"] = round(T - t_eq, 9)
        else:
            seg = block
            rj["run"]["t_eq"] = round(T - seg, 9)
            rj["run"]["t_meas"] = seg
        s, out = run_engine(sim, rj, work, "cut")
        check_same(out, W_ref, "repetition ending at t = %g" % T)
        cum.append((s["collisions_floor"], s["collisions_pair"]))
        sys.stderr.write("  %s: t = %g floor %d pair %d\n" % (run_tag(path), T, cum[-1][0], cum[-1][1]))
    if cum[-1][0] != int(r["events_floor"]) or cum[-1][1] != int(r["events_pair"]):
        raise RuntimeError("full repetition gives %d/%d floor/pair collisions, the stored run %d/%d"
                           % (cum[-1][0], cum[-1][1], int(r["events_floor"]), int(r["events_pair"])))
    c = np.array([(0, 0)] + cum)
    return np.diff(c[:, 0]), np.diff(c[:, 1])


def riding_episodes(r, path, sim, work, snap_dt, gap_tol, vrel_tol, min_samples):
    rj = engine_json(r, path)
    rj["run"]["dt_snap"] = snap_dt
    s, out = run_engine(sim, rj, work, "dense")
    check_same(out, r["obs"]["floor_work"], "dense-snapshot repetition")
    fl = r["run"]["system"]["floor"]
    if fl.get("kind") == "thermal":
        raise BadInput(path + ": system.floor.kind: thermal: a thermal floor re-emits every "
                       "particle it touches, so none rides it (riding needs a vibrating floor)")
    A, w, ph = float(fl["A"]), float(fl["omega"]), float(fl.get("phase", 0.0))
    d = float(r["d"])
    ub = A * w
    eps = []
    with h5py.File(out, "r") as g:
        t = g["particles/all/position/time"][:]
        Pz = g["particles/all/position/value"]
        Vz = g["particles/all/velocity/value"]
        T, N = Pz.shape[0], Pz.shape[1]
        touching = np.zeros((T, N), bool)
        gap = np.empty((T, N))
        step = 2000
        for i in range(0, T, step):
            tt = t[i:i + step, None]
            zw = A * np.sin(w * tt + ph)
            vw = A * w * np.cos(w * tt + ph)
            h = Pz[i:i + step, :, 2] - 0.5 * d - zw
            vr = Vz[i:i + step, :, 2] - vw
            gap[i:i + step] = h / d
            touching[i:i + step] = (h < gap_tol * d) & (np.abs(vr) < vrel_tol * ub)
    os.remove(out)
    for j in range(N):
        x = np.r_[False, touching[:, j], False].astype(int)
        dd = np.diff(x)
        st, en = np.where(dd == 1)[0], np.where(dd == -1)[0]
        for a, b in zip(st, en):
            if b - a >= min_samples:
                eps.append({"particle": j, "t_start": float(t[a]), "t_end": float(t[b - 1]),
                            "samples": int(b - a), "min_gap_over_d": float(gap[a:b, j].min())})
    eps.sort(key=lambda e: e["t_start"])
    return eps


def robust(x):
    x = np.asarray(x, float)
    med = float(np.median(x))
    mad = float(np.median(np.abs(x - med))) * 1.4826
    return med, mad


def write_csv(fn, header, rows):
    with open(fn + ".tmp", "w") as f:
        f.write("# " + ",".join(header) + "\n")
        for row in rows:
            f.write(",".join(("%.10g" % v) if isinstance(v, float) else str(v) for v in row) + "\n")
    os.replace(fn + ".tmp", fn)


def analyse(path, args):
    r = read_run(path)
    rows = stored_blocks(r, args.block)
    tag = run_tag(path)
    summ = {"file": path, "tag": tag, "seed": int(r["seed"]), "N": int(r["N"]), "d": float(r["d"]),
            "code_version": r.get("code_version", ""), "events_floor": int(r["events_floor"]),
            "events_pair": int(r["events_pair"]), "events_elastic_tc": int(r.get("events_elastic_tc", -1)),
            "t_end": float(r["t_end"]), "block": args.block, "n_blocks": len(rows)}
    fw = np.array([x["floor_work"] for x in rows])
    hits = np.array([x["intervals_with_floor_hits"] for x in rows])
    summ["floor_work_total"] = float(fw.sum())
    summ["floor_work_block_mean"] = float(fw.mean())
    summ["floor_work_block_std"] = float(fw.std(ddof=1))
    summ["floor_work_rel_std_total"] = float(fw.std(ddof=1) * np.sqrt(len(fw)) / fw.sum())
    summ["floor_work_lag1_autocorr"] = float(np.corrcoef(fw[:-1], fw[1:])[0, 1])
    summ["intervals_with_floor_hits_total"] = int(hits.sum())
    summ["intervals_with_floor_hits_rel_std_total"] = float(hits.std(ddof=1) * np.sqrt(len(hits)) / hits.sum())
    meas = [x for x in rows if not np.isnan(x["phi_floor"])]
    summ["phi_floor_mean"] = float(np.mean([x["phi_floor"] for x in meas])) if meas else None
    summ["bed_lower_edge_mean"] = float(np.nanmean([x["bed_lower_edge"] for x in meas])) if meas else None
    zc = r["obs"]["z_cm"][r["obs"]["time"] >= float(r["t_eq"]) - 1e-9]
    summ["z_cm_mean_window"] = float(zc.mean())
    summ["z_cm_min_window"] = float(zc.min())
    header = ["t0 [time]", "t1 [time]", "floor_work [m_1 g d_1]", "dissipated [m_1 g d_1]",
              "intervals_with_floor_hits [1]", "z_cm_mean [d_1]", "z_cm_min [d_1]",
              "phi_floor (0<=z<d) [1]", "bed_lower_edge (phi>=0.3) [d_1]"]
    keys = ["t0", "t1", "floor_work", "dissipated", "intervals_with_floor_hits", "z_cm_mean",
            "z_cm_min", "phi_floor", "bed_lower_edge"]
    if args.simulate:
        work = args.work or tempfile.mkdtemp(prefix="floor_collisions_")
        os.makedirs(work, exist_ok=True)
        try:
            nf, npair = counts_per_block(r, path, args.simulate, work, args.block)
            eps = riding_episodes(r, path, args.simulate, work, args.snap_dt, args.gap, args.vrel,
                                  args.min_samples)
        finally:
            if not args.work:
                shutil.rmtree(work, ignore_errors=True)
        for x, a, b in zip(rows, nf, npair):
            x["floor_collisions"] = int(a)
            x["pair_collisions"] = int(b)
            inb = [e for e in eps if x["t0"] <= e["t_start"] < x["t1"]]
            x["riding_episodes"] = len(inb)
            x["riding_time"] = float(sum(e["samples"] * args.snap_dt for e in inb))
        header += ["floor_collisions [1]", "pair_collisions [1]", "riding_episodes [1]", "riding_time [time]"]
        keys += ["floor_collisions", "pair_collisions", "riding_episodes", "riding_time"]
        med, sig = robust(nf)
        out = [(x["t0"], x["floor_collisions"]) for x in rows if x["floor_collisions"] > med + 6 * sig]
        normal = np.array([c for c in nf if c <= med + 6 * sig], float)
        summ.update({
            "floor_collisions_block_median": med, "floor_collisions_block_robust_std": sig,
            "floor_collisions_block_mean_without_outliers": float(normal.mean()),
            "floor_collisions_block_std_without_outliers": float(normal.std(ddof=1)),
            "floor_collisions_lag1_autocorr_without_outliers":
                float(np.corrcoef(normal[:-1], normal[1:])[0, 1]),
            "floor_collisions_expected_std_total": float(normal.std(ddof=1) * np.sqrt(len(nf))),
            "outlier_blocks": [{"t0": a, "floor_collisions": int(b), "excess": float(b - med)} for a, b in out],
            "excess_in_outlier_blocks": float(sum(b - med for a, b in out)),
            "pair_collisions_block_std": float(np.std(npair, ddof=1)),
            "riding_episodes": len(eps),
            "riding_episodes_sticking": int(sum(e["min_gap_over_d"] < 1e-6 for e in eps)),
            "snap_dt": args.snap_dt,
        })
        if args.csv_dir:
            write_csv(os.path.join(args.csv_dir, tag + "_riding.csv"),
                      ["particle [1]", "t_start [time]", "t_end [time]", "samples [1]", "min_gap [d]"],
                      [(e["particle"], e["t_start"], e["t_end"], e["samples"], e["min_gap_over_d"]) for e in eps])
        summ["riding_list"] = [e for e in eps if e["min_gap_over_d"] < 1e-6 or e["samples"] >= 5]
    if args.csv_dir:
        write_csv(os.path.join(args.csv_dir, tag + "_floor.csv"), header,
                  [[x[k] for k in keys] for x in rows])
    return summ


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("runs", nargs="+", help="RUN.h5 files (leidenfrost scene)")
    ap.add_argument("--block", type=float, default=5.0, help="block length [time] (default 5)")
    ap.add_argument("--csv-dir", help="folder for the CSV tables (created)")
    ap.add_argument("--simulate", help="the simulate binary that wrote the runs: count collisions per block")
    ap.add_argument("--snap-dt", type=float, default=0.01, help="snapshot interval of the riding search")
    ap.add_argument("--gap", type=float, default=1e-3, help="riding: gap to the floor below GAP d")
    ap.add_argument("--vrel", type=float, default=0.1, help="riding: |v_z - v_floor| below VREL A omega")
    ap.add_argument("--min-samples", type=int, default=3, help="riding: consecutive snapshots")
    ap.add_argument("--work", help="folder for the repetitions (kept; default: a removed temporary one)")
    args = ap.parse_args()
    if args.block <= 0 or args.snap_dt <= 0 or args.gap <= 0 or args.vrel <= 0 or args.min_samples < 1:
        sys.stderr.write("floor_collisions.py: --block, --snap-dt, --gap, --vrel must be > 0, --min-samples >= 1\n")
        return 2
    if args.simulate and not os.access(args.simulate, os.X_OK):
        sys.stderr.write("floor_collisions.py: --simulate %s is not an executable\n" % args.simulate)
        return 2
    if args.csv_dir:
        os.makedirs(args.csv_dir, exist_ok=True)
    res = []
    try:
        for p in args.runs:
            s = analyse(p, args)
            res.append(s)
            sys.stderr.write(json.dumps({k: v for k, v in s.items() if k != "riding_list"}) + "\n")
    except BadInput as e:
        sys.stderr.write("floor_collisions.py: %s\n" % e)
        return 2
    except RuntimeError as e:
        sys.stderr.write("floor_collisions.py: %s\n" % e)
        return 1
    print(json.dumps(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
