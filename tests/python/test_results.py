#!/usr/bin/python3
"""python/leidenfrost_results on the files of a real pipeline run.

usage: test_results.py SOURCE_DIR BIN_DIR

Makes a tiny study (dissipative d = 2 and 1, one seed each, short windows, snapshots) with the
built stages through the Makefile in a scratch tree (tests/support/pipeline_tree.py), then
checks every loader against h5py's raw read of the same file: names, shapes, values (equal),
units (every number of every file has one; spot checks against docs/FORMATS.md), text as str;
the clear errors for a missing file, a file of another kind and a file that is not HDF5; the
study helper; and `make notebook` on the study (the notebook's figures exist and its check
against the report's figure data passed). Exit 0 on success, 1 on a failure, 77 when pandas or
matplotlib is missing (ctest: skipped).
"""
import importlib.util
import json
import sys
import unittest
from pathlib import Path

import h5py
import numpy as np

for module in ("pandas", "matplotlib"):  # the package's and the notebook's
    if importlib.util.find_spec(module) is None:
        print(f"test_results: {module} is not installed (python3-{module})", file=sys.stderr)
        sys.exit(77)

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


def setUpModule():
    global tree, lr, study_dir
    sys.path.insert(0, str(SRC / "python"))
    import leidenfrost_results
    lr = leidenfrost_results
    tree = PipelineTree(SRC, BIN, extra=("python",))
    tree.add_study("tiny", TINY)
    tree.make("tiny", "pipeline")
    study_dir = tree.results("tiny")


def tearDownModule():
    tree.close()


def sd(d):
    return study_dir / "dissipative" / d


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
    def assert_units_complete(self, path, loaded, skip=()):
        """Every number of the file has a unit in the loader's mapping."""
        with h5py.File(path, "r") as h5:
            missing = sorted({where for name, where in walk_numbers(h5)
                              if name not in loaded.units and name not in skip})
        self.assertEqual(missing, [], f"{path}: numbers without a unit")

    def test_fields(self):
        p = sd("d1") / "FIELDS.h5"
        f = lr.load_fields(p)
        with h5py.File(p, "r") as h5:
            g = h5["profiles"]
            self.assertEqual(set(f.profiles.columns), set(g.keys()))
            self.assertEqual(f.profiles.columns[0], "z")
            for c in g.keys():
                np.testing.assert_array_equal(f.profiles[c].to_numpy(), g[c][()], err_msg=c)
            np.testing.assert_array_equal(f.hydrostatic["applies"], h5["hydrostatic/applies"][()])
            t = h5["totals"].attrs
            for q in ("I_d", "J_in", "T_tot", "energy_closure"):
                self.assertEqual(f.totals.loc[q, "value"], t[q])
                self.assertEqual(f.totals.loc[q, "err_seeds"], t[q + "_err_seeds"])
                self.assertEqual(f.totals.loc[q, "unit"], t[q + "_unit"].decode())
                self.assertEqual(f.units[q], f.totals.loc[q, "unit"])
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
                         ("d_1", "1", "g d_1", "sqrt(g d_1)"))
        self.assertEqual(f.profiles.attrs["units"]["T_err_blocks"], "g d_1")
        self.assertEqual(f.units["kinetic"], "m_1 g d_1^-2")
        self.assertEqual(f.units["omega"], "sqrt(g/d_1)")
        self.assertEqual(f.totals.loc["I_d", "unit"], "m_1 g^(3/2) d_1^(-1/2)")
        self.assertEqual(f.units["I_d"], lr.unit("FIELDS", "I_d"))
        # phi is a packing fraction, the column holds particles: sum phi dz l^2 = N pi d^3 / 6
        a = f.attrs
        n = (f.profiles["phi"].sum() * a["dz"] * a["l"] ** 2) / (np.pi * a["d"] ** 3 / 6)
        self.assertAlmostEqual(n / a["N"], 1.0, delta=0.02)
        self.assert_units_complete(p, f)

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
                         ("d_1", "d_1", "sqrt(g/d_1)", "1"))
        self.assertEqual(r.spectrum.attrs["units"]["psd"], "d_1^2 sqrt(d_1/g)")
        self.assertEqual(r.units["t_window"], "sqrt(d_1/g)")
        self.assert_units_complete(p, r)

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
        self.assertEqual(r.attrs["family"], "dissipative")
        self.assertEqual((r.units["C_half"], r.units["beta"], r.units["omega_mean"]),
                         ("d_1^(1/2)", "1", "sqrt(g/d_1)"))
        # C_half is the weighted least-squares prefactor of a_0 = C d^(1/2) in log space
        t = r.table
        s = t["a_0_err"] / t["a_0"]
        lnC = np.sum((np.log(t["a_0"]) - 0.5 * np.log(t["d"])) / s**2) / np.sum(1 / s**2)
        self.assertAlmostEqual(r.attrs["C_half"], np.exp(lnC), delta=1e-12 * np.exp(lnC))
        self.assert_units_complete(p, r)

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
                         ("m_1 g^(3/2) d_1^(-1/2)", "g d_1", "d_1"))
        self.assertIsInstance(r.attrs["closures"], str)
        self.assert_units_complete(p, r)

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
                         ("d_1", "sqrt(g d_1)", "d_1", "m_1 g d_1", "sqrt(d_1/g)"))
        self.assertEqual(r.observables.attrs["units"]["floor_z"], "d_1")
        # the particle table: one row per particle, the run's diameter and mass d^3
        n, d = r.attrs["N"], r.attrs["d"]
        self.assertEqual(len(r.particles), n)
        np.testing.assert_array_equal(r.particles["diameter"], np.full(n, d))
        np.testing.assert_allclose(r.particles["mass"], np.full(n, d**3), rtol=1e-15)
        np.testing.assert_array_equal(r.particles["id"], np.arange(n))
        self.assertEqual(r.particles.attrs["units"]["diameter"], "d_1")
        # H5MD's value datasets (their units are those of their groups) and its version
        self.assert_units_complete(p, r, skip={"value", "version"})
        light = lr.load_run(p, snapshots=False)
        self.assertIsNone(light.position)
        np.testing.assert_array_equal(light.time, r.time)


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


class StudyHelper(unittest.TestCase):
    def test_runs_and_files(self):
        runs = lr.list_runs(study_dir)
        self.assertEqual(runs["d"].tolist(), [2.0, 1.0])
        self.assertEqual(runs["tag"].tolist(), ["d2", "d1"])
        self.assertEqual(runs["N"].tolist(), [150, 300])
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
