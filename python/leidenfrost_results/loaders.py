"""One loader per file of the pipeline (layouts: docs/FORMATS.md). Each returns an object
whose `attrs` holds the root attributes (text as str, numbers as float or int), whose tables
are pandas DataFrames with one column per dataset in the files' order (ORDER; their units in
df.attrs["units"]) and whose `units` maps every number's name, attribute or column, to its unit
(units.py: a file's own unit attribute where it has one). Counts are integers (COUNTS). The
files are read once and closed; nothing is kept open."""
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from . import units as _units
from ._h5 import attrs as _attrs, open_kind, strings, value

# The order of each table's columns (rows for the totals) as the stage writes them: that of the
# CSV beside the file where one holds the same data, else that of docs/FORMATS.md. The files
# keep no creation order (h5py would give their datasets by name); a name a file has beyond
# these follows them, by name.
_ERRORS = ("", "_err", "_err_seeds", "_err_blocks")
ORDER = {
    ("RUN", "observables"): ["z_cm", "kinetic_energy", "potential_energy", "dissipated_energy",
                             "floor_work", "floor_z"],
    ("RUN", "profiles"): ["block_t0", "block_duration", "block_samples", "volume", "volume_v",
                          "volume_v2", "centre_mass", "kinetic_flux", "collision_flux"],
    ("RUN", "particles"): ["diameter", "mass", "species", "id"],
    ("FIELDS", "profiles"): ["z"] + [q + e for q in ("phi", "T", "u_z") for e in _ERRORS],
    ("FIELDS", "hydrostatic"): ["z_edge", "kinetic", "collisional", "weight", "residual",
                                "residual_err", "applies"],
    ("FIELDS", "totals"): ["I_d", "J_in", "I_d_over_d", "T_tot", "I_d_over_dT", "J_minus_I",
                           "energy_closure", "N_recovered"]
                          + [f"{x}_{part}" for x in ("I_d", "J_in", "T_tot")
                             for part in ("first", "second", "change")],
    ("FIELDS", "frequency_theory"): ["fraction", "found"] + [
        q + e for q in ("z_b", "M_g", "rho_g", "m_s", "p_gas", "p_load", "omega_paper",
                        "omega_spring", "omega_spring_ideal") for e in _ERRORS],
    ("LFO", "spectrum"): ["omega", "psd", "psd_err"],
    ("LFO", "runs"): ["seed", "a_0", "a_0_err_blocked", "z_mean", "t_window", "drift", "omega_0",
                      "omega_0_err", "gamma", "gamma_err", "nu", "Q", "Q_err", "s_osc",
                      "s_osc_err", "s_slow", "s_slow_err", "s_floor", "fit_chi2_dof",
                      "fit_deviance_per_bin", "converged", "at_bound", "fit_reason",
                      "omega_peak", "fwhm", "Q_peak", "psd_peak", "resolved", "interpolated",
                      "file"],
    ("FIT", "table"): ["d", "N", "n_seeds", "a_0", "a_0_err", "omega_0", "omega_0_err", "Q",
                       "Q_err", "gamma", "gamma_err", "a_0_err_dof", "omega_0_err_dof",
                       "joint_omega_0", "joint_omega_0_err", "joint_gamma", "joint_gamma_err",
                       "joint_s_osc", "joint_s_osc_err", "joint_s_slow", "joint_s_slow_err",
                       "joint_converged", "joint_second_resonance", "in_small_d", "file"],
    ("CONTINUUM", "mode"): ["z", "phi", "T", "q"],
}
# The counts a file stores as floating-point numbers: given as integers.
COUNTS = {("FIELDS", "totals"): {"N"}, ("FIT", "table"): {"N", "n_seeds"}}


def ordered(key, names):
    """names in the order ORDER[key] gives, the names it does not list after them by name."""
    first = [n for n in ORDER[key] if n in names]
    return first + sorted(set(names) - set(first))


def _count(path, where, v):
    """A count stored as a float as an int (an int64 array for an array); ValueError naming the
    file and the field when it is not a whole number."""
    a = np.asarray(v)
    if a.dtype.kind in "iu":
        return v
    whole = np.isfinite(a) & (a == np.round(a)) & (np.abs(a) < 2.0**53)
    if not np.all(whole):
        bad = a[~whole].ravel()[0]
        raise ValueError(f"{path}: {where} = {bad!r}: a count, which must be a whole number")
    return int(a) if a.ndim == 0 else a.astype(np.int64)


def _is_number(v):
    return isinstance(v, (int, float, np.integer, np.floating)) or (
        isinstance(v, np.ndarray) and v.dtype.kind in "iuf")


def _frame(kind, group, key, skip=()):
    """The 1-D datasets of an HDF5 group but `skip` as a DataFrame in the order of ORDER[key]
    (strings decoded, COUNTS as integers), with units."""
    counts = COUNTS.get(key, set())
    cols = {}
    for name in ordered(key, [n for n in group.keys() if n not in skip]):
        ds = group[name]
        v = strings(ds) if ds.dtype.kind in "SO" else ds[()]
        cols[name] = _count(group.file.filename, ds.name, v) if name in counts else v
    df = pd.DataFrame(cols)
    units = {c: _file_unit(kind, group[c], c) for c in df.columns}
    df.attrs["units"] = {c: u for c, u in units.items() if u is not None}
    return df


def _file_unit(kind, obj, name):
    """The unit a dataset states itself (attribute `unit`, H5MD), as the file writes it; else
    units.py's."""
    if "unit" in obj.attrs:
        return value(obj.attrs["unit"])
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
    names = ordered(("RUN", "observables"), list(g.keys()))
    first = g[names[0]]
    t = first["time"][()]
    cols = {"time": t, "step": first["step"][()]}
    units = {"time": _file_unit("RUN", first["time"], "time"),
             "step": _file_unit("RUN", first["step"], "step")}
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
        for name, ds in (("time", "position/time"), ("step", "position/step"),
                         ("position", "position/value"), ("velocity", "velocity/value"),
                         ("box", "box/edges/value")):
            r.units[name] = _file_unit("RUN", p[ds], name)
        table = [n for n in ORDER[("RUN", "particles")] if n in p]
        if table:
            r.particles = pd.DataFrame({n: p[n][()] for n in table})
            for n in table:
                r.units[n] = _file_unit("RUN", p[n], n)
            r.particles.attrs["units"] = {n: r.units[n] for n in table}
        if "profiles" in h5:
            g = h5["profiles"]
            r.profile_attrs = _attrs(g)
            r.profiles = {n: g[n][()] for n in ordered(("RUN", "profiles"), list(g.keys()))}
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
    # the LFO frequency's theory: one row per gas/bed split rule (fraction, found, z_b, M_g,
    # rho_g, m_s, p_gas, p_load, omega_paper, omega_spring, omega_spring_ideal with their
    # errors); None for a FIELDS.h5 written before it existed. theory_attrs: smoothing,
    # restitution, phi_max, z_max (with errors).
    frequency_theory: pd.DataFrame = None
    theory_attrs: dict = None


def _frequency_theory(h5, f):
    """/frequency_theory (coarsegrain) into f, its units as the file states them."""
    if "frequency_theory" not in h5:
        return
    g = h5["frequency_theory"]
    f.theory_attrs = _attrs(g)
    rules = f.theory_attrs.pop("rules")
    f.frequency_theory = _frame("FIELDS", g, ("FIELDS", "frequency_theory"))
    f.frequency_theory.index = pd.Index(list(rules), name="rule")
    for name in g.keys():
        f.units[name] = _file_unit("FIELDS", g[name], name) or _units.ONE
    f.units.update(_attr_units("FIELDS", f.theory_attrs))


def _totals(g):
    """The totals (one row each, their unit the file's where it is in the loaders' notation,
    else units.py's) and the counts of /totals."""
    a = _attrs(g)
    key = ("FIELDS", "totals")
    names = ordered(key, [k[: -len("_unit")] for k in a if k.endswith("_unit")])
    rows = {n: {"value": a[n], "err": a[n + "_err"], "err_seeds": a[n + "_err_seeds"],
                "err_blocks": a[n + "_err_blocks"],
                "unit": _units.file_unit(a[n + "_unit"]) or _units.unit("FIELDS", n)}
            for n in names}
    df = pd.DataFrame.from_dict(rows, orient="index")
    df.index.name = "total"
    counts = {k: _count(g.file.filename, f"{g.name}@{k}", a[k]) if k in COUNTS[key] else a[k]
              for k in ("N", "N_above_top", "N_rel_error")}
    return df, counts


def load_fields(path):
    """FIELDS.h5 (coarsegrain)."""
    with open_kind(path, "FIELDS") as h5:
        a = _attrs(h5)
        f = Fields(Path(path), a, _attr_units("FIELDS", a))
        f.profiles = _frame("FIELDS", h5["profiles"], ("FIELDS", "profiles"))
        f.hydrostatic = _frame("FIELDS", h5["hydrostatic"], ("FIELDS", "hydrostatic"))
        f.hydrostatic_checks = _attrs(h5["hydrostatic"])
        f.totals, f.counts = _totals(h5["totals"])
        f._merge_units(f.profiles, f.hydrostatic)
        for n, u in f.totals["unit"].items():
            f.units.update({n + sfx: u for sfx in ("", "_err", "_err_seeds", "_err_blocks")})
        f.units.update(_attr_units("FIELDS", f.counts))
        f.units.update(_attr_units("FIELDS", f.hydrostatic_checks))
        f.units.update({k: _units.ONE for k in h5["totals"].attrs if k.endswith("_change_dof")})
        _frequency_theory(h5, f)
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
        r.spectrum = _frame("LFO", h5["spectrum"], ("LFO", "spectrum"), skip=("psd_runs",))
        r.psd_runs = h5["spectrum/psd_runs"][()]
        r.runs = _frame("LFO", h5["runs"], ("LFO", "runs"))
        r._merge_units(r.spectrum, r.runs)
        r.units["psd_runs"] = _file_unit("LFO", h5["spectrum/psd_runs"], "psd_runs")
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
        r.table = _frame("FIT", h5["table"], ("FIT", "table"))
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
            r.modes[name] = _frame("CONTINUUM", h5[name], ("CONTINUUM", "mode"))
            r.mode_attrs[name] = _attrs(h5[name])
            r._merge_units(r.modes[name])
            r.units.update(_attr_units("CONTINUUM", r.mode_attrs[name]))
    return r
