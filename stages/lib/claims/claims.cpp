#include "claims/claims.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "analysis/statistics.h"
#include "claims/family.h"
#include "claims/series.h"
#include "claims/steadiness.h"
#include "claims/text.h"
#include "claims/v4.h"

namespace claims {

namespace {

// A version-2 claim about the oscillator is inconclusive when the fit of some run did not
// converge.
void require_converged_fits(Claim& c, const Family& f) {
  if (const auto u = converged_counts(f); !u.empty()) {
    c.measured += "; oscillator fits not converged (converged / seeds): " + u;
    c.verdict = Verdict::inconclusive;
  }
}

// A version-3 claim about the oscillator is inconclusive where an S_d has no mean over
// converged fits (fewer than two converged: lfo's min_converged_fits); the S_d's counts are in
// the measured text wherever a fit did not converge.
void require_oscillator_means(Claim& c, const Family& f) {
  const std::string u = converged_counts(f);
  std::string none;
  for (const auto& sd : f.sds)
    if (!std::isfinite(sd.omega_0.v)) none += (none.empty() ? "" : ", ") + fmt(sd.d);
  if (!u.empty()) c.measured += "; means over the converged fits (converged / seeds): " + u;
  if (!none.empty()) {
    c.measured += "; no mean at d = " + none;
    c.verdict = Verdict::inconclusive;
  }
}

// A version-1 claim about the LFO peaks is inconclusive when lfo did not resolve the peak of
// every run.
void require_resolved_peaks(Claim& c, const Family& f) {
  if (const auto u = unresolved_peaks(f); !u.empty()) {
    c.measured += "; peaks not resolved (runs resolved / seeds): " + u;
    c.verdict = Verdict::inconclusive;
  }
}

// A claim on how a quantity changes as d -> 0 (sign +1: rises, -1: falls): version 2 tests the
// trend over every d (trend), version 1 the sign of (value at the smallest d) - (value at the
// largest d).
void judge_change(Claim& c, const std::vector<Point>& p, int sign, const Criteria& crit) {
  if (crit.trends) {
    const Trend t = trend(p, sign, crit);
    c.value = t.slope;
    c.verdict = t.verdict;
    c.measured += (c.measured.empty() ? "" : "; ") + t.text;
    return;
  }
  const auto ch = change_to_small_d(p);
  c.value = ch.value;
  c.verdict = sign_verdict(crit, ch.value, ch.err, sign, kSigmasV1);
}

std::string change_criterion(const std::string& q, int sign, const Criteria& crit) {
  if (crit.trends)
    return std::string(sign > 0 ? "rises" : "falls") + " as d -> 0: the log-log slope of " + q +
           (sign > 0 ? " < 0" : " > 0") + " beyond " + tolerance_text(crit) +
           (crit.fit_dof ? " (nu: the points' Welch-Satterthwaite dof while chi2/dof <= 1, else "
                           "n - 2)"
                         : " (nu = n - 2)") +
           " and no step to a smaller d against the trend beyond " + tolerance_text(crit) +
           " (supported); the slope beyond it the other way or such a "
           "step (not supported); otherwise, or fewer than 3 diameters, inconclusive";
  return sign_criterion(q + " at the smallest d minus " + q + " at the largest d", sign, crit);
}

// A claim that compares diameters cannot be judged in a family of one S_d (nor a claim across
// the two families when one of them has one): inconclusive, saying why. The claims on each S_d
// alone, the energy closure and steadiness, stand; so does the reason of a claim across
// families in a study without both.
void one_diameter_inconclusive(std::vector<Claim>& claims, const std::vector<Family>& families) {
  const bool both = find_family(families, "dissipative") && find_family(families, "quasi_elastic");
  for (auto& c : claims) {
    if (c.id == "energy_closure" || c.id == "steady_state" || (c.family.empty() && !both)) continue;
    std::string why;
    for (const auto& f : families)
      if (f.sds.size() < 2 && (c.family.empty() || c.family == f.name))
        why += (why.empty() ? "" : "; ") + family_label(f.name) + " has " +
               std::to_string(f.sds.size()) + " diameter" +
               (f.sds.empty() ? "s" : " (d = " + fmt(f.sds.front().d) + ")");
    if (why.empty()) continue;
    c.measured = "needs at least two diameters: " + why;
    c.value = std::numeric_limits<double>::quiet_NaN();
    c.verdict = Verdict::inconclusive;
  }
}

// The degrees of freedom of the small-d beta's error by version 4's rule: FIT.h5's where it
// records them, else from the points of the fit (fit_error_dof).
double beta_error_dof(const Family& f, const SmallDFit& s) {
  if (std::isfinite(s.err_dof)) return s.err_dof;
  std::vector<Point> p;
  for (const auto& sd : f.sds)
    if (sd.d <= s.max * (1 + 1e-12)) p.push_back({sd.d, sd.a_0.v, sd.a_0.err, sd.a_0.dof});
  return fit_error_dof(p);
}

}  // namespace

Claim claim_convergence(const Family& whole, const Criteria& crit) {
  const Family f = std::isfinite(crit.converge_d) ? down_to_max(whole, crit.converge_d) : whole;
  Claim c = make_claim(
      "profiles_converge", "profiles converge as d -> 0", whole.name,
      "\"Macroscopic fields are seen to converge in the limit d -> 0\" (Fig. 2; conclusions: "
      "\"seen to converge to a limit macroscopic state as d -> 0\"; \"only for small d the "
      "conserved fields converge\")",
      crit.successive
          ? "the noise-corrected relative L2 distances D between neighbouring S_d of <phi(z)> "
            "and of <T*(z)> (where phi >= " +
                fmt(kPhiMinForT) +
                "): their rate p of D ~ d^p > 0 beyond t95(nu) err in both fields (supported: "
                "the distances shrink geometrically, the profiles have a limit); < 0 beyond it "
                "in either (not supported); otherwise, fewer than two pairs or a distance within "
                "the noise, inconclusive"
          : "noise-corrected relative L2 distance of <phi(z)> and of <T*(z)> (where phi >= " +
                fmt(kPhiMinForT) + ") from the smallest d's profile never grows by more than " +
                tolerance_text(crit) +
                " of the step's combined error from one d to the next smaller one (needs >= 3 "
                "diameters)");
  c.range = std::isfinite(crit.converge_d) ? "d <= " + fmt(crit.converge_d) + " (" + d_list(f) + ")"
                                           : all_d(f);
  if (crit.successive) {
    judge_successive(c, f, crit);
    return c;
  }
  const auto pp = distance_points(f, true), pt = distance_points(f, false);
  std::string wp, wt;
  const Verdict vp = converges(pp, crit, &wp), vt = converges(pt, crit, &wt);
  c.measured = "phi:" + distance_text(pp) + "; T*:" + distance_text(pt);
  if (!f.sds.empty()) c.measured += "; reference d = " + fmt(f.sds.back().d);
  if (vp == Verdict::not_supported || vt == Verdict::not_supported) {
    c.verdict = Verdict::not_supported;
    c.measured += "; " + (vp == Verdict::not_supported ? "phi " + wp : "T* " + wt);
  } else if (vp == Verdict::inconclusive || vt == Verdict::inconclusive) {
    c.verdict = Verdict::inconclusive;
  } else {
    c.verdict = Verdict::supported;
  }
  c.value = pp.empty() ? c.value : pp.front().value;
  return c;
}

Claim claim_qe_faster(const Family* diss, const Family* qe, const Criteria& crit) {
  Claim c = make_claim(
      "quasi_elastic_converges_faster",
      "quasi-elastic profiles converge faster than dissipative ones", "",
      "\"quasi-elastic systems show a much higher agreement as d is varied\"; \"the convergence "
      "considerably faster for lower energy dissipation\"",
      crit.successive
          ? "the path length of each family's profiles over the d both share (the sum of the "
            "noise-corrected distances between neighbouring S_d), for phi and T*: dissipative "
            "minus quasi-elastic > 0 beyond t95(nu) err in both fields (supported); < 0 beyond "
            "it in either (not supported); otherwise inconclusive"
          : "at every d the two families share, both measured from the smallest d they share "
            "(same reference d), the quasi-elastic (noise-corrected) relative L2 distances of "
            "phi and T* are below the dissipative ones (supported); above them by more than " +
                tolerance_text(crit) +
                " of the combined error at some d (not supported); otherwise inconclusive");
  c.range = "every d both families share";
  if (crit.successive) {
    if (diss && qe)
      judge_path_length(c, *diss, *qe, crit);
    else
      c.measured = "needs both families";
    return c;
  }
  const double ref = shared_reference(diss, qe);
  if (ref == 0) {
    c.measured = "needs a smallest d that both families share";
    return c;
  }
  const Family a = down_to(*diss, ref), b = down_to(*qe, ref);
  const std::vector<Point> ap[2] = {distance_points(a, true), distance_points(a, false)};
  const std::vector<Point> bp[2] = {distance_points(b, true), distance_points(b, false)};
  bool all_below = true, any_above = false;
  int common = 0;
  double worst = -1e300;
  for (std::size_t i = 0; i < ap[0].size(); ++i)
    for (std::size_t j = 0; j < bp[0].size(); ++j) {
      if (ap[0][i].d != bp[0][j].d) continue;
      ++common;
      for (int q = 0; q < 2; ++q) {
        const Point& x = ap[q][i];
        const Point& y = bp[q][j];
        const double diff = y.value - x.value;
        const double e = std::hypot(x.err, y.err), k = step_tolerance(crit, x, y);
        worst = std::max(worst, diff);
        if (!(diff < 0)) all_below = false;
        if (std::isfinite(k) && diff > k * e) any_above = true;
      }
      c.measured += (c.measured.empty() ? "" : "; ") + std::string("d=") + fmt(ap[0][i].d) +
                    ": phi " + fmt(bp[0][j].value, 3) + " vs " + fmt(ap[0][i].value, 3) + ", T* " +
                    fmt(bp[1][j].value, 3) + " vs " + fmt(ap[1][i].value, 3);
    }
  if (common == 0) {
    c.measured = "no common diameter";
    return c;
  }
  c.measured += " (quasi-elastic vs dissipative; reference d = " + fmt(ref) + ")";
  c.value = worst;
  c.verdict = all_below   ? Verdict::supported
              : any_above ? Verdict::not_supported
                          : Verdict::inconclusive;
  return c;
}

Claim claim_id_variation(const Family& f, bool dissipative, const Criteria& crit) {
  const double lo = dissipative ? kIdVariationDissLo : kIdVariationQeLo;
  const double hi = dissipative ? kIdVariationDissHi : kIdVariationQeHi;
  Claim c = make_claim(
      "I_d_over_d_variation",
      dissipative ? "I_d/d varies by about 20 %" : "I_d/d varies by only about 5 %", f.name,
      dissipative
          ? "\"In dissipative systems deviations are of the order of ~20%\" (I_d/d, Fig. 3a)"
          : "\"while in quasi-elastic systems it is only ~5%\" (I_d/d, Fig. 3a)",
      crit.rms_variation
          ? "the deviation of I_d/d from d-invariance, s / mean over d (the rms deviation): its "
            "t95 interval " +
                (lo > 0 ? "in [" + fmt(100 * lo) + " %, " + fmt(100 * hi) + " %]"
                        : "at most " + fmt(100 * hi) + " %") +
                " (supported), wholly outside (not supported), otherwise inconclusive; beside: "
                "(max - min) / mean, and both without d = 2; the floor's restitution r_w = r_d"
          : "(max - min) / mean of I_d/d in [" + fmt(100 * lo) + " %, " + fmt(100 * hi) +
                " %] (supported), outside by more than " + tolerance_text(crit) +
                " (not supported)");
  c.range = all_d(f);
  if (crit.rms_variation) {
    // "at most": a spread cannot be negative, its lower bound 0 is not tested
    judge_id_rms(c, f, lo > 0 ? lo : -std::numeric_limits<double>::infinity(), hi, crit);
    return c;
  }
  const auto v = variation(points(f, &Sd::I_d_over_d));
  c.value = v.value;
  c.measured = pm(100 * v.value, 100 * v.err, 3) + " % (max at d = " + fmt(v.d_max) +
               ", min at d = " + fmt(v.d_min) + ")";
  c.verdict = inside(v.value, v.err, lo, hi, tolerance(crit, v.dof));
  return c;
}

Claim claim_variation_order(const Family* diss, const Family* qe, const Criteria& crit) {
  Claim c = make_claim(
      "I_d_over_d_variation_smaller_quasi_elastic", "I_d/d varies less in the quasi-elastic family",
      "",
      "\"The improvement for higher r suggests that the deviations stem from neglecting "
      "higher order epsilon dependencies\" (I_d/d varies less for quasi-elastic)",
      sign_criterion(crit.rms_variation ? "s/mean(dissipative) - s/mean(quasi-elastic) of I_d/d"
                                        : "variation(dissipative) - variation(quasi-elastic)",
                     +1, crit));
  c.range = "all d of each family";
  if (!diss || !qe) {
    c.measured = "needs both families";
    return c;
  }
  // version 4: the rms deviations s / mean; earlier: (max - min) / mean
  const auto statistic = [&](const Family& f) -> Point {
    const auto p = points(f, &Sd::I_d_over_d);
    if (crit.rms_variation) return rms_deviation(p);
    const Variation v = variation(p);
    return {0, v.value, v.err, v.dof};
  };
  const Point a = statistic(*diss), b = statistic(*qe);
  c.value = a.value - b.value;
  c.measured = std::string(crit.rms_variation ? "s/mean: " : "") + "dissipative " +
               pm(100 * a.value, 100 * a.err, 3) + " %, quasi-elastic " +
               pm(100 * b.value, 100 * b.err, 3) + " %";
  const double e[2] = {a.err, b.err}, n[2] = {a.dof, b.dof};
  const double k = a.dof >= 1 && b.dof >= 1 ? tolerance(crit, analysis::combined_dof(e, n))
                                            : tolerance(crit, NAN);
  c.verdict = sign_verdict(crit, c.value, std::hypot(a.err, b.err), +1, k);
  return c;
}

Claim claim_beta(const Family& f, const Criteria& crit) {
  Claim c = make_claim(
      "a0_sqrt_d", "a_0 ~ d^(1/2) at small d", f.name,
      "\"a_0 ... is seen to be proportional to d^(1/2)\"; \"for d small enough, the "
      "behaviour of a_0(d) is consistent with a sqrt(N) law\" (Fig. 4a)",
      crit.equivalence
          ? "free fit a_0 = C d^beta (Birge-scaled error; nu: the a_0 errors' Welch-"
            "Satterthwaite dof while chi2/dof <= 1, else n - 2): the t95 interval beta +- "
            "t95(nu) beta_err inside " +
                fmt(kBetaExpected) + " +- " + fmt(kBetaBound) +
                " (supported); wholly outside it (not supported); otherwise inconclusive"
      : crit.bounded
          ? "free fit a_0 = C d^beta (Birge-scaled error, nu = n - 2): the t95 interval beta +- "
            "t95(nu) beta_err inside " +
                fmt(kBetaExpected) + " +- " + fmt(kBetaBound) +
                " (supported); |beta - 1/2| > t95(nu) beta_err (not supported); otherwise, the "
                "interval too wide, inconclusive"
          : "free fit a_0 = C d^beta: |beta - " + fmt(kBetaExpected) + "| <= " +
                tolerance_text(crit) + (crit.birge ? " (Birge-scaled error, nu = n - 2)" : ""));
  c.range = "d <= " + fmt(crit.small_d);
  const auto s = small_d_fit(f, crit.small_d);
  if (!s.ok) {
    c.measured = "no fit: " + s.why + "; all d: beta = " + pm(f.fit.beta.v, f.fit.beta.err, 3);
    return c;
  }
  const double err = err_of(s.beta, crit);
  c.value = s.beta.v;
  c.measured = "beta = " + pm(s.beta.v, err, 3) + " over d = ";
  for (std::size_t i = 0; i < s.d.size(); ++i) c.measured += (i ? ", " : "") + fmt(s.d[i]);
  c.measured += " (" + fmt((s.beta.v - kBetaExpected) / err, 2) + " sigma from 1/2; chi2/dof " +
                fmt(s.beta.err_scale * s.beta.err_scale, 3) +
                " or less); all d: beta = " + pm(f.fit.beta.v, err_of(f.fit.beta, crit), 3);
  const double dof = crit.fit_dof ? beta_error_dof(f, s) : s.beta.dof;
  const double k = tolerance(crit, dof);
  c.verdict = crit.bounded ? band_verdict(crit, s.beta.v - kBetaExpected, err, k, kBetaBound)
                           : consistent_with(s.beta.v, err, kBetaExpected, k);
  if (crit.fit_dof) c.measured += "; nu = " + fmt(dof, 3);
  if (crit.bounded) c.measured += "; t95 interval +- " + fmt(k * err, 3);
  return c;
}

Claim claim_omega(const Family& f, const Criteria& crit) {
  Claim c = make_claim(
      "omega0_constant", "omega_0 independent of d", f.name,
      "\"the characteristic frequency omega_0 ... shows a roughly constant behaviour with "
      "d\" (Fig. 4b)",
      crit.omega_band
          ? "every S_d of the paper's range: ln(omega_0 / omega_bar) (omega_bar the geometric "
            "mean over them) with its t95 interval inside +-" +
                fmt(kOmegaLevelBound, 3) +
                " (supported, every S_d); some S_d wholly outside (not supported); otherwise, or "
                "an S_d without omega_0, inconclusive; chi2/dof about the weighted mean beside"
      : crit.bounded
          ? "log-log slope of omega_0 (the means over converged oscillator fits) vs d: "
            "its t95 interval inside +-" +
                fmt(kOmegaSlopeBound) +
                " (supported); the slope beyond t95(nu) standard errors from 0 (not "
                "supported); otherwise, or an S_d without a converged mean, inconclusive"
          : "log-log slope of omega_0 vs d (fit) within " + tolerance_text(crit) + " of 0" +
                (crit.oscillator ? ""
                                 : "; inconclusive when lfo did not resolve the LFO peak "
                                   "of every run"));
  c.range = all_d(f);
  if (crit.omega_band) {
    judge_omega_band(c, f, crit);
    return c;
  }
  // Version 2: the oscillator's omega_0 (FIT.h5); version 1: the Welch peak's, fitted here as
  // the fit stage fits omega_0.
  const Value slope = crit.oscillator ? f.fit.omega_slope : peak_slope(f);
  c.value = slope.v;
  c.measured = std::string(crit.oscillator ? "oscillator" : "Welch peak") +
               " slope = " + pm(slope.v, err_of(slope, crit), 3) + " (chi2/dof " +
               (slope.err_scale > 1 ? fmt(slope.err_scale * slope.err_scale, 3) : "<= 1") + ")";
  if (crit.oscillator)
    c.measured +=
        "; weighted mean omega_0 = " + pm(f.fit.omega_mean.v, err_of(f.fit.omega_mean, crit), 4);
  const double k = tolerance(crit, slope.dof);
  c.verdict = crit.bounded ? bounded_verdict(slope.v, err_of(slope, crit), k, kOmegaSlopeBound)
                           : consistent_with(slope.v, err_of(slope, crit), 0.0, k);
  if (crit.bounded) {
    c.measured += "; t95 interval +- " + fmt(k * err_of(slope, crit), 3);
    if (!f.fit.omega_ok) {
      c.measured += "; no fit: " + f.fit.omega_why;
      c.verdict = Verdict::inconclusive;
    }
    require_oscillator_means(c, f);
  } else if (crit.oscillator) {
    require_converged_fits(c, f);
  } else {
    require_resolved_peaks(c, f);
  }
  return c;
}

Claim claim_decades(const Family& f, const Criteria& crit) {
  Claim c = make_claim(
      "N_per_area_four_decades", "N/l^2 spans more than four decades", f.name,
      "\"equivalent systems with a difference of more than four orders of magnitude in "
      "N/l^2\"",
      "log10(max N/l^2 / min N/l^2) over the family's S_d > " + fmt(kDecadesNl2) +
          (crit.pipeline_checks
               ? " (passes); at most that while the scaling N/l^2 ~ d^-3 over the study's "
                 "diameters, 3 log10(d_max / d_min), reaches it (fails); cannot tell when the "
                 "study's diameters cannot reach it by construction"
           : crit.bounded
               ? " (supported); at most that while the scaling N/l^2 ~ d^-3 over the "
                 "study's diameters, 3 log10(d_max / d_min), reaches it (not supported); "
                 "inconclusive when the study's diameters cannot reach it by construction"
               : ""));
  c.range = all_d(f);
  c.check = crit.pipeline_checks;  // true by construction (version 4)
  double lo = 1e300, hi = 0;
  for (const auto& s : f.sds) {
    lo = std::min(lo, s.n_per_area());
    hi = std::max(hi, s.n_per_area());
  }
  c.value = std::log10(hi / lo);
  c.measured =
      fmt(c.value, 3) + " decades (N/l^2 from " + fmt(lo, 4) + " to " + fmt(hi, 4) + " d_1^-2)";
  c.verdict = c.value > kDecadesNl2 ? Verdict::supported : Verdict::not_supported;
  if (crit.bounded && c.verdict == Verdict::not_supported && !f.sds.empty()) {
    // The scaling fixes N/l^2 ~ d^-3: a study of a narrower range of d cannot test the claim.
    const double reach = 3 * std::log10(f.sds.front().d / f.sds.back().d);
    c.measured += "; the diameters' reach by construction " + fmt(reach, 3) + " decades";
    if (!(reach > kDecadesNl2 * (1 + 1e-9))) c.verdict = Verdict::inconclusive;
  }
  return c;
}

Claim claim_steady(const Family& f, const Criteria& crit) {
  Claim c = make_claim(
      "steady_state", "runs are steady (no z_cm drift)", f.name,
      "\"In steady states ...\" (every profile and LFO of the paper is of a steady state)",
      crit.halves
          ? "for every S_d: (a) the drift (mean z_cm of the window's last quarter minus its "
            "first quarter's, over seeds, in a_0) with its t95 interval inside +-" +
                fmt(kDriftBound) +
                " a_0, (b) the change of I_d and of T*_tot between the window's halves, "
                "relative, with its t95 interval inside +-" +
                fmt(100 * kHalvesBound) +
                " % (supported: (a) and (b) at every S_d); some part wholly outside its band at "
                "some S_d (not supported); otherwise, or without the halves, inconclusive"
      : crit.bounded
          ? "for every S_d, the drift (mean z_cm of the window's last quarter minus its first "
            "quarter's, over seeds, in a_0): the upper end |drift| + t95(nu) err of its "
            "interval below " +
                fmt(kDriftBound) +
                " a_0 (supported, every S_d); |drift| > t95(nu) err at some S_d (not "
                "supported); otherwise, the interval too wide, inconclusive"
          : "for every S_d, the drift (mean z_cm of the window's last quarter minus its first "
            "quarter's, over seeds, in a_0) is within " +
                fmt(kDriftMax) + " a_0 of zero or within " + tolerance_text(crit) + " of it");
  c.range = all_d(f);
  if (crit.halves) {
    judge_steady_halves(c, f, crit);
    return c;
  }
  const Sd* worst = nullptr;
  bool all = true, any_drift = false;
  double top = 0;  // the largest upper end of an interval (version 3)
  for (const auto& s : f.sds) {
    if (std::isnan(s.drift.v)) return c;  // an LFO file without the check: inconclusive
    const double k = tolerance(crit, s.drift.dof);
    if (crit.bounded) {
      const Verdict v = bounded_verdict(s.drift.v, s.drift.err, k, kDriftBound);
      all = all && v == Verdict::supported;
      any_drift = any_drift || v == Verdict::not_supported;
      top = std::max(top, std::abs(s.drift.v) + k * s.drift.err);
    } else {
      all = all && steady(s.drift.v, s.drift.err, k);
    }
    if (!worst || std::abs(s.drift.v) > std::abs(worst->drift.v)) worst = &s;
  }
  if (!worst) return c;
  c.value = worst->drift.v;
  c.measured =
      "largest drift " + pm(worst->drift.v, worst->drift.err, 3) + " a_0 at d = " + fmt(worst->d);
  if (crit.bounded) {
    c.measured += "; largest upper end of an interval " + fmt(top, 3) + " a_0";
    c.verdict = all         ? Verdict::supported
                : any_drift ? Verdict::not_supported
                            : Verdict::inconclusive;
  } else {
    c.verdict = all ? Verdict::supported : Verdict::not_supported;
  }
  return c;
}

// Beyond the paper: the phi distance of each S_d from its continuum solution
// (floor-temperature mode) keeps falling as d -> 0 (the test of the Fig. 6 convergence claims).
Claim claim_approaches_continuum(const Family& f, const Criteria& crit) {
  Claim c = make_claim(
      "approaches_continuum", "profiles approach the continuum solution", f.name,
      "(beyond the paper) the profiles tend to the solution of the hydrodynamic "
      "equations (the paper's eqs. 3) as d -> 0",
      crit.plateau ? "the model error: the L2 distance D of <phi(z)> from the continuum "
                     "solution (measured floor T), its level and spread over d, and the slope "
                     "of ln D vs ln d with the scatter's error (nu = n - 2): > 0 beyond t95 "
                     "err (supported); < 0 beyond it, or its t95 interval inside +-" +
                         fmt(kPlateauSlopeBound) +
                         " (a plateau) (not supported); otherwise, or fewer than 3 d, "
                         "inconclusive"
                   : "the L2 distance of <phi(z)> from the continuum solution (measured floor "
                     "T) does not grow by more than " +
                         tolerance_text(crit) + " at any step towards smaller d");
  c.range = "all d with a converged continuum solution";
  if (crit.plateau) {
    judge_plateau(c, f, crit);
    return c;
  }
  std::vector<Point> p;
  for (const auto& x : continuum_distances(f)) {
    if (x.mode != "floor_T") continue;
    const auto& sd =
        *std::find_if(f.sds.begin(), f.sds.end(), [&](const Sd& s) { return s.d == x.d; });
    p.push_back({x.d, x.phi.l2, x.phi.l2_err, profile_dof(sd)});
  }
  if (p.size() < 2) {
    c.measured = std::to_string(p.size()) + " S_d with a converged continuum solution";
    return c;
  }
  std::string worst;
  c.verdict = converges(p, crit, &worst);
  c.value = p.back().value;
  c.measured = "distance " + fmt(p.front().value, 3) + " at d = " + fmt(p.front().d) + ", " +
               fmt(p.back().value, 3) + " at d = " + fmt(p.back().d) + "; " + worst;
  return c;
}

Claim claim_closure(const Family& f, const Criteria& crit) {
  Claim c = make_claim(
      "energy_closure", "energy closure J_in = I_d", f.name,
      "\"In steady states the injected energy is equal to the total dissipated energy\" "
      "(eq. 7: J_in = I_d)",
      crit.equivalence
          ? "|J_in - I_d| / I_d of every S_d with its t95 interval at most " +
                fmt(100 * kClosureMax) +
                " % (passes); some S_d's wholly above (fails); otherwise inconclusive"
          : "largest |J_in - I_d| / I_d over the S_d <= " + fmt(100 * kClosureMax) +
                " % (not supported when above by more than " + tolerance_text(crit) + ")");
  c.range = all_d(f);
  c.check = crit.pipeline_checks;  // the energy bookkeeping of a steady run (version 4)
  const Sd* worst = nullptr;
  for (const auto& s : f.sds)
    if (!worst || s.closure.v > worst->closure.v) worst = &s;
  if (!worst) return c;
  c.value = worst->closure.v;
  c.measured =
      pm(100 * worst->closure.v, 100 * worst->closure.err, 3) + " % at d = " + fmt(worst->d);
  if (crit.equivalence) {  // every S_d's interval at most kClosureMax (a closure is >= 0)
    std::vector<Verdict> v;
    for (const auto& s : f.sds)
      v.push_back(interval_verdict(s.closure.v, s.closure.err,
                                   -std::numeric_limits<double>::infinity(), kClosureMax,
                                   tolerance(crit, s.closure.dof)));
    c.verdict = all_of(v);
    return c;
  }
  c.verdict = inside(worst->closure.v, worst->closure.err, 0, kClosureMax,
                     tolerance(crit, worst->closure.dof));
  return c;
}

Claim claim_peaks_sharpen(const Family& f, const Criteria& crit) {
  Claim c =
      make_claim("lfo_peaks_sharpen", "LFO peaks sharpen as d -> 0", f.name,
                 "\"z_cm(t) is seen to become ... closer to a harmonic oscillation with a clearly "
                 "defined frequency as d -> 0, as increasingly steep peaks in the Fourier "
                 "transforms indicate (not shown)\"",
                 change_criterion(crit.oscillator ? "Q = omega_0 / gamma (oscillator)"
                                                  : "Q = omega_peak / FWHM (Welch peak)",
                                  +1, crit));
  c.range = all_d(f);
  const auto p = points(f, crit.oscillator ? &Sd::Q : &Sd::Q_peak);
  if (!p.empty()) c.measured = largest_to_smallest("Q", p.front(), p.back(), 3);
  judge_change(c, p, +1, crit);
  if (crit.bounded)
    require_oscillator_means(c, f);
  else if (crit.oscillator)
    require_converged_fits(c, f);
  else
    require_resolved_peaks(c, f);
  return c;
}

Claim claim_T_rises(const Family& f, const Criteria& crit) {
  Claim c =
      make_claim("T_tot_rises", "T*_tot rises as d -> 0", f.name,
                 "\"<T*(z)> presents a twofold increase accompanied by a rising total temperature "
                 "T*_t as d -> 0\"; \"in the former [dissipative] case quantities increase as "
                 "d -> 0\" (Fig. 3b)",
                 change_criterion("T*_tot", +1, crit));
  c.range = all_d(f);
  const auto p = points(f, &Sd::T_tot);
  if (!p.empty()) c.measured = largest_to_smallest("T*_tot", p.front(), p.back());
  judge_change(c, p, +1, crit);
  return c;
}

Claim claim_phi_max_decreases(const Family& f, const Criteria& crit) {
  Claim c = make_claim("phi_max_decreases", "max phi decreases as d -> 0", f.name,
                       "\"the maximum of <phi(z)> also decreases slightly as d -> 0\" (Fig. 2)",
                       change_criterion("max phi", -1, crit));
  c.range = all_d(f);
  std::vector<Point> p;
  for (const auto& s : f.sds) {
    const auto it = std::max_element(s.phi.y.begin(), s.phi.y.end());
    p.push_back(
        {s.d, *it, s.phi.err[static_cast<std::size_t>(it - s.phi.y.begin())], profile_dof(s)});
  }
  if (p.size() >= 2) c.measured = largest_to_smallest("max phi", p.front(), p.back());
  judge_change(c, p, -1, crit);
  return c;
}

// Every claim under one version of the criteria, in the order of the report. Families other
// than the two of the paper get the per-family claims with the quasi-elastic band for I_d/d
// only when named quasi_elastic.
std::vector<Claim> evaluate_claims(const std::vector<Family>& families, const Criteria& crit) {
  std::vector<Claim> out;
  const Family* diss = find_family(families, "dissipative");
  const Family* qe = find_family(families, "quasi_elastic");
  for (const auto& f : families) out.push_back(claim_convergence(f, crit));
  out.push_back(claim_qe_faster(diss, qe, crit));
  for (const auto& f : families)
    if (f.name == "dissipative" || f.name == "quasi_elastic")
      out.push_back(claim_id_variation(f, f.name == "dissipative", crit));
  out.push_back(claim_variation_order(diss, qe, crit));
  if (diss) out.push_back(claim_T_rises(*diss, crit));
  if (diss) out.push_back(claim_phi_max_decreases(*diss, crit));
  for (const auto& f : families) out.push_back(claim_beta(f, crit));
  for (const auto& f : families) out.push_back(claim_omega(f, crit));
  for (const auto& f : families) out.push_back(claim_peaks_sharpen(f, crit));
  for (const auto& f : families) out.push_back(claim_decades(f, crit));
  for (const auto& f : families) out.push_back(claim_closure(f, crit));
  for (const auto& f : families) out.push_back(claim_steady(f, crit));
  for (const auto& f : families)  // only where the study ran the continuum stage
    if (std::any_of(f.sds.begin(), f.sds.end(), [](const Sd& x) { return !x.continuum.empty(); }))
      out.push_back(claim_approaches_continuum(f, crit));
  one_diameter_inconclusive(out, families);
  return out;
}

// The claims under the current criteria (the last of kCriteria), each with the verdicts of the
// earlier versions beside (Claim::earlier).
std::vector<Claim> evaluate_claims(const std::vector<Family>& families) {
  constexpr std::size_t n = std::size(kCriteria);
  static_assert(kCriteria[n - 1].version == kCurrentVersion);
  auto now = evaluate_claims(families, kCriteria[n - 1]);
  for (std::size_t v = 0; v + 1 < n; ++v) {
    const auto before = evaluate_claims(families, kCriteria[v]);
    for (std::size_t i = 0; i < now.size(); ++i)
      now[i].earlier.push_back({before[i].verdict, before[i].value});
  }
  return now;
}

}  // namespace claims
