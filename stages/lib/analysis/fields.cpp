#include "analysis/fields.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/frequency_theory.h"
#include "core/number_text.h"

namespace analysis {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

void add_into(std::vector<double>& acc, const std::vector<double>& row) {
  if (acc.empty()) acc.assign(row.size(), 0.0);
  for (std::size_t i = 0; i < row.size(); ++i) acc[i] += row[i];
}

// Per-seed estimates -> their standard error (0 for one seed).
std::vector<double> seed_errors(const std::vector<std::vector<double>>& per_seed) {
  if (per_seed.size() < 2)
    return std::vector<double>(per_seed.empty() ? 0 : per_seed[0].size(), 0.0);
  std::vector<double> out(per_seed[0].size());
  std::vector<double> x(per_seed.size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    for (std::size_t r = 0; r < per_seed.size(); ++r) x[r] = per_seed[r][j];
    out[j] = mean_over_replicas(x).err;
  }
  return out;
}

// A blocked jackknife with, per output, the number of bins of the level that set its error.
struct Jackknife {
  std::vector<Estimate> est;
  std::vector<std::size_t> bins;
};
Jackknife jackknife(const std::vector<std::vector<double>>& rows, const Estimator& est);

// Both errors of a pooled estimator: rows of all seeds (seed_of[b] says whose), est as above.
// dof: the degrees of freedom of err (seeds - 1 when err_seeds sets it, else bins - 1).
struct Errors {
  std::vector<double> value, err, err_seeds, err_blocks, dof;
};
Errors estimate_with_errors(const std::vector<std::vector<double>>& rows,
                            const std::vector<int>& seed_of, int n_seeds, const Estimator& est) {
  Errors e;
  const auto jk = jackknife(rows, est);
  std::vector<std::vector<double>> seed_sums(static_cast<std::size_t>(n_seeds));
  for (std::size_t b = 0; b < rows.size(); ++b)
    add_into(seed_sums[static_cast<std::size_t>(seed_of[b])], rows[b]);
  std::vector<std::vector<double>> per_seed;
  for (auto& s : seed_sums) per_seed.push_back(est(s));
  const auto es = seed_errors(per_seed);
  for (std::size_t j = 0; j < jk.est.size(); ++j) {
    const double eb = jk.est[j].err;
    e.value.push_back(jk.est[j].value);
    e.err_blocks.push_back(eb);
    e.err_seeds.push_back(es[j]);
    // NaN (an output undefined in some seed or sample) stays NaN: its error is unknown
    e.err.push_back(std::isnan(eb) || std::isnan(es[j]) ? NAN : std::max(eb, es[j]));
    const bool by_seeds = n_seeds >= 2 && es[j] >= eb;
    e.dof.push_back(by_seeds ? n_seeds - 1.0 : static_cast<double>(jk.bins[j]) - 1.0);
  }
  return e;
}

Quantity quantity(const Errors& e, std::size_t j) {
  return {e.value[j], e.err[j], e.err_seeds[j], e.err_blocks[j]};
}

ProfileColumn column(const Errors& e, std::size_t offset, std::size_t n) {
  ProfileColumn c;
  auto slice = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(offset),
                               v.begin() + static_cast<std::ptrdiff_t>(offset + n));
  };
  c.value = slice(e.value);
  c.err = slice(e.err);
  c.err_seeds = slice(e.err_seeds);
  c.err_blocks = slice(e.err_blocks);
  return c;
}

// Index range [i0, i1] of the time series inside the measurement window.
std::pair<std::size_t, std::size_t> window(const core::RunRecord& r) {
  const auto& t = r.series.time;
  const double tol = 1e-9 * std::max(1.0, r.t_eq + r.t_meas);
  const double t1 = r.t_eq + r.t_meas;
  std::size_t i0 = 0;
  while (i0 < t.size() && t[i0] < r.t_eq - tol) ++i0;
  std::size_t i1 = i0;
  while (i1 + 1 < t.size() && t[i1 + 1] <= t1 + tol) ++i1;
  return {i0, i1};
}

}  // namespace

namespace {

Jackknife jackknife(const std::vector<std::vector<double>>& rows, const Estimator& est) {
  std::vector<double> total;
  for (const auto& r : rows) add_into(total, r);
  if (rows.empty()) return {};
  const auto theta = est(total);
  Jackknife out;
  out.est.resize(theta.size());
  out.bins.assign(theta.size(), rows.size());
  for (std::size_t j = 0; j < theta.size(); ++j) out.est[j].value = theta[j];
  const std::size_t B = rows.size();
  if (B < 2) return out;
  for (std::size_t s = 1;; s *= 2) {
    const std::size_t nb = B / s;
    if (nb < 2 || (s > 1 && nb < 8)) break;
    // bins of s consecutive rows; the last bin takes the remainder
    std::vector<std::vector<double>> loo(nb);
    for (std::size_t i = 0; i < nb; ++i) {
      std::vector<double> bin(total.size(), 0.0);
      const std::size_t end = (i + 1 == nb) ? B : (i + 1) * s;
      for (std::size_t b = i * s; b < end; ++b)
        for (std::size_t k = 0; k < total.size(); ++k) bin[k] += rows[b][k];
      for (std::size_t k = 0; k < total.size(); ++k) bin[k] = total[k] - bin[k];
      loo[i] = est(bin);
    }
    const double n = static_cast<double>(nb);
    for (std::size_t j = 0; j < theta.size(); ++j) {
      double m = 0;
      for (const auto& l : loo) m += l[j];
      m /= n;
      double v = 0;
      for (const auto& l : loo) v += (l[j] - m) * (l[j] - m);
      const double err = std::sqrt((n - 1) / n * v);
      auto& o = out.est[j];
      if (std::isnan(err) || std::isnan(o.err)) {
        o.err = NAN;
      } else if (s == 1 || err > o.err) {
        o.err = err;
        out.bins[j] = nb;
      }
    }
    if (nb < 16) break;  // the next level would have fewer than 8 bins
  }
  return out;
}

}  // namespace

std::vector<Estimate> blocked_jackknife(const std::vector<std::vector<double>>& rows,
                                        const Estimator& est) {
  return jackknife(rows, est).est;
}

std::string check_run(const core::RunRecord& r) {
  if (r.scene != "leidenfrost")
    return "scene \"" + r.scene + "\": coarsegrain needs a run of the leidenfrost scene";
  if (!(r.d > 0) || !(r.l > 0) || !(r.mass > 0) || !(r.g > 0) || r.N < 1)
    return "system: d = " + core::number_text(r.d, 12) + ", l = " + core::number_text(r.l, 12) +
           ", mass = " + core::number_text(r.mass, 12) + ", g = " + core::number_text(r.g, 12) +
           ", N = " + std::to_string(r.N) + " must all be positive";
  const auto& p = r.profiles;
  const int B = p.n_blocks();
  if (B < 1 || p.n_slabs < 1)
    return "profiles: no profile blocks (n_blocks = " + std::to_string(B) +
           ", n_slabs = " + std::to_string(p.n_slabs) + ")";
  const auto BK = static_cast<std::size_t>(B) * static_cast<std::size_t>(p.n_slabs);
  const auto ub = static_cast<std::size_t>(B);
  if (p.block_duration.size() != ub || p.block_samples.size() != ub)
    return "profiles: block_t0, block_duration and block_samples must all have n_blocks = " +
           std::to_string(B) + " entries";
  struct Named {
    const char* name;
    const std::vector<double>* v;
    std::size_t n;
  };
  for (const Named& a :
       {Named{"volume", &p.volume, BK}, Named{"volume_v", &p.volume_v, 3 * BK},
        Named{"volume_v2", &p.volume_v2, BK}, Named{"centre_mass", &p.centre_mass, BK},
        Named{"kinetic_flux", &p.kinetic_flux, BK},
        Named{"collision_flux", &p.collision_flux, BK}}) {
    if (a.v->size() != a.n)
      return std::string("profiles/") + a.name + ": " + std::to_string(a.v->size()) +
             " entries, expected " + std::to_string(a.n) + " (n_blocks x n_slabs" +
             (a.n == 3 * BK ? " x 3)" : ")");
    if (!all_finite(*a.v)) return std::string("profiles/") + a.name + ": not finite";
  }
  std::int64_t samples = 0;
  for (int b = 0; b < B; ++b) {
    if (p.block_samples[static_cast<std::size_t>(b)] < 0 ||
        !(p.block_duration[static_cast<std::size_t>(b)] > 0))
      return "profiles: block " + std::to_string(b) +
             " has a negative sample count or a duration <= 0";
    samples += p.block_samples[static_cast<std::size_t>(b)];
  }
  if (samples < 1) return "profiles: no samples in any block";
  if (p.samples_above_top < 0) return "profiles: samples_above_top < 0";
  const auto& s = r.series;
  const std::size_t S = s.time.size();
  if (s.dissipated_energy.size() != S || s.floor_work.size() != S)
    return "observables: time, dissipated_energy and floor_work differ in length";
  if (!all_finite(s.time) || !all_finite(s.dissipated_energy) || !all_finite(s.floor_work))
    return "observables: time, dissipated_energy or floor_work not finite";
  if (!(r.t_meas > 0)) return "t_meas = " + core::number_text(r.t_meas, 12) + " must be > 0";
  const auto [i0, i1] = window(r);
  if (S < 2 || i0 >= S || i1 <= i0)
    return "observables: no time series samples in the measurement window [" +
           core::number_text(r.t_eq, 12) + ", " + core::number_text(r.t_eq + r.t_meas, 12) + "]";
  const double dt = (s.time[i1] - s.time[i0]) / static_cast<double>(i1 - i0);
  if (s.time[i0] > r.t_eq + 1.01 * dt || s.time[i1] < r.t_eq + r.t_meas - 1.01 * dt)
    return "observables: the time series [" + core::number_text(s.time.front(), 12) + ", " +
           core::number_text(s.time.back(), 12) + "] does not cover the measurement window [" +
           core::number_text(r.t_eq, 12) + ", " + core::number_text(r.t_eq + r.t_meas, 12) + "]";
  return "";
}

std::string check_same_system(const core::RunRecord& a, const core::RunRecord& b) {
  auto diff = [](const char* what, double x, double y) {
    return std::string(what) + " = " + core::number_text(y, 12) + " differs from " +
           core::number_text(x, 12);
  };
  if (!same(a.d, b.d)) return diff("d", a.d, b.d);
  if (a.N != b.N) return "N = " + std::to_string(b.N) + " differs from " + std::to_string(a.N);
  if (!same(a.l, b.l)) return diff("l", a.l, b.l);
  if (!same(a.mass, b.mass)) return diff("mass", a.mass, b.mass);
  if (!same(a.g, b.g)) return diff("g", a.g, b.g);
  if (!same(a.profiles.dz, b.profiles.dz)) return diff("profiles dz", a.profiles.dz, b.profiles.dz);
  if (!same(a.profiles.z_lo, b.profiles.z_lo))
    return diff("profiles z_lo", a.profiles.z_lo, b.profiles.z_lo);
  if (a.profiles.n_slabs != b.profiles.n_slabs)
    return "profiles n_slabs = " + std::to_string(b.profiles.n_slabs) + " differs from " +
           std::to_string(a.profiles.n_slabs);
  return "";
}

std::string check_merge(const core::ProfileBlocks& p, int merge) {
  if (merge < 1) return "merge factor " + std::to_string(merge) + " must be >= 1";
  if (merge > p.n_slabs)
    return "dz = " + core::number_text(merge * p.dz, 12) + " is higher than the column (" +
           std::to_string(p.n_slabs) + " slabs of " + core::number_text(p.dz, 12) + ")";
  if (p.n_slabs % merge != 0)
    return "dz = " + core::number_text(merge * p.dz, 12) + " merges " + std::to_string(merge) +
           " run slabs, but the column of " + std::to_string(p.n_slabs) + " slabs of " +
           core::number_text(p.dz, 12) + " is not a multiple of " + std::to_string(merge);
  return "";
}

namespace {

using Runs = std::vector<const core::RunRecord*>;
using Rows = std::vector<std::vector<double>>;

// The run grid and its merged grid.
struct Grid {
  int K = 0, KM = 0, merge = 1;  // run slabs, merged slabs, run slabs per merged slab
  double dz = 0, dzm = 0, z_lo = 0, area = 0, vp = 0;
};

// Per profile block of every seed: prow [samples, then per merged slab: vol, vx, vy, vz, v2] and
// trow, the same sums over the whole column [samples, vol, vx, vy, vz, v2]; pfirst: whether the
// block's centre lies in the first half of its seed's measurement window.
void block_rows(const Runs& runs, const Grid& G, Rows& prow, Rows& trow, std::vector<int>& pseed,
                std::vector<bool>& pfirst, std::int64_t& samples_total, std::int64_t& above_total) {
  const int K = G.K, KM = G.KM, merge = G.merge;
  for (std::size_t ir = 0; ir < runs.size(); ++ir) {
    const auto& p = runs[ir]->profiles;
    above_total += p.samples_above_top;
    for (int b = 0; b < p.n_blocks(); ++b) {
      const auto ub = static_cast<std::size_t>(b);
      const double ns = static_cast<double>(p.block_samples[ub]);
      samples_total += p.block_samples[ub];
      std::vector<double> row(1 + 5 * static_cast<std::size_t>(KM), 0.0), tot(6, 0.0);
      row[0] = ns;
      tot[0] = ns;
      for (int k = 0; k < K; ++k) {
        const std::size_t i = ub * static_cast<std::size_t>(K) + static_cast<std::size_t>(k);
        const std::size_t o = 1 + 5 * static_cast<std::size_t>(k / merge);
        const double v[5] = {p.volume[i], p.volume_v[3 * i], p.volume_v[3 * i + 1],
                             p.volume_v[3 * i + 2], p.volume_v2[i]};
        for (int c = 0; c < 5; ++c) {
          row[o + static_cast<std::size_t>(c)] += v[c];
          tot[1 + static_cast<std::size_t>(c)] += v[c];
        }
      }
      prow.push_back(std::move(row));
      trow.push_back(std::move(tot));
      pseed.push_back(static_cast<int>(ir));
      const double centre = p.block_t0[ub] + 0.5 * p.block_duration[ub];
      pfirst.push_back(centre < runs[ir]->t_eq + 0.5 * runs[ir]->t_meas);
    }
  }
}

// The profiles from summed prow entries: phi, T, u_z per merged slab (3 KM values).
std::vector<double> profile_values(const std::vector<double>& s, const Grid& G) {
  const auto KM = static_cast<std::size_t>(G.KM);
  std::vector<double> o(3 * KM, 0.0);
  const double ns = s[0];
  for (std::size_t k = 0; k < KM; ++k) {
    const double* q = &s[1 + 5 * k];
    o[k] = ns > 0 ? q[0] / (G.area * G.dzm * ns) : 0.0;
    if (q[0] > 0) {
      const double m2 = (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) / (q[0] * q[0]);
      // A variance: (<v^2> - |<v>|^2) / 3 >= 0 exactly, but in a slab of one sample the two
      // terms are equal and their difference is round-off of either sign; chained starts
      // refuse T < 0 in the profile they start from.
      o[KM + k] = std::max(0.0, (q[4] / q[0] - m2) / 3.0);
      o[2 * KM + k] = q[3] / q[0];
    }
  }
  return o;
}

// The frequency theory's inputs besides the profile.
struct TheoryInputs {
  double g = 1, rho_p = 0, restitution = 1, d = 1, mass_above = 0;
  std::vector<SplitRule> rules;
};

constexpr std::size_t kSplitValues = 9;  // per rule: z_b, M_g, rho_g, m_s, p_gas, p_load, 3 omegas

// The theory of one profile (phi, T = the first 2 KM profile values) as a flat vector:
// phi_max, z_max, then kSplitValues per rule (NaN where a split is not found).
std::vector<double> theory_values(const std::vector<double>& prof, const Grid& G,
                                  const TheoryInputs& in) {
  const auto KM = static_cast<std::size_t>(G.KM);
  ColumnProfile c;
  c.z_lo = G.z_lo;
  c.dz = G.dzm;
  c.phi = std::span<const double>(prof.data(), KM);
  c.T = std::span<const double>(prof.data() + KM, KM);
  c.g = in.g;
  c.rho_p = in.rho_p;
  c.restitution = in.restitution;
  c.d = in.d;
  c.split_smoothing = std::max(in.d, kSplitSmoothing);
  c.mass_above = in.mass_above;
  const auto t = frequency_theory(c, in.rules);
  std::vector<double> o = {t.phi_max, t.z_max};
  for (const auto& v : t.splits)
    o.insert(o.end(), {v.z_b, v.M_g, v.rho_g, v.m_s, v.p_gas, v.p_load, v.omega_paper,
                       v.omega_spring, v.omega_spring_ideal});
  return o;
}

FrequencyTheory theory_of(const Errors& e, std::size_t offset, const TheoryInputs& in) {
  FrequencyTheory f;
  f.present = true;
  f.restitution = in.restitution;
  f.smoothing = std::max(in.d, kSplitSmoothing);
  f.phi_max = quantity(e, offset);
  f.z_max = quantity(e, offset + 1);
  for (std::size_t r = 0; r < in.rules.size(); ++r) {
    const std::size_t o = offset + 2 + kSplitValues * r;
    core::SplitTheory s;
    s.rule = in.rules[r].name;
    s.fraction = in.rules[r].kind == SplitRule::Kind::threshold ? in.rules[r].fraction : 0.0;
    s.found = std::isnan(e.value[o]) ? 0 : 1;
    for (auto [q, j] : {std::pair{&s.z_b, 0},
                        {&s.M_g, 1},
                        {&s.rho_g, 2},
                        {&s.m_s, 3},
                        {&s.p_gas, 4},
                        {&s.p_load, 5},
                        {&s.omega_paper, 6},
                        {&s.omega_spring, 7},
                        {&s.omega_spring_ideal, 8}})
      *q = quantity(e, o + static_cast<std::size_t>(j));
    f.splits.push_back(std::move(s));
  }
  return f;
}

// The profiles and, from the same estimator (so with the same error rule), the frequency theory.
void profiles_of(const Rows& prow, const std::vector<int>& pseed, int R, const Grid& G,
                 const TheoryInputs& in, FieldProfiles& pr, FrequencyTheory& theory) {
  const auto KM = static_cast<std::size_t>(G.KM);
  const auto est = [&](const std::vector<double>& s) {
    auto o = profile_values(s, G);
    const auto t = theory_values(o, G, in);
    o.insert(o.end(), t.begin(), t.end());
    return o;
  };
  const auto pe = estimate_with_errors(prow, pseed, R, est);
  pr.z_lo = G.z_lo;
  pr.dz = G.dzm;
  pr.n_slabs = G.KM;
  pr.merge = G.merge;
  for (int k = 0; k < G.KM; ++k) pr.z.push_back(G.z_lo + (k + 0.5) * G.dzm);
  pr.phi = column(pe, 0, KM);
  pr.T = column(pe, KM, KM);
  pr.u_z = column(pe, 2 * KM, KM);
  theory = theory_of(pe, 3 * KM, in);
}

// Rows of two halves side by side: row b's values go to the first or the second half's columns.
Rows split_rows(const Rows& rows, const std::vector<bool>& first) {
  Rows out;
  for (std::size_t b = 0; b < rows.size(); ++b) {
    std::vector<double> r(2 * rows[b].size(), 0.0);
    std::copy(rows[b].begin(), rows[b].end(),
              r.begin() + (first[b] ? 0 : 1) * static_cast<std::ptrdiff_t>(rows[b].size()));
    out.push_back(std::move(r));
  }
  return out;
}

// Per-seed estimates, then their mean over seeds (the halves' rule, core::FieldHalves):
// err_seeds the seeds' standard error, err_blocks sqrt(sum_r err_r^2) / R from each seed's own
// blocked jackknife (err_r), err the larger; dof R - 1 when err_seeds sets err, else the
// Welch-Satterthwaite combination of the seeds' (bins - 1) (their sum when every err_r is 0).
Errors per_seed_mean(const Rows& rows, const std::vector<int>& seed_of, int n_seeds,
                     const Estimator& est) {
  const auto R = static_cast<std::size_t>(n_seeds);
  std::vector<Rows> by_seed(R);
  for (std::size_t b = 0; b < rows.size(); ++b)
    by_seed[static_cast<std::size_t>(seed_of[b])].push_back(rows[b]);
  std::vector<Jackknife> jk;
  for (const auto& r : by_seed) jk.push_back(jackknife(r, est));
  Errors e;
  const double n = static_cast<double>(R);
  for (std::size_t j = 0; j < jk[0].est.size(); ++j) {
    std::vector<double> v, err, dof;
    for (const auto& k : jk) {
      v.push_back(k.est[j].value);
      err.push_back(k.est[j].err / n);
      dof.push_back(static_cast<double>(k.bins[j]) - 1.0);
    }
    const auto m = mean_over_replicas(v);
    double var = 0, dof_sum = 0;
    for (std::size_t r = 0; r < R; ++r) {
      var += err[r] * err[r];
      dof_sum += dof[r];
    }
    const double eb = std::sqrt(var), es = R >= 2 ? m.err : 0.0;
    e.value.push_back(m.value);
    e.err_seeds.push_back(es);
    e.err_blocks.push_back(eb);
    e.err.push_back(std::isnan(eb) || std::isnan(es) ? NAN : std::max(eb, es));
    const double dof_blocks = var > 0 ? combined_dof(err, dof) : dof_sum;
    e.dof.push_back(R >= 2 && es >= eb ? n - 1 : dof_blocks);
  }
  return e;
}

// The halves of total j of a halves estimator whose outputs are [first..., second..., change...]
// with n totals each.
core::HalvesTotal halves_of(const Errors& e, std::size_t j, std::size_t n) {
  return {quantity(e, j), quantity(e, n + j), quantity(e, 2 * n + j), e.dof[2 * n + j]};
}

// An estimator of the halves: est on each half's columns, then second - first.
Estimator halves_estimator(std::size_t width, Estimator est) {
  return [width, est = std::move(est)](const std::vector<double>& s) {
    const auto a =
        est(std::vector<double>(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(width)));
    const auto b =
        est(std::vector<double>(s.begin() + static_cast<std::ptrdiff_t>(width), s.end()));
    std::vector<double> o(a);
    o.insert(o.end(), b.begin(), b.end());
    for (std::size_t j = 0; j < a.size(); ++j) o.push_back(b[j] - a[j]);
    return o;
  };
}

// T*_tot of summed column sums [samples, vol, vx, vy, vz, v2].
double column_temperature(const std::vector<double>& s) {
  if (!(s[1] > 0)) return 0.0;
  return (s[5] / s[1] - (s[2] * s[2] + s[3] * s[3] + s[4] * s[4]) / (s[1] * s[1])) / 3.0;
}

// T*_tot and N recovered from the column sums; T*_tot by halves of the window.
void column_totals(const Rows& trow, const std::vector<int>& pseed, const std::vector<bool>& pfirst,
                   int R, const Grid& G, FieldTotals& tt, FieldHalves& halves) {
  const auto est_tot = [&](const std::vector<double>& s) {
    return std::vector<double>{column_temperature(s), s[0] > 0 ? s[1] / (G.vp * s[0]) : 0.0};
  };
  const auto te = estimate_with_errors(trow, pseed, R, est_tot);
  tt.T_tot = quantity(te, 0);
  tt.N_recovered = quantity(te, 1);
  // a half without samples (a seed of one block) has no temperature: NaN
  const auto he =
      per_seed_mean(split_rows(trow, pfirst), pseed, R,
                    halves_estimator(trow[0].size(), [](const std::vector<double>& s) {
                      return std::vector<double>{s[1] > 0 ? column_temperature(s) : NAN};
                    }));
  halves.T_tot = halves_of(he, 0, 1);
}

// I_d, J_in and J_in - I_d from the time series: 64 chunks per seed [dD, dW, dt]; I_d and J_in
// by halves of the window (chunks 0 .. M/2 - 1 and M/2 .. M - 1).
void energy_totals(const Runs& runs, const Grid& G, FieldTotals& tt, FieldHalves& halves) {
  std::vector<std::vector<double>> erow;
  std::vector<int> eseed;
  std::vector<bool> efirst;
  for (std::size_t ir = 0; ir < runs.size(); ++ir) {
    const auto& r = *runs[ir];
    const auto [i0, i1] = window(r);
    const std::size_t n = i1 - i0;
    const std::size_t M = std::min<std::size_t>(64, n);
    tt.t_meas += r.series.time[i1] - r.series.time[i0];
    for (std::size_t c = 0; c < M; ++c) {
      const std::size_t a = i0 + c * n / M, b = i0 + (c + 1) * n / M;
      erow.push_back({r.series.dissipated_energy[b] - r.series.dissipated_energy[a],
                      r.series.floor_work[b] - r.series.floor_work[a],
                      r.series.time[b] - r.series.time[a]});
      eseed.push_back(static_cast<int>(ir));
      efirst.push_back(2 * c < M);
    }
  }
  const auto est_energy = [&](const std::vector<double>& s) {
    const double den = G.area * s[2];
    return std::vector<double>{s[0] / den, s[1] / den, (s[1] - s[0]) / den};
  };
  const int R = static_cast<int>(runs.size());
  const auto ee = estimate_with_errors(erow, eseed, R, est_energy);
  tt.I_d = quantity(ee, 0);
  tt.J_in = quantity(ee, 1);
  tt.J_minus_I = quantity(ee, 2);
  const auto he = per_seed_mean(split_rows(erow, efirst), eseed, R,
                                halves_estimator(3, [&](const std::vector<double>& s) {
                                  const double den = G.area * s[2];  // 0: an empty half
                                  if (!(den > 0)) return std::vector<double>{NAN, NAN};
                                  return std::vector<double>{s[0] / den, s[1] / den};
                                }));
  halves.I_d = halves_of(he, 0, 2);
  halves.J_in = halves_of(he, 1, 2);
  halves.present = true;
}

// I_d / d, I_d / (d T*_tot) and the energy closure, with errors propagated to first order.
void derived_totals(double d, FieldTotals& tt) {
  tt.I_d_over_d = {tt.I_d.value / d, tt.I_d.err / d, tt.I_d.err_seeds / d, tt.I_d.err_blocks / d};
  const double I = tt.I_d.value, T = tt.T_tot.value;
  auto& q = tt.I_d_over_dT;
  q.value = T > 0 ? I / (d * T) : 0.0;
  auto rel = [&](double eI, double eT) {
    return std::sqrt((I != 0 ? eI * eI / (I * I) : 0.0) + (T != 0 ? eT * eT / (T * T) : 0.0));
  };
  q.err_blocks = std::abs(q.value) * rel(tt.I_d.err_blocks, tt.T_tot.err_blocks);
  q.err_seeds = std::abs(q.value) * rel(tt.I_d.err_seeds, tt.T_tot.err_seeds);
  q.err = std::max(q.err_blocks, q.err_seeds);
  auto& c = tt.energy_closure;
  const double aI = std::abs(I);
  c.value = aI > 0 ? std::abs(tt.J_minus_I.value) / aI : 0.0;
  c.err_blocks = aI > 0 ? tt.J_minus_I.err_blocks / aI : 0.0;
  c.err_seeds = aI > 0 ? tt.J_minus_I.err_seeds / aI : 0.0;
  c.err = std::max(c.err_blocks, c.err_seeds);
}

// Per profile block, on the run grid, edges j = 1 .. K-1:
// [samples, duration, then per edge: K_{j-1} + K_j, C_j, M_{>=j}].
Rows hydrostatic_rows(const Runs& runs, int K) {
  Rows hrow;
  for (const auto* r : runs) {
    const auto& p = r->profiles;
    for (int b = 0; b < p.n_blocks(); ++b) {
      const auto ub = static_cast<std::size_t>(b);
      const std::size_t base = ub * static_cast<std::size_t>(K);
      std::vector<double> row(2 + 3 * static_cast<std::size_t>(K - 1), 0.0);
      row[0] = static_cast<double>(p.block_samples[ub]);
      row[1] = p.block_duration[ub];
      double above = 0;
      for (int j = K - 1; j >= 1; --j) {
        const auto uj = static_cast<std::size_t>(j);
        above += p.centre_mass[base + uj];
        const std::size_t o = 2 + 3 * (uj - 1);
        row[o] = p.kinetic_flux[base + uj - 1] + p.kinetic_flux[base + uj];
        row[o + 1] = p.collision_flux[base + uj];
        row[o + 2] = above;
      }
      hrow.push_back(std::move(row));
    }
  }
  return hrow;
}

HydrostaticCheck hydrostatic_check(const Runs& runs, const std::vector<int>& pseed, const Grid& G,
                                   const FieldTotals& tt) {
  const auto& r0 = *runs[0];
  const int K = G.K;
  const double dz = G.dz, area = G.area;
  const double above_mass_rate = r0.mass * tt.N_above_top;  // mass above the column per sample
  const double g = r0.g;
  const auto est_hydro = [&](const std::vector<double>& s) {
    std::vector<double> o(4 * static_cast<std::size_t>(K - 1), 0.0);
    const double ns = s[0], dur = s[1];
    for (std::size_t e = 0; e + 1 < static_cast<std::size_t>(K); ++e) {
      const double* q = &s[2 + 3 * e];
      const double kin = ns > 0 ? q[0] / (2 * dz * ns * area) : 0.0;
      const double col = dur > 0 ? q[1] / (dur * area) : 0.0;
      const double w = ns > 0 ? g * (q[2] / ns + above_mass_rate) / area : 0.0;
      o[4 * e] = kin;
      o[4 * e + 1] = col;
      o[4 * e + 2] = w;
      o[4 * e + 3] = kin + col - w;
    }
    return o;
  };
  const auto he = estimate_with_errors(hydrostatic_rows(runs, K), pseed,
                                       static_cast<int>(runs.size()), est_hydro);
  HydrostaticCheck h;
  // the floor reaches centres up to A + d/2 <= -z_lo + d/2; the kinetic estimate uses the slab
  // below the edge too, so the check starts one run slab higher
  const double floor_reach = -G.z_lo + 0.5 * r0.d + dz * (1 - 1e-6);
  const double w_total = tt.N * r0.mass * g / area;
  for (int j = G.merge; j < K; j += G.merge) {
    const auto e = static_cast<std::size_t>(j - 1);
    const double z = G.z_lo + j * dz;
    h.z_edge.push_back(z);
    h.kinetic.push_back(he.value[4 * e]);
    h.collisional.push_back(he.value[4 * e + 1]);
    h.weight.push_back(he.value[4 * e + 2]);
    h.residual.push_back(he.value[4 * e + 3]);
    h.residual_err.push_back(he.err[4 * e + 3]);
    const bool applies = z > floor_reach;
    h.applies.push_back(applies ? 1 : 0);
    // checked where at least 1% of the material lies above the edge: in the sparse tail the
    // few particle visits make the block errors meaningless
    if (applies && he.value[4 * e + 2] >= 0.01 * w_total) {
      ++h.n_checked;
      const double res = std::abs(he.value[4 * e + 3]);
      const double err = he.err[4 * e + 3];
      if (err > 0) {
        h.max_pull = std::max(h.max_pull, res / err);
      } else if (res > 1e-12 * w_total) {
        h.max_pull = INFINITY;
      }
      h.max_rel = std::max(h.max_rel, res / w_total);
    }
  }
  return h;
}

}  // namespace

FieldsResult reduce_fields(const std::vector<const core::RunRecord*>& runs, int merge,
                           double restitution) {
  if (runs.empty()) throw std::invalid_argument("reduce_fields: no runs");
  for (const auto* r : runs) {
    if (auto m = check_run(*r); !m.empty()) throw std::invalid_argument(m);
    if (auto m = check_same_system(*runs[0], *r); !m.empty()) throw std::invalid_argument(m);
  }
  if (auto m = check_merge(runs[0]->profiles, merge); !m.empty()) throw std::invalid_argument(m);
  if (!(restitution > 0 && restitution <= 1))
    throw std::invalid_argument("restitution r = " + core::number_text(restitution, 12) +
                                ": must be in (0, 1]");

  const auto& r0 = *runs[0];
  Grid G;
  G.K = r0.profiles.n_slabs;
  G.merge = merge;
  G.KM = G.K / merge;
  G.dz = r0.profiles.dz;
  G.dzm = G.dz * merge;
  G.z_lo = r0.profiles.z_lo;
  G.area = r0.l * r0.l;
  G.vp = kPi * r0.d * r0.d * r0.d / 6.0;
  const int R = static_cast<int>(runs.size());
  FieldsResult out;
  Rows prow, trow;
  std::vector<int> pseed;
  std::vector<bool> pfirst;
  std::int64_t samples_total = 0, above_total = 0;
  block_rows(runs, G, prow, trow, pseed, pfirst, samples_total, above_total);
  auto& tt = out.totals;
  tt.N = static_cast<double>(r0.N);
  tt.N_above_top = static_cast<double>(above_total) / static_cast<double>(samples_total);
  // The mass above the column enters the bed's mass as a constant (its pooled value).
  const TheoryInputs theory{r0.g,
                            r0.mass / G.vp,
                            restitution,
                            r0.d,
                            r0.mass * tt.N_above_top / G.area,
                            default_split_rules()};
  profiles_of(prow, pseed, R, G, theory, out.profiles, out.frequency);
  column_totals(trow, pseed, pfirst, R, G, tt, out.halves);
  tt.N_rel_error = std::abs(tt.N_recovered.value + tt.N_above_top - tt.N) / tt.N;
  tt.runs = R;
  tt.blocks = static_cast<int>(prow.size());
  energy_totals(runs, G, tt, out.halves);
  derived_totals(r0.d, tt);
  out.hydrostatic = hydrostatic_check(runs, pseed, G, tt);
  return out;
}

}  // namespace analysis
