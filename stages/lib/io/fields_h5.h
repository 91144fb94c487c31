// FIELDS.h5 (coarsegrain: the coarse-grained profiles, totals and checks of one S_d) with the
// CSVs written beside it. Layout and units: docs/FORMATS.md.
#pragma once
#include <string>

#include "core/fields_record.h"

namespace io {

// Writes DIR/fields/profiles.csv, hydrostatic.csv and totals.csv, then `path` = DIR/FIELDS.h5
// (committed last). code_version is stamped here. InputError when the folders cannot be
// written, RunError when a write fails.
void write_fields_h5(const std::string& path, const core::FieldsRecord& record);

// What a reader needs of a FIELDS.h5:
//   profiles  profiles/z, phi, T (phi_err, T_err when present, else 0): a chained start
//   system    and the root attributes of the system (d, N, l, mass, g, r, r_wall, A, omega) and
//             totals J_in, J_in_err when present: the continuum stage
//   all       and every total: the report
enum class FieldsParts { profiles, system, all };

// Reads and validates a FIELDS.h5; InputError naming the file, the dataset or attribute and the
// allowed range. The profiles: z finite, increasing and evenly spaced (>= 2 slabs); phi in
// [0, 0.9069] (one hexagonal layer, core::kMaxSlabPhi); T finite and >= 0, a negative round-off
// of at most 1e-9 max T read as 0; errors finite and >= 0.
core::FieldsRecord read_fields_h5(const std::string& path, FieldsParts parts = FieldsParts::all);

}  // namespace io
