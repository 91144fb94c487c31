// Parameter files: reference systems, study definitions and RUN.json (docs/PHYSICS.md sections 2
// and 8). Readers validate every field and reject unknown keys; writers produce files the readers
// accept.
#pragma once
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/run_params.h"
#include "core/scaling.h"

namespace io {

// params/reference/<family>.json (parse_reference: the same from JSON already parsed, e.g. a
// RUN.json's provenance.reference, `file` naming it in messages)
core::Reference read_reference(const std::string& file);
core::Reference parse_reference(const nlohmann::json& j, const std::string& file);
nlohmann::json to_json(const core::Reference& ref);

// params/study/<name>.json
struct Study {
  std::string name;
  std::map<std::string, std::vector<double>> diameters;  // family -> diameters of its S_d
  // family -> run settings: `run` with the family's optional t_eq / t_meas overrides (a
  // quasi-elastic bed relaxes more slowly than a dissipative one).
  std::map<std::string, core::RunSettings> family_run;
  // (family, index of a diameter) -> its seeds, where the family's `seeds_by_d` overrides the
  // study's seeds for the most expensive S_d (fewer replicas where a run costs the most).
  std::map<std::pair<std::string, std::size_t>, std::vector<std::uint64_t>> seeds_override;
  const std::vector<std::uint64_t>& seeds_for(const std::string& family, std::size_t i) const {
    const auto it = seeds_override.find({family, i});
    return it == seeds_override.end() ? seeds : it->second;
  }
  // Windows from the relaxation law tau(d) = tau_d / d of the family (report/relaxation/,
  // docs/PHYSICS.md "Windows"): t_eq = max(t_eq, t_eq_tau tau(d)), t_meas = max(t_meas,
  // t_meas_tau tau(d)), each rounded up to a whole number of profile blocks. A family without
  // `relaxation` keeps its fixed windows.
  struct Relaxation {
    double tau_d = 0;  // tau(d) d [sqrt(d_1/g) d_1]; 0: no rule
    double t_eq_tau = 0, t_meas_tau = 0;
  };
  std::map<std::string, Relaxation> relaxation;
  // (family, index of a diameter) -> windows that replace the rule's for that S_d (`windows_by_d`:
  // a window cut to fit the budget, which the report names).
  std::map<std::pair<std::string, std::size_t>, std::pair<double, double>> windows_override;
  // The run settings of one S_d (its windows by the rule or the override; seed unset).
  core::RunSettings settings_for(const std::string& family, std::size_t i, double d) const;
  // tau(d) of the family's rule, or 0 without one.
  double tau(const std::string& family, double d) const {
    const auto it = relaxation.find(family);
    return it == relaxation.end() ? 0 : it->second.tau_d / d;
  }
  std::vector<std::uint64_t> seeds;  // one run per seed and S_d
  core::RunSettings run;             // durations and sampling (seed unused)
  double lfo_segment = 100;          // Welch segment length for the lfo stage [sqrt(d_1/g)]
  // "lattice": every run starts from the lattice column; "chained": each S_d but a family's
  // first (largest) starts from the FIELDS.h5 of the S_d before it in the family's list.
  std::string start = "lattice";
  // The paper's Fig. 1 variant: base not scaled (l = fig1_base), one seed, a short run.
  bool has_fig1 = false;
  std::string fig1_family;
  std::vector<double> fig1_diameters;
  double fig1_base = 5;
  std::uint64_t fig1_seed = 1;
  double fig1_t_eq = 50;
  double fig1_t_meas = 1;
};
Study read_study(const std::string& file);

// RUN.json: the scene, system and run sections, plus free-form provenance.
struct RunFile {
  core::RunParams params;
  // `start.profile`: a FIELDS.h5 (relative to the RUN.json's folder) whose coarse-grained
  // profile the initial state follows; empty = the lattice column.
  std::string start_profile;
  // `start_from`: a finished RUN.h5 (relative to the RUN.json's folder) of the same scene, N, d
  // and box whose final state is the initial state; empty = none.
  std::string start_from;
  nlohmann::json provenance = nlohmann::json::object();
};
RunFile read_run_file(const std::string& file);
RunFile parse_run_json(const nlohmann::json& j, const std::string& file);
nlohmann::json to_json(const RunFile& run);

// Checks the physical consistency of a run (ranges that depend on several fields).
void validate_run(const core::RunParams& p, const std::string& file);

// The RUN.json of one member S_d of a family as scale writes it: the leidenfrost scene of the
// scaled system `s` (floor phase 0, the reference's z_top) run with `settings`, and the
// provenance that scaling_departures reads: family, study, variant ("scaled", or
// "fig1_unscaled_base" for a base fixed at s.l), the reference system and every derived number
// of docs/PHYSICS.md section 2 (provenance.derived).
RunFile scaled_run_file(const core::Reference& ref, const core::ScaledSystem& s,
                        core::RunSettings settings, const std::string& study,
                        const std::string& variant);
inline const std::string kScaledVariant = "scaled", kFig1Variant = "fig1_unscaled_base";

// A value of a RUN.json that is not what its family's scaling gives (a hand edit).
struct Departure {
  std::string key;        // as "system.N"
  nlohmann::json value;   // in the RUN.json
  nlohmann::json scaled;  // what the scaling gives
};
// The departures of a RUN.json from the scaling its provenance records: the scaled system
// computed anew (core::scale_system) from provenance.reference, provenance.derived.d and, for the
// Fig. 1 variant, the base provenance.derived.l, compared with the scene (leidenfrost), system
// d, N, r, r_wall, t_c, g, l, floor kind, A, omega and (thermal) T, and run.z_top (numbers within
// 1e-9 relative: a value typed with fewer digits is no departure). Empty for a RUN.json whose
// provenance has no reference and derived numbers (not written by scale); InputError naming the key
// when they are there but cannot be read.
std::vector<Departure> scaling_departures(const RunFile& run, const std::string& file);
// {"system.N": {"value": 151, "scaled": 150}, ...}
nlohmann::json to_json(const std::vector<Departure>& departures);

// "d1", "d2", "d1_2", "d1_16": the folder name of a diameter.
std::string diameter_tag(double d);

}  // namespace io
