#!/usr/bin/python3
"""Work a neighbour-list engine would do, estimated from a box run with dense snapshots.

  tools/engine/neighbour_list_estimate.py RUN.h5 [--h 0.05,0.1,0.15,0.25]

A list engine keeps for each particle the partners whose cube of half-width h around their
list centre (the position at the last rebuild) can bring them within d of the particle's own
cube, and rebuilds a particle's list when it leaves its cube. For each h this prints the mean
and largest list (centres within d + 2 sqrt(3) h, the Euclidean bound of two such cubes, at the
first snapshot of the measured window) and the rebuilds per pair collision (N over the mean
time to leave the cube, from the snapshots, over the run's pair collisions per time unit).
The exit times are resolved to the snapshot interval only: make it small against the mean
free time (dt_snap = 0.005 for the bench boxes). Needs a box run (periodic in x, y, z).
"""
import argparse
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree


def die(msg):
    print(f"neighbour_list_estimate: {msg}", file=sys.stderr)
    sys.exit(2)


def half_widths(text):
    """The --h list: positive numbers below 0.5 (a cube wider than d is no neighbour list)."""
    try:
        hs = [float(v) for v in text.split(",")]
    except ValueError:
        die(f"--h {text}: not a comma-separated list of numbers")
    if not hs or any(not 0 < h < 0.5 for h in hs):
        die(f"--h {text}: every half-width must lie in (0, 0.5) d")
    return hs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("run_h5")
    ap.add_argument("--h", default="0.05,0.1,0.15,0.25", help="cube half-widths in d")
    a = ap.parse_args()
    hs = half_widths(a.h)
    try:
        f = h5py.File(a.run_h5, "r")
    except OSError as e:
        die(f"{a.run_h5}: not a readable RUN.h5 ({e})")
    with f:
        scene = f.attrs.get("scene", b"")
        if (scene.decode() if isinstance(scene, bytes) else scene) != "box":
            die(f"{a.run_h5}: attribute scene must be 'box' (a periodic box run)")
        if "particles/all/position/value" not in f:
            die(f"{a.run_h5}: no snapshots (particles/all/position): run it with dt_snap > 0")
        pos = f["/particles/all/position/value"]
        times = f["/particles/all/position/time"][:]
        L = f["/particles/all/box/edges/value"][0]  # a cuboid's edges [3]
        d = float(f.attrs["d"])
        rate = float(f.attrs["events_pair"]) / float(f.attrs["t_end"])
        start = int(np.searchsorted(times, float(f.attrs["t_eq"])))
        if len(times) - start < 10:
            die(f"{a.run_h5}: {len(times) - start} snapshots in the measured window, at least 10 "
                "needed (run.dt_snap small against run.t_meas)")
        frames = pos[start:] / d
    times = times[start:] - times[start]
    x0 = frames[0]
    n = len(x0)
    box = L / d
    tree = cKDTree(np.mod(x0, box), boxsize=box)
    print(f"N = {n}, pair collisions per time unit {rate:.4g}, snapshots every "
          f"{times[1]:.3g} over {times[-1]:.3g}")
    for h in hs:
        lists = tree.query_ball_point(np.mod(x0, box), 1 + 2 * np.sqrt(3) * h,
                                      return_length=True) - 1
        disp = np.zeros_like(x0)
        exit_t = np.full(n, np.nan)
        for s in range(1, len(frames)):
            step = frames[s] - frames[s - 1]
            disp += step - box * np.round(step / box)  # unwrapped displacement
            left = (np.abs(disp).max(axis=1) > h) & np.isnan(exit_t)
            exit_t[left] = times[s]
        exited = np.mean(~np.isnan(exit_t))
        rebuilds = n / np.nanmean(exit_t) / rate
        print(f"h = {h:g} d: list mean {lists.mean():.1f}, largest {lists.max()}; "
              f"{exited:.2f} of the particles left their cube in the window; "
              f"rebuilds per pair collision {rebuilds:.2f}")


if __name__ == "__main__":
    main()
