"""The units of every number in the pipeline's files, as docs/FORMATS.md gives them (docs/PHYSICS.md
section 1): lengths in the reference diameter d_1, times in sqrt(d_1/g), velocities in
sqrt(g d_1), angular frequencies in sqrt(g/d_1), temperatures T* in g d_1, masses in m_1,
energies in m_1 g d_1; "1" is a pure number (counts, flags, ratios).

unit(kind, name) gives the unit of a dataset or attribute `name` of a file of `kind`; errors
(<name>_err, _err_seeds, ...) and the CONTINUUM twins over z >= d (<name>_zd) have the unit of
<name>. A `unit` attribute in the file itself (H5MD, RUN.h5) takes precedence where the loaders find
one, translated into this notation (from_h5md).
"""
LENGTH, TIME, VELOCITY, RATE = "d_1", "sqrt(d_1/g)", "sqrt(g d_1)", "sqrt(g/d_1)"
TEMPERATURE, MASS, ENERGY, ONE = "g d_1", "m_1", "m_1 g d_1", "1"
PSD = "d_1^2 sqrt(d_1/g)"            # one-sided PSD of z_cm in omega
MOMENTUM_FLUX = "m_1 g d_1^-2"       # momentum flux per area, pressure
POWER_AREA = "m_1 g^(3/2) d_1^(-1/2)"  # energy per area and time (heat flux, I_d, J_in)

_RUN = {
    "d": LENGTH, "l": LENGTH, "L": LENGTH, "z_top": LENGTH, "mass": MASS, "g": "g", "N": ONE,
    "seed": ONE, "t_eq": TIME, "t_meas": TIME, "t_end": TIME, "wall_s": "s (wall clock)",
    "energy_balance_rel_err": ONE, "events_": ONE, "time": TIME, "step": ONE,
    "position": LENGTH, "velocity": VELOCITY, "box": LENGTH, "dimension": ONE,
    "diameter": LENGTH, "id": ONE, "species": ONE,
    "z_cm": LENGTH, "kinetic_energy": ENERGY, "potential_energy": ENERGY,
    "dissipated_energy": ENERGY, "floor_work": ENERGY, "floor_z": LENGTH,
    "z_lo": LENGTH, "dz": LENGTH, "n_slabs": ONE, "samples_above_top": ONE,
    "block_t0": TIME, "block_duration": TIME, "block_samples": ONE, "volume": "d_1^3",
    "volume_v": "d_1^3 sqrt(g d_1)", "volume_v2": "d_1^3 g d_1", "centre_mass": MASS,
    "kinetic_flux": ENERGY, "collision_flux": "m_1 sqrt(g d_1)",
}
_FIELDS = {
    "d": LENGTH, "l": LENGTH, "N": ONE, "mass": MASS, "g": "g", "r": ONE, "r_wall": ONE,
    "A": LENGTH, "omega": RATE, "runs": ONE, "blocks": ONE, "t_meas_total": TIME, "dz": LENGTH,
    "dz_run": LENGTH, "merge": ONE, "z_lo": LENGTH,
    "z": LENGTH, "phi": ONE, "T": TEMPERATURE, "u_z": VELOCITY,
    "z_edge": LENGTH, "kinetic": MOMENTUM_FLUX, "collisional": MOMENTUM_FLUX,
    "weight": MOMENTUM_FLUX, "residual": MOMENTUM_FLUX, "applies": ONE, "n_checked": ONE,
    "max_pull": ONE, "max_rel": ONE, "N_above_top": ONE, "N_rel_error": ONE,
    # the totals carry their unit in the file (<q>_unit); these are the same
    "I_d": POWER_AREA, "J_in": POWER_AREA, "J_minus_I": POWER_AREA,
    "I_d_over_d": "m_1 g^(3/2) d_1^(-3/2)", "T_tot": TEMPERATURE,
    "I_d_over_dT": "m_1 g^(1/2) d_1^(-5/2)", "energy_closure": ONE, "N_recovered": ONE,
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
}
_FIT = {
    "d": LENGTH, "N": ONE, "n_seeds": ONE, "a_0": LENGTH, "omega_0": RATE, "Q": ONE,
    "gamma": RATE, "in_small_d": ONE, "n_diameters": ONE, "peaks_unresolved": ONE,
    "power_laws_ok": ONE, "C_half": "d_1^(1/2)", "chi2_dof_half": ONE, "dof_half": ONE,
    "C": "d_1^(1 - beta)", "beta": ONE, "cov_lnC_beta": ONE, "chi2_dof": ONE, "dof": ONE,
    "omega_mean": RATE, "omega_mean_chi2_dof": ONE,
    "omega_amp": "sqrt(g/d_1) d_1^(-omega_slope)", "omega_slope": ONE,
    "omega_slope_chi2_dof": ONE, "omega_slope_dof": ONE, "gamma_ok": ONE, "omega_ok": ONE,
    "gamma_amp": "sqrt(g/d_1) d_1^(-gamma_slope)", "gamma_slope": ONE,
    "gamma_slope_chi2_dof": ONE, "gamma_slope_dof": ONE, "small_d_max": LENGTH,
    "small_d_ok": ONE, "small_d_C": "d_1^(1 - small_d_beta)", "small_d_beta": ONE,
    "small_d_chi2_dof": ONE, "small_d_dof": ONE,
}
_CONTINUUM = {
    "d": LENGTH, "l": LENGTH, "N": ONE, "filling": LENGTH, "mask_phi": ONE,
    "z": LENGTH, "phi": ONE, "T": TEMPERATURE, "q": POWER_AREA,
    "converged": ONE, "mu_scale": ONE, "T_floor": TEMPERATURE, "phi0": ONE,
    "p0": MOMENTUM_FLUX, "q0": POWER_AREA, "J_wall": POWER_AREA, "wall_residual": ONE,
    "z_end": LENGTH, "p_end_rel": ONE, "q_end_rel": ONE, "mass_quadrature": LENGTH,
    "mass_error": ONE, "energy_residual": ONE, "min_well_posed": ONE,
    "outer_iterations": ONE, "inner_iterations": ONE, "integrations": ONE,
    "phi_L2": ONE, "phi_Linf": ONE, "phi_rel_L2": ONE, "T_L2": TEMPERATURE,
    "T_Linf": TEMPERATURE, "T_rel_L2": ONE, "n_compared": ONE,
}
TABLES = {"RUN": _RUN, "FIELDS": _FIELDS, "LFO": _LFO, "FIT": _FIT, "CONTINUUM": _CONTINUUM}

# RUN.h5's H5MD unit symbols (its units module: d1, m1, tau = sqrt(d_1/g)) in the notation above.
_H5MD = {"d1": LENGTH, "tau": TIME, "d1 tau-1": VELOCITY, "m1": MASS, "m1 d1+2 tau-2": ENERGY}


def from_h5md(symbol):
    """A unit string of an H5MD `unit` attribute in this module's notation (unknown ones as
    they are)."""
    return _H5MD.get(symbol, symbol)


# Suffixes that keep the unit of the name they follow, longest first.
_SAME_UNIT = ("_err_blocked", "_err_within", "_err_seeds", "_err_blocks", "_err_floor", "_err",
              "_zd")


def unit(kind, name):
    """The unit of `name` in a file of `kind` ("RUN", "FIELDS", "LFO", "FIT", "CONTINUUM"), or
    None when the name is not a number of that file."""
    table = TABLES[kind]
    base = name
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
