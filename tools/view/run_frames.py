"""What the exports of tools/view share (run_extxyz.py, run_gsd.py, run_lammpsdump.py): the
snapshots of a RUN.h5 as numpy arrays, the choice of frames, the closed box that formats without
open boundaries need, and the atomic write. Bad input ends the tool with exit 2 and a message
naming the file; nothing is left half written."""
import argparse
import os
import sys


def fail(tool, message):
    print(f"{tool}: {message}", file=sys.stderr)
    sys.exit(2)


def frame_list(tool, spec, count):
    """The snapshot indices of --frames: all, last or I,J,..."""
    if spec == "all":
        return list(range(count))
    if spec == "last":
        return [count - 1]
    try:
        frames = [int(x) for x in spec.split(",")]
    except ValueError:
        fail(tool, f"--frames {spec!r}: expected all, last or comma-separated snapshot indices")
    for i in frames:
        if not 0 <= i < count:
            fail(tool, f"--frames: snapshot {i} out of range "
                 f"(the run has {count}: 0 .. {count - 1})")
    return frames


def arguments(tool, argv, doc, extension):
    """The command line of every export, RUN.h5 [--out FILE] [--frames all|last|I,J,...]: the
    run read, the frames chosen and the output (default: RUN.h5 with `extension`)."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("run", help="RUN.h5 written by simulate")
    parser.add_argument("--out", help=f"output {extension} (default: beside RUN.h5)")
    parser.add_argument("--frames", default="all", help="all (default), last or I,J,...")
    args = parser.parse_args(argv[1:])
    run = read_run(tool, args.run)
    out = args.out or os.path.splitext(args.run)[0] + extension
    return run, frame_list(tool, args.frames, len(run["time"])), out


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def read_run(tool, path):
    """Snapshots (time, step, position, velocity, image or None), box edges [T][3], boundary,
    diameter and mass per particle, and the root attributes scene, d and z_top of a RUN.h5."""
    import h5py
    try:
        f = h5py.File(path, "r")
    except OSError as error:
        fail(tool, f"{path}: cannot open as HDF5 ({error})")
    with f:
        particles = f.get("particles/all")
        if particles is None or "position" not in particles or "diameter" not in particles:
            fail(tool, f"{path}: no /particles/all/position and /particles/all/diameter "
                 "(not a RUN.h5 of this code version or later)")
        box = particles["box"]
        edges = box["edges/value"][()]
        T = len(particles["position/time"])
        if edges.shape != (T, 3):
            fail(tool, f"{path}: /particles/all/box/edges/value has shape {list(edges.shape)}, "
                 f"expected [{T}, 3] (a RUN.h5 of an earlier layout: simulate it again)")
        if T == 0:
            fail(tool, f"{path}: no snapshot")
        return {"time": particles["position/time"][()], "step": particles["position/step"][()],
                "position": particles["position/value"][()],
                "velocity": particles["velocity/value"][()],
                "image": particles["image/value"][()] if "image" in particles else None,
                "edges": edges, "boundary": [text(b) for b in box.attrs["boundary"]],
                "diameter": particles["diameter"][()], "mass": particles["mass"][()],
                "scene": text(f.attrs["scene"]), "d": float(f.attrs["d"]),
                "z_top": float(f.attrs["z_top"])}


def closed_z(run, frames):
    """[z_lo, z_hi]: along a boundary 'none' (the open top of the column) a box that holds every
    sphere of the frames: from min(0, lowest bottom) to max(z_top, highest top); a periodic z
    keeps the run's box [0, edges_z]."""
    if run["boundary"][2] == "periodic":
        return 0.0, float(run["edges"][frames[0]][2])
    z = run["position"][frames][:, :, 2]
    radius = float(run["diameter"].max()) / 2
    return min(0.0, float(z.min()) - radius), max(run["z_top"], float(z.max()) + radius)


def write_atomic(tool, out, write):
    """write(temporary path), then the temporary renamed to `out`; on failure nothing is left."""
    temporary = f"{out}.tmp{os.getpid()}"
    try:
        write(temporary)
        os.replace(temporary, out)
    except OSError as error:
        fail(tool, f"{out}: cannot write ({error})")
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
