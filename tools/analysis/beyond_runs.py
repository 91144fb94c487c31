"""The beyond study's own files for tools/analysis/beyond.py: one S_d's FIELDS.h5 (coarsegrain)
and LFO.h5 (lfo), and from its runs' RUN.h5 snapshots of the measurement window (t >= t_eq) the
two checks of item (4) and the bed's crystal (docs/CLAIMS.md, "The d -> 0 limit and what sets it";
layouts in docs/FORMATS.md):
  - convection: the x-dependent part of <u_z>(x, z) in four columns across the base and slabs of
    1 d_1 (each slab's mean over the columns removed), the mean over seeds per bin with its error
    from the scatter over seeds, the root mean square over the bins of slabs with phi >= 0.01
    with the noise removed in quadrature;
  - the crystal: tools/analysis/order_profile.py's q6 and bond-solid particles in slabs of 1 d
    (its order_parameters and sphere_slab_volumes), over the slabs with phi >= 0.3.

  from beyond_runs import read_fields, read_lfo, read_runs, convection, crystal, BadFile
"""
import glob
import math
import os
import re
import warnings

import h5py
import numpy as np

from beyond_stats import Profile, Value
import order_profile  # tools/analysis/order_profile.py: q6 and slab volumes

N_COLUMNS = 4  # columns across the base (x)
CONVECTION_SLAB = 1.0  # [d_1]
PHI_CONVECTION = 0.01  # bins of slabs with phi >= this
PHI_CRYSTAL = 0.3  # the bed's slabs for q6 and the solid fraction
SOLID_LAYER = 0.5  # a slab of 1 d is a solid layer when at least this fraction is bond-solid


class BadFile(Exception):
    """A file that is there but not as docs/FORMATS.md says (the message names file and field)."""


def text(v):
    return v.decode() if isinstance(v, bytes) else str(np.asarray(v).astype(str))


def _need(f, path, name):
    if name not in f:
        raise BadFile(f"{path}: dataset {name} missing")
    return f[name][()]


def _attr(obj, path, name, where="root"):
    if name not in obj.attrs:
        raise BadFile(f"{path}: {where} attribute {name} missing")
    return obj.attrs[name]


def _total(f, path, name, n_seeds):
    """A coarsegrain total with the dof of its error (claims::value_of: seeds - 1 where the seeds'
    error is the larger, blocks - 1 where the blocked one is)."""
    t = f["totals"]
    v, e = float(_attr(t, path, name, "/totals")), float(_attr(t, path, name + "_err", "/totals"))
    es, eb = float(t.attrs.get(name + "_err_seeds", e)), float(t.attrs.get(name + "_err_blocks", 0.0))
    blocks = float(f.attrs.get("blocks", n_seeds))
    return Value(v, e, n_seeds - 1 if es >= eb else blocks - 1)


def _open_h5(path):
    """path opened for reading, or BadFile naming it."""
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise BadFile(f"{path}: not a readable HDF5 file ({e})")


def read_fields(path):
    """An S_d's FIELDS.h5: seeds, system, profiles (phi, T as Profiles) and totals."""
    with _open_h5(path) as f:
        seeds = [text(s) for s in np.atleast_1d(_attr(f, path, "seeds"))]
        p = f["profiles"] if "profiles" in f else None
        if p is None:
            raise BadFile(f"{path}: group /profiles missing")
        if "totals" not in f:
            raise BadFile(f"{path}: group /totals missing")
        z = _need(f, path, "profiles/z")
        out = {"path": path, "seeds": seeds, "n_seeds": len(seeds),
               "code_version": text(f.attrs.get("code_version", "")),
               "d": float(_attr(f, path, "d")), "l": float(_attr(f, path, "l")),
               "N": float(_attr(f, path, "N")),
               "phi": Profile(z, _need(f, path, "profiles/phi"), _need(f, path, "profiles/phi_err")),
               "T": Profile(z, _need(f, path, "profiles/T"), _need(f, path, "profiles/T_err"))}
        out["T_tot"] = _total(f, path, "T_tot", len(seeds))
        out["I_d_over_d"] = _total(f, path, "I_d_over_d", len(seeds))
    if not (len(z) >= 2 and np.all(np.diff(z) > 0)):
        raise BadFile(f"{path}: /profiles/z must hold >= 2 increasing slab centres")
    return out


def read_lfo(path):
    """An S_d's LFO.h5: a_0 with its seeds' error (nu = seeds - 1, as claims::add_lfo), N, l and
    the mean height of the column z_cm over seeds (/runs/z_mean)."""
    with _open_h5(path) as f:
        n = int(_attr(f, path, "n_seeds"))
        a0 = Value(float(_attr(f, path, "a_0")), float(_attr(f, path, "a_0_err")),
                   n - 1 if n > 1 else math.inf)
        z = _need(f, path, "runs/z_mean")
        return {"path": path, "n_seeds": n, "a_0": a0, "N": float(_attr(f, path, "N")),
                "l": float(_attr(f, path, "l")), "d": float(_attr(f, path, "d")),
                "z_cm": float(np.mean(z)), "code_version": text(f.attrs.get("code_version", ""))}


def seed_dirs(sd_dir):
    """The S_d's runs, <sd_dir>/seed<k>/RUN.h5, by seed number."""
    runs = glob.glob(os.path.join(sd_dir, "seed*", "RUN.h5"))
    key = lambda p: int(re.sub(r"\D", "", os.path.basename(os.path.dirname(p))) or 0)
    return sorted(runs, key=key)


def read_window(path):
    """A run's snapshots of the measurement window (t >= t_eq): positions, velocities, system."""
    with _open_h5(path) as f:
        r = {k: float(_attr(f, path, k)) for k in ("d", "l", "N", "t_eq")}
        r["seed"] = int(f.attrs.get("seed", -1))
        r["code_version"] = text(f.attrs.get("code_version", ""))
        t = _need(f, path, "particles/all/position/time")
        use = np.nonzero(t >= r["t_eq"] - 1e-9)[0]
        if len(use) == 0:
            raise BadFile(f"{path}: no snapshot at t >= t_eq = {r['t_eq']:g} "
                          "(/particles/all/position/time)")
        for name in ("position", "velocity"):
            key = f"particles/all/{name}/value"
            if key not in f:
                raise BadFile(f"{path}: dataset /{key} missing")
            ds = f[key]
            if ds.ndim != 3 or ds.shape[0] != len(t) or ds.shape[2] != 3:
                raise BadFile(f"{path}: /{key} has shape {ds.shape}, expected [{len(t)}][N][3]")
            r[name] = ds[use[0]:]  # the times increase: the window is the tail
        r["t"] = t[use]
    return r


def slab_phi(z, d, l, slab, K):
    """Packing fraction per slab of height `slab` from one snapshot's heights (exact
    sphere-slab volumes, order_profile.sphere_slab_volumes)."""
    return order_profile.sphere_slab_volumes(z, 0.5 * d, slab, K) / (l * l * slab)


def _column_means(run):
    """Per slab of 1 d_1 and column: the mean u_z over the window's particle samples (NaN where
    none) and per slab the mean phi over the window's snapshots."""
    l, d = run["l"], run["d"]
    z = run["position"][:, :, 2]
    K = max(int(math.ceil(max(float(z.max()), 0.0) / CONVECTION_SLAB)) + 1, 1)
    k = np.clip(np.floor(z / CONVECTION_SLAB).astype(int), 0, K - 1)
    c = np.clip(np.floor(run["position"][:, :, 0] / l * N_COLUMNS).astype(int), 0, N_COLUMNS - 1)
    b = (k * N_COLUMNS + c).ravel()
    s = np.bincount(b, weights=run["velocity"][:, :, 2].ravel(), minlength=K * N_COLUMNS)
    n = np.bincount(b, minlength=K * N_COLUMNS)
    with np.errstate(invalid="ignore", divide="ignore"):
        u = (s / n).reshape(K, N_COLUMNS)
    phi = np.mean([slab_phi(zz, d, l, CONVECTION_SLAB, K) for zz in z], axis=0)
    return u, phi


def convection(runs):
    """The convection check's statistic over the S_d's runs: the rms of the x-dependent part of
    <u_z>(x, z) over the bins of slabs with phi >= 0.01, the mean over seeds per bin with the
    noise (each bin's squared seed error) removed in quadrature. Beside it, the mean over seeds of
    each seed's own rms (noise included: an upper bound that a pattern varying from seed to seed
    cannot average away). Returns dict(rms, rms_raw_seeds, bins, seeds)."""
    per = [_column_means(r) for r in runs]
    K = max(len(u) for u, _ in per)
    pad = lambda a, shape: np.pad(a, [(0, K - a.shape[0])] + [(0, 0)] * (a.ndim - 1),
                                  constant_values=shape)
    U = np.array([pad(u, np.nan) for u, _ in per])  # [seeds][K][columns]
    phi = np.mean([pad(p, 0.0) for _, p in per], axis=0)
    X = U - np.mean(U, axis=2, keepdims=True)  # NaN where a column of the slab is empty
    rows = (phi >= PHI_CONVECTION) & np.all(np.isfinite(X), axis=(0, 2))
    Xs = X[:, rows, :].reshape(len(runs), -1)
    if Xs.shape[1] == 0:
        return {"rms": math.nan, "rms_raw_seeds": math.nan, "bins": 0, "seeds": len(runs)}
    m = Xs.mean(axis=0)
    raw = float(np.mean(np.sqrt(np.mean(Xs ** 2, axis=1))))
    if len(runs) < 2:  # no scatter over seeds: the noise cannot be removed
        return {"rms": float(np.sqrt(np.mean(m ** 2))), "rms_raw_seeds": raw, "bins": Xs.shape[1],
                "seeds": 1}
    e2 = Xs.var(axis=0, ddof=1) / len(runs)
    rms2 = float(np.mean(m ** 2) - np.mean(e2))
    return {"rms": math.sqrt(max(rms2, 0.0)), "rms_raw_seeds": raw, "bins": Xs.shape[1],
            "seeds": len(runs)}


def _crystal_of_run(run, stride=1):
    """One run's bed over its window's snapshots (every stride-th): q6 and the bond-solid
    fraction of the particles in the slabs of 1 d with phi >= 0.3, and the mean number of slabs of
    1 d at least half bond-solid."""
    d, l = run["d"], run["l"]
    pos_all = run["position"][::stride]
    K = int(math.ceil(float(pos_all[:, :, 2].max()) / d)) + 1
    n = np.zeros(K)
    q6 = np.zeros(K)
    solid = np.zeros(K)
    vol = np.zeros(K)
    layers = []
    for pos in pos_all:
        o = order_profile.order_parameters(pos, (l, l, 0.0), (True, True, False))
        k = np.clip(np.floor(pos[:, 2] / d).astype(int), 0, K - 1)
        ok = np.isfinite(o["q6"])
        ns = np.bincount(k[ok], minlength=K)
        ss = np.bincount(k[ok], weights=o["solid"][ok].astype(float), minlength=K)
        n += ns
        solid += ss
        q6 += np.bincount(k[ok], weights=o["q6"][ok], minlength=K)
        vol += order_profile.sphere_slab_volumes(pos[:, 2], 0.5 * d, d, K)
        with np.errstate(invalid="ignore", divide="ignore"):
            layers.append(int(np.sum(ss / ns >= SOLID_LAYER)))
    phi = vol / (l * l * d * len(pos_all))
    bed = phi >= PHI_CRYSTAL
    if not bed.any() or n[bed].sum() == 0:
        return math.nan, math.nan, float(np.mean(layers))
    return (float(q6[bed].sum() / n[bed].sum()), float(solid[bed].sum() / n[bed].sum()),
            float(np.mean(layers)))


def crystal(runs, stride=1):
    """The bed's q6, solid fraction and solid layers per S_d: mean over seeds with the seeds'
    standard error (NaN with one seed)."""
    per = np.array([_crystal_of_run(r, stride) for r in runs])
    n = len(per)
    with warnings.catch_warnings():  # a run without a bed gives NaN, and so may the mean
        warnings.simplefilter("ignore", RuntimeWarning)
        mean = np.nanmean(per, axis=0) if n else np.full(3, math.nan)
    err = per.std(axis=0, ddof=1) / math.sqrt(n) if n > 1 else np.full(3, math.nan)
    keys = ("q6", "solid_fraction", "solid_layers")
    return {k: Value(mean[i], err[i], n - 1) for i, k in enumerate(keys)}


def read_runs(sd_dir):
    """Every run of the S_d with its window's snapshots; [] when there is none."""
    return [read_window(p) for p in seed_dirs(sd_dir)]
