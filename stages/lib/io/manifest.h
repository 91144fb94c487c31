// manifest.json (scale: the runs of one family of a study, read by render and by scale itself,
// which keeps in it the hash of every RUN.json it wrote). Layout: docs/FORMATS.md.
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
  std::string dir;            // the run's folder, relative to the study folder
  std::string run_json_hash;  // content_hash of the RUN.json scale wrote there ("": unknown)
};

struct ManifestFig1 {  // one run of the paper's Fig. 1 (base not scaled)
  double d = 0;
  std::int64_t N = 0;
  std::string dir;
  std::string run_json_hash;
};

struct Manifest {
  std::string study, family;
  std::vector<ManifestRun> runs;
  std::vector<ManifestFig1> fig1;
};

// The hash of a file's text that a manifest records: 64-bit FNV-1a of its bytes, as 16
// lower-case hex digits (to tell a file scale wrote from one edited since, not a defence
// against a forged file).
std::string content_hash(const std::string& text);

// The manifest's JSON text (2-space indent, a final newline).
std::string manifest_text(const Manifest& m);

// Reads and validates a manifest.json with the strict reader (json_reader.h): InputError naming
// the file and the key (every unknown key at once; study, family strings; runs a non-empty
// array; every d > 0, N >= 1; tag, dir strings; fig1 an array; run_json_hash optional, as
// manifests written before it have none).
Manifest read_manifest(const std::string& path);

}  // namespace io
