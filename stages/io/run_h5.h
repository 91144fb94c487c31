// RUN.h5: a core::RunRecord as HDF5 in the H5MD 1.1 layout (ARCHITECTURE.md, "RUN.h5").
#pragma once
#include <string>

#include "core/run_record.h"

namespace io {

// Writes `record` to `path` atomically (temporary file, then rename). Throws RunError.
void write_run_h5(const std::string& path, const core::RunRecord& record);

// Reads and validates a RUN.h5. Throws InputError naming the file and the dataset or
// attribute that is missing, of the wrong shape or not finite.
core::RunRecord read_run_h5(const std::string& path);

}  // namespace io
