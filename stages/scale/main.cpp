// scale: the run files of one family of a study (docs/PHYSICS.md sections 2 and 8).
//   scale --reference params/reference/dissipative.json --study params/study/ci.json --out
//   results/ci
// writes DIR/<family>/<d>/seed<k>/RUN.json for every diameter and seed, the Fig. 1 variant
// DIR/fig1/<d>/RUN.json when the study's fig1 names this family, and DIR/<family>/runs.mk and
// manifest.json listing them. Everything is validated before the first file is written.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/scaling.h"
#include "io/atomic_file.h"
#include "io/errors.h"
#include "io/manifest.h"
#include "io/params.h"
#include "io/stage_main.h"

namespace fs = std::filesystem;

namespace {

nlohmann::json derived_json(const core::ScaledSystem& s) {
  return {{"d", s.d},
          {"N", s.N},
          {"l", s.l},
          {"F", s.F},
          {"eps", s.eps},
          {"r", s.r},
          {"eps_wall", s.eps_wall},
          {"r_wall", s.r_wall},
          {"A", s.A},
          {"omega", s.omega},
          {"t_c", s.t_c},
          {"u_b", s.u_b},
          {"S_f", s.S_f},
          {"Gamma", s.Gamma},
          {"N_per_area", s.N_per_area},
          {"period", s.period},
          {"mass", s.mass}};
}

io::RunFile make_run(const core::Reference& ref, const core::ScaledSystem& s,
                     core::RunSettings settings, const std::string& study,
                     const std::string& variant) {
  io::RunFile run;
  auto& p = run.params;
  p.scene = core::Scene::leidenfrost;
  p.system = {s.d, s.N, s.r, s.r_wall, s.t_c, s.g, s.l, 0, {s.A, s.omega, 0.0}};
  settings.z_top = ref.z_top;
  p.run = settings;
  run.provenance = {{"family", ref.family},
                    {"study", study},
                    {"variant", variant},
                    {"reference", io::to_json(ref)},
                    {"derived", derived_json(s)}};
  // No code version here: RUN.json must change only when the run's parameters change, or every
  // commit would rerun every simulation (simulate records its own code version in RUN.h5).
  return run;
}

// Where the run's t_eq and t_meas come from: the family's relaxation rule (with tau(d) and the
// windows in units of it), a `windows_by_d` entry (a cut), or the fixed windows.
nlohmann::json window_provenance(const io::Study& study, const std::string& family, std::size_t i,
                                 double d, const core::RunSettings& r) {
  const double tau = study.tau(family, d);
  nlohmann::json j = {{"source", study.windows_override.count({family, i}) ? "windows_by_d"
                                 : tau > 0                                 ? "relaxation"
                                                                           : "fixed"}};
  if (tau > 0) {
    j["tau"] = tau;
    j["t_eq_in_tau"] = r.t_eq / tau;
    j["t_meas_in_tau"] = r.t_meas / tau;
  }
  return j;
}

core::ScaledSystem scale_checked(const core::Reference& ref, double d, double base,
                                 const std::string& study_file, const std::string& key) {
  try {
    return core::scale_system(ref, d, base);
  } catch (const core::ParameterError& e) {
    throw io::InputError(study_file + ": key " + key + ": " + e.what());
  }
}

bool same_content(const fs::path& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::string old((std::istreambuf_iterator<char>(in)), {});
  return old == text;
}

// Every family of the study must have its reference beside this one, and the study must list
// this family (with decreasing diameters when each S_d starts from the one before it).
void check_family(const core::Reference& ref, const io::Study& study, const std::string& ref_file,
                  const std::string& study_file) {
  for (const auto& [fam, ds] : study.diameters) {
    const auto sibling = fs::path(ref_file).parent_path() / (fam + ".json");
    if (!fs::exists(sibling))
      throw io::InputError(study_file + ": key families." + fam + ": unknown family (no " +
                           sibling.string() + ")");
  }
  if (!study.diameters.count(ref.family))
    throw io::InputError(study_file + ": key families: has no family \"" + ref.family +
                         "\" (the family of " + ref_file + ")");
  const auto& ds = study.diameters.at(ref.family);
  for (std::size_t i = 1; study.start == "chained" && i < ds.size(); ++i)
    if (!(ds[i] < ds[i - 1]))
      throw io::InputError(study_file + ": key families." + ref.family +
                           ".diameters: must decrease when start is \"chained\" (each S_d "
                           "starts from the one before it)");
}

// Everything scale writes, built before anything is written so that bad input writes nothing.
struct Outputs {
  std::vector<std::pair<fs::path, nlohmann::json>> files;  // the RUN.json files
  io::Manifest manifest;
  std::string mk;  // runs.mk
};

// The runs of the family's S_d: one RUN.json per seed, their manifest entries and runs.mk lines.
void add_scaled_runs(const core::Reference& ref, const io::Study& study,
                     const std::string& study_file, const std::string& out_dir, Outputs& o) {
  std::string sd_list, run_list, start_deps;
  const auto& ds = study.diameters.at(ref.family);
  const bool chained = study.start == "chained";
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const auto s =
        scale_checked(ref, ds[i], 0, study_file,
                      "families." + ref.family + ".diameters[" + std::to_string(i) + "]");
    const auto tag = io::diameter_tag(ds[i]);
    sd_list += " " + ref.family + "/" + tag;
    std::string seeds;
    const auto window = study.settings_for(ref.family, i, ds[i]);
    for (auto seed : study.seeds_for(ref.family, i)) {
      auto settings = window;
      settings.seed = seed;
      const auto rel = fs::path(ref.family) / tag / ("seed" + std::to_string(seed));
      auto run = make_run(ref, s, settings, study.name, "scaled");
      run.provenance["window"] = window_provenance(study, ref.family, i, ds[i], window);
      if (chained && i > 0) {
        // The parent's coarse-grained profile: a prerequisite of this run in runs.mk.
        const auto parent = fs::path(ref.family) / io::diameter_tag(ds[i - 1]) / "FIELDS.h5";
        run.start_profile =
            (fs::path("..") / ".." / io::diameter_tag(ds[i - 1]) / "FIELDS.h5").string();
        start_deps += "$(R)/" + rel.string() + "/RUN.h5: $(R)/" + parent.string() + "\n";
      }
      o.files.emplace_back(fs::path(out_dir) / rel / "RUN.json", io::to_json(run));
      o.manifest.runs.push_back({s.d, tag, seed, static_cast<std::int64_t>(s.N), rel.string()});
      run_list += " " + rel.string();
      seeds += " " + rel.string();
    }
    o.mk += ref.family + "/" + tag + "_RUNS :=" + seeds + "\n";
  }
  o.mk += ref.family + "_SDS :=" + sd_list + "\n";
  o.mk += "RUN_DIRS +=" + run_list + "\n";
  o.mk += "SD_DIRS +=" + sd_list + "\n";
  o.mk += start_deps;
  o.mk += "LFO_SEGMENT := " + nlohmann::json(study.lfo_segment).dump() + "\n";
}

// The paper's Fig. 1 runs (base not scaled), when the study has them for this family.
void add_fig1_runs(const core::Reference& ref, const io::Study& study,
                   const std::string& study_file, const std::string& out_dir, Outputs& o) {
  if (!study.has_fig1 || study.fig1_family != ref.family) return;
  std::string fig1_list;
  for (std::size_t i = 0; i < study.fig1_diameters.size(); ++i) {
    const double d = study.fig1_diameters[i];
    const auto s = scale_checked(ref, d, study.fig1_base, study_file,
                                 "fig1.diameters[" + std::to_string(i) + "]");
    auto settings = study.run;
    settings.seed = study.fig1_seed;
    settings.t_eq = study.fig1_t_eq;
    settings.t_meas = study.fig1_t_meas;
    settings.dt_block = std::min(settings.dt_block, settings.t_meas);
    settings.dt_prof = std::min(settings.dt_prof, settings.dt_block);
    settings.dt_snap = 0;
    const auto rel = fs::path("fig1") / io::diameter_tag(d);
    o.files.emplace_back(fs::path(out_dir) / rel / "RUN.json",
                         io::to_json(make_run(ref, s, settings, study.name, "fig1_unscaled_base")));
    o.manifest.fig1.push_back({d, static_cast<std::int64_t>(s.N), rel.string()});
    fig1_list += " " + rel.string();
  }
  o.mk += "FIG1_DIRS :=" + fig1_list + "\n";
}

// The RUN.json files (an unchanged run keeps its file and time stamp, so make reruns only what
// changed), then manifest.json and runs.mk; returns the family's folder.
fs::path write_outputs(const Outputs& o, const std::string& out_dir, const std::string& family) {
  for (auto& [path, json] : o.files) io::parse_run_json(json, path.string());  // round trip
  for (auto& [path, json] : o.files) {
    io::require_writable_parent(path);
    const auto text = json.dump(2) + "\n";
    if (!same_content(path, text)) io::write_text_atomic(path, text);
  }
  const auto fam_dir = fs::path(out_dir) / family;
  io::write_text_atomic(fam_dir / "manifest.json", io::manifest_text(o.manifest));
  io::write_text_atomic(fam_dir / "runs.mk", o.mk);
  return fam_dir;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scale: write the RUN.json files of one family of a study"};
  std::string ref_file, study_file, out_dir;
  app.add_option("--reference", ref_file, "reference system S_1 (params/reference/<family>.json)")
      ->required();
  app.add_option("--study", study_file, "study definition (params/study/<name>.json)")->required();
  app.add_option("--out", out_dir, "output folder (results/<study>)")->required();
  return io::parse_and_run("scale", app, argc, argv, [&] {
    const auto ref = io::read_reference(ref_file);
    const auto study = io::read_study(study_file);
    check_family(ref, study, ref_file, study_file);
    Outputs o;
    o.manifest.study = study.name;
    o.manifest.family = ref.family;
    o.mk = "# Generated by scale from " + study_file + " and " + ref_file + "; do not edit.\n";
    add_scaled_runs(ref, study, study_file, out_dir, o);
    add_fig1_runs(ref, study, study_file, out_dir, o);
    const auto fam_dir = write_outputs(o, out_dir, ref.family);
    std::cout << nlohmann::json{{"family", ref.family},
                                {"study", study.name},
                                {"runs", o.manifest.runs.size()},
                                {"fig1_runs", o.manifest.fig1.size()},
                                {"out", fam_dir.string()}}
                     .dump()
              << "\n";
    return 0;
  });
}
