#!/usr/bin/python3
"""Self-test of tools/analysis/order_profile.py (exit code 0 when every check passes, 1 otherwise).

  /usr/bin/python3 tests/analysis/order_profile_check.py

Checks, in a periodic box:
  - a perfect FCC crystal (4 x 4 x 4 cubic cells, nearest-neighbour distance 1): local q6 =
    0.5745 +- 0.01 for every particle with the 12 nearest neighbours and with a cutoff of 1.2,
    every particle solid by the ten Wolde-Frenkel bond criterion, one cluster of all particles;
  - a perfect HCP crystal: q6 = 0.4848 +- 0.01;
  - an ideal gas (uniform random points): mean q6 < 0.35 with 12 neighbours, and almost no
    particle solid by the bond criterion (< 2 %);
  - the sphere-slab volumes add up to the spheres' volume;
  - the command line on a small synthetic RUN.h5 (an FCC column, periodic in x and y, open in z,
    with /profiles): CSV and JSON written, the crystal found solid and phi right; and bad input
    (a missing file, a file that is not HDF5) refused with exit code 2.
"""
import io
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_check import Checks, load_tool, tool_path  # noqa: E402

TOOL = tool_path("order_profile")
op = load_tool("order_profile")
check = Checks()


def fcc(n, a):
    base = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    c = np.array([[i, j, k] for i in range(n) for j in range(n) for k in range(n)], float)
    return ((c[:, None, :] + base[None, :, :]).reshape(-1, 3)) * a


def hcp(nx, ny, nz, d=1.0):
    pts = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                x = (i + 0.5 * (j % 2) + (0.5 if k % 2 else 0.0)) * d
                y = (j * math.sqrt(3) / 2 + (math.sqrt(3) / 6 if k % 2 else 0.0)) * d
                z = k * math.sqrt(2.0 / 3.0) * d
                pts.append((x, y, z))
    box = (nx * d, ny * math.sqrt(3) / 2 * d, nz * math.sqrt(2.0 / 3.0) * d)
    return np.array(pts), box


# FCC, nearest-neighbour distance 1 (a = sqrt 2), fully periodic
n = 4
a = math.sqrt(2.0)
X = fcc(n, a) + 0.01  # off the box edges
box = (n * a,) * 3
for label, kw in (("12 nearest", {"n_neigh": 12}), ("cutoff 1.2", {"cutoff": 1.2})):
    o = op.order_parameters(X, box, (True, True, True), **kw)
    check(np.all(np.abs(o["q6"] - 0.5745) < 0.01),
          "FCC q6 (%s): %.4f .. %.4f (expected 0.5745 +- 0.01)" % (label, o["q6"].min(), o["q6"].max()))
    check(np.all(o["nb"] == 12), "FCC (%s): 12 neighbours each" % label)
    check(o["solid"].all(), "FCC (%s): every particle solid by the bond criterion" % label)
    check(o["cluster_sizes"] == [len(X)], "FCC (%s): one solid cluster of all %d" % (label, len(X)))
    check(np.all(np.abs(o["q6bar"] - 0.5745) < 0.01), "FCC (%s): q6bar = q6 in a perfect crystal" % label)

# the same crystal with the box's z open: interior particles keep q6 = 0.5745
o = op.order_parameters(X, box, (True, True, False), n_neigh=12)
inner = (X[:, 2] > 1.5) & (X[:, 2] < box[2] - 2.0)
check(np.all(np.abs(o["q6"][inner] - 0.5745) < 0.01), "FCC, z open: interior q6 = 0.5745")

# HCP
H, hbox = hcp(6, 6, 6)
o = op.order_parameters(H, hbox, (True, True, True), n_neigh=12)
check(np.all(np.abs(o["q6"] - 0.4848) < 0.01), "HCP q6: %.4f .. %.4f (expected 0.4848 +- 0.01)"
      % (o["q6"].min(), o["q6"].max()))

# ideal gas
rng = np.random.default_rng(12345)
G = rng.uniform(0, 10.0, size=(2000, 3))
o = op.order_parameters(G, (10.0, 10.0, 10.0), (True, True, True), n_neigh=12)
check(np.nanmean(o["q6"]) < 0.35, "ideal gas mean q6 = %.3f (expected < 0.35; 1/sqrt(12) = 0.289)"
      % np.nanmean(o["q6"]))
check(o["solid"].mean() < 0.02, "ideal gas solid fraction by bonds = %.4f (< 0.02)" % o["solid"].mean())

# sphere-slab volumes
z = rng.uniform(1, 9, 500)
v = op.sphere_slab_volumes(z, 0.5, 0.05, 220)
check(abs(v.sum() - 500 * math.pi / 6) < 1e-9 * 500, "slab volumes add up to N pi/6")
v1 = op.sphere_slab_volumes(np.array([0.5]), 0.5, 0.25, 4)
check(np.allclose(v1, [math.pi * 5 / 192, math.pi * 11 / 192, math.pi * 11 / 192, math.pi * 5 / 192]),
      "one sphere's caps and zones")

# command line on a synthetic RUN.h5: FCC column, 5 x 5 square base (FCC (100) layers)
import h5py

with tempfile.TemporaryDirectory() as tmp:
    d = 0.125
    nx = 5  # l = 5 d; (100) layers of an FCC with nearest-neighbour distance d have spacing d/sqrt2
    sq = np.array([[i, j] for i in range(nx) for j in range(nx)], float) * d
    layers = []
    for k in range(40):
        off = (0.5 * d if k % 2 else 0.0)
        xy = np.mod(sq + off, nx * d)
        zz = np.full(len(xy), 0.5 * d + 0.3 + k * d / math.sqrt(2))
        layers.append(np.column_stack([xy, zz]))
    P = np.vstack(layers)
    N = len(P)
    l = nx * d
    run = os.path.join(tmp, "fam", "dx", "seed1")
    os.makedirs(run)
    fn = os.path.join(run, "RUN.h5")
    with h5py.File(fn, "w") as f:
        for k, val in (("d", d), ("l", l), ("N", N), ("t_eq", 0.0), ("t_meas", 10.0), ("seed", 1),
                       ("events_pair", 0)):
            f.attrs[k] = val
        f.attrs["code_version"] = "test"
        f["particles/all/position/value"] = np.stack([P, P])
        f["particles/all/position/time"] = np.array([0.0, 10.0])
        dz = 0.05
        K = 200
        vol = op.sphere_slab_volumes(P[:, 2] + 0.05, d / 2, dz, K)  # z_lo = -0.05
        g = f.create_group("profiles")
        g.attrs["z_lo"] = -0.05
        g.attrs["dz"] = dz
        g["block_t0"] = np.array([0.0, 5.0])
        g["block_samples"] = np.array([50, 50])
        g["volume"] = np.stack([vol * 50, vol * 50])
    res = subprocess.run([sys.executable, TOOL, fn, "--csv-dir", os.path.join(tmp, "csv"), "--slab", "0.05", "1"],
                         capture_output=True, text=True)
    check(res.returncode == 0, "command line exit code 0 (%s)" % res.stderr.strip()[-200:])
    if res.returncode == 0:
        js = json.loads(res.stdout.strip().splitlines()[-1])
        r0 = js["runs"][0]
        check(r0["bond_solid_dense_mean"] is not None and r0["bond_solid_dense_mean"] > 0.95,
              "synthetic FCC column: bed solid by bonds (%.3f)" % (r0["bond_solid_dense_mean"] or -1))
        check(abs(r0["q6_dense_mean"] - 0.5745) < 0.01, "synthetic FCC column: bed q6 %.4f" % r0["q6_dense_mean"])
        csv1 = os.path.join(tmp, "csv", "fam_dx_seed1_slab1.csv")
        check(os.path.isfile(csv1), "CSV per slab height written")
        if os.path.isfile(csv1):
            A = np.loadtxt(csv1, delimiter=",", comments="#", skiprows=2)
            phi_ideal = math.pi / (3 * math.sqrt(2))  # 0.7405
            mid = (A[:, 2] > 0.3 + 5 * d) & (A[:, 2] < 0.3 + 30 * d / math.sqrt(2))
            check(np.all(np.abs(A[mid, 3] - phi_ideal) < 0.03), "phi_snap of the crystal = 0.74 (%.3f .. %.3f)"
                  % (A[mid, 3].min(), A[mid, 3].max()))
            check(np.all(np.abs(A[mid, 4] - A[mid, 3]) < 0.05), "phi_prof agrees with phi_snap")
            check(abs(A[:, 3].sum() * l * l * d / (math.pi / 6 * d ** 3) - N) < 1e-6 * N, "N recovered from phi_snap")
    # bad input
    res = subprocess.run([sys.executable, TOOL, os.path.join(tmp, "none.h5"), "--csv-dir", tmp],
                         capture_output=True, text=True)
    check(res.returncode == 2 and "no such file" in res.stderr, "missing file refused with exit 2")
    junk = os.path.join(tmp, "junk.h5")
    open(junk, "w").write("not hdf5\n")
    res = subprocess.run([sys.executable, TOOL, junk, "--csv-dir", tmp], capture_output=True, text=True)
    check(res.returncode == 2 and "HDF5" in res.stderr, "non-HDF5 file refused with exit 2")
    with h5py.File(os.path.join(tmp, "empty.h5"), "w") as f:
        f.attrs["d"] = 1.0
    res = subprocess.run([sys.executable, TOOL, os.path.join(tmp, "empty.h5"), "--csv-dir", tmp],
                         capture_output=True, text=True)
    check(res.returncode == 2 and "missing" in res.stderr, "HDF5 without the RUN.h5 attributes refused with exit 2")

check.exit()
