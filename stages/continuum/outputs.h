// The continuum stage's outputs: continuum.csv and CONTINUUM.h5 (docs/FORMATS.md), from the
// solutions of both floor modes beside the simulation's FIELDS.h5.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/continuum_record.h"
#include "core/fields_record.h"
#include "core/number_text.h"
#include "hydro/column.h"
#include "hydro/compare.h"
#include "io/code_version.h"
#include "io/csv.h"

namespace continuum {

namespace fs = std::filesystem;
using hydro::kClosures;
using hydro::kMethod;
using hydro::kWall;

struct Mode {
  std::string name;
  hydro::ColumnSolution sol;
  hydro::ColumnSample sample;
  hydro::Distance dist;     // over z >= 0
  hydro::Distance dist_zd;  // over z >= d: without the floor layer, where the simulated phi is
                            // depleted by the particles' size (excluded volume at the wall,
                            // absent from eqs. 3)
  std::string T_source;
};

struct Options {
  std::string fields_file, out, wall_density = "contact";
  double floor_T = 0, mu_scale = 1, mask_phi = 1e-3;
  bool floor_T_given = false;
};

inline void write_csv(const fs::path& csv_path, const core::FieldsRecord& f,
                      const hydro::ColumnSystem& sys, const std::vector<Mode>& modes,
                      const Options& o) {
  std::vector<std::string> comment = {
      std::string("continuum ") + io::code_version() + ": d = " + core::number_text(f.d, 12) +
          ", N = " + std::to_string(f.N) + ", l = " + core::number_text(f.l, 12) + ", r = " +
          core::number_text(f.r, 12) + ", filling = " + core::number_text(sys.filling, 12),
      std::string("closures: ") + kClosures, std::string("method: ") + kMethod,
      std::string("wall model: ") + kWall, "fields: " + o.fields_file};
  for (const auto& md : modes)
    if (!md.sol.fallback_reason.empty()) comment.push_back(md.name + ": " + md.sol.fallback_reason);
  const auto& a = modes[0].sample;
  const auto& b = modes[1].sample;
  const auto& p = f.profiles;
  const std::string qu = " [m_1 g^(3/2) d_1^(-3/2)]";
  io::write_csv(csv_path.string(),
                {"z [d_1]", "phi_wall_input [1]", "T_wall_input [g d_1]", "q_wall_input" + qu,
                 "phi_floor_T [1]", "T_floor_T [g d_1]", "q_floor_T" + qu, "phi_sim [1]",
                 "phi_sim_err [1]", "T_sim [g d_1]", "T_sim_err [g d_1]"},
                {p.z, a.phi, a.T, a.q, b.phi, b.T, b.q, p.phi.value, p.phi.err, p.T.value, p.T.err},
                comment);
}

// The scalar results of a mode: the solver's and the distances to the simulation.
inline core::ContinuumNumbers mode_numbers(const Mode& md) {
  const auto& s = md.sol;
  return {s.phi0,
          s.p0,
          s.q0,
          s.J_wall,
          s.wall_residual,
          s.z_end,
          s.p_end_rel,
          s.q_end_rel,
          s.mass_quadrature,
          s.mass_error,
          s.energy_residual,
          s.min_well_posed,
          md.dist.phi_L2,
          md.dist.phi_Linf,
          md.dist.phi_rel_L2,
          md.dist.T_L2,
          md.dist.T_Linf,
          md.dist.T_rel_L2,
          md.dist_zd.phi_L2,
          md.dist_zd.phi_Linf,
          md.dist_zd.phi_rel_L2,
          md.dist_zd.T_L2,
          md.dist_zd.T_Linf,
          md.dist_zd.T_rel_L2};
}

// The stdout summary of a mode: the distances, the mass error, T_floor, q0 and iterations.
inline nlohmann::json mode_summary(const Mode& md) {
  const auto& s = md.sol;
  nlohmann::json j = {{"n_compared", md.dist.n},
                      {"T_floor", s.T0},
                      {"mu_scale", s.mu_scale},
                      {"outer_iterations", s.outer_iterations},
                      {"inner_iterations", s.inner_iterations},
                      {"integrations", s.integrations}};
  const core::ContinuumNumbers numbers = mode_numbers(md);
  for (const auto& [k, member] : core::kContinuumNumbers) {
    const std::string key = k;
    if (key.find("_L") != std::string::npos || key == "mass_error" || key == "q_end_rel" ||
        key == "q0")
      j[key] = numbers.*member;
  }
  return j;
}

// The CONTINUUM.h5 record: the provenance and one entry per mode on the FIELDS z grid.
inline core::ContinuumRecord continuum_record(const Options& o, const core::FieldsRecord& f,
                                              const hydro::ColumnSystem& sys,
                                              const std::vector<Mode>& modes) {
  core::ContinuumRecord r{
      .code_version = "",  // stamped by the writer
      .fields = o.fields_file,
      .closures = kClosures,
      .method = kMethod,
      .wall_model = kWall,
      .wall_density = o.wall_density,
      .comparison = "over slabs z >= 0 with simulated phi >= " + core::number_text(o.mask_phi, 12) +
                    ": L2 = RMS difference, Linf = max |difference|, rel_L2 = |difference|_2 / "
                    "|sim|_2; the _zd twins only over z >= d (without the floor layer)",
      .d = f.d,
      .l = f.l,
      .filling = sys.filling,
      .mask_phi = o.mask_phi,
      .N = f.N,
      .modes = {}};
  for (const auto& md : modes) {
    const auto& s = md.sol;
    r.modes.push_back({.name = md.name,
                       .message = s.message,
                       .fallback_reason = s.fallback_reason,
                       .end_reason = s.end_reason,
                       .T_floor_source = md.T_source,
                       .converged = s.converged,
                       .mu_scale = s.mu_scale,
                       .T_floor = s.T0,
                       .z = f.profiles.z,
                       .phi = md.sample.phi,
                       .T = md.sample.T,
                       .q = md.sample.q,
                       .numbers = mode_numbers(md),
                       .n_compared = static_cast<std::int64_t>(md.dist.n),
                       .outer_iterations = static_cast<std::int64_t>(s.outer_iterations),
                       .inner_iterations = static_cast<std::int64_t>(s.inner_iterations),
                       .integrations = static_cast<std::int64_t>(s.integrations)});
  }
  return r;
}

}  // namespace continuum
