// render: every figure of the paper and REPORT.md from one study's files
// (docs/PHYSICS.md section 5).
//
//   render --study results/<study> --out DIR [--families dissipative,quasi_elastic]
//          [--params params/study/<study>.json] [--gnuplot-dir stages/render/gnuplot]
//   render --redraw DIR [--gnuplot-dir stages/render/gnuplot]
//
// Reads (render/study.h): each family's manifest.json, FIELDS.h5 and LFO.h5 of every S_d, the
// family's FIT.h5, the RUN.h5 attributes of every run (provenance), the last snapshot of every
// fig1 run, and timing.log. Writes:
//   DIR/figures/fig1.csv, fig2.csv, fig3.csv, fig4.csv, fig5_spectra.csv, fig5_q.csv, fig6.csv
//     (render/figures.h: header "name [unit]", provenance comments) and figN.png, figN.svg drawn
//     by gnuplot from them (stages/render/gnuplot/figN.gp), and figures/redraw.json, from which
//     `render --redraw DIR` draws them again without the study folder;
//   DIR/REPORT.md (render/report.h) with the claims' verdicts (the claims library, claims/);
//   one JSON line on stdout: the figures and every claim's verdict.
// Everything is read and validated first; the outputs are produced in a staging folder beside
// DIR and moved into place only when all of them exist, so bad input (exit 2, the message
// names the file) or a gnuplot failure (exit 1) leaves DIR untouched.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "claims/claims.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/stage_main.h"
#include "render/figures.h"
#include "render/report.h"
#include "render/study.h"

namespace fs = std::filesystem;

namespace {

// Writes every CSV and image into stage/figures; returns the figures.
std::vector<render::Figure> draw_figures(const render::Study& s, const fs::path& stage,
                                         const fs::path& scripts) {
  const fs::path dir = stage / "figures";
  fs::create_directories(dir);
  std::vector<render::Figure> figs;
  if (!s.fig1.empty()) figs.push_back(render::fig1_csv(s, dir));
  figs.push_back(render::fig2_csv(s, dir));
  figs.push_back(render::fig3_csv(s, dir));
  figs.push_back(render::fig4_csv(s, dir));
  figs.push_back(render::fig5_csv(s, dir));
  // Fig. 6 compares each family's S_d with its smallest: nothing to draw with one d each.
  if (std::any_of(s.families.begin(), s.families.end(),
                  [](const claims::Family& f) { return f.sds.size() >= 2; }))
    figs.push_back(render::fig6_csv(s, dir));
  for (const auto& f : figs) {
    std::cerr << "render: drawing " << f.name << "\n";
    render::run_gnuplot(f, scripts, dir);
  }
  io::write_text_atomic(dir / "redraw.json", render::redraw_json(figs).dump(2) + "\n");
  return figs;
}

// render --redraw DIR: the figures of DIR/figures drawn again from their CSVs and redraw.json
// alone (a committed report without its study folder); each image is drawn in a staging
// folder and renamed into place, so a failure leaves the old images.
int redraw(const std::string& report_dir, const std::string& gnuplot_dir) {
  const fs::path figs_dir = fs::path(report_dir) / "figures";
  const auto figs = render::figures_from_redraw_json(figs_dir / "redraw.json");
  const auto scripts = render::find_scripts(gnuplot_dir);
  for (const auto& f : figs)
    for (const auto& csv : f.csvs)
      if (!fs::exists(figs_dir / csv))
        throw io::InputError((figs_dir / csv).string() + ": missing (named by redraw.json)");
  const fs::path stage = figs_dir / (".redraw-" + std::to_string(::getpid()));
  fs::remove_all(stage);
  fs::create_directories(stage);
  try {
    for (const auto& f : figs) {
      for (const auto& csv : f.csvs) fs::copy_file(figs_dir / csv, stage / csv);
      std::cerr << "render: redrawing " << f.name << "\n";
      render::run_gnuplot(f, scripts, stage);
    }
    for (const auto& f : figs)
      for (const char* ext : {".png", ".svg"})
        fs::rename(stage / (f.name + ext), figs_dir / (f.name + ext));
  } catch (...) {
    std::error_code ec;
    fs::remove_all(stage, ec);
    throw;
  }
  fs::remove_all(stage);
  nlohmann::json j = {{"redrawn", nlohmann::json::array()}, {"out", figs_dir.string()}};
  for (const auto& f : figs) j["redrawn"].push_back(f.name);
  std::cout << j.dump() << "\n";
  return 0;
}

// Moves the staged files into out (each rename atomic), REPORT.md last; removes figure files of
// an earlier render that this one did not produce.
void commit(const fs::path& stage, const fs::path& out) {
  const fs::path figs = out / "figures";
  fs::create_directories(figs);
  std::set<std::string> made;
  for (const auto& e : fs::directory_iterator(stage / "figures")) {
    made.insert(e.path().filename().string());
    fs::rename(e.path(), figs / e.path().filename());
  }
  for (const auto& e : fs::directory_iterator(figs)) {
    const auto name = e.path().filename().string();
    const auto ext = e.path().extension().string();
    if (name.rfind("fig", 0) == 0 && (ext == ".csv" || ext == ".png" || ext == ".svg") &&
        !made.count(name))
      fs::remove(e.path());
  }
  fs::rename(stage / "REPORT.md", out / "REPORT.md");
  fs::remove_all(stage);
}

nlohmann::json summary(const fs::path& out, const std::vector<render::Figure>& figs,
                       const std::vector<claims::Claim>& claims) {
  nlohmann::json j;
  j["out"] = out.string();
  j["report"] = (out / "REPORT.md").string();
  j["figures"] = nlohmann::json::array();
  for (const auto& f : figs) j["figures"].push_back(f.name);
  j["claims"] = nlohmann::json::array();
  int n[6] = {0, 0, 0, 0, 0, 0};  // claims, then pipeline checks, by verdict
  for (const auto& c : claims) {
    nlohmann::json cj = {{"id", c.id},
                         {"verdict", claims::verdict_name(c.verdict)},
                         {"criteria_version", claims::kCurrentVersion}};
    if (!c.family.empty()) cj["family"] = c.family;
    if (c.check) cj["pipeline_check"] = true;  // not counted among the paper's claims
    if (std::isfinite(c.value)) cj["value"] = c.value;
    for (std::size_t v = 0; v < c.earlier.size(); ++v) {  // verdict_v1, value_v1, verdict_v2, ...
      const std::string tag = "_v" + std::to_string(v + 1);
      cj["verdict" + tag] = claims::verdict_name(c.earlier[v].verdict);
      if (std::isfinite(c.earlier[v].value)) cj["value" + tag] = c.earlier[v].value;
    }
    j["claims"].push_back(cj);
    ++n[static_cast<int>(c.verdict) + (c.check ? 3 : 0)];
  }
  j["supported"] = n[0];
  j["not_supported"] = n[1];
  j["inconclusive"] = n[2];
  j["checks_passed"] = n[3];
  j["checks_failed"] = n[4];
  j["checks_inconclusive"] = n[5];
  return j;
}

int render_study(const std::string& study_dir, const std::string& out_dir,
                 const std::string& families, const std::string& params,
                 const std::string& gnuplot_dir) {
  const auto study = render::read_study(study_dir, io::split(families, ',', true), params);
  const auto scripts = render::find_scripts(gnuplot_dir);
  const auto claims = claims::evaluate_claims(study.families);

  fs::path out = fs::absolute(out_dir).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "report/" -> "report"
  io::require_writable_parent(out);                     // creates the parent, not out itself
  const fs::path stage =
      out.parent_path() / ("." + out.filename().string() + ".render-" + std::to_string(::getpid()));
  fs::remove_all(stage);
  std::vector<render::Figure> figs;
  try {
    figs = draw_figures(study, stage, scripts);
    io::write_text_atomic(stage / "REPORT.md", render::report_markdown(study, figs, claims));
    commit(stage, out);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(stage, ec);
    throw;
  }
  std::cerr << "render: wrote " << (out / "REPORT.md").string() << " and " << figs.size()
            << " figures\n";
  std::cout << summary(out, figs, claims).dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"render: the paper's figures (CSV, PNG, SVG) and REPORT.md from a study folder"};
  std::string study, out, families, params, gnuplot_dir, redraw_dir;
  auto* study_opt = app.add_option("--study", study, "study folder, results/<study>");
  auto* out_opt = app.add_option("--out", out, "output folder (REPORT.md and figures/)");
  auto* redraw_opt =
      app.add_option("--redraw", redraw_dir,
                     "a rendered report folder: draw its figures again from figures/*.csv and "
                     "figures/redraw.json alone (no study folder needed)");
  redraw_opt->excludes(study_opt)->excludes(out_opt);
  study_opt->needs(out_opt);
  out_opt->needs(study_opt);
  app.add_option("--families", families,
                 "comma-separated families (default: every <family>/manifest.json)");
  app.add_option("--params", params, "the study's params file, quoted in the provenance");
  app.add_option("--gnuplot-dir", gnuplot_dir,
                 "folder of the figN.gp scripts (default: stages/render/gnuplot of the source "
                 "tree the binary was built in)");
  return io::parse_and_run("render", app, argc, argv, [&] {
    if (!redraw_dir.empty()) return redraw(redraw_dir, gnuplot_dir);
    if (study.empty())
      throw io::InputError("give --study and --out (a new report) or --redraw (its figures again)");
    return render_study(study, out, families, params, gnuplot_dir);
  });
}
