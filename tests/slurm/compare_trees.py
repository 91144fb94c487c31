#!/usr/bin/env python3
"""Bit-for-bit comparison of two results trees of the same study (tests/slurm/run_slurm_test.sh).

usage: compare_trees.py LOCAL_ROOT SLURM_ROOT

LOCAL_ROOT and SLURM_ROOT are the R= values the two `make` runs used (e.g. results/ci and
<tmp>/slurm/ci in the SLURM test's temporary folder); the stages write these paths into their
outputs (FIELDS.h5 "inputs", the "# input:" lines of the CSVs), so in every string each root
is replaced by "<R>" before comparing (also in the simulate summaries' strings, e.g.
start_profile) -- the only normalization. Then:
  - the same set of HDF5 files (RUN.h5, FIELDS.h5, LFO.h5, FIT.h5) and CSV files in both trees;
  - every HDF5 file: the same groups and datasets, each with the same dtype, shape and bytes
    (string datasets: the same shape and normalized text; their fixed-length width follows the
    length of the root in the paths they hold), and the same attributes on every object (name,
    dtype, bytes; strings by normalized text), except the wall-time attribute wall_s;
  - every CSV file: the same text;
  - every simulate.json summary: the same values except wall_s, events_per_s and out;
  - no checkpoint (*.ckpt) left in either tree.
The report (REPORT.md and its figures) is not compared: it holds wall times (timing.log).
Exit 0 if identical, 1 on a difference, 2 on bad usage, 3 if h5py is missing.
"""
import json
import os
import sys

VOLATILE_ATTRS = {"wall_s"}
# The engine's work counts (pair_tests, pair_roots, predictions) count from the process start: a
# resumed run predicts every particle anew, so they differ while the trajectory does not.
VOLATILE_SUMMARY = {"wall_s", "events_per_s", "out", "pair_tests", "pair_roots", "predictions"}


def files(root, suffixes):
    out = set()
    for base, dirs, names in os.walk(root):
        rel = os.path.relpath(base, root)
        if rel.split(os.sep)[0] == "report":
            continue
        for n in names:
            if n.endswith(suffixes):
                out.add(os.path.normpath(os.path.join(rel, n)))
    return out


class Normalizer:
    def __init__(self, root):
        self.roots = sorted({root.rstrip("/"), os.path.normpath(root),
                             os.path.abspath(root)}, key=len, reverse=True)

    def text(self, s):
        for r in self.roots:
            s = s.replace(r, "<R>")
        return s

    def value(self, v, np):
        """Bytes of a value, with strings normalized."""
        a = np.asarray(v)
        if a.dtype.kind in "OSU":
            items = [x.decode() if isinstance(x, bytes) else str(x) for x in a.reshape(-1)]
            return ("str", a.shape, tuple(self.text(x) for x in items))
        return (a.dtype.str, a.shape, a.tobytes())


def compare_h5(pa, pb, na, nb, h5py, np, failures):
    count = [0, 0]
    with h5py.File(pa, "r") as fa, h5py.File(pb, "r") as fb:
        objs_a, objs_b = {"/": fa}, {"/": fb}
        fa.visititems(lambda name, obj: objs_a.__setitem__(name, obj))
        fb.visititems(lambda name, obj: objs_b.__setitem__(name, obj))
        if set(objs_a) != set(objs_b):
            failures.append(f"{pa}: objects differ: {sorted(set(objs_a) ^ set(objs_b))[:5]}")
        for name in sorted(set(objs_a) & set(objs_b)):
            a, b = objs_a[name], objs_b[name]
            if type(a) is not type(b):
                failures.append(f"{pa}:{name}: group vs dataset")
                continue
            if isinstance(a, h5py.Dataset):
                # Strings are fixed-length: a dataset of paths is as wide as its longest path,
                # which differs with the root; its text is compared after normalization.
                strings = a.dtype.kind in "OSU" and b.dtype.kind in "OSU"
                if a.shape != b.shape or (a.dtype != b.dtype and not strings):
                    failures.append(f"{pa}:{name}: {a.dtype}{a.shape} vs {b.dtype}{b.shape}")
                else:
                    va, vb = a[()], b[()]
                    if a.dtype.kind in "OSU":
                        same = na.value(va, np) == nb.value(vb, np)
                    else:
                        same = np.asarray(va).tobytes() == np.asarray(vb).tobytes()
                    if not same:
                        failures.append(f"{pa}:{name}: contents differ")
                    count[0] += 1
                    count[1] += int(np.asarray(va).size)
            keys_a = set(a.attrs) - VOLATILE_ATTRS
            keys_b = set(b.attrs) - VOLATILE_ATTRS
            if keys_a != keys_b:
                failures.append(f"{pa}:{name}: attributes differ: {sorted(keys_a ^ keys_b)}")
            for key in sorted(keys_a & keys_b):
                if na.value(a.attrs[key], np) != nb.value(b.attrs[key], np):
                    failures.append(f"{pa}:{name}: attribute {key} differs")
    return count


def last_json(path):
    lines = [x for x in open(path).read().splitlines() if x.strip()]
    return json.loads(lines[-1])


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        import h5py
        import numpy as np
    except ImportError as error:
        print(f"compare_trees: cannot import h5py: {error}", file=sys.stderr)
        return 3
    ra, rb = argv[1], argv[2]
    na, nb = Normalizer(ra), Normalizer(rb)
    failures = []
    for root in (ra, rb):
        left = files(root, (".ckpt",))
        if left:
            failures.append(f"{root}: checkpoints left: {sorted(left)[:5]}")
    h5a, h5b = files(ra, (".h5",)), files(rb, (".h5",))
    csva, csvb = files(ra, (".csv",)), files(rb, (".csv",))
    suma, sumb = files(ra, ("simulate.json",)), files(rb, ("simulate.json",))
    for kind, a, b in (("HDF5", h5a, h5b), ("CSV", csva, csvb), ("simulate.json", suma, sumb)):
        if a != b:
            failures.append(f"{kind} file sets differ: {sorted(a ^ b)[:8]}")
        if not a:
            failures.append(f"no {kind} files under {ra}")
    datasets = elements = 0
    for rel in sorted(h5a & h5b):
        d, e = compare_h5(os.path.join(ra, rel), os.path.join(rb, rel), na, nb, h5py, np, failures)
        datasets += d
        elements += e
    for rel in sorted(csva & csvb):
        ta = na.text(open(os.path.join(ra, rel)).read())
        tb = nb.text(open(os.path.join(rb, rel)).read())
        if ta != tb:
            failures.append(f"{rel}: CSV text differs")
    for rel in sorted(suma & sumb):
        sa, sb = last_json(os.path.join(ra, rel)), last_json(os.path.join(rb, rel))
        for s, n in ((sa, na), (sb, nb)):
            for k in VOLATILE_SUMMARY:
                s.pop(k, None)
            for k, v in s.items():
                if isinstance(v, str):  # paths, e.g. start_profile
                    s[k] = n.text(v)
        if sa != sb:
            keys = sorted(k for k in set(sa) | set(sb) if sa.get(k) != sb.get(k))
            failures.append(f"{rel}: summary differs in {keys}")
    for failure in failures[:20]:
        print(f"compare_trees: {failure}", file=sys.stderr)
    if len(failures) > 20:
        print(f"compare_trees: ... {len(failures)} differences in all", file=sys.stderr)
    if failures:
        return 1
    runs = sum(1 for r in h5a if r.endswith("RUN.h5"))
    print(f"compare_trees: identical: {len(h5a)} HDF5 files ({runs} RUN.h5), {datasets} datasets, "
          f"{elements} elements, all attributes but wall_s; {len(csva)} CSV files; "
          f"{len(suma)} simulate summaries")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
