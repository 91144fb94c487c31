// The figures' data files and images (docs/PHYSICS.md section 5). Each figure is one CSV (two for
// Fig. 5) in long format, written with io::write_csv (header "name [unit]"), whose first
// columns are keys: family (0 = dissipative, 1 = quasi-elastic, further families 2, 3, ... in
// the order given) and d. gnuplot draws PNG (pngcairo) and SVG from the CSVs alone with the
// scripts in stages/render/gnuplot/; the command line passes only file names and legend text.
#pragma once
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "claims/family.h"
#include "core/number_text.h"
#include "io/code_version.h"
#include "io/csv.h"
#include "io/errors.h"
#include "render/study.h"

namespace render {

struct Figure {
  std::string name;               // "fig1"
  std::string script;             // "fig1.gp"
  std::vector<std::string> csvs;  // file names inside figures/
  std::string legend;             // gnuplot -e assignments of the legend text
};

inline std::vector<std::string> provenance(const Study& s, const std::string& what) {
  return {what, std::string("render ") + io::code_version() + " from study folder " + s.dir};
}

// gnuplot string literal (double quotes); the text may not hold quotes or backslashes.
inline std::string gp_string(const std::string& s) {
  for (char c : s)
    if (c == '"' || c == '\\' || c == '\'' || c == '\n')
      throw io::InputError("path or label \"" + s +
                           "\": quotes, backslashes and newlines are not allowed (gnuplot)");
  return "\"" + s + "\"";
}

// nfam, and per family k = 1, 2, ...: fam<k> (its label), ds<k> (its diameters, decreasing, in
// full precision to select rows) and dl<k> (the same for legends).
inline std::string family_legend(const Study& s) {
  std::string out = "nfam=" + std::to_string(s.families.size()) + "; ";
  for (std::size_t k = 0; k < s.families.size(); ++k) {
    std::string ds, dl;
    for (const auto& sd : s.families[k].sds) {
      ds += (ds.empty() ? "" : " ") + core::number_text(sd.d);
      dl += (dl.empty() ? "" : " ") + fmt(sd.d);
    }
    const auto K = std::to_string(k + 1);
    out += "fam" + K + "=" + gp_string(family_label(s.families[k].name)) + "; ds" + K + "=" +
           gp_string(ds) + "; dl" + K + "=" + gp_string(dl) + "; ";
  }
  return out;
}

// ---- the CSVs --------------------------------------------------------------------------------

using Columns = std::vector<std::vector<double>>;

inline Figure fig1_csv(const Study& s, const fs::path& dir) {
  Figure f{"fig1", "fig1.gp", {"fig1.csv"}, ""};
  Columns c(8);
  std::string titles;
  for (std::size_t i = 0; i < s.fig1.size(); ++i) {
    const auto& r = s.fig1[i];
    // back to front (decreasing y): a viewer at y = -inf sees the front spheres on top
    std::vector<std::size_t> order(r.x.size());
    for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return r.y[a] > r.y[b]; });
    for (std::size_t p : order) {
      const double row[8] = {
          static_cast<double>(i + 1), r.d, r.l, r.x[p], r.y[p], r.z[p], r.d / 2, r.speed[p]};
      for (int k = 0; k < 8; ++k) c[static_cast<std::size_t>(k)].push_back(row[k]);
    }
    titles += "title" + std::to_string(i + 1) + "=" +
              gp_string("d = " + fmt(r.d) + ", N = " + std::to_string(r.N)) + "; ";
  }
  io::write_csv((dir / "fig1.csv").string(),
                {"panel [1]", "d [d_1]", "l [d_1]", "x [d_1]", "y [d_1]", "z [d_1]", "radius [d_1]",
                 "speed [sqrt(g d_1)]"},
                c, provenance(s, "Fig. 1: the last snapshot of each fig1 run (base l not scaled)"));
  f.legend = "npanel=" + std::to_string(s.fig1.size()) + "; " + titles;
  return f;
}

inline Figure fig2_csv(const Study& s, const fs::path& dir) {
  Figure f{"fig2", "fig2.gp", {"fig2.csv"}, family_legend(s)};
  Columns c(7);
  for (std::size_t k = 0; k < s.families.size(); ++k)
    for (const auto& sd : s.families[k].sds)
      for (std::size_t i = 0; i < sd.phi.z.size(); ++i) {
        const double row[7] = {static_cast<double>(k), sd.d,      sd.phi.z[i], sd.phi.y[i],
                               sd.phi.err[i],          sd.T.y[i], sd.T.err[i]};
        for (int j = 0; j < 7; ++j) c[static_cast<std::size_t>(j)].push_back(row[j]);
      }
  io::write_csv(
      (dir / "fig2.csv").string(),
      {"family [1]", "d [d_1]", "z [d_1]", "phi [1]", "phi_err [1]", "T [g d_1]", "T_err [g d_1]"},
      c, provenance(s, "Fig. 2: <phi(z)>_t and <T*(z)>_t per S_d (coarsegrain)"));
  // The continuum solutions of each family's smallest d (the limit the S_d approach), when the
  // study has CONTINUUM.h5 files.
  Columns cc(6);
  for (std::size_t k = 0; k < s.families.size(); ++k) {
    if (s.families[k].sds.empty()) continue;
    const auto& sd = s.families[k].sds.back();
    for (std::size_t m = 0; m < sd.continuum.size(); ++m) {
      const auto& mode = sd.continuum[m];
      if (!mode.converged) continue;
      const double code = mode.name == "floor_T" ? 0 : 1;
      for (std::size_t i = 0; i < mode.phi.z.size(); ++i) {
        const double row[6] = {static_cast<double>(k), sd.d,          code,
                               mode.phi.z[i],          mode.phi.y[i], mode.T.y[i]};
        for (int j = 0; j < 6; ++j) cc[static_cast<std::size_t>(j)].push_back(row[j]);
      }
    }
  }
  if (cc[0].empty()) return f;  // no continuum stage in this study: fig2.gp draws without it
  io::write_csv((dir / "fig2_continuum.csv").string(),
                {"family [1]", "d [d_1]", "mode (0 floor_T; 1 wall_input) [1]", "z [d_1]",
                 "phi [1]", "T [g d_1]"},
                cc, provenance(s, "Fig. 2: continuum solutions of each family's smallest d"));
  f.csvs.push_back("fig2_continuum.csv");
  return f;
}

inline Figure fig3_csv(const Study& s, const fs::path& dir) {
  Figure f{"fig3", "fig3.gp", {"fig3.csv"}, family_legend(s)};
  Columns c(12);
  for (std::size_t k = 0; k < s.families.size(); ++k)
    for (const auto& sd : s.families[k].sds) {
      const double row[12] = {static_cast<double>(k), sd.d,
                              sd.n_per_area(),        sd.I_d_over_d.v,
                              sd.I_d_over_d.err,      sd.T_tot.v,
                              sd.T_tot.err,           sd.I_d_over_dT.v,
                              sd.I_d_over_dT.err,     sd.J_in.v / sd.d,
                              sd.J_in.err / sd.d,     sd.closure.v};
      for (int j = 0; j < 12; ++j) c[static_cast<std::size_t>(j)].push_back(row[j]);
    }
  io::write_csv((dir / "fig3.csv").string(),
                {"family [1]", "d [d_1]", "N_per_area [d_1^-2]",
                 "I_d_over_d [m_1 g^(3/2) d_1^(-3/2)]", "I_d_over_d_err [m_1 g^(3/2) d_1^(-3/2)]",
                 "T_tot [g d_1]", "T_tot_err [g d_1]", "I_d_over_dT [m_1 g^(1/2) d_1^(-5/2)]",
                 "I_d_over_dT_err [m_1 g^(1/2) d_1^(-5/2)]", "J_in_over_d [m_1 g^(3/2) d_1^(-3/2)]",
                 "J_in_over_d_err [m_1 g^(3/2) d_1^(-3/2)]", "energy_closure [1]"},
                c, provenance(s, "Fig. 3: totals per S_d (coarsegrain)"));
  return f;
}

// Whether any S_d of the study has an estimate of the frequency's theory (FIELDS.h5).
inline bool has_theory(const Study& s) {
  for (const auto& fam : s.families)
    for (const auto& sd : fam.sds)
      if (sd.theory.sqrt_g_rho_over_m.v > 0 || sd.theory.spring.v > 0) return true;
  return false;
}

inline Figure fig4_csv(const Study& s, const fs::path& dir) {
  Figure f{"fig4",
           "fig4.gp",
           {"fig4.csv"},
           family_legend(s) + "hastheory=" + (has_theory(s) ? "1" : "0") + "; "};
  // 0 where an estimate is not recorded (fig4.gp draws only positive values)
  const auto pos = [](double x) { return x > 0 ? x : 0.0; };
  Columns c(19);
  for (std::size_t k = 0; k < s.families.size(); ++k) {
    const auto& fam = s.families[k];
    const Fit& fit = fam.fit;
    // The free fit over the small d that the a_0 ~ d^(1/2) claim tests (the other fit lines
    // span every d); drawn only over its own diameters (last column).
    const auto& small = small_d_fit(fam);
    // A family of one diameter has no laws against d: those columns 0, as gamma_fit.
    const bool laws = fit.power_laws_ok;
    for (const auto& sd : fam.sds) {
      const bool in_small = small.ok && sd.d <= small.max * (1 + 1e-12);
      const double row[19] = {
          static_cast<double>(k),
          sd.d,
          sd.a_0.v,
          sd.a_0.err,
          laws ? fam.fit.C_half.v * std::sqrt(sd.d) : 0.0,
          laws ? fam.fit.C.v * std::pow(sd.d, fam.fit.beta.v) : 0.0,
          claims::omega_0_v4(sd).v,  // the omega_0 the claims judge (docs/CLAIMS.md)
          claims::omega_0_v4(sd).err,
          claims::omega_mean_v4(fam.fit).v,  // the mean of the same omega_0
          laws ? fam.fit.omega_amp.v * std::pow(sd.d, fam.fit.omega_slope.v) : 0.0,
          small.ok ? small.C * std::pow(sd.d, small.beta.v) : 0.0,
          in_small ? 1.0 : 0.0,
          sd.gamma.v,
          sd.gamma.err,
          fit.gamma_ok ? fit.gamma_amp.v * std::pow(sd.d, fit.gamma_slope.v) : 0.0,
          pos(sd.theory.sqrt_g_rho_over_m.v),
          pos(sd.theory.sqrt_g_rho_over_m.v) > 0 ? sd.theory.sqrt_g_rho_over_m.err : 0.0,
          pos(sd.theory.spring.v),
          pos(sd.theory.spring.v) > 0 ? sd.theory.spring.err : 0.0};
      for (int j = 0; j < 19; ++j) c[static_cast<std::size_t>(j)].push_back(row[j]);
    }
  }
  io::write_csv(
      (dir / "fig4.csv").string(),
      {"family [1]", "d [d_1]", "a_0 [d_1]", "a_0_err [d_1]", "a_0_fit_half [d_1]",
       "a_0_fit_beta [d_1]", "omega_0 [sqrt(g/d_1)]", "omega_0_err [sqrt(g/d_1)]",
       "omega_0_mean [sqrt(g/d_1)]", "omega_0_fit_slope [sqrt(g/d_1)]", "a_0_fit_small_d [d_1]",
       "in_small_d_fit [1]", "gamma [sqrt(g/d_1)]", "gamma_err [sqrt(g/d_1)]",
       "gamma_fit [sqrt(g/d_1)]", "omega_t_sqrt [sqrt(g/d_1)]", "omega_t_sqrt_err [sqrt(g/d_1)]",
       "omega_t_spring [sqrt(g/d_1)]", "omega_t_spring_err [sqrt(g/d_1)]"},
      c,
      provenance(
          s,
          "Fig. 4: LFO amplitude, frequency and damping per S_d (lfo: "
          "omega_0 of the joint oscillator fit over the S_d's seeds where it converged, "
          "else the mean over converged per-seed fits; omega_0_mean: FIT.h5's weighted mean of "
          "the same omega_0; gamma of the per-seed fits), fits (fit): "
          "a_0 = C_half d^(1/2), a_0 = C d^beta, omega_0 = C_w d^slope, "
          "gamma = C_g d^slope_g (a fit's column 0 when not fitted, e.g. "
          "in a family of one diameter); "
          "a_0_fit_small_d: a_0 = C_s d^beta_s over the S_d with "
          "in_small_d_fit = 1 (d <= " +
              (s.families.empty() ? std::string("?") : fmt(s.families.front().fit.small_d.max)) +
              ", the claim's fit); omega_t_sqrt = sqrt(g rho_g / m_s) and "
              "omega_t_spring, the dense-gas spring, from phi(z) (coarsegrain; "
              "0 when not recorded)"));
  return f;
}

inline Figure fig5_csv(const Study& s, const fs::path& dir) {
  Figure f{"fig5", "fig5.gp", {"fig5_spectra.csv", "fig5_q.csv"}, family_legend(s)};
  Columns c(5), q(13);
  for (std::size_t k = 0; k < s.families.size(); ++k)
    for (const auto& sd : s.families[k].sds) {
      for (std::size_t i = 0; i < sd.omega.size(); ++i) {
        const double row[5] = {static_cast<double>(k), sd.d, sd.omega[i], sd.psd[i], sd.psd_err[i]};
        for (int j = 0; j < 5; ++j) c[static_cast<std::size_t>(j)].push_back(row[j]);
      }
      const double r2[13] = {static_cast<double>(k), sd.d,           sd.Q.v,        sd.Q.err,
                             sd.omega_0.v,           sd.omega_0.err, sd.fwhm.v,     sd.fwhm.err,
                             sd.Q_mean_spectrum,     sd.Q_peak.v,    sd.Q_peak.err, sd.omega_peak.v,
                             sd.omega_peak.err};
      for (int j = 0; j < 13; ++j) q[static_cast<std::size_t>(j)].push_back(r2[j]);
    }
  io::write_csv((dir / "fig5_spectra.csv").string(),
                {"family [1]", "d [d_1]", "omega [sqrt(g/d_1)]", "psd [d_1^2 sqrt(d_1/g)]",
                 "psd_err [d_1^2 sqrt(d_1/g)]"},
                c, provenance(s, "Fig. 5: seed-averaged Welch PSD of z_cm per S_d (lfo)"));
  io::write_csv((dir / "fig5_q.csv").string(),
                {"family [1]", "d [d_1]", "Q [1]", "Q_err [1]", "omega_0 [sqrt(g/d_1)]",
                 "omega_0_err [sqrt(g/d_1)]", "fwhm [sqrt(g/d_1)]", "fwhm_err [sqrt(g/d_1)]",
                 "Q_mean_spectrum [1]", "Q_peak [1]", "Q_peak_err [1]", "omega_peak [sqrt(g/d_1)]",
                 "omega_peak_err [sqrt(g/d_1)]"},
                q,
                provenance(s,
                           "Fig. 5: LFO quality per S_d (lfo): Q = omega_0 / gamma of the "
                           "oscillator model; Q_peak = omega_peak / fwhm of the Welch peak"));
  return f;
}

inline Figure fig6_csv(const Study& s, const fs::path& dir) {
  Figure f{"fig6", "fig6.gp", {"fig6.csv"}, family_legend(s)};
  Columns c(13);
  for (std::size_t k = 0; k < s.families.size(); ++k) {
    const auto& fam = s.families[k];
    for (const auto& x : convergence(fam)) {
      const double row[13] = {static_cast<double>(k),
                              x.d,
                              fam.sds.back().d,
                              x.phi.l2,
                              x.phi.l2_err,
                              x.phi.l2_raw,
                              x.phi.max,
                              x.phi.noise,
                              x.T.l2,
                              x.T.l2_err,
                              x.T.l2_raw,
                              x.T.max,
                              x.T.noise};
      bool finite = true;
      for (double v : row) finite = finite && std::isfinite(v);
      if (!finite) continue;  // no reference profile to compare with (REPORT.md says n/a)
      for (int j = 0; j < 13; ++j) c[static_cast<std::size_t>(j)].push_back(row[j]);
    }
  }
  io::write_csv((dir / "fig6.csv").string(),
                {"family [1]", "d [d_1]", "d_ref [d_1]", "dist_phi_L2 [1]", "dist_phi_L2_err [1]",
                 "dist_phi_L2_raw [1]", "dist_phi_max [1]", "noise_phi_L2 [1]", "dist_T_L2 [1]",
                 "dist_T_L2_err [1]", "dist_T_L2_raw [1]", "dist_T_max [1]", "noise_T_L2 [1]"},
                c,
                provenance(s,
                           "Fig. 6: relative distance of each S_d's profiles from the smallest "
                           "d's on the reference grid: L2_raw = ||X_d - X_ref||_2 / "
                           "||X_ref||_2, L2 = the same with the noise floor (noise_L2, the "
                           "profiles' own errors) removed in quadrature, max = max|X_d - "
                           "X_ref| / max|X_ref|; T* only where both phi >= " +
                               fmt(kPhiMinForT)));
  return f;
}

// ---- gnuplot ---------------------------------------------------------------------------------

// The folder of the .gp scripts: --gnuplot-dir, else <exe>/../../stages/render/gnuplot (a build
// folder at the top of the source tree), else ./stages/render/gnuplot.
inline fs::path find_scripts(const std::string& given) {
  std::vector<fs::path> tries;
  if (!given.empty()) {
    tries.push_back(given);
  } else {
    std::error_code ec;
    const auto exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) tries.push_back(exe.parent_path() / ".." / ".." / "stages" / "render" / "gnuplot");
    tries.push_back(fs::current_path() / "stages" / "render" / "gnuplot");
  }
  for (const auto& t : tries)
    if (fs::exists(t / "fig2.gp")) return fs::absolute(t).lexically_normal();
  std::string msg = "gnuplot scripts (fig2.gp ...) not found in";
  for (const auto& t : tries) msg += " " + t.string();
  throw io::InputError(msg + " (pass --gnuplot-dir)");
}

inline void run_gnuplot(const Figure& f, const fs::path& scripts, const fs::path& dir) {
  std::string vars = f.legend;
  for (std::size_t i = 0; i < f.csvs.size(); ++i)
    vars += "csv" + std::to_string(i + 1) + "=" + gp_string((dir / f.csvs[i]).string()) + "; ";
  vars += "out_png=" + gp_string((dir / (f.name + ".png")).string()) + "; ";
  vars += "out_svg=" + gp_string((dir / (f.name + ".svg")).string());
  const fs::path log = dir / (f.name + ".gnuplot.log");
  const std::string cmd = "gnuplot -e '" + vars + "' " + gp_string((scripts / f.script).string()) +
                          " > " + gp_string(log.string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  fs::remove(log);
  if (rc != 0)
    throw io::RunError("gnuplot failed on " + (scripts / f.script).string() + " (status " +
                       std::to_string(rc) + "): " + text.str());
  if (!text.str().empty())
    std::cerr << "render: gnuplot " << f.script << ": " << text.str() << "\n";
  for (const char* ext : {".png", ".svg"}) {
    const auto p = dir / (f.name + ext);
    if (!fs::exists(p) || fs::file_size(p) == 0)
      throw io::RunError("gnuplot " + f.script + " wrote no " + p.string());
  }
}

// figures/redraw.json: what run_gnuplot needs to draw each figure again from its CSVs alone
// (render --redraw), so that a committed report's figures can be redrawn without the runs.
inline nlohmann::json redraw_json(const std::vector<Figure>& figs) {
  nlohmann::json j = {{"figures", nlohmann::json::array()}};
  for (const auto& f : figs)
    j["figures"].push_back(
        {{"name", f.name}, {"script", f.script}, {"csvs", f.csvs}, {"legend", f.legend}});
  return j;
}

// "a=1; b=\"text\"; ": each `;`-separated piece empty or name=value, the value a number or a
// double-quoted string holding no quote, backslash or backquote.
inline bool plain_assignments(const std::string& text) {
  std::stringstream in(text);
  std::string piece;
  while (std::getline(in, piece, ';')) {
    const auto b = piece.find_first_not_of(' ');
    if (b == std::string::npos) continue;
    const auto e = piece.find_last_not_of(' ');
    const std::string a = piece.substr(b, e - b + 1);
    const auto eq = a.find('=');
    if (eq == 0 || eq == std::string::npos) return false;
    for (std::size_t k = 0; k < eq; ++k)
      if (!(std::isalnum(static_cast<unsigned char>(a[k])) || a[k] == '_')) return false;
    const std::string v = a.substr(eq + 1);
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') {
      if (v.substr(1, v.size() - 2).find_first_of("\"'`\\") != std::string::npos) return false;
    } else if (v.empty() || v.find_first_not_of("0123456789.eE+-") != std::string::npos) {
      return false;
    }
  }
  return true;
}

inline std::vector<Figure> figures_from_redraw_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw io::InputError(file.string() + ": cannot be read (render it first)");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  std::vector<Figure> figs;
  if (j.is_discarded() || !j.contains("figures") || !j["figures"].is_array())
    throw io::InputError(file.string() + ": key figures: must be an array of figures");
  try {
    for (const auto& f : j["figures"])
      figs.push_back({f.at("name").get<std::string>(), f.at("script").get<std::string>(),
                      f.at("csvs").get<std::vector<std::string>>(),
                      f.at("legend").get<std::string>()});
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(file.string() + ": key figures: " + e.what());
  }
  // Names only: a figure is drawn from files beside redraw.json by a script of the render's own.
  // The legend goes to `gnuplot -e '...'`, so it must be what render writes: assignments of
  // numbers or double-quoted strings without quotes, backslashes or backquotes.
  for (const auto& f : figs) {
    for (const auto* name : {&f.name, &f.script})
      if (name->empty() || name->find('/') != std::string::npos || name->find("..") == 0)
        throw io::InputError(file.string() + ": key figures: \"" + *name +
                             "\" must be a file name (no folder)");
    if (!plain_assignments(f.legend))
      throw io::InputError(file.string() + ": key figures: the legend of " + f.name +
                           " must be gnuplot assignments of numbers or plain strings");
  }
  return figs;
}

}  // namespace render
