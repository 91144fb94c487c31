#include "io/manifest.h"

#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/errors.h"
#include "io/file_kind.h"
#include "io/json_reader.h"

namespace io {

std::string content_hash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // the FNV-1a 64 offset basis and prime
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string manifest_text(const Manifest& m) {
  nlohmann::json j = {{"study", m.study},
                      {"family", m.family},
                      {"runs", nlohmann::json::array()},
                      {"fig1", nlohmann::json::array()}};
  for (const auto& r : m.runs)
    j["runs"].push_back({{"d", r.d},
                         {"tag", r.tag},
                         {"seed", r.seed},
                         {"N", r.N},
                         {"dir", r.dir},
                         {"run_json_hash", r.run_json_hash}});
  for (const auto& f : m.fig1)
    j["fig1"].push_back(
        {{"d", f.d}, {"N", f.N}, {"dir", f.dir}, {"run_json_hash", f.run_json_hash}});
  return j.dump(2) + "\n";
}

namespace {

const Keys& manifest_keys() {
  static const Keys k = {
      {"study", {}},
      {"family", {}},
      {"runs",
       {{"d", {}}, {"tag", {}}, {"seed", {}}, {"N", {}}, {"dir", {}}, {"run_json_hash", {}}}},
      {"fig1", {{"d", {}}, {"N", {}}, {"dir", {}}, {"run_json_hash", {}}}}};
  return k;
}

constexpr std::int64_t kMaxInt = std::numeric_limits<std::int64_t>::max();

std::string hash_of(const JsonObject& o) {
  return o.has("run_json_hash") ? o.string("run_json_hash") : "";
}

}  // namespace

Manifest read_manifest(const std::string& path) try {
  const auto j = parse_json_file(path);
  const JsonObject o(j, path, manifest_keys());
  Manifest m;
  m.study = o.string("study");
  m.family = o.string("family");
  const auto runs = o.objects("runs");
  if (runs.empty()) o.fail("runs", "must be a non-empty array");
  for (const auto& r : runs) {
    m.runs.push_back({r.number("d", Range::positive()), r.string("tag"),
                      static_cast<std::uint64_t>(r.integer("seed", 0, kMaxInt)),
                      r.integer("N", 1, kMaxInt), r.string("dir"), hash_of(r)});
    r.finish();
  }
  if (o.has("fig1"))
    for (const auto& f : o.objects("fig1")) {
      m.fig1.push_back({f.number("d", Range::positive()), f.integer("N", 1, kMaxInt),
                        f.string("dir"), hash_of(f)});
      f.finish();
    }
  o.finish();
  return m;
} catch (const InputError& e) {
  rethrow_for_kind(e, path, FileKind::manifest_json);
}

}  // namespace io
