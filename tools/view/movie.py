#!/usr/bin/python3
"""A side-view movie of one Leidenfrost run: gnuplot frames, MP4 and animated GIF (ffmpeg).

usage:
  movie.py --run RUN.h5 --out DIR [--from T] [--fps 25] [--depth 3]
      frames of every snapshot of RUN.h5 at t >= T (default: its t_eq)
  movie.py --study results/<study> --family F --d D --simulate build/bin/simulate --out DIR
           [--length 20] [--dt 0.1] [--t-eq T] [--needs]
      the run of S_d (seed 1) of family F (or the Fig. 1 run of diameter d, --family fig1):
      its RUN.h5 when its snapshots are dense enough (spacing <= dt), otherwise a run of its own,
      the same RUN.json with dt_snap = dt, t_meas = length and t_eq (default the run's own),
      simulated into DIR/RUN.h5 (and kept: a rerun with the same parameters reuses it).
      --needs prints the files that run needs first (its chained start profile) and exits.

Each frame is the x-z projection of the front slice y < depth d (drawn back to front, so the
spheres behind are hidden as in Fig. 1), every sphere a circle of radius d/2 coloured by its
speed |v| (log scale, fixed over the movie: the 99.5th percentile over all frames down to 1/50
of it), the floor as a grey band up to its height at that time, z_w = A sin(omega t + phase)
(z = 0 for the flat floor model), and the time in the title. Writes DIR/frames/NNNNN.png,
DIR/movie.mp4 (H.264, yuv420p) and DIR/movie.gif, each through a temporary renamed into place,
and prints one JSON line (files, frame count, time span). Exit 0 on success, 2 on bad input,
1 when simulate, gnuplot or ffmpeg fails.
"""
import argparse
import fractions
import json
import math
import os
import shutil
import subprocess
import sys


MAX_GB = 8


class BadInput(Exception):
    pass


def parse_d(text):
    try:
        return float(fractions.Fraction(text))
    except (ValueError, ZeroDivisionError):
        raise BadInput(f"--d {text!r}: expected a positive number or fraction such as 0.5 or 1/2")


def find_run_json(study, family, d):
    """The RUN.json of seed 1 of S_d in the study's manifests (fig1: the Fig. 1 run of d)."""
    seen = []
    for name in sorted(os.listdir(study)) if os.path.isdir(study) else []:
        manifest = os.path.join(study, name, "manifest.json")
        if not os.path.isfile(manifest):
            continue
        with open(manifest, encoding="utf-8") as handle:
            m = json.load(handle)
        if family == "fig1":
            runs = m.get("fig1", [])
        elif m.get("family") == family:
            runs = [r for r in m["runs"] if r["seed"] == min(x["seed"] for x in m["runs"])]
        else:
            continue
        for r in runs:
            seen.append(r["d"])
            if math.isclose(r["d"], d, rel_tol=1e-12):
                return os.path.join(study, r["dir"], "RUN.json")
    if not seen:
        raise BadInput(f"{study}: no manifest.json of family {family!r} "
                       "(run `make scale STUDY=<study>` first; families: the study's, or fig1)")
    raise BadInput(f"--d {d:g}: not a diameter of {family} in {study} "
                   f"(allowed: {', '.join(f'{x:g}' for x in sorted(set(seen)))})")


def start_profile(run_json_path):
    with open(run_json_path, encoding="utf-8") as handle:
        profile = json.load(handle).get("start", {}).get("profile")
    return os.path.normpath(os.path.join(os.path.dirname(run_json_path), profile)) if profile else None


def snapshot_spacing(h5):
    import h5py
    import numpy as np
    with h5py.File(h5, "r") as f:
        t = f["particles/all/position/time"][()]
    return float(np.max(np.diff(t[:-1]))) if len(t) > 2 else math.inf


def movie_run(args, run_json_path):
    """The RUN.h5 to draw: the study's own when dense enough, else one simulated into --out."""
    own = os.path.join(os.path.dirname(run_json_path), "RUN.h5")
    if os.path.isfile(own) and snapshot_spacing(own) <= args.dt * (1 + 1e-9):
        return own
    with open(run_json_path, encoding="utf-8") as handle:
        run = json.load(handle)
    if run.get("scene") != "leidenfrost":
        raise BadInput(f"{run_json_path}: scene {run.get('scene')!r}: a movie needs leidenfrost")
    profile = start_profile(run_json_path)
    if profile:
        if not os.path.isfile(profile):
            raise BadInput(f"{run_json_path}: start.profile {profile} does not exist yet "
                           f"(make it first: make {profile})")
        run["start"]["profile"] = os.path.relpath(profile, args.out)
    if args.t_eq is not None:
        run["run"]["t_eq"] = args.t_eq
    run["run"]["t_meas"] = args.length
    run["run"]["dt_snap"] = args.dt
    run["run"]["dt_block"] = min(run["run"]["dt_block"], args.length)
    run.setdefault("provenance", {})["movie_of"] = run_json_path
    # simulate keeps every snapshot in memory (60 bytes a particle: position and velocity in
    # double, image in int32), and about twice more while writing RUN.h5 and its checkpoints:
    # refuse what would not fit a workstation.
    snapshots = (run["run"]["t_eq"] + args.length) / args.dt + 1
    gigabytes = 3 * 60 * run["system"]["N"] * snapshots / 1e9
    if gigabytes > MAX_GB:
        raise BadInput(f"{snapshots:.0f} snapshots of {run['system']['N']} particles need about "
                       f"{gigabytes:.1f} GB (limit {MAX_GB}): shorten --t-eq or --length, or "
                       "raise --dt")
    text = json.dumps(run, indent=2) + "\n"
    params, h5 = os.path.join(args.out, "RUN.json"), os.path.join(args.out, "RUN.h5")
    if os.path.isfile(h5) and os.path.isfile(params) and open(params, encoding="utf-8").read() == text:
        return h5
    with open(params + ".tmp", "w", encoding="utf-8") as handle:
        handle.write(text)
    os.replace(params + ".tmp", params)
    done = subprocess.run([args.simulate, "--quiet", "--params", params, "--out", h5],
                          stdout=subprocess.DEVNULL)
    if done.returncode != 0:
        raise RuntimeError(f"simulate --params {params} failed (exit {done.returncode})")
    return h5


def read_frames(h5, t_from):
    """The snapshots at t >= t_from (None: the run's t_eq) and what a frame shows of the run."""
    import h5py
    import numpy as np
    with h5py.File(h5, "r") as f:
        run = json.loads(f.attrs["run_json"])
        if t_from is None:
            t_from = run["run"]["t_eq"]
        p = f["particles/all"]
        t = p["position/time"][()]
        keep = np.nonzero(t >= t_from - 1e-9)[0]
        if len(keep) == 0:
            raise BadInput(f"{h5}: no snapshot at t >= {t_from:g} (last at t = {t[-1]:g})")
        return {"run": run, "time": t[keep], "position": p["position/value"][keep[0]:keep[-1] + 1],
                "velocity": p["velocity/value"][keep[0]:keep[-1] + 1],
                "d": float(f.attrs["d"]), "l": float(f.attrs["l"])}


def floor_height(run, t):
    floor = run["system"]["floor"]
    if floor.get("kind") == "thermal" or floor.get("model", "exact") == "flat":
        return 0.0  # a plane at rest at z = 0
    return floor["A"] * math.sin(floor["omega"] * t + floor.get("phase", 0.0))


def log_tics(lo, hi):
    """1, 2 and 5 times the powers of ten in [lo, hi]."""
    tics = []
    for k in range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1):
        tics += [m * 10.0 ** k for m in (1, 2, 5) if lo <= m * 10.0 ** k <= hi]
    return tics


def write_frames(frames, depth, folder):
    """The data and the gnuplot script of every frame; returns the script's path."""
    import numpy as np
    d, L = frames["d"], frames["l"]
    speed = np.linalg.norm(frames["velocity"], axis=2)
    vmax = float(np.percentile(speed, 99.5))
    z = frames["position"][:, :, 2]
    ztop = float(np.percentile(z, 99.9)) + d
    zbot = -frames["run"]["system"]["floor"].get("A", 0.0) - 0.6 * d  # thermal floor: no A
    H = 960
    top, bottom, left, cbspace = 60, 60, 70, 150
    ph = H - top - bottom
    W = 2 * round((left + ph * (L + 0.2 * d) / (ztop - zbot) + cbspace) / 2)
    data = os.path.join(folder, "frames.dat")
    with open(data, "w", encoding="ascii") as handle:
        for k in range(len(frames["time"])):
            pos = frames["position"][k]
            front = np.nonzero(pos[:, 1] < depth * d)[0]
            front = front[np.argsort(-pos[front, 1])]  # back to front
            for i in front:
                handle.write(f"{pos[i, 0]:.6g} {pos[i, 2]:.6g} {d / 2:.6g} "
                             f"{max(speed[k, i], vmax / 50):.6g}\n")
            handle.write("\n\n")
    lines = [f'set terminal pngcairo size {W},{H} font "Sans,12" enhanced',
             'set palette defined (0 "#000040", 0.25 "#2050C0", 0.5 "#20A0A0", 0.75 "#F0C020", 1 "#D02000")',
             f"set logscale cb; set cbrange [{vmax / 50:.6g}:{vmax:.6g}]",
             f"set cbtics ({', '.join(f'{v:g}' for v in log_tics(vmax / 50, vmax))})",
             'set cblabel "|v| [(g d_1)^{1/2}]" offset 1; set format cb "%g"',
             f"set xrange [{-0.1 * d:.6g}:{L + 0.1 * d:.6g}]; set yrange [{zbot:.6g}:{ztop:.6g}]",
             "set size ratio -1",
             f"set lmargin at screen {left / W:.6f}; set rmargin at screen {(W - cbspace) / W:.6f}",
             f"set tmargin at screen {1 - top / H:.6f}; set bmargin at screen {bottom / H:.6f}",
             f"set colorbox user origin screen {(W - cbspace + 20) / W:.6f}, screen {bottom / H:.6f} "
             f"size screen {20 / W:.6f}, screen {ph / H:.6f}",
             'set xlabel "x [d_1]"; set ylabel "z [d_1]"',
             "set style fill solid 1.0 noborder"]
    for k, t in enumerate(frames["time"]):
        zw = floor_height(frames["run"], float(t))
        lines += [f'set output "{os.path.join(folder, f"{k:05d}.png")}"',
                  f'set title "d = {d:g}, N = {frames["position"].shape[1]}, t = {t:.2f} (d_1/g)^{{1/2}}"',
                  f"set object 1 rect from graph 0, first {zbot:.6g} to graph 1, first {zw:.6g} "
                  'fc rgb "#909090" fs solid 1.0 noborder behind',
                  f'plot "{data}" index {k} using 1:2:3:4 with circles lc palette notitle']
    lines.append("set output")
    script = os.path.join(folder, "frames.gp")
    with open(script, "w", encoding="ascii") as handle:
        handle.write("\n".join(lines) + "\n")
    return script


def run_tool(command, what):
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{what} failed (exit {done.returncode}): {done.stderr.strip()[-500:]}")


def encode(folder, out, fps):
    """movie.mp4 and movie.gif from the frames, each written to a temporary and renamed."""
    pattern = os.path.join(folder, "%05d.png")
    outputs = {"mp4": ["-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20"],
               "gif": ["-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"]}
    written = {}
    for ext, options in outputs.items():
        target = os.path.join(out, f"movie.{ext}")
        temporary = os.path.join(out, f"movie.tmp{os.getpid()}.{ext}")
        try:
            run_tool(["ffmpeg", "-y", "-loglevel", "error", "-framerate", str(fps), "-i", pattern,
                      *options, temporary], f"ffmpeg ({ext})")
            os.replace(temporary, target)
        finally:
            if os.path.exists(temporary):
                os.remove(temporary)
        written[ext] = target
    return written


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", help="RUN.h5 to draw")
    parser.add_argument("--study", help="results/<study> (with --family and --d)")
    parser.add_argument("--family", help="a family of the study, or fig1")
    parser.add_argument("--d", help="the diameter (0.5 or 1/2)")
    parser.add_argument("--simulate", help="the simulate binary (for a run of its own)")
    parser.add_argument("--out", help="output folder")
    parser.add_argument("--length", type=float, default=20, help="movie run: t_meas (default 20)")
    parser.add_argument("--dt", type=float, default=0.1, help="time between frames (default 0.1)")
    parser.add_argument("--t-eq", type=float, help="movie run: t_eq (default: the run's)")
    parser.add_argument("--from", dest="t_from", type=float, help="first frame time (default t_eq)")
    parser.add_argument("--fps", type=int, default=25, help="frames per second (default 25)")
    parser.add_argument("--depth", type=float, default=3, help="front slice y < depth d (default 3)")
    parser.add_argument("--needs", action="store_true", help="print the files needed first, exit")
    args = parser.parse_args(argv[1:])
    try:
        if not (args.dt > 0 and args.length > 0 and args.fps > 0 and args.depth > 0):
            raise BadInput("--dt, --length, --fps and --depth must be > 0")
        if args.run:
            h5 = args.run
        elif args.study and args.family and args.d:
            run_json = find_run_json(args.study, args.family, parse_d(args.d))
            if args.needs:
                print(start_profile(run_json) or "")
                return 0
            if not args.simulate or not args.out:
                raise BadInput("--study needs --simulate and --out")
            os.makedirs(args.out, exist_ok=True)
            h5 = movie_run(args, run_json)
        else:
            raise BadInput("give --run RUN.h5, or --study, --family and --d")
        if not args.out:
            raise BadInput("--out is required")
        if not os.path.isfile(h5):
            raise BadInput(f"{h5}: no such RUN.h5")
        frames = read_frames(h5, args.t_from)
        folder = os.path.join(args.out, "frames")
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        run_tool(["gnuplot", write_frames(frames, args.depth, folder)], "gnuplot")
        written = encode(folder, args.out, args.fps)
    except BadInput as error:
        print(f"movie: {error}", file=sys.stderr)
        return 2
    except RuntimeError as error:
        print(f"movie: {error}", file=sys.stderr)
        return 1
    t = frames["time"]
    print(json.dumps({"run": h5, "frames": len(t), "t_first": float(t[0]), "t_last": float(t[-1]),
                      "fps": args.fps, **written}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
