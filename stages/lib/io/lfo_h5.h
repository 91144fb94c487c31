// LFO.h5 (lfo: one S_d's low-frequency oscillation) and FIT.h5 (fit: a family's fits across
// diameters), each with the CSVs written beside it. Layouts and units: docs/FORMATS.md.
#pragma once
#include <string>

#include "core/lfo_record.h"

namespace io {

// Writes DIR/lfo/spectrum.csv and DIR/lfo/summary.csv, then `path` = DIR/LFO.h5 (committed last,
// so the make target exists only when everything beside it does). code_version is stamped here.
// InputError when the folders cannot be written, RunError when a write fails.
void write_lfo_h5(const std::string& path, const core::LfoRecord& record);

// Reads and validates an LFO.h5: InputError naming the file and the attribute or dataset that is
// missing, not finite, or out of range (d, a_0, omega_0 > 0, errors >= 0, spectrum of >= 2 bins).
core::LfoRecord read_lfo_h5(const std::string& path);

// Writes DIR/fit/table.csv and DIR/fit/fits.csv, then `path` = DIR/FIT.h5.
void write_fit_h5(const std::string& path, const core::FitRecord& record);

// Reads and validates a FIT.h5 (every fit value finite, standard errors >= 0; the fits of a
// family of one diameter, power_laws_ok = 0, are NaN).
core::FitRecord read_fit_h5(const std::string& path);

}  // namespace io
