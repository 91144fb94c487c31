// The coarse-grained profile a chained run starts from (RUN.json `start.profile`).
#pragma once
#include <string>

#include "core/initial_state.h"
#include "io/params.h"

namespace io {

// The FIELDS.h5 named by run.start_profile, resolved against the folder of run_file.
std::string start_profile_path(const RunFile& run, const std::string& run_file);

// profiles/z, phi and T of a FIELDS.h5. InputError naming the RUN.json, the FIELDS.h5 and the
// dataset when the file is missing or malformed or has no particles.
core::StartProfile read_start_profile(const std::string& fields_file, const std::string& run_file);

}  // namespace io
