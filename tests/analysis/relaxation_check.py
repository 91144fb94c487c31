#!/usr/bin/python3
"""Self-test of tools/analysis/relaxation.py (exit code 0 when every check passes, 1 otherwise).

  /usr/bin/python3 tests/analysis/relaxation_check.py

Checks, on synthetic study folders (RUN.json + RUN.h5 with the observables simulate writes):
  - an exponential approach z_cm = 6.8 - 1.5 exp(-t/tau), with a low-frequency oscillation of
    amplitude 0.1 and period 7.5 and white noise on top, and the same law in E = K + U: tau is
    recovered within 5 % for tau = 15, 30 and 60 (the runs 8 tau long);
  - tau_K = <K> / (dD/dt) exact for a constant K and a linear D;
  - the law over three S_d built with tau = 3.7 / d: s = 1 within 0.02, tau d = 3.7 within 3 %,
    the 1/d law supported; the verdicts of a steeper law (not supported) and a wide one;
  - two seeds of one S_d: the mean and its standard error;
  - bad input refused with exit code 2: no runs in the folder, a RUN.h5 without z_cm.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_check import Checks, load_tool, tool_path  # noqa: E402

TOOL = tool_path("relaxation")
rx = load_tool("relaxation")
check = Checks()


def write_run(folder, d, tau, seed, t_end=None, with_z=True):
    os.makedirs(folder, exist_ok=True)
    json.dump({"system": {"d": d, "N": 100}}, open(os.path.join(folder, "RUN.json"), "w"))
    rng = np.random.default_rng(seed)
    dt = 0.01
    t = np.arange(0, (t_end or 8 * tau) + dt / 2, dt)
    lfo = 0.1 * np.sin(2 * math.pi * t / 7.5 + seed)
    z = 6.8 - 1.5 * np.exp(-t / tau) + lfo + 0.05 * rng.standard_normal(len(t))
    k = np.full(len(t), 20.0)
    u = 100 * z
    diss = 4.0 * t
    with h5py.File(os.path.join(folder, "RUN.h5"), "w") as f:
        obs = f.create_group("observables")
        for name, y in (("z_cm", z), ("kinetic_energy", k), ("potential_energy", u),
                        ("dissipated_energy", diss)):
            if name == "z_cm" and not with_z:
                continue
            g = obs.create_group(name)
            g["time"] = t
            g["value"] = y


def run_tool(study, out):
    return subprocess.run([sys.executable, TOOL, "--study", study, "--out", out],
                          capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    # Single runs: tau recovered.
    for tau in (15.0, 30.0, 60.0):
        folder = os.path.join(tmp, f"single{tau:g}", "fam", "d1_4", "seed1")
        write_run(folder, 0.25, tau, seed=int(tau))
        row = rx.read_run(os.path.join(folder, "RUN.h5"), 1.0, 5.0)
        check(abs(row["tau_z_cm"] / tau - 1) < 0.05, f"tau(z_cm) = {row['tau_z_cm']:.3f} for tau = {tau:g}")
        check(abs(row["tau_E"] / tau - 1) < 0.05, f"tau(E) = {row['tau_E']:.3f} for tau = {tau:g}")
        check(abs(row["tau_K"] - 5.0) < 1e-9, f"tau_K = {row['tau_K']:.12g} = 20 / 4")

    # The law over three S_d with tau = 3.7 / d, two seeds each.
    study = os.path.join(tmp, "law")
    for d, tag in ((0.25, "d1_4"), (0.125, "d1_8"), (0.0625, "d1_16")):
        for seed in (1, 2):
            write_run(os.path.join(study, "fam", tag, f"seed{seed}"), d, 3.7 / d, seed=seed + 10 * len(tag))
    out = os.path.join(tmp, "law_out")
    p = run_tool(study, out)
    check(p.returncode == 0, f"the tool runs on the law study (exit {p.returncode}: {p.stderr.strip()})")
    md = open(os.path.join(out, "RELAXATION.md")).read() if p.returncode == 0 else ""
    law = [line for line in md.splitlines() if line.startswith("- fam, tau(E)")]
    check(len(law) == 1, "one law line for tau(E)")
    if law:
        s = float(law[0].split("s = ")[1].split()[0])
        cd = float(law[0].split("tau d = ")[1].split()[0])
        check(abs(s - 1) < 0.02, f"s = {s} (1 expected)")
        check(abs(cd / 3.7 - 1) < 0.03, f"tau d = {cd} (3.7 expected)")
        check("1/d law: supported (" in law[0], "the 1/d law supported")
    check(rx.law_verdict(1.5, 0.05, 4).startswith("not supported"), "s = 1.5 +- 0.05: not supported")
    check(rx.law_verdict(1.1, 0.2, 4).startswith("inconclusive"), "s = 1.1 +- 0.2: inconclusive")
    check(rx.law_verdict(1.0, float("nan"), 0).startswith("inconclusive"), "two runs: inconclusive")
    rows = open(os.path.join(out, "relaxation.csv")).read().splitlines() if p.returncode == 0 else []
    check(len(rows) == 7, f"relaxation.csv: a header and 6 runs ({len(rows)} lines)")
    m, e, n = rx.mean_err([1.0, 3.0])
    check(m == 2.0 and abs(e - 1.0) < 1e-12 and n == 2, "mean_err of two seeds")

    # Bad input.
    empty = os.path.join(tmp, "empty")
    os.makedirs(empty)
    p = run_tool(empty, os.path.join(tmp, "o1"))
    check(p.returncode == 2 and "no <family>" in p.stderr, "a folder without runs: exit 2")
    bad = os.path.join(tmp, "bad")
    write_run(os.path.join(bad, "fam", "d1_4", "seed1"), 0.25, 10.0, 1, with_z=False)
    p = run_tool(bad, os.path.join(tmp, "o2"))
    check(p.returncode == 2 and "no dataset /observables/z_cm" in p.stderr, "a RUN.h5 without z_cm: exit 2")
    check(not os.path.exists(os.path.join(tmp, "o2", "relaxation.csv")), "no output after bad input")

check.exit()
