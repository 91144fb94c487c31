#!/usr/bin/python3
"""python/leidenfrost_results on the files of a real pipeline run.

usage: test_results.py SOURCE_DIR BIN_DIR

Makes a tiny study (dissipative d = 2 and 1, one seed each, short windows, snapshots) with the
built stages through the Makefile in a scratch tree (tests/support/pipeline_tree.py), and the
manifests of a second (d = 2, 2/3, 3/4, 1/3: `make scale` only), then checks every loader
against h5py's raw read of the same file: names, shapes, values (equal), columns in the order of
the CSV the stage writes beside the file, counts as integers, text as str; units: every number
has one, in the one notation of RUN.h5's H5MD units (a file's own unit attribute as it writes
it), dimensionally right (I_d is the energy lost per area and time, checked against RUN.h5's
series); the clear errors for a missing file, a file of another kind, a file that is not HDF5 and
a count that is not whole; the study helper, diameters as numbers, fractions and folder tags;
and `make notebook` on the study (the notebook's figures exist and its check against the
report's figure data passed). Exit 0 on success, 1 on a failure, 77 when pandas or matplotlib is
missing (ctest: skipped).
"""
import importlib.util
import json
import math
import re
import shutil
import sys
import unittest
from fractions import Fraction
from pathlib import Path

import h5py
import numpy as np

for module in ("pandas", "matplotlib"):  # the package's and the notebook's
    if importlib.util.find_spec(module) is None:
        print(f"test_results: {module} is not installed (python3-{module})", file=sys.stderr)
        sys.exit(77)

import pandas as pd  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from pipeline_tree import PipelineTree, test_main  # noqa: E402

SRC = BIN = None  # set by test_main from the command line
TINY = {
    "name": "tiny",
    "start": "chained",
    "families": {"dissipative": {"diameters": [2, 1]}},
    "seeds": [1],
    "run": {"T0": 1, "t_eq": 10, "t_meas": 40, "dt_ts": 0.01, "dt_prof": 0.1, "dt_snap": 20,
            "dz": 0.05, "dt_block": 5},
    "lfo_segment": 20,
}
# Diameters whose folder tags take each form scale writes: whole (d2), reciprocal (d1_3) and
# decimal (d0p75, d0p666667); N = 300 / d is whole for each.
TAGS = dict(TINY, name="tags", families={"dissipative": {"diameters": [2, 0.75, "2/3", "1/3"]}})


def setUpModule():
    global tree, lr, study_dir
    sys.path.insert(0, str(SRC / "python"))
    import leidenfrost_results
    lr = leidenfrost_results
    tree = PipelineTree(SRC, BIN, extra=("python",))
    tree.add_study("tiny", TINY)
    tree.make("tiny", "pipeline")
    study_dir = tree.results("tiny")
    tree.add_study("tags", TAGS)
    tree.make("tags", "scale")


def tearDownModule():
    tree.close()


def sd(d):
    return study_dir / "dissipative" / d


def csv_columns(path):
    """The column names of a CSV the stages write (its header without the units)."""
    with open(path) as f:
        header = next(line for line in f if not line.startswith("#"))
    return [h.split(" [")[0] for h in header.strip().split(",")]


def dim(*factors):
    """The powers of d1, m1, tau of a product of units given as (unit, power) pairs."""
    out = {}
    for u, k in factors:
        for s, p in lr.units.powers(u).items():
            out[s] = out.get(s, 0) + k * p
    return {s: p for s, p in out.items() if p}


def loaded_numbers(obj):
    """(name, value) of every number a loader returned: its fields, attributes, the columns of
    its tables and the values of its dicts (of tables too, as Continuum.modes); not the RUN.json
    it quotes."""
    out = []

    def visit(name, v):
        if isinstance(v, pd.DataFrame):
            out.extend((c, v[c].to_numpy()) for c in v.columns if v[c].dtype.kind in "iufb")
        elif isinstance(v, dict):
            for k, x in v.items():
                visit(k, x)
        elif isinstance(v, (int, float, np.ndarray, np.generic)):
            out.append((name, v))

    for name, v in vars(obj).items():
        if name not in ("run", "units"):
            visit(name, v)
    return out


def integer_names(h5):
    """The names of the integer datasets and attributes of a file."""
    out = set()

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "iu":
            out.add(name.split("/")[-1])
        out.update(k for k, v in obj.attrs.items() if np.asarray(v).dtype.kind in "iu")

    visit("", h5)
    h5.visititems(visit)
    return out


def walk_numbers(h5):
    """(name, kind) of every numeric dataset ('dataset') and attribute ('attr') in a file."""
    out = []

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "iuf":
            out.append((name.split("/")[-1], name))
        for k, v in obj.attrs.items():
            if np.asarray(v).dtype.kind in "iuf":
                out.append((k, f"{name}@{k}"))

    for k, v in h5.attrs.items():
        if np.asarray(v).dtype.kind in "iuf":
            out.append((k, f"/@{k}"))
    h5.visititems(visit)
    return out


class Loaders(unittest.TestCase):
    def assert_loaded(self, path, loaded, skip=()):
        """Every number of the file has a unit in the loader's mapping, each unit in the one
        notation (units.powers reads it; the fitted powers of FIT.h5 and wall seconds aside),
        and every number the file stores as an integer comes as one."""
        with h5py.File(path, "r") as h5:
            missing = sorted({where for name, where in walk_numbers(h5)
                              if name not in loaded.units and name not in skip})
            ints = integer_names(h5)
        self.assertEqual(missing, [], f"{path}: numbers without a unit")
        fitted = {lr.unit("FIT", n) for n in lr.units.FITTED}
        for name, u in loaded.units.items():
            if u not in fitted and name != "wall_s":
                lr.units.powers(u)  # raises for another notation
        floats = sorted(name for name, v in loaded_numbers(loaded)
                        if name in ints and np.asarray(v).dtype.kind not in "iub")
        self.assertEqual(floats, [], f"{path}: integers of the file loaded as floats")

    def test_fields(self):
        p = sd("d1") / "FIELDS.h5"
        f = lr.load_fields(p)
        with h5py.File(p, "r") as h5:
            g = h5["profiles"]
            self.assertEqual(set(f.profiles.columns), set(g.keys()))
            for c in g.keys():
                np.testing.assert_array_equal(f.profiles[c].to_numpy(), g[c][()], err_msg=c)
            np.testing.assert_array_equal(f.hydrostatic["applies"], h5["hydrostatic/applies"][()])
            t = h5["totals"].attrs
            for q in ("I_d", "J_in", "T_tot", "energy_closure"):
                self.assertEqual(f.totals.loc[q, "value"], t[q])
                self.assertEqual(f.totals.loc[q, "err_seeds"], t[q + "_err_seeds"])
                # the file spells it in docs/PHYSICS.md's notation: units.py's unit instead
                self.assertEqual(f.totals.loc[q, "unit"], lr.unit("FIELDS", q))
                self.assertEqual(f.units[q], f.totals.loc[q, "unit"])
            # N: a float64 in /totals, an integer count here
            self.assertEqual(t["N"].dtype, np.float64)
            self.assertIsInstance(f.counts["N"], int)
            self.assertEqual(f.counts["N"], t["N"])
            self.assertEqual(f.attrs["N"], h5.attrs["N"])
        self.assertEqual(f.attrs["N"], 300)
        self.assertEqual(f.attrs["d"], 1.0)
        self.assertIsInstance(f.attrs["creator"], str)
        self.assertEqual(f.attrs["creator"], "granular-leidenfrost coarsegrain")
        self.assertIsInstance(f.attrs["error_rule"], str)
        self.assertEqual(f.attrs["inputs"], ["results/tiny/dissipative/d1/seed1/RUN.h5"])
        self.assertEqual(f.attrs["seeds"], ["1"])
        self.assertEqual((f.units["z"], f.units["phi"], f.units["T"], f.units["u_z"]),
                         ("d1", "1", "d1+2 tau-2", "d1 tau-1"))
        self.assertEqual(f.profiles.attrs["units"]["T_err_blocks"], "d1+2 tau-2")
        self.assertEqual(f.units["kinetic"], "m1 d1-1 tau-2")
        self.assertEqual(f.units["omega"], "tau-1")
        self.assertEqual(f.totals.loc["I_d", "unit"], "m1 tau-3")
        self.assertEqual(f.units["I_d"], lr.unit("FIELDS", "I_d"))
        # columns (rows for the totals) in the order of the CSVs coarsegrain writes beside
        d = p.parent / "fields"
        cols = list(f.profiles.columns)
        self.assertEqual([c for c in cols if c in csv_columns(d / "profiles.csv")],
                         csv_columns(d / "profiles.csv"))
        self.assertEqual(cols[:5], ["z", "phi", "phi_err", "phi_err_seeds", "phi_err_blocks"])
        self.assertEqual(list(f.hydrostatic.columns), csv_columns(d / "hydrostatic.csv"))
        self.assertEqual(list(f.totals.index),
                         [c for c in csv_columns(d / "totals.csv") if c in f.totals.index])
        self.assertEqual(len(f.totals), 8 + 9)  # the window's totals and I_d, J_in, T_tot by halves
        # phi is a packing fraction, the column holds particles: sum phi dz l^2 = N pi d^3 / 6
        a = f.attrs
        n = (f.profiles["phi"].sum() * a["dz"] * a["l"] ** 2) / (np.pi * a["d"] ** 3 / 6)
        self.assertAlmostEqual(n / a["N"], 1.0, delta=0.02)
        self.assert_loaded(p, f)

    def test_lfo(self):
        p = sd("d2") / "LFO.h5"
        r = lr.load_lfo(p)
        with h5py.File(p, "r") as h5:
            for c in ("omega", "psd", "psd_err"):
                np.testing.assert_array_equal(r.spectrum[c].to_numpy(), h5["spectrum"][c][()])
            np.testing.assert_array_equal(r.psd_runs, h5["spectrum/psd_runs"][()])
            self.assertEqual(set(r.runs.columns), set(h5["runs"].keys()))
            for c in ("a_0", "omega_0", "seed", "converged"):
                np.testing.assert_array_equal(r.runs[c].to_numpy(), h5["runs"][c][()])
            for k in ("a_0", "a_0_err", "omega_0", "gamma", "segment"):
                self.assertEqual(r.attrs[k], h5.attrs[k])
        self.assertEqual(len(r.runs), 1)
        self.assertEqual(r.runs["seed"].tolist(), [1])
        self.assertEqual(r.runs["file"].tolist(), ["results/tiny/dissipative/d2/seed1/RUN.h5"])
        self.assertTrue(all(isinstance(x, str) for x in r.runs["fit_reason"]))
        self.assertEqual(r.attrs["family"], "dissipative")
        self.assertIsInstance(r.attrs["segment_choice"], str)
        self.assertEqual(r.psd_runs.shape, (1, len(r.spectrum)))
        self.assertEqual((r.units["a_0"], r.units["a_0_err"], r.units["omega_0"], r.units["Q"]),
                         ("d1", "d1", "tau-1", "1"))
        self.assertEqual(r.spectrum.attrs["units"]["psd"], "d1+2 tau")
        self.assertEqual(r.units["t_window"], "tau")
        self.assertEqual(list(r.spectrum.columns), csv_columns(p.parent / "lfo" / "spectrum.csv"))
        # the runs as docs/FORMATS.md lists them: the seed, a_0, ..., the file last
        self.assertEqual(list(r.runs.columns[:4]), ["seed", "a_0", "a_0_err_blocked", "z_mean"])
        self.assertEqual(r.runs.columns[-1], "file")
        self.assertIsInstance(r.attrs["n_seeds"], int)
        self.assert_loaded(p, r)

    def test_fit(self):
        p = study_dir / "dissipative" / "FIT.h5"
        r = lr.load_fit(p)
        self.assertTrue(r.power_laws_ok)
        self.assertEqual(r.table["d"].tolist(), [2.0, 1.0])
        with h5py.File(p, "r") as h5:
            for c in h5["table"].keys():
                if h5["table"][c].dtype.kind in "iuf":
                    np.testing.assert_array_equal(r.table[c].to_numpy(), h5["table"][c][()])
            self.assertEqual(r.attrs["beta"], h5.attrs["beta"])
        # the table repeats each S_d's LFO.h5
        for d, tag in ((2.0, "d2"), (1.0, "d1")):
            lfo = lr.load_lfo(sd(tag) / "LFO.h5")
            row = r.table[r.table["d"] == d].iloc[0]
            self.assertEqual(row["a_0"], lfo.attrs["a_0"])
            self.assertEqual(row["omega_0_err"], lfo.attrs["omega_0_err"])
            self.assertEqual(row["file"], f"results/tiny/dissipative/{tag}/LFO.h5")
        self.assertEqual(r.table["in_small_d"].dtype, bool)
        # N and n_seeds: float64 in the file, integer counts here
        with h5py.File(p, "r") as h5:
            self.assertEqual(h5["table/N"].dtype, np.float64)
            np.testing.assert_array_equal(r.table["N"], h5["table/N"][()])
        self.assertEqual(r.table["N"].dtype, np.int64)
        self.assertEqual(r.table["n_seeds"].dtype, np.int64)
        self.assertEqual(r.table["N"].tolist(), [150, 300])
        self.assertIsInstance(r.table["N"].tolist()[0], int)
        cols = list(r.table.columns)
        table_csv = csv_columns(p.parent / "fit" / "table.csv")
        self.assertEqual([c for c in cols if c in table_csv], table_csv)
        self.assertEqual(cols[:3], ["d", "N", "n_seeds"])
        self.assertEqual(r.attrs["family"], "dissipative")
        self.assertEqual((r.units["C_half"], r.units["beta"], r.units["omega_mean"]),
                         ("d1+1/2", "1", "tau-1"))
        # C_half is the weighted least-squares prefactor of a_0 = C d^(1/2) in log space
        t = r.table
        s = t["a_0_err"] / t["a_0"]
        lnC = np.sum((np.log(t["a_0"]) - 0.5 * np.log(t["d"])) / s**2) / np.sum(1 / s**2)
        self.assertAlmostEqual(r.attrs["C_half"], np.exp(lnC), delta=1e-12 * np.exp(lnC))
        # so C_half has the unit of a_0 over d^(1/2)
        self.assertEqual(dim((r.units["C_half"], 1)),
                         dim((r.units["a_0"], 1), (r.units["d"], -0.5)))
        self.assert_loaded(p, r)

    def test_continuum(self):
        p = sd("d1") / "CONTINUUM.h5"
        r = lr.load_continuum(p)
        with h5py.File(p, "r") as h5:
            modes = [m for m in ("floor_T", "wall_input") if m in h5]
            self.assertEqual(sorted(r.modes), sorted(modes))
            self.assertTrue(modes)
            for m in modes:
                for c in ("z", "phi", "T", "q"):
                    np.testing.assert_array_equal(r.modes[m][c].to_numpy(), h5[m][c][()])
                self.assertEqual(r.mode_attrs[m]["converged"], h5[m].attrs["converged"])
                self.assertIsInstance(r.mode_attrs[m]["message"], str)
        self.assertEqual((r.units["q"], r.units["T_floor"], r.units["filling"]),
                         ("m1 tau-3", "d1+2 tau-2", "d1"))
        self.assertIsInstance(r.attrs["closures"], str)
        csv = [c.split("_wall_input")[0] for c in csv_columns(p.parent / "continuum.csv")
               if c == "z" or c.endswith("_wall_input")]
        self.assertEqual(list(r.modes["wall_input"].columns), csv)
        self.assert_loaded(p, r)

    def test_run(self):
        p = sd("d1") / "seed1" / "RUN.h5"
        r = lr.load_run(p)
        N = r.attrs["N"]
        self.assertEqual(N, 300)
        with h5py.File(p, "r") as h5:
            pos = h5["particles/all/position/value"][()]
            np.testing.assert_array_equal(r.position, pos)
            np.testing.assert_array_equal(r.velocity, h5["particles/all/velocity/value"][()])
            np.testing.assert_array_equal(r.image, h5["particles/all/image/value"][()])
            np.testing.assert_array_equal(r.time, h5["particles/all/position/time"][()])
            for n in h5["observables"].keys():
                np.testing.assert_array_equal(r.observables[n].to_numpy(),
                                              h5["observables"][n]["value"][()])
            np.testing.assert_array_equal(r.observables["time"].to_numpy(),
                                          h5["observables/z_cm/time"][()])
            self.assertEqual(set(r.profiles), set(h5["profiles"].keys()))
            np.testing.assert_array_equal(r.profiles["volume"], h5["profiles/volume"][()])
            self.assertEqual(r.run, json.loads(h5.attrs["run_json"]))
        self.assertEqual(r.position.shape, (len(r.time), N, 3))
        self.assertEqual(r.box.shape, (len(r.time), 3))
        self.assertEqual(list(r.box[0]), [r.attrs["l"], r.attrs["l"], r.attrs["z_top"]])
        self.assertEqual(r.boundary, ["periodic", "periodic", "none"])
        # the initial state, snapshots every dt_snap = 20 over the window and the final state
        self.assertEqual(r.time[0], 0.0)
        self.assertEqual(r.time[-1], r.attrs["t_end"])
        self.assertEqual(r.run["system"]["N"], N)
        self.assertEqual(r.attrs["scene"], "leidenfrost")
        self.assertIsInstance(r.h5md["creator"]["name"], str)
        self.assertEqual(r.h5md["version"], [1, 1])
        self.assertGreater(r.events["pair"], 0)
        self.assertIsInstance(r.events["pair"], int)
        # z_cm is the mean particle height of the snapshots
        t_snap = r.time[-1]
        row = r.observables[np.isclose(r.observables["time"], t_snap, rtol=0, atol=1e-9)]
        if len(row):
            self.assertAlmostEqual(row["z_cm"].iloc[0], r.position[-1, :, 2].mean(), places=9)
        self.assertEqual((r.units["position"], r.units["velocity"], r.units["z_cm"],
                          r.units["kinetic_energy"], r.units["time"]),
                         ("d1", "d1 tau-1", "d1", "m1 d1+2 tau-2", "tau"))
        self.assertEqual(r.observables.attrs["units"]["floor_z"], "d1")
        self.assertEqual(list(r.observables.columns),
                         ["time", "step", "z_cm", "kinetic_energy", "potential_energy",
                          "dissipated_energy", "floor_work", "floor_z"])
        self.assertEqual(list(r.profiles)[:3], ["block_t0", "block_duration", "block_samples"])
        # the particle table: one row per particle, the run's diameter and mass d^3
        n, d = r.attrs["N"], r.attrs["d"]
        self.assertEqual(len(r.particles), n)
        np.testing.assert_array_equal(r.particles["diameter"], np.full(n, d))
        np.testing.assert_allclose(r.particles["mass"], np.full(n, d**3), rtol=1e-15)
        np.testing.assert_array_equal(r.particles["id"], np.arange(n))
        self.assertEqual(r.particles.attrs["units"]["diameter"], "d1")
        self.assertEqual(list(r.particles.columns), ["diameter", "mass", "species", "id"])
        # H5MD's value datasets (their units are those of their groups) and its version
        self.assert_loaded(p, r, skip={"value", "version"})
        light = lr.load_run(p, snapshots=False)
        self.assertIsNone(light.position)
        np.testing.assert_array_equal(light.time, r.time)


class Units(unittest.TestCase):
    def test_file_units_as_written(self):
        """RUN.h5's unit attributes come as the file writes them, and units.py's table agrees
        with each: one notation for the files and the loaders."""
        p = sd("d1") / "seed1" / "RUN.h5"
        r = lr.load_run(p, snapshots=False)
        written = {}
        with h5py.File(p, "r") as h5:
            h5.visititems(lambda where, obj: written.update(
                {where: obj.attrs["unit"].decode()} if "unit" in obj.attrs else {}))
        # each object once: the step/time datasets that H5MD links are one object each
        self.assertGreater(len(written), 10)
        for where, u in written.items():
            parts = where.split("/")
            name = {"time": "time", "value": parts[-2]}.get(parts[-1], parts[-1])
            name = {"edges": "box"}.get(name, name)
            self.assertEqual(lr.unit("RUN", name), u, where)
            self.assertEqual(r.units[name], u, where)
        self.assertEqual(written["particles/all/velocity/value"], "d1 tau-1")

    def test_notation(self):
        P = lr.units.powers
        self.assertEqual(P("m1 d1+2 tau-2"), {"m1": 1, "d1": 2, "tau": -2})
        self.assertEqual(P("tau-1"), {"tau": -1})
        self.assertEqual(P("d1+1/2"), {"d1": Fraction(1, 2)})
        self.assertEqual(P("1"), {})
        for bad in ("g d_1", "sqrt(g d_1)", "m_1 g^(3/2) d_1^(-1/2)", "d1 d1", "d1+0", "d1^2",
                    ""):
            with self.assertRaisesRegex(ValueError, "not one of m1, d1, tau", msg=bad):
                P(bad)
        # the docs' notation ("g d_1") is not this one; FIELDS.h5 writes this one, and the loader
        # returns what the file says, equal to units.py's table
        self.assertIsNone(lr.units.file_unit("g d_1"))
        self.assertEqual(lr.units.file_unit("d1+2 tau-2"), "d1+2 tau-2")
        f = lr.load_fields(sd("d1") / "FIELDS.h5")
        with h5py.File(sd("d1") / "FIELDS.h5", "r") as h5:
            for q in ("I_d", "J_in", "I_d_over_d", "T_tot", "I_d_over_dT", "J_minus_I", "I_d_first",
                      "T_tot_change"):
                written = h5["totals"].attrs[q + "_unit"].decode()
                self.assertEqual(written, lr.unit("FIELDS", q.split("_first")[0]
                                                  .split("_change")[0]), q)
                self.assertEqual(f.units[q], written, q)

    def test_dimensions(self):
        """The units are physically right: each follows from the definition of its number and
        the units RUN.h5 writes."""
        r = lr.load_run(sd("d1") / "seed1" / "RUN.h5", snapshots=False)
        f = lr.load_fields(sd("d1") / "FIELDS.h5")
        lfo = lr.load_lfo(sd("d1") / "LFO.h5")
        c = lr.load_continuum(sd("d1") / "CONTINUUM.h5")
        u, P = r.units, lr.units.powers
        # I_d and J_in: the energy lost in collisions and the floor's work per base area and
        # time, measured here from the one seed's series over its window
        o, a = r.observables, r.attrs
        w = o[o["time"] >= a["t_eq"] - 1e-9]
        t = w["time"].iloc[-1] - w["time"].iloc[0]
        self.assertAlmostEqual(t, a["t_meas"], places=9)
        for total, series in (("I_d", "dissipated_energy"), ("J_in", "floor_work")):
            rate = (w[series].iloc[-1] - w[series].iloc[0]) / (a["l"] ** 2 * t)
            self.assertAlmostEqual(f.totals.loc[total, "value"] / rate, 1, delta=1e-12)
            self.assertEqual(P(f.units[total]), dim((u[series], 1), (u["l"], -2), (u["time"], -1)))
        self.assertEqual(P(f.units["I_d_over_d"]), dim((f.units["I_d"], 1), (f.units["d"], -1)))
        self.assertEqual(P(f.units["I_d_over_dT"]),
                         dim((f.units["I_d"], 1), (f.units["d"], -1), (f.units["T_tot"], -1)))
        # T* a velocity variance; kinetic energy m v^2, potential energy m g z
        self.assertEqual(P(f.units["T"]), dim((u["velocity"], 2)))
        self.assertEqual(P(u["kinetic_energy"]), dim((u["mass"], 1), (u["velocity"], 2)))
        self.assertEqual(P(u["potential_energy"]), dim((u["mass"], 1), (u["g"], 1), (u["z_cm"], 1)))
        # the hydrostatic weight per base area, m g / l^2, and the continuum's pressure
        self.assertEqual(P(f.units["weight"]),
                         dim((f.units["mass"], 1), (f.units["g"], 1), (f.units["l"], -2)))
        self.assertEqual(P(c.units["p0"]), P(f.units["weight"]))
        # the PSD integrates over omega to the variance of z_cm; omega t is a phase
        self.assertEqual(dim((lfo.units["psd"], 1), (lfo.units["omega"], 1)), dim((u["z_cm"], 2)))
        self.assertEqual(dim((lfo.units["omega_0"], 1), (lfo.units["t_window"], 1)), {})
        # the heat flux and the floor's input: energy per area and time, as I_d (dq/dz = -I)
        self.assertEqual(P(c.units["q"]), P(f.units["I_d"]))
        self.assertEqual(P(c.units["J_wall"]), P(f.units["J_in"]))


class Errors(unittest.TestCase):
    def test_missing_file(self):
        p = study_dir / "dissipative" / "d3" / "FIELDS.h5"
        with self.assertRaises(FileNotFoundError) as e:
            lr.load_fields(p)
        self.assertIn(str(p), str(e.exception))
        self.assertIn("coarsegrain", str(e.exception))

    def test_wrong_kind(self):
        for loader, path, found, use in (
                (lr.load_lfo, sd("d1") / "FIELDS.h5", "FIELDS.h5", "load_fields"),
                (lr.load_fields, sd("d1") / "LFO.h5", "LFO.h5", "load_lfo"),
                (lr.load_fit, sd("d1") / "seed1" / "RUN.h5", "RUN.h5", "load_run"),
                (lr.load_run, study_dir / "dissipative" / "FIT.h5", "FIT.h5", "load_fit"),
                (lr.load_lfo, sd("d1") / "CONTINUUM.h5", "CONTINUUM.h5", "load_continuum")):
            with self.assertRaises(lr.WrongFileKind) as e:
                loader(path)
            msg = str(e.exception)
            self.assertIn(str(path), msg)
            self.assertIn(f"a {found} file", msg)
            self.assertIn(use, msg)

    def test_not_pipeline_files(self):
        text = tree.root / "note.h5"
        text.write_text("not HDF5\n")
        with self.assertRaisesRegex(lr.WrongFileKind, "not an HDF5 file"):
            lr.load_fields(text)
        other = tree.root / "other.h5"
        with h5py.File(other, "w") as h5:
            h5["x"] = [1.0]
        with self.assertRaisesRegex(lr.WrongFileKind, "none of the pipeline's"):
            lr.load_lfo(other)
        self.assertEqual(lr.file_kind(sd("d2") / "LFO.h5"), "LFO")

    def test_count_not_whole(self):
        """A count stored as a float that is not a whole number is refused, naming the file and
        the field."""
        for name, src, field, bad, loader in (
                ("FIT_half.h5", study_dir / "dissipative" / "FIT.h5", "table/N", 150.5,
                 lr.load_fit),
                ("FIT_nan.h5", study_dir / "dissipative" / "FIT.h5", "table/n_seeds", math.nan,
                 lr.load_fit),
                ("FIELDS_half.h5", sd("d1") / "FIELDS.h5", "totals@N", 299.5, lr.load_fields)):
            path = tree.root / name
            shutil.copy(src, path)
            with h5py.File(path, "r+") as h5:
                if "@" in field:
                    group, attr = field.split("@")
                    h5[group].attrs[attr] = bad
                else:
                    h5[field][0] = bad
            with self.assertRaises(ValueError) as e:
                loader(path)
            msg = str(e.exception)
            self.assertIn(str(path), msg)
            self.assertIn(f"/{field} = {bad!r}", msg)
            self.assertIn("whole number", msg)

    def test_order_beyond_the_table(self):
        """A dataset the order table does not list follows the listed ones, by name."""
        self.assertEqual(lr.loaders.ordered(("FIT", "table"), ["zeta", "N", "alpha", "d"]),
                         ["d", "N", "alpha", "zeta"])


class StudyHelper(unittest.TestCase):
    def test_runs_and_files(self):
        runs = lr.list_runs(study_dir)
        self.assertEqual(runs["d"].tolist(), [2.0, 1.0])
        self.assertEqual(runs["tag"].tolist(), ["d2", "d1"])
        self.assertEqual(runs["N"].tolist(), [150, 300])
        self.assertEqual(runs["N"].dtype, np.int64)
        self.assertEqual(runs.attrs["units"]["d"], lr.unit("RUN", "d"))
        self.assertTrue(runs["done"].all())
        self.assertTrue(all(isinstance(x, str) for x in runs["dir"]))
        s = lr.Study(study_dir)
        self.assertEqual(s.name, "tiny")
        self.assertEqual(s.families, ["dissipative"])
        self.assertEqual(s.diameters("dissipative"), [2.0, 1.0])
        self.assertEqual(s.sd_dir("dissipative", 1.0), sd("d1"))
        self.assertEqual(s.fields("dissipative", 2.0).attrs["d"], 2.0)
        self.assertEqual(s.fit("dissipative").table["d"].tolist(), [2.0, 1.0])
        self.assertEqual(s.run("dissipative", 1.0, 1, snapshots=False).attrs["seed"], 1)
        with self.assertRaisesRegex(KeyError, "no family 'granite'"):
            s.fit("granite")
        with self.assertRaisesRegex(KeyError, "no d = 0.5"):
            s.sd_dir("dissipative", 0.5)
        with self.assertRaisesRegex(FileNotFoundError, "no such study folder"):
            lr.Study(tree.root / "results" / "nowhere")
        with self.assertRaisesRegex(FileNotFoundError, "manifest.json"):
            lr.Study(tree.root / "params")


class Diameters(unittest.TestCase):
    """A diameter as a number (within a relative REL_TOL), a fraction "p/q" or the folder tag
    scale wrote, on the manifests of the tags study."""

    def setUp(self):
        self.s = lr.Study(tree.results("tags"))

    def test_every_form(self):
        s, fam = self.s, "dissipative"
        cases = ((2.0, "2", "d2"), (0.75, "3/4", "d0p75"), (2 / 3, "2/3", "d0p666667"),
                 (1 / 3, "1/3", "d1_3"))
        self.assertEqual(s.diameters(fam), [c[0] for c in cases])
        self.assertEqual(s.runs["tag"].tolist(), [c[2] for c in cases])
        tol = lr.study.REL_TOL
        for d, frac, tag in cases:
            folder = s.dir / fam / tag
            self.assertTrue((folder / "seed1" / "RUN.json").is_file(), folder)  # scale's
            for given in (d, frac, tag, repr(d), Fraction(frac), np.float32(d),
                          d * (1 + tol / 2), d * (1 - tol / 2)):
                self.assertEqual(s.sd_dir(fam, given), folder, repr(given))
                self.assertEqual(s.diameter(fam, given), d, repr(given))
            for off in (d * (1 + 2 * tol), d * (1 - 2 * tol)):
                with self.assertRaises(KeyError, msg=repr(off)):
                    s.sd_dir(fam, off)
        # the files of an S_d through a fraction: its FIELDS.h5 (scale only: not made yet)
        with self.assertRaisesRegex(FileNotFoundError, r"d1_3/FIELDS\.h5.*coarsegrain"):
            s.fields(fam, "1/3")
        with self.assertRaisesRegex(FileNotFoundError, r"d0p75/seed1/RUN\.h5.*simulate"):
            s.run(fam, "3/4", 1)

    def test_unknown_lists_every_form(self):
        """An unknown diameter names the study's in forms that are each taken back."""
        s, fam = self.s, "dissipative"
        with self.assertRaises(lr.study.NotInStudy) as e:
            s.sd_dir(fam, 0.3333)
        self.assertIsInstance(e.exception, KeyError)
        msg = str(e.exception)
        self.assertIn("no d = 0.3333 (within a relative 1e-06)", msg)
        listed = msg.split("its diameters: ")[1].split(", ")
        self.assertEqual(listed[-1], "1/3 = 0.3333333333333333 (d1_3)")
        self.assertEqual(listed[0], "2 (d2)")
        self.assertEqual(len(listed), 4)
        for entry, d in zip(listed, s.diameters(fam)):
            m = re.fullmatch(r"(\S+)(?: = (\S+))? \((\S+)\)", entry)
            self.assertIsNotNone(m, entry)
            for form in filter(None, m.groups()):
                self.assertEqual(s.diameter(fam, form), d, entry)
        with self.assertRaisesRegex(KeyError, "no d = 'd1_5';.*1/3 = "):
            s.sd_dir(fam, "d1_5")

    def test_bad_inputs(self):
        s, fam = self.s, "dissipative"
        for bad, error, words in (("abc", ValueError, "not a diameter; give a number"),
                                  ("1/0", ValueError, "not a diameter"),
                                  ("", ValueError, "not a diameter"),
                                  (-1, ValueError, "finite and > 0"),
                                  (0, ValueError, "finite and > 0"),
                                  (math.nan, ValueError, "finite and > 0"),
                                  (math.inf, ValueError, "finite and > 0"),
                                  (None, TypeError, "not a NoneType"),
                                  (True, TypeError, "not a bool"),
                                  ([1], TypeError, "not a list")):
            with self.assertRaisesRegex(error, re.escape(words), msg=repr(bad)):
                s.sd_dir(fam, bad)
        with self.assertRaisesRegex(KeyError, "no family 'granite'; the study has dissipative"):
            s.diameter("granite", 1)
        # the tiny study: the fraction of the first report, an unknown seed, a seed not whole
        t = lr.Study(study_dir)
        with self.assertRaisesRegex(KeyError, r"no d = '1/3'.*its diameters: 2 \(d2\), 1 \(d1\)"):
            t.fields(fam, "1/3")
        self.assertEqual(t.fields(fam, "2/1").attrs["d"], 2.0)
        self.assertEqual(t.run(fam, "d1", "1", snapshots=False).attrs["seed"], 1)
        with self.assertRaisesRegex(KeyError, "has no seed 2; its seeds: 1"):
            t.run(fam, 1, 2)
        for seed in ("x", 1.5, None):
            with self.assertRaisesRegex(ValueError, "a seed is a whole number"):
                t.run(fam, 1, seed)


class Notebook(unittest.TestCase):
    def test_make_notebook(self):
        out = tree.make("tiny", "notebook")
        nb_dir = study_dir / "notebook"
        for f in ("paper_figures.ipynb", "fig2.png", "fig4.png"):
            self.assertGreater((nb_dir / f).stat().st_size, 1000, f)
        self.assertFalse((nb_dir / ".partial.ipynb").exists())
        nb = json.loads((nb_dir / "paper_figures.ipynb").read_text())
        text = "".join("".join(o.get("text", "")) for c in nb["cells"] if c["cell_type"] == "code"
                       for o in c.get("outputs", []))
        self.assertIn("the profiles of 2 S_d and every a_0 and omega_0 equal the report's", text)
        self.assertNotIn("error", [o.get("output_type") for c in nb["cells"]
                                   for o in c.get("outputs", [])], out)


if __name__ == "__main__":
    test_main(sys.modules[__name__])
