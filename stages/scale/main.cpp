// scale: the run files of one family of a study (docs/PHYSICS.md sections 2 and 8).
//   scale --reference params/reference/dissipative.json --study params/study/ci.json --out
//   results/ci [--force]
// writes DIR/<family>/<d>/seed<k>/RUN.json for every diameter and seed, the Fig. 1 variant
// DIR/fig1/<d>/RUN.json when the study's fig1 names this family, and DIR/<family>/runs.mk and
// manifest.json listing them (with the hash of every RUN.json written). Everything is validated
// before the first file is written. A RUN.json that differs both from what scale writes now and
// from what it last wrote there (its hash in manifest.json) was edited by hand, or never written
// by scale: it is not replaced, and scale exits 2 naming every such file and the keys that
// differ, unless --force.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "core/scaling.h"
#include "io/atomic_file.h"
#include "io/errors.h"
#include "io/json_diff.h"
#include "io/manifest.h"
#include "io/params.h"
#include "io/stage_main.h"

namespace fs = std::filesystem;

namespace {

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

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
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

// One RUN.json scale writes: its folder relative to the study folder (the manifest's dir) and
// its content.
struct RunJson {
  std::string dir;
  nlohmann::json json;
  std::string text() const { return json.dump(2) + "\n"; }
};

// Everything scale writes, built before anything is written so that bad input writes nothing.
struct Outputs {
  std::vector<RunJson> files;
  io::Manifest manifest;
  std::string mk;  // runs.mk
};

// The runs of the family's S_d: one RUN.json per seed, their manifest entries and runs.mk lines.
void add_scaled_runs(const core::Reference& ref, const io::Study& study,
                     const std::string& study_file, Outputs& o) {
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
      auto run = io::scaled_run_file(ref, s, settings, study.name, io::kScaledVariant);
      run.provenance["window"] = window_provenance(study, ref.family, i, ds[i], window);
      if (chained && i > 0) {
        // The parent's coarse-grained profile: a prerequisite of this run in runs.mk.
        const auto parent = fs::path(ref.family) / io::diameter_tag(ds[i - 1]) / "FIELDS.h5";
        run.start_profile =
            (fs::path("..") / ".." / io::diameter_tag(ds[i - 1]) / "FIELDS.h5").string();
        start_deps += "$(R)/" + rel.string() + "/RUN.h5: $(R)/" + parent.string() + "\n";
      }
      o.files.push_back({rel.string(), io::to_json(run)});
      o.manifest.runs.push_back({s.d, tag, seed, static_cast<std::int64_t>(s.N), rel.string(), ""});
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
                   const std::string& study_file, Outputs& o) {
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
    o.files.push_back({rel.string(), io::to_json(io::scaled_run_file(ref, s, settings, study.name,
                                                                     io::kFig1Variant))});
    o.manifest.fig1.push_back({d, static_cast<std::int64_t>(s.N), rel.string(), ""});
    fig1_list += " " + rel.string();
  }
  o.mk += "FIG1_DIRS :=" + fig1_list + "\n";
}

// The hash of every RUN.json the last scale of this family wrote, by its folder (none for a
// manifest that is missing, unreadable or older than the hashes: it vouches for no file).
std::map<std::string, std::string> written_hashes(const fs::path& manifest) {
  std::map<std::string, std::string> out;
  if (!fs::exists(manifest)) return out;
  try {
    const auto m = io::read_manifest(manifest.string());
    for (const auto& r : m.runs) out[r.dir] = r.run_json_hash;
    for (const auto& f : m.fig1) out[f.dir] = f.run_json_hash;
  } catch (const io::InputError&) {
    out.clear();
  }
  return out;
}

// The RUN.json files on disk that differ from what scale writes now and that scale did not
// write as they are (edited by hand, or never written by scale), each with the keys that differ.
std::string edited_files(const Outputs& o, const fs::path& out_dir,
                         const std::map<std::string, std::string>& written) {
  std::string report;
  for (const auto& f : o.files) {
    const auto path = out_dir / f.dir / "RUN.json";
    if (!fs::exists(path)) continue;
    const auto old = file_text(path);
    const auto hash = written.find(f.dir);
    if (old == f.text() || (hash != written.end() && hash->second == io::content_hash(old)))
      continue;  // unchanged, or scale's own earlier file (the study or reference changed)
    report += path.string() +
              (hash == written.end() || hash->second.empty()
                   ? ": not written by scale (manifest.json has no hash of it)"
                   : ": edited since scale wrote it (manifest.json has another hash)") +
              " and not what scale writes now:\n";
    const auto j = nlohmann::json::parse(old, nullptr, false);
    report += j.is_discarded()
                  ? "  (the file is not valid JSON)\n"
                  : io::diff_lines(io::json_diff(j, f.json), "the file", "what scale writes");
  }
  return report;
}

// The RUN.json files (an unchanged run keeps its file and time stamp, so make reruns only what
// changed), then manifest.json (with their hashes) and runs.mk; returns the family's folder.
// Files edited by hand are refused unless `force`, before anything is written.
fs::path write_outputs(Outputs& o, const std::string& out_dir, const std::string& family,
                       bool force, const std::string& inputs) {
  for (auto& f : o.files) io::parse_run_json(f.json, f.dir + "/RUN.json");  // round trip
  const auto fam_dir = fs::path(out_dir) / family;
  if (const auto edited = edited_files(o, out_dir, written_hashes(fam_dir / "manifest.json"));
      !edited.empty()) {
    if (!force)
      throw io::InputError(edited + "Nothing was written. Put the change into " + inputs +
                           ", or rerun scale with --force (make: FORCE=1) to replace these files");
    std::cerr << "scale: --force: replacing\n" << edited;
  }
  std::map<std::string, std::string> hashes;
  for (const auto& f : o.files) {
    const auto path = fs::path(out_dir) / f.dir / "RUN.json";
    io::require_writable_parent(path);
    const auto text = f.text();
    hashes[f.dir] = io::content_hash(text);
    if (!fs::exists(path) || file_text(path) != text) io::write_text_atomic(path, text);
  }
  for (auto& r : o.manifest.runs) r.run_json_hash = hashes.at(r.dir);
  for (auto& r : o.manifest.fig1) r.run_json_hash = hashes.at(r.dir);
  io::write_text_atomic(fam_dir / "manifest.json", io::manifest_text(o.manifest));
  io::write_text_atomic(fam_dir / "runs.mk", o.mk);
  return fam_dir;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scale: write the RUN.json files of one family of a study"};
  std::string ref_file, study_file, out_dir;
  bool force = false;
  app.add_option("--reference", ref_file, "reference system S_1 (params/reference/<family>.json)")
      ->required();
  app.add_option("--study", study_file, "study definition (params/study/<name>.json)")->required();
  app.add_option("--out", out_dir, "output folder (results/<study>)")->required();
  app.add_flag("--force", force,
               "replace RUN.json files edited by hand (or not written by scale), naming them");
  return io::parse_and_run("scale", app, argc, argv, [&] {
    const auto ref = io::read_reference(ref_file);
    const auto study = io::read_study(study_file);
    check_family(ref, study, ref_file, study_file);
    Outputs o;
    o.manifest.study = study.name;
    o.manifest.family = ref.family;
    o.mk = "# Generated by scale from " + study_file + " and " + ref_file + "; do not edit.\n";
    add_scaled_runs(ref, study, study_file, o);
    add_fig1_runs(ref, study, study_file, o);
    const auto fam_dir =
        write_outputs(o, out_dir, ref.family, force, study_file + " or " + ref_file);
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
