#!/usr/bin/python3
"""The views of a run (tools/view/, RUN.xdmf), checked against RUN.h5 as h5py reads it.

usage: view_check.py CHECK SIMULATE SCRATCH
  CHECK: h5md | xdmf | extxyz | gsd | lammpsdump | mdanalysis | movie; SIMULATE: the simulate
  binary; SCRATCH: an empty folder of this check.
simulate runs tests/simulate/mda_leidenfrost.json (60 particles, 6 snapshots: t = 0, every 2 and
the end) into SCRATCH, then
  h5md        the H5MD additions of RUN.h5: units module and unit strings, diameter, mass,
              species, id per particle; RUN.xdmf.h5's per-snapshot views equal to their rows
              of RUN.h5, which holds no global heap (the rules of H5MD itself:
              tests/simulate/h5md_check.py)
  xdmf        meshio's time-series reader reads RUN.xdmf beside RUN.h5: every snapshot's
              positions (they change with the step), velocity, diameter and time exactly equal
              to h5py's; and the geometry of every grid, which ParaView reads
  extxyz      tools/view/run_extxyz.py writes an extended XYZ that parses back to exactly the
              positions, velocities, radii, box, pbc, time and step of every snapshot; MDAnalysis's
              XYZ reader reads the same positions; bad --frames exits 2 without output
  gsd         tools/view/run_gsd.py writes a GSD that gsd.hoomd reads back: per frame the step,
              the time, the box, positions inside it that are RUN.h5's less the box centre,
              images that unwrap as RUN.h5's do, velocities, diameters, masses (single
              precision); bad input exits 2 without output
  lammpsdump  tools/view/run_lammpsdump.py writes a dump that MDAnalysis's LAMMPSDUMP reader
              reads back: box, step, positions (shifted by the lower bounds, as it reads them),
              unwrapped positions with unwrap_images=True, velocities; bad input exits 2
  mdanalysis  the Universe(...) call of docs/HOWTO.md after `import leidenfrost_results` gives
              every frame's positions, velocities, box and time (MDAnalysis keeps float32:
              relative 1e-6), the unwrapped positions with unwrap_images=True, and the
              observables of the frame's time (z_cm the mean height of its positions); the
              package still imports without MDAnalysis
  movie       tools/view/movie.py makes frames, movie.mp4 and movie.gif of a dense run (snapshots
              every 0.1 from t_eq = 0.5 to 1.5: 11 frames), counted by ffprobe; with --study
              it finds S_d in a manifest, makes a dense run of its own from the study's sparse
              one (11 frames), reuses it on a second call, and refuses a d not in the study
Exit 0 when the check passes, 1 when it fails, 77 when a Python module it needs is missing.
"""
import json
import os
import shlex
import subprocess
import sys
import warnings

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
TOOLS = os.path.join(SOURCE, "tools", "view")
PYTHON = os.path.join(SOURCE, "python")
CHECKS = ("h5md", "xdmf", "extxyz", "gsd", "lammpsdump", "mdanalysis", "movie")
PARAMS = os.path.join(SOURCE, "tests", "simulate", "mda_leidenfrost.json")
failures = []


def expect(ok, message):
    if not ok:
        failures.append(message)


def simulate(binary, params, folder):
    h5 = os.path.join(folder, "RUN.h5")
    done = subprocess.run([binary, "--quiet", "--params", params, "--out", h5],
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"view_check: simulate failed: {done.stderr}")
    return h5


def read_h5(h5):
    import h5py
    with h5py.File(h5, "r") as f:
        p = f["particles/all"]
        run = {"time": p["position/time"][()], "step": p["position/step"][()],
               "position": p["position/value"][()], "velocity": p["velocity/value"][()],
               "image": p["image/value"][()], "edges": p["box/edges/value"][()],
               "diameter": p["diameter"][()], "mass": p["mass"][()],
               "z_cm": p.file["observables/z_cm/value"][()],
               "series_time": p.file["observables/z_cm/time"][()],
               "d": float(f.attrs["d"]), "N": int(f.attrs["N"]), "z_top": float(f.attrs["z_top"])}
    run["unwrapped"] = run["position"] + run["image"] * run["edges"][:, None, :]
    return run


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def check_h5md(h5, run):
    import h5py
    import numpy as np
    units = {"particles/all/position/value": "d1", "particles/all/position/time": "tau",
             "particles/all/velocity/value": "d1 tau-1", "particles/all/velocity/time": "tau",
             "particles/all/box/edges/value": "d1", "particles/all/diameter": "d1",
             "particles/all/mass": "m1", "observables/z_cm/value": "d1",
             "observables/kinetic_energy/value": "m1 d1+2 tau-2", "observables/z_cm/time": "tau"}
    with h5py.File(h5, "r") as f:
        expect(list(f["h5md/modules/units"].attrs["version"]) == [1, 0], "units module version")
        expect("tau = sqrt(d_1/g)" in text(f["h5md/modules/units"].attrs["system"]), "unit system")
        for name, unit in units.items():
            got = text(f[name].attrs.get("unit", b"(none)"))
            expect(got == unit, f"{name}: unit {got!r}, expected {unit!r}")
        expect("unit" not in f["particles/all/position/step"].attrs, "a step has no unit")
        n, d = run["N"], run["d"]
        p = f["particles/all"]
        expect(np.array_equal(p["diameter"][()], np.full(n, d)), "diameter is not d per particle")
        expect(np.array_equal(p["mass"][()], np.full(n, d ** 3)), "mass is not d^3 per particle")
        expect(np.array_equal(p["species"][()], np.zeros(n)), "species is not 0 per particle")
        expect(np.array_equal(p["id"][()], np.arange(n)), "id is not 0 .. N-1")
        boundary = [text(b) for b in p["box"].attrs["boundary"]]
        expect(boundary == ["periodic", "periodic", "none"], f"boundary {boundary}")
    views = os.path.splitext(h5)[0] + ".xdmf.h5"
    with h5py.File(views, "r") as f:
        for t in range(len(run["time"])):
            for element in ("position", "velocity"):
                view = f[f"{element}/{t}"]
                expect(view.is_virtual, f"{views}: {element}/{t} is not a virtual dataset")
                expect(np.array_equal(view[()], run[element][t]),
                       f"{views}: {element}/{t} differs from {element}/value[{t}] of RUN.h5")
    # RUN.h5 keeps no global heap (the views' mappings live in one): docs/RELIABILITY.md
    with open(h5, "rb") as handle:
        expect(b"GCOL" not in handle.read(), f"{h5} holds a global heap collection")


def check_xdmf(h5, run):
    import numpy as np
    from meshio.xdmf import TimeSeriesReader
    xdmf = os.path.splitext(h5)[0] + ".xdmf"
    expect(os.path.isfile(xdmf), f"{xdmf} not written beside {h5}")
    frames = len(run["time"])
    expect(frames == 6 and not np.array_equal(run["position"][0], run["position"][-1]),
           "the run should have 6 distinct snapshots")
    with TimeSeriesReader(xdmf) as reader:
        expect(reader.num_steps == frames, f"{reader.num_steps} steps, expected {frames}")
        points, cells = reader.read_points_cells()
        expect(np.array_equal(points, run["position"][0]), "snapshot 0: points differ")
        expect(len(cells) == 1 and cells[0].type == "vertex" and len(cells[0].data) == run["N"],
               "the topology is not one vertex per particle")
        for k in range(reader.num_steps):
            t, point_data, _ = reader.read_data(k)
            expect(t == run["time"][k], f"snapshot {k}: time {t}, expected {run['time'][k]}")
            # The positions of step k as meshio gives them: a point attribute of every step.
            expect(np.array_equal(point_data.get("position"), run["position"][k]),
                   f"snapshot {k}: meshio's positions are not snapshot {k}'s")
            expect(np.array_equal(point_data["velocity"], run["velocity"][k]),
                   f"snapshot {k}: velocity differs")
            expect(np.array_equal(point_data["diameter"], run["diameter"]),
                   f"snapshot {k}: diameter differs")
            # meshio's time series keeps the first grid's geometry (a fixed mesh); the geometry of
            # grid k, which ParaView reads, through the same reader code:
            reader.mesh_grid = reader.collection[k]
            points, _ = reader.read_points_cells()
            expect(np.array_equal(points, run["position"][k]), f"snapshot {k}: points differ")


def parse_extxyz(path):
    frames = []
    with open(path, encoding="ascii") as handle:
        lines = handle.read().splitlines()
    i = 0
    while i < len(lines):
        n = int(lines[i])
        header = dict(item.split("=", 1) for item in shlex.split(lines[i + 1]))
        rows = [line.split() for line in lines[i + 2:i + 2 + n]]
        frames.append({"header": header, "species": [r[0] for r in rows],
                       "values": [[float(x) for x in r[1:]] for r in rows]})
        i += 2 + n
    return frames


def check_extxyz(h5, run, folder):
    import numpy as np
    out = os.path.join(folder, "run.xyz")
    done = subprocess.run([sys.executable, os.path.join(TOOLS, "run_extxyz.py"), h5, "--out", out],
                          capture_output=True, text=True)
    expect(done.returncode == 0, f"run_extxyz failed: {done.stderr}")
    frames = parse_extxyz(out)
    expect(len(frames) == len(run["time"]), f"{len(frames)} frames, expected {len(run['time'])}")
    for t, frame in enumerate(frames):
        h = frame["header"]
        expect(h["Properties"] == "species:S:1:pos:R:3:radius:R:1:velo:R:3", "Properties")
        expect(h["pbc"] == "T T F", f"pbc {h['pbc']!r}")
        lattice = np.array([float(x) for x in h["Lattice"].split()]).reshape(3, 3)
        expect(np.array_equal(lattice, np.diag(run["edges"][t])), f"frame {t}: Lattice differs")
        expect(float(h["Time"]) == run["time"][t] and int(h["Step"]) == run["step"][t],
               f"frame {t}: Time or Step differs")
        v = np.array(frame["values"])
        expect(set(frame["species"]) == {"X"}, f"frame {t}: species {set(frame['species'])}")
        expect(np.array_equal(v[:, 0:3], run["position"][t]), f"frame {t}: positions differ")
        expect(np.array_equal(v[:, 3], run["diameter"] / 2), f"frame {t}: radii differ")
        expect(np.array_equal(v[:, 4:7], run["velocity"][t]), f"frame {t}: velocities differ")
    import MDAnalysis as mda
    u = mda.Universe(out, format="XYZ", topology_format="XYZ")
    expect(u.trajectory.n_frames == len(run["time"]), "MDAnalysis XYZ: frame count")
    for ts in u.trajectory:
        expect(np.allclose(ts.positions, run["position"][ts.frame], rtol=1e-6, atol=1e-6),
               f"MDAnalysis XYZ frame {ts.frame}: positions differ")
    expect_refused("run_extxyz.py", h5, os.path.join(folder, "bad.xyz"))


def expect_refused(tool, h5, out):
    """Bad input to a tools/view export: exit 2, a message naming it, no output left behind."""
    with open(out + ".h5", "w", encoding="ascii") as handle:
        handle.write("not HDF5\n")
    for args, says in ((["--frames", "7"], "out of range"), ([], "cannot open as HDF5")):
        source = h5 if args else out + ".h5"
        done = subprocess.run([sys.executable, os.path.join(TOOLS, tool), source, "--out", out,
                               *args], capture_output=True, text=True)
        leftovers = [n for n in os.listdir(os.path.dirname(out))
                     if n.startswith(os.path.basename(out)) and not n.endswith(".h5")]
        expect(done.returncode == 2 and says in done.stderr and not leftovers,
               f"{tool} {' '.join(args) or 'on a text file'}: exit {done.returncode}, "
               f"{done.stderr!r}, left {leftovers}")


def float32_close(got, want):
    """Equal to single precision: within 4 ulp of float32 at the largest magnitude."""
    import numpy as np
    want = np.asarray(want, dtype=float)
    scale = max(1.0, float(np.abs(want).max())) if want.size else 1.0
    return got.shape == want.shape and np.abs(got - want).max() <= 4 * 2.0 ** -24 * scale


def check_gsd(h5, run, folder):
    import gsd
    import gsd.hoomd
    import numpy as np
    out = os.path.join(folder, "run.gsd")
    done = subprocess.run([sys.executable, os.path.join(TOOLS, "run_gsd.py"), h5, "--out", out],
                          capture_output=True, text=True)
    expect(done.returncode == 0, f"run_gsd failed: {done.stderr}")
    z = run["position"][:, :, 2]
    z_lo, z_hi = min(0.0, z.min() - run["d"] / 2), max(run["z_top"], z.max() + run["d"] / 2)
    mode = "rb" if int(gsd.__version__.split(".")[0]) < 3 else "r"
    with gsd.hoomd.open(out, mode) as trajectory:
        expect(len(trajectory) == len(run["time"]), f"{len(trajectory)} GSD frames")
        for k, frame in enumerate(trajectory):
            lx, ly, _ = run["edges"][k]
            box = np.array([lx, ly, z_hi - z_lo])
            origin = np.array([lx / 2, ly / 2, (z_lo + z_hi) / 2])
            expect(np.allclose(frame.configuration.box, [*box, 0, 0, 0], rtol=1e-7),
                   f"GSD frame {k}: box {frame.configuration.box}")
            expect(frame.configuration.step == run["step"][k], f"GSD frame {k}: step")
            expect(np.array_equal(frame.log["run/time"], [run["time"][k]]) and
                   np.allclose(frame.log["run/origin"], origin, rtol=1e-15),
                   f"GSD frame {k}: log {frame.log}")
            p, image = frame.particles.position, frame.particles.image
            expect(np.all(p >= -box / 2) and np.all(p < box / 2),
                   f"GSD frame {k}: positions outside HOOMD's box [-L/2, L/2)")
            expect(float32_close(p + image * box + origin, run["unwrapped"][k]),
                   f"GSD frame {k}: position + image * L differs from RUN.h5's unwrapped")
            wrapped = p + origin + (image - run["image"][k]) * box
            expect(float32_close(wrapped, run["position"][k]),
                   f"GSD frame {k}: positions differ from RUN.h5's")
            expect(float32_close(frame.particles.velocity, run["velocity"][k]),
                   f"GSD frame {k}: velocities differ")
            expect(np.array_equal(frame.particles.diameter, run["diameter"].astype(np.float32))
                   and np.array_equal(frame.particles.mass, run["mass"].astype(np.float32)),
                   f"GSD frame {k}: diameters or masses differ")
    expect(np.count_nonzero(run["image"]) > 0, "no particle wrapped: images not tested")
    expect_refused("run_gsd.py", h5, os.path.join(folder, "bad.gsd"))


def check_lammpsdump(h5, run, folder):
    import MDAnalysis as mda
    import numpy as np
    out = os.path.join(folder, "run.lammpstrj")
    done = subprocess.run([sys.executable, os.path.join(TOOLS, "run_lammpsdump.py"), h5,
                           "--out", out], capture_output=True, text=True)
    expect(done.returncode == 0, f"run_lammpsdump failed: {done.stderr}")
    z = run["position"][:, :, 2]
    z_lo, z_hi = min(0.0, z.min() - run["d"] / 2), max(run["z_top"], z.max() + run["d"] / 2)
    lower = np.array([0.0, 0.0, z_lo])  # MDAnalysis moves the lower bounds to the origin
    for unwrap, want in ((False, "position"), (True, "unwrapped")):
        u = mda.Universe(out, format="LAMMPSDUMP", topology_format="LAMMPSDUMP",
                         unwrap_images=unwrap)
        expect(len(u.atoms) == run["N"] and u.trajectory.n_frames == len(run["time"]),
               f"LAMMPSDUMP: {len(u.atoms)} atoms, {u.trajectory.n_frames} frames")
        for ts in u.trajectory:
            k = ts.frame
            lx, ly, _ = run["edges"][k]
            expect(np.allclose(ts.dimensions, [lx, ly, z_hi - z_lo, 90, 90, 90], rtol=1e-6),
                   f"LAMMPSDUMP frame {k}: box {ts.dimensions}")
            expect(ts.data["step"] == run["step"][k], f"LAMMPSDUMP frame {k}: step")
            # unwrap_images adds image * (box length): along z that is z_hi - z_lo, iz = 0
            expect(float32_close(ts.positions, run[want][k] - lower),
                   f"LAMMPSDUMP frame {k} (unwrap_images={unwrap}): positions differ")
            expect(float32_close(ts.velocities, run["velocity"][k]),
                   f"LAMMPSDUMP frame {k}: velocities differ")
    expect(np.count_nonzero(run["image"]) > 0, "no particle wrapped: images not tested")
    expect_refused("run_lammpsdump.py", h5, os.path.join(folder, "bad.lammpstrj"))


def check_mdanalysis(h5, run):
    import numpy as np
    sys.path.insert(0, PYTHON)
    import MDAnalysis as mda
    import leidenfrost_results  # noqa: F401  registers the format, as docs/HOWTO.md shows
    u = mda.Universe(h5, format="RUNH5")  # the call of docs/HOWTO.md
    expect(len(u.atoms) == run["N"], f"{len(u.atoms)} atoms, expected {run['N']}")
    expect(u.trajectory.n_frames == len(run["time"]), "frame count")
    expect(np.array_equal(u.atoms.radii, run["diameter"] / 2), "radii are not d/2")
    expect(np.allclose(u.atoms.masses, run["d"] ** 3, rtol=1e-12), "masses are not d^3")
    matched = 0
    for ts in u.trajectory:
        k = ts.frame
        expect(np.allclose(ts.positions, run["position"][k], rtol=1e-6, atol=1e-6),
               f"frame {k}: positions differ")
        expect(np.allclose(ts.velocities, run["velocity"][k], rtol=1e-6, atol=1e-6),
               f"frame {k}: velocities differ")
        expect(np.allclose(ts.dimensions, [*run["edges"][k], 90, 90, 90], rtol=1e-6),
               f"frame {k}: box")
        expect(np.isclose(ts.time, run["time"][k], rtol=1e-6), f"frame {k}: time {ts.time}")
        expect(np.array_equal(ts.data["image"], run["image"][k]), f"frame {k}: images")
        # The observables of the frame's own time: z_cm is the mean height of its positions.
        if np.any(np.isclose(run["series_time"], run["time"][k], rtol=0, atol=1e-9)):
            matched += 1
            expect(abs(ts.data["z_cm"] - run["position"][k][:, 2].mean()) < 1e-12,
                   f"frame {k}: z_cm {ts.data['z_cm']} is not the mean height of its positions")
    expect(matched == len(run["time"]), f"observables found for {matched} frames")
    u.trajectory[-1]  # the final state, as docs/HOWTO.md shows
    expect(np.allclose(u.atoms.positions, run["position"][-1], rtol=1e-6, atol=1e-6),
           "u.trajectory[-1]: positions of the last snapshot")
    unwrapped = mda.Universe(h5, format="RUNH5", unwrap_images=True)
    for ts in unwrapped.trajectory:
        expect(float32_close(ts.positions, run["unwrapped"][ts.frame]),
               f"unwrap_images frame {ts.frame}: not position + image * edges")
    expect(np.count_nonzero(run["image"]) > 0, "no particle wrapped: images not tested")
    # Without MDAnalysis the package imports all the same (and registers nothing).
    done = subprocess.run([sys.executable, "-c", "import sys; sys.modules['MDAnalysis'] = None; "
                           "import leidenfrost_results as lr; print(hasattr(lr.mda, 'RunReader'))"],
                          capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=PYTHON))
    expect(done.returncode == 0 and done.stdout.strip() == "False",
           f"import without MDAnalysis: exit {done.returncode}, {done.stdout!r} {done.stderr!r}")


def ffprobe_frames(path):
    done = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                           "-show_entries", "stream=nb_read_frames,width,height", "-of", "json",
                           path], capture_output=True, text=True)
    if done.returncode != 0:
        return None
    return json.loads(done.stdout)["streams"][0]


def check_movie(binary, folder):
    with open(PARAMS, encoding="utf-8") as handle:
        params = json.load(handle)
    params["run"].update({"t_eq": 0.5, "t_meas": 1, "dt_snap": 0.1, "dt_block": 0.5, "dt_tick": 0.5})
    dense = os.path.join(folder, "dense.json")
    with open(dense, "w", encoding="utf-8") as handle:
        json.dump(params, handle)
    h5 = simulate(binary, dense, folder)
    out = os.path.join(folder, "movie")
    done = subprocess.run([sys.executable, os.path.join(TOOLS, "movie.py"), "--run", h5,
                           "--out", out, "--fps", "10"], capture_output=True, text=True)
    expect(done.returncode == 0, f"movie.py failed: {done.stderr}")
    pngs = sorted(os.listdir(os.path.join(out, "frames")))
    pngs = [p for p in pngs if p.endswith(".png")]
    expect(len(pngs) == 11, f"{len(pngs)} PNG frames, expected 11 (t = 0.5 .. 1.5 every 0.1)")
    for ext in ("mp4", "gif"):
        info = ffprobe_frames(os.path.join(out, f"movie.{ext}"))
        expect(info is not None and int(info["nb_read_frames"]) == 11,
               f"movie.{ext}: ffprobe frames {info}, expected 11")
    summary = json.loads(done.stdout.splitlines()[-1]) if done.returncode == 0 else {}
    expect(summary.get("frames") == 11 and abs(summary.get("t_first", 0) - 0.5) < 1e-9,
           f"summary {summary}")
    check_movie_of_study(binary, folder, params)


def check_movie_of_study(binary, folder, params):
    """--study: S_d found in the manifest, a dense run of its own made once and then reused."""
    study = os.path.join(folder, "study")
    run_dir = os.path.join(study, "dissipative", "d1", "seed1")
    os.makedirs(run_dir, exist_ok=True)
    sparse = dict(params, run=dict(params["run"], dt_snap=2, t_meas=8))  # the study's own run
    with open(os.path.join(run_dir, "RUN.json"), "w", encoding="utf-8") as handle:
        json.dump(sparse, handle)
    manifest = {"study": "test", "family": "dissipative", "fig1": [],
                "runs": [{"d": 1, "tag": "d1", "seed": 1, "N": 60, "dir": "dissipative/d1/seed1"}]}
    with open(os.path.join(study, "dissipative", "manifest.json"), "w", encoding="utf-8") as handle:
        json.dump(manifest, handle)
    out = os.path.join(folder, "movie_of_study")

    def movie(d):
        return subprocess.run([sys.executable, os.path.join(TOOLS, "movie.py"), "--study", study,
                               "--family", "dissipative", "--d", d, "--simulate", binary,
                               "--out", out, "--length", "1", "--dt", "0.1", "--t-eq", "0.5"],
                              capture_output=True, text=True)
    done = movie("1")
    expect(done.returncode == 0, f"movie.py --study failed: {done.stderr}")
    h5 = os.path.join(out, "RUN.h5")
    made = os.stat(h5).st_mtime_ns if os.path.exists(h5) else None
    info = ffprobe_frames(os.path.join(out, "movie.mp4"))
    expect(info is not None and int(info["nb_read_frames"]) == 11, f"--study movie: {info}")
    again = movie("1/1")
    expect(again.returncode == 0 and os.stat(h5).st_mtime_ns == made,
           "a second movie of the same run simulated again")
    bad = movie("3")
    expect(bad.returncode == 2 and "allowed: 1" in bad.stderr, f"--d 3: {bad.stderr!r}")


def main(argv):
    if len(argv) != 4 or argv[1] not in CHECKS:
        print(__doc__, file=sys.stderr)
        return 2
    check, binary, folder = argv[1:]
    warnings.simplefilter("ignore")
    try:
        import h5py  # noqa: F401
        import numpy  # noqa: F401
        if check == "xdmf":
            import meshio  # noqa: F401
        if check in ("extxyz", "lammpsdump", "mdanalysis"):
            import MDAnalysis  # noqa: F401
        if check == "gsd":
            import gsd.hoomd  # noqa: F401
    except ImportError as error:
        print(f"view_check: {error} (Debian: python3-h5py python3-meshio python3-mdanalysis "
              "python3-gsd)")
        return 77
    os.makedirs(folder, exist_ok=True)
    if check == "movie":
        check_movie(binary, folder)
    else:
        h5 = simulate(binary, PARAMS, folder)
        run = read_h5(h5)
        {"h5md": lambda: check_h5md(h5, run), "xdmf": lambda: check_xdmf(h5, run),
         "extxyz": lambda: check_extxyz(h5, run, folder),
         "gsd": lambda: check_gsd(h5, run, folder),
         "lammpsdump": lambda: check_lammpsdump(h5, run, folder),
         "mdanalysis": lambda: check_mdanalysis(h5, run)}[check]()
    for failure in failures:
        print(f"view_check {check}: {failure}", file=sys.stderr)
    if not failures:
        print(f"view_check {check}: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
