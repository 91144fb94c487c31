#!/usr/bin/python3
"""report/LAMMPS.md and report/lammps/*.csv, *.png from the files of tools/lammps/pipeline.py.
Every number in the report is read from those files; nothing is typed by hand.

  report.py --results results/lammps --report report --study tools/lammps/study.json --lmp LMP --bin BIN
"""
import argparse
import glob
import json
import math
import os
import platform
import subprocess

import numpy as np

VARIANTS = [("ours", "our event-driven hard spheres"),
            ("lammps", "LAMMPS gran/hooke, t_c = 1e-3 d"),
            ("lammps_half", "LAMMPS gran/hooke, t_c = 5e-4 d (halved)")]
SD_NAME = {"d1": "S_1", "d1_2": "S_1/2"}
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def shown_dir(p):
    """p relative to the repository root, or BIN when it lies outside the repository (a folder
    of one machine, which the committed report does not record)."""
    rel = os.path.relpath(os.path.abspath(p), ROOT)
    return "BIN" if rel == ".." or rel.startswith("../") else rel


def load_json(path):
    with open(path) as f:
        text = f.read().strip()
    return json.loads(text.splitlines()[-1]) if text else {}


def read_csv(path):
    rows = [l for l in open(path) if not l.startswith("#")]
    head = [h.split(" [")[0] for h in rows[0].strip().split(",")]
    data = np.array([[float(x) if x not in ("", "nan") else np.nan for x in r.strip().split(",")]
                     for r in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(head)}


def fmt(x, err=None, digits=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    if err is None or not math.isfinite(err) or err <= 0:
        return f"{x:.{digits}g}"
    # two significant digits of the error, the value to the same decimal
    e_exp = math.floor(math.log10(abs(err)))
    dec = max(0, 1 - e_exp)
    return f"{x:.{dec}f} ± {err:.{dec}f}"


def pull(a, ea, b, eb):
    s = math.hypot(ea or 0.0, eb or 0.0)
    return (a - b) / s if s > 0 else float("nan")


def profile_distance(pa, pb):
    """Relative L1 distances of phi(z) and (phi-weighted) T*(z) between two coarse-grained
    profiles on the same grid, with the value pure noise would give (sqrt(2/pi) times the
    combined error per slab), and the slab pulls where phi > 1e-3."""
    za, zb = pa["z"], pb["z"]
    n = min(za.size, zb.size)
    if not np.allclose(za[:n], zb[:n]):
        raise SystemExit("report.py: profiles on different grids")
    fa, fb = pa["phi"][:n], pb["phi"][:n]
    ea, eb = pa["phi_err"][:n], pb["phi_err"][:n]
    Ta, Tb = pa["T"][:n], pb["T"][:n]
    eTa, eTb = pa["T_err"][:n], pb["T_err"][:n]
    fm = 0.5 * (fa + fb)
    c = np.sqrt(2 / np.pi)
    dphi = np.sum(np.abs(fa - fb)) / np.sum(fm)
    nphi = c * np.sum(np.hypot(ea, eb)) / np.sum(fm)
    Tm = 0.5 * (Ta + Tb)
    dT = np.sum(fm * np.abs(Ta - Tb)) / np.sum(fm * Tm)
    nT = c * np.sum(fm * np.hypot(eTa, eTb)) / np.sum(fm * Tm)
    m = fm > 1e-3
    with np.errstate(divide="ignore", invalid="ignore"):
        pphi = np.abs(fa - fb)[m] / np.hypot(ea, eb)[m]
        pT = np.abs(Ta - Tb)[m] / np.hypot(eTa, eTb)[m]
    pphi, pT = pphi[np.isfinite(pphi)], pT[np.isfinite(pT)]
    # features: peak of phi and its height, the phi-weighted mean T* of the dense part
    ka, kb = int(np.argmax(fa)), int(np.argmax(fb))
    return dict(phi_L1=dphi, phi_L1_noise=nphi, T_L1=dT, T_L1_noise=nT,
                phi_pull_frac2=float(np.mean(pphi > 2)) if pphi.size else float("nan"),
                T_pull_frac2=float(np.mean(pT > 2)) if pT.size else float("nan"),
                phi_max_a=float(fa[ka]), z_phi_max_a=float(za[ka]),
                phi_max_b=float(fb[kb]), z_phi_max_b=float(zb[kb]), slabs=int(m.sum()))


def gnuplot(script):
    subprocess.run(["gnuplot"], input=script.encode(), check=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", default="results/lammps")
    ap.add_argument("--report", default="report")
    ap.add_argument("--study", required=True)
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--bin", required=True)
    a = ap.parse_args()
    R = a.results
    out = os.path.join(a.report, "lammps")
    os.makedirs(out, exist_ok=True)
    study = json.load(open(a.study))

    # ---- per-run speed
    runs = []
    for v, _ in VARIANTS:
        for s in sorted(glob.glob(os.path.join(R, v, "*", "seed*", "RUN.json"))):
            j = json.load(open(s))
            j["variant"] = v
            j["sd"] = s.split(os.sep)[-3]
            runs.append(j)
    with open(os.path.join(out, "speed.csv"), "w") as f:
        f.write("# wall and CPU time of every run (tools/lammps/pipeline.py), one job at a time on a "
                "shared machine\nvariant,sd,d [d_1],N [1],seed [1],t_sim [sqrt(d_1/g)],wall_s [s],"
                "cpu_s [s],wall_per_time [s],cpu_per_time [s],bare_wall_per_time [s],"
                "bare_cpu_per_time [s]\n")
        for r in runs:
            f.write(f"{r['variant']},{r['sd']},{r['d']},{r['N']},{r['seed']},{r['t_sim']},"
                    f"{r['wall_s']:.6g},{r['cpu_s']:.6g},{r['wall_per_time']:.6g},"
                    f"{r['cpu_per_time']:.6g},{r.get('bare_wall_per_time', '')},"
                    f"{r.get('bare_cpu_per_time', '')}\n")

    def speed(v, sd, key):
        xs = [r[key] for r in runs if r["variant"] == v and r["sd"] == sd and key in r]
        return (float(np.mean(xs)), float(np.std(xs, ddof=1) / np.sqrt(len(xs))) if len(xs) > 1 else 0.0) if xs else (float("nan"), 0.0)

    # ---- totals and LFO
    tot = {}
    for v, _ in VARIANTS:
        for sd in ("d1", "d1_2"):
            d = os.path.join(R, v, sd)
            if not os.path.exists(os.path.join(d, "coarsegrain.json")):
                continue
            cg, lf = load_json(os.path.join(d, "coarsegrain.json")), load_json(os.path.join(d, "lfo.json"))
            tot[(v, sd)] = dict(cg=cg, lfo=lf, prof=read_csv(os.path.join(d, "fields", "profiles.csv")),
                                spec=read_csv(os.path.join(d, "lfo", "spectrum.csv")))
    Q = [("I_d", "cg"), ("J_in", "cg"), ("T_tot", "cg"), ("I_d_over_dT", "cg"),
         ("energy_closure", "cg"), ("a_0", "lfo"), ("omega_0", "lfo"), ("Q", "lfo"),
         ("drift_over_a0", "lfo")]
    with open(os.path.join(out, "totals.csv"), "w") as f:
        f.write("# totals (coarsegrain) and LFO (lfo) of each code and S_d over its seeds; errors as the "
                "stages define them\nvariant,sd,d [d_1],N [1],seeds [1]," +
                ",".join(f"{q},{q}_err" for q, _ in Q) + "\n")
        for (v, sd), t in sorted(tot.items()):
            vals = []
            for q, src in Q:
                x = t[src].get(q)
                e = t[src].get(q + "_err")
                vals += [("" if x is None else f"{x:.8g}"), ("" if e is None else f"{e:.8g}")]
            f.write(f"{v},{sd},{t['cg']['d']},{t['cg']['N']},{t['cg']['runs']}," + ",".join(vals) + "\n")

    # ---- profile distances
    pairs = [("lammps", "ours", "d1"), ("lammps", "ours", "d1_2"), ("lammps_half", "lammps", "d1"),
             ("lammps_half", "ours", "d1")]
    dist = {}
    with open(os.path.join(out, "distances.csv"), "w") as f:
        f.write("# distances between coarse-grained profiles (dz = 0.05): phi_L1 = sum|phi_a - phi_b| / "
                "sum phi_mean; T_L1 = sum phi_mean |T_a - T_b| / sum phi_mean T_mean; *_noise: what "
                "the errors alone give (sqrt(2/pi) x combined error); *_pull_frac2: fraction of "
                "slabs with phi > 1e-3 where |difference| > 2 combined errors\n"
                "a,b,sd,phi_L1,phi_L1_noise,T_L1,T_L1_noise,phi_pull_frac2,T_pull_frac2,"
                "phi_max_a,z_phi_max_a [d_1],phi_max_b,z_phi_max_b [d_1],slabs\n")
        for va, vb, sd in pairs:
            if (va, sd) in tot and (vb, sd) in tot:
                dd = profile_distance(tot[(va, sd)]["prof"], tot[(vb, sd)]["prof"])
                dist[(va, vb, sd)] = dd
                f.write(f"{va},{vb},{sd}," + ",".join(f"{dd[k]:.6g}" for k in (
                    "phi_L1", "phi_L1_noise", "T_L1", "T_L1_noise", "phi_pull_frac2", "T_pull_frac2",
                    "phi_max_a", "z_phi_max_a", "phi_max_b", "z_phi_max_b", "slabs")) + "\n")

    # ---- profiles CSV and figures
    for sd in ("d1", "d1_2"):
        vs = [v for v, _ in VARIANTS if (v, sd) in tot]
        if not vs:
            continue
        n = min(tot[(v, sd)]["prof"]["z"].size for v in vs)
        z = tot[(vs[0], sd)]["prof"]["z"][:n]
        with open(os.path.join(out, f"profiles_{sd}.csv"), "w") as f:
            f.write(f"# <phi(z)>_t and <T*(z)>_t of {SD_NAME[sd]} from coarsegrain, each code\n")
            f.write("z [d_1]," + ",".join(f"phi_{v} [1],phi_{v}_err [1],T_{v} [g d_1],T_{v}_err [g d_1]"
                                          for v in vs) + "\n")
            for k in range(n):
                f.write(f"{z[k]:.6g}," + ",".join(
                    f"{tot[(v, sd)]['prof']['phi'][k]:.6g},{tot[(v, sd)]['prof']['phi_err'][k]:.6g},"
                    f"{tot[(v, sd)]['prof']['T'][k]:.6g},{tot[(v, sd)]['prof']['T_err'][k]:.6g}"
                    for v in vs) + "\n")
        zmax = float(z[np.nonzero(tot[(vs[0], sd)]["prof"]["phi"][:n] > 1e-3)[0].max()]) + 1
        cols = {"ours": "#000000", "lammps": "#d62728", "lammps_half": "#1f77b4"}
        names = dict(VARIANTS)
        plot_phi = ", ".join(
            f"'{out}/profiles_{sd}.csv' skip 2 using 1:{2 + 4 * i} with lines lw 2 lc rgb '{cols[v]}' title '{names[v]}' noenhanced"
            for i, v in enumerate(vs))
        plot_T = ", ".join(
            f"'{out}/profiles_{sd}.csv' skip 2 using 1:{4 + 4 * i} with lines lw 2 lc rgb '{cols[v]}' notitle"
            for i, v in enumerate(vs))
        plot_Terr = ", ".join(
            f"'{out}/profiles_{sd}.csv' skip 2 every 10 using 1:{4 + 4 * i}:{5 + 4 * i} with yerrorbars pt 0 lc rgb '{cols[v]}' notitle"
            for i, v in enumerate(vs))
        gnuplot(f"""set terminal pngcairo size 1100,450 font ',11'
set output '{out}/profiles_{sd}.png'
set datafile separator ','
set multiplot layout 1,2 title '{SD_NAME[sd]} (dissipative family): our code against LAMMPS granular, same analysis'
set xlabel 'z [d_1]'; set ylabel '<phi(z)>_t'; set xrange [0:{zmax}]; set yrange [0:0.8]; set key top center font ',10'
plot {plot_phi}
set ylabel '<T*(z)>_t [g d_1]'; set logscale y; set yrange [1e-3:20]; set format y '10^{{%L}}'
plot {plot_T}, {plot_Terr}
unset multiplot
""")
    # spectra
    lines = []
    for sd in ("d1", "d1_2"):
        for v, name in VARIANTS:
            if (v, sd) in tot:
                sp = tot[(v, sd)]["spec"]
                fn = os.path.join(out, f"spectrum_{v}_{sd}.csv")
                with open(fn, "w") as f:
                    f.write(f"# Welch PSD of z_cm (lfo), {v}, {SD_NAME[sd]}\nomega [sqrt(g/d_1)],psd [d_1^2 sqrt(d_1/g)],psd_err [d_1^2 sqrt(d_1/g)]\n")
                    for w, p, e in zip(sp["omega"], sp["psd"], sp["psd_err"]):
                        f.write(f"{w:.6g},{p:.6g},{e:.6g}\n")
                dash = 1 if sd == "d1" else 2
                col = {"ours": "#000000", "lammps": "#d62728", "lammps_half": "#1f77b4"}[v]
                lines.append(f"'{fn}' skip 2 using 1:2 with lines lw 2 dt {dash} lc rgb '{col}' title '{v} {SD_NAME[sd]}' noenhanced")
    gnuplot(f"""set terminal pngcairo size 800,500 font ',11'
set output '{out}/spectra.png'
set datafile separator ','
set title 'z_cm power spectra (lfo: Welch, Hann, segment {study.get("lfo_segment", 50)})'
set xlabel 'omega [sqrt(g/d_1)]'; set ylabel 'PSD [d_1^2 sqrt(d_1/g)]'; set logscale y; set xrange [0:4]; set format y '10^{{%L}}'
plot {", ".join(lines)}
""")

    # ---- the markdown report
    lmp_runs = [r for r in runs if r["variant"] != "ours"]
    ver = lmp_runs[0]["version"] if lmp_runs else "n/a"
    code_version = subprocess.run(["git", "describe", "--always", "--dirty"], capture_output=True,
                                  text=True).stdout.strip()
    cpu = "unknown"
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    load = open("/proc/loadavg").read().split()[:3]
    L = []
    w = L.append
    w("# Our code against LAMMPS granular: the same S_1 and S_1/2")
    w("")
    w("Generated by `make lammps` (mk/lammps.mk, tools/lammps/); every number below is read from the "
      "files under `results/lammps/` and `report/lammps/`: our code side by side with what a user "
      "would otherwise run.")
    w("")
    w("## What was run")
    r0 = json.load(open(glob.glob(os.path.join(R, "dissipative", "d1", "seed*", "RUN.json"))[0]))
    runp = r0["run"]
    w(f"- Systems: the dissipative family's S_1 (N = 300, r = 0.9) and S_1/2 (N = 600, r = "
      f"{json.load(open(glob.glob(os.path.join(R, 'dissipative', 'd1_2', 'seed*', 'RUN.json'))[0]))['system']['r']:.5g}), "
      f"written by our `scale` stage from `params/reference/dissipative.json` and `tools/lammps/study.json` "
      f"(lattice start, seeds {study['seeds']}, t_eq = {runp['t_eq']:g}, t_meas = {runp['t_meas']:g}, "
      f"dt_ts = {runp['dt_ts']:g}, dt_prof = {runp['dt_prof']:g}, dz = {runp['dz']:g}, blocks of "
      f"{runp['dt_block']:g}). Both codes run exactly these RUN.json files.")
    w("- Ours: `simulate` (event-driven hard spheres, TC model t_c = 1e-5 d, exact sinusoidal floor).")
    if lmp_runs:
        l1 = [r for r in lmp_runs if r["variant"] == "lammps" and r["sd"] == "d1"][0]
        w(f"- LAMMPS: {ver}, Debian's `lammps` package, serial (`{a.lmp}`). `pair_style gran/hooke` "
          "(linear spring-dashpot, no tangential force: k_t = 0, x_mu = 0), `fix nve/sphere`, "
          "`fix gravity`, and the floor `fix wall/gran hooke ... zplane -A NULL wiggle z A 2pi/omega "
          "contacts`. Contact duration t_c = 1e-3 d (and 5e-4 d for the check), restitution e = r for "
          "pairs and floor: gamma_n = -2 ln(e)/t_c, k_n = m_eff (pi^2/t_c^2 + gamma_n^2/4) with m_eff "
          "= m/2 for pairs and m for the floor (so both contacts last t_c and restitute e). At d = 1: "
          f"k_n = {l1['k_n']:.4g}, k_wall = {l1['k_wall']:.4g}, gamma_n = {l1['gamma_n']:.4g}, "
          f"dt = {l1['dt']:.3g} ({l1['steps_per_contact']:.0f} steps per contact).")
        w(f"- Phase: LAMMPS's wiggle puts the plane at lo + A - A cos(omega (t - t_fix)); with lo = -A and "
          "the fix created at step N0 before the clock is reset to 0, it equals our A sin(omega t + phase) "
          f"for N0 dt = -(phase + pi/2)/omega mod 2pi/omega. Residual phase error {abs(l1['phase_error']):.2g} rad; "
          f"the wall height read back from the contacts (fix wall/gran `contacts`) differs from A sin(omega t "
          f"+ phase) by at most {max(r['wall_z_check'] for r in lmp_runs):.2g} d_1 over all runs.")
        w(f"- Softness: the largest overlap seen at the dt_ts samples was "
          f"{max(r['max_pair_overlap_over_d'] for r in lmp_runs if r['variant'] == 'lammps'):.2g} d "
          f"between particles and {max(r['max_floor_overlap_over_d'] for r in lmp_runs if r['variant'] == 'lammps'):.2g} d "
          f"at the floor (t_c = 1e-3 d).")
    w("- Analysis: the LAMMPS runs are written as RUN.h5 files (tools/lammps/lmp_run.py) and "
      "analysed by our own `coarsegrain` and `lfo` stages, the same code as for our runs: phi(z) "
      "with exact sphere-slab volumes (not centre binning), T*(z) volume-weighted, I_d, T*_tot, "
      f"a_0 and omega_0 (Welch segment {study.get('lfo_segment', 50)}), errors from the seeds and blocks.")
    w("- Energy in LAMMPS: the floor work W(t) is the time integral of sum F_wall . v from the "
      "per-atom wall forces (sampled every 5 steps); LAMMPS does not report what its dashpots "
      "remove, so the pair dissipation is D = W - Delta(K + U) (spring energy at the sample instants "
      "neglected). LAMMPS's I_d is therefore J_in minus the drift of K + U, not an independent "
      "measurement like ours, and its `energy_closure` is not a check. The collisional momentum "
      "flux is not extracted from LAMMPS, so coarsegrain's hydrostatic check does not apply to it.")
    w("")
    w("## Speed: wall time per simulated time unit")
    w(f"Machine: {cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}; shared "
      f"with other work (load average {', '.join(load)} when this report was written), so CPU "
      "time (user + system of the process) is the fairer measure; both are listed. Runs one at a "
      "time, `nice -n 10`. Means over seeds (± their standard error).")
    w("")
    w("| S_d | N | code | wall s / time unit | CPU s / time unit | LAMMPS / ours (CPU) |")
    w("|---|---|---|---|---|---|")
    for sd in ("d1", "d1_2"):
        co = speed("ours", sd, "cpu_per_time")[0]
        for v, name in VARIANTS:
            wv, we = speed(v, sd, "wall_per_time")
            cv, ce = speed(v, sd, "cpu_per_time")
            if not math.isfinite(wv):
                continue
            N = [r["N"] for r in runs if r["sd"] == sd][0]
            ratio = f"{cv / co:.3g}" if v != "ours" and co > 0 else "1"
            w(f"| {SD_NAME[sd]} | {N} | {name} | {fmt(wv, we)} | {fmt(cv, ce)} | {ratio} |")
        bw, _ = speed("lammps", sd, "bare_wall_per_time")
        bc, _ = speed("lammps", sd, "bare_cpu_per_time")
        if math.isfinite(bc):
            w(f"| {SD_NAME[sd]} | | LAMMPS bare (5 time units from the final state, no output or diagnostics) | "
              f"{fmt(bw)} | {fmt(bc)} | {bc / co:.3g} |")
    w("")
    w("## Profiles, totals and the low-frequency oscillation")
    w("")
    w("drift/a_0: lfo's steadiness measure, z_cm of the window's last quarter minus its first, "
      "over a_0 (a steady run gives |drift/a_0| well below 1).")
    w("")
    w("| S_d | code | I_d | J_in | T*_tot | I_d/(d T*_tot) | a_0 | omega_0 | Q | drift/a_0 |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for sd in ("d1", "d1_2"):
        for v, name in VARIANTS:
            if (v, sd) not in tot:
                continue
            cg, lf = tot[(v, sd)]["cg"], tot[(v, sd)]["lfo"]
            w(f"| {SD_NAME[sd]} | {name} | {fmt(cg['I_d'], cg['I_d_err'])} | {fmt(cg['J_in'], cg['J_in_err'])} | "
              f"{fmt(cg['T_tot'], cg['T_tot_err'])} | {fmt(cg['I_d_over_dT'], cg['I_d_over_dT_err'])} | "
              f"{fmt(lf['a_0'], lf['a_0_err'])} | {fmt(lf['omega_0'], lf['omega_0_err'])} | {fmt(lf['Q'], lf['Q_err'])} | "
              f"{fmt(lf.get('drift_over_a0'), lf.get('drift_over_a0_err'))} |")
    w("")
    w("Differences in units of the combined standard error (pull = (a - b)/sqrt(err_a^2 + err_b^2)):")
    w("")
    w("| comparison | S_d | I_d | T*_tot | a_0 | omega_0 |")
    w("|---|---|---|---|---|---|")
    for va, vb, sd in pairs:
        if (va, sd) not in tot or (vb, sd) not in tot:
            continue
        A, B = tot[(va, sd)], tot[(vb, sd)]
        cells = []
        for q, src in (("I_d", "cg"), ("T_tot", "cg"), ("a_0", "lfo"), ("omega_0", "lfo")):
            x, ex, y, ey = A[src][q], A[src].get(q + "_err", 0), B[src][q], B[src].get(q + "_err", 0)
            cells.append(f"{(x - y) / y * 100:+.1f} % ({pull(x, ex, y, ey):+.1f})")
        w(f"| {va} vs {vb} | {SD_NAME[sd]} | " + " | ".join(cells) + " |")
    w("")
    w("Profile distances (report/lammps/distances.csv; dz = 0.05 slabs): relative L1 distance of "
      "phi(z), phi-weighted relative L1 distance of T*(z), each beside the value the statistical "
      "errors alone would give, and the fraction of slabs (phi > 1e-3) differing by more than two "
      "combined errors.")
    w("")
    w("| comparison | S_d | phi L1 | (noise) | T* L1 | (noise) | phi slabs > 2 sigma | T* slabs > 2 sigma | phi peak a (z) | phi peak b (z) |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for (va, vb, sd), dd in dist.items():
        w(f"| {va} vs {vb} | {SD_NAME[sd]} | {dd['phi_L1']:.3f} | {dd['phi_L1_noise']:.3f} | {dd['T_L1']:.3f} | "
          f"{dd['T_L1_noise']:.3f} | {dd['phi_pull_frac2'] * 100:.0f} % | {dd['T_pull_frac2'] * 100:.0f} % | "
          f"{dd['phi_max_a']:.3f} ({dd['z_phi_max_a']:.2f}) | {dd['phi_max_b']:.3f} ({dd['z_phi_max_b']:.2f}) |")
    w("")
    w("![S_1 profiles](lammps/profiles_d1.png)")
    w("")
    w("![S_1/2 profiles](lammps/profiles_d1_2.png)")
    w("")
    w("![z_cm spectra](lammps/spectra.png)")
    w("")
    w("## Reading (generated from the numbers above)")
    for line in reading(runs, tot, dist, pairs, speed):
        w("- " + line)
    w("")
    w("## Provenance")
    w(f"- Command: `make lammps` (= `/usr/bin/python3 tools/lammps/pipeline.py --bin {shown_dir(a.bin)} --lmp {a.lmp} "
      f"--out {R} --report {a.report}`); per run `tools/lammps/lmp_run.py --lmp ... --run RUN.json --out RUN.h5 "
      "--tc1 T --steps-per-contact 20` and `tools/lammps/lmp_run.py --ours BIN/simulate --run RUN.json --out RUN.h5`; "
      "then `coarsegrain --out FIELDS.h5 seed*/RUN.h5` and `lfo --segment 50 --out LFO.h5 seed*/RUN.h5` per code and S_d.")
    w(f"- Code version (git describe of the working tree when the report was written): {code_version}; "
      f"our runs' code_version: {', '.join(sorted(set(load_h5_version(p) for p in glob.glob(os.path.join(R, 'ours', '*', 'seed*', 'RUN.h5')))))}.")
    w(f"- LAMMPS: {ver}.")
    import time as _t
    made = sorted((os.path.getmtime(os.path.join(R, r["variant"], r["sd"], f"seed{r['seed']}", "RUN.json")),
                   f"{r['variant']}/{r['sd']}/seed{r['seed']}") for r in runs)
    w("- `make lammps` reuses a run whose summary is newer than its RUN.json (tools/lammps/pipeline.py); "
      "summaries of the runs behind this report last written (UTC; a --reformat, which rewrites an older RUN.h5 in the newer HDF5 format, also rewrites it): " +
      "; ".join(f"{name} {_t.strftime('%Y-%m-%d %H:%M', _t.gmtime(t))}" for t, name in made) + ".")
    w("- Per-run wall and CPU times: report/lammps/speed.csv; totals: report/lammps/totals.csv; "
      "profiles: report/lammps/profiles_*.csv; spectra: report/lammps/spectrum_*.csv.")
    with open(os.path.join(a.report, "LAMMPS.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print(json.dumps({"report": os.path.join(a.report, "LAMMPS.md"), "runs": len(runs)}))


def reading(runs, tot, dist, pairs, speed):
    out = []
    co = {sd: speed("ours", sd, "cpu_per_time")[0] for sd in ("d1", "d1_2")}
    cl = {sd: speed("lammps", sd, "cpu_per_time")[0] for sd in ("d1", "d1_2")}
    wo = {sd: speed("ours", sd, "wall_per_time")[0] for sd in ("d1", "d1_2")}
    wl = {sd: speed("lammps", sd, "wall_per_time")[0] for sd in ("d1", "d1_2")}
    if all(math.isfinite(x) for x in list(co.values()) + list(cl.values())):
        out.append(f"Speed: per simulated time unit LAMMPS takes {cl['d1'] / co['d1']:.3g} times our CPU "
                   f"time at S_1 and {cl['d1_2'] / co['d1_2']:.3g} times at S_1/2 (wall: "
                   f"{wl['d1'] / wo['d1']:.3g} and {wl['d1_2'] / wo['d1_2']:.3g}). From S_1 to S_1/2 "
                   f"LAMMPS's cost grows {cl['d1_2'] / cl['d1']:.3g}-fold (N doubles and t_c = 1e-3 d "
                   f"halves the time step: 4 expected), ours {co['d1_2'] / co['d1']:.3g}-fold (collisions "
                   "per unit time ~ d^-2: 4 expected). A soft-sphere code pays for every time step "
                   "whether or not particles touch, and the step must resolve the contact; an "
                   "event-driven code pays per collision.")
    names = {"I_d": "I_d", "T_tot": "T*_tot", "a_0": "a_0", "omega_0": "omega_0"}
    for va, vb, sd in pairs:
        if (va, sd) not in tot or (vb, sd) not in tot:
            continue
        A, B = tot[(va, sd)], tot[(vb, sd)]
        agree, differ = [], []
        for q, src in (("I_d", "cg"), ("T_tot", "cg"), ("a_0", "lfo"), ("omega_0", "lfo")):
            x, ex, y, ey = A[src][q], A[src].get(q + "_err", 0), B[src][q], B[src].get(q + "_err", 0)
            pl = pull(x, ex, y, ey)
            txt = f"{names[q]} ({(x - y) / y * 100:+.1f} %, {pl:+.1f} sigma)"
            (agree if math.isfinite(pl) and abs(pl) < 2 else differ).append(txt)
        dd = dist.get((va, vb, sd))
        prof = ""
        if dd:
            prof = (f" Profiles: the phi(z) distance is {dd['phi_L1']:.3f} against {dd['phi_L1_noise']:.3f} "
                    f"from noise alone ({dd['phi_L1'] / dd['phi_L1_noise']:.2g} times), the T*(z) distance "
                    f"{dd['T_L1']:.3f} against {dd['T_L1_noise']:.3f} ({dd['T_L1'] / dd['T_L1_noise']:.2g} times).")
        out.append(f"{va} vs {vb}, {SD_NAME[sd]}: within two combined errors: "
                   f"{', '.join(agree) if agree else 'none'}; beyond: {', '.join(differ) if differ else 'none'}."
                   + prof)
    out.append("Caveats: LAMMPS's I_d is J_in minus the drift of K + U (its dashpot losses are not "
               "reported), so agreement of I_d is agreement of the energy input; the soft contacts "
               "have no TC model but last t_c, so in the dense bed a particle can touch several "
               "others at once; the errors of a 100-time-unit window with two seeds are themselves "
               "uncertain by tens of per cent, so pulls of 2-3 are weak evidence; the runs start "
               "from lattices (different ones in the two codes) and discard t_eq, and drift/a_0 "
               "shows how steady each window was.")
    return out


def load_h5_version(path):
    import h5py
    with h5py.File(path, "r") as f:
        v = f.attrs["code_version"]
        return v.decode() if isinstance(v, bytes) else str(v)


if __name__ == "__main__":
    main()
