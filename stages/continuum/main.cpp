// continuum: the steady granular-hydrodynamics prediction of one S_d's Leidenfrost profiles
// phi(z), T*(z), beside the simulation's. Equations, closures and method:
// stages/lib/hydro/column.h and docs/CONTINUUM.md.
//   continuum --fields FIELDS.h5 --out DIR/CONTINUUM.h5
//             [--floor-T X] [--mu-scale S] [--wall-density contact|bulk] [--mask-phi M]
// FIELDS.h5: the coarsegrain output of the S_d (profiles/z, phi, T and the system: d, N, l, g,
// r, r_wall and the floor's A, omega, which coarsegrain copies from the runs' RUN.json).
// Two floor models, each solved on its own:
//   wall_input  q(0) = the energy flux of the vibrating floor (column.h), T(0) solved for;
//   floor_T     T(0) = the simulation's floor temperature: the phi-weighted mean of T over the
//               FIELDS slabs with centres in [0, max(d/10, first slab)] (hydro/compare.h; or
//               --floor-T).
// Writes CONTINUUM.h5 (per mode the profiles on the FIELDS z grid, the solver's diagnostics and
// the distances to the simulation) and continuum.csv beside it: docs/FORMATS.md.
// Stdout: one JSON line with, per mode, the distances, mass error, T_floor, q0 and iterations.
// Bad input (missing or malformed files, FIELDS of another S_d, bad options) exits 2 with a
// message naming the file and key; nothing is written. A mode that does not converge exits 1.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "continuum/outputs.h"
#include "core/number_text.h"
#include "hydro/column.h"
#include "hydro/compare.h"
#include "io/atomic_file.h"
#include "io/continuum_h5.h"
#include "io/errors.h"
#include "io/fields_h5.h"
#include "io/stage_main.h"

namespace fs = std::filesystem;

namespace {

using namespace continuum;

void check_options(const Options& o) {
  if (o.floor_T_given && !(o.floor_T > 0 && std::isfinite(o.floor_T)))
    throw io::InputError("--floor-T " + core::number_text(o.floor_T, 12) + ": must be > 0");
  if (!(o.mu_scale >= 0 && o.mu_scale <= 1))
    throw io::InputError("--mu-scale " + core::number_text(o.mu_scale, 12) + ": must be in [0, 1]");
  if (!(o.mask_phi > 0 && o.mask_phi < 1))
    throw io::InputError("--mask-phi " + core::number_text(o.mask_phi, 12) + ": must be in (0, 1)");
  if (o.wall_density != "contact" && o.wall_density != "bulk")
    throw io::InputError("--wall-density " + o.wall_density + ": must be contact or bulk");
  io::require_not_an_input(o.out, {o.fields_file});
}

// The column of the S_d of a FIELDS.h5 (the system coarsegrain copied from its RUN.json).
hydro::ColumnSystem column_of(const core::FieldsRecord& f, const std::string& file) {
  if (!(f.A > 0 && f.omega > 0))
    throw io::InputError(file + ": root attributes A = " + core::number_text(f.A, 12) +
                         ", omega = " + core::number_text(f.omega, 12) +
                         ", both must be > 0 (the wall_input mode models a vibrating floor's "
                         "energy input; a floor without a drive, such as the thermal floor, has "
                         "no model here)");
  return hydro::column_system(f);
}

// The floor temperature of the floor_T mode and where it comes from.
std::pair<double, std::string> floor_temperature(const core::FieldsRecord& f, const Options& o) {
  if (o.floor_T_given) return {o.floor_T, "--floor-T"};
  const auto& p = f.profiles;
  const auto m = hydro::floor_temperature(p.z, p.phi.value, p.T.value, f.d);
  if (!m.ok)
    throw io::InputError(
        o.fields_file + ": dataset profiles/phi: no particles in the slabs 0 <= z <= " +
        core::number_text(m.z_hi, 12) + " to measure the floor temperature (pass --floor-T)");
  return {m.T, "measured: phi-weighted mean of FIELDS T over slab centres in [0, " +
                   core::number_text(m.z_hi, 12) + "]"};
}

std::vector<Mode> solve_modes(const hydro::ColumnSystem& sys, const core::FieldsRecord& f,
                              const Options& o) {
  const auto [T_floor, T_source] = floor_temperature(f, o);
  const auto& p = f.profiles;
  std::vector<Mode> modes(2);
  modes[0].name = "wall_input";
  modes[1].name = "floor_T";
  for (int m = 0; m < 2; ++m) {
    hydro::SolveOptions so;
    so.floor = m == 0 ? hydro::FloorModel::wall_input : hydro::FloorModel::floor_temperature;
    so.T_floor = T_floor;
    so.mu_scale = o.mu_scale;
    so.wall_density =
        o.wall_density == "bulk" ? hydro::WallDensity::bulk : hydro::WallDensity::contact;
    auto& md = modes[static_cast<std::size_t>(m)];
    md.sol = hydro::solve_column(sys, so);
    std::cerr << "continuum: " << md.name << ": " << md.sol.message << " (T(0) = " << md.sol.T0
              << ", q(0) = " << md.sol.q0 << ", " << md.sol.integrations << " integrations)"
              << (md.sol.fallback_reason.empty() ? "" : "; " + md.sol.fallback_reason) << "\n";
    if (!md.sol.converged)
      throw io::RunError(md.name + " mode did not converge: " + md.sol.message);
    md.sample = hydro::sample_column(md.sol, p.z);
    md.dist = hydro::profile_distance(p.z, p.phi.value, p.T.value, md.sample, o.mask_phi, 0);
    md.dist_zd = hydro::profile_distance(p.z, p.phi.value, p.T.value, md.sample, o.mask_phi, f.d);
    md.T_source = m == 0 ? "solved: wall energy input balances the column's dissipation" : T_source;
  }
  return modes;
}

int run(const Options& o) {
  check_options(o);
  const auto f = io::read_fields_h5(o.fields_file, io::FieldsParts::system);
  const hydro::ColumnSystem sys = column_of(f, o.fields_file);
  io::require_writable_parent(o.out);
  const fs::path csv_path = fs::path(o.out).parent_path() / "continuum.csv";
  const auto modes = solve_modes(sys, f, o);

  // ---- CSV, then HDF5 (committed last)
  write_csv(csv_path, f, sys, modes, o);
  nlohmann::json summary = {{"out", o.out}, {"d", f.d}, {"N", f.N}};
  for (const auto& md : modes) summary[md.name] = mode_summary(md);
  summary["J_in_sim"] = f.totals.J_in.value;
  summary["J_in_sim_err"] = f.totals.J_in.err;
  io::write_continuum_h5(o.out, continuum_record(o, f, sys, modes));
  std::cerr << "continuum: wrote " << o.out << " and " << csv_path.string() << "\n";
  std::cout << summary.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"continuum: steady granular hydrodynamics of the Leidenfrost column of one S_d"};
  Options o;
  app.add_option("--fields", o.fields_file, "FIELDS.h5 of the S_d (coarsegrain)")->required();
  app.add_option("--out", o.out, "CONTINUUM.h5 to write (continuum.csv goes beside it)")
      ->required();
  app.add_option("--floor-T", o.floor_T,
                 "floor temperature of the floor_T mode [g d_1] (default: measured in FIELDS)");
  app.add_option("--mu-scale", o.mu_scale,
                 "factor on the Garzo-Dufty mu (dn/dz heat flux), in [0, 1]; default 1");
  app.add_option("--wall-density", o.wall_density,
                 "density in the wall flux: contact (p(0)/T0, default) or bulk (rho_p phi(0))");
  app.add_option("--mask-phi", o.mask_phi,
                 "distances only where the simulation has phi >= this, in (0, 1); default 1e-3");
  return io::parse_and_run("continuum", app, argc, argv, [&] {
    o.floor_T_given = app.count("--floor-T") > 0;
    return run(o);
  });
}
