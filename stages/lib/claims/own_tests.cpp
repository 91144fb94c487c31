#include "claims/own_tests.h"

#include <cmath>
#include <utility>

#include "claims/criteria.h"
#include "claims/family.h"
#include "claims/series.h"
#include "claims/text.h"

namespace claims {

// a_0 ~ d^1/2 over the three smallest d: both local exponents inside 1/2 +- kBetaBound at t95.
OwnTest test_a0_local(const Family& f, const std::vector<Point>& p) {
  OwnTest t{f.name, d_list(f), "a_0 ~ d^1/2 over the three smallest d",
            "both local exponents beta = d ln a_0 / d ln d (neighbouring S_d, seeds' "
            "errors): t95 interval inside 0.5 +- " +
                fmt(kBetaBound) +
                " (supported); either wholly outside it (not supported); otherwise "
                "inconclusive (version 3: either beyond t95 err from 0.5, not supported)",
            ""};
  std::vector<Verdict> v, v3;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Estimate s = local_slope(p[i], p[i + 1]);
    t.measured += std::string(i ? "; " : "") + "beta(" + fmt(p[i].d) + " -> " + fmt(p[i + 1].d) +
                  ") = " + interval_text(s);
    v.push_back(equivalence_verdict(s.value - kBetaExpected, s.err, s.t95, kBetaBound));
    v3.push_back(bounded_verdict(s.value - kBetaExpected, s.err, s.t95, kBetaBound));
  }
  t.verdict = all_of(v);
  t.v3 = all_of(v3);
  return t;
}

// omega_0 settles: its local log-log slope over the last step inside +-kOmegaSlopeBound at t95.
OwnTest test_omega_settles(const Family& f, const std::vector<Point>& p) {
  const Estimate s = local_slope(p[p.size() - 2], p.back());
  return {f.name,
          d_list(f),
          "omega_0 settles",
          "local slope d ln omega_0 / d ln d between the two smallest d: t95 interval inside +-" +
              fmt(kOmegaSlopeBound) +
              " (supported); wholly outside it (not supported); otherwise inconclusive "
              "(version 3: beyond t95 err from 0, not supported)",
          "omega_0 = " + pm(p[p.size() - 2].value, p[p.size() - 2].err, 4) + " -> " +
              pm(p.back().value, p.back().err, 4) + "; slope " + interval_text(s),
          equivalence_verdict(s.value, s.err, s.t95, kOmegaSlopeBound),
          bounded_verdict(s.value, s.err, s.t95, kOmegaSlopeBound)};
}

// The downturn continues: X(smallest d) - X(next) < 0 beyond t95 for X = T*_tot and I_d/d.
OwnTest test_downturn(const Family& f) {
  OwnTest t{f.name, d_list(f), "the downturn of T*_tot and I_d/d continues",
            "the step X(smallest d) - X(the next larger d) of X = T*_tot and I_d/d: below 0 "
            "by more than t95 err for both (supported); above 0 by more "
            "than t95 err for either (not supported); otherwise inconclusive",
            ""};
  std::vector<Verdict> v;
  for (auto [name, q] : {std::pair{"T*_tot", &Sd::T_tot}, std::pair{"I_d/d", &Sd::I_d_over_d}}) {
    const auto p = points(f, q);
    const Point& a = p[p.size() - 2];
    const Point& b = p.back();
    const double x = b.value - a.value, e = std::hypot(a.err, b.err);
    const double k = pair_t95(a, b);
    t.measured += std::string(t.measured.empty() ? "" : "; ") + name + ": " + fmt(a.value) +
                  " -> " + fmt(b.value) + ", step " + interval_text({x, e, k});
    v.push_back(!std::isfinite(k) ? Verdict::inconclusive
                : x + k * e < 0   ? Verdict::supported
                : x - k * e > 0   ? Verdict::not_supported
                                  : Verdict::inconclusive);
  }
  t.verdict = all_of(v);
  t.v3 = t.verdict;  // the same rule under both versions
  return t;
}

// The three smallest S_d of a family (the family's S_d run from large to small d), or fewer.
Family smallest_three(const Family& f) {
  Family out = f;
  if (out.sds.size() > 3) out.sds.erase(out.sds.begin(), out.sds.end() - 3);
  return out;
}

// The tests of each family (the downturn for the dissipative one only): inconclusive, saying
// why, for a family with fewer than three diameters or an S_d without an oscillator mean.
std::vector<OwnTest> smallest_d_tests(const std::vector<Family>& families) {
  std::vector<OwnTest> out;
  for (const auto& whole : families) {
    const Family f = smallest_three(whole);
    std::vector<OwnTest> ts;
    if (f.sds.size() < 3) {
      ts.push_back({f.name, d_list(f), "all", "needs three diameters",
                    "the family has " + std::to_string(f.sds.size()), Verdict::inconclusive,
                    Verdict::inconclusive});
    } else {
      std::string none;
      for (const auto& sd : f.sds)
        if (!std::isfinite(sd.a_0.v) || !std::isfinite(sd.omega_0.v))
          none += (none.empty() ? "" : ", ") + fmt(sd.d);
      ts.push_back(test_a0_local(f, points(f, &Sd::a_0)));
      ts.push_back(test_omega_settles(f, points(f, &Sd::omega_0)));
      for (auto& t : ts)
        if (!none.empty()) {
          t.measured += "; no oscillator mean at d = " + none;
          t.verdict = Verdict::inconclusive;
          t.v3 = Verdict::inconclusive;
        }
      if (f.name == "dissipative") ts.push_back(test_downturn(f));
    }
    out.insert(out.end(), ts.begin(), ts.end());
  }
  return out;
}

OwnTest test_frequency_theory(const Family& whole, Value FrequencyTheory::*estimate,
                              const std::string& name) {
  const Family f = within(whole, kPaperDMin, kPaperDMax);
  OwnTest t{f.name, d_list(f), "omega_0 = " + name,
            "every S_d of the paper's range (d = 2 to 1/16): ln(omega_0 / omega_t) with its t95 "
            "interval inside +-" +
                fmt(kTheoryBound, 3) +
                " (supported); some S_d wholly outside (not supported); otherwise, or without "
                "the estimate, inconclusive (omega_0: " +
                omega_0_v4_source() + ")",
            ""};
  std::vector<Verdict> v;
  std::string missing;
  for (const auto& sd : f.sds) {
    const Value& w = omega_0_v4(sd);
    const Value& th = sd.theory.*estimate;
    if (!(th.v > 0) || !(th.err >= 0) || !(w.v > 0)) {
      missing += (missing.empty() ? "" : ", ") + fmt(sd.d);
      continue;
    }
    // x = ln w - ln t: the relative errors, Welch-Satterthwaite over the two (pair_t95)
    const Point a{sd.d, w.v, w.err / w.v, w.dof}, b{sd.d, th.v, th.err / th.v, th.dof};
    const Estimate x{std::log(w.v / th.v), std::hypot(a.err, b.err), pair_t95(a, b)};
    v.push_back(equivalence_verdict(x.value, x.err, x.t95, kTheoryBound));
    t.measured += std::string(t.measured.empty() ? "" : ", ") + "d=" + fmt(sd.d) + ": omega_t " +
                  pm(th.v, th.err, 3) + ", ln ratio " + interval_text(x);
  }
  if (!missing.empty()) {
    t.measured +=
        std::string(t.measured.empty() ? "" : "; ") + "no estimate in FIELDS.h5 at d = " + missing;
    v.push_back(Verdict::inconclusive);
  }
  if (f.sds.empty()) t.measured = "no S_d in the paper's range";
  t.verdict = all_of(v);
  return t;
}

std::vector<OwnTest> frequency_theory_tests(const std::vector<Family>& families) {
  std::vector<OwnTest> out;
  for (const auto& f : families) {
    out.push_back(
        test_frequency_theory(f, &FrequencyTheory::sqrt_g_rho_over_m, "sqrt(g rho_g / m_s)"));
    out.push_back(test_frequency_theory(f, &FrequencyTheory::spring, "the dense-gas spring"));
  }
  return out;
}

}  // namespace claims
