#include "claims/series.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
  const LogFit f = log_fit(p);
  if (!f.ok) {
    t.text = f.why;
    return t;
  }
  t.slope = f.slope, t.slope_err = f.slope_err, t.chi2_dof = f.chi2_dof;
  // version 4: the degrees of freedom of the errors that set the slope's (fit_error_dof);
  // earlier versions: n - 2
  const double k = tolerance(crit, crit.fit_dof ? f.dof : f.n - 2);
  // Rising towards small d is a negative exponent: x = -sign b > 0 along the trend, and it
  // counts only when significant.
  const double x = -sign * f.slope;
  const Verdict by_slope = !std::isfinite(k) || !std::isfinite(f.slope_err) ? Verdict::inconclusive
                           : x > k * f.slope_err                            ? Verdict::supported
                           : x < -k * f.slope_err                           ? Verdict::not_supported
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
  t.text = "log-log slope " + pm(f.slope, f.slope_err, 3) + " (chi2/dof " + fmt(f.chi2_dof, 3) +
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

LogFit log_fit(const std::vector<Point>& p) {
  LogFit out;
  out.n = static_cast<int>(p.size());
  std::vector<double> d, q, e;
  for (const auto& x : p) {
    if (!(x.value > 0) || !(x.err > 0)) {
      out.why = "a value or error not > 0 at d = " + fmt(x.d);
      return out;
    }
    d.push_back(x.d), q.push_back(x.value), e.push_back(x.err);
  }
  try {
    const auto f = analysis::fit_power_law(d, q, e);
    out.ok = true;
    out.slope = f.beta, out.slope_err = f.beta_err, out.chi2_dof = f.chi2_dof;
    out.err_scale = f.err_scale;
  } catch (const std::invalid_argument& ex) {
    out.why = ex.what();
    return out;
  }
  out.dof = fit_error_dof(p);
  return out;
}

double fit_error_dof(const std::vector<Point>& p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = p.size();
  std::vector<double> d(n), q(n), e(n), x(n), s(n), w(n), dof(n);
  double sw = 0, swx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p[i].value > 0) || !(p[i].err > 0) || !(p[i].d > 0)) return nan;
    d[i] = p[i].d, q[i] = p[i].value, e[i] = p[i].err, dof[i] = p[i].dof;
    x[i] = std::log(p[i].d);
    s[i] = p[i].err / p[i].value;
    w[i] = 1 / (s[i] * s[i]);
    sw += w[i], swx += w[i] * x[i];
  }
  double chi2_dof = nan;
  try {
    chi2_dof = analysis::fit_power_law(d, q, e).chi2_dof;  // NaN with n = 2
  } catch (const std::invalid_argument&) {
    return nan;
  }
  // The scatter about the fit sets its error: n - 2 independent residuals.
  if (chi2_dof > 1) return static_cast<double>(n) - 2;
  // The points' errors set it: Welch-Satterthwaite over the contributions |c_i| s_i.
  const double xbar = swx / sw;
  double sxx = 0;
  for (std::size_t i = 0; i < n; ++i) sxx += w[i] * (x[i] - xbar) * (x[i] - xbar);
  std::vector<double> contrib(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(dof[i] >= 1)) return nan;
    contrib[i] = std::abs(w[i] * (x[i] - xbar) / sxx) * s[i];
  }
  return analysis::combined_dof(contrib, dof);
}

LogFit scatter_fit(const std::vector<Point>& p) {
  LogFit out;
  if (p.size() < 3) {
    out.n = static_cast<int>(p.size());
    out.why = std::to_string(p.size()) + " diameters, need 3";
    return out;
  }
  // a relative error 1 for every point: equal weights in log space
  std::vector<Point> unit;
  for (const auto& x : p)
    unit.push_back({x.d, x.value, x.value, std::numeric_limits<double>::infinity()});
  out = log_fit(unit);
  if (!out.ok) return out;
  // the error from the scatter: the unit-weight error times sqrt(chi2/dof), whatever its size
  out.slope_err *= std::sqrt(out.chi2_dof) / out.err_scale;
  out.err_scale = std::sqrt(out.chi2_dof);
  out.dof = out.n - 2;
  return out;
}

Point rms_deviation(const std::vector<Point>& p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Point out{0, nan, nan, nan};
  const std::size_t n = p.size();
  if (n < 2) return out;
  double m = 0;
  for (const auto& x : p) m += x.value;
  m /= static_cast<double>(n);
  if (!(m > 0)) return out;
  double ss = 0;
  for (const auto& x : p) ss += (x.value - m) * (x.value - m);
  const double sd = std::sqrt(ss / static_cast<double>(n - 1));
  out.value = sd / m;
  // d(s/m)/dy_i = (y_i - m) / ((n - 1) s m) - s / (n m^2); zero spread: no first-order error
  if (!(sd > 0)) return out;
  std::vector<double> contrib(n), dof(n);
  double var = 0;
  bool have_dof = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = (p[i].value - m) / (static_cast<double>(n - 1) * sd * m) -
                     sd / (static_cast<double>(n) * m * m);
    contrib[i] = std::abs(g) * p[i].err;
    var += contrib[i] * contrib[i];
    dof[i] = p[i].dof;
    have_dof = have_dof && p[i].dof >= 1;
  }
  out.err = std::sqrt(var);
  out.dof = have_dof ? analysis::combined_dof(contrib, dof) : nan;
  return out;
}

double range_over_mean(const std::vector<Point>& p) {
  if (p.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double m = 0, lo = p.front().value, hi = lo;
  for (const auto& x : p) m += x.value, lo = std::min(lo, x.value), hi = std::max(hi, x.value);
  return (hi - lo) / (m / static_cast<double>(p.size()));
}

}  // namespace claims
