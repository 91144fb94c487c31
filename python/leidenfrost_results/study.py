"""A study folder, results/<study>/, as scale and the Makefile lay it out (docs/FORMATS.md,
manifest.json): <family>/manifest.json lists the runs; each S_d's FIELDS.h5, LFO.h5 and
CONTINUUM.h5 are in <family>/<tag>/, each family's FIT.h5 in <family>/. A diameter is given as
a number (matched within a relative REL_TOL), a fraction "p/q" or the S_d's folder tag ("d1_3",
the tags scale writes: "d2", "d1_3", "d0p75")."""
import json
import math
import numbers
import re
from fractions import Fraction
from pathlib import Path

import pandas as pd

from . import units as _units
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


REL_TOL = 1e-6  # a number given for a diameter matches the study's within this relative distance
_FRACTION = re.compile(r"\s*([1-9][0-9]*)\s*/\s*([1-9][0-9]*)\s*")


class NotInStudy(KeyError):
    """A family, diameter or seed the study does not have; the message lists those it has."""

    def __str__(self):
        return str(self.args[0])


def _number(d):
    """A diameter given as a number or a string of one ("0.5", "1/2") as a positive float;
    None for a string that is neither (perhaps a folder tag). ValueError for a number that is
    not a diameter, TypeError for what is not a number or a string."""
    if isinstance(d, str):
        m = _FRACTION.fullmatch(d)
        if m:
            return int(m.group(1)) / int(m.group(2))
        try:
            x = float(d)
        except ValueError:
            return None
    elif isinstance(d, numbers.Real) and not isinstance(d, bool):
        x = float(d)
    else:
        raise TypeError(f"d = {d!r}: a diameter is a number, a fraction \"p/q\" or a folder "
                        f"tag (\"d1_3\"), not a {type(d).__name__}")
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"d = {d!r}: a diameter is finite and > 0")
    return x


def _seed(seed):
    """A seed given as an integer or a string of one as an int; ValueError otherwise."""
    if isinstance(seed, numbers.Integral) and not isinstance(seed, bool):
        return int(seed)
    if isinstance(seed, str) and seed.strip().isdigit():
        return int(seed)
    raise ValueError(f"seed = {seed!r}: a seed is a whole number")


def _describe_diameter(d, tag):
    """A study's diameter in every form the study helper takes: "2 (d2)", "1/3 = 0.333...
    (d1_3)"."""
    f = Fraction(d).limit_denominator(1000)
    exact = f.denominator > 1 and abs(float(f) - d) <= 1e-12 * d
    if d == int(d):
        return f"{int(d)} ({tag})"
    return f"{f} = {d!r} ({tag})" if exact else f"{d!r} ({tag})"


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
    df.attrs["units"] = {"d": _units.LENGTH, "seed": _units.ONE, "N": _units.ONE}
    return df


class Study:
    """results/<study>/: its families, diameters and runs, and the files of each S_d.

        s = Study("results/ci")
        s.families                      # ["dissipative", "quasi_elastic"]
        s.diameters("dissipative")      # [2.0, 1.0, 0.5], decreasing
        s.fields("dissipative", "1/2")  # load_fields of that S_d's FIELDS.h5 (also 0.5, "d1_2")
        s.fit("dissipative")            # load_fit of the family's FIT.h5

    A family, diameter or seed the study does not have raises NotInStudy (a KeyError) listing
    those it has; a diameter that is no number, fraction or tag raises ValueError.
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
            raise NotInStudy(f"{self.dir}: no family {family!r}; the study has "
                             f"{', '.join(self.families)}")
        return self.runs[self.runs["family"] == family]

    def diameters(self, family):
        """The family's diameters, decreasing."""
        return [float(x) for x in sorted(self._family(family)["d"].unique(), reverse=True)]

    def _sd_rows(self, family, d):
        """The runs of one S_d of the family, d given as a number, a fraction or a tag."""
        rows = self._family(family)
        x = _number(d)
        if x is not None:
            found = rows[(rows["d"] - x).abs() <= REL_TOL * rows["d"]]
        elif re.fullmatch(r"d[0-9][0-9_p]*", d):
            found = rows[rows["tag"] == d]
        else:
            raise ValueError(f"d = {d!r}: not a diameter; give a number (0.5), a fraction "
                             f"(\"1/2\") or a folder tag (\"d1_2\")")
        if found.empty:
            within = "" if x is None else f" (within a relative {REL_TOL:g})"
            sds = rows.drop_duplicates("d").sort_values("d", ascending=False)
            listed = ", ".join(_describe_diameter(r.d, r.tag) for r in sds.itertuples())
            raise NotInStudy(f"{self.dir}: family {family} has no d = {d!r}{within}; its "
                             f"diameters: {listed}")
        return found[found["d"] == found["d"].iloc[0]]

    def diameter(self, family, d):
        """The study's diameter for d given as a number, a fraction "p/q" or a folder tag."""
        return float(self._sd_rows(family, d)["d"].iloc[0])

    def sd_dir(self, family, d):
        """The folder of one S_d (<family>/<tag>)."""
        return self.dir / family / self._sd_rows(family, d)["tag"].iloc[0]

    def run(self, family, d, seed, snapshots=True):
        """load_run of one run's RUN.h5 (seed an integer or a string of one)."""
        rows = self._sd_rows(family, d)
        s = _seed(seed)
        found = rows[rows["seed"] == s]
        if found.empty:
            raise NotInStudy(f"{self.dir}: family {family}, d = {d!r} has no seed {s}; its seeds: "
                             f"{', '.join(str(x) for x in rows['seed'])}")
        return load_run(found["run_h5"].iloc[0], snapshots=snapshots)

    def fields(self, family, d):
        return load_fields(self.sd_dir(family, d) / "FIELDS.h5")

    def lfo(self, family, d):
        return load_lfo(self.sd_dir(family, d) / "LFO.h5")

    def continuum(self, family, d):
        return load_continuum(self.sd_dir(family, d) / "CONTINUUM.h5")

    def fit(self, family):
        self._family(family)
        return load_fit(self.dir / family / "FIT.h5")
