// REPORT.md, generated from the study's files: every number below comes from the inputs or
// from the claims library (claims/: the criteria of docs/CLAIMS.md); nothing is typed by hand.
#pragma once
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "claims/claims.h"
#include "claims/family.h"
#include "claims/own_tests.h"
#include "claims/steadiness.h"
#include "io/code_version.h"
#include "render/figures.h"
#include "render/study.h"

namespace render {

// A markdown table.
class Table {
 public:
  explicit Table(std::vector<std::string> head) : head_(std::move(head)) {}
  void row(std::vector<std::string> r) { rows_.push_back(std::move(r)); }
  std::string str() const {
    std::string s = line(head_);
    s += "|";
    for (std::size_t i = 0; i < head_.size(); ++i) s += "---|";
    s += "\n";
    for (const auto& r : rows_) s += line(r);
    return s + "\n";
  }

 private:
  static std::string line(const std::vector<std::string>& r) {
    std::string s = "|";
    for (const auto& c : r) {
      s += " ";
      for (char ch : c) s += ch == '|' ? std::string("\\|") : std::string(1, ch);
      s += " |";
    }
    return s + "\n";
  }
  std::vector<std::string> head_;
  std::vector<std::vector<std::string>> rows_;
};

inline std::string image(const std::string& name, const std::string& alt) {
  return "![" + alt + "](figures/" + name + ".png)\n\n(vector version: [figures/" + name +
         ".svg](figures/" + name + ".svg))\n\n";
}

inline std::string data_files(const Figure& f) {
  std::string s = "Data: ";
  for (std::size_t i = 0; i < f.csvs.size(); ++i)
    s += (i ? ", " : "") + std::string("[figures/") + f.csvs[i] + "](figures/" + f.csvs[i] + ")";
  return s + "; script: `stages/render/gnuplot/" + f.script + "`.\n\n";
}

inline std::string verdicts_for(const std::vector<Claim>& claims, const std::string& id,
                                const std::string& family = "") {
  std::string s;
  for (const auto& c : claims)
    if (c.id == id && (family.empty() || c.family == family))
      s += (s.empty() ? "" : "; ") + (c.family.empty() ? "" : family_label(c.family) + ": ") +
           "**" + verdict_name(c.verdict) + "**";
  return s;
}

// ---- sections --------------------------------------------------------------------------------

inline std::string section_fig1(const Study& s, const Figure* f) {
  std::string o = "## Fig. 1: side views of the Leidenfrost state\n\n";
  if (!f) return o + "The study has no fig1 runs (no `fig1` in its manifests): no Fig. 1.\n\n";
  o += image("fig1", "Fig. 1") + data_files(*f);
  o += "Side views (x-z) of the last snapshot of each fig1 run, every sphere a circle of radius "
       "d/2 at equal axis scales, coloured by speed; drawn are the spheres of the front slice "
       "y < 3 d, back to front (those behind are hidden; the CSV holds every particle). As in "
       "the paper, the base of these runs is not scaled with d.\n\n";
  Table t({"d [d_1]", "N", "l [d_1]", "t [sqrt(d_1/g)]", "max z [d_1]", "mean speed [sqrt(g d_1)]",
           "file"});
  for (const auto& r : s.fig1) {
    double zmax = 0, v = 0;
    for (std::size_t i = 0; i < r.z.size(); ++i) {
      zmax = std::max(zmax, r.z[i]);
      v += r.speed[i];
    }
    t.row({fmt(r.d), std::to_string(r.N), fmt(r.l), fmt(r.time), fmt(zmax),
           fmt(v / static_cast<double>(r.z.size())), "`" + r.file + "`"});
  }
  return o + t.str();
}

inline std::string section_fig2(const Study& s, const Figure& f, const std::vector<Claim>& claims) {
  std::string o = "## Fig. 2: packing fraction and velocity-fluctuation profiles\n\n";
  o += image("fig2", "Fig. 2") + data_files(f);
  o += "<phi(z)>_t and <T*(z)>_t of every S_d; bands are one standard error (the larger of the "
       "seed-to-seed and the blocked-jackknife error, coarsegrain). Profiles converge: " +
       verdicts_for(claims, "profiles_converge") + ".\n\n";
  Table t({"family", "d [d_1]", "N", "N/l^2 [d_1^-2]", "max phi", "z at max phi [d_1]",
           "max T* [g d_1]", "z at max T* [d_1]", "N from phi / N"});
  for (const auto& fam : s.families)
    for (const auto& sd : fam.sds) {
      const auto ip = static_cast<std::size_t>(std::max_element(sd.phi.y.begin(), sd.phi.y.end()) -
                                               sd.phi.y.begin());
      const auto it =
          static_cast<std::size_t>(std::max_element(sd.T.y.begin(), sd.T.y.end()) - sd.T.y.begin());
      t.row({family_label(fam.name), fmt(sd.d), std::to_string(sd.N), fmt(sd.n_per_area()),
             pm(sd.phi.y[ip], sd.phi.err[ip]), fmt(sd.phi.z[ip]), pm(sd.T.y[it], sd.T.err[it]),
             fmt(sd.T.z[it]), fmt(sd.N_recovered.v / static_cast<double>(sd.N), 6)});
    }
  return o + t.str();
}

// The floor's restitution of each family (claims::floor_restitution).
inline std::string floor_restitutions(const Study& s) {
  std::string o;
  for (const auto& fam : s.families)
    o += (o.empty() ? "" : "; ") + family_label(fam.name) + ": " + floor_restitution(fam);
  return o;
}

inline std::string section_fig3(const Study& s, const Figure& f, const std::vector<Claim>& claims) {
  std::string o = "## Fig. 3: dissipation, temperature and their ratio\n\n";
  o += image("fig3", "Fig. 3") + data_files(f);
  o += "(a) I_d/d, the energy lost in pair collisions per unit time and base area divided by d; "
       "(b) T*_tot; (c) I_d/(d T*_tot); error bars are one standard error. I_d/d variation: " +
       verdicts_for(claims, "I_d_over_d_variation") +
       ". Energy closure (a pipeline check): " + verdicts_for(claims, "energy_closure") +
       ". The floor's restitution: " + floor_restitutions(s) + ".\n\n";
  Table t({"family", "d [d_1]", "I_d/d [m_1 g^(3/2) d_1^(-3/2)]", "J_in/d", "T*_tot [g d_1]",
           "I_d/(d T*_tot)", "|J_in - I_d|/I_d"});
  for (const auto& fam : s.families)
    for (const auto& sd : fam.sds)
      t.row({family_label(fam.name), fmt(sd.d), pm(sd.I_d_over_d.v, sd.I_d_over_d.err),
             pm(sd.J_in.v / sd.d, sd.J_in.err / sd.d), pm(sd.T_tot.v, sd.T_tot.err),
             pm(sd.I_d_over_dT.v, sd.I_d_over_dT.err), pm(sd.closure.v, sd.closure.err, 3)});
  return o + t.str();
}

inline std::string section_fig4(const Study& s, const Figure& f, const std::vector<Claim>& claims) {
  std::string o = "## Fig. 4: amplitude and frequency of the low-frequency oscillations\n\n";
  o += image("fig4", "Fig. 4") + data_files(f);
  o += "(a) a_0 = sigma(z_cm) vs d, log-log, with the one-parameter fit a_0 = C d^(1/2) "
       "(gray) and the free fits a_0 = C d^beta over every d (dashed) and over d <= " +
       (s.families.empty() ? std::string("?") : fmt(s.families.front().fit.small_d.max)) +
       ", the fit the claim tests (dotted); (b) omega_0 of the oscillator model (a damped "
       "harmonic oscillator driven by noise, with a slow background, fitted to each run's "
       "z_cm spectrum) vs d with the weighted mean (dashed); (c) its damping rate gamma with "
       "the fit gamma = C d^slope (dashed): a damping that shrinks with d would make the mode "
       "sharper as d -> 0, one that stays put says the mode itself is macroscopic. "
       "a_0 ~ d^(1/2): " +
       verdicts_for(claims, "a0_sqrt_d") +
       "; omega_0 constant: " + verdicts_for(claims, "omega0_constant") +
       ". The last column is the steadiness check (z_cm mean of the window's last quarter minus "
       "its first quarter's, in units of a_0, mean over seeds): " +
       verdicts_for(claims, "steady_state") + ".\n\n";
  Table t({"family", "d [d_1]", "a_0 [d_1]", "s_osc [d_1]", "s_slow [d_1]", "omega_0 [sqrt(g/d_1)]",
           "gamma [sqrt(g/d_1)]", "Q = omega_0/gamma", "omega_peak (Welch) [sqrt(g/d_1)]",
           "fits converged / seeds", "z_cm drift [a_0]"});
  for (const auto& fam : s.families)
    for (const auto& sd : fam.sds)
      t.row({family_label(fam.name), fmt(sd.d), pm(sd.a_0.v, sd.a_0.err),
             pm(sd.s_osc.v, sd.s_osc.err), pm(sd.s_slow.v, sd.s_slow.err),
             pm(sd.omega_0.v, sd.omega_0.err), pm(sd.gamma.v, sd.gamma.err, 3),
             pm(sd.Q.v, sd.Q.err, 3), pm(sd.omega_peak.v, sd.omega_peak.err),
             std::to_string(sd.fits_converged) + " / " + std::to_string(sd.lfo_seeds),
             pm(sd.drift.v, sd.drift.err, 3)});
  o += t.str();
  Table ft({"family", "C (a_0 = C d^1/2)", "chi2/dof", "beta, all d", "chi2/dof", "beta, small d",
            "chi2/dof", "mean omega_0 (per-seed fits)", "chi2/dof", "mean omega_0 (joint fits)",
            "chi2/dof", "omega_0 slope", "chi2/dof", "gamma slope", "chi2/dof"});
  // chi2/dof of a fit from its Birge ratio when it exceeds 1 ("<= 1" otherwise).
  const auto chi2 = [](const Value& v) {
    return v.err_scale > 1 ? fmt(v.err_scale * v.err_scale, 3) : std::string("<= 1");
  };
  for (const auto& fam : s.families) {
    const auto& sf = small_d_fit(fam);
    ft.row({family_label(fam.name), pm(fam.fit.C_half.v, fam.fit.C_half.err),
            fmt(fam.fit.chi2_dof_half, 3), pm(fam.fit.beta.v, fam.fit.beta.err, 3),
            fmt(fam.fit.chi2_dof, 3),
            sf.ok ? pm(sf.beta.v, sf.beta.err, 3) + " (d <= " + fmt(sf.max) + ")"
                  : "n/a (" + sf.why + ")",
            sf.ok ? chi2(sf.beta) : "n/a",
            fam.fit.omega_ok ? pm(fam.fit.omega_mean.v, fam.fit.omega_mean.err)
                             : "n/a (" + fam.fit.omega_why + ")",
            fam.fit.omega_ok ? chi2(fam.fit.omega_mean) : "n/a",
            std::isfinite(fam.fit.joint_omega_mean.v)
                ? pm(fam.fit.joint_omega_mean.v, fam.fit.joint_omega_mean.err)
                : "n/a",
            std::isfinite(fam.fit.joint_omega_mean.v) ? chi2(fam.fit.joint_omega_mean) : "n/a",
            fam.fit.omega_ok ? pm(fam.fit.omega_slope.v, fam.fit.omega_slope.err, 3) : "n/a",
            fam.fit.omega_ok ? fmt(fam.fit.omega_slope_chi2_dof, 3) : "n/a",
            fam.fit.gamma_ok ? pm(fam.fit.gamma_slope.v, fam.fit.gamma_slope.err, 3)
                             : "n/a (" + fam.fit.gamma_why + ")",
            fam.fit.gamma_ok ? chi2(fam.fit.gamma_slope) : "n/a"});
  }
  o += "Fits (weighted least squares in log space; every error includes the fit's Birge ratio "
       "max(1, sqrt(chi2/dof)); chi2/dof n/a when no degree of freedom is left):\n\n" +
       ft.str();
  for (const auto& fam : s.families)
    if (!fam.fit.power_laws_ok)
      o += family_label(fam.name) + ": no fits against d (" + fam.fit.power_laws_why + ").\n\n";
  return o;
}

inline std::string section_fig5(const Study& s, const Figure& f, const std::vector<Claim>& claims) {
  std::string o = "## Fig. 5 (beyond the paper): z_cm spectra and peak quality\n\n";
  o += image("fig5", "Fig. 5") + data_files(f);
  o += "Seed-averaged Welch power spectral density of z_cm - <z_cm> per S_d (one panel per "
       "family) and the quality factor Q = omega_0/gamma of the oscillator model vs d (the "
       "table also gives the Welch peak's omega_peak/FWHM). The paper says the peaks steepen as "
       "d -> 0 without showing it: " +
       verdicts_for(claims, "lfo_peaks_sharpen") + ".\n\n";
  Table t({"family", "d [d_1]", "Q = omega_0/gamma", "omega_peak (Welch)", "FWHM [sqrt(g/d_1)]",
           "Q_peak = omega_peak/FWHM", "Q of the mean spectrum", "peaks resolved / seeds"});
  for (const auto& fam : s.families)
    for (const auto& sd : fam.sds)
      t.row({family_label(fam.name), fmt(sd.d), pm(sd.Q.v, sd.Q.err),
             pm(sd.omega_peak.v, sd.omega_peak.err), pm(sd.fwhm.v, sd.fwhm.err),
             pm(sd.Q_peak.v, sd.Q_peak.err), fmt(sd.Q_mean_spectrum),
             std::to_string(sd.peaks_resolved) + " / " + std::to_string(sd.lfo_seeds)});
  return o + t.str();
}

inline std::string section_fig6(const Study& s, const Figure& f, const std::vector<Claim>& claims) {
  std::string o = "## Fig. 6 (beyond the paper): convergence of the profiles\n\n";
  o += image("fig6", "Fig. 6") + data_files(f);
  o += "Relative L2 distance ||X_d - X_ref||_2 / ||X_ref||_2 of each S_d's profile X = <phi(z)> "
       "and X = <T*(z)> from the smallest d's (X_ref), on the reference's slabs (T* only where "
       "both phi >= " +
       fmt(kPhiMinForT) +
       "). The profiles' own errors alone would give the noise floor sqrt(sum err^2) / "
       "||X_ref||_2; the distance plotted and tested is the measured one with the noise floor "
       "removed in quadrature (0 when within it), with a rough error (slabs are correlated). "
       "Converge: " +
       verdicts_for(claims, "profiles_converge") +
       "; quasi-elastic faster: " + verdicts_for(claims, "quasi_elastic_converges_faster") +
       ".\n\n";
  Table t({"family", "d [d_1]", "reference d", "L2 distance phi", "measured", "noise floor",
           "max distance phi", "L2 distance T*", "measured", "noise floor", "max distance T*"});
  for (const auto& fam : s.families)
    for (const auto& x : convergence(fam))
      t.row({family_label(fam.name), fmt(x.d), fmt(fam.sds.back().d), pm(x.phi.l2, x.phi.l2_err, 3),
             fmt(x.phi.l2_raw, 3), fmt(x.phi.noise, 3), fmt(x.phi.max, 3),
             pm(x.T.l2, x.T.l2_err, 3), fmt(x.T.l2_raw, 3), fmt(x.T.noise, 3), fmt(x.T.max, 3)});
  o += t.str();
  o += "The distances the convergence claims test (version 4): between neighbouring S_d, each on "
       "the smaller d's slabs, noise floor removed as above; their rate p of D ~ d^p over d <= " +
       fmt(kCurrent.converge_d) +
       " is in the claims table (the distance from the smallest d above shrinks towards the "
       "last member of any sequence, so it is drawn, not tested).\n\n";
  Table n({"family", "pair d", "L2 distance phi", "measured", "noise floor", "L2 distance T*",
           "measured", "noise floor"});
  for (const auto& fam : s.families)
    for (const auto& x : neighbour_distances(fam))
      n.row({family_label(fam.name), fmt(x.d_hi) + " -> " + fmt(x.d_lo),
             pm(x.phi.l2, x.phi.l2_err, 3), fmt(x.phi.l2_raw, 3), fmt(x.phi.noise, 3),
             pm(x.T.l2, x.T.l2_err, 3), fmt(x.T.l2_raw, 3), fmt(x.T.noise, 3)});
  return o + n.str();
}

inline std::string section_continuum(const Study& s, const std::vector<Claim>& claims) {
  bool any = false;
  for (const auto& f : s.families)
    for (const auto& sd : f.sds) any = any || !sd.continuum.empty();
  if (!any) return "";
  std::string o = "## The continuum limit (beyond the paper)\n\n";
  o += "Each S_d's profiles against the steady solution of the 1D hydrodynamic equations for "
       "that S_d (`build/bin/continuum`, docs/CONTINUUM.md: Revised Enskog closures; at the floor "
       "either the floor temperature measured in the simulation or the vibrating-wall energy "
       "input). Fig. 2 draws the solutions of each family's smallest d in black. Distances as in "
       "Fig. 6 (relative L2, noise floor removed; T* only where both phi >= " +
       fmt(kPhiMinForT) + "). Approach as d -> 0: " + verdicts_for(claims, "approaches_continuum") +
       ".\n\n";
  Table t({"family", "d [d_1]", "floor mode", "converged", "T_floor [g d_1]", "L2 distance phi",
           "measured", "L2 distance T*", "measured"});
  for (const auto& fam : s.families) {
    for (const auto& sd : fam.sds)
      for (const auto& m : sd.continuum)
        if (!m.converged)
          t.row({family_label(fam.name), fmt(sd.d), m.name, "no: " + m.message, fmt(m.T_floor, 3),
                 "", "", "", ""});
    for (const auto& x : continuum_distances(fam))
      t.row({family_label(fam.name), fmt(x.d), x.mode, "yes", fmt(x.T_floor, 3),
             pm(x.phi.l2, x.phi.l2_err, 3), fmt(x.phi.l2_raw, 3), pm(x.T.l2, x.T.l2_err, 3),
             fmt(x.T.l2_raw, 3)});
  }
  return o + t.str();
}

// The verdicts of a claim under the current version and, beside, under each earlier one (the
// newest first): the claims table's and the checks table's last columns.
inline std::vector<std::string> version_columns(const std::vector<Claim>& claims) {
  std::vector<std::string> head;
  const std::size_t earlier = claims.empty() ? 0 : claims.front().earlier.size();
  for (std::size_t v = earlier; v-- > 0;) head.push_back("version " + std::to_string(v + 1));
  return head;
}
inline void add_earlier(std::vector<std::string>& row, const Claim& c) {
  for (std::size_t v = c.earlier.size(); v-- > 0;)
    row.push_back(verdict_name(c.earlier[v].verdict));
}

// What the current criteria count as checks of the pipeline, not claims of the paper (true by
// construction or by bookkeeping: docs/CLAIMS.md, version 4), with what the earlier versions,
// which counted them as claims, said.
inline std::string section_checks(const std::vector<Claim>& claims) {
  std::string o = "### Pipeline checks\n\n";
  o += "True by construction (the S_d scaling fixes N/l^2 = N_1 / (25 d^3)) or by bookkeeping "
       "(the energy balance of a steady run): they test the pipeline, not the paper, and are "
       "not counted among its claims. A check passes, fails or cannot tell by the criterion "
       "shown; the verdicts of the earlier versions, which counted them as claims, beside.\n\n";
  std::vector<std::string> head = {"check (paper's words)", "family", "criterion", "measured",
                                   "result"};
  for (auto& h : version_columns(claims)) head.push_back(h);
  Table t(head);
  int n = 0;
  for (const auto& c : claims) {
    if (!c.check) continue;
    std::vector<std::string> row = {c.sentence, c.family.empty() ? "both" : family_label(c.family),
                                    c.criterion, c.measured,
                                    c.verdict == Verdict::supported       ? "passes"
                                    : c.verdict == Verdict::not_supported ? "fails"
                                                                          : "cannot tell"};
    add_earlier(row, c);
    t.row(row);
    ++n;
  }
  return n == 0 ? "" : o + t.str();
}

inline std::string section_claims(const std::vector<Claim>& claims) {
  std::string o = "## The paper's claims\n\n";
  o += "Each criterion was fixed before the data were seen: docs/CLAIMS.md, version " +
       std::to_string(kCurrentVersion) +
       " (constants in `stages/lib/claims/criteria.h`). A deviation counts when it exceeds "
       "t95(nu) standard errors, the 95 % point of Student's t for the nu degrees of freedom of "
       "the error (seeds - 1, blocks - 1; a fit's error, which includes its Birge ratio max(1, "
       "sqrt(chi2/dof)), has the points' Welch-Satterthwaite degrees of freedom while chi2/dof "
       "<= 1 and n - p once the scatter sets it). A claim that something is steady, constant or "
       "within a band is supported when its whole t95 interval lies inside the band, not "
       "supported only when the whole interval lies outside it, and inconclusive otherwise (two "
       "one-sided tests); a range or sign claim the same way. Convergence is judged by the rate "
       "at which the distances between neighbouring S_d shrink; omega_0 by a band on every S_d; "
       "I_d/d's deviation by its rms over d; the continuum comparison as a measured plateau. "
       "Statements true by construction or by bookkeeping are pipeline checks, in their own "
       "table below. The last columns are the verdicts of the same numbers under the earlier "
       "criteria (version 3: t95(n - p) for every fit, not supported whenever a deviation is "
       "significant, distances from the smallest d, the slope of omega_0, (max - min)/mean of "
       "I_d/d; version 2: as version 3 but a steady, constant or consistent claim passes "
       "whenever its deviation is not significant, the oscillator claims need every fit to "
       "converge; version 1: 2 standard errors, end points, small d = d <= 1, the Welch "
       "peak).\n\n";
  std::vector<std::string> head = {"#",     "claim (paper)", "family", "statistic and threshold",
                                   "range", "measured",      "verdict"};
  for (auto& h : version_columns(claims)) head.push_back(h);
  Table t(head);
  int i = 0;
  for (const auto& c : claims) {
    if (c.check) continue;
    std::vector<std::string> row = {std::to_string(++i),
                                    c.sentence,
                                    c.family.empty() ? "both" : family_label(c.family),
                                    c.criterion,
                                    c.range,
                                    c.measured,
                                    std::string("**") + verdict_name(c.verdict) + "**"};
    add_earlier(row, c);
    t.row(row);
  }
  return o + t.str() + section_checks(claims);
}

inline std::string section_summary(const std::vector<Claim>& all) {
  std::vector<Claim> claims;  // the paper's claims, without the pipeline checks
  int checks = 0, passed = 0;
  for (const auto& c : all) {
    if (!c.check) claims.push_back(c);
    checks += c.check, passed += c.check && c.verdict == Verdict::supported;
  }
  std::map<Verdict, std::vector<std::string>> by;
  for (const auto& c : claims)
    by[c.verdict].push_back(c.title +
                            (c.family.empty() ? "" : " (" + family_label(c.family) + ")"));
  std::string o = "## Summary\n\n";
  o += std::to_string(claims.size()) +
       " claims tested: " + std::to_string(by[Verdict::supported].size()) + " supported, " +
       std::to_string(by[Verdict::not_supported].size()) + " not supported, " +
       std::to_string(by[Verdict::inconclusive].size()) +
       " inconclusive (criteria in the table "
       "of claims below)" +
       (checks ? "; " + std::to_string(passed) + " of " + std::to_string(checks) +
                     " pipeline checks pass (listed apart)"
               : std::string()) +
       ".\n\n";
  const auto list = [&](Verdict v, const char* head) {
    o += head;
    if (by[v].empty())
      o += " none.\n";
    else {
      o += "\n";
      for (const auto& t : by[v]) o += "- " + t + "\n";
    }
    o += "\n";
  };
  list(Verdict::supported, "Where our figures agree with the paper:");
  list(Verdict::not_supported, "Where they do not:");
  list(Verdict::inconclusive, "Where our data cannot decide:");
  return o;
}

inline std::string section_provenance(const Study& s) {
  std::string o = "## Provenance\n\n";
  std::set<std::string> versions, stage_versions;
  for (const auto& f : s.families)
    for (const auto& sd : f.sds) {
      for (const auto& r : sd.runs) versions.insert(r.code_version);
      stage_versions.insert(sd.fields_version);
      stage_versions.insert(sd.lfo_version);
    }
  for (const auto& r : s.fig1) versions.insert(r.code_version);
  const auto join = [](const std::set<std::string>& v) {
    std::string x;
    for (const auto& e : v) x += (x.empty() ? "`" : ", `") + e + "`";
    return x;
  };
  o += "- Code version of the simulations (RUN.h5): " + join(versions) +
       (versions.size() > 1 ? " (mixed versions!)" : "") + "\n";
  o += "- Code version of coarsegrain and lfo outputs: " + join(stage_versions) + "\n";
  o += std::string("- Code version of render: `") + io::code_version() + "`\n";
  o += "- Study folder: `" + s.dir + "`\n";
  if (s.params_file.empty()) {
    o += "- Params file: not given (--params)\n\n";
  } else {
    o += "- Params file: `" + s.params_file + "`:\n\n```json\n" + s.params_text +
         (s.params_text.empty() || s.params_text.back() == '\n' ? "" : "\n") + "```\n\n";
  }
  Table t({"family", "d [d_1]", "seed", "N", "events", "pair collisions", "floor collisions",
           "t_end [sqrt(d_1/g)]", "wall [s]", "events/s", "energy balance rel. err"});
  double wall = 0;
  std::int64_t events = 0;
  for (const auto& f : s.families)
    for (const auto& sd : f.sds)
      for (const auto& r : sd.runs) {
        const std::int64_t n = r.event_total();
        t.row({family_label(f.name), fmt(sd.d), std::to_string(r.seed), std::to_string(r.N),
               std::to_string(n), std::to_string(r.event_count("pair")),
               std::to_string(r.event_count("floor")), fmt(r.t_end), fmt(r.wall_s),
               fmt(r.wall_s > 0 ? static_cast<double>(n) / r.wall_s : 0, 3),
               fmt(r.energy_balance_rel_err, 2)});
        wall += r.wall_s;
        events += n;
      }
  o += "Runs (from the attributes of each RUN.h5):\n\n" + t.str();
  o += "Simulation total: " + std::to_string(events) + " events in " + fmt(wall) +
       " s of run wall time (RUN.h5 wall_s, summed over runs).\n\n";
  if (!s.has_timing) return o + "No timing.log in the study folder: no stage timings.\n\n";
  std::map<std::string, std::pair<int, double>> per;
  double total = 0;
  for (const auto& e : s.timing) {
    per[e.stage].first += 1;
    per[e.stage].second += e.seconds;
    total += e.seconds;
  }
  Table tt({"stage", "runs", "wall time [s]"});
  for (const auto& [stage, v] : per) tt.row({stage, std::to_string(v.first), fmt(v.second)});
  tt.row({"total", std::to_string(s.timing.size()), fmt(total)});
  o += "Wall time per stage (timing.log; stages that ran in parallel under make -j2 overlap, "
       "so the total is summed time, not elapsed time):\n\n" +
       tt.str();
  if (s.timing_bad_lines > 0)
    o += std::to_string(s.timing_bad_lines) +
         " line(s) of timing.log were not of the form "
         "\"<stage> <target> <seconds>\" and were skipped.\n\n";
  return o;
}

// The window of a run as scale chose it (RUN.json provenance.window): its source and, under a
// relaxation rule, tau(d). {"", NaN} for runs made before scale recorded it.
inline std::pair<std::string, double> run_window(const core::RunRecord& r) {
  const auto j = nlohmann::json::parse(r.run_json, nullptr, false);
  if (j.is_discarded() || !j.contains("provenance") || !j["provenance"].contains("window"))
    return {"", std::numeric_limits<double>::quiet_NaN()};
  const auto& w = j["provenance"]["window"];
  return {w.value("source", ""), w.value("tau", std::numeric_limits<double>::quiet_NaN())};
}

// Each S_d's steadiness, judged alone by the current criterion of the steady_state claim (the
// mean drift over seeds, in a_0, inside the band kDriftBound and the halves' changes of I_d and
// T*_tot inside kHalvesBound, at t95; claims/steadiness.h), with version 3's verdict, beside its
// window and, where a relaxation rule chose it, tau(d) and t_eq / tau.
inline std::string section_steadiness(const Study& s) {
  std::string o = "## Steadiness of each S_d\n\n";
  o += "The drift is the mean z_cm of the window's last quarter minus its first quarter's, in a_0, "
       "averaged over seeds (lfo); the halves are the relative changes (X_2 - X_1) / mean of "
       "X = I_d and X = T*_tot between the first and the second half of the window "
       "(coarsegrain). An S_d is steady (supported) when the t95 intervals of the drift lie "
       "inside +-" +
       fmt(kDriftBound) + " a_0 and of both halves' changes inside +-" + fmt(100 * kHalvesBound) +
       " %, not steady (not supported) when one lies wholly outside its band, inconclusive "
       "otherwise (docs/CLAIMS.md, version 4, steady_state; version 3, the drift alone with "
       "not supported whenever |drift| > t95 err, beside). Window: `relaxation` "
       "(t_eq and t_meas from the family's law tau(d) = tau_d / d, report/relaxation/), "
       "`windows_by_d` (a window cut for the budget: it says what the claims lose), `fixed` (the "
       "study's windows). Why not: what keeps an S_d from steady, from the same numbers: a cut "
       "window, a significant drift, or too few seeds for the band (the seeds that would bring "
       "t95 err inside it at the measured scatter, err sqrt(seeds); none when |drift| is too near "
       "the band for up to 64 seeds).\n\n";
  Table t({"family", "d [d_1]", "seeds", "t_eq", "t_meas", "window", "tau(d)", "t_eq / tau",
           "drift [a_0]", "|drift| + t95 err", "I_d halves", "T*_tot halves", "steady", "version 3",
           "why not"});
  for (const auto& fam : s.families)
    for (const auto& sd : fam.sds) {
      if (sd.runs.empty()) continue;
      const auto& r = sd.runs.front();
      const auto [source, tau] = run_window(r);
      const SdSteadiness st = sd_steadiness(sd);
      std::string why =
          steadiness_reason(st.drift.verdict, sd.drift, static_cast<int>(sd.runs.size()),
                            source == "windows_by_d", r.t_eq / tau);
      if (const auto h = halves_reason(st); !h.empty()) why += (why.empty() ? "" : "; ") + h;
      t.row({family_label(fam.name), fmt(sd.d), std::to_string(sd.runs.size()), fmt(r.t_eq),
             fmt(r.t_meas), source.empty() ? "-" : source, std::isfinite(tau) ? fmt(tau, 3) : "-",
             std::isfinite(tau) ? fmt(r.t_eq / tau, 3) : "-", pm(sd.drift.v, sd.drift.err, 3),
             fmt(st.upper, 3), st.I_d.text, st.T_tot.text,
             verdict_name(st.verdict),  // not bold: bold verdicts mark the claims table's rows
             verdict_name(sd_steadiness(sd, kCriteriaV3).verdict), why});
    }
  return o + t.str();
}

// A table of our own tests: the current verdict and, where the test existed then, version 3's.
inline std::string own_tests_table(const std::vector<OwnTest>& tests) {
  Table t({"family", "d", "question", "criterion", "measured", "verdict", "version 3"});
  for (const auto& x : tests)
    t.row({family_label(x.family), x.diameters, x.question, x.criterion, x.measured,
           verdict_name(x.verdict), x.v3 ? verdict_name(*x.v3) : "-"});
  return t.str();
}

// Beyond the paper: the questions it leaves open, asked of each family's three smallest d.
inline std::string section_smallest_d(const Study& s) {
  std::string o = "## The three smallest diameters (beyond the paper)\n\n";
  o += "Does a_0 ~ d^1/2 hold over the three smallest d, does omega_0 settle, does the "
       "dissipative downturn of T*_tot and I_d/d continue? Each test compares neighbouring S_d "
       "with the seeds' errors (oscillator means over converged fits for a_0 and omega_0), at "
       "t95 of the Welch-Satterthwaite degrees of freedom of the two; intervals in brackets are "
       "the t95 intervals. Criteria: docs/CLAIMS.md, \"Tests of our own\", fixed before the "
       "extended study's d = 1/32 runs had finished; version 4 judges their bands by two "
       "one-sided tests (not supported only when the interval lies wholly outside), version 3's "
       "verdict beside.\n\n";
  return o + own_tests_table(smallest_d_tests(s.families));
}

// Beyond the paper: omega_0 against its theory from the measured phi(z).
inline std::string section_theory(const Study& s) {
  std::string o = "## The frequency's theory (beyond the paper)\n\n";
  o += "The paper's omega_0^t = g rho_g / m_s (rho_g the gas density, m_s the bed's mass per "
       "unit base area) is an angular frequency squared; its square root, and a dense-gas "
       "spring (the gas layer's stiffness from its equation of state carrying the bed), are "
       "computed per S_d from the measured phi(z) (coarsegrain, FIELDS.h5) and drawn in Fig. "
       "4(b). Each is tested against omega_0 on every S_d of the paper's range: "
       "ln(omega_0 / omega_t) within +-" +
       fmt(kTheoryBound, 3) +
       ", the band of a roughly constant omega_0 (docs/CLAIMS.md, \"Tests of our own\", "
       "written before any run was judged by it).\n\n";
  return o + own_tests_table(frequency_theory_tests(s.families));
}

inline std::string report_markdown(const Study& s, const std::vector<Figure>& figs,
                                   const std::vector<Claim>& claims) {
  const auto find = [&](const std::string& n) -> const Figure* {
    for (const auto& f : figs)
      if (f.name == n) return &f;
    return nullptr;
  };
  std::string fams;
  for (const auto& f : s.families) fams += (fams.empty() ? "" : ", ") + family_label(f.name);
  std::string o =
      "# Macroscopically identical granular systems: report of the `" + s.name + "` study\n\n";
  o +=
      "Generated by `build/bin/render` from the files of the pipeline (no number here is typed "
      "by hand). Families: " +
      fams +
      ". Units: lengths d_1, time sqrt(d_1/g), energies m_1 g d_1 (docs/PHYSICS.md section 1).\n\n";
  o += section_summary(claims);
  o += section_fig1(s, find("fig1"));
  o += section_fig2(s, *find("fig2"), claims);
  o += section_fig3(s, *find("fig3"), claims);
  o += section_fig4(s, *find("fig4"), claims);
  o += section_fig5(s, *find("fig5"), claims);
  if (const Figure* f6 = find("fig6"))
    o += section_fig6(s, *f6, claims);
  else
    o += "## Fig. 6 (beyond the paper): convergence of the profiles\n\nNot drawn: every family "
         "has one diameter, and the convergence compares a family's diameters.\n\n";
  o += section_continuum(s, claims);
  o += section_steadiness(s);
  o += section_smallest_d(s);
  o += section_theory(s);
  o += section_claims(claims);
  o += section_provenance(s);
  return o;
}

}  // namespace render
