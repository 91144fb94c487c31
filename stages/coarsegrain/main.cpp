// coarsegrain: profiles, totals and checks of one S_d from the RUN.h5 files of its seeds
// (docs/PHYSICS.md sections 4 and 8).
//   coarsegrain --out DIR/FIELDS.h5 [--dz X] RUN.h5 [RUN.h5 ...]
// --dz: output slab height, a multiple of the runs' dz whose merged slabs tile the column
// (default: the runs' dz). The reductions and the error rule are in analysis/fields.h.
//
// FIELDS.h5 (units of docs/PHYSICS.md section 1; every error is err = max(err_seeds, err_blocks)):
//   /                 attributes creator = "granular-leidenfrost coarsegrain", code_version,
//                     inputs [R] (the RUN.h5 paths), seeds [R] (as text), d, N, l, mass, g,
//                     runs, blocks, t_meas_total (measured time summed over seeds), dz (output
//                     slab height), dz_run, merge (run slabs per slab), z_lo, error_rule (text)
//   /profiles/        z [K] slab centres; phi, T, u_z [K] with <name>_err, <name>_err_seeds,
//                     <name>_err_blocks [K]: <phi(z)>_t, <T*(z)>_t (V_i-weighted, docs/PHYSICS.md
//                     section 4), <u_z(z)>_t on slabs [z_lo + k dz, z_lo + (k+1) dz);
//                     T = u_z = 0 where phi = 0
//   /hydrostatic/     z_edge, kinetic, collisional, weight, residual, residual_err, applies [E]:
//                     time-averaged vertical momentum flux per unit area across each slab edge
//                     (kinetic + collisional) against the weight per unit area of the material
//                     above it; attributes n_checked, max_pull, max_rel (see analysis/fields.h)
//   /totals           attributes <q>, <q>_err, <q>_err_seeds, <q>_err_blocks for q in I_d, J_in,
//                     I_d_over_d, T_tot, I_d_over_dT, J_minus_I, energy_closure, N_recovered;
//                     and N, N_above_top, N_rel_error = |N_recovered + N_above_top - N| / N
// CSVs beside it, in DIR/fields/: profiles.csv (z, phi, phi_err, T, T_err, u_z, u_z_err),
// hydrostatic.csv (the /hydrostatic columns), totals.csv (one row: every total and its error).
// Bad input (a missing, truncated or corrupt RUN.h5, another scene, runs of different S_d, a dz
// that does not tile the column) exits 2 with a message naming the file; nothing is written.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "analysis/fields.h"
#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/code_version.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/h5_file.h"
#include "io/run_h5.h"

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
    if (!fs::exists(f)) throw io::InputError(f + ": no such file");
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

int merge_factor(const core::RunRecord& r, const std::string& file, double dz) {
  const auto& p = r.profiles;
  if (dz == 0) return 1;
  if (!(dz > 0) || !std::isfinite(dz))
    throw io::InputError("--dz " + core::number_text(dz, 12) +
                         ": must be a positive multiple of dz = " + core::number_text(p.dz, 12) +
                         " of " + file);
  const double m = std::round(dz / p.dz);
  if (m < 1 || std::abs(m * p.dz - dz) > 1e-9 * dz)
    throw io::InputError("--dz " + core::number_text(dz, 12) +
                         ": not a multiple of the run slab height dz = " +
                         core::number_text(p.dz, 12) + " of " + file);
  if (m > p.n_slabs)
    throw io::InputError("--dz " + core::number_text(dz, 12) + ": higher than the column of " +
                         file + " (" + std::to_string(p.n_slabs) + " slabs of " +
                         core::number_text(p.dz, 12) + ")");
  const int merge = static_cast<int>(m);
  if (auto msg = analysis::check_merge(p, merge); !msg.empty())
    throw io::InputError("--dz " + core::number_text(dz, 12) + ": " + msg + " (" + file + ")");
  return merge;
}

struct NamedQuantity {
  const char* name;
  const analysis::Quantity* q;
  const char* unit;
};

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return io::run_stage("coarsegrain", [&] {
    if (app.count("--dz") && !(dz > 0))
      throw io::InputError("--dz " + core::number_text(dz, 12) + ": must be > 0");
    const auto runs = read_inputs(inputs);
    const int merge = merge_factor(runs[0], inputs[0], dz);
    const fs::path out_path(out);
    for (const auto& f : inputs)
      if (fs::weakly_canonical(f) == fs::weakly_canonical(out_path))
        throw io::InputError("--out " + out + ": is also an input");
    io::require_writable_parent(out_path);
    const fs::path csv_dir = out_path.parent_path() / "fields";
    io::require_writable_parent(csv_dir / "profiles.csv");

    std::vector<const core::RunRecord*> ptrs;
    for (const auto& r : runs) ptrs.push_back(&r);
    analysis::FieldsResult res;
    try {
      res = analysis::reduce_fields(ptrs, merge);
    } catch (const std::invalid_argument& e) {
      throw io::RunError(std::string("reduce_fields: ") + e.what());
    }
    const auto& r0 = runs[0];
    const auto& p = res.profiles;
    const auto& h = res.hydrostatic;
    const auto& t = res.totals;
    const std::vector<NamedQuantity> totals = {
        {"I_d", &t.I_d, "m_1 g^(3/2) d_1^(-1/2)"},
        {"J_in", &t.J_in, "m_1 g^(3/2) d_1^(-1/2)"},
        {"I_d_over_d", &t.I_d_over_d, "m_1 g^(3/2) d_1^(-3/2)"},
        {"T_tot", &t.T_tot, "g d_1"},
        {"I_d_over_dT", &t.I_d_over_dT, "m_1 g^(1/2) d_1^(-5/2)"},
        {"J_minus_I", &t.J_minus_I, "m_1 g^(3/2) d_1^(-1/2)"},
        {"energy_closure", &t.energy_closure, "1"},
        {"N_recovered", &t.N_recovered, "1"}};

    std::vector<std::string> seeds;
    for (const auto& r : runs) seeds.push_back(std::to_string(r.seed));
    std::vector<std::string> comment = {
        std::string("coarsegrain ") + io::code_version() + ": d = " + core::number_text(r0.d, 12) +
            ", N = " + std::to_string(r0.N) + ", l = " + core::number_text(r0.l, 12) + ", " +
            std::to_string(runs.size()) + " seeds, dz = " + core::number_text(p.dz, 12),
        std::string("errors: ") + kErrorRule};
    for (const auto& f : inputs) comment.push_back("input: " + f);

    // ---- HDF5 (committed last, after the CSVs)
    io::H5Writer w(out);
    w.attr("/", "creator", "granular-leidenfrost coarsegrain");
    w.attr("/", "code_version", io::code_version());
    w.attr("/", "inputs", inputs);
    w.attr("/", "seeds", seeds);
    w.attr("/", "d", r0.d);
    w.attr("/", "N", static_cast<std::int64_t>(r0.N));
    w.attr("/", "l", r0.l);
    w.attr("/", "mass", r0.mass);
    w.attr("/", "g", r0.g);
    w.attr("/", "runs", static_cast<std::int64_t>(runs.size()));
    w.attr("/", "blocks", static_cast<std::int64_t>(t.blocks));
    w.attr("/", "t_meas_total", t.t_meas);
    w.attr("/", "dz", p.dz);
    w.attr("/", "dz_run", r0.profiles.dz);
    w.attr("/", "merge", static_cast<std::int64_t>(p.merge));
    w.attr("/", "z_lo", p.z_lo);
    w.attr("/", "error_rule", kErrorRule);
    w.write("profiles/z", p.z);
    for (const auto& [name, c] :
         {std::pair<std::string, const analysis::ProfileColumn*>{"phi", &p.phi},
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
    for (const auto& q : totals) {
      const std::string n = q.name;
      w.attr("totals", n, q.q->value);
      w.attr("totals", n + "_err", q.q->err);
      w.attr("totals", n + "_err_seeds", q.q->err_seeds);
      w.attr("totals", n + "_err_blocks", q.q->err_blocks);
      w.attr("totals", n + "_unit", q.unit);
    }
    w.attr("totals", "N", t.N);
    w.attr("totals", "N_above_top", t.N_above_top);
    w.attr("totals", "N_rel_error", t.N_rel_error);

    // ---- CSVs
    io::write_csv((csv_dir / "profiles.csv").string(),
                  {"z [d_1]", "phi [1]", "phi_err [1]", "T [g d_1]", "T_err [g d_1]",
                   "u_z [sqrt(g d_1)]", "u_z_err [sqrt(g d_1)]"},
                  {p.z, p.phi.value, p.phi.err, p.T.value, p.T.err, p.u_z.value, p.u_z.err},
                  comment);
    std::vector<double> applies(h.applies.begin(), h.applies.end());
    const std::string flux = " [m_1 g d_1^-2]";
    io::write_csv(
        (csv_dir / "hydrostatic.csv").string(),
        {"z_edge [d_1]", "kinetic" + flux, "collisional" + flux, "weight" + flux, "residual" + flux,
         "residual_err" + flux, "applies [1]"},
        {h.z_edge, h.kinetic, h.collisional, h.weight, h.residual, h.residual_err, applies},
        comment);
    std::vector<std::string> th;
    std::vector<std::vector<double>> tc;
    for (const auto& q : totals) {
      th.push_back(std::string(q.name) + " [" + q.unit + "]");
      tc.push_back({q.q->value});
      th.push_back(std::string(q.name) + "_err [" + q.unit + "]");
      tc.push_back({q.q->err});
    }
    th.insert(th.end(), {"N [1]", "N_above_top [1]", "N_rel_error [1]", "hydrostatic_max_pull [1]",
                         "hydrostatic_max_rel [1]"});
    tc.insert(tc.end(), {{t.N}, {t.N_above_top}, {t.N_rel_error}, {h.max_pull}, {h.max_rel}});
    io::write_csv((csv_dir / "totals.csv").string(), th, tc, comment);
    w.commit();

    nlohmann::json s = {{"out", out}, {"runs", runs.size()}, {"d", r0.d},
                        {"N", r0.N},  {"dz", p.dz},          {"n_slabs", p.n_slabs}};
    for (const auto& q : totals) {
      s[q.name] = q.q->value;
      s[std::string(q.name) + "_err"] = q.q->err;
    }
    s["N_above_top"] = t.N_above_top;
    s["N_rel_error"] = t.N_rel_error;
    s["hydrostatic_n_checked"] = h.n_checked;
    s["hydrostatic_max_pull"] = h.max_pull;
    s["hydrostatic_max_rel"] = h.max_rel;
    std::cerr << "coarsegrain: wrote " << out << " and " << csv_dir.string() << "/*.csv\n";
    std::cout << s.dump() << "\n";
    return 0;
  });
}
