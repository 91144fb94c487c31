#!/usr/bin/python3
"""A study of one diameter through the whole pipeline: params/study/single_d.json made with the
built stages through the Makefile in a scratch tree (tests/support/pipeline_tree.py).

usage: single_d_study.py SOURCE_DIR BIN_DIR

Checks that make succeeds; that FIT.h5 holds the one S_d's LFO values, power_laws_ok = 0 and
NaN fits; that render drew the profiles (Fig. 2), the totals (Fig. 3), the LFO points (Fig. 4)
and the spectrum (Fig. 5) from the S_d's own files, and no Fig. 6; and that every claim that
compares diameters is inconclusive in both versions of the criteria, with the reason in
REPORT.md, while the energy closure and steadiness are judged. Exit 0 on success, 1 on a failure.
"""
import csv
import json
import math
import sys
import unittest
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from pipeline_tree import PipelineTree, test_main  # noqa: E402

SRC = BIN = None  # set by test_main from the command line
PER_SD = {"energy_closure", "steady_state"}  # the claims on one S_d alone


def setUpModule():
    global tree, R, report
    tree = PipelineTree(SRC, BIN)
    study = tree.copy_study("params/study/single_d.json")
    tree.make(study, "pipeline")
    R = tree.results(study)
    report = R / "report"


def tearDownModule():
    tree.close()


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    return {h: np.array([float(r[i]) for r in rows[1:]]) for i, h in enumerate(rows[0])}


class SingleDiameter(unittest.TestCase):
    def test_fit_writes_what_one_diameter_gives(self):
        with h5py.File(R / "dissipative/FIT.h5", "r") as fit, \
                h5py.File(R / "dissipative/d1/LFO.h5", "r") as lfo:
            self.assertEqual(fit.attrs["n_diameters"], 1)
            self.assertEqual(fit.attrs["power_laws_ok"], 0)
            self.assertIn(b"at least two", fit.attrs["power_laws_why"])
            self.assertEqual(fit["table/d"][()].tolist(), [1.0])
            for k in ("a_0", "a_0_err", "omega_0", "omega_0_err", "gamma", "Q"):
                self.assertEqual(fit[f"table/{k}"][0], lfo.attrs[k], k)
            self.assertEqual(fit.attrs["omega_mean"], lfo.attrs["omega_0"])
            for k in ("C_half", "beta", "beta_err", "omega_slope", "gamma_slope", "small_d_beta"):
                self.assertTrue(math.isnan(fit.attrs[k]), k)
        summary = json.loads((R / "dissipative/fit.json").read_text())
        self.assertEqual(summary["n_diameters"], 1)
        self.assertFalse(summary["power_laws_ok"])

    def test_figures_of_the_one_diameter(self):
        figs = report / "figures"
        for name in ("fig2", "fig3", "fig4", "fig5"):
            for ext in (".png", ".svg"):
                self.assertGreater((figs / (name + ext)).stat().st_size, 1000, name + ext)
        self.assertFalse((figs / "fig6.png").exists())
        with h5py.File(R / "dissipative/d1/FIELDS.h5", "r") as f:
            fig2 = read_csv(figs / "fig2.csv")
            np.testing.assert_array_equal(fig2["z [d_1]"], f["profiles/z"][()])
            np.testing.assert_array_equal(fig2["phi [1]"], f["profiles/phi"][()])
            np.testing.assert_array_equal(fig2["T [g d_1]"], f["profiles/T"][()])
        with h5py.File(R / "dissipative/d1/LFO.h5", "r") as lfo:
            fig5 = read_csv(figs / "fig5_spectra.csv")
            np.testing.assert_array_equal(fig5["psd [d_1^2 sqrt(d_1/g)]"], lfo["spectrum/psd"][()])
            fig4 = read_csv(figs / "fig4.csv")
            self.assertEqual(fig4["a_0 [d_1]"].tolist(), [lfo.attrs["a_0"]])
            self.assertEqual(fig4["a_0_fit_half [d_1]"].tolist(), [0.0])  # not fitted
        self.assertEqual(json.loads((R / "render.json").read_text())["figures"],
                         ["fig2", "fig3", "fig4", "fig5"])

    def test_claims_comparing_diameters_are_inconclusive(self):
        claims = json.loads((R / "render.json").read_text())["claims"]
        ids = {c["id"] for c in claims}
        self.assertTrue(PER_SD <= ids)
        self.assertTrue({"profiles_converge", "a0_sqrt_d", "omega0_constant",
                         "N_per_area_four_decades", "I_d_over_d_variation"} <= ids)
        for c in claims:
            if c["id"] in PER_SD:  # judged on the S_d (the count below: not the reason)
                continue
            self.assertEqual((c["verdict"], c["verdict_v1"]), ("inconclusive", "inconclusive"),
                             c["id"])
            self.assertNotIn("value", c, c["id"])
            self.assertNotIn("value_v1", c, c["id"])
        text = (report / "REPORT.md").read_text()
        reason = "needs at least two diameters: dissipative has 1 diameter (d = 1)"
        across = [c for c in claims if "family" not in c]  # the study has one family
        self.assertEqual(text.count(reason), len(claims) - len(PER_SD) - len(across))
        # the two claims across families: the quasi-elastic convergence and the I_d/d order
        self.assertEqual(text.count("needs both families"), 2)
        self.assertIn("no fits against d", text)


if __name__ == "__main__":
    test_main(sys.modules[__name__])
