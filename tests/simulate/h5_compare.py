#!/usr/bin/env python3
"""Bit-for-bit comparison of two RUN.h5 files (determinism and resume tests).

usage: h5_compare.py A.h5 B.h5

Every dataset under /observables, /particles and /profiles must exist in both files with the
same dtype, shape and bytes; the root attributes must be equal too, except wall_s and
code_version (wall time and build differ between runs) and the record of an extension,
extended_from_t_meas and extended_from_code_version (simulate --extend: the datasets of a
continued run equal those of the longer run from the start). /observables and /particles must
exist; /profiles (the leidenfrost scene's) in both files or in neither.
Exit 0 if identical, 1 on a difference, 2 on bad usage, 3 if h5py is missing.
"""
import sys

GROUPS = ("observables", "particles", "profiles")
VOLATILE_ATTRS = {"wall_s", "code_version",
                  "extended_from_t_meas", "extended_from_code_version"}


def datasets(f, h5py):
    out = {}
    for group in GROUPS:
        if group not in f:
            continue
        def visit(name, obj, group=group):
            if isinstance(obj, h5py.Dataset):
                out[f"{group}/{name}"] = obj
        f[group].visititems(visit)
    return out


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        import h5py
        import numpy as np
    except ImportError as error:
        print(f"h5_compare: cannot import h5py: {error}", file=sys.stderr)
        return 3
    failures = []
    with h5py.File(argv[1], "r") as fa, h5py.File(argv[2], "r") as fb:
        for group in GROUPS:
            if (group in fa) != (group in fb) or (group != "profiles" and group not in fa):
                failures.append(f"group /{group} missing")
        da, db = datasets(fa, h5py), datasets(fb, h5py)
        if set(da) != set(db):
            failures.append(f"dataset sets differ: {sorted(set(da) ^ set(db))}")
        elements = 0
        for name in sorted(set(da) & set(db)):
            a, b = da[name], db[name]
            if a.dtype != b.dtype or a.shape != b.shape:
                failures.append(f"{name}: dtype/shape {a.dtype}{a.shape} vs {b.dtype}{b.shape}")
                continue
            va, vb = np.asarray(a[()]), np.asarray(b[()])
            elements += va.size
            if va.tobytes() != vb.tobytes():
                if va.dtype.kind in "fi":
                    diff = np.flatnonzero(va.reshape(-1) != vb.reshape(-1))
                    failures.append(f"{name}: {diff.size} of {va.size} elements differ, "
                                    f"first at {diff[:1]}")
                else:
                    failures.append(f"{name}: contents differ")
        keys_a = set(fa.attrs) - VOLATILE_ATTRS
        keys_b = set(fb.attrs) - VOLATILE_ATTRS
        if keys_a != keys_b:
            failures.append(f"root attributes differ: {sorted(keys_a ^ keys_b)}")
        for key in sorted(keys_a & keys_b):
            if np.asarray(fa.attrs[key]).tobytes() != np.asarray(fb.attrs[key]).tobytes():
                failures.append(f"attribute {key} differs")
    for failure in failures[:8]:
        print(f"h5_compare: {failure}", file=sys.stderr)
    if len(failures) > 8:
        print(f"h5_compare: ... {len(failures)} differences in all", file=sys.stderr)
    if failures:
        return 1
    print(f"h5_compare: identical, {len(da)} datasets, {elements} elements")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
