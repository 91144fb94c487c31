#include "claims/steadiness.h"

#include <cmath>

#include "analysis/statistics.h"
#include "claims/criteria.h"
#include "claims/text.h"

namespace claims {

SdSteadiness sd_steadiness(const Sd& sd) {
  SdSteadiness s;
  s.t95 = tolerance(kCurrent, sd.drift.dof);
  s.verdict = bounded_verdict(sd.drift.v, sd.drift.err, s.t95, kDriftBound);
  s.upper = std::abs(sd.drift.v) + s.t95 * sd.drift.err;
  return s;
}

int seeds_for_band(double drift, double err, int n, double bound, int max_seeds) {
  if (!std::isfinite(drift) || !std::isfinite(err) || n < 2) return 0;
  const double scatter = err * std::sqrt(static_cast<double>(n));
  for (int m = n; m <= max_seeds; ++m)
    if (std::abs(drift) + analysis::student_t95(m - 1) * scatter / std::sqrt(double(m)) <= bound)
      return m;
  return 0;
}

std::string steadiness_reason(Verdict v, const Value& drift, int seeds, bool cut,
                              double t_eq_in_tau) {
  if (v == Verdict::supported) return "";
  std::string why;
  if (cut) why = "window cut for the budget (t_eq = " + fmt(t_eq_in_tau, 2) + " tau); ";
  if (v == Verdict::not_supported) return why + "drifts significantly: t_eq too short";
  const int m = seeds_for_band(drift.v, drift.err, seeds, kDriftBound);
  if (m > 0) return why + "too few seeds: the band needs " + std::to_string(m) + " at this scatter";
  return why + "|drift| near the band: more seeds cannot tell, a longer window can";
}

}  // namespace claims
