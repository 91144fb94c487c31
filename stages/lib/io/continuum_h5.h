// CONTINUUM.h5 (continuum: the steady hydrodynamic solution of one S_d in its floor modes).
// Layout and units: docs/FORMATS.md.
#pragma once
#include <string>

#include "core/continuum_record.h"

namespace io {

// Writes `path`; code_version is stamped here. RunError when a write fails.
void write_continuum_h5(const std::string& path, const core::ContinuumRecord& record);

// Reads and validates a CONTINUUM.h5: InputError naming the file and the attribute or dataset
// that is missing, not finite or out of range (d, l > 0; per mode z, phi, T and q of one length,
// finite, phi in [0, 1), T >= 0). A mode group that is absent is left out of `modes`.
core::ContinuumRecord read_continuum_h5(const std::string& path);

}  // namespace io
