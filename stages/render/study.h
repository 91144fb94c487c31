// The render stage's inputs, read and validated before anything is written:
//   <study>/<family>/manifest.json   (scale)      runs [{d, tag, seed, N, dir}], fig1 [{d, N, dir}]
//   <study>/<family>/<tag>/FIELDS.h5 (coarsegrain) profiles/{z, phi, phi_err, T, T_err}, totals
//   <study>/<family>/<tag>/LFO.h5    (lfo)         a_0, omega_0, fwhm, Q, spectrum/{omega, psd,
//   ...} <study>/<family>/FIT.h5          (fit)         C_half, beta, omega_mean, omega_slope, the
//                                                  small-d fit, ...
//   <study>/<run dir>/RUN.h5         (simulate)    root attributes for provenance; the last
//                                                  snapshot of each fig1 run
//   <study>/timing.log               lines "<stage> <target> <wall seconds>" (optional)
// Every problem is an io::InputError naming the file and the object.
#pragma once
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/powerlaw_fit.h"
#include "io/continuum_h5.h"
#include "io/errors.h"
#include "io/fields_h5.h"
#include "io/lfo_h5.h"
#include "io/manifest.h"
#include "io/run_h5.h"
#include "render/claims.h"

namespace render {

namespace fs = std::filesystem;

// A measured value, its standard error, the degrees of freedom of that error (NaN: unknown or
// none, e.g. one seed without a blocked error; infinite: many blocks) and, for a fit, the Birge
// ratio already included in err (docs/CLAIMS.md).
struct Value {
  double v = 0, err = 0;
  double dof = std::numeric_limits<double>::quiet_NaN();
  double err_scale = 1;
};

// The continuum (steady hydrodynamics) solution of one S_d, from CONTINUUM.h5 (continuum stage,
// optional): per floor boundary mode, its phi(z) and T(z) on the FIELDS slabs.
struct ContinuumMode {
  std::string name;  // "floor_T" (floor temperature from the simulation) or "wall_input"
  bool converged = false;
  std::string message;
  double T_floor = 0;
  Profile phi, T;  // errors zero: a solution, not a measurement
};

struct Sd {  // one S_d: fields, totals and the LFO of its seeds
  std::string family, tag, dir;
  double d = 0, l = 0;
  std::int64_t N = 0;
  Profile phi, T;
  Value I_d, J_in, I_d_over_d, T_tot, I_d_over_dT, closure, N_recovered;
  Value a_0, omega_0, fwhm, Q;      // omega_0, Q = omega_0 / gamma: the oscillator model's
  Value gamma, s_osc, s_slow;       // its damping rate and the a_0 parts of its two terms
  Value omega_peak, Q_peak;         // the Welch peak's frequency and omega_peak / FWHM
  std::int64_t fits_converged = 0;  // runs whose oscillator fit converged
  double Q_mean_spectrum = 0, omega_d = 0;
  // mean over seeds of the z_cm drift / a_0 (lfo's steadiness check; NaN in older LFO.h5 files
  // and, for the error, with one seed)
  Value drift{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  std::int64_t fields_seeds = 0;  // the seeds coarsegrain reduced (the dof of seed errors + 1)
  std::int64_t lfo_seeds = 0;
  std::int64_t peaks_resolved = 0;  // runs whose LFO peak lfo resolved (a local maximum)
  std::vector<double> omega, psd, psd_err;
  std::vector<core::RunRecord> runs;  // the root attributes of each seed's RUN.h5
  std::string fields_version, lfo_version;
  std::vector<ContinuumMode> continuum;  // empty when the S_d has no CONTINUUM.h5
  double n_per_area() const { return static_cast<double>(N) / (l * l); }
};

// a_0 = C d^beta over the diameters d <= max (FIT.h5 small_d_*).
struct SmallDFit {
  bool ok = false;
  double max = 0, C = 0;
  Value beta;
  std::vector<double> d;
  std::string why;  // when not ok
};

struct Fit {  // FIT.h5 of a family
  // false for a family of one diameter: the fits below are NaN, power_laws_why says so
  bool power_laws_ok = true;
  std::string power_laws_why;
  Value C_half, C, beta, omega_mean, omega_amp, omega_slope;
  Value gamma_amp, gamma_slope;  // gamma = C d^slope (when gamma_ok)
  bool gamma_ok = false;
  std::string gamma_why;
  bool omega_ok = true;  // omega_mean and omega_slope exist (FIT.h5 omega_ok)
  std::string omega_why;
  SmallDFit small_d;
  double chi2_dof_half = 0, chi2_dof = 0, omega_slope_chi2_dof = 0;
  std::int64_t n_diameters = 0;
};

struct Family {
  std::string name;
  std::vector<Sd> sds;  // decreasing d
  Fit fit;
};

struct Fig1Run {
  std::string file, code_version;
  double d = 0, l = 0, time = 0;
  std::int64_t N = 0;
  std::vector<double> x, y, z, speed;
};

struct TimingEntry {
  std::string stage, target;
  double seconds = 0;
};

struct Study {
  std::string dir, name;
  std::vector<Family> families;
  std::vector<Fig1Run> fig1;
  std::vector<TimingEntry> timing;
  bool has_timing = false;
  int timing_bad_lines = 0;
  std::string params_file, params_text;
};

// ---- small readers ---------------------------------------------------------------------------

inline void require_file(const fs::path& p, const std::string& what) {
  if (!fs::exists(p)) throw io::InputError(p.string() + ": no such file (" + what + ")");
}

inline void check_d(const std::string& file, double found, double expected) {
  if (std::abs(found - expected) > 1e-9 * expected)
    throw io::InputError(file + ": attribute d = " + fmt(found, 12) +
                         " but the manifest says d = " + fmt(expected, 12));
}

// ---- FIELDS.h5, LFO.h5, FIT.h5, RUN.h5 -------------------------------------------------------

// A coarsegrain total: its error is the larger of the seed-to-seed error (n_seeds - 1 degrees
// of freedom) and the blocked one (blocks - 1).
inline Value value_of(const core::Quantity& q, std::size_t n_seeds, int blocks) {
  const double dof = q.err_seeds >= q.err_blocks ? static_cast<double>(n_seeds) - 1
                                                 : static_cast<double>(blocks) - 1;
  return {q.value, q.err, dof, 1};
}

inline void read_fields(const fs::path& file, Sd& sd) {
  const auto f = io::read_fields_h5(file.string());
  check_d(file.string(), f.d, sd.d);
  sd.l = f.l;
  sd.N = f.N;
  sd.fields_version = f.code_version;
  const auto& p = f.profiles;
  sd.phi = {p.z, p.phi.value, p.phi.err};
  sd.T = {p.z, p.T.value, p.T.err};
  const auto& t = f.totals;
  const std::size_t n = f.seeds.size();
  sd.fields_seeds = static_cast<std::int64_t>(n);
  sd.I_d = value_of(t.I_d, n, t.blocks);
  sd.J_in = value_of(t.J_in, n, t.blocks);
  sd.I_d_over_d = value_of(t.I_d_over_d, n, t.blocks);
  sd.T_tot = value_of(t.T_tot, n, t.blocks);
  sd.I_d_over_dT = value_of(t.I_d_over_dT, n, t.blocks);
  sd.closure = value_of(t.energy_closure, n, t.blocks);
  sd.N_recovered = value_of(t.N_recovered, n, t.blocks);
}

// An LFO.h5 or FIT.h5 of another family in this family's folder must not be judged as ours.
inline void check_family(const std::string& file, const std::string& found,
                         const std::string& family) {
  if (found != family)
    throw io::InputError(file + ": attribute family = \"" + found +
                         "\" but the manifest is of family \"" + family + "\"");
}

inline Value value_of(const core::ValueErr& v, double dof) {
  return {v.value, v.err, dof, 1};
}

inline void read_lfo(const fs::path& file, Sd& sd) {
  const auto r = io::read_lfo_h5(file.string());
  check_d(file.string(), r.d, sd.d);
  check_family(file.string(), r.family, sd.family);
  sd.lfo_version = r.code_version;
  // Seed-to-seed errors have n_seeds - 1 degrees of freedom; a single seed's a_0 has a blocked
  // error (many blocks), its other values none.
  const double seeds_dof = static_cast<double>(r.n_seeds) - 1;
  const double inf = std::numeric_limits<double>::infinity();
  sd.a_0 = value_of(r.a_0, r.n_seeds > 1 ? seeds_dof : inf);
  // The oscillator's means are over the converged fits only: their seed errors have
  // fits_converged - 1 degrees of freedom.
  const double fits_dof = static_cast<double>(r.fits_converged) - 1;
  sd.omega_0 = value_of(r.omega_0, fits_dof);
  sd.fwhm = value_of(r.fwhm, seeds_dof);
  sd.Q = value_of(r.Q, fits_dof);
  sd.gamma = value_of(r.gamma, fits_dof);
  sd.s_osc = value_of(r.s_osc, fits_dof);
  sd.s_slow = value_of(r.s_slow, fits_dof);
  sd.omega_peak = value_of(r.omega_peak, seeds_dof);
  sd.Q_peak = value_of(r.Q_peak, seeds_dof);
  sd.fits_converged = r.fits_converged;
  sd.Q_mean_spectrum = r.Q_mean_spectrum;
  sd.omega_d = r.omega_d;
  sd.drift = value_of(r.drift_over_a0, seeds_dof);
  sd.lfo_seeds = r.n_seeds;
  sd.peaks_resolved = r.peaks_resolved;
  sd.omega = r.omega;
  sd.psd = r.psd;
  sd.psd_err = r.psd_err;
}

// CONTINUUM.h5 of an S_d when it exists (the continuum stage is optional for a study).
inline void read_continuum(const fs::path& file, Sd& sd) {
  if (!fs::exists(file)) return;
  const core::ContinuumRecord r = io::read_continuum_h5(file.string());
  check_d(file.string(), r.d, sd.d);
  for (const auto& c : r.modes) {
    ContinuumMode m;
    m.name = c.name;
    m.converged = c.converged;
    m.message = c.message;
    m.T_floor = c.T_floor;
    if (m.converged) {  // an unconverged mode is kept for the report's table, without profiles
      const std::vector<double> zero(c.z.size(), 0.0);
      m.phi = {c.z, c.phi, zero};
      m.T = {c.z, c.T, zero};
    }
    sd.continuum.push_back(m);
  }
}

// The render view of a family's fits (FIT.h5).
// A fit's value with its error, the fit's dof and its Birge ratio (analysis::birge_ratio).
inline Value fit_value(double v, double err, const core::FitLine& l) {
  return {v, err, static_cast<double>(l.dof), analysis::birge_ratio(l.chi2_dof)};
}

inline Fit fit_of(const core::FitRecord& r) {
  Fit f;
  f.n_diameters = static_cast<std::int64_t>(r.d.size());
  f.power_laws_ok = r.power_laws_ok;
  f.power_laws_why = r.power_laws_why;
  f.C_half = fit_value(r.half.C, r.half.C_err, r.half);
  f.C = fit_value(r.free.C, r.free.C_err, r.free);
  f.beta = fit_value(r.free.beta, r.free.beta_err, r.free);
  const double n = static_cast<double>(r.d.size());
  f.omega_mean = {r.omega_mean.value, r.omega_mean.err, n - 1,
                  analysis::birge_ratio(r.omega_mean_chi2_dof)};
  f.omega_amp = fit_value(r.omega.C, r.omega.C_err, r.omega);
  f.omega_slope = fit_value(r.omega.beta, r.omega.beta_err, r.omega);
  f.omega_ok = r.omega_ok;
  f.omega_why = r.omega_why;
  f.gamma_ok = r.gamma_ok;
  f.gamma_why = r.gamma_why;
  f.gamma_amp = fit_value(r.damping.C, r.damping.C_err, r.damping);
  f.gamma_slope = fit_value(r.damping.beta, r.damping.beta_err, r.damping);
  f.chi2_dof_half = r.half.chi2_dof;  // NaN when dof = 0
  f.chi2_dof = r.free.chi2_dof;
  f.omega_slope_chi2_dof = r.omega.chi2_dof;
  f.small_d.ok = r.small_d_ok;
  f.small_d.why = r.small_d_why;
  f.small_d.d = r.small_d_diameters;
  f.small_d.max = r.small_d_max;
  f.small_d.C = r.small_d.C;
  f.small_d.beta = fit_value(r.small_d.beta, r.small_d.beta_err, r.small_d);
  return f;
}

inline Fit read_fit(const fs::path& file, std::size_t n_sd, const std::string& family) {
  const auto r = io::read_fit_h5(file.string());
  check_family(file.string(), r.family, family);
  if (r.d.size() != n_sd)
    throw io::InputError(file.string() + ": attribute n_diameters = " + std::to_string(r.d.size()) +
                         " but the manifest lists " + std::to_string(n_sd) + " diameters");
  return fit_of(r);
}

inline core::RunRecord read_run_info(const fs::path& file) {
  require_file(file, "simulate output");
  return io::read_run_h5_attributes(file.string());
}

inline Fig1Run read_fig1(const fs::path& file, double d) {
  require_file(file, "Fig. 1 run");
  const auto rec = io::read_run_h5(file.string());
  if (rec.snapshots.empty()) throw io::InputError(file.string() + ": no snapshot for Fig. 1");
  check_d(file.string(), rec.d, d);
  const auto& s = rec.snapshots.back();
  const auto N = static_cast<std::size_t>(rec.N);
  if (s.position.size() != 3 * N || s.velocity.size() != 3 * N)
    throw io::InputError(file.string() + ": last snapshot holds " +
                         std::to_string(s.position.size() / 3) +
                         " particles, N = " + std::to_string(rec.N));
  Fig1Run f;
  f.file = file.string();
  f.code_version = rec.code_version;
  f.d = rec.d;
  f.l = rec.l;
  f.N = rec.N;
  f.time = s.time;
  for (std::size_t i = 0; i < N; ++i) {
    f.x.push_back(s.position[3 * i]);
    f.y.push_back(s.position[3 * i + 1]);
    f.z.push_back(s.position[3 * i + 2]);
    f.speed.push_back(std::hypot(s.velocity[3 * i], s.velocity[3 * i + 1], s.velocity[3 * i + 2]));
  }
  return f;
}

// ---- manifest and study ----------------------------------------------------------------------

inline Family read_family(const fs::path& study, const std::string& name,
                          std::vector<Fig1Run>& fig1) {
  const fs::path mf = study / name / "manifest.json";
  const auto m = io::read_manifest(mf.string());
  Family fam;
  fam.name = name;
  std::map<std::string, std::size_t> by_tag;
  for (std::size_t i = 0; i < m.runs.size(); ++i) {
    const auto& run = m.runs[i];
    if (!by_tag.count(run.tag)) {
      by_tag[run.tag] = fam.sds.size();
      Sd sd;
      sd.family = name;
      sd.tag = run.tag;
      sd.d = run.d;
      sd.dir = name + "/" + run.tag;
      fam.sds.push_back(sd);
    }
    auto& sd = fam.sds[by_tag[run.tag]];
    if (sd.d != run.d)
      throw io::InputError(mf.string() + ": runs[" + std::to_string(i) + "]: d = " + fmt(run.d) +
                           " differs from tag " + run.tag);
    sd.runs.push_back(read_run_info(study / run.dir / "RUN.h5"));
  }
  std::sort(fam.sds.begin(), fam.sds.end(), [](const Sd& a, const Sd& b) { return a.d > b.d; });
  for (auto& sd : fam.sds) {
    read_fields(study / sd.dir / "FIELDS.h5", sd);
    read_lfo(study / sd.dir / "LFO.h5", sd);
    read_continuum(study / sd.dir / "CONTINUUM.h5", sd);
  }
  fam.fit = read_fit(study / name / "FIT.h5", fam.sds.size(), name);
  for (const auto& f : m.fig1) fig1.push_back(read_fig1(study / f.dir / "RUN.h5", f.d));
  return fam;
}

// Families with a manifest.json, "dissipative" and "quasi_elastic" first.
inline std::vector<std::string> discover_families(const fs::path& study) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(study))
    if (e.is_directory() && fs::exists(e.path() / "manifest.json"))
      names.push_back(e.path().filename().string());
  const auto rank = [](const std::string& n) {
    return n == "dissipative" ? 0 : n == "quasi_elastic" ? 1 : 2;
  };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
  });
  return names;
}

// One entry per target: a target made again (a rerun, or two makes at once that both ran it)
// keeps its last line. A last line without its newline (a write cut short) is not complete and
// counts as a bad line, as does any line not of the form "<stage> <target> <seconds>".
inline void read_timing(const fs::path& file, Study& s) {
  if (!fs::exists(file)) return;
  s.has_timing = true;
  std::ifstream in(file);
  std::string line;
  std::map<std::string, std::size_t> index;  // target -> its entry in s.timing
  while (std::getline(in, line)) {
    const bool complete = !in.eof();
    std::istringstream ls(line);
    TimingEntry t;
    std::string rest;
    if (!complete || !(ls >> t.stage >> t.target >> t.seconds) || (ls >> rest) ||
        !std::isfinite(t.seconds) || t.seconds < 0) {
      if (!line.empty()) ++s.timing_bad_lines;
      continue;
    }
    const auto [at, added] = index.emplace(t.target, s.timing.size());
    if (added)
      s.timing.push_back(t);
    else
      s.timing[at->second] = t;
  }
}

inline Study read_study(const std::string& dir, const std::vector<std::string>& families,
                        const std::string& params_file) {
  const fs::path p(dir);
  if (!fs::is_directory(p)) throw io::InputError(dir + ": no such study folder (--study)");
  Study s;
  s.dir = dir;
  s.name = fs::absolute(p).lexically_normal().filename().string();
  if (s.name.empty()) s.name = fs::absolute(p).lexically_normal().parent_path().filename().string();
  const auto names = families.empty() ? discover_families(p) : families;
  if (names.empty())
    throw io::InputError(dir + ": no <family>/manifest.json in the study folder (run scale first)");
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (!seen.insert(n).second) throw io::InputError("--families: " + n + " is given twice");
    s.families.push_back(read_family(p, n, s.fig1));
  }
  std::sort(s.fig1.begin(), s.fig1.end(),
            [](const Fig1Run& a, const Fig1Run& b) { return a.d < b.d; });  // paper: 0.25 first
  read_timing(p / "timing.log", s);
  if (!params_file.empty()) {
    require_file(params_file, "--params");
    std::ifstream in(params_file);
    std::stringstream ss;
    ss << in.rdbuf();
    s.params_file = params_file;
    s.params_text = ss.str();
  }
  return s;
}

}  // namespace render
