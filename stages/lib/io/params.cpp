#include "io/params.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/number_text.h"
#include "io/errors.h"
#include "io/file_kind.h"
#include "io/json_reader.h"

namespace io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::vector<std::string> kScenes = {"leidenfrost", "box", "ball"};
const std::vector<std::string> kFloorKinds = {"vibrating", "thermal"};

core::FloorKind floor_kind_from(const std::string& s) {
  return s == "thermal" ? core::FloorKind::thermal : core::FloorKind::vibrating;
}

// The keys of a vibrating floor that a thermal one must not give (it has no drive).
void reject_drive(const JsonObject& o, std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (o.has(key))
      o.fail(key,
             "is not used by the thermal floor (\"floor\": \"thermal\" has no drive): remove it");
}

// The keys of each file (json_reader.h: every unknown key is named before a value is read).
const Keys& settings_keys(bool with_seed) {
  static const Keys study = {{"T0", {}},      {"t_eq", {}},    {"t_meas", {}}, {"dt_ts", {}},
                             {"dt_prof", {}}, {"dt_snap", {}}, {"dz", {}},     {"dt_block", {}},
                             {"z_top", {}},   {"dt_tick", {}}};
  static const Keys run = study.with({{"seed", {}}});
  return with_seed ? run : study;
}

const Keys& reference_keys() {
  static const Keys k = {{"family", {}}, {"d", {}},       {"l", {}},    {"floor", {}},  {"A", {}},
                         {"omega", {}},  {"T_floor", {}}, {"r", {}},    {"r_wall", {}}, {"F", {}},
                         {"t_c", {}},    {"g", {}},       {"z_top", {}}};
  return k;
}

const Keys& study_keys() {
  static const Keys family = {{"diameters", {}},
                              {"t_eq", {}},
                              {"t_meas", {}},
                              {"seeds_by_d", {}},
                              {"relaxation", {{"tau_d", {}}, {"t_eq_tau", {}}, {"t_meas_tau", {}}}},
                              {"windows_by_d", Keys::each({{"t_eq", {}}, {"t_meas", {}}})}};
  static const Keys k = {{"name", {}},
                         {"seeds", {}},
                         {"run", settings_keys(false)},
                         {"lfo_segment", {}},
                         {"start", {}},
                         {"families", Keys::each(family)},
                         {"fig1",
                          {{"family", {}},
                           {"diameters", {}},
                           {"base", {}},
                           {"seed", {}},
                           {"t_eq", {}},
                           {"t_meas", {}}}}};
  return k;
}

// Every scene's keys (finish() names those of another scene as not used).
const Keys& run_file_keys() {
  static const Keys floor = {{"kind", {}},  {"T", {}},     {"A", {}},
                             {"omega", {}}, {"phase", {}}, {"model", {}}};
  static const Keys k = {{"scene", {}},
                         {"system",
                          {{"d", {}},
                           {"N", {}},
                           {"r", {}},
                           {"r_wall", {}},
                           {"t_c", {}},
                           {"g", {}},
                           {"l", {}},
                           {"L", {}},
                           {"floor", floor}}},
                         {"run", settings_keys(true)},
                         {"start", {{"profile", {}}}},
                         {"start_from", {}},
                         {"provenance", {}}};
  return k;
}

core::Scene scene_from(const std::string& s) {
  if (s == "box") return core::Scene::box;
  if (s == "ball") return core::Scene::ball;
  return core::Scene::leidenfrost;
}

// RUN.json's system.floor: vibrating (A, omega, phase, optional model) or, with kind
// "thermal", T alone.
core::FloorParams read_floor(const JsonObject& fl) {
  core::FloorParams f;
  if (fl.has("kind")) f.kind = floor_kind_from(fl.string("kind", kFloorKinds));
  if (f.kind == core::FloorKind::thermal) {
    reject_drive(fl, {"A", "omega", "phase", "model"});
    f.T = fl.number("T", Range::positive());
  } else {
    if (fl.has("T"))
      fl.fail("T", "is the thermal floor's temperature: give it with \"kind\": \"thermal\"");
    f.A = fl.number("A", Range::non_negative());
    f.omega = fl.number("omega", Range::non_negative());
    f.phase = fl.number("phase", Range{-kInf, kInf, true, true});
    if (fl.has("model")) f.flat = fl.string("model", {"exact", "flat"}) == "flat";
  }
  fl.finish();
  return f;
}

nlohmann::json floor_json(const core::FloorParams& f) {
  if (f.kind == core::FloorKind::thermal)
    return {{"kind", core::floor_kind_name(f.kind)}, {"T", f.T}};
  nlohmann::json j = {{"A", f.A}, {"omega", f.omega}, {"phase", f.phase}};
  if (f.flat) j["model"] = "flat";  // "exact" is the default
  return j;
}

// The durations and sampling intervals shared by studies and RUN.json.
core::RunSettings read_settings(const JsonObject& o, bool with_seed) {
  core::RunSettings r;
  if (with_seed)
    r.seed =
        static_cast<std::uint64_t>(o.integer("seed", 0, std::numeric_limits<std::int64_t>::max()));
  r.T0 = o.number("T0", Range::positive());
  r.t_eq = o.number("t_eq", Range::non_negative());
  r.t_meas = o.number("t_meas", Range::positive());
  r.dt_ts = o.number("dt_ts", Range::positive());
  r.dt_prof = o.number("dt_prof", Range::positive());
  r.dt_snap = o.number("dt_snap", Range::non_negative());
  r.dz = o.number("dz", Range::positive());
  r.dt_block = o.number("dt_block", Range::positive());
  r.z_top = o.number_or("z_top", Range::positive(), r.z_top);
  r.dt_tick = o.number_or("dt_tick", Range::positive(), r.dt_tick);
  if (r.dt_prof > r.dt_block)
    o.fail("dt_prof", "must not exceed dt_block = " + std::to_string(r.dt_block));
  o.finish();  // a typo such as dt_tik must not silently fall back to the default
  return r;
}

nlohmann::json settings_json(const core::RunSettings& r, bool with_seed) {
  nlohmann::json j = {{"T0", r.T0},          {"t_eq", r.t_eq},         {"t_meas", r.t_meas},
                      {"dt_ts", r.dt_ts},    {"dt_prof", r.dt_prof},   {"dt_snap", r.dt_snap},
                      {"dz", r.dz},          {"dt_block", r.dt_block}, {"z_top", r.z_top},
                      {"dt_tick", r.dt_tick}};
  if (with_seed) j["seed"] = r.seed;
  return j;
}

// The index of the diameter that `key` ("1/16", "0.0625") names in the family's list.
std::size_t diameter_index(const std::vector<double>& ds, const std::string& key,
                           const JsonObject& where) {
  const double d = parse_fraction(key).value_or(std::atof(key.c_str()));
  std::size_t i = 0;
  while (i < ds.size() && !(std::abs(ds[i] - d) <= 1e-12 * ds[i])) ++i;
  if (i == ds.size()) where.fail(key, "is not one of the family's diameters");
  return i;
}

void read_relaxation(const JsonObject& o, Study::Relaxation& r) {
  r.tau_d = o.number("tau_d", Range::positive());
  r.t_eq_tau = o.number("t_eq_tau", Range::non_negative());
  r.t_meas_tau = o.number("t_meas_tau", Range::non_negative());
  o.finish();
}

// x rounded up to a whole number of blocks (a window must end on a profile block).
double whole_blocks(double x, double block) {
  return std::ceil(x / block - 1e-9) * block;
}

}  // namespace

core::RunSettings Study::settings_for(const std::string& family, std::size_t i, double d) const {
  auto r = family_run.at(family);
  if (const auto w = windows_override.find({family, i}); w != windows_override.end()) {
    r.t_eq = w->second.first;
    r.t_meas = w->second.second;
  } else if (const double t = tau(family, d); t > 0) {
    const auto& rule = relaxation.at(family);
    r.t_eq = std::max(r.t_eq, whole_blocks(rule.t_eq_tau * t, r.dt_block));
    r.t_meas = std::max(r.t_meas, whole_blocks(rule.t_meas_tau * t, r.dt_block));
  }
  return r;
}

core::Reference parse_reference(const nlohmann::json& j, const std::string& file) {
  JsonObject o(j, file, reference_keys());
  core::Reference ref;
  ref.family = o.string("family");
  if (o.number("d", Range{1, 1, false, false}) != 1) o.fail("d", "must be 1");
  ref.l = o.number("l", Range::positive());
  if (o.has("floor")) ref.floor = floor_kind_from(o.string("floor", kFloorKinds));
  if (ref.floor == core::FloorKind::thermal) {
    reject_drive(o, {"A", "omega"});
    ref.A = ref.omega = 0;  // not the vibrating floor's defaults: the floor has no drive
    ref.T_floor = o.number("T_floor", Range::positive());
  } else {
    if (o.has("T_floor"))
      o.fail("T_floor",
             "is the thermal floor's temperature: give it with \"floor\": \"thermal\" "
             "(a vibrating floor has A and omega)");
    ref.A = o.number("A", Range::non_negative());
    ref.omega = o.number("omega", Range::non_negative());
  }
  ref.r = o.number("r", Range::unit_open_closed());
  ref.r_wall = o.has("r_wall") ? o.number("r_wall", Range::unit_open_closed()) : ref.r;
  ref.F = o.number("F", Range::positive());
  ref.t_c = o.number("t_c", Range::non_negative());
  ref.g = o.number("g", Range::positive());
  ref.z_top = o.number("z_top", Range::positive());
  if (ref.A >= 1) o.fail("A", "A_1 = " + std::to_string(ref.A) + " must be below d_1 = 1");
  o.finish();
  return ref;
}

core::Reference read_reference(const std::string& file) try {
  return parse_reference(parse_json_file(file), file);
} catch (const InputError& e) {
  rethrow_for_kind(e, file, FileKind::reference_json);
}

// A vibrating floor's reference is written as before the thermal floor existed (no "floor"
// key), so that its RUN.json files, and so its runs, stay as they were.
nlohmann::json to_json(const core::Reference& ref) {
  nlohmann::json j = {{"family", ref.family}, {"d", 1.0},   {"l", ref.l},           {"A", ref.A},
                      {"omega", ref.omega},   {"r", ref.r}, {"r_wall", ref.r_wall}, {"F", ref.F},
                      {"t_c", ref.t_c},       {"g", ref.g}, {"z_top", ref.z_top}};
  if (ref.floor == core::FloorKind::thermal) {
    j.erase("A");
    j.erase("omega");
    j["floor"] = core::floor_kind_name(ref.floor);
    j["T_floor"] = ref.T_floor;
  }
  return j;
}

Study read_study(const std::string& file) try {
  const auto j = parse_json_file(file);
  JsonObject o(j, file, study_keys());
  Study s;
  s.name = o.string("name");
  for (auto seed : o.integers("seeds", 0, std::numeric_limits<std::int64_t>::max()))
    s.seeds.push_back(static_cast<std::uint64_t>(seed));
  s.run = read_settings(o.object("run"), false);
  s.lfo_segment = o.number_or("lfo_segment", Range::positive(), s.lfo_segment);
  if (o.has("start")) s.start = o.string("start", {"lattice", "chained"});
  const auto fams = o.object("families");
  for (const auto& fam : fams.keys()) {
    const auto f = fams.object(fam);
    s.diameters[fam] = f.numbers_or_fractions("diameters", Range::positive());
    auto run = s.run;
    run.t_eq = f.number_or("t_eq", Range::non_negative(), run.t_eq);
    run.t_meas = f.number_or("t_meas", Range::positive(), run.t_meas);
    if (f.has("seeds_by_d")) {
      const auto by_d = f.object("seeds_by_d");
      for (const auto& key : by_d.keys()) {
        const auto i = diameter_index(s.diameters[fam], key, by_d);
        for (auto seed : by_d.integers(key, 0, std::numeric_limits<std::int64_t>::max()))
          s.seeds_override[{fam, i}].push_back(static_cast<std::uint64_t>(seed));
      }
      by_d.finish();
    }
    s.family_run[fam] = run;
    if (f.has("relaxation")) read_relaxation(f.object("relaxation"), s.relaxation[fam]);
    if (f.has("windows_by_d")) {
      const auto by_d = f.object("windows_by_d");
      for (const auto& key : by_d.keys()) {
        const auto w = by_d.object(key);
        const auto i = diameter_index(s.diameters[fam], key, by_d);
        const auto rule = s.settings_for(fam, i, s.diameters[fam][i]);
        s.windows_override[{fam, i}] = {w.number_or("t_eq", Range::non_negative(), rule.t_eq),
                                        w.number_or("t_meas", Range::positive(), rule.t_meas)};
        w.finish();
      }
      by_d.finish();
    }
    for (std::size_t i = 0; i < s.diameters[fam].size(); ++i) {
      const auto r = s.settings_for(fam, i, s.diameters[fam][i]);
      if (s.lfo_segment > r.t_meas)
        o.fail("lfo_segment", "must not exceed the t_meas = " + std::to_string(r.t_meas) +
                                  " of family " + fam +
                                  " at d = " + core::number_text(s.diameters[fam][i], 6));
    }
    f.finish();
  }
  if (s.diameters.empty()) o.fail("families", "must name at least one family");
  if (o.has("fig1")) {
    const auto f = o.object("fig1");
    s.has_fig1 = true;
    s.fig1_family = f.string("family");
    s.fig1_diameters = f.numbers_or_fractions("diameters", Range::positive());
    s.fig1_base = f.number("base", Range::positive());
    s.fig1_seed =
        static_cast<std::uint64_t>(f.integer("seed", 0, std::numeric_limits<std::int64_t>::max()));
    s.fig1_t_eq = f.number("t_eq", Range::non_negative());
    s.fig1_t_meas = f.number("t_meas", Range::positive());
    f.finish();
    if (!s.diameters.count(s.fig1_family))
      f.fail("family", "\"" + s.fig1_family + "\" is not one of the study's families");
  }
  o.finish();
  return s;
} catch (const InputError& e) {
  rethrow_for_kind(e, file, FileKind::study_json);
}

RunFile parse_run_json(const nlohmann::json& j, const std::string& file) {
  JsonObject o(j, file, run_file_keys());
  RunFile out;
  auto& p = out.params;
  p.scene = scene_from(o.string("scene", kScenes));
  const auto sys = o.object("system");
  auto& s = p.system;
  s.d = sys.number("d", Range::positive());
  s.N = sys.integer("N", 1, 100'000'000);
  s.r = sys.number("r", Range::unit_open_closed());
  s.r_wall = sys.number("r_wall", Range::unit_open_closed());
  s.t_c = sys.number("t_c", Range::non_negative());
  s.g = sys.number("g", Range::non_negative());
  if (p.scene == core::Scene::box) {
    s.L = sys.number("L", Range::positive());
  } else {
    s.l = sys.number("l", Range::positive());
    s.floor = read_floor(sys.object("floor"));
  }
  sys.finish();
  p.run = read_settings(o.object("run"), true);
  if (o.has("start")) {
    const auto st = o.object("start");
    out.start_profile = st.string("profile");
    if (out.start_profile.empty()) st.fail("profile", "must name a FIELDS.h5 file");
    st.finish();
    if (p.scene != core::Scene::leidenfrost)
      o.fail("start", "a start profile applies to the leidenfrost scene only");
  }
  if (o.has("start_from")) {
    out.start_from = o.string("start_from");
    if (out.start_from.empty()) o.fail("start_from", "must name a RUN.h5 file");
    if (o.has("start"))
      o.fail("start_from",
             "a run starts from a profile (start) or from another run (start_from), not both");
  }
  if (o.has("provenance")) out.provenance = o.raw("provenance");
  o.finish();
  validate_run(p, file);
  return out;
}

RunFile read_run_file(const std::string& file) try {
  return parse_run_json(parse_json_file(file), file);
} catch (const InputError& e) {
  rethrow_for_kind(e, file, FileKind::run_json);
}

void validate_run(const core::RunParams& p, const std::string& file) {
  const auto& s = p.system;
  auto bad = [&](const std::string& key, const std::string& msg) {
    throw InputError(file + ": key " + key + ": " + msg);
  };
  if (p.scene == core::Scene::box) {
    if (s.L < 3 * s.d) bad("system.L", "the cube side must be at least 3 d (cell list)");
    const double phi = static_cast<double>(s.N) * M_PI * s.d * s.d * s.d / (6 * s.L * s.L * s.L);
    if (phi >= 0.55)
      bad("system.N", "packing fraction " + std::to_string(phi) + " must be below 0.55");
    if (s.g != 0) bad("system.g", "the box scene has no gravity: g must be 0");
    return;
  }
  if (s.g <= 0)
    bad("system.g",
        "must be in (0, inf) for the " + std::string(core::scene_name(p.scene)) + " scene");
  if (s.floor.A >= s.d)
    bad("system.floor.A",
        "value " + std::to_string(s.floor.A) + " must be below d = " + std::to_string(s.d));
  if (p.scene == core::Scene::leidenfrost) {
    if (s.l < 3 * s.d) bad("system.l", "the base side must be at least 3 d (cell list)");
    if (p.run.z_top < 4 * s.d) bad("run.z_top", "must be at least 4 d");
    // Nyquist: the time series must resolve the drive (docs/PHYSICS.md section 4).
    if (s.floor.omega > 0 && M_PI / p.run.dt_ts <= s.floor.omega)
      bad("run.dt_ts", "Nyquist frequency pi/dt_ts = " + std::to_string(M_PI / p.run.dt_ts) +
                           " must exceed omega = " + std::to_string(s.floor.omega));
  }
}

nlohmann::json to_json(const RunFile& run) {
  const auto& p = run.params;
  const auto& s = p.system;
  nlohmann::json sys = {{"d", s.d},           {"N", s.N},     {"r", s.r},
                        {"r_wall", s.r_wall}, {"t_c", s.t_c}, {"g", s.g}};
  if (p.scene == core::Scene::box) {
    sys["L"] = s.L;
  } else {
    sys["l"] = s.l;
    sys["floor"] = floor_json(s.floor);
  }
  nlohmann::json j = {{"scene", core::scene_name(p.scene)},
                      {"system", sys},
                      {"run", settings_json(p.run, true)},
                      {"provenance", run.provenance}};
  if (!run.start_profile.empty()) j["start"] = {{"profile", run.start_profile}};
  if (!run.start_from.empty()) j["start_from"] = run.start_from;
  return j;
}

namespace {

nlohmann::json derived_json(const core::ScaledSystem& s) {
  nlohmann::json j = {{"d", s.d},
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
  if (s.floor == core::FloorKind::thermal) {  // a vibrating family's derived numbers as before
    j["floor"] = core::floor_kind_name(s.floor);
    j["T_floor"] = s.T_floor;
  }
  return j;
}

}  // namespace

RunFile scaled_run_file(const core::Reference& ref, const core::ScaledSystem& s,
                        core::RunSettings settings, const std::string& study,
                        const std::string& variant) {
  RunFile run;
  auto& p = run.params;
  p.scene = core::Scene::leidenfrost;
  p.system = {s.d, s.N, s.r, s.r_wall, s.t_c, s.g, s.l, 0, {s.A, s.omega, 0.0}};
  p.system.floor.kind = s.floor;
  p.system.floor.T = s.T_floor;
  settings.z_top = ref.z_top;
  p.run = settings;
  run.provenance = {{"family", ref.family},
                    {"study", study},
                    {"variant", variant},
                    {"reference", to_json(ref)},
                    {"derived", derived_json(s)}};
  // No code version here: RUN.json must change only when the run's parameters change, or every
  // commit would rerun every simulation (simulate records its own code version in RUN.h5).
  return run;
}

std::vector<Departure> scaling_departures(const RunFile& run, const std::string& file) {
  const auto& prov = run.provenance;
  if (!prov.is_object() || !prov.contains("reference") || !prov.contains("derived")) return {};
  const auto& p = run.params;
  if (p.scene != core::Scene::leidenfrost)  // every scaled run is one
    return {{"scene", core::scene_name(p.scene), core::scene_name(core::Scene::leidenfrost)}};
  const auto ref = parse_reference(prov.at("reference"), file + " (provenance.reference)");
  const JsonObject derived(prov.at("derived"), file, "provenance.derived");
  const double d = derived.number("d", Range::positive());
  const bool fig1 = prov.contains("variant") && prov.at("variant") == kFig1Variant;
  core::ScaledSystem s;
  try {
    s = core::scale_system(ref, d, fig1 ? derived.number("l", Range::positive()) : 0);
  } catch (const core::ParameterError& e) {
    derived.fail("d", e.what());
  }
  std::vector<Departure> out;
  const auto compare = [&](const char* key, double value, double scaled) {
    if (!(std::abs(value - scaled) <= 1e-9 * std::abs(scaled))) out.push_back({key, value, scaled});
  };
  const auto& y = p.system;
  compare("system.d", y.d, s.d);
  if (y.N != s.N) out.push_back({"system.N", y.N, s.N});
  compare("system.r", y.r, s.r);
  compare("system.r_wall", y.r_wall, s.r_wall);
  compare("system.t_c", y.t_c, s.t_c);
  compare("system.g", y.g, s.g);
  compare("system.l", y.l, s.l);
  if (y.floor.kind != s.floor)
    out.push_back(
        {"system.floor.kind", core::floor_kind_name(y.floor.kind), core::floor_kind_name(s.floor)});
  compare("system.floor.A", y.floor.A, s.A);
  compare("system.floor.omega", y.floor.omega, s.omega);
  if (s.floor == core::FloorKind::thermal || y.floor.kind == core::FloorKind::thermal)
    compare("system.floor.T", y.floor.T, s.T_floor);
  compare("run.z_top", p.run.z_top, ref.z_top);
  return out;
}

nlohmann::json to_json(const std::vector<Departure>& departures) {
  auto j = nlohmann::json::object();
  for (const auto& d : departures) j[d.key] = {{"value", d.value}, {"scaled", d.scaled}};
  return j;
}

std::string diameter_tag(double d) {
  const double inv = 1 / d;
  if (d >= 1 && std::abs(d - std::round(d)) < 1e-12) return "d" + std::to_string(std::lround(d));
  if (std::abs(inv - std::round(inv)) < 1e-9) return "d1_" + std::to_string(std::lround(inv));
  std::ostringstream s;
  s << "d" << d;
  auto tag = s.str();
  for (auto& c : tag)
    if (c == '.') c = 'p';
  return tag;
}

}  // namespace io
