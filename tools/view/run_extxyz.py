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
import sys

from run_frames import arguments, write_atomic

TOOL = "run_extxyz"
FIELDS = "species:S:1:pos:R:3:radius:R:1:velo:R:3"


def frame_text(run, t):
    position, velocity = run["position"][t], run["velocity"][t]
    radius = run["diameter"] / 2
    lx, ly, lz = (repr(float(x)) for x in run["edges"][t])
    lattice = f"{lx} 0.0 0.0 0.0 {ly} 0.0 0.0 0.0 {lz}"
    pbc = " ".join("T" if b == "periodic" else "F" for b in run["boundary"])
    lines = [str(len(position)),
             f'Lattice="{lattice}" Properties={FIELDS} pbc="{pbc}" '
             f'Time={float(run["time"][t])!r} Step={int(run["step"][t])}']
    for p, r, v in zip(position, radius, velocity):
        lines.append("X " + " ".join(repr(float(x)) for x in (*p, r, *v)))
    return "\n".join(lines) + "\n"


def main(argv):
    run, frames, out = arguments(TOOL, argv, __doc__, ".xyz")

    def write(path):
        with open(path, "w", encoding="ascii") as handle:
            for t in frames:
                handle.write(frame_text(run, t))
    write_atomic(TOOL, out, write)
    print(f"{TOOL}: {out}: {len(frames)} frames of {len(run['diameter'])} particles")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
