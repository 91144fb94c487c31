#!/usr/bin/python3
"""Self-test of tools/analysis/drive.py (exit code 0 when every check passes, 1 otherwise).

  /usr/bin/python3 tests/analysis/drive_check.py

On a synthetic drive study (four FIELDS.h5 with 4 seeds) and synthetic paper figure data
(fig3.csv, fig2.csv): the responses and downturns are the differences put in; a slow-drive
response of 0.8 of the downturn with small errors is supported, a response of zero is not
supported, one with an error as large as itself is inconclusive; max T* is taken over the slabs
with phi >= 0.01 only; a missing FIELDS.h5 gives exit code 2 and no output.
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_check import Checks, tool_path  # noqa: E402

TOOL = tool_path("drive")
check = Checks()


def fields(path, T_tot, I_d, T_floor, err=(0.002, 0.05, 0.03)):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    z = np.arange(0, 10, 0.05)
    phi = np.where(z < 5, 0.5, 0.0)
    T = np.where(z < 5, T_floor - 0.1 * z, 50.0)  # a hot empty top: must not count
    with h5py.File(path, "w") as f:
        f.attrs["seeds"] = [1, 2, 3, 4]
        f.attrs["code_version"] = "test"
        p = f.create_group("profiles")
        p["z"], p["phi"], p["T"], p["T_err"] = z, phi, T, np.full(len(z), err[2])
        t = f.create_group("totals")
        t.attrs["T_tot"], t.attrs["T_tot_err"] = T_tot, err[0]
        t.attrs["I_d_over_d"], t.attrs["I_d_over_d_err"] = I_d, err[1]


def paper(folder):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "fig3.csv"), "w") as f:
        f.write("# Fig. 3\nfamily [1],d [d_1],I_d_over_d [x],I_d_over_d_err [x],T_tot [g d_1],T_tot_err [g d_1]\n")
        f.write("0,0.25,25.0,0.05,0.835,0.002\n0,0.0625,24.4,0.05,0.785,0.002\n1,0.25,37,0.1,2.9,0.01\n")
    with open(os.path.join(folder, "fig2.csv"), "w") as f:
        f.write("# Fig. 2\nfamily [1],d [d_1],z [d_1],phi [1],phi_err [1],T [g d_1],T_err [g d_1]\n")
        for d, tf in ((0.25, 7.3), (0.0625, 6.7)):
            for z in np.arange(0, 10, 0.05):
                f.write(f"0,{d},{z},{0.5 if z < 5 else 0},0,{tf - 0.1 * z if z < 5 else 60},0.03\n")


with tempfile.TemporaryDirectory() as tmp:
    study, figs, out = os.path.join(tmp, "drive"), os.path.join(tmp, "figs"), os.path.join(tmp, "out")
    paper(figs)
    # T_tot: response 0.8 of the downturn -0.05 (supported); I_d/d: no response (not supported);
    # max T*: response -0.3 of -0.6 with an error of 0.3 (inconclusive).
    fields(os.path.join(study, "dissipative", "d1_4", "FIELDS.h5"), 0.835, 25.0, 7.3)
    fields(os.path.join(study, "dissipative_drive_slow", "d1_4", "FIELDS.h5"), 0.795, 25.0, 7.0,
           err=(0.002, 0.01, 0.3))
    fields(os.path.join(study, "dissipative_drive_fast", "d1_4", "FIELDS.h5"), 0.85, 25.2, 7.4)
    fields(os.path.join(study, "dissipative_drive_amp", "d1_4", "FIELDS.h5"), 1.5, 40.0, 12.0)
    p = subprocess.run([sys.executable, TOOL, "--study", study, "--paper", figs, "--out", out],
                       capture_output=True, text=True)
    check(p.returncode == 0, f"the tool runs (exit {p.returncode}: {p.stderr.strip()})")
    md = open(os.path.join(out, "DRIVE.md")).read() if p.returncode == 0 else ""
    rows = {line.split(" | ")[0].strip("| "): line for line in md.splitlines() if line.startswith("| ")}
    check("**supported**" in rows.get("T*_tot [g d_1]", ""), "T*_tot: 0.8 of the downturn, supported")
    check("**not supported**" in rows.get("I_d/d", ""), "I_d/d: no response, not supported")
    check("**inconclusive**" in rows.get("max T* [g d_1]", ""), "max T*: wide error, inconclusive")
    check("-0.6 +-" in rows.get("max T* [g d_1]", ""), "the downturn of max T* over phi >= 0.01 is -0.6")
    check("| amplitude: 2 A | 1 | 2 | 1.5 +- 0.002 | +0.665" in md, "the amplitude drive's response")
    bad = os.path.join(tmp, "bad")
    os.makedirs(bad)
    p = subprocess.run([sys.executable, TOOL, "--study", bad, "--paper", figs, "--out",
                        os.path.join(tmp, "o2")], capture_output=True, text=True)
    check(p.returncode == 2 and "FIELDS.h5: missing" in p.stderr, "a missing FIELDS.h5: exit 2")
    check(not os.path.exists(os.path.join(tmp, "o2")), "no output after bad input")

check.exit()
