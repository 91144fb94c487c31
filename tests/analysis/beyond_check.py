#!/usr/bin/python3
"""Self-test of tools/analysis/beyond.py (exit code 0 when every check passes, 1 otherwise).

  /usr/bin/python3 tests/analysis/beyond_check.py

(i) The statistics (tools/analysis/beyond_stats.py) on cases with known answers: Welch-
    Satterthwaite degrees of freedom by hand (two errors; a three-point log-log fit whose slope is
    sum c_i ln q_i); the Birge ratio's n - 2; the verdicts of the two one-sided tests at their
    boundaries; the noise-corrected successive distance D of two tiny profiles computed by hand
    (and interpolation onto the finer slabs, zero above the coarser column); D against the claims
    library's own numbers in the committed report (report/REPORT.md, profiles_converge: version
    3's distances from the smallest d or version 4's successive ones, from report/figures/fig2.csv);
    and 300 synthetic sequences X(d) = X_0 + C d^p with three noisy seeds per S_d: the rate p and
    the limit X_0 recovered, their t95 intervals covering the true values about 95 % of the time.
(ii) The whole tool on a tiny fake study (FIELDS.h5, LFO.h5, RUN.h5 written with h5py in the
    layouts of docs/FORMATS.md) and fake committed figure folders: each verdict of REPORT.md is the
    one the data were built for (rates of 1/2 and 1, a sign change, an omega_0 missing, the floor
    test, alpha = -1/2 with one S_d too wide and one convecting, both named and out of the fit),
    the figures and redraw.json are written and --redraw draws them again; with S_d removed the
    tests that need them are inconclusive and name them.
(iii) Bad input: a missing folder, a malformed CSV: exit 2, the message names the file, nothing
    written.
"""
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_check import Checks, ROOT, load_tool, tool_path  # noqa: E402

TOOL = tool_path("beyond")
bd = load_tool("beyond_items")
bs = bd.bs
V = bs.Value
check = Checks()


# ---- (i) statistics ------------------------------------------------------------------------------

def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


check(close(bs.combined_dof([1, 1], [2, 2]), 4.0), "Welch-Satterthwaite: two equal errors of 2 dof: 4")
check(close(bs.combined_dof([3, 4], [2, math.inf]), 625 / 40.5), "Welch-Satterthwaite: (9+16)^2/(81/2)")
check(math.isnan(bs.combined_dof([1, 1], [2, 0])), "Welch-Satterthwaite: an error without dof: NaN")
# d = 1, 1/2, 1/4 on an exact power law, equal relative errors s: c = (x - xbar) / Sxx gives parts
# s/(2 ln 2), 0, s/(2 ln 2), so nu = (2 a^2)^2 / (2 a^4 / 2) = 4 with nu_i = 2
f = bs.LogFit([1, 0.5, 0.25], [1, 0.5 ** 0.7, 0.25 ** 0.7], [0.1, 0.1 * 0.5 ** 0.7, 0.1 * 0.25 ** 0.7], [2, 2, 2])
check(f.ok and close(f.slope, 0.7) and close(f.dof, 4.0), f"fit_error_dof by hand: nu = 4 (got {f.dof})")
check(close(f.slope_err, 0.1 / (math.log(2) * math.sqrt(2))), "slope error sqrt(1/Sxx) s")
f = bs.LogFit([1, 0.5, 0.25], [1, 0.8, 0.5], [0.01, 0.008, 0.005], [2, 2, 2])
check(f.chi2_dof > 1 and f.dof == 1 and f.err_scale > 1, "chi2/dof > 1: Birge-scaled, nu = n - 2 = 1")
iv, eq = bs.interval_verdict, bs.equivalence_verdict
check(iv(0.5, 0.125, 0.25, 0.75, 2) == "supported", "TOST: interval [0.25, 0.75] exactly on the band: supported")
check(iv(0.5, 0.13, 0.25, 0.75, 2) == "inconclusive", "TOST: interval just wider than the band: inconclusive")
check(iv(1.0, 0.125, 0.25, 0.75, 2) == "inconclusive", "TOST: interval touching the band from outside: inconclusive")
check(iv(1.0 + 1e-9, 0.125, 0.25, 0.75, 2) == "not supported", "TOST: interval wholly outside: not supported")
check(iv(0.5, 0.01, 0.25, 0.75, math.nan) == "inconclusive", "TOST: no t95: inconclusive")
check(eq(0.125, 0.0625, 2, 0.25) == "supported" and eq(-0.5, 0.125, 2, 0.25) == "inconclusive"
      and eq(-0.5 - 1e-9, 0.125, 2, 0.25) == "not supported", "equivalence: |x| +- t err against the band")
check(close(bs.t95(2), 4.302652729911275) and close(bs.t95(1e9), 1.959963984540054)
      and math.isnan(bs.t95(0.5)), "t95(2) = 4.303, t95(inf) = 1.96, none below 1 dof")

# D by hand: ref z = 0.5, 1.5 (1, 2 +- 0.1); a (1.2, 2.1 +- 0.1): sum Delta^2 = 0.05, noise 0.04,
# ||ref||^2 = 5: D = sqrt(0.01 / 5); sd = sqrt(4 (0.04 0.02 + 0.01 0.02) + 2 (2 0.02^2)) > 0.01
ref = bs.Profile([0.5, 1.5], [1, 2], [0.1, 0.1])
d = bs.profile_distance(bs.Profile([0.5, 1.5], [1.2, 2.1], [0.1, 0.1]), ref)
check(close(d["l2"], math.sqrt(0.01 / 5)) and close(d["l2_err"], math.sqrt(math.sqrt(0.0056)) / math.sqrt(5))
      and close(d["l2_raw"], math.sqrt(0.05 / 5)), f"D by hand: 0.04472 +- 0.1223 (got {d['l2']:.5g} +- {d['l2_err']:.4g})")
# a coarser profile on z = 0, 2 interpolated onto the finer slabs 1 and 3 (3 is above its column: 0)
a = bs.Profile([0.0, 2.0], [1.0, 3.0], [0.0, 0.2])
v, e = bs.interpolate(a, [1.0, 3.0, -1.0], 0.0)
check(np.allclose(v, [2.0, 0.0, 1.0]) and np.allclose(e, [0.1, 0.0, 0.0]), "interpolation: linear, 0 above, first below")
ref = bs.Profile([1.0, 3.0], [2.0, 1.0], [0.0, 0.0])
d = bs.profile_distance(a, ref)
check(close(d["l2"], math.sqrt(1.0 - 0.01) / math.sqrt(5)), "D with a: the coarser profile's error interpolated, 0 above")


def claims_distances(md_path, family):
    """The distances profiles_converge prints for a family in a committed report: version 3
    "phi: x ± e (d=0.5) ...; T*: ...; reference d = R" or version 4 "phi: x ± e (d=0.5->0.25) ..."."""
    for line in open(md_path):
        if "Macroscopic fields are seen to converge" in line and f"| {family} |" in line:
            m = re.search(r"\| phi:(.*?); T\*:(.*?)(?:; reference d = ([0-9.e-]+))?(?:; rate| \|)", line)
            if not m:
                return None
            num = r"([0-9.e+-]+) ± [0-9.e+-]+ \(d=([0-9.e-]+)(?:->([0-9.e-]+))?\)"
            return ([tuple(x) for x in re.findall(num, m.group(1))],
                    [tuple(x) for x in re.findall(num, m.group(2))], m.group(3))
    return None


def against_claims(report_dir, family):
    got = claims_distances(os.path.join(report_dir, "REPORT.md"), family)
    if not got:
        check(False, f"{report_dir}/REPORT.md: profiles_converge row of {family} found")
        return
    fam, _ = bd.committed_family(os.path.join(report_dir, "figures"), family.replace("-", "_"))
    by_d = {sd["d"]: sd for sd in fam["sds"]}
    n, worst = 0, 0.0
    for field, rows in zip(("phi", "T"), got[:2]):
        for value, d_a, d_b in rows:
            b = float(d_b) if d_b else float(got[2])
            pa, pb = by_d[float(d_a)]["prof"], by_d[b]["prof"]
            mask = bs.dense_mask(pa["phi"], pb["phi"]) if field == "T" else None
            mine = bs.profile_distance(pa[field], pb[field], mask)["l2"]
            printed = float(value)
            half_digit = 0.5 * 10 ** (math.floor(math.log10(printed)) - 2)
            worst = max(worst, abs(mine - printed) / half_digit)
            n += 1
    check(n >= 4 and worst <= 1.0 + 1e-6, f"{report_dir}: {n} distances of {family} as the claims library "
          f"printed them (largest gap {worst:.2f} of half a printed digit)")


against_claims(os.path.join(ROOT, "report"), "dissipative")
against_claims(os.path.join(ROOT, "report"), "quasi-elastic")
against_claims(os.path.join(ROOT, "report", "extended"), "dissipative")

# 300 sequences X(d) = X_0 + C d^p, three seeds per S_d with scatter sigma: the rate and the limit
rng = np.random.default_rng(20240601)
X0, C, P, SIGMA = 1.0, -0.3, 0.5, 0.0015
DS = [2, 1, 0.5, 0.25, 0.125, 0.0625, 0.03125]
cover_p = cover_x = n_ok = 0
ps = []
for _ in range(300):
    sds = []
    for dd in DS:
        seeds = X0 + C * dd ** P + rng.normal(0, SIGMA, 3)
        sds.append({"d": dd, "dof": 2, "X": V(seeds.mean(), seeds.std(ddof=1) / math.sqrt(3), 2)})
    r = bd.rate_of(bd.neighbour_pairs({"sds": sds}, "X", False), False)
    lim = bd.limit_of({"sds": sds}, "X", False, r)["value"]
    if r["fit"] is None or r["sign_change"] or not math.isfinite(lim.err):
        continue
    n_ok += 1
    p = r["p"]
    ps.append(p.v)
    cover_p += abs(p.v - P) <= bs.t95(p.dof) * p.err
    cover_x += abs(lim.v - X0) <= bs.t95(lim.dof) * lim.err
check(n_ok >= 290, f"a rate and a limit in {n_ok} of 300 sequences")
check(abs(np.mean(ps) - P) < 4 * np.std(ps) / math.sqrt(len(ps)) + 0.01,
      f"p recovered on average: {np.mean(ps):.4f} (true 0.5)")
check(0.88 <= cover_p / n_ok <= 0.995, f"the t95 interval of p covers 0.5 in {100 * cover_p / n_ok:.1f} % (about 95)")
check(0.88 <= cover_x / n_ok <= 0.995, f"the t95 interval of X_0 covers 1 in {100 * cover_x / n_ok:.1f} % (about 95)")


# ---- (ii) a fake committed report and a fake study -------------------------------------------------

Z = np.round(np.arange(-0.175, 30, 0.05), 6)


def profiles_of(d, p, c):
    """phi and T* of an S_d: d-invariant near the floor, a d^p part above z = 3."""
    g = np.where(Z > 3, np.sin(Z / 3.0) ** 2, 0.0)
    phi = np.clip(0.02 + 0.5 * np.exp(-((Z - 12) / 5) ** 2), 0, None) * (1 + c * d ** p * g)
    phi[Z < 0] = 0.0
    T = (6.0 - 0.15 * Z) * (1 + c * d ** p * g)
    return phi, T


def fake_figures(folder, fams, with_md=True):
    """fig2/3/4.csv of families fams [(name, label, ds, seeds, spec)] and the REPORT.md beside."""
    os.makedirs(folder, exist_ok=True)
    f2 = ["# Fig. 2 (fake)", "# render fake from study folder fake",
          "family [1],d [d_1],z [d_1],phi [1],phi_err [1],T [g d_1],T_err [g d_1]"]
    f3 = ["# Fig. 3 (fake)", "# render fake from study folder fake",
          "family [1],d [d_1],N_per_area [d_1^-2],I_d_over_d [x],I_d_over_d_err [x],T_tot [g d_1],T_tot_err [g d_1]"]
    f4 = ["# Fig. 4 (fake): omega_0 of the joint oscillator fit over the S_d's seeds", "# render fake",
          "family [1],d [d_1],a_0 [d_1],a_0_err [d_1],omega_0 [sqrt(g/d_1)],omega_0_err [sqrt(g/d_1)]"]
    steady = ["| family | d [d_1] | seeds | t_eq |", "|---|---|---|---|"]
    for k, (name, label, ds, seeds, s) in enumerate(fams):
        for d in ds:
            phi, T = profiles_of(d, s["p_prof"], s["c_prof"])
            f2 += [f"{k},{d},{z!r},{a!r},{1e-5 + 1e-4 * a!r},{t!r},{1e-4 * t!r}" for z, a, t in zip(Z, phi, T)]
            I = s["I"](d)
            f3.append(f"{k},{d},{12 / d ** 3!r},{I!r},{1e-4 * I!r},{s['T'](d)!r},{1e-5!r}")
            w = s["omega"](d)
            f4.append(f"{k},{d},{s['a'](d) * math.sqrt(d)!r},{1e-5 * math.sqrt(d)!r},{w!r},{1e-5 if w == w else math.nan!r}")
            steady.append(f"| {label} | {d:g} | {seeds} | 100 |")
    for name, lines in (("fig2.csv", f2), ("fig3.csv", f3), ("fig4.csv", f4)):
        open(os.path.join(folder, name), "w").write("\n".join(lines) + "\n")
    if with_md:
        labels = ", ".join(label for _, label, *_ in fams)
        open(os.path.join(os.path.dirname(folder), "REPORT.md"), "w").write(
            f"# fake\n\nGenerated by hand. Families: {labels}. Units.\n\n" + "\n".join(steady) + "\n")


def power(x0, c, p):
    return lambda d: x0 + c * d ** p


DISS = {"p_prof": 0.5, "c_prof": 0.05, "I": power(25.0, -0.5, 0.5), "T": power(0.8, -0.02, 0.5),
        "a": power(0.1, 0.05, 0.5), "omega": power(1.1, 0.1, 0.5)}
QE = {"p_prof": 1.0, "c_prof": 0.05, "I": lambda d: 38.0 + 0.3 * (-1) ** round(math.log2(1 / d)),
      "T": power(3.0, -0.05, 0.5), "a": power(0.7, 0.05, 0.5),
      "omega": lambda d: math.nan if d < 0.07 else 0.6 + 0.05 * d ** 0.5}
EXT_D = [2, 1, 0.5, 0.25, 0.125, 0.0625, 0.03125]


def fields_h5(path, d, l, N, p, c, seeds=("201", "202", "203"), T_tot=1.0):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    phi, T = profiles_of(d, p, c)
    with h5py.File(path, "w") as f:
        f.attrs["creator"] = "granular-leidenfrost coarsegrain"
        f.attrs["code_version"] = "fake1"
        f.attrs["seeds"] = list(seeds)
        f.attrs["d"], f.attrs["l"], f.attrs["N"], f.attrs["blocks"] = d, l, N, 120
        g = f.create_group("profiles")
        g["z"], g["phi"], g["phi_err"] = Z, phi, 1e-6 + 1e-5 * phi
        g["T"], g["T_err"] = T, 1e-5 * np.abs(T)
        t = f.create_group("totals")
        for k, v in (("T_tot", T_tot), ("I_d_over_d", 25.0)):
            t.attrs[k], t.attrs[k + "_err"], t.attrs[k + "_err_seeds"], t.attrs[k + "_err_blocks"] = v, 0.01, 0.01, 0.005


def lfo_h5(path, d, l, N, a0, z_cm):
    with h5py.File(path, "w") as f:
        f.attrs["n_seeds"], f.attrs["d"], f.attrs["l"], f.attrs["N"] = 3, d, l, N
        f.attrs["a_0"], f.attrs["a_0_err"], f.attrs["code_version"] = a0, 0.01 * a0, "fake1"
        f.create_group("runs")["z_mean"] = np.full(3, z_cm)


def run_h5(path, d, l, seed, U):
    """A run of 120 particles: a snapshot before t_eq = 100 (must be left out) and three in the
    window; u_z random, plus +U in the left half of the base and -U in the right half."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    rng = np.random.default_rng(seed)
    t = np.array([98.0, 100.0, 102.0, 104.0])
    pos = np.stack([np.column_stack([rng.uniform(0, l, 120), rng.uniform(0, l, 120), rng.uniform(0, 5, 120)])
                    for _ in t])
    vel = rng.normal(0, 0.05, pos.shape)
    vel[:, :, 2] += np.where(pos[:, :, 0] < l / 2, U, -U)
    vel[0, :, 2] += 50.0  # before the window: a huge flow that must not count
    with h5py.File(path, "w") as f:
        f.attrs["d"], f.attrs["l"], f.attrs["N"], f.attrs["t_eq"] = d, l, 120, 100.0
        f.attrs["seed"], f.attrs["code_version"] = seed, "fake1"
        g = f.create_group("particles/all")
        g["position/time"], g["position/value"], g["velocity/value"] = t, pos, vel


def fake_study(study):
    for fam, p in (("dissipative", 0.5), ("dissipative_thermal", 1.5)):
        for d in bd.FLOOR_D:
            fields_h5(os.path.join(study, fam, bd.dtag(d), "FIELDS.h5"), d, 5 * d, 300 / d, p, 0.05)
    for fam, base in (("dissipative", 5), ("dissipative_l7p5", 7.5), ("dissipative_l10", 10)):
        for d in (bd.FLOOR_D if fam == "dissipative" else bd.BASE_D):
            sd = os.path.join(study, fam, bd.dtag(d))
            N = base * base * 12 / d
            if fam != "dissipative":
                fields_h5(os.path.join(sd, "FIELDS.h5"), d, base * d, N, 0.5, 0.05)
            z_cm = 8.0 if (fam == "dissipative_l10" and d == 1) else 15.0  # l = 10 > z_cm: too wide
            lfo_h5(os.path.join(sd, "LFO.h5"), d, base * d, N, 0.3 * (0.5 / d) ** 0.1 * N ** -0.5, z_cm)
            if d in bd.BASE_D:
                U = 0.5 if (fam == "dissipative_l7p5" and d == 0.5) else 0.0  # convects
                for s in (201, 202, 203):
                    run_h5(os.path.join(sd, f"seed{s}", "RUN.h5"), d, base * d, s, U)


def run(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


def rows_of(md):
    """REPORT.md's test rows by (id, family) -> the row's cells."""
    out = {}
    for line in md.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 9 and re.match(r"^\d\.\w+$", cells[0]):
            out[(cells[0], cells[1])] = cells
    return out


def verdict(rows, tid, fam):
    c = rows.get((tid, fam))
    return c[7].replace("*", "") if c else "missing"


with tempfile.TemporaryDirectory() as tmp:
    ext, pap = os.path.join(tmp, "ext", "figures"), os.path.join(tmp, "pap", "figures")
    fake_figures(ext, [("dissipative", "dissipative", EXT_D, 3, DISS)])
    fake_figures(pap, [("dissipative", "dissipative", EXT_D[:-1], 3, DISS),
                       ("quasi_elastic", "quasi-elastic", EXT_D[:-1], 3, QE)])
    study, out = os.path.join(tmp, "beyond"), os.path.join(tmp, "out")
    fake_study(study)
    args = ["--study", study, "--paper", pap, "--extended", ext]
    p = run(*args, "--out", out)
    check(p.returncode == 0, f"the tool runs on the fake study (exit {p.returncode}: {p.stderr.strip()[-800:]})")
    md = open(os.path.join(out, "REPORT.md")).read() if p.returncode == 0 else ""
    R = rows_of(md)
    for tid in ("1.profiles", "1.I_d_over_d", "1.T_tot", "1.a0_sqrt_d", "1.omega_0"):
        check(verdict(R, tid, "dissipative") == "supported", f"{tid} dissipative (p = 1/2 built in): supported")
    check(verdict(R, "1.profiles", "quasi-elastic") == "not supported", "1.profiles quasi-elastic (p = 1): not supported")
    check(verdict(R, "1.I_d_over_d", "quasi-elastic") == "inconclusive" and "changes sign" in R.get(
        ("1.I_d_over_d", "quasi-elastic"), [""] * 9)[8], "1.I_d_over_d quasi-elastic: Delta changes sign, inconclusive")
    check(verdict(R, "1.omega_0", "quasi-elastic") == "supported" and "no limit: no omega_0 at d = 0.0625" in md,
          "1.omega_0 quasi-elastic without d = 1/16: the rate over two pairs, no limit")
    for tid in ("2.R_u", "2.R_c", "2.E"):
        check(verdict(R, tid, "dissipative") == "supported", f"{tid} dissipative (floor d-invariant): supported")
    check(re.search(r"\| dissipative \| T\*_tot \[g d_1\] \| [^|]* \| 0\.8 ± ", md) is not None,
          "the limit of T*_tot: X_0 = 0.8 recovered")
    m = re.search(r"\| T\*_tot \| 4 \| (0\.[45]\d*) ± ", md)
    check(m is not None and abs(float(m.group(1)) - 0.5) < 0.01, "T*_tot's rate p = 0.5 over the 4 pairs d <= 1/2")
    check(verdict(R, "3.floor", "dissipative, thermal vs vibrated floor") == "supported",
          "3.floor: thermal rate 1.5 against 0.5: supported")
    dp = re.search(r"\| phi \| [^|]* \| [^|]* \| [^|]* \| (1\.0\d*|0\.9\d*) ± ", md)
    check(dp is not None, "Delta_p(phi) = 1 recovered")
    check(verdict(R, "4.alpha", "dissipative, l = 5, 7.5, 10 d") == "supported", "4.alpha = -1/2: supported")
    al = re.search(r"alpha = (-0\.[45]\d*) ± ", md)
    check(al is not None and abs(float(al.group(1)) + 0.5) < 0.01, f"alpha = -0.5 recovered ({al.group(1) if al else '?'})")
    check("no: l / z_cm = 1.25 > 1" in md, "l = 10 d at d = 1 with z_cm = 8: named, out of the fit")
    check(re.search(r"\| l = 7\.5 d \| 0\.5 \|[^\n]*no: convection rms", md) is not None,
          "the convecting S_d (l = 7.5 d, d = 1/2): named, out of the fit")
    check("Fit over 7 S_d" in md, "the fit over the 7 S_d that pass both checks")
    conv = re.findall(r"\| l = 5 d \| 1 \| [^|]* \| 3 \| [^|]* \| [^|]* \| ([0-9.e+-]+) \|", md)
    check(conv and float(conv[0]) < 0.05, "no convection where none was put (the snapshot before t_eq left out)")
    figs = os.path.join(out, "figures")
    names = ("limits", "successive", "floor_layer", "floor_test", "a0_N")
    check(all(os.path.getsize(os.path.join(figs, n + e)) > 0 for n in names for e in (".png", ".svg")),
          "every figure as PNG and SVG")
    check(os.path.exists(os.path.join(figs, "redraw.json")) and "What it found" in md, "redraw.json and 'What it found'")
    for n in names:
        os.remove(os.path.join(figs, n + ".png"))
    shutil.rmtree(study)  # the redraw needs the CSVs only
    p = run("--redraw", out)
    check(p.returncode == 0 and all(os.path.exists(os.path.join(figs, n + ".png")) for n in names),
          f"--redraw draws the figures again from the CSVs (exit {p.returncode}: {p.stderr.strip()[-300:]})")
    # partial data: a thermal S_d and a whole base family missing
    fake_study(study)
    shutil.rmtree(os.path.join(study, "dissipative_thermal", "d1_8"))
    shutil.rmtree(os.path.join(study, "dissipative_l10"))
    p = run(*args, "--out", os.path.join(tmp, "out2"))
    check(p.returncode == 0, f"partial data: the tool runs (exit {p.returncode}: {p.stderr.strip()[-300:]})")
    md = open(os.path.join(tmp, "out2", "REPORT.md")).read() if p.returncode == 0 else ""
    R = rows_of(md)
    r3 = R.get(("3.floor", "dissipative, thermal vs vibrated floor"), [""] * 9)
    check(verdict(R, "3.floor", "dissipative, thermal vs vibrated floor") == "inconclusive"
          and "dissipative_thermal d = 0.125" in r3[8], "a thermal S_d missing: 3.floor inconclusive, named")
    r4 = R.get(("4.alpha", "dissipative, l = 5, 7.5, 10 d"), [""] * 9)
    check(verdict(R, "4.alpha", "dissipative, l = 5, 7.5, 10 d") == "inconclusive"
          and "dissipative_l10 d = 1" in r4[8], "a base family missing: 4.alpha inconclusive, named")
    # (iii) bad input
    p = run("--study", study, "--paper", os.path.join(tmp, "nosuch"), "--extended", ext, "--out", os.path.join(tmp, "o3"))
    check(p.returncode == 2 and "nosuch: missing folder" in p.stderr and not os.path.exists(os.path.join(tmp, "o3")),
          f"a missing folder: exit 2 naming it, nothing written ({p.stderr.strip()})")
    lines = open(os.path.join(ext, "fig3.csv")).read().splitlines()
    lines[4] = lines[4].replace(",", ",x", 1)
    open(os.path.join(ext, "fig3.csv"), "w").write("\n".join(lines) + "\n")
    p = run(*args, "--out", os.path.join(tmp, "o4"))
    check(p.returncode == 2 and "fig3.csv: line 5, column d" in p.stderr and not os.path.exists(os.path.join(tmp, "o4")),
          f"a malformed CSV: exit 2 naming the file, line and column ({p.stderr.strip()})")
    p = run("--study", os.path.join(tmp, "nostudy"), "--paper", pap, "--extended", ext, "--out", os.path.join(tmp, "o5"))
    check(p.returncode == 2 and "nostudy: missing folder" in p.stderr and not os.path.exists(os.path.join(tmp, "o5")),
          "a missing study folder: exit 2 naming it, nothing written")
    p = run("--redraw", os.path.join(tmp, "nosuch"))
    check(p.returncode == 2 and "redraw.json: missing" in p.stderr, "--redraw of a folder without redraw.json: exit 2")

check.exit()
