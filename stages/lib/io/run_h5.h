// RUN.h5: a core::RunRecord as HDF5 in the H5MD 1.1 layout (docs/FORMATS.md, "RUN.h5"). The
// snapshots are the time-dependent elements position, velocity, image and box/edges of
// /particles/all, whose step and time are one pair of datasets (those of position, hard-linked
// into the others, as H5MD asks of elements sampled together); the box is a cuboid, its edges
// [T][3] (H5MD's vector form; the [T][3][3] matrix form is for triclinic boxes); image holds
// the periodic images, so that position + image * edges is the unwrapped position. The
// observables share one step and time the same way.
#pragma once
#include <string>

#include "core/run_record.h"
#include "io/params.h"

namespace io {

// Writes `record` to `path` atomically (temporary file, then rename). Throws RunError.
void write_run_h5(const std::string& path, const core::RunRecord& record);

// The XDMF description of the snapshots of the RUN.h5 `h5_path` (written or about to be written
// from `record`), beside it as `h5_path` with the extension .xdmf, and its view file (.xdmf.h5:
// per snapshot a view of its row of the RUN.h5's positions and velocities, nothing copied),
// each atomically: a temporal collection of one grid per snapshot, a vertex per particle, with
// attributes velocity and diameter, so that ParaView (and meshio) open it as a time series of
// spheres. The views stay out of RUN.h5, which so keeps no global heap (docs/RELIABILITY.md).
// Returns the XDMF path written ("" for a record without snapshots).
std::string write_run_xdmf(const std::string& h5_path, const core::RunRecord& record);

// Reads and validates a RUN.h5. Throws InputError naming the file and the dataset or
// attribute that is missing, of the wrong shape or not finite.
core::RunRecord read_run_h5(const std::string& path);

// Like read_run_h5 but skips the snapshots (positions and velocities; `snapshots` stays empty):
// the series, the profiles and every attribute, validated the same way.
core::RunRecord read_run_h5_series(const std::string& path);

// Only the root attributes (the run's identity, its totals and event counts), validated the same
// way: for a summary of many runs without loading their data.
core::RunRecord read_run_h5_attributes(const std::string& path);

// The RUN.json a run was started from (its attribute run_json), parsed and validated as
// read_run_file does; `file` is the RUN.h5 the record was read from, for messages.
RunFile run_file_of(const core::RunRecord& record, const std::string& file);

}  // namespace io
