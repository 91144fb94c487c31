#include "claims/family.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/powerlaw_fit.h"
#include "claims/text.h"

namespace claims {

std::vector<SdDistance> convergence(const Family& f) {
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

Family down_to(const Family& f, double d_min) {
  Family out = f;
  std::erase_if(out.sds, [&](const Sd& s) { return s.d < d_min; });
  return out;
}

Family down_to_max(const Family& f, double d_max) {
  Family out = f;
  std::erase_if(out.sds, [&](const Sd& s) { return s.d > d_max * (1 + 1e-12); });
  return out;
}

std::vector<ContinuumDistance> continuum_distances(const Family& f) {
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

const SmallDFit& small_d_fit(const Family& f) {
  return f.fit.small_d;
}

SmallDFit small_d_fit(const Family& f, double d_max) {
  if (std::abs(f.fit.small_d.max - d_max) <= 1e-12 * d_max) return f.fit.small_d;
  SmallDFit s;
  s.max = d_max;
  std::vector<double> a, e;
  for (const auto& sd : f.sds)
    if (sd.d <= d_max * (1 + 1e-12))
      s.d.push_back(sd.d), a.push_back(sd.a_0.v), e.push_back(sd.a_0.err);
  try {
    const auto fit = analysis::fit_power_law(s.d, a, e);
    s.ok = true;
    s.C = fit.C;
    s.beta = {fit.beta, fit.beta_err, static_cast<double>(fit.dof), fit.err_scale};
  } catch (const std::invalid_argument& ex) {
    s.why = ex.what();
  }
  return s;
}

std::string unresolved_peaks(const Family& f) {
  std::string s;
  for (const auto& sd : f.sds)
    if (sd.peaks_resolved < sd.lfo_seeds)
      s += (s.empty() ? "" : ", ") + std::string("d = ") + fmt(sd.d) + " (" +
           std::to_string(sd.peaks_resolved) + "/" + std::to_string(sd.lfo_seeds) + ")";
  return s;
}

std::string converged_counts(const Family& f) {
  std::string u;
  for (const auto& sd : f.sds)
    if (sd.fits_converged < sd.lfo_seeds)
      u += (u.empty() ? "" : ", ") + std::string("d = ") + fmt(sd.d) + " (" +
           std::to_string(sd.fits_converged) + "/" + std::to_string(sd.lfo_seeds) + ")";
  return u;
}

std::vector<Point> points(const Family& f, Value Sd::*q) {
  std::vector<Point> p;
  for (const auto& s : f.sds) p.push_back({s.d, (s.*q).v, (s.*q).err, (s.*q).dof});
  return p;
}

std::string d_list(const Family& f) {
  std::string s;
  for (const auto& sd : f.sds) s += (s.empty() ? "" : ", ") + fmt(sd.d);
  return s;
}

std::string all_d(const Family& f) {
  return "all d (" + d_list(f) + ")";
}

double err_of(const Value& v, const Criteria& c) {
  return c.birge ? v.err : v.err / v.err_scale;
}

double profile_dof(const Sd& s) {
  return static_cast<double>(s.fields_seeds) - 1;
}

std::vector<Point> distance_points(const Family& f, bool of_phi) {
  std::vector<Point> p;
  if (f.sds.empty()) return p;
  const double ref_dof = profile_dof(f.sds.back());
  for (const auto& x : convergence(f)) {
    const auto& sd =
        *std::find_if(f.sds.begin(), f.sds.end(), [&](const Sd& s) { return s.d == x.d; });
    const Distance& dist = of_phi ? x.phi : x.T;
    p.push_back({x.d, dist.l2, dist.l2_err, std::min(ref_dof, profile_dof(sd))});
  }
  return p;
}

std::string distance_text(const std::vector<Point>& p) {
  std::string m;
  for (const auto& x : p) m += " " + pm(x.value, x.err, 3) + " (d=" + fmt(x.d) + ")";
  return m;
}

double shared_reference(const Family* diss, const Family* qe) {
  if (!diss || !qe || diss->sds.empty() || qe->sds.empty()) return 0;
  const double ref = std::max(diss->sds.back().d, qe->sds.back().d);
  const auto has = [&](const Family* f) {
    return std::any_of(f->sds.begin(), f->sds.end(), [&](const Sd& s) { return s.d == ref; });
  };
  return has(diss) && has(qe) ? ref : 0;
}

Value peak_slope(const Family& f) {
  std::vector<double> d, w, e;
  for (const auto& s : f.sds)
    d.push_back(s.d), w.push_back(s.omega_peak.v), e.push_back(s.omega_peak.err);
  try {
    const auto fit = analysis::fit_power_law(d, w, e);
    return {fit.beta, fit.beta_err, static_cast<double>(fit.dof), fit.err_scale};
  } catch (const std::invalid_argument&) {
    return {NAN, NAN, NAN, 1};
  }
}

std::vector<PairDistance> neighbour_distances(const Family& f) {
  std::vector<PairDistance> out;
  for (std::size_t i = 0; i + 1 < f.sds.size(); ++i) {
    const Sd& a = f.sds[i];
    const Sd& b = f.sds[i + 1];  // the smaller d: its finer slabs are the grid
    const auto mask = dense_mask(a.phi, b.phi);
    out.push_back({a.d, b.d, profile_distance(a.phi, b.phi), profile_distance(a.T, b.T, &mask)});
  }
  return out;
}

std::vector<Point> successive_distances(const Family& f, bool of_phi,
                                        std::vector<std::pair<double, double>>* pairs) {
  std::vector<Point> out;
  const auto all = neighbour_distances(f);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Distance& dist = of_phi ? all[i].phi : all[i].T;
    out.push_back({std::sqrt(all[i].d_hi * all[i].d_lo), dist.l2, dist.l2_err,
                   std::min(profile_dof(f.sds[i]), profile_dof(f.sds[i + 1]))});
    if (pairs) pairs->push_back({all[i].d_hi, all[i].d_lo});
  }
  return out;
}

Family within(const Family& f, double d_min, double d_max) {
  Family out = f;
  std::erase_if(
      out.sds, [&](const Sd& s) { return s.d > d_max * (1 + 1e-12) || s.d < d_min * (1 - 1e-12); });
  return out;
}

const Value& omega_0_v4(const Sd& sd) {
  return kOmega0Source == Omega0Source::joint_fit ? sd.omega_0_joint : sd.omega_0;
}

const Value& omega_mean_v4(const Fit& fit) {
  return kOmega0Source == Omega0Source::joint_fit ? fit.joint_omega_mean : fit.omega_mean;
}

const char* omega_0_v4_source() {
  return kOmega0Source == Omega0Source::joint_fit
             ? "the joint oscillator fit over the S_d's seeds"
             : "the mean over converged per-seed oscillator fits";
}

std::string floor_restitution(const Family& f) {
  if (f.sds.empty()) return "no S_d";
  bool equal = true;
  for (const auto& sd : f.sds) equal = equal && sd.r_wall == sd.r;
  const Sd& big = f.sds.front();
  return std::string(equal ? "r_w = r_d at every d" : "r_w differs from r_d") +
         " (d = " + fmt(big.d) + ": r = " + fmt(big.r) + ", r_w = " + fmt(big.r_wall) + ")";
}

const Family* find_family(const std::vector<Family>& families, const std::string& name) {
  for (const auto& f : families)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace claims
