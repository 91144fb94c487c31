"""The four items of docs/CLAIMS.md's "The d -> 0 limit and what sets it" for tools/analysis/beyond.py:
the pre-registered design and bands, the committed reports' figure data (items 1 and 2), the
beyond study's files (items 3 and 4, through beyond_runs.py) and each item's statistics and
verdicts (through beyond_stats.py). No file is written here.

  import beyond_items as bi; fam, why = bi.committed_family(folder, "dissipative"); bi.item1(fam)
"""
import json
import math
import os
import re

import numpy as np

from tool_io import die  # tools/analysis/tool_io.py
import beyond_stats as bs
from beyond_stats import NAN, INF, Value, INCONCLUSIVE, SUPPORTED, NOT_SUPPORTED
import beyond_runs as br

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# ---- the pre-registered design and bands (docs/CLAIMS.md, "The d -> 0 limit and what sets it") ----
SMALL_D = 0.5  # version 4's range "for small d": pairs with both d <= 1/2
RATE_BAND = (0.25, 0.75)  # p about 1/2
FLOOR_PREDICTION = {"R_u": 0.5, "R_c": 0.5, "E": 1.5}  # the exponents the scaling predicts
EXPONENT_BAND = 0.25  # +- about each prediction (the band of item 1)
DELTA_P_BAND = 0.25  # the floor test: the rates agree within the band of item 1
ALPHA_BAND = (-0.75, -0.25)  # a_0 ~ N^alpha at fixed d: -1/2 +- 0.25
CONVECTION_MAX = 0.1  # the convection rms below 0.1 sqrt(T*_tot)
FLOOR_D = [1.0, 0.5, 0.25, 0.125]  # item 3's diameters
BASE_D = [1.0, 0.5, 0.25]  # item 4's diameters
VIBRATED, THERMAL = "dissipative", "dissipative_thermal"
BASES = [("dissipative", "l = 5 d"), ("dissipative_l7p5", "l = 7.5 d"), ("dissipative_l10", "l = 10 d")]
# item 1: (key, label, profile?, unit)
QUANTITIES = [("phi", "phi(z)", True, "1"), ("T", "T*(z)", True, "1"),
              ("I_d_over_d", "I_d/d", False, "m_1 g^(3/2) d_1^(-3/2)"),
              ("T_tot", "T*_tot", False, "g d_1"), ("a0_sqrt_d", "a_0 / d^(1/2)", False, "d_1^(1/2)"),
              ("omega_0", "omega_0", False, "sqrt(g/d_1)")]
FLOOR_RATIOS = [("R_u", "R_u = u_b / sqrt(T*_0)"), ("R_c", "R_c = omega tau_c"),
                ("E", "E = I_d (2 pi / omega) / ((3/2) (N/l^2) d^3 T*_tot)")]
LABEL = {"dissipative": "dissipative", "quasi_elastic": "quasi-elastic",
         "dissipative_thermal": "dissipative, thermal floor"}


def close(a, b):
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b))


def dtag(d):
    """The S_d's folder name (io::diameter_tag): d1, d2, d1_2, d1_16, d0p75."""
    if d >= 1 and abs(d - round(d)) < 1e-12:
        return f"d{round(d)}"
    if abs(1 / d - round(1 / d)) < 1e-9:
        return f"d1_{round(1 / d)}"
    return f"d{d:g}".replace(".", "p")


def dmin(a, b):
    """The smaller of two degrees of freedom, NaN when either is NaN."""
    return NAN if math.isnan(a) or math.isnan(b) else min(a, b)


def fmt(x, digits=3):
    if isinstance(x, Value):
        x = x.v
    if x is None or not math.isfinite(x):
        return "n/a" if x is None or math.isnan(x) else ("inf" if x > 0 else "-inf")
    return f"{x:.{digits}g}"


def fd(d):
    """A diameter with all its digits (0.03125)."""
    return f"{d:g}"


def pm(v, digits=3):
    """"x ± err" of a Value."""
    if not math.isfinite(v.v):
        return "n/a"
    return f"{fmt(v.v, digits)} ± {fmt(v.err, 2)}" if math.isfinite(v.err) else fmt(v.v, digits)


def interval(v):
    """The t95 interval of a Value, "[lo, hi]" ("n/a" without a finite t95 or error)."""
    k = bs.t95(v.dof)
    if not (math.isfinite(k) and math.isfinite(v.err) and math.isfinite(v.v)):
        return "n/a"
    return f"[{fmt(v.v - k * v.err)}, {fmt(v.v + k * v.err)}]"


# ---- the committed reports (items 1 and 2) -----------------------------------------------------

def read_csv(path, need):
    """The '#' comment lines and the rows (dicts of floats, keys the header names without units)
    of a figure CSV; exit 2 naming the file, line and column of what is missing or malformed."""
    if not os.path.isfile(path):
        die(f"{path}: missing")
    comments, rows, head = [], [], None
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip():
                continue
            if line.startswith("#"):
                comments.append(line[1:].strip())
                continue
            cells = line.split(",")
            if head is None:
                head = [c.split(" [")[0].strip() for c in cells]
                continue
            if len(cells) != len(head):
                die(f"{path}: line {n}: {len(cells)} cells, the header has {len(head)}")
            vals = []
            for h, c in zip(head, cells):
                try:
                    vals.append(float(c))
                except ValueError:
                    die(f"{path}: line {n}, column {h}: '{c}' is not a number")
            rows.append(dict(zip(head, vals)))
    if head is None:
        die(f"{path}: no header line")
    missing = [c for c in need if c not in head]
    if missing:
        die(f"{path}: column(s) {', '.join(missing)} missing (the header has {', '.join(head)})")
    return comments, rows


def md_tables(path):
    """The tables of a markdown file: (header cells, rows of cells); escaped \\| kept in cells."""
    if not os.path.isfile(path):
        return []
    out, head, rows = [], None, []
    for line in open(path).read().splitlines() + [""]:
        if line.startswith("|"):
            cells = [c.strip().replace("\x00", "|")
                     for c in line.replace("\\|", "\x00").strip().strip("|").split("|")]
            if head is None:
                head = cells
            elif not all(set(c) <= set("-:") for c in cells):
                rows.append(cells)
            continue
        if head is not None:
            out.append((head, rows))
        head, rows = None, []
    return out


def family_name(label):
    return label.strip().replace("-", "_")


def figure_families(folder):
    """The family of each index of the CSVs' family column: from redraw.json's legends (fam1,
    fam2, ...), else the REPORT.md beside the folder ("Families: a, b."); (names, source)."""
    rj = os.path.join(folder, "redraw.json")
    if os.path.isfile(rj):
        try:
            for f in json.load(open(rj)).get("figures", []):
                names = re.findall(r'fam(\d+)="([^"]*)"', f.get("legend", ""))
                if names:
                    return [family_name(n) for _, n in sorted(names, key=lambda x: int(x[0]))], rj
        except (ValueError, AttributeError):
            die(f"{rj}: not a JSON object with key figures")
    md = os.path.join(os.path.dirname(os.path.normpath(folder)), "REPORT.md")
    if os.path.isfile(md):
        m = re.search(r"Families: ([^.\n]*)\.", open(md).read())
        if m:
            return [family_name(n) for n in m.group(1).split(",")], md
    return ["dissipative", "quasi_elastic"], None


def sd_counts(folder):
    """Seeds and converged oscillator fits per (family, d) from the tables of the REPORT.md
    beside the figures folder (the steadiness table's `seeds`, the LFO table's `fits converged /
    seeds`)."""
    seeds, converged = {}, {}
    md = os.path.join(os.path.dirname(os.path.normpath(folder)), "REPORT.md")
    for head, rows in md_tables(md):
        if "family" not in head or "d [d_1]" not in head:
            continue
        i_f, i_d = head.index("family"), head.index("d [d_1]")
        for r in rows:
            try:
                key = (family_name(r[i_f]), float(r[i_d]))
                if "seeds" in head:
                    seeds[key] = int(r[head.index("seeds")])
                if "fits converged / seeds" in head:
                    converged[key] = int(r[head.index("fits converged / seeds")].split("/")[0])
            except (ValueError, IndexError):
                continue
    return seeds, converged, md if seeds else None


def lookup(table, name, d):
    """table[(name, d)] with d as the REPORT.md prints it (to 4 significant digits or more)."""
    return next((v for (n, x), v in table.items() if n == name and abs(x - d) <= 5e-4 * d), None)


def render_line(comments):
    return next((c for c in comments if c.startswith("render ")), "render unknown")


def check_errors(path, rows, cols, nan_ok=()):
    for i, r in enumerate(rows):
        for c in cols:
            e = r[c]
            if not (e >= 0) and not (c in nan_ok and math.isnan(e)):
                die(f"{path}: column {c}: {e} at family {r['family']:g}, d = {r['d']:g} (row {i + 1}); "
                    "errors must be finite and >= 0")


def committed_family(folder, name):
    """Family `name` of a committed report's figures folder: its S_d (decreasing d) with the
    profiles and the scalars of items (1) and (2); (None, reason) when the folder has no such family."""
    if not os.path.isdir(folder):
        die(f"{folder}: missing folder")
    names, names_src = figure_families(folder)
    p2, p3, p4 = (os.path.join(folder, f"fig{k}.csv") for k in (2, 3, 4))
    c2, fig2 = read_csv(p2, ["family", "d", "z", "phi", "phi_err", "T", "T_err"])
    c3, fig3 = read_csv(p3, ["family", "d", "N_per_area", "I_d_over_d", "I_d_over_d_err", "T_tot",
                             "T_tot_err"])
    c4, fig4 = read_csv(p4, ["family", "d", "a_0", "a_0_err", "omega_0", "omega_0_err"])
    check_errors(p2, fig2, ["phi_err", "T_err"])
    check_errors(p3, fig3, ["I_d_over_d_err", "T_tot_err"])
    check_errors(p4, fig4, ["a_0_err", "omega_0_err"], nan_ok=("omega_0_err",))
    if name not in names:
        return None, f"{folder} has no family {name} (it has {', '.join(names)})"
    k = names.index(name)
    seeds, converged, seeds_src = sd_counts(folder)
    joint = any("joint oscillator fit" in c for c in c4)
    sds = []
    for d in sorted({r["d"] for r in fig3 if r["family"] == k}, reverse=True):
        r3 = [r for r in fig3 if r["family"] == k and close(r["d"], d)][0]
        r4 = [r for r in fig4 if r["family"] == k and close(r["d"], d)]
        r2 = sorted((r for r in fig2 if r["family"] == k and close(r["d"], d)), key=lambda r: r["z"])
        if len(r4) != 1 or len(r2) < 2:
            die(f"{p4 if len(r4) != 1 else p2}: no rows of family {k} ({name}) at d = {d:g}")
        r4 = r4[0]
        n = lookup(seeds, name, d)
        dof = n - 1 if n else NAN
        # omega_0's dof: the joint fit's error is asymptotic (Fisher information: infinite, as
        # claims::add_lfo); a mean over converged per-seed fits has converged - 1
        odof = INF if joint else (lookup(converged, name, d) or n or 0) - 1 if n else NAN
        z = [r["z"] for r in r2]
        sds.append({
            "d": d, "seeds": n, "dof": dof, "N_per_area": r3["N_per_area"],
            "prof": {"phi": bs.Profile(z, [r["phi"] for r in r2], [r["phi_err"] for r in r2]),
                     "T": bs.Profile(z, [r["T"] for r in r2], [r["T_err"] for r in r2])},
            "I_d_over_d": Value(r3["I_d_over_d"], r3["I_d_over_d_err"], dof),
            "T_tot": Value(r3["T_tot"], r3["T_tot_err"], dof),
            "a_0": Value(r4["a_0"], r4["a_0_err"], dof),
            "a0_sqrt_d": Value(r4["a_0"] / math.sqrt(d), r4["a_0_err"] / math.sqrt(d), dof),
            "omega_0": Value(r4["omega_0"], r4["omega_0_err"], odof if odof >= 1 else NAN)})
    if not sds:
        return None, f"{p3} has no rows of family {k} ({name})"
    return {"name": name, "folder": folder, "render": render_line(c3), "names_source": names_src,
            "seeds_source": seeds_src,
            "omega_source": "the joint oscillator fit over the S_d's seeds (dof infinite)" if joint
            else "the mean over converged per-seed oscillator fits (dof converged - 1)",
            "sds": sds}, ""


def read_reference(ref_dir, family):
    path = os.path.join(ref_dir, family + ".json")
    if not os.path.isfile(path):
        die(f"{path}: missing (the reference of family {family})")
    try:
        j = json.load(open(path))
    except ValueError as e:
        die(f"{path}: not JSON ({e})")
    for key in ("A", "omega", "d"):
        if not isinstance(j.get(key), (int, float)) or not j[key] > 0:
            die(f"{path}: key {key}: must be a number > 0")
    return j


# ---- item (1): successive distances and differences, their rate and the limit -------------------

def neighbour_pairs(fam, key, profile):
    """The pairs of neighbouring S_d with the distance (profiles) or |difference| (scalars) and
    whether it is resolved (D > 0; |Delta| > t95 err) and in the fit (also both d <= 1/2)."""
    out = []
    for a, b in zip(fam["sds"], fam["sds"][1:]):
        if profile:
            dist = bs.pair_distances(a["prof"], b["prof"])[key]
            v, sign = Value(dist["l2"], dist["l2_err"], dmin(a["dof"], b["dof"])), 1
            resolved = v.v > 0
        else:
            delta = bs.difference(a[key], b[key])
            v, sign = Value(abs(delta.v), delta.err, delta.dof), np.sign(delta.v)
            resolved = bool(abs(delta.v) > bs.t95(delta.dof) * delta.err)
        in_range = a["d"] <= SMALL_D * (1 + 1e-12) and b["d"] <= SMALL_D * (1 + 1e-12)
        out.append({"d_hi": a["d"], "d_lo": b["d"], "d": math.sqrt(a["d"] * b["d"]), "value": v,
                    "sign": sign, "resolved": resolved, "in_fit": bool(in_range and resolved)})
    return out


def rate_of(pairs, profile):
    """The rate p of a weighted log-log fit over the pairs marked in_fit."""
    used = [p for p in pairs if p["in_fit"]]
    r = {"pairs": pairs, "used": used, "fit": None, "p": Value(NAN), "sign_change": False, "why": ""}
    if len(used) < 2:
        r["why"] = f"{len(used)} resolved pair(s) with both d <= 1/2: no rate"
        return r
    lf = bs.LogFit([p["d"] for p in used], [p["value"].v for p in used],
                   [p["value"].err for p in used], [p["value"].dof for p in used])
    if not lf.ok:
        r["why"] = "no rate: " + lf.why
        return r
    r["fit"], r["p"] = lf, lf.value()
    if not profile and len({p["sign"] for p in used}) > 1:
        r["sign_change"] = True
        r["why"] = "Delta changes sign over the fitted pairs: the model X_0 + C d^p does not apply"
    return r


def rate_verdict(r):
    if r["fit"] is None or r["sign_change"]:
        return INCONCLUSIVE, r["why"]
    p = r["p"]
    why = "" if math.isfinite(bs.t95(p.dof)) else "the rate's error has no degrees of freedom"
    return bs.interval_verdict(p.v, p.err, *RATE_BAND, bs.t95(p.dof)), why


def limit_of(fam, key, profile, r):
    """X_0 from the two smallest d with the rate of r: a Value (scalars) or, for a profile, the
    arrays (z, X_0, err) and the relative distance of the smallest S_d's profile from it."""
    out = {"value": Value(NAN), "why": "", "profile": None}
    if len(fam["sds"]) < 2:
        out["why"] = "fewer than two S_d"
        return out
    a, b = fam["sds"][-2], fam["sds"][-1]
    if r["fit"] is None or r["sign_change"]:
        out["why"] = "no limit: " + r["why"]
        return out
    if not r["p"].v > 0:
        out["why"] = "no limit: p <= 0 (the sequence does not converge)"
        return out
    if not profile:
        out["value"] = bs.extrapolate(a[key], b[key], a["d"], b["d"], r["p"])
        lack = [fd(s["d"]) for s in (a, b) if not s[key].ok()]
        if lack:
            out["why"] = f"no limit: no {key} at d = {', '.join(lack)}"
        return out
    mask = bs.dense_mask(a["prof"]["phi"], b["prof"]["phi"]) if key == "T" else None
    x0, err = bs.extrapolate_profile(a["prof"][key], b["prof"][key], a["d"], b["d"], r["p"], mask)
    last = b["prof"][key].y
    ok = np.isfinite(x0)
    norm = float(np.sqrt(np.sum(x0[ok] ** 2)))
    out["profile"] = (b["prof"][key].z, x0, err)
    out["value"] = Value(float(np.sqrt(np.sum((last[ok] - x0[ok]) ** 2))) / norm if norm > 0 else NAN)
    return out


def item1(fam):
    """Every quantity of item (1) for one family: pairs, rate, verdict and limit."""
    res = {}
    for key, label, profile, _ in QUANTITIES:
        r = rate_of(neighbour_pairs(fam, key, profile), profile)
        r["verdict"], r["verdict_why"] = rate_verdict(r)
        r["limit"] = limit_of(fam, key, profile, r)
        res[key] = r
    return res


# ---- item (2): the floor layer ------------------------------------------------------------------

def floor_layer_sd(sd, ref):
    """R_u, R_c and E of one S_d at the lowest slab with phi >= 0.01 (errors to first order,
    dof those of the S_d's seeds)."""
    phi, T = sd["prof"]["phi"], sd["prof"]["T"]
    d, dof = sd["d"], sd["dof"]
    idx = np.nonzero(phi.y >= bs.PHI_MIN_FOR_T)[0]
    row = {"d": d, "z0": NAN, "phi0": Value(NAN), "T0": Value(NAN)}
    if len(idx) == 0 or not T.y[idx[0]] > 0:
        row.update({k: Value(NAN) for k, _ in FLOOR_RATIOS})
        return row
    i = idx[0]
    ph, ph_e, T0, T0_e = phi.y[i], phi.err[i], T.y[i], T.err[i]
    A, w = ref["A"] * d / ref["d"], ref["omega"] * (d / ref["d"]) ** -0.5
    g0 = (1 - ph / 2) / (1 - ph) ** 3  # Carnahan-Starling
    dln_phig0 = 1 / ph - 1 / (2 - ph) + 3 / (1 - ph)  # d ln(phi g0) / d phi
    nu_E = 24 * ph * g0 * math.sqrt(T0 / math.pi) / d
    Ru, Rc = A * w / math.sqrt(T0), w / nu_E
    I_d, I_e = sd["I_d_over_d"].v * d, sd["I_d_over_d"].err * d
    Tt = sd["T_tot"]
    E = I_d * (2 * math.pi / w) / (1.5 * sd["N_per_area"] * d ** 3 * Tt.v)
    row.update({"z0": float(phi.z[i]), "phi0": Value(ph, ph_e, dof), "T0": Value(T0, T0_e, dof),
                "u_b": A * w, "omega": w,
                "R_u": Value(Ru, Ru * 0.5 * T0_e / T0, dof),
                "R_c": Value(Rc, Rc * math.hypot(dln_phig0 * ph_e, 0.5 * T0_e / T0), dof),
                "E": Value(E, E * math.hypot(I_e / I_d, Tt.err / Tt.v), dof)})
    return row


def item2(fam, ref):
    rows = [floor_layer_sd(sd, ref) for sd in fam["sds"]]
    fits = {}
    for key, _ in FLOOR_RATIOS:
        pts = [r for r in rows if r["d"] <= SMALL_D * (1 + 1e-12) and r[key].ok()]
        lf = bs.LogFit([r["d"] for r in pts], [r[key].v for r in pts], [r[key].err for r in pts],
                       [r[key].dof for r in pts])
        pred = FLOOR_PREDICTION[key]
        v = lf.value() if lf.ok else Value(NAN)
        verdict = bs.interval_verdict(v.v, v.err, pred - EXPONENT_BAND, pred + EXPONENT_BAND,
                                      bs.t95(v.dof))
        fits[key] = {"fit": lf, "value": v, "n": len(pts), "verdict": verdict,
                     "why": "" if lf.ok else lf.why + " with d <= 1/2"}
    return {"rows": rows, "fits": fits}


# ---- item (3): the floor test -------------------------------------------------------------------

def study_family(study, name, diameters):
    """The family's S_d of the beyond study that have a FIELDS.h5 (the rest listed as missing)."""
    sds, missing = [], []
    for d in diameters:
        path = os.path.join(study, name, dtag(d), "FIELDS.h5")
        if not os.path.isfile(path):
            missing.append(d)
            continue
        try:
            f = br.read_fields(path)
        except br.BadFile as e:
            die(str(e))
        sds.append({"d": d, "dof": f["n_seeds"] - 1 if f["n_seeds"] > 1 else NAN, "fields": f,
                    "prof": {"phi": f["phi"], "T": f["T"]}})
    return {"name": name, "sds": sds, "missing": missing}


def design_pairs(fam, diameters):
    """The successive distances over the design's neighbouring diameters both present."""
    by_d = {sd["d"]: sd for sd in fam["sds"]}
    out = {}
    for hi, lo in zip(diameters, diameters[1:]):
        if hi in by_d and lo in by_d:
            a, b = by_d[hi], by_d[lo]
            dist = bs.pair_distances(a["prof"], b["prof"])
            out[(hi, lo)] = {f: Value(dist[f]["l2"], dist[f]["l2_err"], dmin(a["dof"], b["dof"]))
                             for f in ("phi", "T")}
    return out


def missing_text(*fams):
    parts = [f"{f['name']} d = {', '.join(fd(d) for d in f['missing'])}" for f in fams if f["missing"]]
    return "S_d missing: " + "; ".join(parts) if parts else ""


def item3(vib, th):
    """Delta_p = p_thermal - p_vibrated per field over the pairs both families resolve, and the
    verdict of docs/CLAIMS.md item (3)."""
    pairs = list(zip(FLOOR_D, FLOOR_D[1:]))
    pv, pt = design_pairs(vib, FLOOR_D), design_pairs(th, FLOOR_D)
    fields = {}
    for f in ("phi", "T"):
        common = [k for k in pairs if k in pv and k in pt and pv[k][f].v > 0 and pt[k][f].v > 0]
        fits = {}
        for name, P in (("vibrated", pv), ("thermal", pt)):
            lf = bs.LogFit([math.sqrt(a * b) for a, b in common], [P[k][f].v for k in common],
                           [P[k][f].err for k in common], [P[k][f].dof for k in common])
            fits[name] = lf
        ok = fits["vibrated"].ok and fits["thermal"].ok
        dp = bs.difference(fits["thermal"].value(), fits["vibrated"].value()) if ok else Value(NAN)
        fields[f] = {"common": common, "fits": fits, "delta_p": dp, "k": bs.t95(dp.dof)}
    complete = all(k in pv and k in pt for k in pairs)
    thermal_flat = complete and all(pt[k][f].v == 0 for k in pairs for f in ("phi", "T"))
    vib_resolved = complete and all(pv[k][f].v > 0 for k in pairs for f in ("phi", "T"))
    faster = all(math.isfinite(x["k"]) and x["delta_p"].v > x["k"] * x["delta_p"].err
                 for x in fields.values())
    agree = all(bs.equivalence_verdict(x["delta_p"].v, x["delta_p"].err, x["k"], DELTA_P_BAND)
                == SUPPORTED for x in fields.values())
    slower = any(math.isfinite(x["k"]) and x["delta_p"].v < -x["k"] * x["delta_p"].err
                 for x in fields.values())
    supported, not_supported = faster or (thermal_flat and vib_resolved), agree or slower
    why = missing_text(vib, th)
    if why:
        verdict = INCONCLUSIVE
    elif supported and not_supported:
        verdict, why = INCONCLUSIVE, "Delta_p > t err and inside +-0.25 in both fields at once"
    elif supported:
        verdict = SUPPORTED
        why = "every thermal distance within its noise" if not faster else ""
    elif not_supported:
        verdict = NOT_SUPPORTED
    else:
        verdict = INCONCLUSIVE
        short = [f for f, x in fields.items() if len(x["common"]) < 2]
        if short:
            why = "fewer than two pairs resolved in both families for " + ", ".join(short)
    return {"pairs": pairs, "vibrated": pv, "thermal": pt, "fields": fields, "verdict": verdict,
            "why": why}


# ---- item (4): a_0 against N at fixed d -----------------------------------------------------------

def base_sd(study, name, d, stride):
    """One S_d of item (4): N, l, a_0, z_cm, T*_tot, the convection check and the crystal."""
    sd_dir = os.path.join(study, name, dtag(d))
    row = {"family": name, "d": d, "missing": [], "checks": [], "versions": set(), "seeds": []}
    fields = lfo = None
    try:
        if os.path.isfile(os.path.join(sd_dir, "FIELDS.h5")):
            fields = br.read_fields(os.path.join(sd_dir, "FIELDS.h5"))
        if os.path.isfile(os.path.join(sd_dir, "LFO.h5")):
            lfo = br.read_lfo(os.path.join(sd_dir, "LFO.h5"))
        runs = br.read_runs(sd_dir) if os.path.isdir(sd_dir) else []
    except br.BadFile as e:
        die(str(e))
    for what, have in (("FIELDS.h5", fields), ("LFO.h5", lfo), ("RUN.h5", runs)):
        if not have:
            row["missing"].append(what)
    if row["missing"]:
        return row
    T_tot = fields["T_tot"]
    conv = br.convection(runs)
    row.update({"N": lfo["N"], "l": lfo["l"], "a_0": lfo["a_0"], "z_cm": lfo["z_cm"],
                "l_over_zcm": lfo["l"] / lfo["z_cm"], "T_tot": T_tot, "conv": conv,
                "conv_ratio": conv["rms"] / math.sqrt(T_tot.v),
                "conv_raw_ratio": conv["rms_raw_seeds"] / math.sqrt(T_tot.v),
                "crystal": br.crystal(runs, stride), "seeds": fields["seeds"],
                "versions": {fields["code_version"], lfo["code_version"]}
                | {r["code_version"] for r in runs}})
    if not row["l_over_zcm"] <= 1:
        row["checks"].append(f"l / z_cm = {fmt(row['l_over_zcm'])} > 1")
    if not row["conv_ratio"] < CONVECTION_MAX:
        row["checks"].append(f"convection rms = {fmt(row['conv_ratio'])} sqrt(T*_tot) >= 0.1")
    return row


def alpha_fit(rows):
    """ln a_0 = c_d + alpha ln N over the rows (a prefactor per d, alpha shared)."""
    ds = sorted({r["d"] for r in rows}, reverse=True)
    if not rows:
        return None, ds
    X = np.array([[1.0 if close(r["d"], d) else 0.0 for d in ds] + [math.log(r["N"])] for r in rows])
    y = np.log([r["a_0"].v for r in rows])
    s = np.array([r["a_0"].err / r["a_0"].v for r in rows])
    if not np.all(s > 0):
        return None, ds
    return bs.weighted_fit(X, y, s, [r["a_0"].dof for r in rows]), ds


def item4(study, stride):
    rows = [base_sd(study, name, d, stride) for name, _ in BASES for d in BASE_D]
    fit_rows = [r for r in rows if not r["missing"] and not r["checks"]]
    f, ds = alpha_fit(fit_rows)
    alpha = Value(f["coef"][-1], f["err"][-1], f["coef_dof"][-1]) if f else Value(NAN)
    missing = [f"{r['family']} d = {fd(r['d'])} ({', '.join(r['missing'])})" for r in rows if r["missing"]]
    if missing:
        verdict, why = INCONCLUSIVE, "S_d missing: " + "; ".join(missing)
    elif f is None or not math.isfinite(alpha.err):
        verdict, why = INCONCLUSIVE, "no fit: too few S_d pass the checks"
    else:
        verdict = bs.interval_verdict(alpha.v, alpha.err, *ALPHA_BAND, bs.t95(alpha.dof))
        why = "" if math.isfinite(bs.t95(alpha.dof)) else "alpha's error has no degrees of freedom"
    for r in rows:
        r["in_fit"] = r in fit_rows
    # beside it, without a verdict: alpha along the family (l = 5 d, N ~ 1/d) over its S_d
    along = []
    for d in FLOOR_D:
        p = os.path.join(study, VIBRATED, dtag(d), "LFO.h5")
        if os.path.isfile(p):
            try:
                along.append(br.read_lfo(p))
            except br.BadFile as e:
                die(str(e))
    lf = bs.LogFit([x["N"] for x in along], [x["a_0"].v for x in along],
                   [x["a_0"].err for x in along], [x["a_0"].dof for x in along])
    return {"rows": rows, "fit": f, "ds": ds, "alpha": alpha, "verdict": verdict, "why": why,
            "along": along, "along_fit": lf}
