#!/usr/bin/python3
"""RUN.h5 -> GSD (HOOMD-blue's format, read by OVITO and MDAnalysis): one frame per snapshot.

usage: run_gsd.py RUN.h5 [--out RUN.gsd] [--frames all|last|I,J,...]

Each frame holds, as HOOMD defines them (gsd.hoomd, single precision):
    configuration.step       the H5MD step (events processed before the snapshot)
    configuration.box        [Lx, Ly, Lz, 0, 0, 0]: a cuboid centred on the origin, as HOOMD's
                             boxes are (they span [-L/2, L/2) along each axis)
    particles.position       RUN.h5's position minus the box centre `origin`
    particles.image          RUN.h5's periodic images (H5MD's image element): position + image
                             * L is the unwrapped position, continuous in time
    particles.velocity, diameter, mass; one type "X"
    log/run/time             the snapshot's time [sqrt(d_1/g)]
    log/run/origin           the RUN.h5 coordinates of the box centre [d_1]
Lengths in d_1, velocities in sqrt(g d_1), masses in m_1 (docs/PHYSICS.md section 1). x and y
(and z in the box scene) are the run's periodic box. GSD knows no open boundary: along the
column's open z the box is only a bounding height, from min(0, lowest sphere bottom) to
max(z_top, highest sphere top) over the frames written, the same for all of them, with image 0.
A coordinate that single precision rounds onto the upper face L/2 is moved to -L/2 and its
image raised by one, so that every position lies in HOOMD's box.
The output (default: RUN.h5 with the extension .gsd) is written to a temporary and renamed.
Exit 0 on success, 2 on bad input (a message names the file and the dataset).
"""
import sys

from run_frames import arguments, closed_z, fail, write_atomic

TOOL = "run_gsd"


def gsd_module():
    try:
        import gsd
        import gsd.hoomd
    except ImportError as error:
        fail(TOOL, f"cannot import gsd ({error}; Debian: python3-gsd)")
    return gsd


def box_of(run, frames):
    """The GSD box lengths [3] and the RUN.h5 coordinates of its centre [3]."""
    import numpy as np
    z_lo, z_hi = closed_z(run, frames)
    lx, ly, _ = run["edges"][frames[0]]
    lengths = np.array([lx, ly, z_hi - z_lo])
    return lengths, np.array([lx / 2, ly / 2, (z_lo + z_hi) / 2])


def centred(position, image, lengths, origin, periodic):
    """Single-precision positions in [-L/2, L/2) and their images."""
    import numpy as np
    p = (position - origin).astype(np.float32)
    image = image.astype(np.int32)
    half = (lengths / 2).astype(np.float32)
    for k in np.nonzero(periodic)[0]:
        over = p[:, k] >= half[k]
        p[over, k] -= np.float32(lengths[k])
        image[over, k] += 1
    return p, image


def frame(gsd, run, t, lengths, origin):
    import numpy as np
    Frame = getattr(gsd.hoomd, "Frame", None) or gsd.hoomd.Snapshot
    f = Frame()
    n = len(run["diameter"])
    periodic = np.array([b == "periodic" for b in run["boundary"]])
    image = run["image"][t] if run["image"] is not None else np.zeros((n, 3), np.int32)
    position, image = centred(run["position"][t], image * periodic, lengths, origin, periodic)
    f.configuration.step = int(run["step"][t])
    f.configuration.dimensions = 3
    f.configuration.box = [*lengths, 0.0, 0.0, 0.0]
    f.particles.N = n
    f.particles.types = ["X"]
    f.particles.typeid = np.zeros(n, np.uint32)
    f.particles.position = position
    f.particles.image = image
    f.particles.velocity = run["velocity"][t].astype(np.float32)
    f.particles.diameter = run["diameter"].astype(np.float32)
    f.particles.mass = run["mass"].astype(np.float32)
    f.log["run/time"] = np.array([run["time"][t]], dtype=np.float64)
    f.log["run/origin"] = np.asarray(origin, dtype=np.float64)
    return f


def main(argv):
    run, frames, out = arguments(TOOL, argv, __doc__, ".gsd")
    gsd = gsd_module()
    lengths, origin = box_of(run, frames)
    mode = "wb" if int(gsd.__version__.split(".")[0]) < 3 else "w"

    def write(path):
        with gsd.hoomd.open(path, mode) as trajectory:
            for t in frames:
                trajectory.append(frame(gsd, run, t, lengths, origin))
    write_atomic(TOOL, out, write)
    print(f"{TOOL}: {out}: {len(frames)} frames of {len(run['diameter'])} particles, box "
          f"{' x '.join(f'{x:g}' for x in lengths)} centred on RUN.h5's "
          f"({', '.join(f'{x:g}' for x in origin)})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
