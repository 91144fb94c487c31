// continuum: the steady granular-hydrodynamics prediction of one S_d's Leidenfrost profiles
// phi(z), T*(z), beside the simulation's. Equations, closures and method:
// stages/hydro/column.h and docs/CONTINUUM.md.
//   continuum --run RUN.json --fields FIELDS.h5 --out DIR/CONTINUUM.h5
//             [--floor-T X] [--mu-scale S] [--wall-density contact|bulk] [--mask-phi M]
// RUN.json: any seed's run file of the S_d (d, N, l, r, r_wall, g, floor A, omega).
// FIELDS.h5: the coarsegrain output of that S_d (profiles/z, phi, T; attributes d, N, l).
// Two floor models, each solved on its own:
//   wall_input  q(0) = the energy flux of the vibrating floor (column.h), T(0) solved for;
//   floor_T     T(0) = the simulation's floor temperature: the phi-weighted mean of T over the
//               FIELDS slabs with centres in [0, max(d/10, first slab)] (or --floor-T).
// CONTINUUM.h5 (units of docs/PHYSICS.md section 1):
//   /            attributes creator, code_version, run, fields, d, N, l, filling, closures,
//                method, wall_model, comparison (how the distances are defined), mask_phi
//   /wall_input/, /floor_T/   datasets z, phi, T, q [K] on the FIELDS z grid (phi = T = q = 0
//                below the floor z < 0); attributes converged, message, mu_scale,
//                fallback_reason, T_floor (the T(0) used), T_floor_source, phi0, p0, q0
//                (energy input), J_wall (the wall model at the solution's floor state),
//                wall_residual, z_end, end_reason, p_end_rel, q_end_rel (top-flux residual),
//                mass_quadrature, mass_error, energy_residual, min_well_posed,
//                outer_iterations, inner_iterations, integrations, and the distances to the
//                simulation phi_L2, phi_Linf, phi_rel_L2, T_L2, T_Linf, T_rel_L2, n_compared
//                (over z >= 0) and their twins <name>_zd over z >= d only (the first layer
//                above the floor excluded: there the simulated phi is depleted by excluded
//                volume at the wall, which eqs. 3 do not contain)
// DIR/continuum.csv: z, phi and T of both modes and of the simulation (with errors), q of both.
// Stdout: one JSON line with, per mode, the distances, mass error, T_floor, q0 and iterations.
// Bad input (missing or malformed files, FIELDS of another S_d, bad options) exits 2 with a
// message naming the file and key; nothing is written. A mode that does not converge exits 1.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/number_text.h"
#include "hydro/column.h"
#include "io/atomic_file.h"
#include "io/code_version.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/h5_file.h"
#include "io/params.h"

namespace fs = std::filesystem;

namespace {

struct Fields {
  std::vector<double> z, phi, T, phi_err, T_err;
  double d = 0, l = 0;
  std::int64_t N = 0;
  bool has_J = false;
  double J_in = 0, J_in_err = 0;
};

Fields read_fields(const std::string& file) {
  io::H5Reader r(file);
  Fields f;
  for (const char* name : {"d", "l", "N"})
    if (!r.has_attr("/", name))
      throw io::InputError(file + ": root attribute " + name + " is missing");
  f.d = r.attr_double("/", "d");
  f.l = r.attr_double("/", "l");
  f.N = r.attr_int("/", "N");
  for (const char* ds : {"profiles/z", "profiles/phi", "profiles/T"})
    if (!r.exists(ds)) throw io::InputError(file + ": dataset " + ds + " is missing");
  f.z = r.doubles("profiles/z");
  f.phi = r.doubles("profiles/phi");
  f.T = r.doubles("profiles/T");
  const std::size_t K = f.z.size();
  f.phi_err =
      r.exists("profiles/phi_err") ? r.doubles("profiles/phi_err") : std::vector<double>(K, 0.0);
  f.T_err = r.exists("profiles/T_err") ? r.doubles("profiles/T_err") : std::vector<double>(K, 0.0);
  if (K < 2) throw io::InputError(file + ": dataset profiles/z: needs at least 2 slabs");
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"phi", &f.phi},
                                {"T", &f.T},
                                {"phi_err", &f.phi_err},
                                {"T_err", &f.T_err}})
    if (v->size() != K)
      throw io::InputError(file + ": dataset profiles/" + name + ": " + std::to_string(v->size()) +
                           " values, profiles/z has " + std::to_string(K));
  // T = (1/3)(<v^2> - |<v>|^2) can come out a few ulps below 0 in a slab of one resting
  // particle; such round-off (|T| <= 1e-9 max T) is read as 0, anything more negative is bad input.
  const double T_max = f.T.empty() ? 0 : *std::max_element(f.T.begin(), f.T.end());
  for (std::size_t k = 0; k < K; ++k) {
    if (f.T[k] < 0 && f.T[k] >= -1e-9 * T_max) f.T[k] = 0;
    if (!std::isfinite(f.z[k]) || (k > 0 && !(f.z[k] > f.z[k - 1])))
      throw io::InputError(file + ": dataset profiles/z: must be finite and increasing (index " +
                           std::to_string(k) + ")");
    if (!(f.phi[k] >= 0 && f.phi[k] < 1))
      throw io::InputError(file + ": dataset profiles/phi: value " +
                           core::number_text(f.phi[k], 12) + " at index " + std::to_string(k) +
                           " outside [0, 1)");
    if (!(f.T[k] >= 0) || !std::isfinite(f.T[k]))
      throw io::InputError(file + ": dataset profiles/T: value " + core::number_text(f.T[k], 12) +
                           " at index " + std::to_string(k) + " outside [0, inf)");
  }
  if (r.exists("totals") && r.has_attr("totals", "J_in")) {
    f.has_J = true;
    f.J_in = r.attr_double("totals", "J_in");
    if (r.has_attr("totals", "J_in_err")) f.J_in_err = r.attr_double("totals", "J_in_err");
  }
  return f;
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), 1.0);
}

struct Distance {
  double phi_L2 = 0, phi_Linf = 0, phi_rel_L2 = 0, T_L2 = 0, T_Linf = 0, T_rel_L2 = 0;
  long n = 0;
};

// Over the slabs z >= z_min where the simulation has phi >= mask_phi: RMS (L2), max (Linf) and
// relative (|delta|_2 / |sim|_2) differences of phi and T.
Distance distance(const Fields& f, const hydro::ColumnSample& s, double mask_phi, double z_min) {
  Distance d;
  double sp = 0, sT = 0, np = 0, nT = 0;
  for (std::size_t k = 0; k < f.z.size(); ++k) {
    if (f.z[k] < z_min || f.phi[k] < mask_phi) continue;
    const double dp = s.phi[k] - f.phi[k], dT = s.T[k] - f.T[k];
    sp += dp * dp, sT += dT * dT, np += f.phi[k] * f.phi[k], nT += f.T[k] * f.T[k];
    d.phi_Linf = std::max(d.phi_Linf, std::abs(dp));
    d.T_Linf = std::max(d.T_Linf, std::abs(dT));
    ++d.n;
  }
  if (d.n > 0) {
    d.phi_L2 = std::sqrt(sp / static_cast<double>(d.n));
    d.T_L2 = std::sqrt(sT / static_cast<double>(d.n));
    d.phi_rel_L2 = std::sqrt(sp / np);
    d.T_rel_L2 = std::sqrt(sT / nT);
  }
  return d;
}

const char* kClosures =
    "Revised Enskog, Garzo & Dufty PRE 59, 5895 (1999), first Sonine approximation (as in MFIX "
    "GD_1999): p = rho_p phi T [1 + 2 (1 + e) phi chi], kappa = kappa_0 kappa*, "
    "mu_n = (T kappa_0 / n) mu*, I = (3/2) rho_p phi T zeta_0* nu_0; chi: Carnahan-Starling "
    "below phi_f = 0.49, chi_CS(phi_f) (phi_c - phi_f)/(phi_c - phi) above (phi_c = 0.64)";
const char* kMethod =
    "shooting from the floor on (ln p, ln T, q) with adaptive Dormand-Prince 5(4) (rtol 1e-10); "
    "p(0) = rho_p g F (mass); q(0) bracketed and bisected to 1e-13 so that q -> 0 at the top "
    "(too high: T -> 0 at finite z; too low: q < 0); wall_input: Brent on ln T(0) for "
    "q(0) = J_wall; the column ends where p < 1e-9 p(0)";
const char* kWall =
    "small-amplitude sinusoidal floor, Maxwellian gas at the floor, to O(u_b^2): "
    "J = rho_w [(1 + r_w)(u_b^2/2) sqrt(2 T0/pi) - (1 - r_w^2) T0^(3/2)/sqrt(2 pi)], "
    "u_b = A omega; rho_w = p(0)/T0 (contact theorem; --wall-density bulk: rho_p phi(0))";

struct Mode {
  std::string name;
  hydro::ColumnSolution sol;
  hydro::ColumnSample sample;
  Distance dist;     // over z >= 0
  Distance dist_zd;  // over z >= d: without the floor layer, where the simulated phi is depleted
                     // by the particles' size (excluded volume at the wall, absent from eqs. 3)
  std::string T_source;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"continuum: steady granular hydrodynamics of the Leidenfrost column of one S_d"};
  std::string run_file, fields_file, out;
  double floor_T = 0, mu_scale = 1, mask_phi = 1e-3;
  std::string wall_density = "contact";
  app.add_option("--run", run_file, "RUN.json of any seed of the S_d")->required();
  app.add_option("--fields", fields_file, "FIELDS.h5 of the S_d (coarsegrain)")->required();
  app.add_option("--out", out, "CONTINUUM.h5 to write (continuum.csv goes beside it)")->required();
  app.add_option("--floor-T", floor_T,
                 "floor temperature of the floor_T mode [g d_1] (default: measured in FIELDS)");
  app.add_option("--mu-scale", mu_scale,
                 "factor on the Garzo-Dufty mu (dn/dz heat flux), in [0, 1]; default 1");
  app.add_option("--wall-density", wall_density,
                 "density in the wall flux: contact (p(0)/T0, default) or bulk (rho_p phi(0))");
  app.add_option("--mask-phi", mask_phi,
                 "distances only where the simulation has phi >= this, in (0, 1); default 1e-3");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return io::run_stage("continuum", [&] {
    if (app.count("--floor-T") && !(floor_T > 0 && std::isfinite(floor_T)))
      throw io::InputError("--floor-T " + core::number_text(floor_T, 12) + ": must be > 0");
    if (!(mu_scale >= 0 && mu_scale <= 1))
      throw io::InputError("--mu-scale " + core::number_text(mu_scale, 12) + ": must be in [0, 1]");
    if (!(mask_phi > 0 && mask_phi < 1))
      throw io::InputError("--mask-phi " + core::number_text(mask_phi, 12) + ": must be in (0, 1)");
    if (wall_density != "contact" && wall_density != "bulk")
      throw io::InputError("--wall-density " + wall_density + ": must be contact or bulk");

    const io::RunFile run = io::read_run_file(run_file);
    const auto& sp = run.params.system;
    if (run.params.scene != core::Scene::leidenfrost)
      throw io::InputError(run_file + ": key scene: " + core::scene_name(run.params.scene) +
                           ", must be leidenfrost");
    if (!(sp.floor.A > 0 && sp.floor.omega > 0))
      throw io::InputError(
          run_file + ": key system.floor: A = " + core::number_text(sp.floor.A, 12) +
          ", omega = " + core::number_text(sp.floor.omega, 12) + ", both must be > 0");
    const Fields f = read_fields(fields_file);
    if (!close(f.d, sp.d) || !close(f.l, sp.l) || f.N != sp.N)
      throw io::InputError(fields_file + ": attributes d, N, l = " + core::number_text(f.d, 12) +
                           ", " + std::to_string(f.N) + ", " + core::number_text(f.l, 12) +
                           " differ from " + run_file + " (" + core::number_text(sp.d, 12) + ", " +
                           std::to_string(sp.N) + ", " + core::number_text(sp.l, 12) +
                           "): the inputs must be of one S_d");

    // The measured floor temperature: the phi-weighted mean of T over the slabs next to the
    // floor, centres in [0, max(d/10, first slab centre above 0)] (their volume belongs to the
    // particles touching the floor, whose T the floor sets).
    double z_hi = sp.d / 10;
    for (std::size_t k = 0; k < f.z.size(); ++k)
      if (f.z[k] >= 0) {
        z_hi = std::max(z_hi, f.z[k]);
        break;
      }
    double T_meas = 0, wsum = 0;
    for (std::size_t k = 0; k < f.z.size(); ++k)
      if (f.z[k] >= 0 && f.z[k] <= z_hi && f.phi[k] > 0)
        T_meas += f.phi[k] * f.T[k], wsum += f.phi[k];
    std::string T_source = "--floor-T";
    if (!app.count("--floor-T")) {
      if (!(wsum > 0) || !(T_meas > 0))
        throw io::InputError(
            fields_file + ": dataset profiles/phi: no particles in the slabs 0 <= z <= " +
            core::number_text(z_hi, 12) + " to measure the floor temperature (pass --floor-T)");
      floor_T = T_meas / wsum;
      T_source = "measured: phi-weighted mean of FIELDS T over slab centres in [0, " +
                 core::number_text(z_hi, 12) + "]";
    }

    const fs::path out_path(out);
    for (const auto& in : {run_file, fields_file})
      if (fs::weakly_canonical(in) == fs::weakly_canonical(out_path))
        throw io::InputError("--out " + out + ": is also an input");
    io::require_writable_parent(out_path);
    const fs::path csv_path = out_path.parent_path() / "continuum.csv";

    const hydro::ColumnSystem sys = hydro::column_system(sp);
    std::vector<Mode> modes(2);
    modes[0].name = "wall_input";
    modes[1].name = "floor_T";
    for (int m = 0; m < 2; ++m) {
      hydro::SolveOptions o;
      o.floor = m == 0 ? hydro::FloorModel::wall_input : hydro::FloorModel::floor_temperature;
      o.T_floor = floor_T;
      o.mu_scale = mu_scale;
      o.wall_density =
          wall_density == "bulk" ? hydro::WallDensity::bulk : hydro::WallDensity::contact;
      auto& md = modes[static_cast<std::size_t>(m)];
      md.sol = hydro::solve_column(sys, o);
      std::cerr << "continuum: " << md.name << ": " << md.sol.message << " (T(0) = " << md.sol.T0
                << ", q(0) = " << md.sol.q0 << ", " << md.sol.integrations << " integrations)"
                << (md.sol.fallback_reason.empty() ? "" : "; " + md.sol.fallback_reason) << "\n";
      if (!md.sol.converged)
        throw io::RunError(md.name + " mode did not converge: " + md.sol.message);
      md.sample = hydro::sample_column(md.sol, f.z);
      md.dist = distance(f, md.sample, mask_phi, 0);
      md.dist_zd = distance(f, md.sample, mask_phi, sp.d);
      md.T_source =
          m == 0 ? "solved: wall energy input balances the column's dissipation" : T_source;
    }

    const std::string comparison =
        "over slabs z >= 0 with simulated phi >= " + core::number_text(mask_phi, 12) +
        ": L2 = RMS difference, Linf = max |difference|, rel_L2 = |difference|_2 / |sim|_2; "
        "the _zd twins only over z >= d (without the floor layer)";
    std::vector<std::string> comment = {
        std::string("continuum ") + io::code_version() + ": d = " + core::number_text(sp.d, 12) +
            ", N = " + std::to_string(sp.N) + ", l = " + core::number_text(sp.l, 12) + ", r = " +
            core::number_text(sp.r, 12) + ", filling = " + core::number_text(sys.filling, 12),
        std::string("closures: ") + kClosures,
        std::string("method: ") + kMethod,
        std::string("wall model: ") + kWall,
        "run: " + run_file,
        "fields: " + fields_file};
    for (const auto& md : modes)
      if (!md.sol.fallback_reason.empty())
        comment.push_back(md.name + ": " + md.sol.fallback_reason);

    // ---- CSV, then HDF5 (committed last)
    const auto& a = modes[0].sample;
    const auto& b = modes[1].sample;
    const std::string qu = " [m_1 g^(3/2) d_1^(-1/2)]";
    io::write_csv(csv_path.string(),
                  {"z [d_1]", "phi_wall_input [1]", "T_wall_input [g d_1]", "q_wall_input" + qu,
                   "phi_floor_T [1]", "T_floor_T [g d_1]", "q_floor_T" + qu, "phi_sim [1]",
                   "phi_sim_err [1]", "T_sim [g d_1]", "T_sim_err [g d_1]"},
                  {f.z, a.phi, a.T, a.q, b.phi, b.T, b.q, f.phi, f.phi_err, f.T, f.T_err}, comment);
    io::H5Writer w(out);
    w.attr("/", "creator", "granular-leidenfrost continuum");
    w.attr("/", "code_version", io::code_version());
    w.attr("/", "run", run_file);
    w.attr("/", "fields", fields_file);
    w.attr("/", "d", sp.d);
    w.attr("/", "N", static_cast<std::int64_t>(sp.N));
    w.attr("/", "l", sp.l);
    w.attr("/", "filling", sys.filling);
    w.attr("/", "closures", kClosures);
    w.attr("/", "method", kMethod);
    w.attr("/", "wall_model", kWall);
    w.attr("/", "wall_density", wall_density);
    w.attr("/", "comparison", comparison);
    w.attr("/", "mask_phi", mask_phi);
    nlohmann::json summary = {{"out", out}, {"d", sp.d}, {"N", sp.N}};
    for (const auto& md : modes) {
      const auto& s = md.sol;
      const std::string g = md.name;
      w.write(g + "/z", f.z);
      w.write(g + "/phi", md.sample.phi);
      w.write(g + "/T", md.sample.T);
      w.write(g + "/q", md.sample.q);
      w.attr(g, "converged", static_cast<std::int64_t>(s.converged));
      w.attr(g, "message", s.message);
      w.attr(g, "mu_scale", s.mu_scale);
      w.attr(g, "fallback_reason", s.fallback_reason);
      w.attr(g, "T_floor", s.T0);
      w.attr(g, "T_floor_source", md.T_source);
      const std::pair<const char*, double> attrs[] = {{"phi0", s.phi0},
                                                      {"p0", s.p0},
                                                      {"q0", s.q0},
                                                      {"J_wall", s.J_wall},
                                                      {"wall_residual", s.wall_residual},
                                                      {"z_end", s.z_end},
                                                      {"p_end_rel", s.p_end_rel},
                                                      {"q_end_rel", s.q_end_rel},
                                                      {"mass_quadrature", s.mass_quadrature},
                                                      {"mass_error", s.mass_error},
                                                      {"energy_residual", s.energy_residual},
                                                      {"min_well_posed", s.min_well_posed},
                                                      {"phi_L2", md.dist.phi_L2},
                                                      {"phi_Linf", md.dist.phi_Linf},
                                                      {"phi_rel_L2", md.dist.phi_rel_L2},
                                                      {"T_L2", md.dist.T_L2},
                                                      {"T_Linf", md.dist.T_Linf},
                                                      {"T_rel_L2", md.dist.T_rel_L2},
                                                      {"phi_L2_zd", md.dist_zd.phi_L2},
                                                      {"phi_Linf_zd", md.dist_zd.phi_Linf},
                                                      {"phi_rel_L2_zd", md.dist_zd.phi_rel_L2},
                                                      {"T_L2_zd", md.dist_zd.T_L2},
                                                      {"T_Linf_zd", md.dist_zd.T_Linf},
                                                      {"T_rel_L2_zd", md.dist_zd.T_rel_L2}};
      for (const auto& [k, v] : attrs) w.attr(g, k, v);
      w.attr(g, "end_reason", s.end_reason);
      w.attr(g, "n_compared", static_cast<std::int64_t>(md.dist.n));
      w.attr(g, "outer_iterations", static_cast<std::int64_t>(s.outer_iterations));
      w.attr(g, "inner_iterations", static_cast<std::int64_t>(s.inner_iterations));
      w.attr(g, "integrations", static_cast<std::int64_t>(s.integrations));
      summary[g] = {{"phi_L2", md.dist.phi_L2},
                    {"phi_Linf", md.dist.phi_Linf},
                    {"phi_rel_L2", md.dist.phi_rel_L2},
                    {"T_L2", md.dist.T_L2},
                    {"T_Linf", md.dist.T_Linf},
                    {"T_rel_L2", md.dist.T_rel_L2},
                    {"n_compared", md.dist.n},
                    {"phi_L2_zd", md.dist_zd.phi_L2},
                    {"phi_Linf_zd", md.dist_zd.phi_Linf},
                    {"phi_rel_L2_zd", md.dist_zd.phi_rel_L2},
                    {"T_L2_zd", md.dist_zd.T_L2},
                    {"T_Linf_zd", md.dist_zd.T_Linf},
                    {"T_rel_L2_zd", md.dist_zd.T_rel_L2},
                    {"mass_error", s.mass_error},
                    {"q_end_rel", s.q_end_rel},
                    {"T_floor", s.T0},
                    {"q0", s.q0},
                    {"mu_scale", s.mu_scale},
                    {"outer_iterations", s.outer_iterations},
                    {"inner_iterations", s.inner_iterations},
                    {"integrations", s.integrations}};
    }
    if (f.has_J) {
      summary["J_in_sim"] = f.J_in;
      summary["J_in_sim_err"] = f.J_in_err;
    }
    w.commit();
    std::cerr << "continuum: wrote " << out << " and " << csv_path.string() << "\n";
    std::cout << summary.dump() << "\n";
    return 0;
  });
}
