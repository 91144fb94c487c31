// coarsegrain: profiles, totals and checks of one S_d from the RUN.h5 files of its seeds
// (docs/PHYSICS.md sections 4 and 8).
//   coarsegrain --out DIR/FIELDS.h5 [--dz X] RUN.h5 [RUN.h5 ...]
// --dz: output slab height, a multiple of the runs' dz whose merged slabs tile the column
// (default: the runs' dz). The reductions and the error rule are in analysis/fields.h; FIELDS.h5
// and the CSVs beside it in DIR/fields/ (profiles.csv, hydrostatic.csv, totals.csv,
// frequency_theory.csv) are written by io/fields_h5.h and described in docs/FORMATS.md. FIELDS.h5
// also carries the system's restitutions and floor drive (from the runs' RUN.json), which the
// continuum stage needs. Bad input (a missing, truncated or corrupt RUN.h5, another scene, runs of
// different S_d, a dz that does not tile the column) exits 2 with a message naming the file;
// nothing is written.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "analysis/fields.h"
#include "core/number_text.h"
#include "io/errors.h"
#include "io/fields_h5.h"
#include "io/run_h5.h"
#include "io/stage_main.h"

namespace fs = std::filesystem;

namespace {

const char* kErrorRule =
    "err = max(err_seeds, err_blocks): err_seeds is the standard error of the per-seed estimates "
    "(0 for one seed); err_blocks is a blocked jackknife of the pooled estimator over the profile "
    "blocks of all seeds (64 chunks of each measurement window for I_d and J_in), bins of 1, 2, "
    "4, ... blocks while >= 8 bins remain, the largest level kept";

// Reads and checks every input; throws InputError naming the file.
std::vector<core::RunRecord> read_inputs(const std::vector<std::string>& files) {
  std::vector<core::RunRecord> runs;
  std::map<std::uint64_t, std::string> seeds;
  for (const auto& f : files) {
    auto r = io::read_run_h5_series(f);  // everything but the snapshots
    if (auto m = analysis::check_run(r); !m.empty()) throw io::InputError(f + ": " + m);
    if (!runs.empty()) {
      if (auto m = analysis::check_same_system(runs[0], r); !m.empty())
        throw io::InputError(f + ": " + m + " in " + files[0] +
                             " (all inputs must be seeds of one S_d)");
    }
    if (auto it = seeds.find(r.seed); it != seeds.end())
      throw io::InputError(f + ": seed " + std::to_string(r.seed) + " is also the seed of " +
                           it->second + " (the inputs must be independent seeds)");
    seeds[r.seed] = f;
    std::cerr << "coarsegrain: " << f << ": seed " << r.seed << ", " << r.profiles.n_blocks()
              << " profile blocks of " << r.profiles.n_slabs << " slabs\n";
    runs.push_back(std::move(r));
  }
  return runs;
}

// Run slabs per output slab for --dz (given: whether --dz was passed); the tiling of the column
// is analysis::check_merge's rule.
int merge_factor(const core::RunRecord& r, const std::string& file, double dz, bool given) {
  const auto& p = r.profiles;
  if (!given) return 1;
  const std::string opt = "--dz " + core::number_text(dz, 12);
  if (!(dz > 0) || !std::isfinite(dz))
    throw io::InputError(opt + ": must be > 0, a multiple of the run slab height dz = " +
                         core::number_text(p.dz, 12) + " of " + file);
  const double m = std::round(dz / p.dz);
  if (m < 1 || std::abs(m * p.dz - dz) > 1e-9 * dz)
    throw io::InputError(opt + ": not a multiple of the run slab height dz = " +
                         core::number_text(p.dz, 12) + " of " + file);
  const int merge = static_cast<int>(std::min(m, 1e9));  // beyond any column: check_merge says so
  if (auto msg = analysis::check_merge(p, merge); !msg.empty())
    throw io::InputError(opt + ": " + msg + " (" + file + ")");
  return merge;
}

// The particles' restitution r of the runs' RUN.json (the frequency theory's equation of state);
// InputError when the seeds disagree.
double restitution(const std::vector<core::RunRecord>& runs,
                   const std::vector<std::string>& inputs) {
  const double r = io::run_file_of(runs[0], inputs[0]).params.system.r;
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (const double ri = io::run_file_of(runs[i], inputs[i]).params.system.r; ri != r)
      throw io::InputError(inputs[i] + ": system.r = " + core::number_text(ri, 17) +
                           " differs from " + core::number_text(r, 17) + " in " + inputs[0] +
                           " (all inputs must be seeds of one S_d)");
  return r;
}

// The FIELDS.h5 record: the reduction with the system of the runs (seeds of one S_d).
core::FieldsRecord fields_record(const std::vector<core::RunRecord>& runs,
                                 const std::vector<std::string>& inputs,
                                 analysis::FieldsResult res) {
  const auto& r0 = runs[0];
  const auto system = io::run_file_of(r0, inputs[0]).params.system;
  core::FieldsRecord f;
  f.error_rule = kErrorRule;
  f.inputs = inputs;
  for (const auto& r : runs) f.seeds.push_back(std::to_string(r.seed));
  f.d = r0.d;
  f.N = r0.N;
  f.l = r0.l;
  f.mass = r0.mass;
  f.g = r0.g;
  f.r = system.r;
  f.r_wall = system.r_wall;
  f.A = system.floor.A;
  f.omega = system.floor.omega;
  f.dz_run = r0.profiles.dz;
  f.profiles = std::move(res.profiles);
  f.hydrostatic = std::move(res.hydrostatic);
  f.totals = res.totals;
  f.halves = res.halves;
  f.frequency = std::move(res.frequency);
  return f;
}

// The stdout summary: the totals with their errors, the checks, the changes between the
// window's halves and the frequency theory's two estimates per split rule.
nlohmann::json summary(const core::FieldsRecord& f, const std::string& out) {
  const auto& t = f.totals;
  const auto& h = f.hydrostatic;
  nlohmann::json s = {{"out", out}, {"runs", f.inputs.size()}, {"d", f.d},
                      {"N", f.N},   {"dz", f.profiles.dz},     {"n_slabs", f.profiles.n_slabs}};
  for (const auto& [name, q] : {std::pair<const char*, const core::Quantity*>{"I_d", &t.I_d},
                                {"J_in", &t.J_in},
                                {"I_d_over_d", &t.I_d_over_d},
                                {"T_tot", &t.T_tot},
                                {"I_d_over_dT", &t.I_d_over_dT},
                                {"J_minus_I", &t.J_minus_I},
                                {"energy_closure", &t.energy_closure},
                                {"N_recovered", &t.N_recovered}}) {
    s[name] = q->value;
    s[std::string(name) + "_err"] = q->err;
  }
  s["N_above_top"] = t.N_above_top;
  s["N_rel_error"] = t.N_rel_error;
  s["hydrostatic_n_checked"] = h.n_checked;
  s["hydrostatic_max_pull"] = h.max_pull;
  s["hydrostatic_max_rel"] = h.max_rel;
  for (const auto& [name, x] :
       {std::pair<const char*, const core::HalvesTotal*>{"I_d", &f.halves.I_d},
        {"J_in", &f.halves.J_in},
        {"T_tot", &f.halves.T_tot}}) {
    s[std::string(name) + "_change"] = x->change.value;
    s[std::string(name) + "_change_err"] = x->change.err;
  }
  for (const auto& sp : f.frequency.splits) {  // NaN (a split not found) prints as null
    s["omega_paper_" + sp.rule] = sp.omega_paper.value;
    s["omega_spring_" + sp.rule] = sp.omega_spring.value;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coarsegrain: profiles phi(z), T*(z), u_z(z), totals and checks of one S_d"};
  std::string out;
  double dz = 0;
  std::vector<std::string> inputs;
  app.add_option("--out", out, "FIELDS.h5 to write (CSVs go to its folder's fields/)")->required();
  app.add_option("--dz", dz,
                 "output slab height: a multiple of the runs' dz (default: the runs' dz)");
  app.add_option("runs", inputs, "RUN.h5 files: the seeds of one S_d")->required();
  return io::parse_and_run("coarsegrain", app, argc, argv, [&] {
    const auto runs = read_inputs(inputs);
    const int merge = merge_factor(runs[0], inputs[0], dz, app.count("--dz") > 0);
    io::require_not_an_input(out, inputs);
    const double r_pair = restitution(runs, inputs);
    std::vector<const core::RunRecord*> ptrs;
    for (const auto& r : runs) ptrs.push_back(&r);
    analysis::FieldsResult res;
    try {
      res = analysis::reduce_fields(ptrs, merge, r_pair);
    } catch (const std::invalid_argument& e) {
      throw io::RunError(std::string("reduce_fields: ") + e.what());
    }
    const auto rec = fields_record(runs, inputs, std::move(res));
    io::write_fields_h5(out, rec);
    std::cerr << "coarsegrain: wrote " << out << " and "
              << (fs::path(out).parent_path() / "fields").string() << "/*.csv\n";
    std::cout << summary(rec, out).dump() << "\n";
    return 0;
  });
}
