// FIELDS.h5 (coarsegrain: the coarse-grained profiles, totals and checks of one S_d) with the
// CSVs written beside it. Layout and units: docs/FORMATS.md.
#pragma once
#include <string>

#include "core/fields_record.h"

namespace io {

// Writes DIR/fields/profiles.csv, hydrostatic.csv, totals.csv and frequency_theory.csv, then
// `path` = DIR/FIELDS.h5 (committed last). code_version is stamped here. The halves and the
// frequency theory are written when present. InputError when the folders cannot be written,
// RunError when a write fails.
void write_fields_h5(const std::string& path, const core::FieldsRecord& record);

// What a reader needs of a FIELDS.h5:
//   profiles  profiles/z, phi, T (phi_err, T_err when present, else 0): a chained start
//   system    and the root attributes of the system (d, N, l, mass, g, r, r_wall, A, omega) and
//             totals J_in, J_in_err when present: the continuum stage
//   all       and every total, the halves and the frequency theory (present = false when the
//             file has none, as a FIELDS.h5 of an older code): the report
enum class FieldsParts { profiles, system, all };

// Reads and validates a FIELDS.h5; InputError naming the file, the dataset or attribute and the
// allowed range. The profiles: z finite, increasing and evenly spaced (>= 2 slabs); phi in
// [0, 0.9069] (one hexagonal layer, core::kMaxSlabPhi); T finite and >= 0, a negative round-off
// of at most 1e-9 max T read as 0; errors finite and >= 0. The halves: values finite or NaN,
// errors >= 0 or NaN, change_dof >= 0. The frequency theory: found 0 or 1, a found split's z_b,
// M_g, rho_g, m_s, p_load, omega_paper, omega_spring_ideal finite, every value finite or NaN,
// errors >= 0 or NaN.
core::FieldsRecord read_fields_h5(const std::string& path, FieldsParts parts = FieldsParts::all);

}  // namespace io
