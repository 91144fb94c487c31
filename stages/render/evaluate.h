// From the study's numbers to the convergence distances and the claims' verdicts (criteria in
// render/claims.h). No I/O.
#pragma once
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "analysis/powerlaw_fit.h"
#include "render/claims.h"
#include "render/study.h"

namespace render {

struct SdDistance {
  double d = 0;
  Distance phi, T;
};

// Distances of every S_d but the smallest from the smallest d's profiles (decreasing d).
inline std::vector<SdDistance> convergence(const Family& f) {
  std::vector<SdDistance> out;
  if (f.sds.size() < 2) return out;
  const Sd& ref = f.sds.back();
  for (std::size_t i = 0; i + 1 < f.sds.size(); ++i) {
    const Sd& s = f.sds[i];
    const auto mask = dense_mask(s.phi, ref.phi);
    out.push_back({s.d, profile_distance(s.phi, ref.phi), profile_distance(s.T, ref.T, &mask)});
  }
  return out;
}

// The family without its S_d smaller than d_min.
inline Family down_to(const Family& f, double d_min) {
  Family out = f;
  std::erase_if(out.sds, [&](const Sd& s) { return s.d < d_min; });
  return out;
}

// Each S_d's distance from its own continuum solution (CONTINUUM.h5), per converged mode.
struct ContinuumDistance {
  double d = 0;
  std::string mode;
  double T_floor = 0;
  Distance phi, T;
};
inline std::vector<ContinuumDistance> continuum_distances(const Family& f) {
  std::vector<ContinuumDistance> out;
  for (const auto& s : f.sds)
    for (const auto& m : s.continuum) {
      if (!m.converged) continue;
      const auto mask = dense_mask(s.phi, m.phi);
      out.push_back({s.d, m.name, m.T_floor, profile_distance(s.phi, m.phi),
                     profile_distance(s.T, m.T, &mask)});
    }
  return out;
}

// a_0 = C d^beta over the diameters d <= kSmallD, as the fit stage wrote it in FIT.h5.
inline const SmallDFit& small_d_fit(const Family& f) {
  return f.fit.small_d;
}

// The S_d of a family whose LFO peak was not resolved in every seed ("" if none).
inline std::string unresolved_peaks(const Family& f) {
  std::string s;
  for (const auto& sd : f.sds)
    if (sd.peaks_resolved < sd.lfo_seeds)
      s += (s.empty() ? "" : ", ") + std::string("d = ") + fmt(sd.d) + " (" +
           std::to_string(sd.peaks_resolved) + "/" + std::to_string(sd.lfo_seeds) + ")";
  return s;
}

inline std::string family_label(const std::string& f) {
  return f == "quasi_elastic" ? "quasi-elastic" : f;
}

inline std::vector<Point> points(const Family& f, Value Sd::*q) {
  std::vector<Point> p;
  for (const auto& s : f.sds) p.push_back({s.d, (s.*q).v, (s.*q).err});
  return p;
}

inline std::string d_list(const Family& f) {
  std::string s;
  for (const auto& sd : f.sds) s += (s.empty() ? "" : ", ") + fmt(sd.d);
  return s;
}

// ---- each claim ------------------------------------------------------------------------------
// Every claim is make_claim(id, title, family, the paper's words, the criterion) plus the
// measurement: the text `measured`, the tested `value` and the `verdict`.

inline Claim claim_convergence(const Family& f) {
  Claim c = make_claim(
      "profiles_converge", "profiles converge as d -> 0", f.name,
      "\"Macroscopic fields are seen to converge in the limit d -> 0\" (Fig. 2; conclusions: "
      "\"seen to converge to a limit macroscopic state as d -> 0\")",
      "noise-corrected relative L2 distance of <phi(z)> and of <T*(z)> (where phi >= " +
          fmt(kPhiMinForT) + ") from the smallest d's profile never grows by more than " +
          fmt(kSigmas) +
          " combined standard errors from one d to the next smaller one (needs >= 3 "
          "diameters)");
  const auto dist = convergence(f);
  std::vector<Point> pp, pt;
  for (const auto& x : dist) {
    pp.push_back({x.d, x.phi.l2, x.phi.l2_err});
    pt.push_back({x.d, x.T.l2, x.T.l2_err});
  }
  std::string wp, wt;
  const Verdict vp = converges(pp, &wp), vt = converges(pt, &wt);
  std::string m = "phi:";
  for (const auto& p : pp) m += " " + pm(p.value, p.err, 3) + " (d=" + fmt(p.d) + ")";
  m += "; T*:";
  for (const auto& p : pt) m += " " + pm(p.value, p.err, 3) + " (d=" + fmt(p.d) + ")";
  if (!f.sds.empty()) m += "; reference d = " + fmt(f.sds.back().d);
  c.measured = m;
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

inline Claim claim_qe_faster(const Family* diss, const Family* qe) {
  Claim c = make_claim(
      "quasi_elastic_converges_faster",
      "quasi-elastic profiles converge faster than dissipative ones", "",
      "\"quasi-elastic systems show a much higher agreement as d is varied\"; \"the convergence "
      "considerably faster for lower energy dissipation\"",
      "at every d the two families share, both measured from the smallest d they share (same "
      "reference d), the quasi-elastic (noise-corrected) relative L2 distances of phi and T* are "
      "below the dissipative ones (supported); above them by more than " +
          fmt(kSigmas) +
          " combined standard errors at some d (not supported); otherwise inconclusive");
  // The common reference: the larger of the two smallest d, if both families have it.
  const double ref = diss && qe && !diss->sds.empty() && !qe->sds.empty()
                         ? std::max(diss->sds.back().d, qe->sds.back().d)
                         : 0;
  const auto has = [&](const Family* f) {
    return std::any_of(f->sds.begin(), f->sds.end(), [&](const Sd& s) { return s.d == ref; });
  };
  if (ref == 0 || !has(diss) || !has(qe)) {
    c.measured = "needs a smallest d that both families share";
    return c;
  }
  const auto a = convergence(down_to(*diss, ref)), b = convergence(down_to(*qe, ref));
  bool all_below = true, any_above = false;
  int common = 0;
  double worst = -1e300;
  for (const auto& x : a)
    for (const auto& y : b) {
      if (x.d != y.d) continue;
      ++common;
      const Distance* dd[2][2] = {{&x.phi, &y.phi}, {&x.T, &y.T}};
      for (auto& pair : dd) {
        const double diff = pair[1]->l2 - pair[0]->l2;
        const double e = std::hypot(pair[0]->l2_err, pair[1]->l2_err);
        worst = std::max(worst, diff);
        if (!(diff < 0)) all_below = false;
        if (diff > kSigmas * e) any_above = true;
      }
      c.measured += (c.measured.empty() ? "" : "; ") + std::string("d=") + fmt(x.d) + ": phi " +
                    fmt(y.phi.l2, 3) + " vs " + fmt(x.phi.l2, 3) + ", T* " + fmt(y.T.l2, 3) +
                    " vs " + fmt(x.T.l2, 3);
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

inline Claim claim_id_variation(const Family& f, bool dissipative) {
  const double lo = dissipative ? kIdVariationDissLo : kIdVariationQeLo;
  const double hi = dissipative ? kIdVariationDissHi : kIdVariationQeHi;
  Claim c = make_claim(
      "I_d_over_d_variation",
      dissipative ? "I_d/d varies by about 20 %" : "I_d/d varies by only about 5 %", f.name,
      dissipative
          ? "\"In dissipative systems deviations are of the order of ~20%\" (I_d/d, Fig. 3a)"
          : "\"while in quasi-elastic systems it is only ~5%\" (I_d/d, Fig. 3a)",
      "(max - min) / mean of I_d/d over d = " + d_list(f) + " in [" + fmt(100 * lo) + " %, " +
          fmt(100 * hi) + " %] (supported), outside by more than " + fmt(kSigmas) +
          " standard errors (not supported)");
  const auto v = variation(points(f, &Sd::I_d_over_d));
  c.value = v.value;
  c.measured = pm(100 * v.value, 100 * v.err, 3) + " % (max at d = " + fmt(v.d_max) +
               ", min at d = " + fmt(v.d_min) + ")";
  c.verdict = inside(v.value, v.err, lo, hi);
  return c;
}

inline Claim claim_variation_order(const Family* diss, const Family* qe) {
  Claim c =
      make_claim("I_d_over_d_variation_smaller_quasi_elastic",
                 "I_d/d varies less in the quasi-elastic family", "",
                 "\"The improvement for higher r suggests that the deviations stem from neglecting "
                 "higher order epsilon dependencies\" (I_d/d varies less for quasi-elastic)",
                 sign_criterion("variation(dissipative) - variation(quasi-elastic)", +1));
  if (!diss || !qe) {
    c.measured = "needs both families";
    return c;
  }
  const auto a = variation(points(*diss, &Sd::I_d_over_d));
  const auto b = variation(points(*qe, &Sd::I_d_over_d));
  c.value = a.value - b.value;
  c.measured = "dissipative " + pm(100 * a.value, 100 * a.err, 3) + " %, quasi-elastic " +
               pm(100 * b.value, 100 * b.err, 3) + " %";
  c.verdict = sign_verdict(c.value, std::hypot(a.err, b.err), +1);
  return c;
}

inline Claim claim_beta(const Family& f) {
  Claim c =
      make_claim("a0_sqrt_d", "a_0 ~ d^(1/2) at small d", f.name,
                 "\"a_0 ... is seen to be proportional to d^(1/2)\"; \"for d small enough, the "
                 "behaviour of a_0(d) is consistent with a sqrt(N) law\" (Fig. 4a)",
                 "free fit a_0 = C d^beta over d <= " + fmt(kSmallD) + ": |beta - " +
                     fmt(kBetaExpected) + "| <= " + fmt(kSigmas) + " standard errors");
  const auto s = small_d_fit(f);
  if (!s.ok) {
    c.measured = "no fit: " + s.why + "; all d: beta = " + pm(f.fit.beta.v, f.fit.beta.err, 3);
    return c;
  }
  c.value = s.beta.v;
  c.measured = "beta = " + pm(s.beta.v, s.beta.err, 3) + " over d = ";
  for (std::size_t i = 0; i < s.d.size(); ++i) c.measured += (i ? ", " : "") + fmt(s.d[i]);
  c.measured += " (" + fmt((s.beta.v - kBetaExpected) / s.beta.err, 2) +
                " sigma from 1/2); all d: beta = " + pm(f.fit.beta.v, f.fit.beta.err, 3);
  c.verdict = consistent_with(s.beta.v, s.beta.err, kBetaExpected);
  return c;
}

// A claim about the LFO peaks is inconclusive when lfo did not resolve the peak of every run.
inline void require_resolved_peaks(Claim& c, const Family& f) {
  if (const auto u = unresolved_peaks(f); !u.empty()) {
    c.measured += "; peaks not resolved (runs resolved / seeds): " + u;
    c.verdict = Verdict::inconclusive;
  }
}

inline Claim claim_omega(const Family& f) {
  Claim c = make_claim(
      "omega0_constant", "omega_0 independent of d", f.name,
      "\"the characteristic frequency omega_0 ... shows a roughly constant behaviour with "
      "d\" (Fig. 4b)",
      "log-log slope of omega_0 vs d (fit, all d) within " + fmt(kSigmas) +
          " standard errors of 0; inconclusive when lfo did not resolve the LFO peak of "
          "every run");
  c.value = f.fit.omega_slope.v;
  c.measured = "slope = " + pm(f.fit.omega_slope.v, f.fit.omega_slope.err, 3) +
               "; weighted mean omega_0 = " + pm(f.fit.omega_mean.v, f.fit.omega_mean.err, 4);
  c.verdict = consistent_with(f.fit.omega_slope.v, f.fit.omega_slope.err, 0.0);
  require_resolved_peaks(c, f);
  return c;
}

inline Claim claim_decades(const Family& f) {
  Claim c =
      make_claim("N_per_area_four_decades", "N/l^2 spans more than four decades", f.name,
                 "\"equivalent systems with a difference of more than four orders of magnitude in "
                 "N/l^2\"",
                 "log10(max N/l^2 / min N/l^2) over the family's S_d > " + fmt(kDecadesNl2));
  double lo = 1e300, hi = 0;
  for (const auto& s : f.sds) {
    lo = std::min(lo, s.n_per_area());
    hi = std::max(hi, s.n_per_area());
  }
  c.value = std::log10(hi / lo);
  c.measured =
      fmt(c.value, 3) + " decades (N/l^2 from " + fmt(lo, 4) + " to " + fmt(hi, 4) + " d_1^-2)";
  c.verdict = c.value > kDecadesNl2 ? Verdict::supported : Verdict::not_supported;
  return c;
}

inline Claim claim_steady(const Family& f) {
  Claim c = make_claim(
      "steady_state", "runs are steady (no z_cm drift)", f.name,
      "\"In steady states ...\" (every profile and LFO of the paper is of a steady state)",
      "for every S_d, the drift (mean z_cm of the window's last quarter minus its first "
      "quarter's, over seeds, in a_0) is within " +
          fmt(kDriftMax) + " a_0 of zero or within " + fmt(kSigmas) + " standard errors of it");
  const Sd* worst = nullptr;
  bool all = true;
  for (const auto& s : f.sds) {
    if (std::isnan(s.drift.v)) return c;  // an LFO file without the check: inconclusive
    all = all && steady(s.drift.v, s.drift.err);
    if (!worst || std::abs(s.drift.v) > std::abs(worst->drift.v)) worst = &s;
  }
  if (!worst) return c;
  c.value = worst->drift.v;
  c.measured =
      "largest drift " + pm(worst->drift.v, worst->drift.err, 3) + " a_0 at d = " + fmt(worst->d);
  c.verdict = all ? Verdict::supported : Verdict::not_supported;
  return c;
}

// Beyond the paper: the phi distance of each S_d from its continuum solution
// (floor-temperature mode) keeps falling as d -> 0 (the test of the Fig. 6 convergence claims).
inline Claim claim_approaches_continuum(const Family& f) {
  Claim c =
      make_claim("approaches_continuum", "profiles approach the continuum solution", f.name,
                 "(beyond the paper) the profiles tend to the solution of the hydrodynamic "
                 "equations (the paper's eqs. 3) as d -> 0",
                 "the L2 distance of <phi(z)> from the continuum solution (measured floor T) does "
                 "not grow by more than " +
                     fmt(kSigmas) + " standard errors at any step towards smaller d");
  std::vector<Point> p;
  for (const auto& x : continuum_distances(f))
    if (x.mode == "floor_T") p.push_back({x.d, x.phi.l2, x.phi.l2_err});
  if (p.size() < 2) {
    c.measured = std::to_string(p.size()) + " S_d with a converged continuum solution";
    return c;
  }
  std::string worst;
  c.verdict = converges(p, &worst);
  c.value = p.back().value;
  c.measured = "distance " + fmt(p.front().value, 3) + " at d = " + fmt(p.front().d) + ", " +
               fmt(p.back().value, 3) + " at d = " + fmt(p.back().d) + "; " + worst;
  return c;
}

inline Claim claim_closure(const Family& f) {
  Claim c = make_claim(
      "energy_closure", "energy closure J_in = I_d", f.name,
      "\"In steady states the injected energy is equal to the total dissipated energy\" "
      "(eq. 7: J_in = I_d)",
      "largest |J_in - I_d| / I_d over the S_d <= " + fmt(100 * kClosureMax) +
          " % (not supported when above by more than " + fmt(kSigmas) + " standard errors)");
  const Sd* worst = nullptr;
  for (const auto& s : f.sds)
    if (!worst || s.closure.v > worst->closure.v) worst = &s;
  if (!worst) return c;
  c.value = worst->closure.v;
  c.measured =
      pm(100 * worst->closure.v, 100 * worst->closure.err, 3) + " % at d = " + fmt(worst->d);
  c.verdict = inside(worst->closure.v, worst->closure.err, 0, kClosureMax);
  return c;
}

// The claims on how a quantity changes from the largest to the smallest d: the sign test of
// (value at the smallest d) - (value at the largest d) (sign_criterion, sign_verdict).
inline void judge_change(Claim& c, const std::vector<Point>& p, int sign) {
  const auto ch = change_to_small_d(p);
  c.value = ch.value;
  c.verdict = sign_verdict(ch.value, ch.err, sign);
}

inline Claim claim_peaks_sharpen(const Family& f) {
  Claim c = make_claim(
      "lfo_peaks_sharpen", "LFO peaks sharpen as d -> 0", f.name,
      "\"z_cm(t) is seen to become ... closer to a harmonic oscillation with a clearly "
      "defined frequency as d -> 0, as increasingly steep peaks in the Fourier "
      "transforms indicate (not shown)\"",
      sign_criterion("Q = omega_0 / FWHM at the smallest d minus Q at the largest d", +1));
  const auto p = points(f, &Sd::Q);
  if (!p.empty()) c.measured = largest_to_smallest("Q", p.front(), p.back(), 3);
  judge_change(c, p, +1);
  require_resolved_peaks(c, f);
  return c;
}

inline Claim claim_T_rises(const Family& f) {
  Claim c =
      make_claim("T_tot_rises", "T*_tot rises as d -> 0", f.name,
                 "\"<T*(z)> presents a twofold increase accompanied by a rising total temperature "
                 "T*_t as d -> 0\"; \"in the former [dissipative] case quantities increase as "
                 "d -> 0\" (Fig. 3b)",
                 sign_criterion("T*_tot at the smallest d minus T*_tot at the largest d", +1));
  const auto p = points(f, &Sd::T_tot);
  if (!p.empty()) c.measured = largest_to_smallest("T*_tot", p.front(), p.back());
  judge_change(c, p, +1);
  return c;
}

inline Claim claim_phi_max_decreases(const Family& f) {
  Claim c =
      make_claim("phi_max_decreases", "max phi decreases as d -> 0", f.name,
                 "\"the maximum of <phi(z)> also decreases slightly as d -> 0\" (Fig. 2)",
                 sign_criterion("max phi at the smallest d minus max phi at the largest d", -1));
  std::vector<Point> p;
  for (const auto& s : f.sds) {
    const auto it = std::max_element(s.phi.y.begin(), s.phi.y.end());
    p.push_back({s.d, *it, s.phi.err[static_cast<std::size_t>(it - s.phi.y.begin())]});
  }
  if (p.size() >= 2) c.measured = largest_to_smallest("max phi", p.front(), p.back());
  judge_change(c, p, -1);
  return c;
}

inline const Family* find_family(const Study& s, const std::string& name) {
  for (const auto& f : s.families)
    if (f.name == name) return &f;
  return nullptr;
}

// Every claim, in the order of the report. Families other than the two of the paper get the
// per-family claims with the quasi-elastic band for I_d/d only when named quasi_elastic.
inline std::vector<Claim> evaluate_claims(const Study& s) {
  std::vector<Claim> out;
  const Family* diss = find_family(s, "dissipative");
  const Family* qe = find_family(s, "quasi_elastic");
  for (const auto& f : s.families) out.push_back(claim_convergence(f));
  out.push_back(claim_qe_faster(diss, qe));
  for (const auto& f : s.families)
    if (f.name == "dissipative" || f.name == "quasi_elastic")
      out.push_back(claim_id_variation(f, f.name == "dissipative"));
  out.push_back(claim_variation_order(diss, qe));
  if (diss) out.push_back(claim_T_rises(*diss));
  if (diss) out.push_back(claim_phi_max_decreases(*diss));
  for (const auto& f : s.families) out.push_back(claim_beta(f));
  for (const auto& f : s.families) out.push_back(claim_omega(f));
  for (const auto& f : s.families) out.push_back(claim_peaks_sharpen(f));
  for (const auto& f : s.families) out.push_back(claim_decades(f));
  for (const auto& f : s.families) out.push_back(claim_closure(f));
  for (const auto& f : s.families) out.push_back(claim_steady(f));
  for (const auto& f : s.families)  // only where the study ran the continuum stage
    if (std::any_of(f.sds.begin(), f.sds.end(), [](const Sd& x) { return !x.continuum.empty(); }))
      out.push_back(claim_approaches_continuum(f));
  return out;
}

}  // namespace render
