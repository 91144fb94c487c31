#!/usr/bin/python3
"""Packing fraction and bond-orientational order (Steinhardt q6) in horizontal slabs.

  order_profile.py RUN.h5 [RUN.h5 ...] --csv-dir DIR [--slab 0.05 1] [--neighbours 12 | --cutoff 1.4]
                   [--snapshots window|all] [--q6-solid 0.5] [--bond-dot 0.7] [--bond-min 7]

For every snapshot of /particles/all/position (by default those of the measurement window,
t >= t_eq; `--snapshots all` takes every one) each particle gets
  - its neighbours: the 12 nearest (default; the first shell of a close packing, defined at
    every density, so q6 has the same meaning in the bed and in the gas) or, with --cutoff RC,
    every particle within RC d (RC = 1.4 is the first minimum of g(r) of the dense hard-sphere
    fluid; in a dilute gas this leaves one or two neighbours and q6 then means little);
  - the local Steinhardt order q6(i) = sqrt(4 pi / 13 sum_m |q6m(i)|^2), q6m(i) = the mean of
    Y6m(r_ij) over its neighbours (scipy.special.sph_harm): 0.5745 for a perfect FCC crystal,
    0.4848 for HCP, about 0.29 (1/sqrt(12)) for uncorrelated directions, 0.35-0.45 in a dense
    liquid;
  - the averaged q6bar(i) of Lechner and Dellago (2008): q6m averaged over i and its neighbours
    before the modulus (sharper between liquid and crystal: about 0.2-0.3 in a liquid, 0.5 and
    more in FCC, 0.45 in HCP);
  - the bond criterion of ten Wolde, Ruiz-Montero and Frenkel (1996): the bond i-j is "solid"
    when the normalised q6m vectors have Re sum_m q6m(i) q6m(j)* / (|q6(i)| |q6(j)|) > BOND_DOT
    (0.7); the particle is solid when at least BOND_MIN (7) of its bonds are; solid particles
    joined by a neighbour bond form clusters (the largest one is reported per snapshot).
The box is periodic in x and y with side l (attribute l) and open in z: a scipy cKDTree with
boxsize (l, l, Lz), Lz larger than twice the column plus l so that no z image is ever nearer
than a real neighbour. Particles are binned by their centre into slabs of height SLAB d
(--slab, several values for several tables; 0.05 = d/20), from z = 0.

Per run and slab height, a CSV <family>_<dtag>_seed<k>_slab<SLAB>.csv (family/dtag/seed from the
path results/.../<family>/<dtag>/seed<k>/RUN.h5, else the file name) with per slab: z_lo, z_hi,
z; phi_snap, the packing fraction from the exact sphere-slab volumes of the snapshots
(sum V_i(slab) / (l^2 dz n_snapshots)); phi_prof, the packing fraction of /profiles over the
measurement window (sum of the blocks' volumes / (l^2 dz_run sum of block_samples), the
coarsegrain rule), averaged over the run slabs the slab overlaps (so at the run's resolution
dz_run, repeated over the finer slabs); n (particle centres per snapshot), mean q6, mean q6bar,
the fraction with q6 > Q6_SOLID and the fraction solid by the bond criterion.
On stdout one JSON object: per run the snapshots used, the densest slab, the bed (slabs of 2 d
where the snapshot's phi >= --phi-dense, default 0.55, the melting density of hard spheres)
and per snapshot its mean q6, q6bar and solid fractions and the largest solid cluster.
Exit code 0 on success, 2 for bad input (the message names the file and the dataset), 1 when
a computation fails.
"""
import argparse
import json
import math
import os
import sys

try:
    import h5py
    import numpy as np
    from scipy.spatial import cKDTree
    from scipy.special import sph_harm
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
except ImportError as e:  # pragma: no cover
    sys.stderr.write("order_profile.py: needs numpy, scipy and h5py (%s)\n" % e)
    sys.exit(1)

L6 = 6
Q6_FCC = 0.57452
Q6_HCP = 0.48476


class BadInput(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Bond-orientational order
# ---------------------------------------------------------------------------------------------

def _wrap(x, L):
    y = np.mod(x, L)
    y[y >= L] = 0.0
    return y


def neighbour_bonds(pos, box, periodic, n_neigh=12, cutoff=None):
    """Directed bonds (i, j, r_ij) of every particle to its neighbours.

    pos [N][3]; box [3] side lengths (used in the periodic directions only); periodic [3] bools.
    n_neigh nearest neighbours (cutoff None) or all within cutoff. r_ij = x_j - x_i by the
    minimum image in the periodic directions."""
    pos = np.asarray(pos, float)
    N = len(pos)
    if N < 2:
        raise ValueError("need at least 2 particles")
    p = pos.copy()
    bs = np.empty(3)
    for k in range(3):
        if periodic[k]:
            if not box[k] > 0:
                raise ValueError("periodic side %d must be > 0" % k)
            p[:, k] = _wrap(p[:, k], box[k])
            bs[k] = box[k]
        else:
            lo, hi = p[:, k].min(), p[:, k].max()
            span = hi - lo
            extra = sum(box[j] for j in range(3) if periodic[j]) + 1.0
            bs[k] = 2.0 * span + extra + (cutoff if cutoff else 0.0) + 1.0
            p[:, k] = p[:, k] - lo
    tree = cKDTree(p, boxsize=bs)
    if cutoff is None:
        if n_neigh >= N:
            raise ValueError("n_neigh = %d needs more than %d particles" % (n_neigh, N))
        _, idx = tree.query(p, k=n_neigh + 1)
        isself = idx == np.arange(N)[:, None]
        noself = ~isself.any(1)  # a duplicate at distance 0 came first: drop the farthest instead
        isself[noself, -1] = True
        i = np.repeat(np.arange(N), n_neigh)
        j = idx[~isself].reshape(N, n_neigh).ravel()
    else:
        pairs = tree.query_pairs(cutoff, output_type="ndarray")
        if len(pairs) == 0:
            return np.zeros(0, int), np.zeros(0, int), np.zeros((0, 3)), N
        i = np.r_[pairs[:, 0], pairs[:, 1]]
        j = np.r_[pairs[:, 1], pairs[:, 0]]
    r = p[j] - p[i]
    for k in range(3):
        if periodic[k]:
            r[:, k] -= bs[k] * np.round(r[:, k] / bs[k])
    return i, j, r, N


def ylm6(r):
    """Y_6m(r) for m = 0..6, complex [B][7] (negative m follow from Y_l,-m = (-1)^m Y_lm*)."""
    x, y, z = r[:, 0], r[:, 1], r[:, 2]
    rr = np.sqrt(x * x + y * y + z * z)
    rr[rr == 0] = 1.0
    polar = np.arccos(np.clip(z / rr, -1.0, 1.0))
    azim = np.arctan2(y, x)
    return np.stack([sph_harm(m, L6, azim, polar) for m in range(L6 + 1)], axis=1)


def _norm2(q):
    """sum over m = -6..6 of |q_6m|^2 from m >= 0."""
    a = np.abs(q) ** 2
    return a[:, 0] + 2.0 * a[:, 1:].sum(1)


def _dot(qa, qb):
    """Re sum_m qa_m qb_m^* over m = -6..6 from m >= 0."""
    return (qa[:, 0] * np.conj(qb[:, 0])).real + 2.0 * (qa[:, 1:] * np.conj(qb[:, 1:])).real.sum(1)


def order_parameters(pos, box, periodic, n_neigh=12, cutoff=None, bond_dot=0.7, bond_min=7):
    """Per particle: q6, q6bar, number of neighbours, solid (bond criterion), and the bonds.

    Returns a dict of arrays (q6, q6bar, nb, n_solid_bonds, solid) and the cluster sizes of
    solid particles (sorted, largest first)."""
    i, j, r, N = neighbour_bonds(pos, box, periodic, n_neigh, cutoff)
    nb = np.bincount(i, minlength=N).astype(float)
    Y = ylm6(r) if len(i) else np.zeros((0, L6 + 1), complex)
    q = np.zeros((N, L6 + 1), complex)
    for m in range(L6 + 1):
        q[:, m] = np.bincount(i, weights=Y[:, m].real, minlength=N) + \
            1j * np.bincount(i, weights=Y[:, m].imag, minlength=N)
    has = nb > 0
    q[has] /= nb[has, None]
    q6 = np.sqrt(4.0 * math.pi / 13.0 * _norm2(q))
    q6[~has] = np.nan
    # Lechner-Dellago average over the particle and its neighbours
    qs = q.copy()
    for m in range(L6 + 1):
        qs[:, m] += np.bincount(i, weights=q[j, m].real, minlength=N) + \
            1j * np.bincount(i, weights=q[j, m].imag, minlength=N)
    qs /= (nb + 1.0)[:, None]
    q6bar = np.sqrt(4.0 * math.pi / 13.0 * _norm2(qs))
    q6bar[~has] = np.nan
    # ten Wolde-Frenkel bonds
    n2 = np.sqrt(_norm2(q))
    n2[n2 == 0] = np.inf
    if len(i):
        d6 = _dot(q[i], q[j]) / (n2[i] * n2[j])
        sb = d6 > bond_dot
        nsb = np.bincount(i[sb], minlength=N)
    else:
        sb = np.zeros(0, bool)
        nsb = np.zeros(N, int)
    solid = nsb >= bond_min
    # clusters of solid particles joined by a neighbour bond
    keep = solid[i] & solid[j] if len(i) else np.zeros(0, bool)
    sizes = []
    if solid.any():
        idx = np.where(solid)[0]
        remap = -np.ones(N, int)
        remap[idx] = np.arange(len(idx))
        a, b = remap[i[keep]], remap[j[keep]]
        g = coo_matrix((np.ones(len(a)), (a, b)), shape=(len(idx), len(idx)))
        nc, lab = connected_components(g, directed=True, connection="weak")
        sizes = sorted(np.bincount(lab).tolist(), reverse=True)
    return {"q6": q6, "q6bar": q6bar, "nb": nb, "n_solid_bonds": nsb, "solid": solid,
            "cluster_sizes": sizes}


# ---------------------------------------------------------------------------------------------
# Slabs
# ---------------------------------------------------------------------------------------------

def sphere_slab_volumes(zc, R, s, K):
    """Volume of each sphere (centre height zc, radius R) in the slabs [k s, (k+1) s), k < K.

    Returns [K] summed over the spheres (volume below 0 or above K s is dropped)."""
    zc = np.asarray(zc, float)
    k0 = np.floor((zc - R) / s).astype(int)
    nk = int(math.ceil(2 * R / s)) + 2
    out = np.zeros(K)
    F = lambda u: R * R * u - u ** 3 / 3.0
    for o in range(nk):
        k = k0 + o
        a = np.clip(k * s - zc, -R, R)
        b = np.clip((k + 1) * s - zc, -R, R)
        v = math.pi * (F(b) - F(a))
        ok = (k >= 0) & (k < K) & (v > 0)
        out += np.bincount(k[ok], weights=v[ok], minlength=K)[:K]
    return out


def run_tag(path):
    parts = os.path.abspath(path).split(os.sep)
    if len(parts) >= 4 and parts[-2].startswith("seed"):
        return "%s_%s_%s" % (parts[-4], parts[-3], parts[-2])
    return os.path.splitext(os.path.basename(path))[0]


def _attr(f, path, name):
    if name not in f.attrs:
        raise BadInput("%s: root attribute '%s' missing (not a RUN.h5 of simulate?)" % (path, name))
    v = f.attrs[name]
    return v.decode() if isinstance(v, bytes) else v


def read_run(path):
    if not os.path.isfile(path):
        raise BadInput("%s: no such file" % path)
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise BadInput("%s: not a readable HDF5 file (%s)" % (path, e))
    with f:
        r = {"path": path}
        for k in ("d", "l", "N", "t_eq", "t_meas"):
            r[k] = float(_attr(f, path, k))
        r["seed"] = int(_attr(f, path, "seed")) if "seed" in f.attrs else -1
        r["code_version"] = str(_attr(f, path, "code_version")) if "code_version" in f.attrs else ""
        if not (r["d"] > 0 and r["l"] > 0 and r["N"] >= 13):
            raise BadInput("%s: d = %g, l = %g must be > 0 and N = %g >= 13" % (path, r["d"], r["l"], r["N"]))
        if "particles/all/position/value" not in f:
            raise BadInput("%s: dataset /particles/all/position/value missing" % path)
        ds = f["particles/all/position/value"]
        if ds.ndim != 3 or ds.shape[2] != 3 or ds.shape[1] != int(r["N"]):
            raise BadInput("%s: /particles/all/position/value has shape %s, expected [T][N=%d][3]"
                           % (path, ds.shape, int(r["N"])))
        r["snap_t"] = f["particles/all/position/time"][:]
        if len(r["snap_t"]) != ds.shape[0]:
            raise BadInput("%s: /particles/all/position/time and value differ in length" % path)
        r["positions"] = ds[:]
        if not np.isfinite(r["positions"]).all():
            raise BadInput("%s: /particles/all/position/value holds non-finite values" % path)
        r["events_pair"] = int(f.attrs["events_pair"]) if "events_pair" in f.attrs else -1
        r["prof"] = None
        if "profiles" in f:
            p = f["profiles"]
            try:
                r["prof"] = {"z_lo": float(p.attrs["z_lo"]), "dz": float(p.attrs["dz"]),
                             "t0": p["block_t0"][:], "ns": p["block_samples"][:], "vol": p["volume"][:]}
            except KeyError as e:
                raise BadInput("%s: /profiles incomplete (%s)" % (path, e))
            if r["prof"]["vol"].shape[0] != len(r["prof"]["t0"]) or not r["prof"]["dz"] > 0:
                raise BadInput("%s: /profiles: volume rows differ from block_t0 or dz <= 0" % path)
    return r


def profile_phi(r):
    """phi of /profiles over the measurement window at the run's resolution: (z_edges, phi)."""
    P = r["prof"]
    if P is None:
        return None
    sel = P["t0"] >= r["t_eq"] - 1e-9
    ns = P["ns"][sel].sum()
    if ns < 1:
        return None
    phi = P["vol"][sel].sum(0) / (r["l"] ** 2 * P["dz"] * ns)
    edges = P["z_lo"] + np.arange(len(phi) + 1) * P["dz"]
    return edges, phi


def rebin_overlap(edges, vals, new_edges):
    """Overlap-weighted mean of a piecewise-constant profile over new slabs."""
    out = np.full(len(new_edges) - 1, np.nan)
    for k in range(len(new_edges) - 1):
        a, b = new_edges[k], new_edges[k + 1]
        lo = max(np.searchsorted(edges, a, "right") - 1, 0)
        hi = min(np.searchsorted(edges, b, "left"), len(vals))
        if hi <= lo:
            continue
        e0 = np.clip(edges[lo:hi], a, b)
        e1 = np.clip(edges[lo + 1:hi + 1], a, b)
        w = e1 - e0
        if w.sum() > 0:
            out[k] = float((vals[lo:hi] * w).sum() / w.sum())
    return out


def analyse_run(path, args):
    r = read_run(path)
    d, l, N = r["d"], r["l"], int(r["N"])
    t = r["snap_t"]
    if args.snapshots == "window":
        use = np.where(t >= r["t_eq"] - 1e-9)[0]
    else:
        use = np.arange(len(t))
    if len(use) == 0:
        raise BadInput("%s: no snapshot at t >= t_eq = %g (use --snapshots all)" % (path, r["t_eq"]))
    zmax = float(r["positions"][use, :, 2].max()) + d
    slabs = {}
    for s_d in args.slab:
        s = s_d * d
        K = int(math.ceil(zmax / s))
        slabs[s_d] = {"s": s, "K": K, "vol": np.zeros(K), "n": np.zeros(K), "q6": np.zeros(K),
                      "q6bar": np.zeros(K), "q6hi": np.zeros(K), "solid": np.zeros(K)}
    per_snap = []
    R = 0.5 * d
    cut = args.cutoff * d if args.cutoff else None
    for it in use:
        pos = r["positions"][it]
        if (pos[:, 2] < -d).any():
            raise BadInput("%s: snapshot t = %g has a particle below the floor (z < -d)" % (path, t[it]))
        o = order_parameters(pos, (l, l, 0.0), (True, True, False), args.neighbours, cut,
                             args.bond_dot, args.bond_min)
        z = pos[:, 2]
        q6 = np.nan_to_num(o["q6"], nan=0.0)
        q6b = np.nan_to_num(o["q6bar"], nan=0.0)
        valid = np.isfinite(o["q6"])
        for s_d, S in slabs.items():
            k = np.clip(np.floor(z / S["s"]).astype(int), 0, S["K"] - 1)
            S["vol"] += sphere_slab_volumes(z, R, S["s"], S["K"])
            S["n"] += np.bincount(k[valid], minlength=S["K"])
            S["q6"] += np.bincount(k[valid], weights=q6[valid], minlength=S["K"])
            S["q6bar"] += np.bincount(k[valid], weights=q6b[valid], minlength=S["K"])
            S["q6hi"] += np.bincount(k[valid], weights=(q6[valid] > args.q6_solid).astype(float), minlength=S["K"])
            S["solid"] += np.bincount(k[valid], weights=o["solid"][valid].astype(float), minlength=S["K"])
        # the bed of this snapshot: slabs of 2 d with phi >= phi_dense
        sb = 2.0 * d
        Kb = int(math.ceil(zmax / sb))
        phib = sphere_slab_volumes(z, R, sb, Kb) / (l * l * sb)
        kb = np.clip(np.floor(z / sb).astype(int), 0, Kb - 1)
        dense = (phib[kb] >= args.phi_dense) & valid
        snap = {"t": float(t[it]), "n_dense": int(dense.sum()),
                "z_dense_lo": float(z[dense].min()) if dense.any() else None,
                "z_dense_hi": float(z[dense].max()) if dense.any() else None,
                "q6_all": float(q6[valid].mean()), "solid_all": float(o["solid"][valid].mean()),
                "q6_dense": float(q6[dense].mean()) if dense.any() else None,
                "q6bar_dense": float(q6b[dense].mean()) if dense.any() else None,
                "q6_gt_solid_dense": float((q6[dense] > args.q6_solid).mean()) if dense.any() else None,
                "bond_solid_dense": float(o["solid"][dense].mean()) if dense.any() else None,
                "n_solid": int(o["solid"].sum()),
                "largest_solid_cluster": int(o["cluster_sizes"][0]) if o["cluster_sizes"] else 0,
                "phi_max_2d_slab": float(phib.max())}
        per_snap.append(snap)
    ns = len(use)
    pp = profile_phi(r)
    outs = {}
    for s_d, S in slabs.items():
        edges = np.arange(S["K"] + 1) * S["s"]
        phi_snap = S["vol"] / (l * l * S["s"] * ns)
        phi_prof = rebin_overlap(pp[0], pp[1], edges) if pp is not None else np.full(S["K"], np.nan)
        with np.errstate(invalid="ignore", divide="ignore"):
            rows = np.column_stack([edges[:-1], edges[1:], 0.5 * (edges[:-1] + edges[1:]), phi_snap, phi_prof,
                                    S["n"] / ns, S["q6"] / S["n"], S["q6bar"] / S["n"],
                                    S["q6hi"] / S["n"], S["solid"] / S["n"]])
        last = np.where((S["n"] > 0) | (np.nan_to_num(phi_prof) > 0))[0]
        rows = rows[: (last[-1] + 1 if len(last) else 0)]
        outs[s_d] = rows
    tag = run_tag(path)
    files = []
    head = ("z_lo [d_1],z_hi [d_1],z [d_1],phi_snap [1],phi_prof [1],n_per_snapshot [1],q6_mean [1],"
            "q6bar_mean [1],frac_q6_gt_%g [1],frac_solid_bonds [1]" % args.q6_solid)
    for s_d, rows in outs.items():
        fn = os.path.join(args.csv_dir, "%s_slab%g.csv" % (tag, s_d))
        tmp = fn + ".tmp"
        with open(tmp, "w") as f:
            f.write("# %s; slabs of %g d = %g d_1; snapshots t = %s; neighbours: %s; solid: q6 > %g or "
                    ">= %d bonds with d6 > %g; phi_prof at dz_run = %s d_1; code_version %s\n"
                    % (path, s_d, s_d * d, ",".join("%g" % t[i] for i in use),
                       ("within %g d" % args.cutoff) if args.cutoff else ("%d nearest" % args.neighbours),
                       args.q6_solid, args.bond_min, args.bond_dot,
                       ("%g" % r["prof"]["dz"]) if r["prof"] else "n/a", r["code_version"]))
            f.write(head + "\n")
            for row in rows:
                f.write(",".join("%.6g" % v for v in row) + "\n")
        os.replace(tmp, fn)
        files.append(fn)
    # summary: densest slab of the finest table, and the bed averaged over snapshots
    fine = outs[min(outs)]
    kmax = int(np.nanargmax(fine[:, 3])) if len(fine) else 0
    summ = {"file": path, "tag": tag, "seed": r["seed"], "d": d, "N": N, "code_version": r["code_version"],
            "events_pair": r["events_pair"], "snapshots": [float(t[i]) for i in use], "csv": files,
            "densest_slab": {"z": float(fine[kmax, 2]), "phi_snap": float(fine[kmax, 3]),
                             "q6_mean": float(fine[kmax, 6]), "frac_solid_bonds": float(fine[kmax, 9])},
            "per_snapshot": per_snap}
    if pp is not None:
        k = int(np.argmax(pp[1]))
        summ["phi_prof_max"] = float(pp[1][k])
        summ["phi_prof_max_z"] = float(0.5 * (pp[0][k] + pp[0][k + 1]))
    for key in ("q6_dense", "q6bar_dense", "q6_gt_solid_dense", "bond_solid_dense"):
        v = [s[key] for s in per_snap if s[key] is not None]
        summ[key + "_mean"] = float(np.mean(v)) if v else None
    summ["largest_solid_cluster_max"] = int(max(s["largest_solid_cluster"] for s in per_snap))
    return summ


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("runs", nargs="+", help="RUN.h5 files of simulate (leidenfrost scene)")
    ap.add_argument("--csv-dir", required=True, help="folder for the CSV tables (created)")
    ap.add_argument("--slab", type=float, nargs="+", default=[0.05, 1.0],
                    help="slab heights in units of d (default 0.05 1)")
    ap.add_argument("--neighbours", type=int, default=12, help="nearest neighbours (default 12)")
    ap.add_argument("--cutoff", type=float, help="neighbours within CUTOFF d instead (e.g. 1.4)")
    ap.add_argument("--snapshots", choices=("window", "all"), default="window",
                    help="window: t >= t_eq (default); all: every snapshot")
    ap.add_argument("--q6-solid", type=float, default=0.5, help="q6 threshold of 'solid-like' (0.5)")
    ap.add_argument("--bond-dot", type=float, default=0.7, help="ten Wolde-Frenkel bond threshold (0.7)")
    ap.add_argument("--bond-min", type=int, default=7, help="solid bonds for a solid particle (7)")
    ap.add_argument("--phi-dense", type=float, default=0.55, help="phi of the bed's 2 d slabs (0.55)")
    args = ap.parse_args(argv)
    bad = []
    if any(not s > 0 for s in args.slab):
        bad.append("--slab must be > 0")
    if args.cutoff is not None and not args.cutoff > 0:
        bad.append("--cutoff must be > 0")
    if args.neighbours < 1:
        bad.append("--neighbours must be >= 1")
    if not (0 < args.bond_dot < 1) or args.bond_min < 1:
        bad.append("--bond-dot in (0, 1), --bond-min >= 1")
    if bad:
        sys.stderr.write("order_profile.py: %s\n" % "; ".join(bad))
        return 2
    os.makedirs(args.csv_dir, exist_ok=True)
    out = []
    try:
        for p in args.runs:
            s = analyse_run(p, args)
            sys.stderr.write("order_profile.py: %s: %d snapshots, bed q6 %.3f, bond-solid %.3f\n"
                             % (p, len(s["snapshots"]), s["q6_dense_mean"] or float("nan"),
                                s["bond_solid_dense_mean"] or float("nan")))
            out.append(s)
    except BadInput as e:
        sys.stderr.write("order_profile.py: %s\n" % e)
        return 2
    except (ValueError, MemoryError) as e:
        sys.stderr.write("order_profile.py: failed: %s\n" % e)
        return 1
    print(json.dumps({"runs": out, "neighbours": ("cutoff %g d" % args.cutoff) if args.cutoff else args.neighbours,
                      "q6_solid": args.q6_solid, "bond_dot": args.bond_dot, "bond_min": args.bond_min}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
