#!/usr/bin/python3
"""RUN.h5 -> LAMMPS dump (text, read by OVITO, VMD and MDAnalysis): one frame per snapshot.

The format is that of LAMMPS' `dump custom` with the columns below.

usage: run_lammpsdump.py RUN.h5 [--out RUN.lammpstrj] [--frames all|last|I,J,...]

Each frame is
    ITEM: TIMESTEP
    s                                   the H5MD step (events processed before the snapshot)
    ITEM: NUMBER OF ATOMS
    N
    ITEM: BOX BOUNDS pp pp ff           (the box scene: pp pp pp)
    0 l
    0 l
    z_lo z_hi
    ITEM: ATOMS id type x y z ix iy iz vx vy vz radius mass
    i 1 x y z ix iy iz vx vy vz r m     (one line per particle, id 1 .. N)
with RUN.h5's positions (x, y in [0, l)), its periodic images ix iy iz (H5MD's image element:
x + ix * l is the unwrapped coordinate, continuous in time; iz 0 along the open z), velocities,
radii d/2 and masses d^3, in d_1, sqrt(g d_1) and m_1 (docs/PHYSICS.md section 1). Along the
column's open z the bounds are fixed (ff) and hold every sphere of the frames written: from
min(0, lowest sphere bottom) to max(z_top, highest sphere top), the same for all frames. A
snapshot's time [sqrt(d_1/g)] is RUN.h5's position/time (the format's TIMESTEP is an integer).
Without an image element (RUN.h5 of another writer) the columns ix iy iz are left out.
Numbers are written with 17 significant digits, so the file holds RUN.h5's values exactly.
The output (default: RUN.h5 with the extension .lammpstrj) is written to a temporary and renamed.
Exit 0 on success, 2 on bad input (a message names the file and the dataset).
"""
import sys

from run_frames import arguments, closed_z, write_atomic

TOOL = "run_lammpsdump"


def frame_text(run, t, z_bounds):
    images = run["image"] is not None
    columns = "id type x y z " + ("ix iy iz " if images else "") + "vx vy vz radius mass"
    boundary = " ".join("pp" if b == "periodic" else "ff" for b in run["boundary"])
    lx, ly, _ = (float(x) for x in run["edges"][t])
    lines = ["ITEM: TIMESTEP", str(int(run["step"][t])), "ITEM: NUMBER OF ATOMS",
             str(len(run["diameter"])), f"ITEM: BOX BOUNDS {boundary}", f"0.0 {lx!r}",
             f"0.0 {ly!r}", f"{z_bounds[0]!r} {z_bounds[1]!r}", f"ITEM: ATOMS {columns}"]
    position, velocity = run["position"][t], run["velocity"][t]
    image = run["image"][t] if images else [()] * len(position)
    for i, (p, a, v, d, m) in enumerate(zip(position, image, velocity, run["diameter"],
                                            run["mass"])):
        numbers = " ".join(repr(float(x)) for x in p)
        counts = "".join(f" {int(k)}" for k in a)
        rest = " ".join(repr(float(x)) for x in (*v, d / 2, m))
        lines.append(f"{i + 1} 1 {numbers}{counts} {rest}")
    return "\n".join(lines) + "\n"


def main(argv):
    run, frames, out = arguments(TOOL, argv, __doc__, ".lammpstrj")
    z_bounds = closed_z(run, frames)

    def write(path):
        with open(path, "w", encoding="ascii") as handle:
            for t in frames:
                handle.write(frame_text(run, t, z_bounds))
    write_atomic(TOOL, out, write)
    print(f"{TOOL}: {out}: {len(frames)} frames of {len(run['diameter'])} particles, z bounds "
          f"[{z_bounds[0]:g}, {z_bounds[1]:g}]")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
