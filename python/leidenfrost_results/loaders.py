"""One loader per file of the pipeline (layouts: docs/FORMATS.md). Each returns an object
whose `attrs` holds the root attributes (text as str, numbers as float or int), whose tables
are pandas DataFrames with one column per dataset (their units in df.attrs["units"]) and whose
`units` maps every number's name, attribute or column, to its unit (units.py). The files are
read once and closed; nothing is kept open."""
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from . import units as _units
from ._h5 import attrs as _attrs, open_kind, strings, value


def _is_number(v):
    return isinstance(v, (int, float, np.integer, np.floating)) or (
        isinstance(v, np.ndarray) and v.dtype.kind in "iuf")


def _frame(kind, group, names=None, index=None):
    """The 1-D datasets of an HDF5 group as a DataFrame (strings decoded), with units."""
    cols = {}
    for name in names or group.keys():
        ds = group[name]
        cols[name] = strings(ds) if ds.dtype.kind in "SO" else ds[()]
    df = pd.DataFrame(cols, index=index)
    units = {c: _file_unit(kind, group[c], c) for c in df.columns}
    df.attrs["units"] = {c: u for c, u in units.items() if u is not None}
    return df


def _file_unit(kind, obj, name):
    """The unit a dataset states itself (attribute `unit`, H5MD), else units.py's."""
    if "unit" in obj.attrs:
        return _units.from_h5md(value(obj.attrs["unit"]))
    if obj.dtype.kind in "SO":
        return None
    return _units.unit(kind, name)


def _attr_units(kind, a):
    return {k: u for k, v in a.items() if _is_number(v) and (u := _units.unit(kind, k))}


@dataclass
class _Loaded:
    path: Path
    attrs: dict
    units: dict = field(default_factory=dict)

    def _merge_units(self, *frames):
        for df in frames:
            self.units.update(df.attrs.get("units", {}))


# ---- RUN.h5 -------------------------------------------------------------------------------

@dataclass
class Run(_Loaded):
    """A simulation (simulate). run: the RUN.json it ran (dict); events: {kind: count};
    observables: time, step and every series sampled every dt_ts; time, step [T], position,
    velocity [T][N][3], image [T][N][3] (periodic images: position + image * box[:, None] is
    the unwrapped position; None for files without) and box [T][3] (the cuboid's edges): the
    snapshots (None with snapshots=False);
    boundary: the box's boundary per axis; particles: diameter, mass, species and id [N] as a
    DataFrame (None for files written before RUN.h5 carried them); profiles: the per-block
    profile sums as {name: array} and profile_attrs (leidenfrost scene only, else None); h5md:
    the H5MD header."""
    run: dict = None
    events: dict = None
    observables: pd.DataFrame = None
    time: np.ndarray = None
    step: np.ndarray = None
    position: np.ndarray = None
    velocity: np.ndarray = None
    image: np.ndarray = None
    box: np.ndarray = None
    boundary: list = None
    particles: pd.DataFrame = None
    profiles: dict = None
    profile_attrs: dict = None
    h5md: dict = None


def _observables(g):
    names = list(g.keys())
    t = g[names[0]]["time"][()]
    cols = {"time": t, "step": g[names[0]]["step"][()]}
    units = {"time": _units.TIME, "step": _units.ONE}
    for n in names:
        if not np.array_equal(g[n]["time"][()], t):
            raise ValueError(f"{g.file.filename}: observables/{n}/time differs from "
                             f"observables/{names[0]}/time")
        cols[n] = g[n]["value"][()]
        units[n] = _file_unit("RUN", g[n]["value"], n)
    df = pd.DataFrame(cols)
    df.attrs["units"] = units
    return df


def load_run(path, snapshots=True):
    """RUN.h5 (simulate). snapshots=False skips the particle positions and velocities (large
    for small d)."""
    with open_kind(path, "RUN") as h5:
        a = _attrs(h5)
        r = Run(Path(path), a, _attr_units("RUN", a))
        r.run = json.loads(a["run_json"])
        r.events = {k[len("events_"):]: v for k, v in a.items() if k.startswith("events_")}
        r.h5md = {"version": value(h5["h5md"].attrs["version"]).tolist(),
                  "author": _attrs(h5["h5md/author"]), "creator": _attrs(h5["h5md/creator"])}
        r.observables = _observables(h5["observables"])
        p = h5["particles/all"]
        r.boundary = value(p["box"].attrs["boundary"])
        r.units.update(_attr_units("RUN", _attrs(p["box"])))  # dimension
        r.time = p["position/time"][()]
        r.step = p["position/step"][()]
        r.box = p["box/edges/value"][()]
        if snapshots:
            r.position = p["position/value"][()]
            r.velocity = p["velocity/value"][()]
            r.image = p["image/value"][()] if "image" in p else None
            r.units["image"] = _units.ONE
        for name in ("time", "step", "position", "velocity", "box"):
            r.units[name] = _units.unit("RUN", name)
        table = [n for n in ("diameter", "mass", "species", "id") if n in p]
        if table:
            r.particles = pd.DataFrame({n: p[n][()] for n in table})
            for n in table:
                r.units[n] = _file_unit("RUN", p[n], n)
            r.particles.attrs["units"] = {n: r.units[n] for n in table}
        if "profiles" in h5:
            g = h5["profiles"]
            r.profile_attrs = _attrs(g)
            r.profiles = {n: g[n][()] for n in g.keys()}
            r.units.update(_units.units_for("RUN", list(g.keys()) + list(g.attrs.keys())))
        r._merge_units(r.observables)
    return r


# ---- FIELDS.h5 ----------------------------------------------------------------------------

@dataclass
class Fields(_Loaded):
    """The profiles and totals of one S_d over its seeds (coarsegrain). profiles: z and phi,
    T, u_z with their errors; hydrostatic: the momentum balance per slab edge (checks in
    hydrostatic_checks); totals: one row per total (value, err, err_seeds, err_blocks, unit);
    counts: N, N_above_top, N_rel_error."""
    profiles: pd.DataFrame = None
    hydrostatic: pd.DataFrame = None
    hydrostatic_checks: dict = None
    totals: pd.DataFrame = None
    counts: dict = None


def _totals(g):
    a = _attrs(g)
    names = [k[: -len("_unit")] for k in a if k.endswith("_unit")]
    rows = {n: {"value": a[n], "err": a[n + "_err"], "err_seeds": a[n + "_err_seeds"],
                "err_blocks": a[n + "_err_blocks"], "unit": a[n + "_unit"]} for n in names}
    df = pd.DataFrame.from_dict(rows, orient="index")
    df.index.name = "total"
    counts = {k: a[k] for k in ("N", "N_above_top", "N_rel_error")}
    return df, counts


def load_fields(path):
    """FIELDS.h5 (coarsegrain)."""
    with open_kind(path, "FIELDS") as h5:
        a = _attrs(h5)
        f = Fields(Path(path), a, _attr_units("FIELDS", a))
        f.profiles = _frame("FIELDS", h5["profiles"], ["z"] + [n for n in h5["profiles"]
                                                               if n != "z"])
        f.hydrostatic = _frame("FIELDS", h5["hydrostatic"])
        f.hydrostatic_checks = _attrs(h5["hydrostatic"])
        f.totals, f.counts = _totals(h5["totals"])
        f._merge_units(f.profiles, f.hydrostatic)
        for n, u in f.totals["unit"].items():
            f.units.update({n + sfx: u for sfx in ("", "_err", "_err_seeds", "_err_blocks")})
        f.units.update(_attr_units("FIELDS", f.counts))
        f.units.update(_attr_units("FIELDS", f.hydrostatic_checks))
    return f


# ---- LFO.h5 -------------------------------------------------------------------------------

@dataclass
class Lfo(_Loaded):
    """The low-frequency oscillation of one S_d (lfo). attrs: a_0, omega_0, gamma, Q, ... with
    their errors; spectrum: omega, psd, psd_err (seed mean of the Welch PSD); psd_runs
    [R][B]: each seed's; runs: one row per seed (its oscillator fit and Welch peak)."""
    spectrum: pd.DataFrame = None
    psd_runs: np.ndarray = None
    runs: pd.DataFrame = None


def load_lfo(path):
    """LFO.h5 (lfo)."""
    with open_kind(path, "LFO") as h5:
        a = _attrs(h5)
        r = Lfo(Path(path), a, _attr_units("LFO", a))
        r.spectrum = _frame("LFO", h5["spectrum"], ["omega", "psd", "psd_err"])
        r.psd_runs = h5["spectrum/psd_runs"][()]
        r.runs = _frame("LFO", h5["runs"], ["seed"] + [n for n in h5["runs"] if n != "seed"])
        r._merge_units(r.spectrum, r.runs)
        r.units["psd_runs"] = _units.PSD
    return r


# ---- FIT.h5 -------------------------------------------------------------------------------

@dataclass
class Fit(_Loaded):
    """A family's fits across its diameters (fit). table: one row per S_d, by decreasing d
    (a_0, omega_0, Q, gamma with errors, in_small_d, file); attrs: the fits (C_half, beta,
    omega_mean, omega_slope, gamma_slope, small_d_beta, ... with errors and chi2/dof).
    power_laws_ok is False for a family of one diameter: its fits are NaN (power_laws_why)."""
    table: pd.DataFrame = None

    @property
    def power_laws_ok(self):
        return bool(self.attrs.get("power_laws_ok", 1))


def load_fit(path):
    """FIT.h5 (fit)."""
    with open_kind(path, "FIT") as h5:
        a = _attrs(h5)
        r = Fit(Path(path), a, _attr_units("FIT", a))
        r.table = _frame("FIT", h5["table"], ["d"] + [n for n in h5["table"] if n != "d"])
        r.table["in_small_d"] = r.table["in_small_d"].astype(bool)
        r._merge_units(r.table)
    return r


# ---- CONTINUUM.h5 -------------------------------------------------------------------------

@dataclass
class Continuum(_Loaded):
    """The steady hydrodynamic solution of one S_d (continuum), per floor mode ("floor_T",
    "wall_input"): modes[name] a DataFrame of z, phi, T, q, mode_attrs[name] its solver
    figures and distances to the simulation."""
    modes: dict = None
    mode_attrs: dict = None


def load_continuum(path):
    """CONTINUUM.h5 (continuum)."""
    with open_kind(path, "CONTINUUM") as h5:
        a = _attrs(h5)
        r = Continuum(Path(path), a, _attr_units("CONTINUUM", a), {}, {})
        for name in ("floor_T", "wall_input"):
            if name not in h5:
                continue
            r.modes[name] = _frame("CONTINUUM", h5[name], ["z", "phi", "T", "q"])
            r.mode_attrs[name] = _attrs(h5[name])
            r._merge_units(r.modes[name])
            r.units.update(_attr_units("CONTINUUM", r.mode_attrs[name]))
    return r
