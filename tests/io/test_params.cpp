// Parameter files: round trips and strict validation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "build.h"
#include "core/scaling.h"
#include "files.h"
#include "io/errors.h"
#include "io/manifest.h"
#include "io/params.h"

namespace fs = std::filesystem;

namespace {

const std::string kRoot = test_support::kSourceDir;

nlohmann::json sample_run() {
  return nlohmann::json::parse(R"({
    "scene": "leidenfrost",
    "system": {"d": 0.5, "N": 600, "r": 0.97, "r_wall": 0.97, "t_c": 5e-6, "g": 1, "l": 2.5,
               "floor": {"A": 0.05, "omega": 42.4, "phase": 0}},
    "run": {"seed": 7, "T0": 1, "t_eq": 10, "t_meas": 20, "dt_ts": 0.01, "dt_prof": 0.1,
            "dt_snap": 10, "dz": 0.05, "dt_block": 5, "z_top": 60, "dt_tick": 1},
    "provenance": {"family": "dissipative"}})");
}

std::string error_of(const nlohmann::json& j) {
  try {
    io::parse_run_json(j, "RUN.json");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, RunJsonRoundTrip) {
  const auto a = io::parse_run_json(sample_run(), "RUN.json");
  const auto j = io::to_json(a);
  const auto b = io::parse_run_json(j, "RUN.json");
  EXPECT_EQ(io::to_json(b), j);
  EXPECT_EQ(b.params.system.N, 600);
  EXPECT_EQ(b.params.run.seed, 7u);
  EXPECT_DOUBLE_EQ(b.params.system.floor.omega, 42.4);
  EXPECT_EQ(b.provenance["family"], "dissipative");
}

// The flat-floor approximation is opt-in; "exact" (the default) is not written back, so
// existing RUN.json files keep their content and their runs.
TEST(Params, FloorModel) {
  EXPECT_FALSE(io::parse_run_json(sample_run(), "RUN.json").params.system.floor.flat);
  auto j = sample_run();
  j["system"]["floor"]["model"] = "exact";
  const auto exact = io::parse_run_json(j, "RUN.json");
  EXPECT_FALSE(exact.params.system.floor.flat);
  EXPECT_EQ(io::to_json(exact), io::to_json(io::parse_run_json(sample_run(), "RUN.json")));
  j["system"]["floor"]["model"] = "flat";
  const auto flat = io::parse_run_json(j, "RUN.json");
  EXPECT_TRUE(flat.params.system.floor.flat);
  EXPECT_EQ(io::to_json(flat)["system"]["floor"]["model"], "flat");
}

TEST(Params, ReferenceFilesReadAndRoundTrip) {
  for (const char* fam : {"dissipative", "quasi_elastic"}) {
    const auto file = kRoot + "/params/reference/" + fam + ".json";
    const auto ref = io::read_reference(file);
    EXPECT_EQ(ref.family, fam);
    const test_support::ScratchDir dir("params");
    const auto tmp = dir / (std::string("ref_") + fam + ".json");
    std::ofstream(tmp) << io::to_json(ref).dump();
    const auto again = io::read_reference(tmp.string());
    EXPECT_EQ(io::to_json(again), io::to_json(ref));
  }
}

TEST(Params, StudyFilesRead) {
  for (const char* name : {"ci", "quick", "paper"}) {
    const auto s = io::read_study(kRoot + "/params/study/" + name + ".json");
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.diameters.size(), 2u);
    EXPECT_FALSE(s.seeds.empty());
  }
}

struct BadCase {
  const char* what;
  nlohmann::json::json_pointer key;
  nlohmann::json value;  // null: remove the key
  const char* fragment;
};

TEST(Params, BadRunInputNamesKeyAndRange) {
  const std::vector<BadCase> cases = {
      {"r above 1", "/system/r"_json_pointer, 1.2,
       "system.r: value 1.2 is outside the allowed range (0, 1]"},
      {"r zero", "/system/r"_json_pointer, 0.0, "system.r"},
      {"d negative", "/system/d"_json_pointer, -1.0, "system.d"},
      {"d zero", "/system/d"_json_pointer, 0.0, "(0, inf)"},
      {"N not integer", "/system/N"_json_pointer, 600.5, "system.N: must be an integer"},
      {"N as string", "/system/N"_json_pointer, "600", "system.N: must be an integer"},
      {"A >= d", "/system/floor/A"_json_pointer, 0.5, "system.floor.A"},
      {"missing key", "/run/t_meas"_json_pointer, nullptr, "run.t_meas: missing"},
      {"unknown scene", "/scene"_json_pointer, "lava", "is not one of"},
      {"aliasing dt_ts", "/run/dt_ts"_json_pointer, 0.1, "Nyquist"},
      {"negative seed", "/run/seed"_json_pointer, -3, "run.seed"},
      {"unknown floor model", "/system/floor/model"_json_pointer, "wavy", "system.floor.model"},
  };
  for (const auto& c : cases) {
    auto j = sample_run();
    if (c.value.is_null())
      j[c.key.parent_pointer()].erase(c.key.back());
    else
      j[c.key] = c.value;
    const auto msg = error_of(j);
    EXPECT_NE(msg.find("RUN.json"), std::string::npos) << c.what << ": " << msg;
    EXPECT_NE(msg.find(c.fragment), std::string::npos) << c.what << ": " << msg;
  }
  auto j = sample_run();
  j["system"]["colour"] = "red";
  EXPECT_NE(error_of(j).find("system.colour: unknown key"), std::string::npos) << error_of(j);
  j = sample_run();
  j["system"]["r"] = std::nan("");
  EXPECT_NE(error_of(j).find("system.r: value nan is outside"), std::string::npos) << error_of(j);
}

// A study may give a diameter as a fraction "p/q": d = 1/3 exactly as a double, N = 300 / d = 900
// whole, its folder d1_3; anything but two positive integers around one slash is refused.
TEST(Params, StudyDiametersMayBeFractions) {
  const test_support::ScratchDir dir("params_fraction");
  const auto study = [&](const std::string& diameters, const std::string& by_d = "") {
    const auto f = dir / "study.json";
    test_support::write_file(f, R"({"name": "thirds", "seeds": [1],
              "run": {"T0": 1, "t_eq": 10, "t_meas": 100, "dt_ts": 0.01, "dt_prof": 0.1,
                      "dt_snap": 0, "dz": 0.05, "dt_block": 5},
              "families": {"dissipative": {"diameters": )" +
                                    diameters + by_d + "}}}");
    return f.string();
  };
  const auto s = io::read_study(study(R"([1, "1/3", 0.25])", R"(, "seeds_by_d": {"1/3": [4, 5]})"));
  ASSERT_EQ(s.diameters.at("dissipative").size(), 3u);
  EXPECT_EQ(s.diameters.at("dissipative")[1], 1.0 / 3.0);
  EXPECT_EQ(s.seeds_override.at({"dissipative", 1}), (std::vector<std::uint64_t>{4, 5}));
  EXPECT_EQ(io::diameter_tag(1.0 / 3.0), "d1_3");
  EXPECT_EQ(300 / s.diameters.at("dissipative")[1], 900.0);
  for (const char* bad : {R"(["0/3"])", R"(["1/0"])", R"(["-1/3"])", R"(["1/3 "])", R"(["a/b"])",
                          R"(["1.5/3"])", R"(["1//3"])", R"(["13"])"}) {
    try {
      io::read_study(study(bad));
      ADD_FAILURE() << bad << " accepted";
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("must be a number or a fraction \"p/q\""),
                std::string::npos)
          << bad << ": " << e.what();
    }
  }
}

// Windows from the relaxation law tau(d) = tau_d / d: t_eq = max(t_eq, t_eq_tau tau) and
// t_meas = max(t_meas, t_meas_tau tau), rounded up to whole blocks of 5; a `windows_by_d` entry
// replaces the rule for its S_d; a window shorter than lfo_segment is refused, naming the d.
TEST(Params, StudyWindowsFromTheRelaxationLaw) {
  const test_support::ScratchDir dir("params_windows");
  const auto study = [&](const std::string& extra) {
    const auto f = dir / "study.json";
    test_support::write_file(f, R"({"name": "w", "seeds": [1], "lfo_segment": 50,
              "run": {"T0": 1, "t_eq": 100, "t_meas": 200, "dt_ts": 0.01, "dt_prof": 0.1,
                      "dt_snap": 0, "dz": 0.05, "dt_block": 5},
              "families": {"dissipative": {"diameters": [1, 0.25, 0.0625],
                           "relaxation": {"tau_d": 3.7, "t_eq_tau": 3, "t_meas_tau": 4})" +
                                    extra + "}}}");
    return f.string();
  };
  const auto s = io::read_study(study(""));
  EXPECT_DOUBLE_EQ(s.tau("dissipative", 0.0625), 3.7 * 16);
  const auto r1 = s.settings_for("dissipative", 0, 1);
  EXPECT_EQ(r1.t_eq, 100);  // 3 tau = 11.1 < 100
  EXPECT_EQ(r1.t_meas, 200);
  const auto r4 = s.settings_for("dissipative", 1, 0.25);
  EXPECT_EQ(r4.t_eq, 100);    // 3 tau = 44.4
  EXPECT_EQ(r4.t_meas, 200);  // 4 tau = 59.2
  const auto r16 = s.settings_for("dissipative", 2, 0.0625);
  EXPECT_EQ(r16.t_eq, 180);    // 3 tau = 177.6 -> 180
  EXPECT_EQ(r16.t_meas, 240);  // 4 tau = 236.8 -> 240
  const auto cut = io::read_study(study(R"(, "windows_by_d": {"1/16": {"t_eq": 120}})"));
  EXPECT_EQ(cut.settings_for("dissipative", 2, 0.0625).t_eq, 120);
  EXPECT_EQ(cut.settings_for("dissipative", 2, 0.0625).t_meas, 240);  // the rule's
  EXPECT_EQ(cut.settings_for("dissipative", 1, 0.25).t_eq, 100);
  try {
    io::read_study(study(R"(, "windows_by_d": {"1/16": {"t_meas": 40}})"));
    ADD_FAILURE() << "t_meas 40 < lfo_segment 50 accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lfo_segment"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("d = 0.0625"), std::string::npos) << e.what();
  }
  for (const char* bad : {R"(, "windows_by_d": {"1/8": {"t_eq": 1}})",
                          R"(, "windows_by_d": {"1/16": {"t_eqq": 1}})"}) {
    EXPECT_THROW(io::read_study(study(bad)), io::InputError) << bad;
  }
}

// A RUN.json as scale writes it departs in nothing from its family's scaling; hand edits are
// found key by key with both values (the scaled ones by the formulas of docs/PHYSICS.md section
// 2, not by the code under test); a value typed with 12 digits is no departure.
TEST(Params, DeparturesFromTheScalingOfTheFamily) {
  const auto ref = io::read_reference(kRoot + "/params/reference/dissipative.json");
  core::RunSettings settings;
  settings.seed = 4;
  const auto run = io::scaled_run_file(ref, core::scale_system(ref, 2), settings, "s", "scaled");
  EXPECT_TRUE(io::scaling_departures(run, "RUN.json").empty());
  const auto departures = [](const nlohmann::json& j) {
    return io::to_json(io::scaling_departures(io::parse_run_json(j, "RUN.json"), "RUN.json"));
  };
  auto j = io::to_json(run);
  EXPECT_EQ(departures(j), nlohmann::json::object());
  j["system"]["N"] = 151;
  j["system"]["r"] = 0.85;
  j["system"]["floor"]["omega"] = 30.0;
  const double r2 = std::sqrt(1 - (1 - ref.r * ref.r) * 4);  // r_d = sqrt(1 - (1 - r_1^2) d^2)
  EXPECT_EQ(departures(j),
            nlohmann::json({{"system.N", {{"value", 151}, {"scaled", ref.F * ref.l * ref.l / 2}}},
                            {"system.r", {{"value", 0.85}, {"scaled", r2}}},
                            {"system.floor.omega",
                             {{"value", 30.0}, {"scaled", ref.omega / std::sqrt(2.0)}}}}));
  EXPECT_EQ(departures(j)["system.N"]["scaled"], 150);
  // Twelve significant digits: the same number for this check.
  j = io::to_json(run);
  j["system"]["floor"]["omega"] = 21.2132034356;  // 30 / sqrt(2) = 21.21320343559642...
  EXPECT_EQ(departures(j), nlohmann::json::object());
  j["run"]["z_top"] = 50;
  EXPECT_EQ(departures(j), nlohmann::json({{"run.z_top", {{"value", 50.0}, {"scaled", 60.0}}}}));
  // The Fig. 1 variant keeps its base: none for it, and its base changed is one.
  const auto fig1 = io::scaled_run_file(ref, core::scale_system(ref, 0.5, 5), settings, "s",
                                        "fig1_unscaled_base");
  j = io::to_json(fig1);
  EXPECT_EQ(departures(j), nlohmann::json::object());
  j["system"]["l"] = 6.0;
  EXPECT_EQ(departures(j), nlohmann::json({{"system.l", {{"value", 6.0}, {"scaled", 5.0}}}}));
  // A RUN.json written by hand (no reference in its provenance) has no scaling to depart from.
  EXPECT_TRUE(
      io::scaling_departures(io::parse_run_json(sample_run(), "RUN.json"), "RUN.json").empty());
  // A provenance that names a reference it does not hold whole cannot be checked: InputError.
  j = io::to_json(run);
  j["provenance"]["reference"].erase("F");
  try {
    io::scaling_departures(io::parse_run_json(j, "RUN.json"), "RUN.json");
    ADD_FAILURE() << "a reference without F was accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "RUN.json (provenance.reference): key F: missing (required)");
  }
}

// The thermal floor: the reference's kind and T_floor reach RUN.json (system.floor {kind, T})
// with no drive (the Reference's defaults A = 0.1, omega = 30 do not leak into S_d), T_w the
// same at every d, read back as written; departures of kind and T are found.
TEST(Params, ThermalFloorFromReferenceToRunJson) {
  const auto ref = io::read_reference(kRoot + "/params/reference/dissipative_thermal.json");
  EXPECT_EQ(ref.floor, core::FloorKind::thermal);
  EXPECT_EQ(ref.T_floor, 10);
  EXPECT_EQ(ref.A, 0);
  EXPECT_EQ(ref.omega, 0);
  const auto ref_json = io::to_json(ref);
  EXPECT_EQ(ref_json["floor"], "thermal");
  EXPECT_FALSE(ref_json.contains("A") || ref_json.contains("omega"));
  EXPECT_EQ(io::to_json(io::parse_reference(ref_json, "ref.json")), ref_json);
  // A vibrating reference is written as before: no floor key (its RUN.json files stay).
  EXPECT_FALSE(io::to_json(io::read_reference(kRoot + "/params/reference/dissipative.json"))
                   .contains("floor"));
  core::RunSettings settings;
  settings.seed = 4;
  for (const double d : {1.0, 0.25}) {
    const auto s = core::scale_system(ref, d);
    EXPECT_EQ(s.T_floor, 10);  // not scaled
    for (double x : {s.A, s.omega, s.u_b, s.S_f, s.Gamma, s.period}) EXPECT_EQ(x, 0);
    EXPECT_EQ(s.N, std::lround(12 * 25 / d));
    const auto j = io::to_json(io::scaled_run_file(ref, s, settings, "s", "scaled"));
    EXPECT_EQ(j["system"]["floor"], nlohmann::json({{"kind", "thermal"}, {"T", 10.0}}));
    EXPECT_EQ(j["provenance"]["derived"]["floor"], "thermal");
    EXPECT_EQ(j["provenance"]["derived"]["T_floor"], 10.0);
    const auto run = io::parse_run_json(j, "RUN.json");
    const auto& f = run.params.system.floor;
    EXPECT_EQ(f.kind, core::FloorKind::thermal);
    EXPECT_EQ(f.T, 10);
    EXPECT_EQ(f.A, 0);
    EXPECT_EQ(f.omega, 0);
    EXPECT_EQ(io::to_json(run), j);
    EXPECT_TRUE(io::scaling_departures(run, "RUN.json").empty());
    auto edited = j;
    edited["system"]["floor"]["T"] = 12.0;
    EXPECT_EQ(
        io::to_json(io::scaling_departures(io::parse_run_json(edited, "RUN.json"), "RUN.json")),
        nlohmann::json({{"system.floor.T", {{"value", 12.0}, {"scaled", 10.0}}}}));
    edited["system"]["floor"] = {{"A", 0.1 * d}, {"omega", 30 / std::sqrt(d)}, {"phase", 0}};
    const auto vib =
        io::to_json(io::scaling_departures(io::parse_run_json(edited, "RUN.json"), "RUN.json"));
    EXPECT_EQ(vib["system.floor.kind"],
              nlohmann::json({{"value", "vibrating"}, {"scaled", "thermal"}}));
    EXPECT_TRUE(vib.contains("system.floor.A") && vib.contains("system.floor.T")) << vib.dump();
  }
  // A Reference built in code with the vibrating defaults left in: no drive in S_d either.
  core::Reference coded;
  coded.floor = core::FloorKind::thermal;
  coded.T_floor = 3;
  const auto s = core::scale_system(coded, 0.5);
  EXPECT_EQ(s.A, 0);
  EXPECT_EQ(s.omega, 0);
  coded.T_floor = 0;
  EXPECT_THROW(core::scale_system(coded, 0.5), core::ParameterError);
}

// manifest.json: written and read back with the hashes; unknown keys named; old manifests
// (no hashes) still read.
TEST(Manifest, RoundTripHashesAndStrictReading) {
  const test_support::ScratchDir dir("manifest");
  io::Manifest m;
  m.study = "ci";
  m.family = "dissipative";
  m.runs.push_back({2, "d2", 1, 150, "dissipative/d2/seed1", io::content_hash("{}\n")});
  m.fig1.push_back({0.5, 2400, "fig1/d1_2", io::content_hash("")});
  const auto path = dir / "manifest.json";
  test_support::write_file(path, io::manifest_text(m));
  const auto back = io::read_manifest(path.string());
  EXPECT_EQ(io::manifest_text(back), io::manifest_text(m));
  // FNV-1a 64 of "" is its offset basis; of "a", the published test vector.
  EXPECT_EQ(io::content_hash(""), "cbf29ce484222325");
  EXPECT_EQ(io::content_hash("a"), "af63dc4c8601ec8c");
  auto j = nlohmann::json::parse(io::manifest_text(m));
  j["runs"][0].erase("run_json_hash");
  test_support::write_file(path, j.dump());
  EXPECT_EQ(io::read_manifest(path.string()).runs.at(0).run_json_hash, "");
  j["runs"][0]["sed"] = 1;
  j["runs"][0].erase("seed");
  j["fig1"][0]["dri"] = "x";
  test_support::write_file(path, j.dump());
  try {
    io::read_manifest(path.string());
    ADD_FAILURE() << "unknown keys accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() +
                                         ": key fig1[0].dri: unknown key (did you mean \"dir\"?); "
                                         "key runs[0].sed: unknown key (did you mean \"seed\", "
                                         "which is absent?)");
  }
}

TEST(Params, DiameterTags) {
  EXPECT_EQ(io::diameter_tag(2), "d2");
  EXPECT_EQ(io::diameter_tag(1), "d1");
  EXPECT_EQ(io::diameter_tag(0.5), "d1_2");
  EXPECT_EQ(io::diameter_tag(0.0625), "d1_16");
  EXPECT_EQ(io::diameter_tag(0.3), "d0p3");
}

}  // namespace
