"""The report of tools/analysis/beyond.py: each figure's CSVs and gnuplot legend (drawn by
beyond_figures.py) and REPORT.md, from the results of beyond_items.py.

  import beyond_report as rep
  made = rep.write_figures(out, [rep.fig_limits(fams, res1), ...], comments)
  text = rep.report(args, item1_fams, res1, res2, vib, th, r3, r4, made)
"""
import math
import os
import subprocess

import numpy as np

import beyond_figures as bf
import beyond_stats as bs
from beyond_stats import NAN, Value, INCONCLUSIVE, SUPPORTED, NOT_SUPPORTED
from beyond_items import (ALPHA_BAND, BASES, BASE_D, EXPONENT_BAND, FLOOR_PREDICTION, FLOOR_RATIOS,
                          LABEL, QUANTITIES, RATE_BAND, ROOT, SMALL_D, close, fd, fmt, interval, pm)


# ---- figures: their CSVs and legends ----------------------------------------------------------

def fig_limits(fams, res1):
    rows, leg = [], {"nfam": len(fams)}
    n_phi = n_T = 0
    for k, fam in enumerate(fams):
        leg[f"fam{k + 1}"] = LABEL.get(fam["name"], fam["name"])
        last = fam["sds"][-1]
        leg[f"dmin{k + 1}"] = fmt(last["d"], 6)
        phi, T = last["prof"]["phi"], last["prof"]["T"]
        lim = {q: res1[fam["name"]][q]["limit"]["profile"] for q in ("phi", "T")}
        nan = np.full(len(phi.z), NAN)
        p0, p0e = lim["phi"][1:] if lim["phi"] else (nan, nan)
        t0, t0e = lim["T"][1:] if lim["T"] else (nan, nan)
        dense = phi.y >= bs.PHI_MIN_FOR_T
        for i in range(len(phi.z)):
            rows.append([k, last["d"], phi.z[i], phi.y[i], phi.err[i], p0[i], p0e[i],
                         T.y[i] if dense[i] else NAN, T.err[i] if dense[i] else NAN, t0[i], t0e[i]])
        n_phi += len(phi.z)
        n_T += int(dense.sum())
    leg.update(np1=n_phi, np2=n_T)
    head = ["family [1]", "d [d_1]", "z [d_1]", "phi [1]", "phi_err [1]", "phi_0 [1]", "phi_0_err [1]",
            "T [g d_1]", "T_err [g d_1]", "T_0 [g d_1]", "T_0_err [g d_1]"]
    return "limits", ["limits.csv"], [(head, rows)], leg, (
        "(a) the limit profiles phi_0(z) and T*_0(z) (item 1: X_0 = X(d_n) - Delta_n d_n^p / "
        "(d_(n-1)^p - d_n^p) pointwise on the smallest d's slabs, with the profile's rate p) beside "
        "the smallest S_d's profiles (T* where phi >= 0.01; family index as in the legend)")


def fig_successive(fams, res1):
    rows, leg = [], {"nfam": len(fams)}
    for k, fam in enumerate(fams):
        leg[f"fam{k + 1}"] = LABEL.get(fam["name"], fam["name"])
    for qi, (key, *_rest) in enumerate(QUANTITIES):
        n = 0
        for k, fam in enumerate(fams):
            r = res1[fam["name"]][key]
            for p in r["pairs"]:
                fit = r["fit"].at(p["d"]) if r["fit"] is not None and p["in_fit"] else NAN
                rows.append([k, qi, p["d_hi"], p["d_lo"], p["d"], p["value"].v, p["value"].err,
                             p["resolved"], p["in_fit"], fit])
                n += int(p["value"].v > 0)
        leg[f"np{qi + 1}"] = n
    head = ["family [1]", "quantity [1]", "d_hi [d_1]", "d_lo [d_1]", "d_pair [d_1]", "value [x]",
            "err [x]", "resolved [1]", "in_fit [1]", "fit [x]"]
    return "successive", ["successive.csv"], [(head, rows)], leg, (
        "(b) the successive distances D_i of phi(z) and T*(z) and the differences |Delta_i| of the "
        "scalars between neighbouring S_d against the pair's geometric-mean d, with the fitted "
        "C d^p over the pairs in the fit (filled: in the fit; open: unresolved or d > 1/2; "
        "quantity 0..5 = " + ", ".join(q[1] for q in QUANTITIES) + "; [x] the quantity's unit)")


def fig_floor_layer(fams, res2):
    rows, leg = [], {"nfam": len(fams)}
    counts = [0, 0, 0]
    for k, fam in enumerate(fams):
        leg[f"fam{k + 1}"] = LABEL.get(fam["name"], fam["name"])
        r2 = res2[fam["name"]]
        for r in r2["rows"]:
            row = [k, r["d"]]
            for j, (key, _) in enumerate(FLOOR_RATIOS):
                row += [r[key].v, r[key].err]
                counts[j] += int(r[key].v > 0)
            for key, _ in FLOOR_RATIOS:
                f = r2["fits"][key]["fit"]
                row.append(f.at(r["d"]) if f.ok and r["d"] <= SMALL_D * (1 + 1e-12) else NAN)
            rows.append(row + [r["z0"], r["phi0"].v, r["T0"].v])
    leg.update(np1=counts[0], np2=counts[1], np3=counts[2])
    head = ["family [1]", "d [d_1]", "R_u [1]", "R_u_err [1]", "R_c [1]", "R_c_err [1]", "E [1]",
            "E_err [1]", "R_u_fit [1]", "R_c_fit [1]", "E_fit [1]", "z_0 [d_1]", "phi_0 [1]",
            "T_0 [g d_1]"]
    return "floor_layer", ["floor_layer.csv"], [(head, rows)], leg, (
        "(c) the floor layer's ratios per S_d (item 2, at the lowest slab with phi >= 0.01 of "
        "height z_0, where phi = phi_0 and T* = T_0) against d, with the weighted log-log fits "
        "over d <= 1/2")


def fig_floor_test(r3):
    rows, counts = [], [0, 0]
    for k, name in enumerate(("vibrated", "thermal")):
        P = r3[name]
        for fi, f in enumerate(("phi", "T")):
            lf = r3["fields"][f]["fits"][name]
            for (hi, lo), v in sorted(P.items(), reverse=True):
                dp = math.sqrt(hi * lo)
                used = (hi, lo) in r3["fields"][f]["common"]
                rows.append([k, fi, hi, lo, dp, v[f].v, v[f].err, used,
                             lf.at(dp) if lf.ok and used else NAN])
                counts[fi] += int(v[f].v > 0)
    leg = {"fam1": "vibrated floor", "fam2": "thermal floor", "np1": counts[0], "np2": counts[1]}
    head = ["family [1]", "field [1]", "d_hi [d_1]", "d_lo [d_1]", "d_pair [d_1]", "D [1]", "D_err [1]",
            "in_fit [1]", "fit [1]"]
    return "floor_test", ["floor_test.csv"], [(head, rows)], leg, (
        "(d) the floor test (item 3): the successive distances of phi(z) and T*(z) of the vibrated "
        "(family 0) and the thermal-floor (family 1) dissipative family against the pair's "
        "geometric-mean d, with the rates fitted over the pairs both families resolve (field 0 phi, "
        "1 T*)")


def fig_a0_N(r4):
    rows, lines = [], []
    f, ds = r4["fit"], r4["ds"]
    for bi, (name, _) in enumerate(BASES):
        for r in r4["rows"]:
            if r["family"] != name or r["missing"]:
                continue
            fit = NAN
            if f is not None and any(close(r["d"], d) for d in ds):
                j = [i for i, d in enumerate(ds) if close(r["d"], d)][0]
                fit = math.exp(f["coef"][j] + f["coef"][-1] * math.log(r["N"]))
            rows.append([bi, r["d"], r["N"], r["a_0"].v, r["a_0"].err, r["in_fit"], fit])
    if f is not None:
        for j, d in enumerate(ds):
            Ns = [r["N"] for r in r4["rows"] if not r["missing"] and close(r["d"], d)]
            for N in (min(Ns), max(Ns)):
                lines.append([j, N, math.exp(f["coef"][j] + f["coef"][-1] * math.log(N))])
    lf = r4["along_fit"]
    for x in r4["along"]:
        rows.append([3, x["d"], x["N"], x["a_0"].v, x["a_0"].err, lf.ok, lf.at(x["N"])])
    if lf.ok:
        Ns = [x["N"] for x in r4["along"]]
        lines += [[3, N, lf.at(N)] for N in (min(Ns), max(Ns))]
    leg = {f"base{i + 1}": lab for i, (_, lab) in enumerate(BASES)}
    leg.update({f"dv{j + 1}": fmt(d, 6) for j, d in enumerate(BASE_D)})
    leg.update(np1=len(rows), nline=len(lines))
    head = ["series [1]", "d [d_1]", "N [1]", "a_0 [d_1]", "a_0_err [d_1]", "in_fit [1]", "fit [d_1]"]
    return "a0_N", ["a0_N.csv", "a0_N_lines.csv"], [
        (head, rows), (["line [1]", "N [1]", "a_0 [d_1]"], lines)], leg, (
        "(e) a_0 against N (item 4): the S_d of the three bases (series 0..2: l = 5 d, 7.5 d, 10 d) "
        "at d = 1, 1/2, 1/4 with the lines ln a_0 = c_d + alpha ln N of the joint fit (line 0..2 "
        "per d), and the l = 5 d family along d (series 3, line 3: its own fit, no verdict); crosses "
        "mark the S_d that left the fit")


def write_figures(out, figs, comments):
    """Every figure's CSVs, then gnuplot's PNG and SVG, then redraw.json, in out/figures."""
    folder = os.path.join(out, "figures")
    os.makedirs(folder, exist_ok=True)
    made = []
    for name, csvs, tables, leg, caption in figs:
        for csv_name, (head, rows) in zip(csvs, tables):
            bf.write_csv(os.path.join(folder, csv_name), [caption] + comments, head, rows)
        fig = bf.Figure(name, name + ".gp", csvs, bf.legend(**leg))
        bf.check_figure(fig, "beyond.py")
        bf.draw(fig, folder)
        made.append(fig)
    bf.write_redraw(folder, made)
    return made



# ---- the report ---------------------------------------------------------------------------------

def md_table(head, rows):
    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] + [
        "| " + " | ".join(str(c) for c in r) + " |" for r in rows]


def verdict_cell(v):
    return f"**{v}**"


class Tests:
    """The report's list of tests: id, family, test, statistic, value, band, verdict, note."""

    def __init__(self):
        self.rows = []

    def add(self, tid, family, test, value, band, verdict, note="", part=False):
        self.rows.append({"id": tid, "family": family, "test": test, "value": value, "band": band,
                          "verdict": verdict, "note": note, "part": part})

    def counted(self):
        return [r for r in self.rows if not r["part"]]

    def table(self):
        rows = [[r["id"], r["family"], r["test"], pm(r["value"]), fmt(r["value"].dof),
                 interval(r["value"]), r["band"],
                 ("part: " + r["verdict"]) if r["part"] else verdict_cell(r["verdict"]), r["note"]]
                for r in self.rows]
        return md_table(["id", "family", "test", "statistic ± err", "nu", "t95 interval", "band",
                         "verdict", "note"], rows)


def collect_tests(item1_fams, res1, res2, r3, r4):
    t = Tests()
    band_p = f"[{RATE_BAND[0]:g}, {RATE_BAND[1]:g}]"
    for name, (fam, why) in item1_fams.items():
        lab = LABEL.get(name, name)
        if fam is None:
            for key in ("profiles", "I_d_over_d", "T_tot", "a0_sqrt_d", "omega_0"):
                t.add(f"1.{key}", lab, "rate p about 1/2", Value(NAN), band_p, INCONCLUSIVE, why)
            for key, _ in FLOOR_RATIOS:
                t.add(f"2.{key}", lab, "exponent", Value(NAN), "", INCONCLUSIVE, why)
            continue
        r = res1[name]
        for key, label, *_ in QUANTITIES[:2]:
            t.add(f"1.{key}", lab, f"rate p of {label}'s distances", r[key]["p"], band_p,
                  r[key]["verdict"], r[key]["verdict_why"], part=True)
        t.add("1.profiles", lab, "rate p about 1/2: phi(z) and T*(z)", r["phi"]["p"], band_p,
              bs.all_of([r["phi"]["verdict"], r["T"]["verdict"]]), "statistic: phi's rate; T*'s above")
        for key, label, profile, _ in QUANTITIES[2:]:
            t.add(f"1.{key}", lab, f"rate p of {label}'s differences", r[key]["p"], band_p,
                  r[key]["verdict"], r[key]["verdict_why"])
        for key, label in FLOOR_RATIOS:
            f = res2[name]["fits"][key]
            pred = FLOOR_PREDICTION[key]
            t.add(f"2.{key}", lab, f"exponent of {key} (d <= 1/2)", f["value"],
                  f"[{pred - EXPONENT_BAND:g}, {pred + EXPONENT_BAND:g}]", f["verdict"], f["why"])
    t.add("3.floor", "dissipative, thermal vs vibrated floor", "Delta_p = p_thermal - p_vibrated (phi)",
          r3["fields"]["phi"]["delta_p"], "> t err in both fields (supported); inside ±0.25 in both "
          "or < -t err in either (not supported)", r3["verdict"], r3["why"])
    t.add("3.floor_T", "dissipative, thermal vs vibrated floor", "Delta_p (T*)",
          r3["fields"]["T"]["delta_p"], "", r3["verdict"], "the second field of 3.floor", part=True)
    t.add("4.alpha", "dissipative, l = 5, 7.5, 10 d", "alpha of ln a_0 = c_d + alpha ln N",
          r4["alpha"], f"[{ALPHA_BAND[0]:g}, {ALPHA_BAND[1]:g}]", r4["verdict"], r4["why"])
    return t


ID_LABEL = {"profiles": "the profiles phi(z) and T*(z)", "I_d_over_d": "I_d/d", "T_tot": "T*_tot",
            "a0_sqrt_d": "a_0 / d^(1/2)", "omega_0": "omega_0", "R_u": "R_u", "R_c": "R_c", "E": "E"}


def found_paragraph(tests, res1, item1_fams, r3, r4):
    """'What it found', generated from the verdicts."""
    c = tests.counted()
    n = {v: sum(r["verdict"] == v for r in c) for v in (SUPPORTED, NOT_SUPPORTED, INCONCLUSIVE)}
    out = [f"{len(c)} tests: {n[SUPPORTED]} supported, {n[NOT_SUPPORTED]} not supported, "
           f"{n[INCONCLUSIVE]} inconclusive."]
    for item, what in (("1", "the rate p is about 1/2"), ("2", "the floor layer's exponent is the scaling's")):
        for fam in sorted({r["family"] for r in c if r["id"].startswith(item + ".")}):
            rows = [r for r in c if r["id"].startswith(item + ".") and r["family"] == fam]
            parts = []
            for v, word in ((SUPPORTED, "holds for"), (NOT_SUPPORTED, "fails for"),
                            (INCONCLUSIVE, "is undecided for")):
                q = [ID_LABEL.get(r["id"].split(".", 1)[1], r["id"]) for r in rows if r["verdict"] == v]
                if q:
                    parts.append(f"{word} {', '.join(q)}")
            out.append(f"({item}) {fam}: {what}: {'; '.join(parts)}.")
    lims = []
    for name, (fam, _) in item1_fams.items():
        if fam is None:
            continue
        for key, label, profile, _ in QUANTITIES[2:]:
            x0 = res1[name][key]["limit"]["value"]
            if math.isfinite(x0.v):
                lims.append(f"{LABEL.get(name, name)} {label} -> {pm(x0)}")
    if lims:
        out.append("Extrapolated limits X_0 (the two smallest d, the rate p): " + "; ".join(lims) + ".")
    dp = r3["fields"]
    meaning = {SUPPORTED: "the profiles converge faster once the floor's own time scale is gone: "
               "the vibrating floor sets the rate",
               NOT_SUPPORTED: "the rates with and without the floor's time scale agree within the "
               "band, or the thermal family converges more slowly: the vibrating floor does not set "
               "the rate",
               INCONCLUSIVE: "the data cannot tell whether the vibrating floor sets the rate"}
    out.append(f"(3) The floor test is {r3['verdict']} (Delta_p = {pm(dp['phi']['delta_p'])} for "
               f"phi, {pm(dp['T']['delta_p'])} for T*): {meaning[r3['verdict']]}"
               + (f" ({r3['why']})" if r3["why"] else "") + ".")
    meaning = {SUPPORTED: "a_0 falls as N^(-1/2) at fixed d, as a mode driven by the fluctuations "
               "of N particles does",
               NOT_SUPPORTED: "a_0 does not fall as N^(-1/2) at fixed d",
               INCONCLUSIVE: "the data cannot tell how a_0 depends on N at fixed d"}
    out.append(f"(4) alpha = {pm(r4['alpha'])} (t95 interval {interval(r4['alpha'])}) is "
               f"{r4['verdict']}: {meaning[r4['verdict']]}" + (f" ({r4['why']})" if r4["why"] else "") + ".")
    return " ".join(out)


ASSUMPTIONS = [
    "Item (1), the data's degrees of freedom: profiles, I_d/d, T*_tot and a_0 have the seeds of "
    "their S_d less one (the seeds from the steadiness table of the REPORT.md beside the figures "
    "folder; the figure CSVs do not carry them; where coarsegrain's blocked error was the larger, "
    "its dof would be larger, so this is conservative). omega_0: infinite where fig4.csv's comment "
    "names the joint oscillator fit (its error is asymptotic, as the claims library takes it), "
    "else the converged per-seed fits less one (the REPORT.md's LFO table). Without the seeds "
    "every error has no dof and the tests are inconclusive.",
    "Item (1), the pairs: neighbouring S_d of the committed CSV in decreasing d; a profile's pair "
    "is resolved when D_i > 0 after the noise correction, a scalar's when |Delta_i| > t95(nu) err "
    "(nu Welch-Satterthwaite of the two S_d); only resolved pairs with both d <= 1/2 enter the "
    "fit; a pair of a quantity an S_d lacks (omega_0 = nan) is neither resolved nor fitted.",
    "Item (1), the limit: the errors of X(d_(n-1)), X(d_n) and p are propagated as independent "
    "(p's fit also uses Delta_n, so this is a first-order approximation), the dof by Welch-"
    "Satterthwaite; no limit is extrapolated when p <= 0 (a sequence that does not converge), and "
    "none when the rate or the sign rule fails. For the profiles the limit is given on the smallest "
    "d's slabs (T* where both phi >= 0.01) and summarised by the relative L2 distance of the "
    "smallest S_d's profile from it.",
    "Item (2): the lowest slab with phi >= 0.01 is the first such slab from the bottom of the "
    "profile; A_d = A_1 d and omega_d = omega_1 d^(-1/2) from params/reference; N/l^2 from "
    "fig3.csv; the errors of phi and T*_0 (and of I_d/d and T*_tot) are combined as independent "
    "to first order and the result keeps the S_d's seeds less one as its dof (they come from the "
    "same seeds, so Welch-Satterthwaite over them would overstate it).",
    "Item (3): each field's two rates are fitted over the same pairs, those both families resolve "
    "(D > 0 in both); the second way to support ('every distance of the thermal family within its "
    "noise while the vibrated family's are resolved') is read over all three pairs in both fields; "
    "a Delta_p that is both > t err and inside +-0.25 in both fields (the two rules at once) is "
    "inconclusive; an S_d missing from either family makes the test inconclusive.",
    "Item (4), the column: l <= z_cm by value, z_cm the mean over seeds of lfo's z_mean (the "
    "window's mean particle height). Convection: per seed the mean u_z of the particle samples of "
    "the window's snapshots in each bin (4 columns in x of width l/4, slabs of 1 d_1 from z = 0), "
    "each slab's mean over the 4 columns removed; bins of slabs whose snapshot phi (exact "
    "sphere-slab volumes) is >= 0.01 and that every seed fills; the rms of the mean over seeds with "
    "the mean squared seed error removed, compared by value with 0.1 sqrt(T*_tot) (FIELDS.h5). "
    "A pattern whose sign varies from seed to seed averages out of that mean, so the report gives "
    "beside it each seed's own rms (noise included, an upper bound), without a role in the check.",
    "Item (4), the fit: weighted least squares of ln a_0 with a_0's relative seed errors (dof "
    "seeds - 1), a prefactor per d present among the S_d that pass both checks; the error of "
    "alpha is Birge-scaled and has n - p dof once chi2/dof > 1, else the Welch-Satterthwaite dof "
    "of the points' parts. Any of the nine S_d missing (FIELDS.h5, LFO.h5 or its runs) makes the "
    "test inconclusive; alpha over the rest is still shown. Alpha along the family: the l = 5 d "
    "family's S_d of the study at every d it has (d = 1 to 1/8), no verdict.",
    "Item (4), the crystal: order_profile.order_parameters (12 nearest neighbours, ten Wolde-"
    "Frenkel bonds d6 > 0.7, solid with >= 7 solid bonds) on every window snapshot; per seed the "
    "mean q6 and the bond-solid fraction of the particles in the slabs of 1 d (from z = 0) whose "
    "mean snapshot phi is >= 0.3; solid layers: the number of those 1 d slabs at least half "
    "bond-solid per snapshot, averaged; each the mean over seeds with the seeds' standard error.",
]


def provenance(fams, study, runs_versions, fields_versions, lfo_versions, seeds):
    out = ["## Inputs and provenance", ""]
    for name, (fam, why) in fams.items():
        if fam is None:
            out.append(f"- {LABEL.get(name, name)}: {why}.")
            continue
        ds = ", ".join(fd(sd["d"]) for sd in fam["sds"])
        sc = ", ".join(f"{fd(sd['d'])}: {sd['seeds'] if sd['seeds'] else 'unknown'}" for sd in fam["sds"])
        out.append(f"- {LABEL.get(name, name)} (items 1 and 2): `{fam['folder']}` ({fam['render']}), "
                   f"d = {ds}; the family index from {fam['names_source'] or 'the default order'}; "
                   f"seeds per S_d ({sc}) from {fam['seeds_source'] or 'nowhere (unknown)'}; omega_0: "
                   f"{fam['omega_source']}.")
    out.append(f"- The beyond study (items 3 and 4): `{study}`; params file: "
               + (f"`params/study/{os.path.basename(os.path.normpath(study))}.json`"
                  if os.path.isfile(os.path.join(ROOT, "params", "study",
                                                 os.path.basename(os.path.normpath(study)) + ".json"))
                  else "not found") + ".")
    out.append(f"- Seeds of the beyond study's S_d (FIELDS.h5): {', '.join(sorted(seeds)) or 'none'}.")
    for what, v in (("simulations (RUN.h5)", runs_versions), ("coarsegrain (FIELDS.h5)", fields_versions),
                    ("lfo (LFO.h5)", lfo_versions)):
        out.append(f"- Code version of the {what}: " + (", ".join(f"`{x}`" for x in sorted(v) if x)
                                                         or "none read") + ".")
    out.append(f"- tools/analysis/beyond.py: `{tool_version()}`.")
    return out + [""]


def tool_version():
    try:
        p = subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], capture_output=True,
                           text=True, timeout=20)
        return p.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def item1_section(fams, res1):
    out = ["## (1) The rate and the limit", "",
           "Neighbouring S_d (d_i > d_(i+1)): D_i the successive distance of the profiles (version 4's, "
           "on the smaller d's slabs, noise removed in quadrature; T* where both phi >= 0.01), "
           "|Delta_i| the difference of a scalar with the error of two independent S_d. The rate p: "
           "weighted log-log fit of D_i or |Delta_i| against the pair's geometric-mean d over the "
           "resolved pairs with both d <= 1/2.", ""]
    rows = []
    for name, (fam, _) in fams.items():
        if fam is None:
            continue
        for key, label, profile, _ in QUANTITIES:
            for p in res1[name][key]["pairs"]:
                rows.append([LABEL.get(name, name), label, f"{fd(p['d_hi'])} -> {fd(p['d_lo'])}",
                             pm(p["value"]), fmt(p["value"].dof),
                             "" if profile else ("+" if p["sign"] > 0 else "-" if p["sign"] < 0 else "0"),
                             "yes" if p["resolved"] else "no", "yes" if p["in_fit"] else "no"])
    out += md_table(["family", "quantity", "pair", "D or abs(Delta)", "nu", "sign of Delta",
                     "resolved", "in the fit"], rows) + [""]
    rows, lims = [], []
    for name, (fam, _) in fams.items():
        if fam is None:
            continue
        for key, label, profile, unit in QUANTITIES:
            r = res1[name][key]
            f = r["fit"]
            rows.append([LABEL.get(name, name), label, len(r["used"]), pm(r["p"]), fmt(r["p"].dof),
                         fmt(f.chi2_dof) if f is not None else "n/a", interval(r["p"]),
                         verdict_cell(r["verdict"]), r["why"]])
            lim = r["limit"]
            last = fam["sds"][-1]
            if profile:
                lims.append([LABEL.get(name, name), label, f"profile (d = {fd(last['d'])})",
                             "figure (a), limits.csv", "", "relative L2 distance of the smallest S_d "
                             f"from the limit: {fmt(lim['value'].v)}" if lim["profile"] else lim["why"]])
            else:
                lims.append([LABEL.get(name, name), f"{label} [{unit}]",
                             f"{pm(last[key], 4)} (d = {fd(last['d'])})", pm(lim["value"], 4),
                             fmt(lim["value"].dof), lim["why"]])
    out += ["Rates and the test \"p about 1/2\" (the t95 interval inside [0.25, 0.75]; the profiles' "
            "claim needs both phi and T*):", ""]
    out += md_table(["family", "quantity", "pairs in the fit", "p ± err", "nu", "chi2/dof",
                     "t95 interval", "verdict", "note"], rows) + [""]
    out += ["The limits X_0 of X(d) = X_0 + C d^p, X_0 = X(d_n) - Delta_n d_n^p / (d_(n-1)^p - d_n^p) "
            "from the two smallest d:", ""]
    out += md_table(["family", "quantity", "at the smallest d", "X_0 ± err", "nu", "note"], lims) + [""]
    out += ["![limit profiles](figures/limits.png)", "", "(vector version: [figures/limits.svg]"
            "(figures/limits.svg))", "", "![successive distances](figures/successive.png)", "",
            "(vector version: [figures/successive.svg](figures/successive.svg))", ""]
    return out


def item2_section(fams, res2):
    out = ["## (2) The floor layer per S_d", "",
           "At the lowest slab with phi >= 0.01 (height z_0, phi_0, T*_0): R_u = u_b / sqrt(T*_0) "
           "with u_b = A_d omega_d; R_c = omega_d tau_c, tau_c = 1 / nu_E, nu_E = 24 phi_0 g_0(phi_0) "
           "sqrt(T*_0 / pi) / d (Carnahan-Starling g_0); E = I_d (2 pi / omega_d) / ((3/2) (N/l^2) "
           "d^3 T*_tot). The scaling predicts the exponents 1/2, 1/2 and 3/2.", ""]
    rows, fits = [], []
    for name, (fam, _) in fams.items():
        if fam is None:
            continue
        for r in res2[name]["rows"]:
            rows.append([LABEL.get(name, name), fd(r["d"]), fmt(r["z0"]), pm(r["phi0"]), pm(r["T0"]),
                         fmt(r.get("u_b", NAN)), fmt(r.get("omega", NAN)), pm(r["R_u"]), pm(r["R_c"]),
                         pm(r["E"])])
        for key, label in FLOOR_RATIOS:
            f = res2[name]["fits"][key]
            pred = FLOOR_PREDICTION[key]
            fits.append([LABEL.get(name, name), label, f["n"], pm(f["value"]), fmt(f["value"].dof),
                         fmt(f["fit"].chi2_dof), interval(f["value"]),
                         f"[{pred - EXPONENT_BAND:g}, {pred + EXPONENT_BAND:g}]",
                         verdict_cell(f["verdict"]), f["why"]])
    out += md_table(["family", "d [d_1]", "z_0 [d_1]", "phi_0", "T*_0 [g d_1]", "u_b [sqrt(g d_1)]",
                     "omega_d [sqrt(g/d_1)]", "R_u", "R_c", "E"], rows) + [""]
    out += md_table(["family", "ratio", "S_d in the fit", "exponent ± err", "nu", "chi2/dof",
                     "t95 interval", "band", "verdict", "note"], fits) + [""]
    out += ["![floor layer](figures/floor_layer.png)", "",
            "(vector version: [figures/floor_layer.svg](figures/floor_layer.svg))", ""]
    return out


def item3_section(vib, th, r3):
    out = ["## (3) The floor test", "",
           "The dissipative family with the vibrating floor (`dissipative`) and with a thermal floor at "
           "rest (`dissipative_thermal`, T_w = 10 g d_1), d = 1 to 1/8 from a lattice start: the "
           "successive distances of each, the rates over the pairs both resolve, Delta_p = p_thermal - "
           "p_vibrated. Supported when Delta_p > t err in both fields (or every thermal distance is "
           "within its noise while the vibrated ones are resolved); not supported when Delta_p lies "
           "inside +-0.25 in both fields or < -t err in either.", ""]
    rows = []
    for fam, key in ((vib, "vibrated"), (th, "thermal")):
        for (hi, lo), v in sorted(r3[key].items(), reverse=True):
            rows.append([fam["name"], f"{fd(hi)} -> {fd(lo)}", pm(v["phi"]), pm(v["T"]), fmt(v["phi"].dof)])
        if fam["missing"]:
            rows.append([fam["name"], "missing: d = " + ", ".join(fd(d) for d in fam["missing"]), "", "", ""])
    out += md_table(["family", "pair", "D of phi", "D of T*", "nu"], rows) + [""]
    rows = []
    for f, x in r3["fields"].items():
        fv, ft = x["fits"]["vibrated"], x["fits"]["thermal"]
        rows.append([f, ", ".join(f"{fd(a)}->{fd(b)}" for a, b in x["common"]) or "none",
                     pm(fv.value()) if fv.ok else fv.why, pm(ft.value()) if ft.ok else ft.why,
                     pm(x["delta_p"]), fmt(x["delta_p"].dof), interval(x["delta_p"])])
    out += md_table(["field", "pairs both resolve", "p vibrated", "p thermal", "Delta_p ± err", "nu",
                     "t95 interval"], rows) + [""]
    out += [f"Verdict: {verdict_cell(r3['verdict'])}" + (f" ({r3['why']})." if r3["why"] else "."), "",
            "![floor test](figures/floor_test.png)", "",
            "(vector version: [figures/floor_test.svg](figures/floor_test.svg))", ""]
    return out


def item4_section(r4):
    out = ["## (4) a_0 against N at fixed d", "",
           "The dissipative family on bases of 5, 7.5 and 10 d at d = 1, 1/2, 1/4 (N = 300/d, 675/d, "
           "1200/d); one weighted fit ln a_0 = c_d + alpha ln N (a prefactor per d, alpha shared). An "
           "S_d leaves the fit when the column is not narrow (l > z_cm) or it convects (the rms of the "
           "x-dependent part of <u_z>(x, z), noise removed, not below 0.1 sqrt(T*_tot)). The crystal "
           "columns (slabs with phi >= 0.3) have no verdict.", ""]
    rows = []
    lab = dict(BASES)
    for r in r4["rows"]:
        if r["missing"]:
            rows.append([lab[r["family"]], fd(r["d"]), "", "", "missing: " + ", ".join(r["missing"])]
                        + [""] * 8)
            continue
        c = r["crystal"]
        rows.append([lab[r["family"]], fd(r["d"]), fmt(r["N"], 6), len(r["seeds"]), pm(r["a_0"]),
                     fmt(r["l_over_zcm"]), fmt(r["conv_ratio"]), fmt(r["conv_raw_ratio"]),
                     "yes" if r["in_fit"] else "no: " + "; ".join(r["checks"]),
                     pm(c["q6"]), pm(c["solid_fraction"]), pm(c["solid_layers"]),
                     ", ".join(sorted(r["seeds"]))])
    out += md_table(["base", "d [d_1]", "N", "seeds", "a_0 [d_1]", "l / z_cm",
                     "convection rms / sqrt(T*_tot)", "per-seed rms / sqrt(T*_tot) (upper bound)",
                     "in the fit", "q6 (phi >= 0.3)", "solid fraction (phi >= 0.3)", "solid layers",
                     "seed ids"], rows) + [""]
    f = r4["fit"]
    if f is not None:
        cd = ", ".join(f"c(d = {fd(d)}) = {fmt(f['coef'][j], 4)} ± {fmt(f['err'][j], 2)}"
                       for j, d in enumerate(r4["ds"]))
        out.append(f"Fit over {f['n']} S_d: alpha = {pm(r4['alpha'])} (nu {fmt(r4['alpha'].dof)}, "
                   f"chi2/dof {fmt(f['chi2_dof'])}, t95 interval {interval(r4['alpha'])}); {cd}.")
    else:
        out.append("No fit: too few S_d.")
    out.append(f"Verdict (t95 interval inside [{ALPHA_BAND[0]:g}, {ALPHA_BAND[1]:g}]): "
               f"{verdict_cell(r4['verdict'])}" + (f" ({r4['why']})." if r4["why"] else "."))
    lf = r4["along_fit"]
    out += ["", "Beside it, without a verdict: alpha along the family (l = 5 d, N ~ 1/d, d = "
            + ", ".join(fd(x["d"]) for x in r4["along"]) + "): "
            + (f"{pm(lf.value())} (nu {fmt(lf.dof)}, chi2/dof {fmt(lf.chi2_dof)})." if lf.ok
               else f"n/a ({lf.why})."), "", "![a_0 against N](figures/a0_N.png)", "",
            "(vector version: [figures/a0_N.svg](figures/a0_N.svg))", ""]
    return out


def report(a, item1_fams, res1, res2, vib, th, r3, r4, figs):
    tests = collect_tests(item1_fams, res1, res2, r3, r4)
    runs_v = {v for r in r4["rows"] for v in r["versions"]}
    fields_v = {sd["fields"]["code_version"] for f in (vib, th) for sd in f["sds"]}
    lfo_v = {x["code_version"] for x in r4["along"]}
    seeds = {s for f in (vib, th) for sd in f["sds"] for s in sd["fields"]["seeds"]}
    seeds |= {s for r in r4["rows"] for s in r["seeds"]}
    md = ["# The d -> 0 limit and what sets it: report of the beyond-the-paper study", "",
          "Generated by `tools/analysis/beyond.py` (`make beyond`) from the committed figure data of "
          "the extended and the paper reports and the files of the beyond study (no number here is "
          "typed by hand). Criteria: docs/CLAIMS.md, \"Tests of our own\", \"The d -> 0 limit and what "
          "sets it\", items (1) to (4), with version 4's rules (two one-sided tests; a fit's error "
          "with the degrees of freedom of the errors that set it). Values ± one standard error; nu "
          "the degrees of freedom of that error; t95 intervals in brackets. Units: lengths d_1, time "
          "sqrt(d_1/g), temperatures g d_1.", "", "## What it found", "",
          found_paragraph(tests, res1, item1_fams, r3, r4), "", "## The tests", ""]
    md += tests.table() + ["", "(Rows marked part: belong to the claim of the row above or below "
                           "them and are not counted.)", ""]
    md += provenance(item1_fams, a.study, runs_v, fields_v, lfo_v, seeds)
    md += item1_section(item1_fams, res1) + item2_section(item1_fams, res2)
    md += item3_section(vib, th, r3) + item4_section(r4)
    md += ["## Choices the criteria left open", ""] + ["- " + x for x in ASSUMPTIONS] + [""]
    md += ["## Files", "", "figures/: " + ", ".join(c for f in figs for c in f.csvs)
           + " (the figures' data; each begins with comment lines saying what it holds), "
           + ", ".join(f"{f.name}.png/.svg" for f in figs) + " (drawn by gnuplot from the CSVs alone "
           "with tools/analysis/beyond_gnuplot/), redraw.json (`tools/analysis/beyond.py --redraw "
           f"{a.out}` draws them again).", ""]
    return "\n".join(md)
