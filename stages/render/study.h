// The render stage's inputs, read and validated before anything is written, into the claims
// library's model (claims/model.h, claims/records.h):
//   <study>/<family>/manifest.json   (scale)       runs [{d, tag, seed, N, dir}], fig1 [{d, N,
//   dir}] <study>/<family>/<tag>/FIELDS.h5 (coarsegrain) profiles/{z, phi, phi_err, T, T_err},
//   totals <study>/<family>/<tag>/LFO.h5    (lfo)         a_0, omega_0, fwhm, Q, spectrum/{omega,
//   psd} <study>/<family>/<tag>/CONTINUUM.h5 (continuum, optional) the steady solutions
//   <study>/<family>/FIT.h5          (fit)         C_half, beta, omega_mean, omega_slope, the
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

#include "claims/model.h"
#include "claims/records.h"
#include "claims/text.h"
#include "io/continuum_h5.h"
#include "io/errors.h"
#include "io/fields_h5.h"
#include "io/lfo_h5.h"
#include "io/manifest.h"
#include "io/run_h5.h"

namespace render {

namespace fs = std::filesystem;

// render reads the study into the claims library's model (claims/model.h), which judges it, and
// draws and writes what it measured: the model and its text helpers are render's vocabulary.
using namespace claims;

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

inline void read_fields(const fs::path& file, Sd& sd) {
  const auto f = io::read_fields_h5(file.string());
  check_d(file.string(), f.d, sd.d);
  add_fields(f, sd);
}

// An LFO.h5 or FIT.h5 of another family in this family's folder must not be judged as ours.
inline void check_family(const std::string& file, const std::string& found,
                         const std::string& family) {
  if (found != family)
    throw io::InputError(file + ": attribute family = \"" + found +
                         "\" but the manifest is of family \"" + family + "\"");
}

inline void read_lfo(const fs::path& file, Sd& sd) {
  const auto r = io::read_lfo_h5(file.string());
  check_d(file.string(), r.d, sd.d);
  check_family(file.string(), r.family, sd.family);
  add_lfo(r, sd);
}

// CONTINUUM.h5 of an S_d when it exists (the continuum stage is optional for a study).
inline void read_continuum(const fs::path& file, Sd& sd) {
  if (!fs::exists(file)) return;
  const core::ContinuumRecord r = io::read_continuum_h5(file.string());
  check_d(file.string(), r.d, sd.d);
  add_continuum(r, sd);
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
