// What kind of pipeline file a path holds, told from the marks each writer leaves in it
// (docs/FORMATS.md), so that a reader whose own checks fail on a file of another stage says what
// it was given ("... is a FIELDS.h5 (written by coarsegrain); lfo reads a RUN.h5 ...") instead
// of the first thing it missed in it.
#pragma once
#include <string>

#include "io/errors.h"

namespace io {

enum class FileKind {
  unknown,
  run_h5,          // /h5md and the root attribute run_json
  fields_h5,       // root attribute creator = "granular-leidenfrost coarsegrain"
  lfo_h5,          // root attributes n_seeds and segment
  fit_h5,          // root attribute n_diameters
  continuum_h5,    // root attribute creator = "granular-leidenfrost continuum"
  run_json,        // a JSON object with scene or system
  study_json,      // ... with families
  reference_json,  // ... with family and F
  manifest_json,   // ... with runs
};

// "a FIELDS.h5 (written by coarsegrain)"; "a file of no kind known here" for unknown.
std::string kind_text(FileKind kind);

// The kind of the file at `path`, from its content (never its name); unknown for a missing,
// unreadable or damaged file and for one of no kind above. HDF5 files are opened only when
// their signature is there and read only for the groups and root attributes above (a damaged
// one is unknown: io::H5Reader refuses what libhdf5 cannot read safely); JSON only parsed.
FileKind identify_file(const std::string& path);

// For a reader of files of kind `expected` whose checks failed with `error` on `path`: throws
// InputError "<path> is a FIELDS.h5 (written by coarsegrain); <program> reads a RUN.h5 (written
// by simulate) here" when the file is of another kind, otherwise `error` itself.
[[noreturn]] void rethrow_for_kind(const InputError& error, const std::string& path,
                                   FileKind expected);

}  // namespace io
