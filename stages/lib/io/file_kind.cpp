#include "io/file_kind.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/h5_file.h"

namespace io {

std::string kind_text(FileKind kind) {
  switch (kind) {
    case FileKind::run_h5:
      return "a RUN.h5 (written by simulate)";
    case FileKind::fields_h5:
      return "a FIELDS.h5 (written by coarsegrain)";
    case FileKind::lfo_h5:
      return "an LFO.h5 (written by lfo)";
    case FileKind::fit_h5:
      return "a FIT.h5 (written by fit)";
    case FileKind::continuum_h5:
      return "a CONTINUUM.h5 (written by continuum)";
    case FileKind::run_json:
      return "a RUN.json (written by scale, or by hand)";
    case FileKind::study_json:
      return "a study file (params/study/<name>.json)";
    case FileKind::reference_json:
      return "a reference system file (params/reference/<family>.json)";
    case FileKind::manifest_json:
      return "a manifest.json (written by scale)";
    case FileKind::unknown:
      break;
  }
  return "a file of no kind known here";
}

namespace {

bool has_hdf5_signature(const std::string& path) {
  static const char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, sizeof head) && std::memcmp(head, kSignature, sizeof head) == 0;
}

FileKind hdf5_kind(const std::string& path) {
  try {
    const H5Reader h(path);
    if (h.exists("/h5md") && h.has_attr("/", "run_json")) return FileKind::run_h5;
    if (h.has_attr("/", "creator")) {
      const auto creator = h.attr_string("/", "creator");
      if (creator == "granular-leidenfrost coarsegrain") return FileKind::fields_h5;
      if (creator == "granular-leidenfrost continuum") return FileKind::continuum_h5;
    }
    if (h.has_attr("/", "n_diameters")) return FileKind::fit_h5;
    if (h.has_attr("/", "n_seeds") && h.has_attr("/", "segment")) return FileKind::lfo_h5;
  } catch (const InputError&) {
    // damaged or refused: of no kind we can tell
  }
  return FileKind::unknown;
}

FileKind json_kind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return FileKind::unknown;
  if (j.contains("runs")) return FileKind::manifest_json;
  if (j.contains("families")) return FileKind::study_json;
  if (j.contains("scene") || j.contains("system")) return FileKind::run_json;
  if (j.contains("family") && j.contains("F")) return FileKind::reference_json;
  return FileKind::unknown;
}

}  // namespace

FileKind identify_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return FileKind::unknown;
  return has_hdf5_signature(path) ? hdf5_kind(path) : json_kind(path);
}

void rethrow_for_kind(const InputError& error, const std::string& path, FileKind expected) {
  const auto found = identify_file(path);
  if (found == FileKind::unknown || found == expected) throw error;
  // The program's own name (a stage's, e.g. "lfo"), as the stage that reads the file.
  throw InputError(path + " is " + kind_text(found) + "; " + program_invocation_short_name +
                   " reads " + kind_text(expected) + " here");
}

}  // namespace io
