// The scale stage end to end: the paper study's run files and every bad-input case.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "build.h"
#include "files.h"
#include "stage_runner.h"

namespace fs = std::filesystem;

namespace {

using test_support::kSourceDir;
using test_support::ScratchDir;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(ScaleStage, PaperStudyRunFilesMatchSpec) {
  const ScratchDir out("scale_stage");
  for (const char* fam : {"dissipative", "quasi_elastic"}) {
    const auto r = test_support::run_stage(
        "scale", "--reference " + kSourceDir + "/params/reference/" + fam + ".json --study " +
                     kSourceDir + "/params/study/paper.json --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.out << r.err;
  }
  // Independent formulas: N = F_1 l_1^2 / d, r = sqrt(1 - (1 - r_1^2) d^2), ...
  const std::array<std::tuple<const char*, double, double>, 2> fams = {
      std::tuple{"dissipative", 0.9, 12.0}, std::tuple{"quasi_elastic", 0.99, 32.0}};
  const std::array<std::pair<const char*, double>, 6> ds = {
      std::pair{"d2", 2.0}, {"d1", 1.0},     {"d1_2", 0.5},
      {"d1_4", 0.25},       {"d1_8", 0.125}, {"d1_16", 0.0625}};
  for (const auto& [fam, r1, F1] : fams) {
    for (const auto& [tag, d] : ds) {
      // seeds 101, 102, ... (never used before this plan, docs/PHYSICS.md section 2): 3 per
      // S_d, and by seeds_by_d 5 at dissipative 1/4 and 1/16, 4 at dissipative 1/8; 5 at
      // quasi-elastic 2, 4 at 1/2 and 1/8, 8 at 1/4, 2 at 1/16 (N = 12800).
      const bool quasi = fam == std::string("quasi_elastic");
      const std::map<double, int> diss = {{2, 3},    {1, 3},     {0.5, 3},
                                          {0.25, 5}, {0.125, 4}, {0.0625, 5}};
      const std::map<double, int> qe = {{2, 5},    {1, 3},     {0.5, 4},
                                        {0.25, 8}, {0.125, 4}, {0.0625, 2}};
      const int seeds = (quasi ? qe : diss).at(d);
      EXPECT_FALSE(fs::exists(out / fam / tag / ("seed" + std::to_string(101 + seeds))));
      EXPECT_FALSE(fs::exists(out / fam / tag / "seed1"));
      for (int seed = 101; seed < 101 + seeds; ++seed) {
        const auto j = read_json(out / fam / tag / ("seed" + std::to_string(seed)) / "RUN.json");
        EXPECT_EQ(j["scene"], "leidenfrost");
        EXPECT_EQ(j["system"]["N"].get<long>(), std::lround(F1 * 25 / d));
        EXPECT_NEAR(j["system"]["r"].get<double>(), std::sqrt(1 - (1 - r1 * r1) * d * d), 1e-15);
        EXPECT_NEAR(j["system"]["l"].get<double>(), 5 * d, 1e-15);
        EXPECT_NEAR(j["system"]["floor"]["A"].get<double>(), 0.1 * d, 1e-15);
        EXPECT_NEAR(j["system"]["floor"]["omega"].get<double>(), 30 / std::sqrt(d), 1e-12);
        EXPECT_EQ(j["run"]["seed"].get<int>(), seed);
        const auto& der = j["provenance"]["derived"];
        EXPECT_NEAR(der["S_f"].get<double>(), 9, 1e-12);
        EXPECT_NEAR(der["Gamma"].get<double>(), 90, 1e-12);
        EXPECT_NEAR(der["N_per_area"].get<double>(), F1 / (d * d * d), 1e-9 * F1 / (d * d * d));
      }
    }
  }
  // Windows: the relaxation law tau = tau_d / d (3.7 and 35) with t_eq = 3 tau and t_meas = 3 tau
  // (dissipative) or 2 tau (quasi-elastic), at least the family's t_eq and 200, whole blocks of
  // 5; the quasi-elastic d = 1/8 (1.25 tau each) and 1/16 cut by windows_by_d.
  const auto window = [&](const char* fam, const char* tag) {
    const auto j = read_json(out / fam / tag / "seed101" / "RUN.json");
    return std::tuple{j["run"]["t_eq"].get<double>(), j["run"]["t_meas"].get<double>(),
                      j["provenance"]["window"]["source"].get<std::string>()};
  };
  EXPECT_EQ(window("dissipative", "d1"), std::tuple(100.0, 200.0, std::string("relaxation")));
  EXPECT_EQ(window("dissipative", "d1_16"), std::tuple(180.0, 200.0, std::string("relaxation")));
  EXPECT_EQ(window("quasi_elastic", "d1_2"), std::tuple(210.0, 200.0, std::string("relaxation")));
  EXPECT_EQ(window("quasi_elastic", "d1_4"), std::tuple(420.0, 280.0, std::string("relaxation")));
  EXPECT_EQ(window("quasi_elastic", "d1_8"), std::tuple(350.0, 350.0, std::string("windows_by_d")));
  EXPECT_EQ(window("quasi_elastic", "d1_16"),
            std::tuple(100.0, 100.0, std::string("windows_by_d")));
  // Chained starts: each S_d but the largest starts from the FIELDS.h5 of the one before it.
  EXPECT_FALSE(read_json(out / "dissipative" / "d2" / "seed101" / "RUN.json").contains("start"));
  EXPECT_EQ(read_json(out / "dissipative" / "d1_16" / "seed102" / "RUN.json")["start"]["profile"],
            "../../d1_8/FIELDS.h5");
  EXPECT_EQ(read_json(out / "quasi_elastic" / "d1" / "seed103" / "RUN.json")["start"]["profile"],
            "../../d2/FIELDS.h5");
  // The manifest the Makefile includes lists every run, and makes the parent a prerequisite.
  const std::string text = test_support::slurp(out / "dissipative" / "runs.mk");
  EXPECT_NE(text.find("$(R)/dissipative/d1_16/seed101/RUN.h5: $(R)/dissipative/d1_8/FIELDS.h5\n"),
            std::string::npos);
  EXPECT_EQ(text.find("$(R)/dissipative/d2/seed101/RUN.h5:"), std::string::npos);
  EXPECT_NE(text.find("dissipative/d1_16/seed105"), std::string::npos);
  EXPECT_EQ(text.find("dissipative/d1_16/seed106"), std::string::npos);
  EXPECT_NE(text.find("FIG1_DIRS := fig1/d1 fig1/d1_2 fig1/d1_4"), std::string::npos);
  // The Fig. 1 variant keeps the base at 5 d_1.
  const auto f = read_json(out / "fig1" / "d1_4" / "RUN.json");
  EXPECT_NEAR(f["system"]["l"].get<double>(), 5, 1e-15);
  EXPECT_EQ(f["system"]["N"].get<long>(), 12 * 4 * 25 * 16);
}

// The thermal family: every RUN.json has the thermal floor at T_w = 10 and no drive (no A,
// omega, phase in system.floor; A = omega = u_b = 0 among the derived numbers), the rest
// scaled as for the vibrated family; simulate would find no departure (tests/io/test_params.cpp).
TEST(ScaleStage, ThermalFamilyRunFilesHaveTheThermalFloor) {
  const ScratchDir out("scale_stage");
  auto study = read_json(kSourceDir + "/params/study/ci.json");
  study["name"] = "thermal";
  study["families"] = {{"dissipative_thermal", {{"diameters", {1, 0.5, 0.25}}}}};
  study.erase("fig1");
  std::ofstream(out / "study.json") << study.dump(2);
  const auto r = test_support::run_stage(
      "scale", "--reference " + kSourceDir + "/params/reference/dissipative_thermal.json --study " +
                   (out / "study.json").string() + " --out " + (out / "results").string());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (const auto& [tag, d] : {std::pair{"d1", 1.0}, {"d1_2", 0.5}, {"d1_4", 0.25}}) {
    for (int seed : {1, 2}) {
      const auto j = read_json(out / "results" / "dissipative_thermal" / tag /
                               ("seed" + std::to_string(seed)) / "RUN.json");
      EXPECT_EQ(j["scene"], "leidenfrost");
      EXPECT_EQ(j["system"]["floor"], nlohmann::json({{"kind", "thermal"}, {"T", 10.0}}));
      EXPECT_EQ(j["system"]["N"].get<long>(), std::lround(12 * 25 / d));
      EXPECT_NEAR(j["system"]["r"].get<double>(), std::sqrt(1 - (1 - 0.81) * d * d), 1e-15);
      EXPECT_NEAR(j["system"]["l"].get<double>(), 5 * d, 1e-15);
      const auto& der = j["provenance"]["derived"];
      EXPECT_EQ(der["floor"], "thermal");
      EXPECT_EQ(der["T_floor"].get<double>(), 10);
      for (const char* k : {"A", "omega", "u_b", "S_f", "Gamma", "period"})
        EXPECT_EQ(der[k].get<double>(), 0) << k;
      const auto& ref = j["provenance"]["reference"];
      EXPECT_EQ(ref["floor"], "thermal");
      EXPECT_FALSE(ref.contains("A") || ref.contains("omega"));
    }
  }
}

// Writes a variant of a params file with one key changed (or removed when value is null).
fs::path variant(const fs::path& dir, const std::string& src, const std::string& name,
                 const nlohmann::json::json_pointer& key, const nlohmann::json& value) {
  auto j = read_json(kSourceDir + "/" + src);
  if (value.is_null())
    j[key.parent_pointer()].erase(key.back());
  else
    j[key] = value;
  const auto p = dir / name;
  std::ofstream(p) << j.dump(2);
  return p;
}

TEST(ScaleStage, BadInputExitsTwoNamesTheProblemAndWritesNothing) {
  const ScratchDir dir("scale_stage");
  const std::string ref = "params/reference/dissipative.json", study = "params/study/ci.json";
  // Reference variants live beside copies of both references so sibling lookup works.
  fs::copy(kSourceDir + "/" + ref, dir / "dissipative.json");
  fs::copy(kSourceDir + "/params/reference/quasi_elastic.json", dir / "quasi_elastic.json");
  struct Case {
    const char* what;
    fs::path ref, study;
    std::string fragment;
  };
  const fs::path good_ref = dir / "dissipative.json", good_study = kSourceDir + "/" + study;
  const std::vector<Case> cases = {
      {"r above 1", variant(dir, ref, "r_high.json", "/r"_json_pointer, 1.5), good_study,
       "key r: value 1.5 is outside the allowed range (0, 1]"},
      {"r zero", variant(dir, ref, "r_zero.json", "/r"_json_pointer, 0.0), good_study, "key r"},
      {"unknown key", variant(dir, ref, "typo.json", "/omgea"_json_pointer, 30), good_study,
       "key omgea: unknown key"},
      {"missing key", variant(dir, ref, "noF.json", "/F"_json_pointer, nullptr), good_study,
       "key F: missing"},
      {"wrong type", variant(dir, ref, "strA.json", "/A"_json_pointer, "0.1"), good_study,
       "key A: must be a number"},
      {"A >= d", variant(dir, ref, "bigA.json", "/A"_json_pointer, 1.0), good_study, "key A"},
      {"d <= 0", good_ref,
       variant(dir, study, "dneg.json", "/families/dissipative/diameters"_json_pointer, {1, -0.5}),
       "families.dissipative.diameters[1]: value -0.5 is outside the allowed range (0, inf)"},
      {"N not integer", good_ref,
       variant(dir, study, "d07.json", "/families/dissipative/diameters"_json_pointer, {0.7}),
       "is not a positive integer"},
      {"eps >= 1", good_ref,
       variant(dir, study, "d3.json", "/families/dissipative/diameters"_json_pointer, {3}),
       "eps_d"},
      {"seeds_by_d names no diameter", good_ref,
       variant(dir, study, "sbd.json", "/families/dissipative/seeds_by_d"_json_pointer,
               nlohmann::json{{"0.3", {1}}}),
       "families.dissipative.seeds_by_d.0.3: is not one of the family's diameters"},
      {"unknown family", good_ref,
       variant(dir, study, "fam.json", "/families/granite"_json_pointer,
               nlohmann::json{{"diameters", {1}}}),
       "families.granite: unknown family"},
      {"chained start with increasing diameters", good_ref,
       variant(dir, study, "chain_up.json", "/families/dissipative/diameters"_json_pointer, {1, 2}),
       "families.dissipative.diameters: must decrease when start is \"chained\""},
      {"unknown start", good_ref,
       variant(dir, study, "start.json", "/start"_json_pointer, "crystal"), "key start"},
      {"malformed json", good_ref, dir / "broken.json", "malformed JSON"},
      {"missing file", dir / "nope.json", good_study, "cannot open"},
  };
  std::ofstream(dir / "broken.json") << "{\"name\": \"ci\", ";
  for (const auto& c : cases) {
    const auto out = dir / "out";
    fs::remove_all(out);
    const auto r =
        test_support::run_stage("scale", "--reference " + c.ref.string() + " --study " +
                                             c.study.string() + " --out " + out.string());
    const auto text = r.out + r.err;
    EXPECT_EQ(r.code, 2) << c.what << ": " << text;
    EXPECT_NE(text.find(c.fragment), std::string::npos) << c.what << ": " << text;
    const auto named =
        c.what == std::string("missing file") ? c.ref : (c.ref == good_ref ? c.study : c.ref);
    EXPECT_NE(text.find(named.filename().string()), std::string::npos) << c.what << ": " << text;
    EXPECT_FALSE(fs::exists(out)) << c.what << ": output written despite bad input";
  }
}

// ---- RUN.json files edited by hand ------------------------------------------------------------

// Every entry below `root` (or only its RUN.json files): inode, modification time and a hash of
// the content (a rewrite changes one of them).
std::map<std::string, std::string> tree(const fs::path& root, bool run_json_only = false) {
  std::map<std::string, std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (run_json_only && e.path().filename() != "RUN.json") continue;
    struct stat st {};
    ::stat(e.path().c_str(), &st);
    t[fs::relative(e.path(), root).string()] =
        std::to_string(st.st_ino) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
        std::to_string(st.st_mtim.tv_nsec) + " " +
        (e.is_regular_file()
             ? std::to_string(std::hash<std::string>()(test_support::slurp(e.path())))
             : "");
  }
  return t;
}

struct Scaled {
  const ScratchDir dir{"scale_edits"};
  fs::path out = dir / "results";
  fs::path study = dir / "study.json";
  Scaled() { fs::copy_file(kSourceDir + "/params/study/ci.json", study); }
  test_support::Outcome scale(const std::string& extra = "") const {
    return test_support::run_stage("scale", "--reference " + kSourceDir +
                                                "/params/reference/dissipative.json --study " +
                                                study.string() + " --out " + out.string() + extra);
  }
  fs::path run_json(const std::string& rel) const { return out / rel / "RUN.json"; }
  void edit(const std::string& rel, const std::function<void(nlohmann::json&)>& f) const {
    auto j = read_json(run_json(rel));
    f(j);
    std::ofstream(run_json(rel)) << j.dump(2) << "\n";
  }
};

// A hand edit (r = 0.85) is not reverted when scale runs again (the study touched, or changed):
// exit 2 naming the file and every key that differs with both values, and nothing written;
// --force replaces it (saying so), and the next scale is content with it.
TEST(ScaleStage, AHandEditedRunJsonIsNotReplacedWithoutForce) {
  const Scaled s;
  ASSERT_EQ(s.scale().code, 0);
  const std::string rel = "dissipative/d1/seed1";
  const auto scaled = read_json(s.run_json(rel));
  s.edit(rel, [](nlohmann::json& j) { j["system"]["r"] = 0.85; });
  const auto before = tree(s.out);
  auto r = s.scale();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(s.run_json(rel).string() + ": edited since scale wrote it"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("  system.r: 0.85 in the file, " + scaled["system"]["r"].dump() +
                       " in what scale writes\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--force (make: FORCE=1)"), std::string::npos) << r.err;
  EXPECT_EQ(tree(s.out), before) << "scale changed files it refused to replace";
  // The study changed too (t_meas): still refused, and the diff shows both keys.
  auto study = read_json(s.study);
  study["run"]["t_meas"] = 120;
  std::ofstream(s.study) << study.dump(2);
  r = s.scale();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("  run.t_meas: 100.0 in the file, 120.0 in what scale writes\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("  system.r: 0.85 in the file"), std::string::npos) << r.err;
  // Only the edited file is refused: the other files scale wrote would be replaced.
  EXPECT_EQ(r.err.find("seed2/RUN.json"), std::string::npos) << r.err;
  EXPECT_EQ(tree(s.out), before);
  r = s.scale(" --force");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("scale: --force: replacing\n" + s.run_json(rel).string()), std::string::npos)
      << r.err;
  EXPECT_EQ(read_json(s.run_json(rel))["system"]["r"], scaled["system"]["r"]);
  EXPECT_EQ(read_json(s.run_json(rel))["run"]["t_meas"], 120.0);
  const auto after = tree(s.out, true);
  r = s.scale();
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(tree(s.out, true), after);
}

// The files scale wrote itself are replaced when the study changes, and only those that change;
// an unchanged RUN.json keeps its inode and time (make reruns nothing for it).
TEST(ScaleStage, ItsOwnFilesFollowTheStudyAndUnchangedOnesStay) {
  const Scaled s;
  ASSERT_EQ(s.scale().code, 0);
  const auto before = tree(s.out, true);
  ASSERT_EQ(s.scale().code, 0);
  auto after = tree(s.out, true);
  EXPECT_EQ(after, before) << "unchanged RUN.json files rewritten";
  auto study = read_json(s.study);
  study["families"]["dissipative"]["t_eq"] = 60;
  std::ofstream(s.study) << study.dump(2);
  const auto r = s.scale();
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_json(s.run_json("dissipative/d1/seed1"))["run"]["t_eq"], 60.0);
  after = tree(s.out, true);
  EXPECT_EQ(after.at("fig1/d1/RUN.json"), before.at("fig1/d1/RUN.json"));  // its own t_eq
  EXPECT_NE(after.at("dissipative/d1/seed1/RUN.json"), before.at("dissipative/d1/seed1/RUN.json"));
  // The manifest holds the hash of what is on disk now.
  const auto m = read_json(s.out / "dissipative" / "manifest.json");
  for (const auto& run : m["runs"]) EXPECT_EQ(run["run_json_hash"].get<std::string>().size(), 16u);
}

// A RUN.json scale never wrote (no manifest, or a manifest without its hash) that differs is
// refused the same way; a hand edit that scale would write anyway (or one undone) is accepted;
// a file that is no longer JSON is refused as such.
TEST(ScaleStage, FilesScaleNeverWroteAndBrokenOnesAreRefused) {
  const Scaled s;
  ASSERT_EQ(s.scale().code, 0);
  const std::string rel = "dissipative/d2/seed2";
  const auto manifest = s.out / "dissipative" / "manifest.json";
  auto m = read_json(manifest);
  for (auto& run : m["runs"]) run.erase("run_json_hash");  // as an older scale wrote it
  std::ofstream(manifest) << m.dump(2);
  ASSERT_EQ(s.scale().code, 0) << "files equal to what scale writes need no hash";
  std::ofstream(manifest) << m.dump(2);
  s.edit(rel, [](nlohmann::json& j) { j["system"]["N"] = 151; });
  auto r = s.scale();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(s.run_json(rel).string() +
                       ": not written by scale (manifest.json has no hash of it)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("  system.N: 151 in the file, 150 in what scale writes\n"),
            std::string::npos)
      << r.err;
  fs::remove(manifest);
  r = s.scale();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(manifest)) << "nothing is written when a file is refused";
  s.edit(rel, [](nlohmann::json& j) { j["system"]["N"] = 150; });  // undone by hand
  r = s.scale();
  EXPECT_EQ(r.code, 0) << r.err;
  std::ofstream(s.run_json(rel)) << "{\"system\": ";
  r = s.scale();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(s.run_json(rel).string() + ": edited since scale wrote it"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(the file is not valid JSON)"), std::string::npos) << r.err;
}

}  // namespace
