// manifest.json (scale: the runs of one family of a study, read by render). Layout:
// docs/FORMATS.md.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace io {

struct ManifestRun {  // one seed of one S_d
  double d = 0;
  std::string tag;  // the S_d's folder name (io::diameter_tag)
  std::uint64_t seed = 0;
  std::int64_t N = 0;
  std::string dir;  // the run's folder, relative to the study folder
};

struct ManifestFig1 {  // one run of the paper's Fig. 1 (base not scaled)
  double d = 0;
  std::int64_t N = 0;
  std::string dir;
};

struct Manifest {
  std::string study, family;
  std::vector<ManifestRun> runs;
  std::vector<ManifestFig1> fig1;
};

// The manifest's JSON text (2-space indent, a final newline).
std::string manifest_text(const Manifest& m);

// Reads and validates a manifest.json: InputError naming the file and the key (runs a non-empty
// array; every d > 0; tag, dir strings; fig1 an array when present).
Manifest read_manifest(const std::string& path);

}  // namespace io
