#!/usr/bin/python3
"""RUN.h5 -> extended XYZ (OVITO, ASE): one frame per snapshot of the run.

usage: run_extxyz.py RUN.h5 [--out RUN.xyz] [--frames all|last|I,J,...]

Each frame is
    N
    Lattice="l 0 0 0 l 0 0 0 z_top" Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3 \
        pbc="T T F" Time=t Step=s
    X x y z radius vx vy vz        (one line per particle)
with the H5MD box of the run (pbc from its boundary: the leidenfrost column is periodic in x and
y, open in z; the box scene periodic in all three), lengths in d_1 and velocities in
sqrt(g d_1) (docs/PHYSICS.md section 1; X is the one species, ASE's placeholder symbol).
Numbers are written with 17 significant digits, so the file holds RUN.h5's values exactly.
The output (default: RUN.h5 with the extension .xyz) is written to a temporary and renamed.
Exit 0 on success, 2 on bad input (a message names the file and the dataset).
"""
import argparse
import os
import sys

FIELDS = "species:S:1:pos:R:3:radius:R:1:velo:R:3"


def fail(message):
    print(f"run_extxyz: {message}", file=sys.stderr)
    sys.exit(2)


def frame_list(spec, count):
    if spec == "all":
        return list(range(count))
    if spec == "last":
        return [count - 1]
    try:
        frames = [int(x) for x in spec.split(",")]
    except ValueError:
        fail(f"--frames {spec!r}: expected all, last or comma-separated snapshot indices")
    for i in frames:
        if not 0 <= i < count:
            fail(f"--frames: snapshot {i} out of range (the run has {count}: 0 .. {count - 1})")
    return frames


def read_run(path):
    """Snapshots, box and diameters of a RUN.h5, as numpy arrays."""
    import h5py
    try:
        f = h5py.File(path, "r")
    except OSError as error:
        fail(f"{path}: cannot open as HDF5 ({error})")
    with f:
        particles = f.get("particles/all")
        if particles is None or "position" not in particles or "diameter" not in particles:
            fail(f"{path}: no /particles/all/position and /particles/all/diameter "
                 "(not a RUN.h5 of this code version or later)")
        box = particles["box"]
        boundary = [b.decode() if isinstance(b, bytes) else str(b) for b in box.attrs["boundary"]]
        return {"time": particles["position/time"][()], "step": particles["position/step"][()],
                "position": particles["position/value"][()],
                "velocity": particles["velocity/value"][()],
                "edges": box["edges/value"][()], "boundary": boundary,
                "diameter": particles["diameter"][()]}


def frame_text(run, t):
    position, velocity = run["position"][t], run["velocity"][t]
    radius = run["diameter"] / 2
    lattice = " ".join(repr(float(x)) for x in run["edges"][t].reshape(-1))
    pbc = " ".join("T" if b == "periodic" else "F" for b in run["boundary"])
    lines = [str(len(position)),
             f'Lattice="{lattice}" Properties={FIELDS} pbc="{pbc}" '
             f'Time={float(run["time"][t])!r} Step={int(run["step"][t])}']
    for p, r, v in zip(position, radius, velocity):
        lines.append("X " + " ".join(repr(float(x)) for x in (*p, r, *v)))
    return "\n".join(lines) + "\n"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="RUN.h5 written by simulate")
    parser.add_argument("--out", help="output .xyz (default: beside RUN.h5)")
    parser.add_argument("--frames", default="all", help="all (default), last or I,J,...")
    args = parser.parse_args(argv[1:])
    run = read_run(args.run)
    frames = frame_list(args.frames, len(run["time"]))
    out = args.out or os.path.splitext(args.run)[0] + ".xyz"
    temporary = f"{out}.tmp{os.getpid()}"
    try:
        with open(temporary, "w", encoding="ascii") as handle:
            for t in frames:
                handle.write(frame_text(run, t))
        os.replace(temporary, out)
    except OSError as error:
        if os.path.exists(temporary):
            os.remove(temporary)
        fail(f"{out}: cannot write ({error})")
    print(f"run_extxyz: {out}: {len(frames)} frames of {len(run['diameter'])} particles")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
