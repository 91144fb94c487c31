// What a run starts from besides the lattice: the coarse-grained profile of a chained run
// (RUN.json `start.profile`) or the final state of another run (RUN.json `start_from`).
#pragma once
#include <string>

#include "core/initial_state.h"
#include "core/run_record.h"
#include "io/params.h"

namespace io {

// The FIELDS.h5 named by run.start_profile, resolved against the folder of run_file.
std::string start_profile_path(const RunFile& run, const std::string& run_file);

// profiles/z, phi and T of a FIELDS.h5. InputError naming the RUN.json, the FIELDS.h5 and the
// dataset when the file is missing or malformed or has no particles.
core::StartProfile read_start_profile(const std::string& fields_file, const std::string& run_file);

// The run a RUN.json starts from (`start_from`): that RUN.h5 resolved against the folder of
// run_file, its record (attributes and snapshots; the last is the final state) and its RUN.json.
struct StartRun {
  std::string file;
  core::RunRecord record;
  RunFile source;
};

// InputError naming run_file, the key and the RUN.h5 when that run is missing or not finished
// (only its checkpoint exists), malformed, or of another scene, N, d or box than `run`.
StartRun read_start_run(const RunFile& run, const std::string& run_file);

}  // namespace io
