#!/usr/bin/python3
"""RUN.h5 files made by simulate, against the rules of H5MD 1.1 and against physics.

usage: h5md_spec_test.py CHECK SIMULATE SCRATCH
  CHECK: spec | images; SIMULATE: the simulate binary; SCRATCH: an empty folder of this check.
  spec    h5md_check.py (the rules of H5MD 1.1, its units module and this project) finds nothing
          in the RUN.h5 of a Leidenfrost and of a box run; and every rule can fail: each of
          18 damaged copies (an unlinked step, a triclinic form of the cuboid box, images as
          floats, a unit of an undeclared symbol, ...) is reported under the rule it breaks.
  images  the image element makes the unwrapped positions position + image * edges continuous
          physical trajectories: in a periodic box (g = 0, inelastic pairs) the unwrapped centre
          of mass stays where it starts (the total momentum is 0 and pair collisions conserve
          it), in the Leidenfrost column its x and y do (no horizontal force: smooth floor,
          vertical gravity), and balls without pairs over a vibrating floor keep x = x0 + vx t
          exactly while wrapping many times; the wrapped positions do not (the check can fail)
Exit 0 when the check passes, 1 when it fails, 77 when h5py or numpy is missing.
"""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
failures = []


def expect(ok, message):
    if not ok:
        failures.append(message)
    return ok


def simulate(binary, params, folder, name, **run):
    """RUN.h5 of tests/simulate/<params>.json with the run keys `run` changed."""
    with open(os.path.join(HERE, params), encoding="utf-8") as handle:
        p = json.load(handle)
    p["run"].update(run)
    path = os.path.join(folder, f"{name}.json")
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(p, handle)
    h5 = os.path.join(folder, f"{name}.h5")
    done = subprocess.run([binary, "--quiet", "--params", path, "--out", h5],
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"h5md_spec_test: simulate {name} failed: {done.stderr}")
    return h5


# ---- spec -----------------------------------------------------------------------------------

def unlink(f, name):
    """Replaces the hard link `name` by a copy of its data (same values, its own object)."""
    data, attrs = f[name][()], dict(f[name].attrs)
    del f[name]
    f[name] = data
    f[name].attrs.update(attrs)


def replace(f, name, data):
    attrs = dict(f[name].attrs)
    del f[name]
    f[name] = data
    f[name].attrs.update(attrs)


def damages():
    """(rule it breaks, what, edit of an open h5py.File) for the spec check."""
    import numpy as np
    p = "particles/all"

    def triclinic(f):
        e = f[f"{p}/box/edges/value"][()]
        replace(f, f"{p}/box/edges/value", np.stack([np.diag(row) for row in e]))

    def reverse_time(f):
        f[f"{p}/position/time"][...] = f[f"{p}/position/time"][()][::-1]

    def duplicate_id(f):
        ids = f[f"{p}/id"][()]
        ids[1] = ids[0]
        replace(f, f"{p}/id", ids)

    return [
        ("box", "box/edges/step unlinked", lambda f: unlink(f, f"{p}/box/edges/step")),
        ("particles", "image/time unlinked", lambda f: unlink(f, f"{p}/image/time")),
        ("shared_sampling", "observables/z_cm/step unlinked",
         lambda f: unlink(f, "observables/z_cm/step")),
        ("cuboid_box", "the cuboid as a diagonal matrix", triclinic),
        ("box", "boundary 'closed'", lambda f: f[f"{p}/box"].attrs.__setitem__(
            "boundary", np.array([b"periodic", b"periodic", b"closed"]))),
        ("box", "edges of 2 components", lambda f: replace(
            f, f"{p}/box/edges/value", f[f"{p}/box/edges/value"][()][:, :2])),
        ("particles", "images as floats", lambda f: replace(
            f, f"{p}/image/value", f[f"{p}/image/value"][()].astype(float))),
        ("images", "no image element", lambda f: f.__delitem__(f"{p}/image")),
        ("particles", "a repeated id", duplicate_id),
        ("metadata", "version [1, 0]", lambda f: f["h5md"].attrs.__setitem__(
            "version", np.array([1, 0]))),
        ("metadata", "no author name", lambda f: f["h5md/author"].attrs.__delitem__("name")),
        ("elements", "time decreasing", reverse_time),
        ("elements", "value shorter than step", lambda f: replace(
            f, "observables/floor_z/value", f["observables/floor_z/value"][()][:-1])),
        ("units", "symbol twice", lambda f: f[f"{p}/velocity/value"].attrs.__setitem__(
            "unit", np.bytes_(b"d1 tau-1 tau-1"))),
        ("units", "an undeclared symbol", lambda f: f[f"{p}/position/value"].attrs.__setitem__(
            "unit", np.bytes_(b"furlong"))),
        ("unit_presence", "velocity without unit",
         lambda f: f[f"{p}/velocity/value"].attrs.__delitem__("unit")),
        ("timeline", "no initial frame", lambda f: f[f"{p}/position/time"].__setitem__(
            0, 0.5 * f[f"{p}/position/time"][1])),
        ("timeline", "two samples at one time", lambda f: f["observables/z_cm/time"].__setitem__(
            1, 0.0)),
    ]


def check_spec(binary, folder):
    import h5py
    sys.path.insert(0, HERE)
    from h5md_check import check
    files = [simulate(binary, "mda_leidenfrost.json", folder, "leidenfrost"),
             simulate(binary, "mda_box.json", folder, "box")]
    for h5 in files:
        found = check(h5)
        expect(not found, f"{h5}: " + "; ".join(found))
    for k, (rule, what, edit) in enumerate(damages()):
        copy = os.path.join(folder, f"damaged{k}.h5")
        shutil.copyfile(files[0], copy)
        with h5py.File(copy, "r+") as f:
            edit(f)
        found = check(copy)
        expect(any(line.startswith(f"[{rule}]") for line in found),
               f"{what}: not reported under [{rule}] (reported: {found})")


# ---- images ---------------------------------------------------------------------------------

def unwrapped(h5):
    import h5py
    with h5py.File(h5, "r") as f:
        p = f["particles/all"]
        position, image = p["position/value"][()], p["image/value"][()]
        edges, time = p["box/edges/value"][()], p["position/time"][()]
        velocity = p["velocity/value"][()]
    return position, position + image * edges[:, None, :], image, time, velocity


def expect_fixed_centre(h5, axes, what):
    """The unwrapped centre of mass of `axes` stays at its t = 0 value; the wrapped one moves."""
    import numpy as np
    position, unwrap, image, time, velocity = unwrapped(h5)
    expect(time[0] == 0 and len(time) > 10, f"{what}: frames at {time}")
    momentum = np.abs(velocity[0][:, axes].sum(axis=0)).max()
    expect(momentum < 1e-12, f"{what}: total momentum {momentum} (expected 0)")
    expect(np.count_nonzero(image[:, :, axes]) > len(time), f"{what}: too few wraps to test")
    drift = np.abs(unwrap[:, :, axes].mean(axis=1) - unwrap[0][:, axes].mean(axis=0)).max()
    wrapped = np.abs(position[:, :, axes].mean(axis=1) - position[0][:, axes].mean(axis=0)).max()
    expect(drift < 1e-9, f"{what}: the unwrapped centre of mass moves by {drift:.3g}")
    expect(wrapped > 1e-3, f"{what}: the wrapped centre moves by {wrapped:.3g} only: the check "
           "could not tell images from none")
    print(f"h5md_spec_test images: {what}: unwrapped centre fixed to {drift:.2g}, "
          f"wrapped moves {wrapped:.2g}, {np.count_nonzero(image)} nonzero images")


def check_images(binary, folder):
    import numpy as np
    box = simulate(binary, "mda_box.json", folder, "box", t_meas=20, dt_snap=0.5)
    expect_fixed_centre(box, [0, 1, 2], "box (r = 1)")
    column = simulate(binary, "mda_leidenfrost.json", folder, "leidenfrost", t_meas=20,
                      dt_snap=0.5)
    expect_fixed_centre(column, [0, 1], "leidenfrost x, y")
    # Balls without pairs (no cell crossings: x and y are reduced at every tick instead).
    with open(os.path.join(HERE, "mda_leidenfrost.json"), encoding="utf-8") as handle:
        p = json.load(handle)
    p["scene"], p["system"]["N"], p["system"]["l"] = "ball", 5, 2
    p["run"].update({"T0": 4, "t_eq": 0, "t_meas": 200, "dt_snap": 10, "dt_block": 10})
    with open(os.path.join(folder, "ball_params.json"), "w", encoding="utf-8") as handle:
        json.dump(p, handle)
    ball = simulate(binary, os.path.join(folder, "ball_params.json"), folder, "ball")
    position, unwrap, image, time, velocity = unwrapped(ball)
    expect(np.abs(image[:, :, :2]).max() > 10, f"ball: images {np.abs(image).max()}, expected "
           "many wraps")
    exact = position[0][None, :, :2] + velocity[0][None, :, :2] * time[:, None, None]
    worst = np.abs(unwrap[:, :, :2] - exact).max()
    expect(worst < 1e-9, f"ball: unwrapped x, y differ from x0 + vx t by {worst:.3g}")
    expect(np.abs(position[:, :, :2] - exact).max() > 1, "ball: the wrapped positions follow "
           "x0 + vx t too: the check could not fail")
    print(f"h5md_spec_test images: ball: x0 + vx t to {worst:.2g} over "
          f"{np.abs(image).max()} wraps")


def main(argv):
    if len(argv) != 4 or argv[1] not in ("spec", "images"):
        print(__doc__, file=sys.stderr)
        return 2
    check, binary, folder = argv[1:]
    try:
        import h5py  # noqa: F401
        import numpy  # noqa: F401
    except ImportError as error:
        print(f"h5md_spec_test: {error} (Debian: python3-h5py python3-numpy)")
        return 77
    os.makedirs(folder, exist_ok=True)
    (check_spec if check == "spec" else check_images)(binary, folder)
    for failure in failures:
        print(f"h5md_spec_test {check}: {failure}", file=sys.stderr)
    if not failures:
        print(f"h5md_spec_test {check}: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
