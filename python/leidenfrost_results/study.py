"""A study folder, results/<study>/, as scale and the Makefile lay it out (docs/FORMATS.md,
manifest.json): <family>/manifest.json lists the runs; each S_d's FIELDS.h5, LFO.h5 and
CONTINUUM.h5 are in <family>/<tag>/, each family's FIT.h5 in <family>/."""
import json
from pathlib import Path

import pandas as pd

from .loaders import load_continuum, load_fields, load_fit, load_lfo, load_run


def _manifests(study_dir):
    study_dir = Path(study_dir)
    if not study_dir.is_dir():
        raise FileNotFoundError(f"{study_dir}: no such study folder (make pipeline STUDY=<name> "
                                f"writes results/<name>/)")
    found = sorted(study_dir.glob("*/manifest.json"))
    if not found:
        raise FileNotFoundError(f"{study_dir}: no <family>/manifest.json (the scale stage "
                                f"writes them: make scale STUDY=<name>)")
    return [json.loads(p.read_text()) | {"_family_dir": p.parent} for p in found]


def list_runs(study_dir):
    """Every run of a study, one row each: family, d, tag (the S_d's folder), seed, N, dir
    (relative to the study folder), run_h5 (its path) and done (whether RUN.h5 exists); sorted
    by family, decreasing d and seed."""
    study_dir = Path(study_dir)
    rows = []
    for m in _manifests(study_dir):
        for r in m["runs"]:
            run_h5 = study_dir / r["dir"] / "RUN.h5"
            rows.append({"family": m["family"], "d": float(r["d"]), "tag": r["tag"],
                         "seed": int(r["seed"]), "N": int(r["N"]), "dir": r["dir"],
                         "run_h5": run_h5, "done": run_h5.is_file()})
    df = pd.DataFrame(rows).sort_values(["family", "d", "seed"], ascending=[True, False, True])
    df = df.reset_index(drop=True)
    df.attrs["units"] = {"d": "d_1", "seed": "1", "N": "1"}
    return df


class Study:
    """results/<study>/: its families, diameters and runs, and the files of each S_d.

        s = Study("results/ci")
        s.families                      # ["dissipative", "quasi_elastic"]
        s.diameters("dissipative")      # [2.0, 1.0, 0.5], decreasing
        s.fields("dissipative", 1.0)    # load_fields of that S_d's FIELDS.h5
        s.fit("dissipative")            # load_fit of the family's FIT.h5
    """

    def __init__(self, study_dir):
        self.dir = Path(study_dir)
        self.runs = list_runs(self.dir)
        self.name = self.dir.resolve().name
        self.families = sorted(self.runs["family"].unique(),
                               key=lambda f: ({"dissipative": 0, "quasi_elastic": 1}.get(f, 2), f))
        self.fig1 = pd.DataFrame([{"family": m["family"], "d": float(r["d"]), "N": int(r["N"]),
                                   "dir": r["dir"]} for m in _manifests(self.dir)
                                  for r in m.get("fig1", [])],
                                 columns=["family", "d", "N", "dir"])

    def _family(self, family):
        if family not in self.families:
            raise KeyError(f"{self.dir}: no family {family!r}; the study has "
                           f"{', '.join(self.families)}")
        return self.runs[self.runs["family"] == family]

    def diameters(self, family):
        """The family's diameters, decreasing."""
        return sorted(self._family(family)["d"].unique(), reverse=True)

    def sd_dir(self, family, d):
        """The folder of one S_d (<family>/<tag>)."""
        rows = self._family(family)
        rows = rows[(rows["d"] - d).abs() <= 1e-9 * d]
        if rows.empty:
            raise KeyError(f"{self.dir}: family {family} has no d = {d}; its diameters are "
                           f"{', '.join(f'{x:g}' for x in self.diameters(family))}")
        return self.dir / family / rows["tag"].iloc[0]

    def run(self, family, d, seed, snapshots=True):
        rows = self._family(family)
        rows = rows[((rows["d"] - d).abs() <= 1e-9 * d) & (rows["seed"] == seed)]
        if rows.empty:
            raise KeyError(f"{self.dir}: no run of family {family}, d = {d}, seed {seed}")
        return load_run(rows["run_h5"].iloc[0], snapshots=snapshots)

    def fields(self, family, d):
        return load_fields(self.sd_dir(family, d) / "FIELDS.h5")

    def lfo(self, family, d):
        return load_lfo(self.sd_dir(family, d) / "LFO.h5")

    def continuum(self, family, d):
        return load_continuum(self.sd_dir(family, d) / "CONTINUUM.h5")

    def fit(self, family):
        self._family(family)
        return load_fit(self.dir / family / "FIT.h5")
