#!/usr/bin/python3
"""Horizontal layering of the dense bed in the snapshots of RUN.h5 files.

  layer_count.py RUN.h5 [RUN.h5 ...] [--gap 0.15] [--zmin-d Z0 --zmax-d Z1 | auto]

Per snapshot, the centres of the particles whose height lies in the bed (by default the z range
where the run's /profiles packing fraction over the measurement window is >= --phi (0.55), or
--zmin/--zmax in d_1) are sorted by height and cut into layers wherever two consecutive heights
differ by more than --gap d. A crystal of horizontal planes gives layers of equal size with
gaps between them; a packing without horizontal planes (tilted or disordered) gives a few
large clusters. Printed as one JSON object: per run and snapshot the number of layers, the
most common layer size, the fraction of the bed's particles in layers of that size, and the
median layer spacing (in d). Exit 2 on bad input.
"""
import argparse
import json
import os
import sys

import h5py
import numpy as np


def bed_range(f, l, phi_min):
    p = f["profiles"]
    sel = p["block_t0"][:] >= float(f.attrs["t_eq"]) - 1e-9
    phi = p["volume"][sel].sum(0) / (l * l * float(p.attrs["dz"]) * p["block_samples"][sel].sum())
    z = float(p.attrs["z_lo"]) + (np.arange(len(phi)) + 0.5) * float(p.attrs["dz"])
    dense = z[phi >= phi_min]
    if len(dense) == 0:
        return None
    return float(dense.min()), float(dense.max())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--gap", type=float, default=0.15, help="layer break: height gap > GAP d")
    ap.add_argument("--phi", type=float, default=0.55, help="bed: /profiles phi >= PHI")
    ap.add_argument("--zmin", type=float)
    ap.add_argument("--zmax", type=float)
    a = ap.parse_args()
    out = []
    for fn in a.runs:
        try:
            f = h5py.File(fn, "r")
        except OSError as e:
            sys.stderr.write("layer_count.py: %s: not a readable HDF5 file (%s)\n" % (fn, e))
            return 2
        with f:
            try:
                d, l = float(f.attrs["d"]), float(f.attrs["l"])
                P = f["particles/all/position/value"][:]
                T = f["particles/all/position/time"][:]
            except KeyError as e:
                sys.stderr.write("layer_count.py: %s: %s missing\n" % (fn, e))
                return 2
            rng = (a.zmin, a.zmax) if a.zmin is not None and a.zmax is not None else bed_range(f, l, a.phi)
            if rng is None:
                sys.stderr.write("layer_count.py: %s: no slab with phi >= %g\n" % (fn, a.phi))
                return 2
            snaps = []
            for t, X in zip(T, P):
                z = np.sort(X[:, 2])
                z = z[(z >= rng[0]) & (z <= rng[1])] / d
                br = np.where(np.diff(z) > a.gap)[0]
                st, en = np.r_[0, br + 1], np.r_[br + 1, len(z)]
                sizes = en - st
                centres = np.array([z[s:e].mean() for s, e in zip(st, en)])
                mode = int(np.bincount(sizes).argmax())
                snaps.append({"t": float(t), "n_bed": int(len(z)), "layers": int(len(sizes)), "modal_size": mode,
                              "frac_in_modal_layers": float(sizes[sizes == mode].sum() / len(z)),
                              "largest_cluster": int(sizes.max()),
                              "median_spacing_over_d": float(np.median(np.diff(centres))) if len(centres) > 1 else None})
            out.append({"file": fn, "d": d, "bed_z": rng, "snapshots": snaps})
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
