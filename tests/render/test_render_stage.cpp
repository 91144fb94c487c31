// build/bin/render on a synthetic study built by the real coarsegrain and lfo stages
// (synthetic_study.h): every CSV has a header with units and finite numbers, every image exists,
// REPORT.md holds every figure and a verdict for every claim, the verdicts are the ones the
// constructed inputs imply (a family with beta = 1/2 against one with beta = 1, and so on), and
// bad input exits 2 naming the file with nothing written.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "files.h"
#include "io/csv.h"
#include "stage_runner.h"
#include "synthetic_study.h"

namespace fs = std::filesystem;
using render_test::FamilySpec;

namespace {

const std::string kScripts = std::string(PROJECT_SOURCE_DIR) + "/stages/render/gnuplot";

using test_support::slurp;

// dissipative: converging profiles, I_d/d = 20, 22, 24 (variation 4/22), 1 % closure,
// a_0 ~ d^(1/2), omega_0 independent of d, T* rising and max phi falling as d -> 0.
FamilySpec dissipative() {
  FamilySpec f;
  f.name = "dissipative";
  f.diameters = {2, 1, 0.5};
  f.phi_shift = [](double d) { return 0.1 * d * d; };
  f.T_shift = [](double d) { return -0.1 * d; };
  f.I_over_d = [](double d) { return d == 2 ? 20.0 : d == 1 ? 22.0 : 24.0; };
  f.closure = 0.01;
  f.beta = 0.5;
  f.omega_slope = 0;
  f.fig1 = {1, 0.5};
  return f;
}

// quasi_elastic: profiles whose distance to the smallest d's grows from d = 2 to d = 1,
// I_d/d = 40 ... 52 (variation 12/46), 20 % closure, a_0 ~ d^1, omega_0 ~ d^0.2, and
// N/l^2 = 32/d^3 over 4.8 decades.
FamilySpec quasi_elastic() {
  FamilySpec f;
  f.name = "quasi_elastic";
  f.F = 32;
  f.r1 = 0.99;
  f.diameters = {2, 1, 0.5, 0.05};
  f.phi_shift = [](double d) { return 0.1 * std::abs(d - 1); };
  f.I_over_d = [](double d) { return d == 2 ? 40.0 : d == 1 ? 44.0 : d == 0.5 ? 48.0 : 52.0; };
  f.closure = 0.2;
  f.beta = 1.0;
  f.omega_slope = 0.2;
  f.drift = 2;  // quarter means 1.5 A_s apart, a_0 ~ 0.96 A_s: about 1.6 a_0, all seeds alike
  return f;
}

class RenderStage : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir / "study"); }

  void build(const std::vector<FamilySpec>& fams) {
    for (const auto& f : fams) {
      const auto msg = render_test::build_family(dir / "study", f);
      ASSERT_EQ(msg, "") << msg;
    }
  }
  int render(const std::string& args, std::string* out, std::string* err) {
    return test_support::run_stage("render", "--gnuplot-dir " + kScripts + " " + args, out, err);
  }
  // exit 2, the message names `file`, and the output folder is not created
  void expect_bad(const std::string& args, const std::string& file) {
    std::string out, err;
    EXPECT_EQ(render("--out " + (dir / "report").string() + " " + args, &out, &err), 2) << err;
    EXPECT_NE(err.find(file), std::string::npos) << err;
    EXPECT_TRUE(out.empty()) << out;
    EXPECT_FALSE(fs::exists(dir / "report"));
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".report.render"), std::string::npos)
          << "staging folder left: " << e.path();
  }
  test_support::ScratchDir dir{"render_stage"};
};

// The verdicts of the summary's claims by "id/family" under one version of the criteria (key
// "verdict": the current version 4, "verdict_v1": version 1, ...).
std::map<std::string, std::string> verdicts(const nlohmann::json& j, const char* key) {
  std::map<std::string, std::string> v;
  for (const auto& c : j["claims"])
    v[c["id"].get<std::string>() + "/" + c.value("family", std::string("both"))] =
        c[key].get<std::string>();
  return v;
}

double claim_value(const nlohmann::json& j, const std::string& id, const std::string& family,
                   const char* key = "value") {
  for (const auto& c : j["claims"])
    if (c["id"] == id && c.value("family", std::string("both")) == family)
      return c.value(key, std::nan(""));
  return std::nan("");
}

TEST_F(RenderStage, SyntheticStudyGivesFiguresReportAndTheConstructedVerdicts) {
  build({dissipative(), quasi_elastic()});
  // a stale figure of an earlier render must disappear; other files stay
  fs::create_directories(dir / "report" / "figures");
  std::ofstream(dir / "report" / "figures" / "fig9.png") << "stale";
  std::ofstream(dir / "report" / "README.txt") << "keep";
  std::ofstream(dir / "params.json") << "{\"name\": \"synthetic\"}\n";
  std::string out, err;
  ASSERT_EQ(render("--study " + (dir / "study").string() + " --out " + (dir / "report").string() +
                       " --params " + (dir / "params.json").string(),
                   &out, &err),
            0)
      << err;
  const auto j = nlohmann::json::parse(out);
  const fs::path figs = dir / "report" / "figures";
  EXPECT_FALSE(fs::exists(figs / "fig9.png"));
  EXPECT_TRUE(fs::exists(dir / "report" / "README.txt"));

  // every CSV: a header naming each column with a unit, equal non-empty columns, finite numbers
  int csvs = 0;
  for (const auto& e : fs::directory_iterator(figs)) {
    if (e.path().extension() != ".csv") continue;
    ++csvs;
    const auto t = io::read_csv(e.path().string());
    ASSERT_FALSE(t.header.empty()) << e.path();
    for (const auto& h : t.header) {
      EXPECT_NE(h.find(" ["), std::string::npos) << e.path() << ": " << h;
      EXPECT_EQ(h.back(), ']') << e.path() << ": " << h;
    }
    ASSERT_EQ(t.columns.size(), t.header.size());
    for (const auto& c : t.columns) {
      EXPECT_FALSE(c.empty()) << e.path();
      for (double v : c) ASSERT_TRUE(std::isfinite(v)) << e.path();
    }
  }
  EXPECT_EQ(csvs, 7);  // fig1..fig4, fig5_spectra, fig5_q, fig6
  // fig1.csv: one row per particle of the fig1 runs, radius d/2
  const auto f1 = io::read_csv((figs / "fig1.csv").string());
  EXPECT_EQ(f1.columns[0].size(), 300u + 2400u);
  for (std::size_t i = 0; i < f1.columns[0].size(); ++i)
    ASSERT_DOUBLE_EQ(f1.columns[6][i], f1.columns[1][i] / 2);

  // fig4.csv: the small-d fit line (the claim's fit) is drawn over d <= 1/2 only, where a family
  // has two such diameters (the quasi-elastic 0.5 and 0.05; the dissipative family has one), and
  // passes through the constructed a_0 = A d there
  const auto f4 = io::read_csv((figs / "fig4.csv").string());
  ASSERT_EQ(f4.header.size(), 19u);
  EXPECT_EQ(f4.header[11], "in_small_d_fit [1]");
  // the frequency's theory from FIELDS.h5 (coarsegrain computes it for the synthetic study too):
  // finite, 0 only where its split was not found, and found in some S_d
  EXPECT_EQ(f4.header[15], "omega_t_sqrt [sqrt(g/d_1)]");
  for (std::size_t k = 15; k < 19; ++k)
    for (double x : f4.columns[k]) EXPECT_TRUE(std::isfinite(x) && x >= 0) << f4.header[k];
  EXPECT_GT(*std::max_element(f4.columns[15].begin(), f4.columns[15].end()), 0.0);
  for (std::size_t i = 0; i < f4.columns[0].size(); ++i) {
    const bool quasi_elastic = f4.columns[0][i] == 1;
    EXPECT_EQ(f4.columns[11][i], quasi_elastic && f4.columns[1][i] <= 0.5 ? 1.0 : 0.0)
        << "row " << i;
    if (f4.columns[11][i] == 1) {
      EXPECT_NEAR(f4.columns[10][i], f4.columns[2][i], 0.05 * f4.columns[2][i]) << "row " << i;
    }
  }

  // every image: PNG signature, SVG text, non-empty; the report embeds each
  const auto report = slurp(dir / "report" / "REPORT.md");
  for (int n = 1; n <= 6; ++n) {
    const std::string name = "fig" + std::to_string(n);
    const auto png = slurp(figs / (name + ".png"));
    ASSERT_GT(png.size(), 2000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    const auto svg = slurp(figs / (name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(report.find("](figures/" + name + ".png)"), std::string::npos) << name;
  }
  EXPECT_EQ(j["figures"].size(), 6u);

  // the verdicts the constructed inputs imply under the criteria of version 1 (2 standard
  // errors, end points, small d = d <= 1); the later versions' rules are tested on constructed
  // numbers in tests/claims/
  const auto v = verdicts(j, "verdict_v1");
  const std::map<std::string, std::string> expected = {
      {"profiles_converge/dissipative", "supported"},
      {"profiles_converge/quasi_elastic", "not supported"},
      // from the shared d = 0.5: quasi-elastic phi 0.05, 0.05 and T* 0, 0 vs dissipative
      // phi 0.375, 0.075 and T* 0.15, 0.05 (shifts) at d = 2, 1
      {"quasi_elastic_converges_faster/both", "supported"},
      {"I_d_over_d_variation/dissipative", "supported"},
      {"I_d_over_d_variation/quasi_elastic", "not supported"},
      {"I_d_over_d_variation_smaller_quasi_elastic/both", "not supported"},
      {"T_tot_rises/dissipative", "supported"},
      {"phi_max_decreases/dissipative", "supported"},
      {"a0_sqrt_d/dissipative", "supported"},
      {"a0_sqrt_d/quasi_elastic", "not supported"},
      {"omega0_constant/dissipative", "supported"},
      {"omega0_constant/quasi_elastic", "not supported"},
      {"N_per_area_four_decades/dissipative", "not supported"},
      {"N_per_area_four_decades/quasi_elastic", "supported"},
      {"energy_closure/dissipative", "supported"},
      {"energy_closure/quasi_elastic", "not supported"},
      {"steady_state/dissipative", "supported"},
      {"steady_state/quasi_elastic", "not supported"}};
  for (const auto& [k, want] : expected) {
    ASSERT_TRUE(v.count(k)) << k;
    EXPECT_EQ(v.at(k), want) << k;
  }
  EXPECT_EQ(v.size(), expected.size() + 2);  // + lfo_peaks_sharpen per family
  // Versions 2 to 4 judge every claim too; the count of decades has no error, so versions 1
  // and 2 agree; version 3 finds the dissipative d = 2 .. 1/2 (3 log10 4 = 1.8 decades by
  // construction) unable to reach four decades: inconclusive, not failed.
  const auto v2 = verdicts(j, "verdict_v2"), v3 = verdicts(j, "verdict_v3");
  const auto v4 = verdicts(j, "verdict");
  EXPECT_EQ(v4.size(), v.size());
  // Version 4 where the construction decides: the quasi-elastic drift of 1.6 a_0 in every seed
  // lies wholly beyond the band; the rms deviations of I_d/d, 2/22 = 9.1 % and 5.2/46 = 11 %,
  // lie below the dissipative band [10 %, 40 %] and above the quasi-elastic 10 % (the ranges of
  // version 3, 18 % and 26 %, inside and outside); the quasi-elastic profiles change less over
  // the shared d = 2, 1, 1/2 (path length) than the dissipative ones; one pair of S_d with
  // d <= 1/2 at most: no rate of convergence.
  EXPECT_EQ(v4.at("steady_state/quasi_elastic"), "not supported");
  EXPECT_EQ(v4.at("I_d_over_d_variation/dissipative"), "not supported");
  EXPECT_EQ(v3.at("I_d_over_d_variation/dissipative"), "supported");
  EXPECT_EQ(v4.at("I_d_over_d_variation/quasi_elastic"), "not supported");
  EXPECT_EQ(v4.at("quasi_elastic_converges_faster/both"), "supported");
  EXPECT_EQ(v4.at("profiles_converge/dissipative"), "inconclusive");
  EXPECT_EQ(v4.at("profiles_converge/quasi_elastic"), "inconclusive");
  EXPECT_EQ(v2.size(), v.size());
  EXPECT_EQ(v3.size(), v.size());
  for (const auto* k :
       {"N_per_area_four_decades/dissipative", "N_per_area_four_decades/quasi_elastic"})
    EXPECT_EQ(v2.at(k), v.at(k)) << k;
  EXPECT_EQ(v3.at("N_per_area_four_decades/dissipative"), "inconclusive");
  EXPECT_EQ(v3.at("N_per_area_four_decades/quasi_elastic"), "supported");
  // Version 3 on coarsegrain's totals and profiles, whose errors' degrees of freedom render reads
  // from FIELDS.h5 (seeds - 1 or blocks - 1): where the constructed numbers leave no doubt it
  // decides as version 1 does (without the degrees of freedom every t95 would be missing and
  // these verdicts inconclusive).
  for (const auto* k : {"I_d_over_d_variation/quasi_elastic", "energy_closure/quasi_elastic",
                        "energy_closure/dissipative"})
    EXPECT_EQ(v3.at(k), v.at(k)) << k;
  // the measured numbers behind them
  EXPECT_NEAR(claim_value(j, "a0_sqrt_d", "dissipative", "value_v1"), 0.5, 1e-6);
  // (omega_0 varies with d, so the window holds a different fraction of a period: not exact)
  EXPECT_NEAR(claim_value(j, "a0_sqrt_d", "quasi_elastic", "value_v1"), 1.0, 0.02);
  // version 2 fits over d <= 1/2: the quasi-elastic 0.5 and 0.05 (beta 1); the dissipative
  // family has one such diameter, no fit
  // (within 0.02: the tone's diffusing phase moves each run's a_0 by about 1 %)
  EXPECT_NEAR(claim_value(j, "a0_sqrt_d", "quasi_elastic"), 1.0, 0.02);
  EXPECT_TRUE(std::isnan(claim_value(j, "a0_sqrt_d", "dissipative")));
  // (max - min) / mean under version 3, the rms deviation s / mean under version 4
  EXPECT_NEAR(claim_value(j, "I_d_over_d_variation", "dissipative", "value_v3"), 4.0 / 22, 1e-9);
  EXPECT_NEAR(claim_value(j, "I_d_over_d_variation", "quasi_elastic", "value_v3"), 12.0 / 46, 1e-9);
  EXPECT_NEAR(claim_value(j, "I_d_over_d_variation", "dissipative"), 2.0 / 22, 1e-9);
  EXPECT_NEAR(claim_value(j, "I_d_over_d_variation", "quasi_elastic"), std::sqrt(80.0 / 3) / 46,
              1e-9);
  EXPECT_NEAR(claim_value(j, "energy_closure", "dissipative"), 0.01, 1e-9);
  EXPECT_NEAR(claim_value(j, "energy_closure", "quasi_elastic"), 0.2, 1e-9);
  EXPECT_NEAR(claim_value(j, "N_per_area_four_decades", "dissipative"), std::log10(64.0), 1e-12);
  EXPECT_NEAR(claim_value(j, "N_per_area_four_decades", "quasi_elastic"), std::log10(64000.0),
              1e-12);
  EXPECT_NEAR(claim_value(j, "omega0_constant", "quasi_elastic", "value_v3"), 0.2, 0.02);
  EXPECT_NEAR(claim_value(j, "omega0_constant", "dissipative", "value_v3"), 0.0, 1e-9);
  // version 4: the largest |ln(omega_0 / omega_bar)| over the paper's range (d >= 1/16: the
  // quasi-elastic 2, 1, 0.5 of omega_0 ~ d^0.2, so 0.2 ln 2)
  EXPECT_NEAR(claim_value(j, "omega0_constant", "quasi_elastic"), 0.2 * std::log(2.0), 0.02);
  EXPECT_NEAR(claim_value(j, "omega0_constant", "dissipative"), 0.0, 1e-9);
  EXPECT_LT(std::abs(claim_value(j, "steady_state", "dissipative")), 0.4);
  EXPECT_NEAR(claim_value(j, "steady_state", "quasi_elastic"), 1.6, 0.3);

  // the pipeline checks of version 4: the span of N/l^2 and the energy closure, apart
  int checks = 0;
  for (const auto& c : j["claims"])
    if (c.value("pipeline_check", false)) {
      ++checks;
      EXPECT_TRUE(c["id"] == "N_per_area_four_decades" || c["id"] == "energy_closure") << c["id"];
    }
  EXPECT_EQ(checks, 4);
  EXPECT_EQ(j["checks_passed"].get<int>() + j["checks_failed"].get<int>() +
                j["checks_inconclusive"].get<int>(),
            checks);
  // the report: a row per claim with its verdict (bold), a row per check in its own table, the
  // summary, the provenance
  int rows = 0;
  std::istringstream in(report);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("| ", 0) == 0 && line.find("| **") != std::string::npos) ++rows;
  EXPECT_EQ(rows, static_cast<int>(v.size()) - checks);
  EXPECT_NE(report.find("### Pipeline checks"), std::string::npos);
  EXPECT_NE(
      report.find("16 claims tested: " + std::to_string(j["supported"].get<int>()) + " supported"),
      std::string::npos);
  EXPECT_NE(report.find("`synthetic-v1`"), std::string::npos);  // code version of the runs
  EXPECT_NE(report.find("{\"name\": \"synthetic\"}"), std::string::npos);  // params file
  EXPECT_NE(report.find("| simulate | 14 | 31.5 |"), std::string::npos)
      << "timing: 7 S_d x (1.5 + 3) s";
}

// A family of one diameter: the profiles, totals, LFO points and spectrum are drawn (no Fig. 6,
// which compares diameters); the claims on the S_d alone are judged, every claim comparing
// diameters is inconclusive and says why.
TEST_F(RenderStage, OneDiameterFamilyGivesFiguresAndInconclusiveComparisons) {
  FamilySpec f = dissipative();
  f.diameters = {1};
  f.fig1 = {};
  build({f});
  std::string out, err;
  ASSERT_EQ(render("--study " + (dir / "study").string() + " --out " + (dir / "report").string(),
                   &out, &err),
            0)
      << err;
  const auto j = nlohmann::json::parse(out);
  const fs::path figs = dir / "report" / "figures";
  for (const char* name : {"fig2", "fig3", "fig4", "fig5"})
    for (const char* ext : {".png", ".svg"})
      EXPECT_GT(fs::file_size(figs / (std::string(name) + ext)), 0u) << name << ext;
  EXPECT_FALSE(fs::exists(figs / "fig6.png"));
  // Fig. 4's fit columns are 0 (not fitted), its points the LFO's.
  const auto t4 = io::read_csv((figs / "fig4.csv").string());
  ASSERT_EQ(t4.columns[0].size(), 1u);
  EXPECT_EQ(t4.columns[1][0], 1.0);
  EXPECT_GT(t4.columns[2][0], 0.0);
  EXPECT_EQ(t4.columns[4][0], 0.0);
  EXPECT_EQ(t4.columns[5][0], 0.0);
  const auto v = verdicts(j, "verdict");
  EXPECT_EQ(v.at("energy_closure/dissipative"), "supported");  // 1 % closure
  // Steadiness is judged with one diameter too: the drift is small (supported under version
  // 2), but two seeds give t95(1) = 12.7, too wide an interval for version 3's evidence.
  EXPECT_EQ(verdicts(j, "verdict_v2").at("steady_state/dissipative"), "supported");
  EXPECT_EQ(verdicts(j, "verdict_v3").at("steady_state/dissipative"), "inconclusive");
  EXPECT_EQ(v.at("steady_state/dissipative"), "inconclusive");
  int comparing = 0;
  for (const auto& c : j["claims"]) {
    const std::string id = c["id"];
    if (id == "energy_closure" || id == "steady_state") continue;
    ++comparing;
    EXPECT_EQ(c["verdict"], "inconclusive") << id;
    EXPECT_EQ(c["verdict_v1"], "inconclusive") << id;
  }
  EXPECT_GE(comparing, 6);
  const std::string report = slurp(dir / "report" / "REPORT.md");
  EXPECT_NE(report.find("needs at least two diameters: dissipative has 1 diameter (d = 1)"),
            std::string::npos);
  EXPECT_NE(report.find("no fits against d"), std::string::npos);
  EXPECT_NE(report.find("Fig. 6 (beyond the paper): convergence of the profiles\n\nNot drawn"),
            std::string::npos);
}

// render --redraw: the figures of a rendered report drawn again from its CSVs and redraw.json
// alone, with the study folder gone; the CSVs stay as they were; a report folder without
// redraw.json, or one whose redraw.json names a missing CSV, is refused (exit 2) and leaves the
// images; --redraw with --study is a usage error.
TEST_F(RenderStage, RedrawFromTheCsvsAlone) {
  build({dissipative(), quasi_elastic()});
  const fs::path report = dir / "report", figs = report / "figures";
  std::string out, err;
  ASSERT_EQ(render("--study " + (dir / "study").string() + " --out " + report.string(), &out, &err),
            0)
      << err;
  ASSERT_TRUE(fs::exists(figs / "redraw.json"));
  const auto csv_before = test_support::slurp(figs / "fig3.csv");
  fs::remove_all(dir / "study");
  for (const char* f : {"fig2.png", "fig3.svg", "fig6.png"}) fs::remove(figs / f);
  ASSERT_EQ(render("--redraw " + report.string(), &out, &err), 0) << err;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["redrawn"].size(), 6u) << out;  // fig1 .. fig6
  for (const char* f : {"fig2.png", "fig3.svg", "fig6.png"}) {
    EXPECT_TRUE(fs::exists(figs / f)) << f;
    EXPECT_GT(fs::file_size(figs / f), 1000u) << f;
  }
  EXPECT_EQ(test_support::slurp(figs / "fig3.csv"), csv_before);
  for (const auto& e : fs::directory_iterator(figs))
    EXPECT_EQ(e.path().filename().string().find(".redraw"), std::string::npos) << e.path();

  fs::remove(figs / "fig3.csv");
  EXPECT_EQ(render("--redraw " + report.string(), &out, &err), 2);
  EXPECT_NE(err.find("fig3.csv: missing"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(figs / "fig2.png"));
  EXPECT_EQ(render("--redraw " + dir.string(), &out, &err), 2);
  EXPECT_NE(err.find("redraw.json: cannot be read"), std::string::npos) << err;
  // a legend that would leave gnuplot's -e quotes is refused before anything runs
  auto r = nlohmann::json::parse(test_support::slurp(figs / "redraw.json"));
  r["figures"][1]["legend"] = "nfam=1; '; system \"true\"; '";
  std::ofstream(figs / "redraw.json") << r.dump();
  EXPECT_EQ(render("--redraw " + report.string(), &out, &err), 2);
  EXPECT_NE(err.find("the legend of fig2 must be gnuplot assignments"), std::string::npos) << err;
  EXPECT_NE(render("--redraw " + report.string() + " --study " + dir.string(), &out, &err), 0);
}

TEST_F(RenderStage, MissingStudyFolder) {
  expect_bad("--study " + (dir / "nowhere").string(), (dir / "nowhere").string());
}

TEST_F(RenderStage, MissingOrDamagedInputsExit2NamingTheFile) {
  FamilySpec f = dissipative();
  f.diameters = {2, 1};
  f.fig1 = {};
  build({f});
  const std::string study = "--study " + (dir / "study").string();
  const fs::path fields = dir / "study" / "dissipative" / "d1" / "FIELDS.h5";
  const fs::path lfo = dir / "study" / "dissipative" / "d2" / "LFO.h5";
  const fs::path fit = dir / "study" / "dissipative" / "FIT.h5";
  // missing FIELDS.h5
  fs::rename(fields, dir / "FIELDS.bak");
  expect_bad(study, fields.string());
  fs::rename(dir / "FIELDS.bak", fields);
  // truncated FIELDS.h5
  fs::copy_file(fields, dir / "FIELDS.bak");
  fs::resize_file(fields, fs::file_size(fields) / 2);
  expect_bad(study, fields.string());
  fs::remove(fields);
  fs::rename(dir / "FIELDS.bak", fields);
  // an LFO.h5 that is not HDF5
  fs::copy_file(lfo, dir / "LFO.bak");
  std::ofstream(lfo, std::ios::trunc) << "not an HDF5 file";
  expect_bad(study, lfo.string());
  fs::remove(lfo);
  fs::rename(dir / "LFO.bak", lfo);
  // missing FIT.h5
  fs::rename(fit, dir / "FIT.bak");
  expect_bad(study, fit.string());
  fs::rename(dir / "FIT.bak", fit);
  // a family without a manifest
  expect_bad(study + " --families dissipative,granite",
             (dir / "study" / "granite" / "manifest.json").string());
  // everything restored: render succeeds (an --out with a trailing slash is the same folder)
  std::string out, err;
  EXPECT_EQ(render(study + " --out " + (dir / "report").string() + "/", &out, &err), 0) << err;
  EXPECT_TRUE(fs::exists(dir / "report" / "REPORT.md"));
  EXPECT_TRUE(fs::exists(dir / "report" / "figures" / "fig2.png"));
  EXPECT_FALSE(fs::exists(dir / "report" / "figures" / "fig1.png"));  // no fig1 runs
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".report.render"), std::string::npos);
}

}  // namespace
