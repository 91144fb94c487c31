// The scale stage end to end: the paper study's run files and every bad-input case.
#include <gtest/gtest.h>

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

}  // namespace
