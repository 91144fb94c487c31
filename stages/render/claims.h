// The paper's claims as tests fixed in advance: each claim quotes the sentence it
// tests, states its criterion with the constants below, and turns measured numbers into a
// verdict. Pure functions, no I/O; render/main.cpp feeds them the study's numbers.
//
// Two kinds of criterion, both with the same "two standard errors" tolerance kSigmas:
//   consistent-with-value  |x - v| <= kSigmas * err            -> supported, else not supported
//                          (inconclusive when err is not a positive finite number)
//   inside-a-range R       x in R                              -> supported
//                          x outside R by more than kSigmas err -> not supported
//                          otherwise (outside, but within errors) -> inconclusive
// A sign test (sign_verdict) is a range test with one infinite bound, inconclusive at exactly 0.
// Every claim is built by make_claim from its fixed text; render/evaluate.h measures it.
// Profile distances (the convergence claims) are relative L2 distances on the smallest d's grid,
// corrected for the part the profiles' own errors add (profile_distance).
#pragma once
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "analysis/lfo.h"
#include "core/number_text.h"

namespace render {

// ---- criteria, fixed before looking at the data ----------------------------------------------
inline constexpr double kSigmas = 2.0;  // tolerance of every criterion, in standard errors
// "In dissipative systems deviations are of the order of ~20%": (max - min) / mean of I_d / d
// over d within a factor two of 20 %.
inline constexpr double kIdVariationDissLo = 0.10, kIdVariationDissHi = 0.40;
// "while in quasi-elastic systems it is only ~5%": at most twice 5 %.
inline constexpr double kIdVariationQeLo = 0.0, kIdVariationQeHi = 0.10;
// "for d small enough, the behaviour of a_0(d) is consistent with a sqrt(N) law": the free fit
// a_0 = C d^beta over the diameters d <= kSmallD.
inline constexpr double kBetaExpected = 0.5;
inline constexpr double kSmallD = analysis::kSmallD;
// "equivalent systems with a difference of more than four orders of magnitude in N/l^2".
inline constexpr double kDecadesNl2 = 4.0;
// "In steady states the injected energy is equal to the total dissipated energy": the largest
// energy closure |J_in - I_d| / I_d over the S_d at most 5 %.
inline constexpr double kClosureMax = 0.05;
// Every claim assumes steady states. lfo measures each run's drift, the z_cm mean of the last
// quarter of its window minus that of the first, in units of its a_0; an S_d is steady when the
// mean over seeds is within kDriftMax of zero, or within kSigmas standard errors of it. (For a
// stationary series one run's drift is ~0.5 a_0 of noise with quarters of 50 time units; the
// lattice-started small-d runs of the first paper run drifted by 2 to 3 a_0, all seeds alike.)
inline constexpr double kDriftMax = 0.5;

inline bool steady(double drift, double err) {
  return std::abs(drift) <= kDriftMax || (std::isfinite(err) && std::abs(drift) <= kSigmas * err);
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
  std::string measured;                                     // the numbers, as text
  double value = std::numeric_limits<double>::quiet_NaN();  // the tested number (JSON summary)
  Verdict verdict = Verdict::inconclusive;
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

// |x - v| <= kSigmas err
inline Verdict consistent_with(double x, double err, double v) {
  if (!std::isfinite(x) || !std::isfinite(err) || !(err > 0)) return Verdict::inconclusive;
  return std::abs(x - v) <= kSigmas * err ? Verdict::supported : Verdict::not_supported;
}

// x in [lo, hi] (either bound may be infinite)
inline Verdict inside(double x, double err, double lo, double hi) {
  if (!std::isfinite(x)) return Verdict::inconclusive;
  if (x >= lo && x <= hi) return Verdict::supported;
  const double gap = x < lo ? lo - x : x - hi;
  const double e = std::isfinite(err) ? std::abs(err) : std::numeric_limits<double>::infinity();
  return gap > kSigmas * e ? Verdict::not_supported : Verdict::inconclusive;
}

// The sign tests of a difference x (sign +1: x > 0 expected, -1: x < 0): x has the expected
// sign (supported), the other sign by more than kSigmas err (not supported); otherwise, and when
// x is exactly 0, inconclusive.
inline std::string sign_criterion(const std::string& x, int sign) {
  return x + (sign > 0 ? " > 0 (supported), < 0" : " < 0 (supported), > 0") + " by more than " +
         fmt(kSigmas) + " standard errors (not supported)";
}
inline Verdict sign_verdict(double x, double err, int sign) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (x == 0) return Verdict::inconclusive;
  return sign > 0 ? inside(x, err, 0, inf) : inside(x, err, -inf, 0);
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

struct Point {  // a value with its error at one diameter
  double d = 0, value = 0, err = 0;
};

// "<name> = a ± err (d = a.d) -> b ± err (d = b.d)": a quantity at two diameters.
inline std::string largest_to_smallest(const std::string& name, const Point& a, const Point& b,
                                       int digits = 4) {
  return name + " = " + pm(a.value, a.err, digits) + " (d = " + fmt(a.d) + ") -> " +
         pm(b.value, b.err, digits) + " (d = " + fmt(b.d) + ")";
}

// Distances ordered by decreasing d (the smallest d, the reference, excluded). Supported when
// every step towards smaller d does not grow by more than kSigmas combined errors; inconclusive
// with fewer than two distances.
inline Verdict converges(const std::vector<Point>& dist, std::string* worst = nullptr) {
  if (dist.size() < 2) return Verdict::inconclusive;
  Verdict v = Verdict::supported;
  double worst_pull = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < dist.size(); ++i) {
    const auto& a = dist[i];
    const auto& b = dist[i + 1];
    const double e = std::hypot(a.err, b.err);
    if (!std::isfinite(a.value) || !std::isfinite(b.value)) return Verdict::inconclusive;
    const double pull = e > 0 ? (b.value - a.value) / e : (b.value > a.value ? 1e300 : -1e300);
    if (pull > worst_pull) {
      worst_pull = pull;
      if (worst)
        *worst = "largest growth d = " + fmt(a.d) + " -> " + fmt(b.d) + ": " + fmt(a.value, 3) +
                 " -> " + fmt(b.value, 3) + " (" + fmt(pull, 2) + " sigma)";
    }
    if (b.value > a.value + kSigmas * e) v = Verdict::not_supported;
  }
  return v;
}

// Variation (max - min) / mean over d and its error sqrt(err_max^2 + err_min^2) / mean.
struct Variation {
  double value = std::numeric_limits<double>::quiet_NaN(), err = value;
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
