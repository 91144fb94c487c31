#!/usr/bin/env python3
"""Independent reader check of a RUN.h5: MDAnalysis's H5MDReader must read every frame.

It reads through python/leidenfrost_results/mda.py's RunReader, H5MDReader with the reduced
units of RUN.h5 left unconverted (MDAnalysis 2.4 refuses unit strings outside its table) and
the cuboid box read as the vector of its edges.

usage: mdanalysis_check.py RUN.h5 expected.json

expected.json: {"n_atoms": N, "boundary": [3 strings],
                "frames": [{"step": s, "time": t, "edges": [lx, ly, lz],
                            "positions": [[x, y, z] * N], "velocities": [[vx, vy, vz] * N]}]}
The positions, velocities and box edges of every frame, the frame times and steps, and the
H5MD version and box boundary (read with h5py) must match. MDAnalysis keeps coordinates in
float32, so values are compared to a relative tolerance of 1e-6.
Exit 0 if everything matches, 1 on a mismatch, 2 on bad usage, 3 if MDAnalysis or h5py is
missing.
"""
import json
import os
import sys
import warnings


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        warnings.simplefilter("ignore")
        import h5py
        import numpy as np
        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                        "python"))
        from leidenfrost_results.mda import RunReader
    except ImportError as error:
        print(f"mdanalysis_check: cannot import MDAnalysis/h5py: {error}", file=sys.stderr)
        return 3
    path, expected_path = argv[1], argv[2]
    with open(expected_path, encoding="utf-8") as handle:
        expected = json.load(handle)
    failures = []

    def close(got, want):
        return np.allclose(np.asarray(got, dtype=float), np.asarray(want, dtype=float),
                           rtol=1e-6, atol=1e-6)

    # Units are our reduced units (d_1, sqrt(d_1/g)), unknown to MDAnalysis: no conversion.
    reader = RunReader(path)
    frames = expected["frames"]
    if reader.n_atoms != expected["n_atoms"]:
        failures.append(f"n_atoms {reader.n_atoms}, expected {expected['n_atoms']}")
    if reader.n_frames != len(frames):
        failures.append(f"n_frames {reader.n_frames}, expected {len(frames)}")
    seen = 0
    for ts in reader:
        i = ts.frame
        if i >= len(frames):
            break
        seen += 1
        want = frames[i]
        if not close(ts.positions, want["positions"]):
            failures.append(f"frame {i}: positions differ")
        if "velocities" in want and not close(ts.velocities, want["velocities"]):
            failures.append(f"frame {i}: velocities differ")
        if ts.dimensions is None:
            failures.append(f"frame {i}: no box")
        else:
            if not close(ts.dimensions[:3], want["edges"]):
                failures.append(f"frame {i}: box edges {list(ts.dimensions[:3])}, "
                                f"expected {want['edges']}")
            if not close(ts.dimensions[3:], [90.0, 90.0, 90.0]):
                failures.append(f"frame {i}: box angles {list(ts.dimensions[3:])}, expected 90")
        if not close(ts.time, want["time"]):
            failures.append(f"frame {i}: time {ts.time}, expected {want['time']}")
        if int(ts.data["step"]) != want["step"]:
            failures.append(f"frame {i}: step {ts.data['step']}, expected {want['step']}")
    if seen != len(frames):
        failures.append(f"read {seen} frames, expected {len(frames)}")
    reader.close()

    with h5py.File(path, "r") as f:
        if list(f["h5md"].attrs["version"]) != [1, 1]:
            failures.append(f"h5md version {list(f['h5md'].attrs['version'])}, expected [1, 1]")
        boundary = [b.decode() if isinstance(b, bytes) else str(b)
                    for b in f["particles/all/box"].attrs["boundary"]]
        if boundary != expected["boundary"]:
            failures.append(f"box boundary {boundary}, expected {expected['boundary']}")
        if int(f["particles/all/box"].attrs["dimension"]) != 3:
            failures.append("box dimension is not 3")

    for failure in failures:
        print(f"mdanalysis_check: {path}: {failure}", file=sys.stderr)
    if failures:
        return 1
    print(f"mdanalysis_check: {path}: ok, {seen} frames of {expected['n_atoms']} atoms")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
