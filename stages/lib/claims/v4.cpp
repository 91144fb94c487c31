#include "claims/v4.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "analysis/powerlaw_fit.h"
#include "analysis/statistics.h"
#include "claims/family.h"
#include "claims/series.h"
#include "claims/steadiness.h"
#include "claims/text.h"

namespace claims {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The rate p of D ~ d^p of one field's successive distances; its verdict (p > 0 beyond t95
// err: supported, p < 0 beyond it: not supported) and the text of the distances and the rate.
Verdict successive_rate(const Family& f, bool of_phi, const Criteria& crit, std::string& text,
                        double* rate) {
  std::vector<std::pair<double, double>> pairs;
  const auto p = successive_distances(f, of_phi, &pairs);
  for (std::size_t i = 0; i < p.size(); ++i)
    text += " " + pm(p[i].value, p[i].err, 3) + " (d=" + fmt(pairs[i].first) + "->" +
            fmt(pairs[i].second) + ")";
  if (p.size() < 2) {
    text += "; " + std::to_string(p.size()) + " pair(s), a rate needs 2";
    return Verdict::inconclusive;
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(p[i].value > 0)) {
      text += "; d=" + fmt(pairs[i].first) + "->" + fmt(pairs[i].second) +
              " within the noise: no rate through it";
      return Verdict::inconclusive;
    }
  const LogFit lf = log_fit(p);
  if (!lf.ok) {
    text += "; no rate: " + lf.why;
    return Verdict::inconclusive;
  }
  const double k = tolerance(crit, lf.dof);
  *rate = lf.slope;
  text += "; rate p = " + interval_text({lf.slope, lf.slope_err, k}) + " (D ~ d^p; nu " +
          fmt(lf.dof, 3) + ", chi2/dof " + fmt(lf.chi2_dof, 3) + ")";
  return interval_verdict(lf.slope, lf.slope_err, 0, kInf, k);
}

// The sum of a family's successive distances over its S_d and its error, with the errors'
// contributions and dof (for the Welch-Satterthwaite degrees of freedom of a difference).
struct PathLength {
  double value = 0, err = 0;
  std::vector<double> errs, dofs;
};
PathLength path_length(const Family& f, bool of_phi) {
  PathLength L;
  for (const auto& x : successive_distances(f, of_phi)) {
    L.value += x.value;
    L.errs.push_back(x.err);
    L.dofs.push_back(x.dof);
  }
  double var = 0;
  for (double e : L.errs) var += e * e;
  L.err = std::sqrt(var);
  return L;
}

// The Welch-Satterthwaite t95 of a sum of independent errors (NaN when one has no dof).
double combined_t95(const Criteria& crit, const std::vector<double>& errs,
                    const std::vector<double>& dofs) {
  for (double n : dofs)
    if (!(n >= 1)) return std::numeric_limits<double>::quiet_NaN();
  return tolerance(crit, analysis::combined_dof(errs, dofs));
}

}  // namespace

void judge_successive(Claim& c, const Family& f, const Criteria& crit) {
  std::string tp, tt;
  double rate_phi = std::numeric_limits<double>::quiet_NaN(), rate_T = rate_phi;
  const Verdict vp = successive_rate(f, true, crit, tp, &rate_phi);
  const Verdict vt = successive_rate(f, false, crit, tt, &rate_T);
  c.measured = "phi:" + tp + "; T*:" + tt;
  c.value = rate_phi;
  c.verdict = all_of({vp, vt});
}

void judge_path_length(Claim& c, const Family& diss, const Family& qe, const Criteria& crit) {
  // the diameters both families have, and each family restricted to them
  std::vector<double> shared;
  for (const auto& a : diss.sds)
    if (std::any_of(qe.sds.begin(), qe.sds.end(), [&](const Sd& b) { return b.d == a.d; }))
      shared.push_back(a.d);
  const auto only_shared = [&](const Family& f) {
    Family out = f;
    std::erase_if(out.sds, [&](const Sd& s) {
      return std::find(shared.begin(), shared.end(), s.d) == shared.end();
    });
    return out;
  };
  if (shared.size() < 2) {
    c.measured = "needs two diameters both families share";
    return;
  }
  const Family a = only_shared(diss), b = only_shared(qe);
  std::vector<Verdict> v;
  for (const bool of_phi : {true, false}) {
    const PathLength la = path_length(a, of_phi), lb = path_length(b, of_phi);
    std::vector<double> errs = la.errs, dofs = la.dofs;
    errs.insert(errs.end(), lb.errs.begin(), lb.errs.end());
    dofs.insert(dofs.end(), lb.dofs.begin(), lb.dofs.end());
    const double x = la.value - lb.value, e = std::hypot(la.err, lb.err);
    const double k = combined_t95(crit, errs, dofs);
    v.push_back(interval_verdict(x, e, 0, kInf, k));
    c.measured += std::string(c.measured.empty() ? "" : "; ") + (of_phi ? "phi" : "T*") +
                  ": dissipative " + pm(la.value, la.err, 3) + ", quasi-elastic " +
                  pm(lb.value, lb.err, 3) + ", difference " + interval_text({x, e, k});
    if (of_phi) c.value = x;
  }
  std::string ds;
  for (double d : shared) ds += (ds.empty() ? "" : ", ") + fmt(d);
  c.measured += " (path lengths over d = " + ds + ")";
  c.verdict = all_of(v);
}

void judge_omega_band(Claim& c, const Family& whole, const Criteria& crit) {
  const Family f = within(whole, kPaperDMin, kPaperDMax);
  c.range = "d = " + fmt(kPaperDMax) + " to " + fmt(kPaperDMin) + " (the paper's Fig. 4b; " +
            d_list(f) + ")";
  const std::size_t n = f.sds.size();
  std::string none;
  std::vector<double> w, e, r, dof;
  for (const auto& sd : f.sds) {
    const Value& o = omega_0_v4(sd);
    if (!(o.v > 0) || !(o.err > 0)) none += (none.empty() ? "" : ", ") + fmt(sd.d);
    w.push_back(o.v), e.push_back(o.err), r.push_back(o.err / o.v), dof.push_back(o.dof);
  }
  c.measured = std::string("omega_0: ") + omega_0_v4_source();
  if (const auto counts = converged_counts(whole); !counts.empty())
    c.measured += " (converged / seeds: " + counts + ")";
  if (!none.empty() || n < 2) {
    c.measured +=
        none.empty() ? "; fewer than two S_d in the range" : "; no omega_0 at d = " + none;
    return;
  }
  double lnbar = 0, r2 = 0;
  for (std::size_t j = 0; j < n; ++j) lnbar += std::log(w[j]) / static_cast<double>(n);
  for (double x : r) r2 += x * x;
  std::vector<Verdict> v;
  double worst = 0;
  const double nd = static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    // x_i = ln w_i - mean_j ln w_j: coefficients delta_ij - 1/n on the relative errors
    const double x = std::log(w[i]) - lnbar;
    const double err = std::sqrt((1 - 2 / nd) * r[i] * r[i] + r2 / (nd * nd));
    std::vector<double> contrib(n);
    bool have = true;
    for (std::size_t j = 0; j < n; ++j) {
      contrib[j] = std::abs((i == j ? 1.0 : 0.0) - 1 / nd) * r[j];
      have = have && dof[j] >= 1;
    }
    const double k = have ? tolerance(crit, analysis::combined_dof(contrib, dof))
                          : std::numeric_limits<double>::quiet_NaN();
    v.push_back(equivalence_verdict(x, err, k, kOmegaLevelBound));
    worst = std::max(worst, std::abs(x));
    c.measured += std::string(i ? ", " : "; ln(omega_0 / omega_bar): ") +
                  interval_text({x, err, k}) + " (d=" + fmt(f.sds[i].d) + ")";
  }
  c.measured += "; omega_bar = " + fmt(std::exp(lnbar));
  const auto m = analysis::weighted_mean(w, e);
  if (m.dof > 0) {
    const boost::math::chi_squared_distribution<double> chi2(m.dof);
    c.measured += "; chi2/dof about the weighted mean " + fmt(m.chi2_dof, 3) +
                  " (p = " + fmt(boost::math::cdf(boost::math::complement(chi2, m.chi2)), 2) + ")";
  }
  c.value = worst;
  c.verdict = all_of(v);
}

void judge_id_rms(Claim& c, const Family& f, double lo, double hi, const Criteria& crit) {
  const auto p = points(f, &Sd::I_d_over_d);
  const Point s = rms_deviation(p);
  const double k = tolerance(crit, s.dof);
  c.value = s.value;
  c.verdict = interval_verdict(s.value, s.err, lo, hi, k);
  c.measured = "s/mean " + interval_text({100 * s.value, 100 * s.err, k}, 3) + " %";
  // beside, without verdicts: the range, and both without d = 2
  auto without2 = p;
  std::erase_if(without2, [](const Point& x) { return x.d == 2; });
  c.measured += "; beside: (max - min)/mean " + fmt(100 * range_over_mean(p), 3) + " %";
  if (without2.size() < p.size())
    c.measured += "; without d = 2: s/mean " + fmt(100 * rms_deviation(without2).value, 3) +
                  " %, (max - min)/mean " + fmt(100 * range_over_mean(without2), 3) + " %";
  // the floor's restitution, stated where the claim is judged
  c.measured += "; floor restitution " + floor_restitution(f);
}

void judge_plateau(Claim& c, const Family& f, const Criteria& crit) {
  std::vector<Point> p;
  for (const auto& x : continuum_distances(f))
    if (x.mode == "floor_T") p.push_back({x.d, x.phi.l2, x.phi.l2_err, kInf});
  if (p.empty()) {
    c.measured = "no S_d with a converged continuum solution";
    return;
  }
  double mean = 0, ss = 0;
  for (const auto& x : p) mean += x.value / static_cast<double>(p.size());
  for (const auto& x : p) ss += (x.value - mean) * (x.value - mean);
  const double spread = p.size() > 1 ? std::sqrt(ss / static_cast<double>(p.size() - 1)) : 0;
  c.value = mean;
  c.measured = "model error (phi distance) " + fmt(mean, 3) + " with spread " + fmt(spread, 2) +
               " over " + std::to_string(p.size()) + " d";
  const LogFit lf = scatter_fit(p);
  if (!lf.ok) {
    c.measured += "; no slope: " + lf.why;
    return;
  }
  const double k = tolerance(crit, lf.dof);
  c.measured += "; slope of ln D vs ln d " + interval_text({lf.slope, lf.slope_err, k}) +
                " (the scatter's error, nu " + fmt(lf.dof) + ")";
  const double a = lf.slope - k * lf.slope_err, b = lf.slope + k * lf.slope_err;
  if (!std::isfinite(a) || !std::isfinite(b)) return;
  if (a > 0)
    c.verdict = Verdict::supported;
  else if (b < 0 || std::max(std::abs(a), std::abs(b)) <= kPlateauSlopeBound)
    c.verdict = Verdict::not_supported;
}

void judge_steady_halves(Claim& c, const Family& f, const Criteria& crit) {
  std::vector<Verdict> v;
  std::string not_steady, undecided;
  for (const auto& sd : f.sds) {
    const SdSteadiness s = sd_steadiness(sd, crit);
    v.push_back(s.verdict);
    const std::string row = "d = " + fmt(sd.d) + " (drift " + s.drift.text + " a_0; I_d " +
                            s.I_d.text + "; T*_tot " + s.T_tot.text + ")";
    if (s.verdict == Verdict::not_supported) not_steady += (not_steady.empty() ? "" : "; ") + row;
    if (s.verdict == Verdict::inconclusive) undecided += (undecided.empty() ? "" : "; ") + row;
    if (std::isnan(c.value) || std::abs(sd.drift.v) > std::abs(c.value)) c.value = sd.drift.v;
  }
  c.verdict = all_of(v);
  c.measured = c.verdict == Verdict::supported ? "every S_d steady by its drift and its halves"
               : !not_steady.empty()           ? "not steady: " + not_steady
                                               : "cannot tell: " + undecided;
}

}  // namespace claims
