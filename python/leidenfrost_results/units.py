"""The unit of every number in the pipeline's files, in the one notation the files and the loaders
share: that of RUN.h5's H5MD units module (/h5md/modules/units, docs/FORMATS.md), whose symbols
are d1 (the reference diameter d_1), m1 (its mass m_1) and tau = sqrt(d_1/g), so that g = d1 tau-2
(docs/PHYSICS.md section 1). A unit is a product of symbols separated by spaces, each followed by
its power when that is not 1: "d1 tau-1" a velocity (sqrt(g d_1)), "d1+2 tau-2" a temperature
T* (g d_1), "tau-1" an angular frequency (sqrt(g/d_1)), "m1 d1+2 tau-2" an energy (m_1 g d_1);
"1" is a pure number (counts, flags, ratios), "s" seconds of wall-clock time.

A file's own unit attribute (RUN.h5's `unit`, FIELDS.h5's `totals/<q>_unit`) is the reference:
the loaders give it as the file writes it (a FIELDS.h5 `<q>_unit` in another notation excepted:
file_unit). The tables below give the unit of every number a file states none for; where a file
states one, the table agrees with it (tests/python). unit(kind, name) looks a name up; errors
(<name>_err, _err_seeds, ...) and the CONTINUUM twins over z >= d (<name>_zd) have the unit of
<name>. powers(unit) gives a unit's powers of d1, m1 and tau.
"""
import re
from fractions import Fraction

LENGTH, TIME, VELOCITY, RATE = "d1", "tau", "d1 tau-1", "tau-1"
TEMPERATURE, MASS, ENERGY, ONE = "d1+2 tau-2", "m1", "m1 d1+2 tau-2", "1"
ACCELERATION = "d1 tau-2"            # g
PSD = "d1+2 tau"                     # one-sided PSD of z_cm in omega: length^2 / frequency
PRESSURE = "m1 d1-1 tau-2"           # momentum flux per area (m_1 g / d_1^2)
POWER_AREA = "m1 tau-3"              # energy per area and time (I_d, J_in, the heat flux q)

_RUN = {
    "d": LENGTH, "l": LENGTH, "L": LENGTH, "z_top": LENGTH, "mass": MASS, "g": ACCELERATION,
    "N": ONE, "seed": ONE, "t_eq": TIME, "t_meas": TIME, "t_end": TIME, "wall_s": "s",
    "energy_balance_rel_err": ONE, "time": TIME, "step": ONE, "position": LENGTH,
    "velocity": VELOCITY, "box": LENGTH, "dimension": ONE, "diameter": LENGTH, "id": ONE,
    "species": ONE, "z_cm": LENGTH, "kinetic_energy": ENERGY, "potential_energy": ENERGY,
    "dissipated_energy": ENERGY, "floor_work": ENERGY, "floor_z": LENGTH,
    "start_from_t_end": TIME, "extended_from_t_meas": TIME,
    "z_lo": LENGTH, "dz": LENGTH, "n_slabs": ONE, "samples_above_top": ONE,
    "block_t0": TIME, "block_duration": TIME, "block_samples": ONE, "volume": "d1+3",
    "volume_v": "d1+4 tau-1", "volume_v2": "d1+5 tau-2", "centre_mass": MASS,
    "kinetic_flux": ENERGY, "collision_flux": "m1 d1 tau-1",
}
_FIELDS = {
    "d": LENGTH, "l": LENGTH, "N": ONE, "mass": MASS, "g": ACCELERATION, "r": ONE,
    "r_wall": ONE, "A": LENGTH, "omega": RATE, "runs": ONE, "blocks": ONE,
    "t_meas_total": TIME, "dz": LENGTH, "dz_run": LENGTH, "merge": ONE, "z_lo": LENGTH,
    "z": LENGTH, "phi": ONE, "T": TEMPERATURE, "u_z": VELOCITY,
    "z_edge": LENGTH, "kinetic": PRESSURE, "collisional": PRESSURE, "weight": PRESSURE,
    "residual": PRESSURE, "applies": ONE, "n_checked": ONE, "max_pull": ONE, "max_rel": ONE,
    "N_above_top": ONE, "N_rel_error": ONE,
    # the totals: I_d = (energy lost) / (l^2 t_meas), J_in the same for the floor's work
    "I_d": POWER_AREA, "J_in": POWER_AREA, "J_minus_I": POWER_AREA,
    "I_d_over_d": "m1 d1-1 tau-3", "T_tot": TEMPERATURE, "I_d_over_dT": "m1 d1-3 tau-1",
    "energy_closure": ONE, "N_recovered": ONE,
    # the frequency's theory (its datasets state their own units; these are its attributes)
    "smoothing": LENGTH, "restitution": ONE, "phi_max": ONE, "z_max": LENGTH,
    "fraction": ONE, "found": ONE, "z_b": LENGTH, "M_g": "m1 d1-2", "rho_g": "m1 d1-3",
    "m_s": "m1 d1-2", "p_gas": PRESSURE, "p_load": PRESSURE, "omega_paper": RATE,
    "omega_spring": RATE, "omega_spring_ideal": RATE,
}
_LFO = {
    "d": LENGTH, "l": LENGTH, "N": ONE, "omega_d": RATE, "n_seeds": ONE, "segment": TIME,
    "bins_per_gamma": ONE, "segment_pilot": TIME, "segment_samples": ONE, "segments": ONE,
    "dt": TIME, "d_omega": RATE, "omega_lo": RATE, "omega_hi": RATE, "a_0": LENGTH,
    "omega_0": RATE, "gamma": RATE, "Q": ONE, "s_osc": LENGTH, "s_slow": LENGTH,
    "omega_peak": RATE, "fwhm": RATE, "Q_peak": ONE, "fits_converged": ONE,
    "fit_chi2_dof_max": ONE, "omega_0_mean_spectrum": RATE, "fwhm_mean_spectrum": RATE,
    "Q_mean_spectrum": ONE, "peaks_resolved": ONE, "drift_over_a0": ONE,
    "drift_max_over_a0": ONE,
    "omega": RATE, "psd": PSD, "psd_runs": PSD,
    "seed": ONE, "z_mean": LENGTH, "t_window": TIME, "drift": LENGTH, "nu": RATE,
    "s_floor": LENGTH, "fit_chi2_dof": ONE, "fit_deviance_per_bin": ONE, "converged": ONE,
    "at_bound": ONE, "psd_peak": PSD, "resolved": ONE, "interpolated": ONE,
    # the joint fit over the seeds (joint_<name>, joint_half_<name>: the prefixes keep the unit)
    "s_ou": LENGTH, "s_res": LENGTH, "omega_s": RATE, "gamma_s": RATE, "Q_s": ONE,
    "log_likelihood": ONE, "chi2_dof": ONE, "chi2_dof_max": ONE, "deviance_per_bin": ONE,
    "bins": ONE, "free_parameters": ONE, "iterations": ONE, "omega_fit_hi": RATE,
    # the likelihood-ratio test for a second resonance
    "lr_statistic": ONE, "lr_p_value": ONE, "lr_alpha": ONE, "lr_replicates": ONE,
    "lr_bootstrap_seed": ONE, "lr_second_resonance": ONE, "lr_log_likelihood_one": ONE,
    "lr_log_likelihood_two": ONE, "lr_omega_0_one": RATE,
}
# A power law y = C d^beta: C has the unit of y over d1^beta, a power the fit gives (FITTED).
_FIT = {
    "d": LENGTH, "N": ONE, "n_seeds": ONE, "a_0": LENGTH, "omega_0": RATE, "Q": ONE,
    "gamma": RATE, "in_small_d": ONE, "n_diameters": ONE, "peaks_unresolved": ONE,
    "power_laws_ok": ONE, "C_half": "d1+1/2", "chi2_dof_half": ONE, "dof_half": ONE,
    "C": "d1+(1-beta)", "beta": ONE, "cov_lnC_beta": ONE, "chi2_dof": ONE, "dof": ONE,
    "omega_mean": RATE, "omega_mean_chi2_dof": ONE,
    "omega_amp": "d1-(omega_slope) tau-1", "omega_slope": ONE,
    "omega_slope_chi2_dof": ONE, "omega_slope_dof": ONE, "gamma_ok": ONE, "omega_ok": ONE,
    "gamma_amp": "d1-(gamma_slope) tau-1", "gamma_slope": ONE,
    "gamma_slope_chi2_dof": ONE, "gamma_slope_dof": ONE, "small_d_max": LENGTH,
    "small_d_ok": ONE, "small_d_C": "d1+(1-small_d_beta)", "small_d_beta": ONE,
    "small_d_chi2_dof": ONE, "small_d_dof": ONE,
    # the joint oscillator fits' laws (table/joint_* and the joint_ attributes)
    "joint_omega_0": RATE, "joint_gamma": RATE, "joint_s_osc": LENGTH, "joint_s_slow": LENGTH,
    "joint_converged": ONE, "joint_second_resonance": ONE, "joint_omega_mean": RATE,
    "joint_omega_mean_chi2_dof": ONE, "joint_omega_amp": "d1-(joint_omega_slope) tau-1",
    "joint_omega_slope": ONE, "joint_omega_slope_chi2_dof": ONE, "joint_omega_slope_dof": ONE,
    "joint_omega_slope_ok": ONE,
    "joint_s_osc_C": "d1+(1-joint_s_osc_beta)", "joint_s_osc_beta": ONE,
    "joint_s_osc_beta_ok": ONE, "joint_s_osc_chi2_dof": ONE, "joint_s_osc_dof": ONE,
    "joint_s_slow_C": "d1+(1-joint_s_slow_beta)", "joint_s_slow_beta": ONE,
    "joint_s_slow_beta_ok": ONE, "joint_s_slow_chi2_dof": ONE, "joint_s_slow_dof": ONE,
}
FITTED = {"C": "beta", "omega_amp": "omega_slope", "gamma_amp": "gamma_slope",
          "small_d_C": "small_d_beta", "joint_omega_amp": "joint_omega_slope",
          "joint_s_osc_C": "joint_s_osc_beta", "joint_s_slow_C": "joint_s_slow_beta"}
# Prefixes that keep the unit of the name they lead (LFO.h5's joint fits).
_SAME_UNIT_PREFIX = {"LFO": ("joint_half_", "joint_")}
_CONTINUUM = {
    "d": LENGTH, "l": LENGTH, "N": ONE, "filling": LENGTH, "mask_phi": ONE,
    "z": LENGTH, "phi": ONE, "T": TEMPERATURE, "q": POWER_AREA,
    "converged": ONE, "mu_scale": ONE, "T_floor": TEMPERATURE, "phi0": ONE,
    "p0": PRESSURE, "q0": POWER_AREA, "J_wall": POWER_AREA, "wall_residual": ONE,
    "z_end": LENGTH, "p_end_rel": ONE, "q_end_rel": ONE, "mass_quadrature": LENGTH,
    "mass_error": ONE, "energy_residual": ONE, "min_well_posed": ONE,
    "outer_iterations": ONE, "inner_iterations": ONE, "integrations": ONE,
    "phi_L2": ONE, "phi_Linf": ONE, "phi_rel_L2": ONE, "T_L2": TEMPERATURE,
    "T_Linf": TEMPERATURE, "T_rel_L2": ONE, "n_compared": ONE,
}
TABLES = {"RUN": _RUN, "FIELDS": _FIELDS, "LFO": _LFO, "FIT": _FIT, "CONTINUUM": _CONTINUUM}

# Suffixes that keep the unit of the name they follow, longest first.
_SAME_UNIT = ("_err_blocked", "_err_within", "_err_seeds", "_err_blocks", "_err_floor", "_err",
              "_zd")

_SYMBOLS = ("m1", "d1", "tau")
_FACTOR = re.compile(r"(m1|d1|tau)([+-][1-9][0-9]*(?:/[1-9][0-9]*)?)?")


def unit(kind, name):
    """The unit of `name` in a file of `kind` ("RUN", "FIELDS", "LFO", "FIT", "CONTINUUM"), or
    None when the name is not a number of that file."""
    table = TABLES[kind]
    if name.endswith("_err_dof"):  # the degrees of freedom of an error
        return ONE
    base = name
    for p in _SAME_UNIT_PREFIX.get(kind, ()):
        if base.startswith(p) and base[len(p):]:
            base = base[len(p):]
            break
    changed = True
    while changed and base not in table:
        changed = False
        for s in _SAME_UNIT:
            if base.endswith(s) and len(base) > len(s):
                base = base[: -len(s)]
                changed = True
                break
    if base in table:
        return table[base]
    if kind == "RUN" and name.startswith("events_"):
        return ONE
    return None


def units_for(kind, names):
    """{name: unit} for the names that are numbers of a file of `kind`."""
    return {n: u for n in names if (u := unit(kind, n)) is not None}


def powers(u):
    """The powers of d1, m1 and tau in a unit of this notation, {symbol: Fraction} without the
    zero ones ({} for "1"). ValueError for anything else (a power the data give, "s", another
    notation)."""
    if u == ONE:
        return {}
    out = {}
    for factor in u.split(" "):
        m = _FACTOR.fullmatch(factor)
        if m is None or m.group(1) in out:
            raise ValueError(f"unit {u!r}: {factor!r} is not one of {', '.join(_SYMBOLS)} with "
                             f"an optional signed power (as in 'm1 d1+2 tau-2')")
        out[m.group(1)] = Fraction(m.group(2) or 1)
    return out


def file_unit(u):
    """A unit as a file writes it, in this notation. FIELDS.h5's `totals/<q>_unit` spell the
    units of docs/PHYSICS.md ("g d_1", "m_1 g^(3/2) d_1^(-1/2)"), not this notation; such a one
    gives None, and the loaders take the name's unit from the tables."""
    try:
        powers(u)
    except ValueError:
        return None
    return u
