#include "claims/records.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

#include "claims/text.h"

#include "analysis/powerlaw_fit.h"

namespace claims {

Value value_of(const core::Quantity& q, std::size_t n_seeds, int blocks) {
  const double dof = q.err_seeds >= q.err_blocks ? static_cast<double>(n_seeds) - 1
                                                 : static_cast<double>(blocks) - 1;
  return {q.value, q.err, dof, 1};
}

Value value_of(const core::ValueErr& v, double dof) {
  return {v.value, v.err, dof, 1};
}

void add_fields(const core::FieldsRecord& f, Sd& sd) {
  sd.l = f.l;
  sd.N = f.N;
  sd.r = f.r;
  sd.r_wall = f.r_wall;
  sd.fields_version = f.code_version;
  const auto& p = f.profiles;
  sd.phi = {p.z, p.phi.value, p.phi.err};
  sd.T = {p.z, p.T.value, p.T.err};
  const auto& t = f.totals;
  const std::size_t n = f.seeds.size();
  sd.fields_seeds = static_cast<std::int64_t>(n);
  sd.I_d = value_of(t.I_d, n, t.blocks);
  sd.J_in = value_of(t.J_in, n, t.blocks);
  sd.I_d_over_d = value_of(t.I_d_over_d, n, t.blocks);
  sd.T_tot = value_of(t.T_tot, n, t.blocks);
  sd.I_d_over_dT = value_of(t.I_d_over_dT, n, t.blocks);
  sd.closure = value_of(t.energy_closure, n, t.blocks);
  sd.N_recovered = value_of(t.N_recovered, n, t.blocks);
  if (f.halves.present) add_halves(halves_of(f), sd);
  if (f.frequency.present) {
    if (const auto th = theory_of(f)) add_frequency_theory(*th, sd);
  }
}

HalvesInput halves_of(const core::FieldsRecord& f) {
  HalvesInput h;
  h.I_d_first = f.halves.I_d.first;
  h.I_d_second = f.halves.I_d.second;
  h.T_tot_first = f.halves.T_tot.first;
  h.T_tot_second = f.halves.T_tot.second;
  h.has_change = true;
  h.I_d_change = f.halves.I_d.change;
  h.T_tot_change = f.halves.T_tot.change;
  h.I_d_change_dof = f.halves.I_d.change_dof;
  h.T_tot_change_dof = f.halves.T_tot.change_dof;
  h.n_seeds = f.seeds.size();
  h.blocks = f.totals.blocks;
  return h;
}

std::optional<FrequencyTheoryInput> theory_of(const core::FieldsRecord& f) {
  for (const auto& s : f.frequency.splits) {
    if (s.rule != kTheorySplit || !s.found) continue;
    // Both estimates are evaluated per seed and blocked as the profiles are: the dof of the
    // larger of the two errors, as for every coarsegrain quantity.
    const Value paper = value_of(s.omega_paper, f.seeds.size(), f.totals.blocks);
    const Value spring = value_of(s.omega_spring, f.seeds.size(), f.totals.blocks);
    FrequencyTheoryInput t;
    t.sqrt_g_rho_over_m = {paper.v, paper.err};
    t.spring = {spring.v, spring.err};
    t.dof = std::min(paper.dof, spring.dof);
    t.split = "gas below the bed's lower edge (the steepest rise of the smoothed phi), z_b = " +
              fmt(s.z_b.value, 3) + " d_1";
    return t;
  }
  return std::nullopt;
}

void add_lfo(const core::LfoRecord& r, Sd& sd) {
  sd.lfo_version = r.code_version;
  // Seed-to-seed errors have n_seeds - 1 degrees of freedom; a single seed's a_0 has a blocked
  // error (many blocks), its other values none.
  const double seeds_dof = static_cast<double>(r.n_seeds) - 1;
  const double inf = std::numeric_limits<double>::infinity();
  sd.a_0 = value_of(r.a_0, r.n_seeds > 1 ? seeds_dof : inf);
  // The oscillator's means are over the converged fits only: their seed errors have
  // fits_converged - 1 degrees of freedom.
  const double fits_dof = static_cast<double>(r.fits_converged) - 1;
  sd.omega_0 = value_of(r.omega_0, fits_dof);
  sd.fwhm = value_of(r.fwhm, seeds_dof);
  sd.Q = value_of(r.Q, fits_dof);
  sd.gamma = value_of(r.gamma, fits_dof);
  sd.s_osc = value_of(r.s_osc, fits_dof);
  sd.s_slow = value_of(r.s_slow, fits_dof);
  sd.omega_peak = value_of(r.omega_peak, seeds_dof);
  sd.Q_peak = value_of(r.Q_peak, seeds_dof);
  sd.fits_converged = r.fits_converged;
  sd.Q_mean_spectrum = r.Q_mean_spectrum;
  sd.omega_d = r.omega_d;
  sd.drift = value_of(r.drift_over_a0, seeds_dof);
  sd.lfo_seeds = r.n_seeds;
  sd.peaks_resolved = r.peaks_resolved;
  sd.omega = r.omega;
  sd.psd = r.psd;
  sd.psd_err = r.psd_err;
  // The joint fit's errors come from its Fisher information over every bin of every seed:
  // asymptotic, so no finite degrees of freedom (docs/PHYSICS.md, the LFO section).
  if (r.joint.converged) add_joint_omega(r.joint.omega_0, inf, sd);
}

void add_continuum(const core::ContinuumRecord& r, Sd& sd) {
  for (const auto& c : r.modes) {
    ContinuumMode m;
    m.name = c.name;
    m.converged = c.converged;
    m.message = c.message;
    m.T_floor = c.T_floor;
    if (m.converged) {  // an unconverged mode is kept for the report's table, without profiles
      const std::vector<double> zero(c.z.size(), 0.0);
      m.phi = {c.z, c.phi, zero};
      m.T = {c.z, c.T, zero};
    }
    sd.continuum.push_back(m);
  }
}

namespace {

// A fit's value with its error, the fit's dof and its Birge ratio (analysis::birge_ratio).
Value fit_value(double v, double err, const core::FitLine& l) {
  return {v, err, static_cast<double>(l.dof), analysis::birge_ratio(l.chi2_dof)};
}

}  // namespace

Fit fit_of(const core::FitRecord& r) {
  Fit f;
  f.n_diameters = static_cast<std::int64_t>(r.d.size());
  f.power_laws_ok = r.power_laws_ok;
  f.power_laws_why = r.power_laws_why;
  f.C_half = fit_value(r.half.C, r.half.C_err, r.half);
  f.C = fit_value(r.free.C, r.free.C_err, r.free);
  f.beta = fit_value(r.free.beta, r.free.beta_err, r.free);
  const double n = static_cast<double>(r.d.size());
  f.omega_mean = {r.omega_mean.value, r.omega_mean.err, n - 1,
                  analysis::birge_ratio(r.omega_mean_chi2_dof)};
  f.joint_omega_mean = {r.joint_omega_mean.value, r.joint_omega_mean.err,
                        r.joint_omega_mean_err_dof,
                        analysis::birge_ratio(r.joint_omega_mean_chi2_dof)};
  f.omega_amp = fit_value(r.omega.C, r.omega.C_err, r.omega);
  f.omega_slope = fit_value(r.omega.beta, r.omega.beta_err, r.omega);
  f.omega_ok = r.omega_ok;
  f.omega_why = r.omega_why;
  f.gamma_ok = r.gamma_ok;
  f.gamma_why = r.gamma_why;
  f.gamma_amp = fit_value(r.damping.C, r.damping.C_err, r.damping);
  f.gamma_slope = fit_value(r.damping.beta, r.damping.beta_err, r.damping);
  f.chi2_dof_half = r.half.chi2_dof;  // NaN when dof = 0
  f.chi2_dof = r.free.chi2_dof;
  f.omega_slope_chi2_dof = r.omega.chi2_dof;
  f.small_d.ok = r.small_d_ok;
  f.small_d.why = r.small_d_why;
  f.small_d.d = r.small_d_diameters;
  f.small_d.max = r.small_d_max;
  f.small_d.C = r.small_d.C;
  f.small_d.beta = fit_value(r.small_d.beta, r.small_d.beta_err, r.small_d);
  f.small_d.err_dof = r.small_d.beta_err_dof;  // NaN in a FIT.h5 that does not record it
  return f;
}

void add_halves(const HalvesInput& h, Sd& sd) {
  // each half holds half of every seed's blocks
  const int blocks = h.blocks / 2;
  const auto half = [&](const core::Quantity& a, const core::Quantity& b, const core::Quantity& c,
                        HalfTotals& out) {
    out.present = true;
    out.first = value_of(a, h.n_seeds, blocks);
    out.second = value_of(b, h.n_seeds, blocks);
    if (h.has_change) out.change = value_of(c, h.n_seeds, blocks);
  };
  half(h.I_d_first, h.I_d_second, h.I_d_change, sd.I_d_halves);
  half(h.T_tot_first, h.T_tot_second, h.T_tot_change, sd.T_tot_halves);
  // coarsegrain records the degrees of freedom of each change's error (paired by seed, or
  // Welch-Satterthwaite over the blocks): they replace the rule of thumb above.
  if (h.has_change && h.I_d_change_dof > 0) sd.I_d_halves.change.dof = h.I_d_change_dof;
  if (h.has_change && h.T_tot_change_dof > 0) sd.T_tot_halves.change.dof = h.T_tot_change_dof;
}

void add_frequency_theory(const FrequencyTheoryInput& t, Sd& sd) {
  sd.theory.sqrt_g_rho_over_m = value_of(t.sqrt_g_rho_over_m, t.dof);
  sd.theory.spring = value_of(t.spring, t.dof);
  sd.theory.split = t.split;
}

void add_joint_omega(const core::ValueErr& omega_0, double dof, Sd& sd) {
  sd.omega_0_joint = value_of(omega_0, dof);
}

}  // namespace claims
