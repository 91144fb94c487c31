// Bad input for every stage binary, table-driven. Each case gives a stage the
// smallest possible defect in otherwise good inputs and asserts: the exit code (2 for bad input,
// 1 for a failure while running), every expected fragment of the message on stderr (the file,
// the key or dataset, the allowed range), nothing on stdout (the JSON summary is printed only on
// success), and no file created, changed or removed anywhere: neither in the output folder
// (which for some cases holds an earlier output that must survive untouched) nor among the
// inputs. The GoodInputs tests run the same stages on the unmodified fixture and succeed, so
// every failure below is caused by the one defect of its case.
//
// The fixture (good inputs and damaged copies) is built once per build tree, under a file lock,
// in <build>/reliability_fixture: a synthetic study of two families made by the real
// coarsegrain, lfo and fit (tests/render/synthetic_study.h), RUN.json files derived from
// tests/simulate/mda_*.json, and the reference and study files of params/.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/run_h5.h"
#include "reliability_util.h"
#include "synthetic_study.h"

namespace {

namespace fs = std::filesystem;
using reliability::H5Edit;
using reliability::slurp;
using reliability::write_file;
using Json = nlohmann::json;
using Ptr = nlohmann::json::json_pointer;

const std::string kRoot = test_support::kSourceDir;
const std::string kBin = test_support::kBinDir;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

fs::path fixture_dir() {
  return fs::path(kBin).parent_path() / "reliability_fixture";
}

// ---- the table --------------------------------------------------------------------------------

// In args and fragments: @F is the fixture folder, @C this case's own input folder (@F/cases/
// <name>, filled by `make`), @O the case's output folder (fresh and empty, or holding `prior`).
struct Case {
  std::string name;
  std::string stage;
  std::string args;
  int code;
  std::vector<std::string> fragments;
  std::function<void(const fs::path& F, const fs::path& C)> make;
  std::string prior_from, prior_to;  // copy @F/<prior_from> to @O/<prior_to> first
  std::string skip;                  // "needs fix: ..." when the stage is wrong today
  std::vector<std::string> absent;   // fragments the message must not hold (a misleading one)
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

// Paths in the synthetic study.
std::string run_h5(const std::string& fam, const std::string& tag, int seed) {
  return "@F/study/" + fam + "/" + tag + "/seed" + std::to_string(seed) + "/RUN.h5";
}
const std::string kD2s1 = run_h5("dissipative", "d2", 1), kD2s2 = run_h5("dissipative", "d2", 2),
                  kD1s1 = run_h5("dissipative", "d1", 1), kD1s2 = run_h5("dissipative", "d1", 2);
const std::string kLfoD2 = "@F/study/dissipative/d2/LFO.h5",
                  kLfoD1 = "@F/study/dissipative/d1/LFO.h5",
                  kLfoQeD1 = "@F/study/quasi_elastic/d1/LFO.h5";
const std::string kFieldsD1 = "@F/study/dissipative/d1/FIELDS.h5";

fs::path at(const fs::path& F, const std::string& p) {  // "@F/x" -> F/x
  return p.rfind("@F/", 0) == 0 ? F / p.substr(3) : fs::path(p);
}

Json read_json(const fs::path& p) {
  return Json::parse(slurp(p));
}

// A JSON file made from `base` by `edit`.
auto json_variant(std::string base, std::string name, std::function<void(Json&)> edit) {
  return [=](const fs::path&, const fs::path& C) {
    auto j = read_json(kRoot + "/" + base);
    edit(j);
    write_file(C / name, j.dump(2) + "\n");
  };
}
// A text file made from `base` by replacing `from` with `to` (for what JSON cannot hold).
auto text_variant(std::string base, std::string name, std::string from, std::string to) {
  return [=](const fs::path&, const fs::path& C) {
    auto t = slurp(kRoot + "/" + base);
    const auto pos = t.find(from);
    if (pos == std::string::npos) throw std::runtime_error(base + ": no " + from);
    write_file(C / name, t.replace(pos, from.size(), to));
  };
}
// The reference variants sit beside a copy of the other family's reference (scale looks for
// every family of the study there).
auto ref_variant(std::function<void(Json&)> edit) {
  return [=](const fs::path& F, const fs::path& C) {
    json_variant("params/reference/dissipative.json", "dissipative.json", edit)(F, C);
    fs::copy_file(kRoot + "/params/reference/quasi_elastic.json", C / "quasi_elastic.json");
  };
}
auto ref_text(std::string text) {
  return [=](const fs::path&, const fs::path& C) {
    write_file(C / "dissipative.json", text);
    fs::copy_file(kRoot + "/params/reference/quasi_elastic.json", C / "quasi_elastic.json");
  };
}
const std::string kLeid = "tests/simulate/mda_leidenfrost.json",
                  kBox = "tests/simulate/mda_box.json";
auto run_variant(std::function<void(Json&)> edit, std::string base = kLeid) {
  return json_variant(base, "RUN.json", edit);
}
auto set(std::string ptr, Json v) {
  return [=](Json& j) { j[Ptr(ptr)] = v; };
}
auto erase(std::string ptr) {
  return [=](Json& j) {
    const Ptr p(ptr);
    j[p.parent_pointer()].erase(p.back());
  };
}
auto text_file(std::string name, std::string text) {
  return [=](const fs::path&, const fs::path& C) { write_file(C / name, text); };
}
// A copy of a fixture file, edited.
auto h5_copy(std::string from, std::string name, std::function<void(const fs::path&)> edit) {
  return [=](const fs::path& F, const fs::path& C) {
    fs::create_directories(C);
    fs::copy_file(at(F, from), C / name);
    if (edit) edit(C / name);
  };
}
auto truncated(std::string from, std::string name) {
  return h5_copy(from, name, [](const fs::path& p) { fs::resize_file(p, fs::file_size(p) / 2); });
}
auto h5_edit(std::function<void(H5Edit&)> edit) {
  return [=](const fs::path& p) {
    H5Edit e(p);
    edit(e);
  };
}
// A kept fuzz input (tests/reliability/fuzz/regressions/`name`), as C/RUN.h5.
auto fuzz_input(std::string name) {
  return [=](const fs::path&, const fs::path& C) {
    fs::create_directories(C);
    fs::copy_file(kRoot + "/tests/reliability/fuzz/regressions/" + name, C / "RUN.h5");
  };
}
// The kept fuzz input: an old-format RUN.h5 with one damaged attribute message.
auto old_format_damaged() {
  return fuzz_input("run_h5_crash_in_H5Aiterate.h5");
}
// The kept fuzz input: a checksummed RUN.h5 whose global heap (variable-length strings) is
// damaged; libhdf5 1.10.8 spins forever reading its strings.
auto damaged_global_heap() {
  return fuzz_input("run_h5_hang_in_global_heap.h5");
}
// A file where the output folder should be: no output can be created below it.
auto blocker() {
  return text_file("file", "a regular file, not a folder\n");
}
// A copy of the dissipative family of the study (for render), edited.
auto study_copy(std::function<void(const fs::path& study)> edit) {
  return [=](const fs::path& F, const fs::path& C) {
    fs::create_directories(C / "study");
    fs::copy(F / "study" / "dissipative", C / "study" / "dissipative", fs::copy_options::recursive);
    fs::copy_file(F / "study" / "timing.log", C / "study" / "timing.log");
    if (edit) edit(C / "study");
  };
}
auto both(std::function<void(const fs::path&, const fs::path&)> a,
          std::function<void(const fs::path&, const fs::path&)> b) {
  return [=](const fs::path& F, const fs::path& C) {
    a(F, C);
    b(F, C);
  };
}

// A box-scene RUN.h5 (the wrong scene for coarsegrain and lfo), with a matching run_json.
void make_box_run(const fs::path&, const fs::path& C) {
  render_test::FamilySpec f;
  f.name = "dissipative";
  auto r = render_test::record(f, 1, 1, 5);
  r.scene = "box";
  r.L = 6;
  r.profiles = core::ProfileBlocks{};
  r.run_json = slurp(kRoot + "/" + kBox);
  fs::create_directories(C);
  io::write_run_h5((C / "RUN.h5").string(), r);
}

const std::string kRefArgs =
    "--reference @C/dissipative.json --study " + kRoot + "/params/study/ci.json --out @O/results";
std::string study_args(const std::string& study_file) {
  return "--reference @F/ref/dissipative.json --study " + study_file + " --out @O/results";
}
const std::string kSim = "--params @C/RUN.json --out @O/RUN.h5";
const std::string kCg = "--out @O/FIELDS.h5 ";
const std::string kLfo = "--segment 50 --out @O/LFO.h5 ";
const std::string kFit = "--out @O/FIT.h5 ";
const std::string kRender = "--gnuplot-dir " + kRoot +
                            "/stages/render/gnuplot --families dissipative --out @O/report "
                            "--study @C/study";

using Add = std::function<void(std::string, std::string, std::string, int, std::vector<std::string>,
                               std::function<void(const fs::path&, const fs::path&)>)>;

// Unknown keys: every one of a file named in one message with the closest known key, before
// (and instead of) the missing key or the default they leave behind.
void add_unknown_key_cases(const Add& add, std::vector<Case>& v) {
  // A typo of a required key is named as such, not reported as that key missing.
  add("simulate_typo_of_a_required_key", "simulate", kSim, 2,
      {"@C/RUN.json: key run.t_mesa: unknown key (did you mean \"t_meas\", which is absent?)"},
      run_variant([](Json& j) {
        j["run"]["t_mesa"] = j["run"]["t_meas"];
        j["run"].erase("t_meas");
      }));
  v.back().absent = {"missing (required)"};
  add("simulate_three_unknown_keys_in_one_message", "simulate", kSim, 2,
      {"key run.t_mesa: unknown key (did you mean \"t_meas\", which is absent?); ",
       "key system.floor.omgea: unknown key (did you mean \"omega\", which is absent?)",
       "key provenence: unknown key (did you mean \"provenance\", which is absent?)"},
      run_variant([](Json& j) {
        j["run"]["t_mesa"] = j["run"]["t_meas"];
        j["run"].erase("t_meas");
        j["system"]["floor"]["omgea"] = 30;
        j["system"]["floor"].erase("omega");
        j["provenence"] = j["provenance"];
        j.erase("provenance");
      }));
  v.back().absent = {"missing (required)"};
  add("simulate_unknown_key_without_a_close_one", "simulate", kSim, 2,
      {"@C/RUN.json: key system.colour: unknown key"}, run_variant(set("/system/colour", "red")));
  v.back().absent = {"did you mean"};
  add("simulate_key_of_another_scene", "simulate", kSim, 2,
      {"@C/RUN.json: key system.L: not used here (it belongs to another scene or variant)"},
      run_variant(set("/system/L", 6)));
  // The typo left the default lfo_segment = 100 above t_meas = 60: named, not the default.
  add("scale_study_typo_of_an_optional_key", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json: key lfo_segmnet: unknown key (did you mean \"lfo_segment\", which is "
       "absent?)"},
      json_variant("params/study/ci.json", "study.json", [](Json& j) {
        j["run"]["t_meas"] = 60;
        j["lfo_segmnet"] = 50;
        j.erase("lfo_segment");
      }));
  v.back().absent = {"must not exceed"};
  add("scale_study_unknown_keys_of_a_family", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json: key families.dissipative.diameter: unknown key (did you mean "
       "\"diameters\", which is absent?); key families.quasi_elastic.t_eqq: unknown key (did you "
       "mean \"t_eq\"?)"},
      json_variant("params/study/ci.json", "study.json", [](Json& j) {
        auto& d = j["families"]["dissipative"];
        d["diameter"] = d["diameters"];
        d.erase("diameters");
        j["families"]["quasi_elastic"]["t_eqq"] = 10;
      }));
  v.back().absent = {"missing (required)"};
  add("scale_reference_typo_of_a_required_key", "scale", kRefArgs, 2,
      {"@C/dissipative.json: key omgea: unknown key (did you mean \"omega\", which is absent?)"},
      ref_variant([](Json& j) {
        j["omgea"] = j["omega"];
        j.erase("omega");
      }));
  v.back().absent = {"missing (required)"};
  // The bench's study (params/bench/) is read by the same reader.
  add("scale_bench_study_unknown_key", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json: key seed: unknown key (did you mean \"seeds\", which is absent?)"},
      json_variant("params/bench/leidenfrost_d1_8.json", "study.json", [](Json& j) {
        j["seed"] = j["seeds"];
        j.erase("seeds");
      }));
  add("simulate_bench_run_unknown_key", "simulate", kSim, 2,
      {"@C/RUN.json: key run.dt_tik: unknown key (did you mean \"dt_tick\"?)"},
      json_variant("params/bench/box_phi030.json", "RUN.json", set("/run/dt_tik", 1)));
}

// Each kind of pipeline file, a file of it in the fixture and how a reader names it.
struct Kind {
  std::string name, file, text;
};
const std::vector<Kind>& kinds() {
  static const std::vector<Kind> k = {
      {"RUN_h5", kD1s1, "a RUN.h5 (written by simulate)"},
      {"FIELDS_h5", kFieldsD1, "a FIELDS.h5 (written by coarsegrain)"},
      {"LFO_h5", kLfoD1, "an LFO.h5 (written by lfo)"},
      {"FIT_h5", "@F/study/dissipative/FIT.h5", "a FIT.h5 (written by fit)"},
      {"CONTINUUM_h5", "@F/kinds/CONTINUUM.h5", "a CONTINUUM.h5 (written by continuum)"},
      {"RUN_json", "@F/kinds/RUN.json", "a RUN.json (written by scale, or by hand)"},
      {"study_json", "@F/kinds/study.json", "a study file (params/study/<name>.json)"},
      {"reference_json", "@F/kinds/reference.json",
       "a reference system file (params/reference/<family>.json)"}};
  return k;
}

// A RUN.json whose `key` (start.profile or start_from) names `file` (absolute).
auto run_naming(std::string ptr, std::string file) {
  return [=](const fs::path& F, const fs::path& C) {
    auto j = read_json(kRoot + "/" + kLeid);
    j[Ptr(ptr)] = at(F, file).string();
    write_file(C / "RUN.json", j.dump(2) + "\n");
  };
}

// Every stage given every kind of file but its own where it reads one: the message says what the
// file is and what the stage reads there (the reader's own first complaint would not).
void add_wrong_kind_cases(const Add& add) {
  struct Slot {
    std::string name, stage, expected;  // `expected`: the Kind the stage reads there
    std::function<std::string(const std::string& file)> args;
    std::string where;  // the file as the message names it ("" = the file itself)
    std::function<std::function<void(const fs::path&, const fs::path&)>(const Kind&)> make;
    std::string prefix;  // what the message puts before "<file> is ..."
  };
  const auto none = [](const Kind&) {
    return std::function<void(const fs::path&, const fs::path&)>();
  };
  const std::string kStudy = kRoot + "/params/study/ci.json";
  const std::vector<Slot> slots = {
      {"scale_reference", "scale", "reference_json",
       [&](const std::string& f) {
         return "--reference " + f + " --study " + kStudy + " --out @O/results";
       },
       "", none, ""},
      {"scale_study", "scale", "study_json", [](const std::string& f) { return study_args(f); }, "",
       none, ""},
      {"simulate_params", "simulate", "RUN_json",
       [](const std::string& f) { return "--params " + f + " --out @O/RUN.h5"; }, "", none, ""},
      {"simulate_start_profile", "simulate", "FIELDS_h5", [](const std::string&) { return kSim; },
       "", [](const Kind& k) { return run_naming("/start/profile", k.file); },
       "@C/RUN.json: key start.profile: "},
      {"simulate_start_from", "simulate", "RUN_h5", [](const std::string&) { return kSim; }, "",
       [](const Kind& k) { return run_naming("/start_from", k.file); },
       "@C/RUN.json: key start_from: "},
      {"coarsegrain", "coarsegrain", "RUN_h5", [](const std::string& f) { return kCg + f; }, "",
       none, ""},
      {"lfo", "lfo", "RUN_h5", [](const std::string& f) { return kLfo + f; }, "", none, ""},
      {"fit", "fit", "LFO_h5", [](const std::string& f) { return kFit + kLfoD2 + " " + f; }, "",
       none, ""},
      {"continuum", "continuum", "FIELDS_h5",
       [](const std::string& f) { return "--fields " + f + " --out @O/CONTINUUM.h5"; }, "", none,
       ""},
      {"render", "render", "FIELDS_h5", [](const std::string&) { return kRender; },
       "@C/study/dissipative/d2/FIELDS.h5",
       [](const Kind& k) {
         return both(study_copy(nullptr), [k](const fs::path& F, const fs::path& C) {
           fs::copy_file(at(F, k.file), C / "study/dissipative/d2/FIELDS.h5",
                         fs::copy_options::overwrite_existing);
         });
       },
       ""},
  };
  const auto text_of = [](const std::string& name) {
    for (const auto& k : kinds())
      if (k.name == name) return k.text;
    throw std::logic_error("no kind " + name);
  };
  for (const auto& slot : slots)
    for (const auto& k : kinds()) {
      if (k.name == slot.expected) continue;
      const auto file = slot.where.empty() ? k.file : slot.where;
      add(slot.name + "_given_" + k.name, slot.stage, slot.args(k.file), 2,
          {slot.prefix + file + " is " + k.text + "; " + slot.stage + " reads " +
           text_of(slot.expected) + " here"},
          slot.make(k));
    }
}

std::vector<Case> cases() {
  std::vector<Case> v;
  auto add = [&](std::string name, std::string stage, std::string args, int code,
                 std::vector<std::string> fragments,
                 std::function<void(const fs::path&, const fs::path&)> make,
                 std::string prior_from = "", std::string prior_to = "", std::string skip = "") {
    v.push_back(Case{std::move(name),
                     std::move(stage),
                     std::move(args),
                     code,
                     std::move(fragments),
                     std::move(make),
                     std::move(prior_from),
                     std::move(prior_to),
                     std::move(skip),
                     {}});
  };

  // ---- scale: the reference system file
  add("scale_reference_malformed_json", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "malformed JSON"},
      ref_text("{\"family\": \"dissipative\", \"d\": 1,"));
  add("scale_reference_missing_file", "scale",
      "--reference @C/nowhere.json --study " + kRoot + "/params/study/ci.json --out @O/results", 2,
      {"@C/nowhere.json", "cannot open"}, ref_variant([](Json&) {}));
  add("scale_reference_not_an_object", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "the top level must be a JSON object"}, ref_text("[1, 2]\n"));
  add("scale_reference_wrong_type", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key r: must be a number"}, ref_variant(set("/r", "0.9")));
  add("scale_reference_r_above_one", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key r: value 1.5 is outside the allowed range (0, 1]"},
      ref_variant(set("/r", 1.5)));
  add("scale_reference_negative_gravity", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key g: value -1 is outside the allowed range (0, inf)"},
      ref_variant(set("/g", -1)));
  add("scale_reference_amplitude_above_d", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key A", "must be below d_1 = 1"}, ref_variant(set("/A", 1.0)));
  add("scale_reference_unknown_key", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key omgea: unknown key"}, ref_variant(set("/omgea", 30)));
  add("scale_reference_missing_key", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key F: missing"}, ref_variant(erase("/F")));
  // The floor: thermal (T_floor, no drive) or vibrating (A, omega, no T_floor).
  const auto thermal_ref = [](std::function<void(Json&)> more) {
    return ref_variant([=](Json& j) {
      j["floor"] = "thermal";
      j["T_floor"] = 10;
      j.erase("A");
      j.erase("omega");
      more(j);
    });
  };
  add("scale_reference_thermal_T_floor_zero", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key T_floor: value 0 is outside the allowed range (0, inf)"},
      thermal_ref(set("/T_floor", 0)));
  add("scale_reference_thermal_T_floor_missing", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key T_floor: missing"}, thermal_ref(erase("/T_floor")));
  add("scale_reference_unknown_floor_kind", "scale", kRefArgs, 2,
      {"@C/dissipative.json",
       "key floor: value \"heated\" is not one of \"vibrating\", \"thermal\""},
      ref_variant(set("/floor", "heated")));
  add("scale_reference_thermal_with_A", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key A: is not used by the thermal floor", "remove it"},
      thermal_ref(set("/A", 0.1)));
  add("scale_reference_thermal_with_omega", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key omega: is not used by the thermal floor", "remove it"},
      thermal_ref(set("/omega", 30)));
  add("scale_reference_T_floor_with_vibrating_floor", "scale", kRefArgs, 2,
      {"@C/dissipative.json", "key T_floor: is the thermal floor's temperature"},
      ref_variant(set("/T_floor", 10)));
  add("scale_reference_number_overflow", "scale", kRefArgs, 2, {"@C/dissipative.json", "1e400"},
      both(text_variant("params/reference/dissipative.json", "dissipative.json", "\"g\": 1",
                        "\"g\": 1e400"),
           [](const fs::path&, const fs::path& C) {
             fs::copy_file(kRoot + "/params/reference/quasi_elastic.json",
                           C / "quasi_elastic.json");
           }),
      "", "");
  // ---- scale: the study file
  add("scale_study_malformed_json", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "malformed JSON"}, text_file("study.json", "{\"name\": \"ci\", "));
  add("scale_study_negative_diameter", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json",
       "key families.dissipative.diameters[1]: value -0.5 is outside the allowed range (0, inf)"},
      json_variant("params/study/ci.json", "study.json",
                   set("/families/dissipative/diameters", {1, -0.5})));
  add("scale_study_seeds_wrong_type", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "key seeds: must be a non-empty array of integers"},
      json_variant("params/study/ci.json", "study.json", set("/seeds", "1, 2")));
  add("scale_study_negative_seed", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "key seeds[0]: value -1 is outside the allowed range [0, "},
      json_variant("params/study/ci.json", "study.json", set("/seeds", {-1})));
  add("scale_study_dt_prof_above_dt_block", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "key run.dt_prof: must not exceed dt_block"},
      json_variant("params/study/ci.json", "study.json", set("/run/dt_prof", 10)));
  add("scale_study_lfo_segment_above_t_meas", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "key lfo_segment: must not exceed the t_meas"},
      json_variant("params/study/ci.json", "study.json", set("/lfo_segment", 1000)));
  add("scale_study_unknown_key_in_run", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "key run.dt_tik: unknown key"},
      json_variant("params/study/ci.json", "study.json", set("/run/dt_tik", 1)), "", "");
  add("scale_study_no_family", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "key families: must name at least one family"},
      json_variant("params/study/ci.json", "study.json",
                   [](Json& j) { j["families"] = Json::object(); }));
  add("scale_study_fig1_unknown_family", "scale", study_args("@C/study.json"), 2,
      {"@C/study.json", "key fig1.family", "\"granite\" is not one of the study's families"},
      json_variant("params/study/ci.json", "study.json", set("/fig1/family", "granite")));
  add("scale_output_below_a_file", "scale",
      "--reference @F/ref/dissipative.json --study " + kRoot +
          "/params/study/ci.json --out @C/file/results",
      2, {"@C/file/results", "cannot be created or written"}, blocker());

  // ---- simulate: RUN.json
  add("simulate_malformed_json", "simulate", kSim, 2, {"@C/RUN.json", "malformed JSON"},
      text_variant(kLeid, "RUN.json", "\"seed\": 3,", "\"seed\": 3,,"));
  add("simulate_empty_file", "simulate", kSim, 2, {"@C/RUN.json", "malformed JSON"},
      text_file("RUN.json", ""));
  add("simulate_missing_params", "simulate", kSim, 2, {"@C/RUN.json", "cannot open"},
      [](const fs::path&, const fs::path& C) { fs::create_directories(C); });
  add("simulate_unknown_scene", "simulate", kSim, 2,
      {"@C/RUN.json",
       "key scene: value \"sphere\" is not one of \"leidenfrost\", \"box\", "
       "\"ball\""},
      run_variant(set("/scene", "sphere")));
  add("simulate_N_zero", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.N: value 0 is outside the allowed range [1, 100000000]"},
      run_variant(set("/system/N", 0)));
  add("simulate_N_not_integer", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.N: must be an integer, got 60.5"},
      run_variant(set("/system/N", 60.5)));
  add("simulate_r_above_one", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.r: value 1.2 is outside the allowed range (0, 1]"},
      run_variant(set("/system/r", 1.2)));
  add("simulate_negative_diameter", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.d: value -1 is outside the allowed range (0, inf)"},
      run_variant(set("/system/d", -1)));
  add("simulate_negative_contact_time", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.t_c: value -1", "is outside the allowed range [0, inf)"},
      run_variant(set("/system/t_c", -1e-5)));
  add("simulate_amplitude_not_below_d", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.A", "must be below d"},
      run_variant(set("/system/floor/A", 1.5)));
  add("simulate_thermal_floor_T_zero", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.T: value 0 is outside the allowed range (0, inf)"},
      run_variant(set("/system/floor", {{"kind", "thermal"}, {"T", 0}})));
  add("simulate_thermal_floor_T_missing", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.T: missing"},
      run_variant(set("/system/floor", {{"kind", "thermal"}})));
  add("simulate_unknown_floor_kind", "simulate", kSim, 2,
      {"@C/RUN.json",
       "key system.floor.kind: value \"heated\" is not one of \"vibrating\", \"thermal\""},
      run_variant(set("/system/floor/kind", "heated")));
  add("simulate_thermal_floor_with_A", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.A: is not used by the thermal floor", "remove it"},
      run_variant(set("/system/floor", {{"kind", "thermal"}, {"T", 10}, {"A", 0.1}})));
  add("simulate_thermal_floor_with_omega", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.omega: is not used by the thermal floor", "remove it"},
      run_variant(set("/system/floor", {{"kind", "thermal"}, {"T", 10}, {"omega", 30}})));
  add("simulate_T_with_vibrating_floor", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.T: is the thermal floor's temperature"},
      run_variant(set("/system/floor/T", 10)));
  add("simulate_phase_null", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.phase: must be a number, got null"},
      run_variant(set("/system/floor/phase", nullptr)));
  add("simulate_dt_ts_above_nyquist", "simulate", kSim, 2,
      {"@C/RUN.json", "key run.dt_ts", "Nyquist", "must exceed omega"},
      run_variant(set("/run/dt_ts", 0.2)));
  add("simulate_z_top_too_low", "simulate", kSim, 2,
      {"@C/RUN.json", "key run.z_top: must be at least 4 d"}, run_variant(set("/run/z_top", 2)));
  add("simulate_base_too_small", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.l", "at least 3 d"}, run_variant(set("/system/l", 2)));
  add("simulate_dt_prof_above_dt_block", "simulate", kSim, 2,
      {"@C/RUN.json", "key run.dt_prof: must not exceed dt_block"},
      run_variant(set("/run/dt_prof", 2)));
  add("simulate_unknown_key_in_run", "simulate", kSim, 2,
      {"@C/RUN.json", "key run.t_meaz: unknown key"}, run_variant(set("/run/t_meaz", 8)), "", "");
  add("simulate_unknown_key_in_system", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.floor.omgea: unknown key"},
      run_variant(set("/system/floor/omgea", 30)));
  add("simulate_unknown_top_level_key", "simulate", kSim, 2,
      {"@C/RUN.json", "key sytsem: unknown key"}, run_variant(set("/sytsem", 1)));
  add("simulate_missing_seed", "simulate", kSim, 2, {"@C/RUN.json", "key run.seed: missing"},
      run_variant(erase("/run/seed")));
  add("simulate_system_not_an_object", "simulate", kSim, 2,
      {"@C/RUN.json", "key system: must be a JSON object"},
      run_variant(set("/system", Json::array({1}))));
  add("simulate_T0_string", "simulate", kSim, 2,
      {"@C/RUN.json", "key run.T0: must be a number, got \"1\""}, run_variant(set("/run/T0", "1")));
  add("simulate_number_overflow", "simulate", kSim, 2, {"@C/RUN.json", "1e400"},
      text_variant(kLeid, "RUN.json", "\"t_meas\": 8", "\"t_meas\": 1e400"), "", "");
  add("simulate_box_with_gravity", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.g: the box scene has no gravity: g must be 0"},
      run_variant(set("/system/g", 1), kBox));
  add("simulate_box_too_dense", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.N: packing fraction", "must be below 0.55"},
      run_variant(set("/system/N", 500), kBox));
  add("simulate_box_missing_side", "simulate", kSim, 2, {"@C/RUN.json", "key system.L: missing"},
      run_variant(erase("/system/L"), kBox));
  add("simulate_output_below_a_file", "simulate", "--params @C/RUN.json --out @C/file/RUN.h5", 2,
      {"@C/file/RUN.h5", "cannot be created or written"},
      both(run_variant([](Json&) {}), blocker()));
  add("simulate_output_in_proc", "simulate", "--params @C/RUN.json --out /proc/RUN.h5", 2,
      {"/proc/RUN.h5", "cannot be created or written"}, run_variant([](Json&) {}));
  add("simulate_negative_checkpoint_interval", "simulate", kSim + " --checkpoint-every -1", 2,
      {"--checkpoint-every", "-1"}, run_variant([](Json&) {}));
  add("simulate_no_output_option", "simulate", "--params @C/RUN.json", 2, {"--out", "required"},
      run_variant([](Json&) {}));
  add("simulate_prior_output_kept", "simulate", kSim, 2,
      {"@C/RUN.json", "key system.r: value 0 is outside the allowed range (0, 1]"},
      run_variant(set("/system/r", 0)), "study/dissipative/d1/seed1/RUN.h5", "RUN.h5");

  // ---- coarsegrain: the RUN.h5 files of one S_d
  add("coarsegrain_missing_file", "coarsegrain", kCg + kD1s1 + " @C/nope.h5", 2,
      {"@C/nope.h5", "no such file"}, nullptr);
  add("coarsegrain_truncated_file", "coarsegrain", kCg + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "truncated or corrupt"}, truncated(kD1s2, "RUN.h5"));
  add("coarsegrain_not_hdf5", "coarsegrain", kCg + "@C/RUN.h5", 2,
      {"@C/RUN.h5", "not an HDF5 file"}, text_file("RUN.h5", "this is not an HDF5 file\n"));
  add("coarsegrain_empty_file", "coarsegrain", kCg + "@C/RUN.h5", 2,
      {"@C/RUN.h5", "not an HDF5 file"}, text_file("RUN.h5", ""));
  // The fuzzer's RUN.h5 of the old format (no metadata checksums) with a damaged attribute
  // message that crashes libhdf5 1.10.8 in H5Aiterate2 (docs/RELIABILITY.md, section 5):
  // refused when opened, before libhdf5 parses any attribute.
  add("coarsegrain_unchecksummed_damaged_file", "coarsegrain", kCg + "@C/RUN.h5", 2,
      {"@C/RUN.h5", "superblock version 0 has no metadata checksums"}, old_format_damaged());
  // Variable-length strings live in HDF5's unchecksummed global heap: refused from their type
  // (in the checksummed header) before libhdf5 reads the heap. The fuzzer's damaged-heap file
  // hung libhdf5 before this refusal.
  add("coarsegrain_damaged_global_heap", "coarsegrain", kCg + "@C/RUN.h5", 2,
      {"@C/RUN.h5", "variable-length string", "fixed-length"}, damaged_global_heap());
  add("coarsegrain_variable_length_string", "coarsegrain", kCg + "@C/RUN.h5", 2,
      {"@C/RUN.h5", "run_json", "variable-length string"},
      h5_copy(kD1s1, "RUN.h5",
              h5_edit([](H5Edit& e) { e.set_attr_variable_length("/", "run_json", "{}"); })));
  add("coarsegrain_two_diameters", "coarsegrain", kCg + kD2s1 + " " + kD1s2, 2,
      {kD1s2, "one S_d", kD2s1}, nullptr);
  add("coarsegrain_same_seed_twice", "coarsegrain", kCg + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "seed 1 is also the seed of " + kD1s1}, h5_copy(kD1s1, "RUN.h5", nullptr));
  add("coarsegrain_box_scene", "coarsegrain", kCg + "@C/RUN.h5", 2, {"@C/RUN.h5", "leidenfrost"},
      make_box_run);
  add("coarsegrain_missing_profile_dataset", "coarsegrain", kCg + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "profiles/volume"},
      h5_copy(kD1s2, "RUN.h5", h5_edit([](H5Edit& e) { e.remove("profiles/volume"); })));
  add("coarsegrain_nan_in_profiles", "coarsegrain", kCg + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "profiles/volume", "finite"},
      h5_copy(kD1s2, "RUN.h5",
              h5_edit([](H5Edit& e) { e.set_element("profiles/volume", 5, kNaN); })));
  add("coarsegrain_missing_attribute", "coarsegrain", kCg + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "attribute", "mass"},
      h5_copy(kD1s2, "RUN.h5", h5_edit([](H5Edit& e) { e.remove_attr("/", "mass"); })));
  add("coarsegrain_dz_not_a_multiple", "coarsegrain", kCg + "--dz 0.07 " + kD1s1, 2,
      {"--dz 0.07", "not a multiple of the run slab height dz = 0.05", kD1s1}, nullptr);
  add("coarsegrain_dz_nan", "coarsegrain", kCg + "--dz nan " + kD1s1, 2, {"--dz"}, nullptr);
  add("coarsegrain_output_is_an_input", "coarsegrain", "--out " + kD1s1 + " " + kD1s1, 2,
      {"--out " + kD1s1, "is also an input"}, nullptr);
  add("coarsegrain_output_below_a_file", "coarsegrain",
      "--out @C/file/FIELDS.h5 " + kD1s1 + " " + kD1s2, 2,
      {"@C/file/FIELDS.h5", "cannot be created or written"}, blocker());
  add("coarsegrain_prior_output_kept", "coarsegrain", kCg + kD2s1 + " " + kD1s2, 2,
      {kD1s2, "one S_d"}, nullptr, "study/dissipative/d2/FIELDS.h5", "FIELDS.h5");

  // ---- lfo: the RUN.h5 files of one S_d
  add("lfo_missing_file", "lfo", kLfo + kD1s1 + " @C/nope.h5", 2, {"@C/nope.h5", "no such file"},
      nullptr);
  add("lfo_truncated_file", "lfo", kLfo + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "truncated or corrupt"}, truncated(kD1s2, "RUN.h5"));
  add("lfo_not_hdf5", "lfo", kLfo + "@C/RUN.h5", 2, {"@C/RUN.h5", "not an HDF5 file"},
      text_file("RUN.h5", "scene = leidenfrost\n"));
  // JSON named .h5: what it is, not only what it is not.
  add("lfo_json_named_h5", "lfo", kLfo + "@C/RUN.h5", 2,
      {"@C/RUN.h5 is a RUN.json (written by scale, or by hand); lfo reads a RUN.h5"},
      text_file("RUN.h5", "{\"scene\": \"leidenfrost\"}\n"));
  add("lfo_unchecksummed_damaged_file", "lfo", kLfo + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "superblock version 0 has no metadata checksums"}, old_format_damaged());
  add("lfo_damaged_global_heap", "lfo", kLfo + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "variable-length string"}, damaged_global_heap());
  add("lfo_two_diameters", "lfo", kLfo + kD2s1 + " " + kD1s2, 2, {kD1s2, "one S_d", kD2s1},
      nullptr);
  add("lfo_repeated_seed", "lfo", kLfo + kD1s1 + " @C/RUN.h5", 2,
      {"@C/RUN.h5", "seed 1 repeats " + kD1s1}, h5_copy(kD1s1, "RUN.h5", nullptr));
  add("lfo_segment_zero", "lfo", "--segment 0 --out @O/LFO.h5 " + kD1s1, 2,
      {"--segment 0", "need a segment length > 0"}, nullptr);
  add("lfo_segment_nan", "lfo", "--segment nan --out @O/LFO.h5 " + kD1s1, 2, {"--segment"},
      nullptr);
  add("lfo_segment_longer_than_window", "lfo", "--segment 500 --out @O/LFO.h5 " + kD1s1, 2,
      {kD1s1, "observables/z_cm", "too short for one Welch segment", "--segment 500"}, nullptr);
  add("lfo_band_above_nyquist", "lfo", kLfo + "--omega-hi 1000 " + kD1s1, 2,
      {kD1s1, "search band", "omega_hi <= pi/dt"}, nullptr);
  add("lfo_missing_z_cm", "lfo", kLfo + "@C/RUN.h5", 2, {"@C/RUN.h5", "observables/z_cm"},
      h5_copy(kD1s1, "RUN.h5", h5_edit([](H5Edit& e) { e.remove("observables/z_cm"); })));
  add("lfo_nan_in_z_cm", "lfo", kLfo + "@C/RUN.h5", 2, {"@C/RUN.h5", "observables/z_cm", "finite"},
      h5_copy(kD1s1, "RUN.h5",
              h5_edit([](H5Edit& e) { e.set_element("observables/z_cm/value", 1000, kNaN); })));
  add("lfo_z_cm_of_wrong_length", "lfo", kLfo + "@C/RUN.h5", 2, {"@C/RUN.h5", "observables/z_cm"},
      h5_copy(kD1s1, "RUN.h5", h5_edit([](H5Edit& e) {
                e.replace("observables/z_cm/value", std::vector<double>(100, 5.0));
              })));
  add("lfo_run_json_not_json", "lfo", kLfo + "@C/RUN.h5", 2,
      {"@C/RUN.h5", "attribute run_json: not valid JSON"},
      h5_copy(kD1s1, "RUN.h5",
              h5_edit([](H5Edit& e) { e.set_attr("/", "run_json", "{\"scene\": "); })));
  add("lfo_run_json_out_of_range", "lfo", kLfo + "@C/RUN.h5", 2,
      {"@C/RUN.h5 (attribute run_json)",
       "key system.r: value 2 is outside the allowed range (0, 1]"},
      h5_copy(kD1s1, "RUN.h5", h5_edit([](H5Edit& e) {
                render_test::FamilySpec f;
                f.name = "dissipative";
                auto j = io::to_json(render_test::run_file(f, 1, 5, 300, 1));
                j["system"]["r"] = 2;
                e.set_attr("/", "run_json", j.dump());
              })));
  add("lfo_box_scene", "lfo", kLfo + "@C/RUN.h5", 2, {"@C/RUN.h5", "leidenfrost"}, make_box_run);
  add("lfo_output_below_a_file", "lfo", "--segment 50 --out @C/file/LFO.h5 " + kD1s1, 2,
      {"@C/file/LFO.h5", "cannot be created or written"}, blocker());
  add("lfo_prior_output_kept", "lfo", kLfo + kD2s1 + " " + kD1s2, 2, {kD1s2, "one S_d"}, nullptr,
      "study/dissipative/d2/LFO.h5", "LFO.h5");

  // ---- fit: the LFO.h5 files of one family
  add("fit_other_family", "fit", kFit + kLfoD2 + " " + kLfoQeD1, 2,
      {kLfoQeD1, "family \"quasi_elastic\" differs from " + kLfoD2, "give one family"}, nullptr);
  add("fit_same_diameter_twice", "fit", kFit + kLfoD2 + " @C/LFO.h5", 2,
      {"@C/LFO.h5", "d = 2 repeats " + kLfoD2}, h5_copy(kLfoD2, "LFO.h5", nullptr));
  add("fit_truncated_file", "fit", kFit + kLfoD2 + " @C/LFO.h5", 2,
      {"@C/LFO.h5", "truncated or corrupt"}, truncated(kLfoD1, "LFO.h5"));
  add("fit_nan_amplitude", "fit", kFit + kLfoD2 + " @C/LFO.h5", 2,
      {"@C/LFO.h5", "attribute a_0 = nan: need > 0"},
      h5_copy(kLfoD1, "LFO.h5", h5_edit([](H5Edit& e) { e.set_attr("/", "a_0", kNaN); })));
  add("fit_zero_frequency_error", "fit", kFit + kLfoD2 + " @C/LFO.h5", 2,
      {"@C/LFO.h5", "attribute omega_0_err = 0: need > 0", "standard error"},
      h5_copy(kLfoD1, "LFO.h5", h5_edit([](H5Edit& e) { e.set_attr("/", "omega_0_err", 0.0); })));
  add("fit_missing_family_attribute", "fit", kFit + kLfoD2 + " @C/LFO.h5", 2,
      {"@C/LFO.h5", "family"},
      h5_copy(kLfoD1, "LFO.h5", h5_edit([](H5Edit& e) { e.remove_attr("/", "family"); })));
  add("fit_missing_file", "fit", kFit + kLfoD2 + " @C/nope.h5", 2, {"@C/nope.h5", "no such file"},
      nullptr);
  add("fit_output_below_a_file", "fit", "--out @C/file/FIT.h5 " + kLfoD2 + " " + kLfoD1, 2,
      {"@C/file/FIT.h5", "cannot be created or written"}, blocker());
  add("fit_prior_output_kept", "fit", kFit + kLfoD2 + " " + kLfoQeD1, 2, {kLfoQeD1, "family"},
      nullptr, "study/dissipative/FIT.h5", "FIT.h5");

  // ---- render: a study folder (a copy of the dissipative family, one defect each)
  add("render_missing_study", "render", kRender, 2, {"@C/study", "no such study folder"},
      [](const fs::path&, const fs::path& C) { fs::create_directories(C); });
  add("render_missing_fields", "render", kRender, 2,
      {"@C/study/dissipative/d2/FIELDS.h5", "no such file"},
      study_copy([](const fs::path& s) { fs::remove(s / "dissipative/d2/FIELDS.h5"); }));
  add("render_truncated_lfo", "render", kRender, 2, {"@C/study/dissipative/d1/LFO.h5"},
      study_copy([](const fs::path& s) {
        const auto p = s / "dissipative/d1/LFO.h5";
        fs::resize_file(p, fs::file_size(p) / 2);
      }));
  add("render_fit_not_hdf5", "render", kRender, 2,
      {"@C/study/dissipative/FIT.h5", "not an HDF5 file"},
      study_copy([](const fs::path& s) { write_file(s / "dissipative/FIT.h5", "not HDF5\n"); }));
  add("render_fit_without_power_laws_over_two_diameters", "render", kRender, 2,
      {"@C/study/dissipative/FIT.h5", "power_laws_ok = 0 with n_diameters = 2"},
      study_copy([](const fs::path& s) {
        H5Edit e(s / "dissipative/FIT.h5");
        e.set_attr("/", "power_laws_ok", 0.0);
      }));
  add("render_manifest_malformed", "render", kRender, 2,
      {"@C/study/dissipative/manifest.json", "malformed JSON"}, study_copy([](const fs::path& s) {
        write_file(s / "dissipative/manifest.json", "{\"runs\": [");
      }));
  add("render_manifest_missing_runs", "render", kRender, 2,
      {"@C/study/dissipative/manifest.json", "runs"}, study_copy([](const fs::path& s) {
        auto j = read_json(s / "dissipative/manifest.json");
        j.erase("runs");
        write_file(s / "dissipative/manifest.json", j.dump(2));
      }));
  add("render_fields_of_another_diameter", "render", kRender, 2,
      {"@C/study/dissipative/d2/FIELDS.h5", "attribute d = 1"}, study_copy([](const fs::path& s) {
        fs::copy_file(s / "dissipative/d1/FIELDS.h5", s / "dissipative/d2/FIELDS.h5",
                      fs::copy_options::overwrite_existing);
      }));
  add("render_nan_in_fields", "render", kRender, 2,
      {"@C/study/dissipative/d1/FIELDS.h5", "profiles/phi"}, study_copy([](const fs::path& s) {
        H5Edit e(s / "dissipative/d1/FIELDS.h5");
        e.set_element("profiles/phi", 3, kNaN);
      }));
  add("render_lfo_of_another_family", "render", kRender, 2,
      {"@C/study/dissipative/d1/LFO.h5", "family"},
      both(study_copy(nullptr),
           [](const fs::path& F, const fs::path& C) {
             fs::copy_file(F / "study/quasi_elastic/d1/LFO.h5", C / "study/dissipative/d1/LFO.h5",
                           fs::copy_options::overwrite_existing);
           }),
      "", "");
  add("render_fit_of_another_family", "render", kRender, 2,
      {"@C/study/dissipative/FIT.h5", "family"},
      both(study_copy(nullptr),
           [](const fs::path& F, const fs::path& C) {
             fs::copy_file(F / "study/quasi_elastic/FIT.h5", C / "study/dissipative/FIT.h5",
                           fs::copy_options::overwrite_existing);
           }),
      "", "");
  add("render_unknown_family", "render",
      "--gnuplot-dir " + kRoot +
          "/stages/render/gnuplot --families dissipative,granite --out @O/report --study @C/study",
      2, {"@C/study/granite/manifest.json"}, study_copy(nullptr));
  add("render_output_below_a_file", "render",
      "--gnuplot-dir " + kRoot +
          "/stages/render/gnuplot --families dissipative --out @C/file/report --study @C/study",
      2, {"@C/file/report", "cannot be created or written"}, both(study_copy(nullptr), blocker()));
  add("render_prior_report_kept", "render", kRender, 2,
      {"@C/study/dissipative/FIT.h5", "no such file"},
      study_copy([](const fs::path& s) { fs::remove(s / "dissipative/FIT.h5"); }),
      "study/timing.log", "report/REPORT.md");
  add("render_manifest_unknown_key", "render", kRender, 2,
      {"@C/study/dissipative/manifest.json",
       "key runs[1].tga: unknown key (did you mean \"tag\", which is absent?)"},
      study_copy([](const fs::path& s) {
        auto j = read_json(s / "dissipative/manifest.json");
        j["runs"][1]["tga"] = j["runs"][1]["tag"];
        j["runs"][1].erase("tag");
        write_file(s / "dissipative/manifest.json", j.dump(2));
      }));
  add_unknown_key_cases(add, v);
  add_wrong_kind_cases(add);
  return v;
}

std::string expand(std::string s, const fs::path& F, const fs::path& C, const fs::path& O) {
  for (const auto& [key, val] : {std::pair<std::string, std::string>{"@F", F.string()},
                                 {"@C", C.string()},
                                 {"@O", O.string()}}) {
    for (auto pos = s.find(key); pos != std::string::npos; pos = s.find(key, pos + val.size()))
      s.replace(pos, key.size(), val);
  }
  return s;
}

// ---- the fixture --------------------------------------------------------------------------

// The binaries the fixture was made with (a rebuild makes a new fixture).
std::string fixture_stamp() {
  std::string s;
  for (const char* b : {"coarsegrain", "lfo", "fit", "continuum"}) {
    const fs::path p = kBin + "/" + b;
    s += std::string(b) + " " + std::to_string(fs::file_size(p)) + " " +
         std::to_string(fs::last_write_time(p).time_since_epoch().count()) + "\n";
  }
  const auto self = fs::read_symlink("/proc/self/exe");
  s += std::to_string(fs::file_size(self)) + " " +
       std::to_string(fs::last_write_time(self).time_since_epoch().count()) + "\n";
  return s;
}

// The kinds of file not in the study: a CONTINUUM.h5 (by the real continuum) and the JSON files.
std::string build_kinds(const fs::path& F) {
  fs::create_directories(F / "kinds");
  std::string err;
  if (test_support::run_stage("continuum",
                              "--fields " + at(F, kFieldsD1).string() + " --out " +
                                  (F / "kinds" / "CONTINUUM.h5").string(),
                              nullptr, &err) != 0)
    return "continuum: " + err;
  fs::copy_file(kRoot + "/" + kLeid, F / "kinds" / "RUN.json");
  fs::copy_file(kRoot + "/params/study/ci.json", F / "kinds" / "study.json");
  fs::copy_file(kRoot + "/params/reference/dissipative.json", F / "kinds" / "reference.json");
  return "";
}

std::string build_fixture(const fs::path& F) {
  reliability::FileLock lock(F.string() + ".lock");
  const auto stamp = fixture_stamp();
  if (fs::exists(F / "READY") && slurp(F / "READY") == stamp) return "";
  fs::remove_all(F);
  fs::create_directories(F / "study");
  render_test::FamilySpec diss;
  diss.name = "dissipative";
  diss.diameters = {2, 1};
  render_test::FamilySpec qe;
  qe.name = "quasi_elastic";
  qe.r1 = 0.99;
  qe.diameters = {2, 1};
  qe.beta = 1;
  for (const auto& f : {diss, qe})
    if (auto m = render_test::build_family(F / "study", f); !m.empty()) return m;
  fs::create_directories(F / "ref");
  for (const char* fam : {"dissipative", "quasi_elastic"})
    fs::copy_file(kRoot + "/params/reference/" + fam + ".json",
                  F / "ref" / (fam + std::string(".json")));
  if (auto m = build_kinds(F); !m.empty()) return m;
  for (const auto& c : cases()) {
    const fs::path C = F / "cases" / c.name;
    fs::create_directories(C);
    try {
      if (c.make) c.make(F, C);
    } catch (const std::exception& e) {
      return c.name + ": " + e.what();
    }
  }
  write_file(F / "READY", stamp);
  return "";
}

class BadInput : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    error_ = build_fixture(fixture_dir());
    scratch_ = test_support::fresh_dir("reliability_bad_input");
  }
  static void TearDownTestSuite() { fs::remove_all(scratch_); }
  static inline std::string error_;
  static inline fs::path scratch_;
};

TEST_P(BadInput, ExitCodeMessageAndNothingWritten) {
  const Case& c = GetParam();
  ASSERT_EQ(error_, "") << "fixture";
  // RELIABILITY_RUN_SKIPPED=1 runs the cases marked "needs fix" too (to check a fix).
  if (!c.skip.empty() && !std::getenv("RELIABILITY_RUN_SKIPPED")) GTEST_SKIP() << c.skip;
  const fs::path F = fixture_dir(), C = F / "cases" / c.name, O = scratch_ / c.name;
  fs::remove_all(O);
  fs::create_directories(O);
  if (!c.prior_from.empty()) {
    fs::create_directories((O / c.prior_to).parent_path());
    fs::copy_file(F / c.prior_from, O / c.prior_to);
  }
  const auto inputs_before = reliability::stat_snapshot(F), out_before = reliability::snapshot(O);
  auto argv = reliability::split_args(expand(c.args, F, C, O));
  argv.insert(argv.begin(), kBin + "/" + c.stage);
  const auto r = reliability::launch({argv, scratch_, -1, nullptr});
  std::printf("  %s", r.err.c_str());
  EXPECT_EQ(r.code, c.code) << r.err;
  EXPECT_EQ(r.signal, 0);
  for (const auto& f : c.fragments) {
    const auto want = expand(f, F, C, O);
    EXPECT_NE(r.err.find(want), std::string::npos) << "expected \"" << want << "\" in: " << r.err;
  }
  for (const auto& f : c.absent)
    EXPECT_EQ(r.err.find(f), std::string::npos) << "did not expect \"" << f << "\" in: " << r.err;
  EXPECT_EQ(r.out, "") << "no summary line on stdout after a failure";
  EXPECT_EQ(reliability::tree_diff(out_before, reliability::snapshot(O)), "")
      << "the output folder changed";
  EXPECT_EQ(reliability::tree_diff(inputs_before, reliability::stat_snapshot(F)), "")
      << "the inputs changed";
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

// The same stages on the unmodified fixture succeed: each bad case fails because of its defect.
class GoodInputs : public BadInput {};

TEST_F(GoodInputs, EveryStageSucceedsOnTheUndamagedFixture) {
  ASSERT_EQ(error_, "") << "fixture";
  const fs::path F = fixture_dir(), O = scratch_ / "good";
  fs::remove_all(O);
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"scale", study_args(kRoot + "/params/study/ci.json")},
      {"simulate", "--params " + kRoot + "/" + kLeid + " --out @O/RUN.h5 --quiet"},
      {"coarsegrain", kCg + kD1s1 + " " + kD1s2},
      {"lfo", kLfo + kD1s1 + " " + kD1s2},
      {"fit", kFit + kLfoD2 + " " + kLfoD1},
      {"render", "--gnuplot-dir " + kRoot +
                     "/stages/render/gnuplot --families dissipative --out @O/report --study "
                     "@F/study"}};
  for (const auto& [stage, args] : runs) {
    auto argv = reliability::split_args(expand(args, F, F, O));
    argv.insert(argv.begin(), kBin + "/" + stage);
    const auto r = reliability::launch({argv, scratch_, -1, nullptr});
    EXPECT_EQ(r.code, 0) << stage << " " << args << "\n" << r.err;
    EXPECT_TRUE(Json::accept(r.out)) << stage << ": " << r.out;
  }
  for (const char* f : {"results/dissipative/runs.mk", "RUN.h5", "FIELDS.h5", "LFO.h5", "FIT.h5",
                        "report/REPORT.md"})
    EXPECT_TRUE(fs::exists(O / f)) << f;
}

// Every stage answers --help and --version (the stage and the build's code version) with exit 0,
// through the one frame every main uses (io/stage_main.h).
TEST(EveryStage, AnswersHelpAndVersion) {
  const std::string version = [] {
    std::ifstream in(kBin + "/../generated/code_version.txt");
    std::string v;
    std::getline(in, v);
    return v;
  }();
  ASSERT_FALSE(version.empty());
  for (const char* stage :
       {"scale", "simulate", "coarsegrain", "lfo", "fit", "continuum", "render"}) {
    const auto h = reliability::launch(
        {{kBin + "/" + stage, "--help"}, fs::temp_directory_path(), -1, nullptr});
    EXPECT_EQ(h.code, 0) << stage;
    EXPECT_NE(h.out.find("--version"), std::string::npos) << stage << ": " << h.out;
    const auto v = reliability::launch(
        {{kBin + "/" + stage, "--version"}, fs::temp_directory_path(), -1, nullptr});
    EXPECT_EQ(v.code, 0) << stage;
    EXPECT_EQ(v.out, std::string(stage) + " " + version + "\n") << stage;
  }
}

}  // namespace
