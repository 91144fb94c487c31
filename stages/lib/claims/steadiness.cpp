#include "claims/steadiness.h"

#include <cmath>
#include <limits>
#include <utility>

#include "analysis/statistics.h"
#include "claims/criteria.h"
#include "claims/text.h"

namespace claims {

Estimate halves_change(const HalfTotals& h) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!h.present) return {nan, nan, nan};
  const double mean = (h.first.v + h.second.v) / 2;
  if (std::isfinite(h.change.v)) {
    const double k = tolerance(kCurrent, h.change.dof);
    return {h.change.v / mean, h.change.err / mean, k};
  }
  const double e[2] = {h.first.err, h.second.err}, n[2] = {h.first.dof, h.second.dof};
  const double k = h.first.dof >= 1 && h.second.dof >= 1
                       ? tolerance(kCurrent, analysis::combined_dof(e, n))
                       : nan;
  return {(h.second.v - h.first.v) / mean, std::hypot(e[0], e[1]) / mean, k};
}

SdSteadiness sd_steadiness(const Sd& sd, const Criteria& crit) {
  SdSteadiness s;
  const double k = tolerance(crit, sd.drift.dof);
  s.drift.x = {sd.drift.v, sd.drift.err, k};
  s.drift.verdict = band_verdict(crit, sd.drift.v, sd.drift.err, k, kDriftBound);
  s.drift.text = interval_text(s.drift.x);
  s.upper = std::abs(sd.drift.v) + k * sd.drift.err;
  if (!crit.halves) {
    s.verdict = s.drift.verdict;
    return s;
  }
  const auto half = [](const HalfTotals& h, SteadinessPart& part) {
    if (!h.present) {
      part.x = halves_change(h);  // NaN
      part.text = "no halves in FIELDS.h5";
      return;
    }
    part.x = halves_change(h);
    part.verdict = equivalence_verdict(part.x.value, part.x.err, part.x.t95, kHalvesBound);
    part.text = interval_text({100 * part.x.value, 100 * part.x.err, part.x.t95}, 2) + " %";
  };
  half(sd.I_d_halves, s.I_d);
  half(sd.T_tot_halves, s.T_tot);
  s.verdict = all_of({s.drift.verdict, s.I_d.verdict, s.T_tot.verdict});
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

std::string halves_reason(const SdSteadiness& s) {
  std::string why;
  for (const auto& [name, part] : {std::pair{"I_d", &s.I_d}, std::pair{"T*_tot", &s.T_tot}}) {
    if (part->verdict == Verdict::supported) continue;
    const std::string r = !std::isfinite(part->x.value) ? "no halves in FIELDS.h5"
                          : part->verdict == Verdict::not_supported
                              ? "halves differ beyond the band"
                              : "halves too uncertain to tell";
    why += (why.empty() ? "" : "; ") + std::string(name) + ": " + r;
  }
  return why;
}

}  // namespace claims
