#include "claims/series.h"

#include <algorithm>
#include <cmath>

#include "analysis/powerlaw_fit.h"
#include "analysis/statistics.h"
#include "claims/text.h"

namespace claims {

double step_tolerance(const Criteria& c, const Point& a, const Point& b) {
  const double e[2] = {a.err, b.err}, n[2] = {a.dof, b.dof};
  if (!c.student) return kSigmasV1;
  if (!(a.dof >= 1) || !(b.dof >= 1)) return std::numeric_limits<double>::quiet_NaN();
  return tolerance(c, analysis::combined_dof(e, n));
}

std::string largest_to_smallest(const std::string& name, const Point& a, const Point& b,
                                int digits) {
  return name + " = " + pm(a.value, a.err, digits) + " (d = " + fmt(a.d) + ") -> " +
         pm(b.value, b.err, digits) + " (d = " + fmt(b.d) + ")";
}

Verdict converges(const std::vector<Point>& dist, const Criteria& crit, std::string* worst) {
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

Trend trend(const std::vector<Point>& p, int sign, const Criteria& crit) {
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

Variation variation(const std::vector<Point>& p) {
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

Point change_to_small_d(const std::vector<Point>& p) {
  Point out{0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  if (p.size() < 2) return out;
  const auto [mn, mx] = std::minmax_element(
      p.begin(), p.end(), [](const Point& a, const Point& b) { return a.d < b.d; });
  out.value = mn->value - mx->value;
  out.err = std::hypot(mn->err, mx->err);
  return out;
}

double pair_t95(const Point& a, const Point& b) {
  return step_tolerance(kCurrent, a, b);
}

Estimate local_slope(const Point& a, const Point& b) {
  const double L = std::log(b.d / a.d), ra = a.err / a.value, rb = b.err / b.value;
  return {std::log(b.value / a.value) / L, std::hypot(ra, rb) / std::abs(L),
          pair_t95({a.d, 0, ra, a.dof}, {b.d, 0, rb, b.dof})};
}

std::string interval_text(const Estimate& s, int digits) {
  return pm(s.value, s.err, digits) + " [" + fmt(s.value - s.t95 * s.err, digits) + ", " +
         fmt(s.value + s.t95 * s.err, digits) + "]";
}

}  // namespace claims
