#include "io/fields_h5.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/initial_state.h"
#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/code_version.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/file_kind.h"
#include "io/h5_file.h"

namespace io {

namespace fs = std::filesystem;

namespace {

// Each value has two unit names: `unit` in the docs' notation for the CSV headers, and
// `h5md` in the H5MD notation of RUN.h5 (d1, m1, tau = sqrt(d1/g)) for the HDF5 unit
// attributes, the notation the Python loaders use too.
struct NamedQuantity {
  const char* name;
  const char* unit;
  const char* h5md;
  core::Quantity core::FieldTotals::*q;
};

// The totals with a value and errors, in the order of the files.
const NamedQuantity kTotals[] = {
    {"I_d", "m_1 g^(3/2) d_1^(-3/2)", "m1 tau-3", &core::FieldTotals::I_d},
    {"J_in", "m_1 g^(3/2) d_1^(-3/2)", "m1 tau-3", &core::FieldTotals::J_in},
    {"I_d_over_d", "m_1 g^(3/2) d_1^(-5/2)", "m1 d1-1 tau-3", &core::FieldTotals::I_d_over_d},
    {"T_tot", "g d_1", "d1+2 tau-2", &core::FieldTotals::T_tot},
    {"I_d_over_dT", "m_1 g^(1/2) d_1^(-7/2)", "m1 d1-3 tau-1", &core::FieldTotals::I_d_over_dT},
    {"J_minus_I", "m_1 g^(3/2) d_1^(-3/2)", "m1 tau-3", &core::FieldTotals::J_minus_I},
    {"energy_closure", "1", "1", &core::FieldTotals::energy_closure},
    {"N_recovered", "1", "1", &core::FieldTotals::N_recovered}};

// The totals by halves of the window (core::FieldHalves), units as their whole-window twins.
struct NamedHalves {
  const char* name;
  const char* unit;
  const char* h5md;
  core::HalvesTotal core::FieldHalves::*h;
};
const NamedHalves kHalves[] = {
    {"I_d", "m_1 g^(3/2) d_1^(-3/2)", "m1 tau-3", &core::FieldHalves::I_d},
    {"J_in", "m_1 g^(3/2) d_1^(-3/2)", "m1 tau-3", &core::FieldHalves::J_in},
    {"T_tot", "g d_1", "d1+2 tau-2", &core::FieldHalves::T_tot}};
struct NamedPart {
  const char* name;
  core::Quantity core::HalvesTotal::*q;
};
const NamedPart kHalfParts[] = {{"first", &core::HalvesTotal::first},
                                {"second", &core::HalvesTotal::second},
                                {"change", &core::HalvesTotal::change}};

// The frequency theory's values per split rule (core::SplitTheory), in the order of the files.
struct NamedSplitValue {
  const char* name;
  const char* unit;
  const char* h5md;
  core::Quantity core::SplitTheory::*q;
  bool always;  // finite whenever the split is found (p_gas and omega_spring may be NaN)
};
const NamedSplitValue kSplitValues[] = {
    {"z_b", "d_1", "d1", &core::SplitTheory::z_b, true},
    {"M_g", "m_1 d_1^-2", "m1 d1-2", &core::SplitTheory::M_g, true},
    {"rho_g", "m_1 d_1^-3", "m1 d1-3", &core::SplitTheory::rho_g, true},
    {"m_s", "m_1 d_1^-2", "m1 d1-2", &core::SplitTheory::m_s, true},
    {"p_gas", "m_1 g d_1^-2", "m1 d1-1 tau-2", &core::SplitTheory::p_gas, false},
    {"p_load", "m_1 g d_1^-2", "m1 d1-1 tau-2", &core::SplitTheory::p_load, true},
    {"omega_paper", "sqrt(g/d_1)", "tau-1", &core::SplitTheory::omega_paper, true},
    {"omega_spring", "sqrt(g/d_1)", "tau-1", &core::SplitTheory::omega_spring, false},
    {"omega_spring_ideal", "sqrt(g/d_1)", "tau-1", &core::SplitTheory::omega_spring_ideal, true}};
constexpr const char* kTheory = "frequency_theory";

std::string num(double x) {
  return core::number_text(x, 12);
}

// The four numbers of a Quantity under `object` as name, name_err, name_err_seeds,
// name_err_blocks.
void write_quantity(H5Writer& w, const std::string& object, const std::string& name,
                    const core::Quantity& v) {
  w.attr(object, name, v.value);
  w.attr(object, name + "_err", v.err);
  w.attr(object, name + "_err_seeds", v.err_seeds);
  w.attr(object, name + "_err_blocks", v.err_blocks);
}

std::vector<std::string> csv_comment(const core::FieldsRecord& r) {
  std::vector<std::string> comment = {
      std::string("coarsegrain ") + code_version() + ": d = " + num(r.d) +
          ", N = " + std::to_string(r.N) + ", l = " + num(r.l) + ", " +
          std::to_string(r.inputs.size()) + " seeds, dz = " + num(r.profiles.dz),
      std::string("errors: ") + r.error_rule};
  for (const auto& f : r.inputs) comment.push_back("input: " + f);
  return comment;
}

// frequency_theory.csv: one row per split rule (the rules' names in the comment).
void write_frequency_csv(const fs::path& dir, const core::FieldsRecord& r,
                         std::vector<std::string> comment) {
  const auto& f = r.frequency;
  std::string names = "rules (row = rule index):";
  for (std::size_t i = 0; i < f.splits.size(); ++i)
    names += " " + std::to_string(i) + " " + f.splits[i].rule;
  comment.push_back(names);
  comment.push_back("split rules smoothed over " + num(f.smoothing) +
                    " d_1; equation of state with e = " + num(f.restitution));
  std::vector<std::string> th = {"rule [1]",    "fraction [1]",    "found [1]",
                                 "phi_max [1]", "phi_max_err [1]", "z_max [d_1]"};
  for (const auto& q : kSplitValues) {
    th.push_back(std::string(q.name) + " [" + q.unit + "]");
    th.push_back(std::string(q.name) + "_err [" + q.unit + "]");
  }
  std::vector<std::vector<double>> tc(th.size());
  for (std::size_t i = 0; i < f.splits.size(); ++i) {
    const auto& sp = f.splits[i];
    std::vector<double> row = {static_cast<double>(i), sp.fraction,   static_cast<double>(sp.found),
                               f.phi_max.value,        f.phi_max.err, f.z_max.value};
    for (const auto& q : kSplitValues) {
      row.push_back((sp.*q.q).value);
      row.push_back((sp.*q.q).err);
    }
    for (std::size_t c = 0; c < row.size(); ++c) tc[c].push_back(row[c]);
  }
  write_csv((dir / "frequency_theory.csv").string(), th, tc, comment);
}

void write_fields_csvs(const fs::path& dir, const core::FieldsRecord& r) {
  const auto comment = csv_comment(r);
  const auto& p = r.profiles;
  const auto& h = r.hydrostatic;
  const auto& t = r.totals;
  write_csv((dir / "profiles.csv").string(),
            {"z [d_1]", "phi [1]", "phi_err [1]", "T [g d_1]", "T_err [g d_1]", "u_z [sqrt(g d_1)]",
             "u_z_err [sqrt(g d_1)]"},
            {p.z, p.phi.value, p.phi.err, p.T.value, p.T.err, p.u_z.value, p.u_z.err}, comment);
  std::vector<double> applies(h.applies.begin(), h.applies.end());
  const std::string flux = " [m_1 g d_1^-2]";
  write_csv((dir / "hydrostatic.csv").string(),
            {"z_edge [d_1]", "kinetic" + flux, "collisional" + flux, "weight" + flux,
             "residual" + flux, "residual_err" + flux, "applies [1]"},
            {h.z_edge, h.kinetic, h.collisional, h.weight, h.residual, h.residual_err, applies},
            comment);
  std::vector<std::string> th;
  std::vector<std::vector<double>> tc;
  for (const auto& q : kTotals) {
    th.push_back(std::string(q.name) + " [" + q.unit + "]");
    tc.push_back({(t.*q.q).value});
    th.push_back(std::string(q.name) + "_err [" + q.unit + "]");
    tc.push_back({(t.*q.q).err});
  }
  th.insert(th.end(), {"N [1]", "N_above_top [1]", "N_rel_error [1]", "hydrostatic_max_pull [1]",
                       "hydrostatic_max_rel [1]"});
  tc.insert(tc.end(), {{t.N}, {t.N_above_top}, {t.N_rel_error}, {h.max_pull}, {h.max_rel}});
  for (const auto& x : kHalves) {
    const core::HalvesTotal& v = r.halves.*x.h;
    for (const auto& part : kHalfParts) {
      const std::string n = std::string(x.name) + "_" + part.name;
      th.push_back(n + " [" + x.unit + "]");
      tc.push_back({(v.*part.q).value});
      th.push_back(n + "_err [" + x.unit + "]");
      tc.push_back({(v.*part.q).err});
    }
    th.push_back(std::string(x.name) + "_change_dof [1]");
    tc.push_back({v.change_dof});
  }
  write_csv((dir / "totals.csv").string(), th, tc, comment);
  write_frequency_csv(dir, r, comment);
}

void write_root(H5Writer& w, const core::FieldsRecord& r) {
  w.attr("/", "creator", "granular-leidenfrost coarsegrain");
  w.attr("/", "code_version", code_version());
  w.attr("/", "inputs", r.inputs);
  w.attr("/", "seeds", r.seeds);
  w.attr("/", "d", r.d);
  w.attr("/", "N", r.N);
  w.attr("/", "l", r.l);
  w.attr("/", "mass", r.mass);
  w.attr("/", "g", r.g);
  w.attr("/", "r", r.r);
  w.attr("/", "r_wall", r.r_wall);
  w.attr("/", "A", r.A);
  w.attr("/", "omega", r.omega);
  w.attr("/", "runs", static_cast<std::int64_t>(r.inputs.size()));
  w.attr("/", "blocks", static_cast<std::int64_t>(r.totals.blocks));
  w.attr("/", "t_meas_total", r.totals.t_meas);
  w.attr("/", "dz", r.profiles.dz);
  w.attr("/", "dz_run", r.dz_run);
  w.attr("/", "merge", static_cast<std::int64_t>(r.profiles.merge));
  w.attr("/", "z_lo", r.profiles.z_lo);
  w.attr("/", "error_rule", r.error_rule);
}

void write_profiles_and_checks(H5Writer& w, const core::FieldsRecord& r) {
  const auto& p = r.profiles;
  const auto& h = r.hydrostatic;
  w.write("profiles/z", p.z);
  for (const auto& [name, c] : {std::pair<std::string, const core::ProfileColumn*>{"phi", &p.phi},
                                {"T", &p.T},
                                {"u_z", &p.u_z}}) {
    w.write("profiles/" + name, c->value);
    w.write("profiles/" + name + "_err", c->err);
    w.write("profiles/" + name + "_err_seeds", c->err_seeds);
    w.write("profiles/" + name + "_err_blocks", c->err_blocks);
  }
  w.write("hydrostatic/z_edge", h.z_edge);
  w.write("hydrostatic/kinetic", h.kinetic);
  w.write("hydrostatic/collisional", h.collisional);
  w.write("hydrostatic/weight", h.weight);
  w.write("hydrostatic/residual", h.residual);
  w.write("hydrostatic/residual_err", h.residual_err);
  w.write("hydrostatic/applies", h.applies);
  w.attr("hydrostatic", "n_checked", static_cast<std::int64_t>(h.n_checked));
  w.attr("hydrostatic", "max_pull", h.max_pull);
  w.attr("hydrostatic", "max_rel", h.max_rel);
  for (const auto& q : kTotals) {
    const std::string n = q.name;
    const core::Quantity& v = r.totals.*q.q;
    w.attr("totals", n, v.value);
    w.attr("totals", n + "_err", v.err);
    w.attr("totals", n + "_err_seeds", v.err_seeds);
    w.attr("totals", n + "_err_blocks", v.err_blocks);
    w.attr("totals", n + "_unit", q.h5md);
  }
  w.attr("totals", "N", r.totals.N);
  w.attr("totals", "N_above_top", r.totals.N_above_top);
  w.attr("totals", "N_rel_error", r.totals.N_rel_error);
}

void write_halves(H5Writer& w, const core::FieldHalves& halves) {
  for (const auto& x : kHalves) {
    const core::HalvesTotal& v = halves.*x.h;
    for (const auto& part : kHalfParts) {
      const std::string n = std::string(x.name) + "_" + part.name;
      write_quantity(w, "totals", n, v.*part.q);
      w.attr("totals", n + "_unit", x.h5md);
    }
    w.attr("totals", std::string(x.name) + "_change_dof", v.change_dof);
  }
}

void write_frequency(H5Writer& w, const core::FrequencyTheory& f) {
  std::vector<std::string> rules;
  std::vector<double> fraction;
  std::vector<std::int64_t> found;
  for (const auto& sp : f.splits) {
    rules.push_back(sp.rule);
    fraction.push_back(sp.fraction);
    found.push_back(sp.found);
  }
  w.attr(kTheory, "rules", rules);
  w.attr(kTheory, "smoothing", f.smoothing);
  w.attr(kTheory, "restitution", f.restitution);
  write_quantity(w, kTheory, "phi_max", f.phi_max);
  write_quantity(w, kTheory, "z_max", f.z_max);
  const std::string g = std::string(kTheory) + "/";
  w.write(g + "fraction", fraction);
  w.write(g + "found", found);
  for (const auto& q : kSplitValues) {
    const std::string n = g + q.name;
    std::vector<double> cols[4];
    for (const auto& sp : f.splits) {
      const core::Quantity& v = sp.*q.q;
      cols[0].push_back(v.value);
      cols[1].push_back(v.err);
      cols[2].push_back(v.err_seeds);
      cols[3].push_back(v.err_blocks);
    }
    w.write(n, cols[0]);
    w.write(n + "_err", cols[1]);
    w.write(n + "_err_seeds", cols[2]);
    w.write(n + "_err_blocks", cols[3]);
    w.attr(n, "unit", q.h5md);
  }
}

// ---- reading

[[noreturn]] void bad_value(const H5Reader& h, const std::string& dataset, std::size_t k, double v,
                            const std::string& allowed) {
  const std::string name = dataset.substr(dataset.rfind('/') + 1);
  throw InputError(h.path() + ": dataset " + dataset + ": value " + num(v) + " at index " +
                   std::to_string(k) + ": need " + name + " in " + allowed);
}

// A profile column of K values, each finite and >= 0 (phi also <= kMaxSlabPhi); an absent error
// column reads as zeros.
std::vector<double> column(const H5Reader& h, const std::string& dataset, std::size_t K,
                           bool optional, double max = INFINITY) {
  if (optional && !h.exists(dataset)) return std::vector<double>(K, 0.0);
  auto v = h.doubles(dataset);
  if (v.size() != K)
    throw InputError(h.path() + ": dataset " + dataset + ": " + std::to_string(v.size()) +
                     " values, profiles/z has " + std::to_string(K));
  const std::string allowed =
      std::isinf(max) ? "[0, inf)" : "[0, " + core::number_text(max, 4) + "] (one hexagonal layer)";
  for (std::size_t k = 0; k < K; ++k)
    if (!(v[k] >= 0 && v[k] <= max)) bad_value(h, dataset, k, v[k], allowed);
  return v;
}

std::vector<double> z_grid(const H5Reader& h) {
  const auto z = h.doubles("profiles/z");
  if (z.size() < 2)
    throw InputError(h.path() + ": dataset profiles/z: " + std::to_string(z.size()) +
                     " slabs; needs at least 2");
  const double dz = z[1] - z[0];
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (!std::isfinite(z[k]) || (k > 0 && !(z[k] > z[k - 1])))
      throw InputError(h.path() + ": dataset profiles/z: must be finite and increasing (index " +
                       std::to_string(k) + ")");
    if (k > 0 && !(std::abs(z[k] - z[k - 1] - dz) <= 1e-9 * std::max(1.0, std::abs(z[k]))))
      throw InputError(h.path() + ": dataset profiles/z: must be evenly spaced (index " +
                       std::to_string(k) + ")");
  }
  return z;
}

// T = (1/3)(<v^2> - |<v>|^2) of older files can be a few ulps below 0 in a slab of one
// sample: such round-off (>= -1e-9 max T) reads as 0, anything more negative is bad input.
std::vector<double> temperature(const H5Reader& h, std::size_t K) {
  auto T = h.doubles("profiles/T");
  if (T.size() != K)
    throw InputError(h.path() + ": dataset profiles/T: " + std::to_string(T.size()) +
                     " values, profiles/z has " + std::to_string(K));
  const double T_max = *std::max_element(T.begin(), T.end());
  for (std::size_t k = 0; k < K; ++k) {
    if (T[k] < 0 && T[k] >= -1e-9 * T_max) T[k] = 0;
    if (!(T[k] >= 0) || !std::isfinite(T[k])) bad_value(h, "profiles/T", k, T[k], "[0, inf)");
  }
  return T;
}

void read_profiles(const H5Reader& h, core::FieldProfiles& p) {
  p.z = z_grid(h);
  const std::size_t K = p.z.size();
  p.n_slabs = static_cast<int>(K);
  p.dz = p.z[1] - p.z[0];
  p.z_lo = p.z[0] - p.dz / 2;
  p.phi.value = column(h, "profiles/phi", K, false, core::kMaxSlabPhi);
  p.T.value = temperature(h, K);
  p.phi.err = column(h, "profiles/phi_err", K, true);
  p.T.err = column(h, "profiles/T_err", K, true);
}

double root_attr(const H5Reader& h, const char* name) {
  if (!h.has_attr("/", name))
    throw InputError(h.path() + ": root attribute " + name + " is missing");
  const double v = h.attr_double("/", name);
  if (!std::isfinite(v))
    throw InputError(h.path() + ": root attribute " + name + " = " + num(v) +
                     ": must be a finite number");
  return v;
}

void read_system(const H5Reader& h, core::FieldsRecord& r) {
  r.d = root_attr(h, "d");
  r.l = root_attr(h, "l");
  if (!h.has_attr("/", "N")) throw InputError(h.path() + ": root attribute N is missing");
  r.N = h.attr_int("/", "N");
  if (!(r.d > 0) || !(r.l > 0) || r.N < 1)
    throw InputError(h.path() + ": root attributes d = " + num(r.d) + ", l = " + num(r.l) +
                     ", N = " + std::to_string(r.N) + ": must be positive");
  for (const auto& [name, v] : {std::pair<const char*, double*>{"mass", &r.mass},
                                {"g", &r.g},
                                {"r", &r.r},
                                {"r_wall", &r.r_wall},
                                {"A", &r.A},
                                {"omega", &r.omega}})
    *v = root_attr(h, name);
  if (h.exists("totals") && h.has_attr("totals", "J_in")) {
    r.totals.J_in.value = h.attr_double("totals", "J_in");
    if (h.has_attr("totals", "J_in_err")) r.totals.J_in.err = h.attr_double("totals", "J_in_err");
  }
}

void read_totals(const H5Reader& h, core::FieldsRecord& r) {
  for (const auto& q : kTotals) {
    core::Quantity& v = r.totals.*q.q;
    const std::string n = q.name;
    v.value = h.attr_double("totals", n);
    v.err = h.attr_double("totals", n + "_err");
    // Which of the two errors v.err is (seeds or blocks) sets its degrees of freedom.
    v.err_seeds = h.attr_double("totals", n + "_err_seeds");
    v.err_blocks = h.attr_double("totals", n + "_err_blocks");
    if (!std::isfinite(v.value) || !std::isfinite(v.err) || v.err < 0)
      throw InputError(h.path() + ": attribute totals/" + n + " = " + num(v.value) + " +- " +
                       num(v.err) + ": must be finite with a standard error >= 0");
  }
  r.totals.N = h.attr_double("totals", "N");
  r.totals.N_above_top = h.attr_double("totals", "N_above_top");
  r.totals.N_rel_error = h.attr_double("totals", "N_rel_error");
  r.code_version = h.attr_string("/", "code_version");
  r.inputs = h.attr_strings("/", "inputs");
  // The seeds and blocks behind the errors: their degrees of freedom (seeds - 1, blocks - 1).
  r.seeds = h.attr_strings("/", "seeds");
  r.totals.runs = static_cast<int>(h.attr_int("/", "runs"));
  r.totals.blocks = static_cast<int>(h.attr_int("/", "blocks"));
  r.totals.t_meas = h.attr_double("/", "t_meas_total");
}

// A Quantity written by write_quantity: value and errors each NaN or finite, errors >= 0 (NaN:
// undefined, e.g. a split not found); finite_value: the value must be finite.
core::Quantity read_quantity(const H5Reader& h, const std::string& object, const std::string& name,
                             bool finite_value) {
  core::Quantity v;
  v.value = h.attr_double(object, name);
  v.err = h.attr_double(object, name + "_err");
  v.err_seeds = h.attr_double(object, name + "_err_seeds");
  v.err_blocks = h.attr_double(object, name + "_err_blocks");
  const bool ok_value = finite_value ? std::isfinite(v.value) : !std::isinf(v.value);
  for (const double e : {v.err, v.err_seeds, v.err_blocks})
    if (!ok_value || std::isinf(e) || e < 0)
      throw InputError(h.path() + ": attribute " + object + "/" + name + " = " + num(v.value) +
                       " +- " + num(e) + ": need a " + (finite_value ? "finite" : "finite or NaN") +
                       " value with standard errors >= 0 (or NaN)");
  return v;
}

// The halves (FIELDS.h5 of an older code has none: halves.present stays false). NaN: a half
// without data (a window too short to halve).
void read_halves(const H5Reader& h, core::FieldHalves& halves) {
  if (!h.has_attr("totals", "I_d_change")) return;
  for (const auto& x : kHalves) {
    core::HalvesTotal& v = halves.*x.h;
    for (const auto& part : kHalfParts)
      v.*part.q = read_quantity(h, "totals", std::string(x.name) + "_" + part.name, false);
    const std::string dof = std::string(x.name) + "_change_dof";
    v.change_dof = h.attr_double("totals", dof);
    if (!(v.change_dof >= 0) || !std::isfinite(v.change_dof))
      throw InputError(h.path() + ": attribute totals/" + dof + " = " + num(v.change_dof) +
                       ": must be a finite number >= 0");
  }
  halves.present = true;
}

// One dataset of the theory group: a value per rule, each finite or (allow_nan) NaN.
std::vector<double> theory_column(const H5Reader& h, const std::string& dataset, std::size_t n,
                                  bool allow_nan) {
  const auto v = h.doubles(dataset);
  if (v.size() != n)
    throw InputError(h.path() + ": dataset " + dataset + ": " + std::to_string(v.size()) +
                     " values, attribute " + kTheory + "/rules has " + std::to_string(n));
  for (std::size_t k = 0; k < n; ++k)
    if (std::isinf(v[k]) || (!allow_nan && std::isnan(v[k])))
      throw InputError(h.path() + ": dataset " + dataset + ": value " + num(v[k]) + " at index " +
                       std::to_string(k) + ": must be finite" + (allow_nan ? " or NaN" : ""));
  return v;
}

// The frequency theory (FIELDS.h5 of an older code has none: frequency.present stays false).
// A found split has finite z_b, M_g, rho_g, m_s, p_load, omega_paper, omega_spring_ideal; an error
// is NaN or >= 0.
void read_frequency(const H5Reader& h, core::FrequencyTheory& f) {
  if (!h.exists(kTheory)) return;
  const auto rules = h.attr_strings(kTheory, "rules");
  const std::size_t n = rules.size();
  const std::string g = std::string(kTheory) + "/";
  f.smoothing = h.attr_double(kTheory, "smoothing");
  f.restitution = h.attr_double(kTheory, "restitution");
  f.phi_max = read_quantity(h, kTheory, "phi_max", true);
  f.z_max = read_quantity(h, kTheory, "z_max", true);
  const auto fraction = theory_column(h, g + "fraction", n, false);
  const auto found = h.int64s(g + "found");
  if (found.size() != n)
    throw InputError(h.path() + ": dataset " + g + "found: " + std::to_string(found.size()) +
                     " values, attribute " + kTheory + "/rules has " + std::to_string(n));
  f.splits.assign(n, {});
  for (std::size_t k = 0; k < n; ++k) {
    if (found[k] != 0 && found[k] != 1)
      throw InputError(h.path() + ": dataset " + g + "found: value " + std::to_string(found[k]) +
                       " at index " + std::to_string(k) + ": must be 0 or 1");
    f.splits[k].rule = rules[k];
    f.splits[k].fraction = fraction[k];
    f.splits[k].found = static_cast<int>(found[k]);
  }
  for (const auto& q : kSplitValues) {
    const std::string d = g + q.name;
    const auto value = theory_column(h, d, n, true);
    const auto err = theory_column(h, d + "_err", n, true);
    const auto es = theory_column(h, d + "_err_seeds", n, true);
    const auto eb = theory_column(h, d + "_err_blocks", n, true);
    for (std::size_t k = 0; k < n; ++k) {
      if (f.splits[k].found == 1 && q.always && std::isnan(value[k]))
        throw InputError(h.path() + ": dataset " + d + ": NaN at index " + std::to_string(k) +
                         " of a found split (" + rules[k] + ")");
      for (const double e : {err[k], es[k], eb[k]})
        if (e < 0)
          throw InputError(h.path() + ": dataset " + d + "_err*: value " + num(e) + " at index " +
                           std::to_string(k) + ": must be >= 0 or NaN");
      f.splits[k].*q.q = {value[k], err[k], es[k], eb[k]};
    }
  }
  f.present = true;
}

}  // namespace

void write_fields_h5(const std::string& path, const core::FieldsRecord& r) {
  const fs::path csv_dir = csv_folder_beside(path, "fields", "profiles.csv");
  H5Writer w(path);  // committed after the CSVs
  write_root(w, r);
  write_profiles_and_checks(w, r);
  if (r.halves.present) write_halves(w, r.halves);
  if (r.frequency.present) write_frequency(w, r.frequency);
  write_fields_csvs(csv_dir, r);
  w.commit();
}

core::FieldsRecord read_fields_h5(const std::string& path, FieldsParts parts) try {
  const H5Reader h(path);
  core::FieldsRecord r;
  if (parts != FieldsParts::profiles) read_system(h, r);
  read_profiles(h, r.profiles);
  if (parts == FieldsParts::all) {
    read_totals(h, r);
    read_halves(h, r.halves);
    read_frequency(h, r.frequency);
  }
  return r;
} catch (const InputError& e) {
  rethrow_for_kind(e, path, FileKind::fields_h5);  // another stage's file says what it is
}

}  // namespace io
