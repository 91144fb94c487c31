#include "claims/verdict.h"

#include <cmath>
#include <iterator>
#include <limits>

#include "analysis/statistics.h"
#include "claims/text.h"

namespace claims {

const char* verdict_name(Verdict v) {
  // In the order of the enumerators.
  static constexpr const char* kNames[] = {"supported", "not supported", "inconclusive"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(Verdict::inconclusive) + 1);
  return kNames[static_cast<std::size_t>(v)];
}

double tolerance(const Criteria& c, double dof) {
  if (!c.student) return kSigmasV1;
  return dof >= 1 ? analysis::student_t95(dof) : std::numeric_limits<double>::quiet_NaN();
}

std::string tolerance_text(const Criteria& c) {
  return c.student ? "t95(nu) standard errors" : fmt(kSigmasV1) + " standard errors";
}

Verdict consistent_with(double x, double err, double v, double k) {
  if (!std::isfinite(x) || !std::isfinite(err) || !(err > 0) || !std::isfinite(k))
    return Verdict::inconclusive;
  return std::abs(x - v) <= k * err ? Verdict::supported : Verdict::not_supported;
}

Verdict bounded_verdict(double x, double err, double k, double bound) {
  if (!std::isfinite(x) || !std::isfinite(err) || !std::isfinite(k)) return Verdict::inconclusive;
  if (std::abs(x) + k * err <= bound) return Verdict::supported;
  return std::abs(x) > k * err ? Verdict::not_supported : Verdict::inconclusive;
}

Verdict inside(double x, double err, double lo, double hi, double k) {
  if (!std::isfinite(x)) return Verdict::inconclusive;
  if (x >= lo && x <= hi) return Verdict::supported;
  const double gap = x < lo ? lo - x : x - hi;
  const double e = std::isfinite(err) && std::isfinite(k) ? k * std::abs(err)
                                                          : std::numeric_limits<double>::infinity();
  return gap > e ? Verdict::not_supported : Verdict::inconclusive;
}

Verdict equivalence_verdict(double x, double err, double k, double bound) {
  if (!std::isfinite(x) || !std::isfinite(err) || !std::isfinite(k)) return Verdict::inconclusive;
  if (std::abs(x) + k * err <= bound) return Verdict::supported;
  return std::abs(x) - k * err > bound ? Verdict::not_supported : Verdict::inconclusive;
}

Verdict interval_verdict(double x, double err, double lo, double hi, double k) {
  if (!std::isfinite(x) || !std::isfinite(err) || !std::isfinite(k)) return Verdict::inconclusive;
  const double a = x - k * std::abs(err), b = x + k * std::abs(err);
  if (a >= lo && b <= hi) return Verdict::supported;
  return b < lo || a > hi ? Verdict::not_supported : Verdict::inconclusive;
}

Verdict band_verdict(const Criteria& c, double x, double err, double k, double bound) {
  if (c.equivalence) return equivalence_verdict(x, err, k, bound);
  return c.bounded ? bounded_verdict(x, err, k, bound) : consistent_with(x, err, 0.0, k);
}

Verdict range_verdict(const Criteria& c, double x, double err, double lo, double hi, double k) {
  return c.equivalence ? interval_verdict(x, err, lo, hi, k) : inside(x, err, lo, hi, k);
}

std::string sign_criterion(const std::string& x, int sign, const Criteria& c) {
  if (c.equivalence)
    return x + (sign > 0 ? " > 0" : " < 0") + " by more than " + tolerance_text(c) +
           " (supported), " + (sign > 0 ? "< 0" : "> 0") + " by more than " + tolerance_text(c) +
           " (not supported), otherwise inconclusive";
  return x + (sign > 0 ? " > 0 (supported), < 0" : " < 0 (supported), > 0") + " by more than " +
         tolerance_text(c) + " (not supported)";
}

Verdict sign_verdict(const Criteria& c, double x, double err, int sign, double k) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (x == 0) return Verdict::inconclusive;
  if (c.equivalence)
    return sign > 0 ? interval_verdict(x, err, 0, inf, k) : interval_verdict(x, err, -inf, 0, k);
  return sign > 0 ? inside(x, err, 0, inf, k) : inside(x, err, -inf, 0, k);
}

bool steady(double drift, double err, double k) {
  return std::abs(drift) <= kDriftMax ||
         (std::isfinite(err) && std::isfinite(k) && std::abs(drift) <= k * err);
}

Verdict all_of(const std::vector<Verdict>& v) {
  bool all = !v.empty();
  for (auto x : v) {
    if (x == Verdict::not_supported) return Verdict::not_supported;
    all = all && x == Verdict::supported;
  }
  return all ? Verdict::supported : Verdict::inconclusive;
}

}  // namespace claims
