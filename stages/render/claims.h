// The paper's claims as tests fixed in advance (docs/CLAIMS.md): each claim quotes the sentence
// it tests, states its criterion with the constants below, and turns measured numbers into a
// verdict. Pure functions, no I/O; render/main.cpp feeds them the study's numbers.
//
// The criteria are versioned (Criteria): version 2, the default, tolerates t95(nu) standard
// errors (Student's t for the degrees of freedom nu of each error; a fit's error includes its
// Birge ratio) and tests trends over every d of their range; version 1, the criteria of the
// earlier reports, tolerates 2 standard errors (fits' quoted errors alone) and compares end
// points. Both are evaluated on the same numbers; the report shows both verdicts.
//   consistent-with-value  |x - v| <= k err                    -> supported, else not supported
//   inside-a-range R       x in R                              -> supported
//                          x outside R by more than k err      -> not supported
//                          otherwise (outside, but within errors) -> inconclusive
// with k the tolerance; every test is inconclusive when its error (or k) is not a finite number.
// A sign test (sign_verdict) is a range test with one infinite bound, inconclusive at exactly 0.
// Every claim is built by make_claim from its fixed text; render/evaluate.h measures it.
// Profile distances (the convergence claims) are relative L2 distances on the smallest d's grid,
// corrected for the part the profiles' own errors add (profile_distance).
#pragma once
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "analysis/lfo.h"
#include "analysis/powerlaw_fit.h"
#include "analysis/statistics.h"
#include "core/number_text.h"

namespace render {

// One version of the criteria of docs/CLAIMS.md.
struct Criteria {
  int version = 3;
  bool student = true;      // tolerance t95(nu); else kSigmasV1 for every error
  bool birge = true;        // fits' errors with their Birge ratio; else the quoted errors alone
  bool trends = true;       // trends by slope and steps over every d; else by the end points
  double small_d = 0.5;     // "for small d": d <= small_d (the a_0 fit)
  double converge_d = 0.5;  // profiles_converge over d <= converge_d (infinite: every d)
  bool oscillator = true;   // omega_0 and Q of the oscillator model; else of the Welch peak
  // Version 3: a "steady", "constant" or "consistent with" claim needs its t95 interval inside
  // a stated band (bounded_verdict), not only the absence of a significant deviation; the
  // oscillator claims use the means over converged fits (inconclusive where an S_d has none)
  // instead of requiring every fit to converge; the N/l^2 span is inconclusive where the
  // study's diameters cannot reach it.
  bool bounded = true;
};
inline constexpr double kSigmasV1 = 2.0;
inline constexpr Criteria kCriteriaV3{};
inline constexpr Criteria kCriteriaV2{2, true, true, true, 0.5, 0.5, true, false};
inline constexpr Criteria kCriteriaV1{
    1, false, false, false, 1.0, std::numeric_limits<double>::infinity(), false, false};
// Every version, oldest first; the last is the current one, the report shows each claim's
// verdict under it and under each earlier one.
inline constexpr Criteria kCriteria[] = {kCriteriaV1, kCriteriaV2, kCriteriaV3};
inline constexpr int kCurrentVersion = 3;

// The tolerance in standard errors of an error with `dof` degrees of freedom (NaN when version 2
// has no degree of freedom to go on: every test with it is inconclusive).
inline double tolerance(const Criteria& c, double dof) {
  if (!c.student) return kSigmasV1;
  return dof >= 1 ? analysis::student_t95(dof) : std::numeric_limits<double>::quiet_NaN();
}

// ---- criteria, fixed before looking at the data ----------------------------------------------
// "In dissipative systems deviations are of the order of ~20%": (max - min) / mean of I_d / d
// over d within a factor two of 20 %.
inline constexpr double kIdVariationDissLo = 0.10, kIdVariationDissHi = 0.40;
// "while in quasi-elastic systems it is only ~5%": at most twice 5 %.
inline constexpr double kIdVariationQeLo = 0.0, kIdVariationQeHi = 0.10;
// "for d small enough, the behaviour of a_0(d) is consistent with a sqrt(N) law": the free fit
// a_0 = C d^beta over the diameters d <= Criteria::small_d.
inline constexpr double kBetaExpected = 0.5;
// "equivalent systems with a difference of more than four orders of magnitude in N/l^2".
inline constexpr double kDecadesNl2 = 4.0;
// "In steady states the injected energy is equal to the total dissipated energy": the largest
// energy closure |J_in - I_d| / I_d over the S_d at most 5 %.
inline constexpr double kClosureMax = 0.05;
// Every claim assumes steady states. lfo measures each run's drift, the z_cm mean of the last
// quarter of its window minus that of the first, in units of its a_0; an S_d is steady when the
// mean over seeds is within kDriftMax of zero, or within k (the tolerance) standard errors of it.
// (For a stationary series one run's drift is ~0.5 a_0 of noise with quarters of 50 time units; the
// lattice-started small-d runs of the first paper run drifted by 2 to 3 a_0, all seeds alike.)
inline constexpr double kDriftMax = 0.5;

// Version 3: the upper end of the t95 interval of |drift| / a_0 must lie below kDriftBound.
// Why 1: a drift D between the window's first and last quarters is a ramp of about 4/3 D over
// the window, whose variance (4/3 D)^2 / 12 = 0.15 D^2 adds at most 7 % to a_0 for D <= 1 a_0,
// within the range of a_0's seed-to-seed errors in the paper study (1 to 22 %); the oscillator
// model puts such a ramp into its slow term anyway, so a drift below 1 a_0 cannot pass for
// oscillation.
inline constexpr double kDriftBound = 1.0;
// Version 3: "roughly constant" omega_0: the t95 interval of its log-log slope inside
// [-kOmegaSlopeBound, kOmegaSlopeBound]. Over the paper's d = 2 to 1/16 (a factor 32) a slope of
// 0.1 changes omega_0 by a factor 32^0.1 = 1.41, about +-17 % around its mean: more would not
// be "roughly constant".
inline constexpr double kOmegaSlopeBound = 0.1;
// Version 3: "consistent with a sqrt(N) law": the t95 interval of beta inside 1/2 +-
// kBetaBound, i.e. the data tell beta = 1/2 from 1/4 and from 3/4 (a weaker and a stronger
// power of N).
inline constexpr double kBetaBound = 0.25;

// The bounded test of version 3 for a quantity x expected near 0 (|x| <= bound): supported when
// the whole t95 interval lies inside, |x| + k err <= bound; otherwise not supported when x
// differs from 0 significantly (|x| > k err); otherwise inconclusive (the interval is too wide
// to tell). Inconclusive without a finite error or tolerance (bounded_verdict, below).

inline bool steady(double drift, double err, double k) {
  return std::abs(drift) <= kDriftMax ||
         (std::isfinite(err) && std::isfinite(k) && std::abs(drift) <= k * err);
}
// T*(z) differences are compared only where both profiles have phi >= kPhiMinForT (above the
// column T* is undefined and very noisy).
inline constexpr double kPhiMinForT = 0.01;

enum class Verdict { supported, not_supported, inconclusive };

inline const char* verdict_name(Verdict v) {
  // In the order of the enumerators.
  static constexpr const char* kNames[] = {"supported", "not supported", "inconclusive"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(Verdict::inconclusive) + 1);
  return kNames[static_cast<std::size_t>(v)];
}

// Report text of a number (core::number_text), with the report's words for non-finite values.
inline std::string fmt(double x, int digits = 4) {
  if (!std::isfinite(x)) return std::isnan(x) ? "n/a" : (x > 0 ? "inf" : "-inf");
  return core::number_text(x, digits);
}
inline std::string pm(double x, double err, int digits = 4) {
  return fmt(x, digits) + " ± " + fmt(err, 2);
}

struct Claim {
  std::string id;        // short key, e.g. "beta_half"
  std::string family;    // "" when the claim spans families
  std::string title;     // a few words for the summary
  std::string sentence;  // the paper's words
  std::string criterion;
  std::string range;                                        // the diameters it is tested over
  std::string measured;                                     // the numbers, as text
  double value = std::numeric_limits<double>::quiet_NaN();  // the tested number (JSON summary)
  Verdict verdict = Verdict::inconclusive;  // under the current version (kCurrentVersion)
  // The same numbers under the earlier versions: earlier[v - 1] is version v's verdict and the
  // number it tests, for v = 1 .. kCurrentVersion - 1.
  struct Earlier {
    Verdict verdict = Verdict::inconclusive;
    double value = std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<Earlier> earlier;
};

// A claim with its fixed text, not yet measured (verdict inconclusive, value NaN).
inline Claim make_claim(std::string id, std::string title, std::string family, std::string sentence,
                        std::string criterion) {
  Claim c;
  c.id = std::move(id);
  c.family = std::move(family);
  c.title = std::move(title);
  c.sentence = std::move(sentence);
  c.criterion = std::move(criterion);
  return c;
}

// |x - v| <= k err
inline Verdict consistent_with(double x, double err, double v, double k) {
  if (!std::isfinite(x) || !std::isfinite(err) || !(err > 0) || !std::isfinite(k))
    return Verdict::inconclusive;
  return std::abs(x - v) <= k * err ? Verdict::supported : Verdict::not_supported;
}

// The bounded test of version 3 (kDriftBound above).
inline Verdict bounded_verdict(double x, double err, double k, double bound) {
  if (!std::isfinite(x) || !std::isfinite(err) || !std::isfinite(k)) return Verdict::inconclusive;
  if (std::abs(x) + k * err <= bound) return Verdict::supported;
  return std::abs(x) > k * err ? Verdict::not_supported : Verdict::inconclusive;
}

// x in [lo, hi] (either bound may be infinite)
inline Verdict inside(double x, double err, double lo, double hi, double k) {
  if (!std::isfinite(x)) return Verdict::inconclusive;
  if (x >= lo && x <= hi) return Verdict::supported;
  const double gap = x < lo ? lo - x : x - hi;
  const double e = std::isfinite(err) && std::isfinite(k) ? k * std::abs(err)
                                                          : std::numeric_limits<double>::infinity();
  return gap > e ? Verdict::not_supported : Verdict::inconclusive;
}

// The tolerance as words: "2 standard errors" (version 1) or "t95(nu) standard errors".
inline std::string tolerance_text(const Criteria& c) {
  return c.student ? "t95(nu) standard errors" : fmt(kSigmasV1) + " standard errors";
}

// The sign tests of a difference x (sign +1: x > 0 expected, -1: x < 0): x has the expected
// sign (supported), the other sign by more than k err (not supported); otherwise, and when x
// is exactly 0, inconclusive.
inline std::string sign_criterion(const std::string& x, int sign, const Criteria& c) {
  return x + (sign > 0 ? " > 0 (supported), < 0" : " < 0 (supported), > 0") + " by more than " +
         tolerance_text(c) + " (not supported)";
}
inline Verdict sign_verdict(double x, double err, int sign, double k) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (x == 0) return Verdict::inconclusive;
  return sign > 0 ? inside(x, err, 0, inf, k) : inside(x, err, -inf, 0, k);
}

// ---- profile distances -----------------------------------------------------------------------

struct Profile {
  std::vector<double> z, y, err;  // slab centres (increasing), value, standard error
};

// Linear interpolation of p at z; `outside` beyond the last centre, the first value below the
// first centre (the floor region, where a coarser grid starts lower).
inline double interpolate(const Profile& p, double z, double outside, double* err = nullptr) {
  const auto& Z = p.z;
  if (Z.empty() || z > Z.back() + 1e-9) {
    if (err) *err = 0;
    return outside;
  }
  if (z <= Z.front()) {
    if (err) *err = p.err.front();
    return p.y.front();
  }
  const auto it = std::upper_bound(Z.begin(), Z.end(), z);
  const auto k = static_cast<std::size_t>(it - Z.begin());
  if (k >= Z.size()) {
    if (err) *err = p.err.back();
    return p.y.back();
  }
  const double w = (z - Z[k - 1]) / (Z[k] - Z[k - 1]);
  if (err) *err = (1 - w) * p.err[k - 1] + w * p.err[k];
  return (1 - w) * p.y[k - 1] + w * p.y[k];
}

struct Distance {
  double l2 = 0, l2_err = 0;  // noise-corrected relative L2 distance and its error (below)
  double l2_raw = 0;          // ||a - ref||_2 / ||ref||_2 as measured
  double max = 0;             // max |a - ref| / max |ref|
  double noise = 0;           // sqrt(sum (err_a^2 + err_ref^2)) / ||ref||_2: the noise floor
  int points = 0;
};

// Relative distance of profile a from ref on ref's grid, over the points where mask (if given)
// is true; a is interpolated (0 above its column). With Delta_k = a_k - ref_k and s_k^2 the sum
// of both squared errors, the noise adds sum s_k^2 to sum Delta_k^2 on average, so
//   l2 = sqrt(max(sum Delta^2 - sum s^2, 0)) / ||ref||_2,
// and sum Delta^2 has the variance sum (4 Delta^2 s^2 + 2 s^4) (independent Gaussian errors):
//   l2_err = sd / (2 sqrt(D2) ||ref||) with D2 the corrected sum, or sqrt(sd) / ||ref|| when D2
//   is within one sd of zero. Neighbouring slabs are correlated, so this is a rough error.
inline Distance profile_distance(const Profile& a, const Profile& ref,
                                 const std::vector<bool>* mask = nullptr) {
  double s2 = 0, r2 = 0, var = 0, var4 = 0, num_var = 0, dmax = 0, rmax = 0;
  Distance d;
  for (std::size_t k = 0; k < ref.z.size(); ++k) {
    if (mask && !(*mask)[k]) continue;
    double ea = 0;
    const double va = interpolate(a, ref.z[k], 0.0, &ea);
    const double dk = va - ref.y[k];
    const double sk = ea * ea + ref.err[k] * ref.err[k];
    s2 += dk * dk;
    r2 += ref.y[k] * ref.y[k];
    var += sk;
    var4 += sk * sk;
    num_var += dk * dk * sk;
    dmax = std::max(dmax, std::abs(dk));
    rmax = std::max(rmax, std::abs(ref.y[k]));
    ++d.points;
  }
  if (d.points == 0 || !(r2 > 0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan, nan, d.points};
  }
  const double m = std::sqrt(r2);
  const double d2 = std::max(s2 - var, 0.0);
  const double sd = std::sqrt(4 * num_var + 2 * var4);
  d.l2_raw = std::sqrt(s2) / m;
  d.l2 = std::sqrt(d2) / m;
  d.l2_err = d2 > sd ? sd / (2 * std::sqrt(d2) * m) : std::sqrt(sd) / m;
  d.max = dmax / rmax;
  d.noise = std::sqrt(var) / m;
  return d;
}

// Where both phi profiles (on ref's grid) are at least kPhiMinForT.
inline std::vector<bool> dense_mask(const Profile& phi_a, const Profile& phi_ref) {
  std::vector<bool> m(phi_ref.z.size());
  for (std::size_t k = 0; k < m.size(); ++k)
    m[k] = phi_ref.y[k] >= kPhiMinForT && interpolate(phi_a, phi_ref.z[k], 0.0) >= kPhiMinForT;
  return m;
}

// ---- the claims ------------------------------------------------------------------------------

struct Point {  // a value with its error (of dof degrees of freedom) at one diameter
  double d = 0, value = 0, err = 0;
  double dof = std::numeric_limits<double>::quiet_NaN();
};

// The tolerance of the difference b - a of two independent points (Welch-Satterthwaite dof).
inline double step_tolerance(const Criteria& c, const Point& a, const Point& b) {
  const double e[2] = {a.err, b.err}, n[2] = {a.dof, b.dof};
  if (!c.student) return kSigmasV1;
  if (!(a.dof >= 1) || !(b.dof >= 1)) return std::numeric_limits<double>::quiet_NaN();
  return tolerance(c, analysis::combined_dof(e, n));
}

// "<name> = a ± err (d = a.d) -> b ± err (d = b.d)": a quantity at two diameters.
inline std::string largest_to_smallest(const std::string& name, const Point& a, const Point& b,
                                       int digits = 4) {
  return name + " = " + pm(a.value, a.err, digits) + " (d = " + fmt(a.d) + ") -> " +
         pm(b.value, b.err, digits) + " (d = " + fmt(b.d) + ")";
}

// Distances ordered by decreasing d (the smallest d, the reference, excluded). Supported when
// every step towards smaller d does not grow by more than the tolerance of its combined error;
// inconclusive with fewer than two distances, or a step without a finite tolerance.
inline Verdict converges(const std::vector<Point>& dist, const Criteria& crit,
                         std::string* worst = nullptr) {
  if (dist.size() < 2) return Verdict::inconclusive;
  Verdict v = Verdict::supported;
  double worst_pull = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < dist.size(); ++i) {
    const auto& a = dist[i];
    const auto& b = dist[i + 1];
    const double e = std::hypot(a.err, b.err);
    const double k = step_tolerance(crit, a, b);
    if (!std::isfinite(a.value) || !std::isfinite(b.value) || !std::isfinite(k))
      return Verdict::inconclusive;
    const double pull = e > 0 ? (b.value - a.value) / e : (b.value > a.value ? 1e300 : -1e300);
    if (pull > worst_pull) {
      worst_pull = pull;
      if (worst)
        *worst = "largest growth d = " + fmt(a.d) + " -> " + fmt(b.d) + ": " + fmt(a.value, 3) +
                 " -> " + fmt(b.value, 3) + " (" + fmt(pull, 2) + " sigma)";
    }
    if (b.value > a.value + k * e) v = Verdict::not_supported;
  }
  return v;
}

// The trend of q(d) towards small d over points ordered by decreasing d (sign +1: q rises as
// d -> 0, -1: falls), by (a) the log-log slope b of the weighted fit q = C d^b (Birge-scaled,
// dof n - 2), expected of sign -sign, and (b) every step to the next smaller d, none against the
// trend by more than its tolerance. Supported: (a) significant and (b) holds; not supported: the
// slope significant the other way, or a step against the trend beyond its tolerance; otherwise
// inconclusive, also with fewer than 3 points or values that are not > 0.
struct Trend {
  Verdict verdict = Verdict::inconclusive;
  double slope = std::numeric_limits<double>::quiet_NaN(), slope_err = slope, chi2_dof = slope;
  std::string text;  // the slope and the worst step, for the report
};
inline Trend trend(const std::vector<Point>& p, int sign, const Criteria& crit) {
  Trend t;
  if (p.size() < 3) {
    t.text = std::to_string(p.size()) + " diameters, need 3";
    return t;
  }
  std::vector<double> d, q, e;
  for (const auto& x : p) {
    if (!(x.value > 0) || !(x.err > 0)) {
      t.text = "a value or error not > 0 at d = " + fmt(x.d);
      return t;
    }
    d.push_back(x.d), q.push_back(x.value), e.push_back(x.err);
  }
  const auto f = analysis::fit_power_law(d, q, e);
  t.slope = f.beta, t.slope_err = f.beta_err, t.chi2_dof = f.chi2_dof;
  const double k = tolerance(crit, f.dof);
  // Rising towards small d is a negative exponent: x = -sign b > 0 along the trend, and it
  // counts only when significant.
  const double x = -sign * f.beta;
  const Verdict by_slope = !std::isfinite(k) || !std::isfinite(f.beta_err) ? Verdict::inconclusive
                           : x > k * f.beta_err                            ? Verdict::supported
                           : x < -k * f.beta_err                           ? Verdict::not_supported
                                                                           : Verdict::inconclusive;
  double worst = std::numeric_limits<double>::infinity();
  bool step_against = false;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double e2 = std::hypot(p[i].err, p[i + 1].err);
    const double pull = sign * (p[i + 1].value - p[i].value) / e2;  // > 0 along the trend
    const double ks = step_tolerance(crit, p[i], p[i + 1]);
    if (std::isfinite(ks) && pull < -ks) step_against = true;
    if (pull < worst) {
      worst = pull;
      t.text = "worst step d = " + fmt(p[i].d) + " -> " + fmt(p[i + 1].d) + ": " + fmt(pull, 2) +
               " sigma along the trend";
    }
  }
  t.text = "log-log slope " + pm(f.beta, f.beta_err, 3) + " (chi2/dof " + fmt(f.chi2_dof, 3) +
           "); " + t.text;
  if (step_against || by_slope == Verdict::not_supported)
    t.verdict = Verdict::not_supported;
  else
    t.verdict = by_slope;
  return t;
}

// Variation (max - min) / mean over d and its error sqrt(err_max^2 + err_min^2) / mean.
struct Variation {
  double value = std::numeric_limits<double>::quiet_NaN(), err = value;
  double dof = value;           // of err (Welch-Satterthwaite over the two points)
  double d_max = 0, d_min = 0;  // the diameters of the largest and the smallest value
};
inline Variation variation(const std::vector<Point>& p) {
  Variation v;
  if (p.size() < 2) return v;
  double mean = 0;
  std::size_t hi = 0, lo = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mean += p[i].value;
    if (p[i].value > p[hi].value) hi = i;
    if (p[i].value < p[lo].value) lo = i;
  }
  mean /= static_cast<double>(p.size());
  v.value = (p[hi].value - p[lo].value) / mean;
  v.err = std::hypot(p[hi].err, p[lo].err) / mean;
  const double e[2] = {p[hi].err, p[lo].err}, n[2] = {p[hi].dof, p[lo].dof};
  v.dof = p[hi].dof >= 1 && p[lo].dof >= 1 ? analysis::combined_dof(e, n)
                                           : std::numeric_limits<double>::quiet_NaN();
  v.d_max = p[hi].d;
  v.d_min = p[lo].d;
  return v;
}

// The difference (smallest d) - (largest d) of a quantity and its error.
inline Point change_to_small_d(const std::vector<Point>& p) {
  Point out{0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  if (p.size() < 2) return out;
  const auto [mn, mx] = std::minmax_element(
      p.begin(), p.end(), [](const Point& a, const Point& b) { return a.d < b.d; });
  out.value = mn->value - mx->value;
  out.err = std::hypot(mn->err, mx->err);
  return out;
}

}  // namespace render
