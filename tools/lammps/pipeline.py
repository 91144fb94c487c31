#!/usr/bin/python3
"""make lammps: the same S_1 and S_1/2 of the dissipative family in our code and in LAMMPS
granular, analysed by the same coarsegrain and lfo stages, and report/LAMMPS.md from the files.

  pipeline.py --bin BIN --lmp LMP --out results/lammps --report report [--study tools/lammps/study.json]

Runs one job at a time (the machine is shared): scale; for each S_d and seed our simulate and
LAMMPS (contact time t_c = TC1 d) and, for S_1, LAMMPS again with t_c halved (the contact-time
convergence check); coarsegrain and lfo over the seeds of each (code, S_d); then report.py.
A run whose summary is newer than its RUN.json and than the program that made it is not redone.
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PY = "/usr/bin/python3"
TC1 = 1e-3
STEPS_PER_CONTACT = 20
BARE_T = 5.0
LFO_SEGMENT = 50


def sh(cmd, stdout=None):
    print("+ " + " ".join(cmd), file=sys.stderr, flush=True)
    rc = subprocess.call(cmd, stdout=stdout)
    if rc != 0:
        sys.exit(f"pipeline.py: command failed ({rc}): {' '.join(cmd)}")


def fresh(out, deps):
    if not os.path.exists(out):
        return False
    t = os.path.getmtime(out)
    return all(os.path.getmtime(d) < t for d in deps if os.path.exists(d))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--out", default="results/lammps")
    ap.add_argument("--report", default="report")
    ap.add_argument("--study", default=os.path.join(HERE, "study.json"))
    ap.add_argument("--reference", default="params/reference/dissipative.json")
    ap.add_argument("--sds", default="d1 d1_2", help="the S_d to run (d1, d1_2)")
    a = ap.parse_args()
    with open(a.study) as f:
        study = json.load(f)
    fam = "dissipative"
    sds = a.sds.split()
    runpy = os.path.join(HERE, "lmp_run.py")
    sh([os.path.join(a.bin, "scale"), "--reference", a.reference, "--study", a.study, "--out", a.out],
       stdout=subprocess.DEVNULL)
    variants = {"ours": sds, "lammps": sds, "lammps_half": ["d1"]}
    simulate = os.path.join(a.bin, "simulate")
    with open(os.path.join(a.out, fam, "manifest.json")) as f:
        manifest = json.load(f)
    seeds_of = {sd: sorted(r["seed"] for r in manifest["runs"] if r["tag"] == sd) for sd in sds}
    seeds_of_variant = {(v, sd): seeds_of[sd] for v in variants for sd in sds}
    for sd in sds:
        for v in ("lammps", "lammps_half", "ours"):
            if sd not in variants[v]:
                continue
            seeds = seeds_of_variant[(v, sd)]
            for k in seeds:
                rj = os.path.join(a.out, fam, sd, f"seed{k}", "RUN.json")
                h5 = os.path.join(a.out, v, sd, f"seed{k}", "RUN.h5")
                summ = os.path.splitext(h5)[0] + ".json"
                os.makedirs(os.path.dirname(h5), exist_ok=True)
                if v == "ours":
                    if fresh(summ, [rj, runpy, simulate]):
                        continue
                    sh([PY, runpy, "--ours", simulate, "--run", rj, "--out", h5],
                       stdout=subprocess.DEVNULL)
                else:
                    # a LAMMPS run is redone when its RUN.json changes (lmp_run.py's edits after
                    # the run are format-only: see --reformat)
                    if fresh(summ, [rj]):
                        with open(summ) as f:
                            if json.load(f).get("h5_libver") != "latest":
                                sh([PY, runpy, "--reformat", "--run", rj, "--out", h5])
                        continue
                    tc1 = TC1 if v == "lammps" else TC1 / 2
                    cmd = [PY, runpy, "--lmp", a.lmp, "--run", rj, "--out", h5, "--tc1", str(tc1),
                           "--steps-per-contact", str(STEPS_PER_CONTACT)]
                    if v == "lammps" and k == seeds[0]:
                        cmd += ["--bare", str(BARE_T)]
                    sh(cmd, stdout=subprocess.DEVNULL)
    for v, vs in variants.items():
        for sd in vs:
            d = os.path.join(a.out, v, sd)
            runs = [os.path.join(d, f"seed{k}", "RUN.h5") for k in seeds_of_variant[(v, sd)]]
            if not fresh(os.path.join(d, "coarsegrain.json"), runs + [os.path.join(a.bin, "coarsegrain")]):
                with open(os.path.join(d, "coarsegrain.json"), "w") as o:
                    sh([os.path.join(a.bin, "coarsegrain"), "--out", os.path.join(d, "FIELDS.h5")] + runs, stdout=o)
            if not fresh(os.path.join(d, "lfo.json"), runs + [os.path.join(a.bin, "lfo")]):
                with open(os.path.join(d, "lfo.json"), "w") as o:
                    sh([os.path.join(a.bin, "lfo"), "--segment", str(LFO_SEGMENT), "--out",
                        os.path.join(d, "LFO.h5")] + runs, stdout=o)
    sh([PY, os.path.join(HERE, "report.py"), "--results", a.out, "--report", a.report,
        "--study", a.study, "--lmp", a.lmp, "--bin", a.bin])


if __name__ == "__main__":
    main()
