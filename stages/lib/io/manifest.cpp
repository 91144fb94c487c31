#include "io/manifest.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/number_text.h"
#include "io/errors.h"

namespace io {

std::string manifest_text(const Manifest& m) {
  nlohmann::json j = {{"study", m.study},
                      {"family", m.family},
                      {"runs", nlohmann::json::array()},
                      {"fig1", nlohmann::json::array()}};
  for (const auto& r : m.runs)
    j["runs"].push_back({{"d", r.d}, {"tag", r.tag}, {"seed", r.seed}, {"N", r.N}, {"dir", r.dir}});
  for (const auto& f : m.fig1) j["fig1"].push_back({{"d", f.d}, {"N", f.N}, {"dir", f.dir}});
  return j.dump(2) + "\n";
}

namespace {

template <class T>
T json_get(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + ": missing key " + key);
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": key " + key + ": " + e.what());
  }
}

nlohmann::json parse_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such file");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

Manifest read_manifest(const std::string& path) {
  const auto j = parse_file(path);
  const auto runs = json_get<nlohmann::json>(j, "runs", path);
  if (!runs.is_array() || runs.empty())
    throw InputError(path + ": key runs: must be a non-empty array");
  Manifest m;
  if (j.contains("study") && j["study"].is_string()) m.study = j["study"].get<std::string>();
  if (j.contains("family") && j["family"].is_string()) m.family = j["family"].get<std::string>();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string where = path + ": runs[" + std::to_string(i) + "]";
    ManifestRun r;
    r.tag = json_get<std::string>(runs[i], "tag", where);
    r.d = json_get<double>(runs[i], "d", where);
    r.dir = json_get<std::string>(runs[i], "dir", where);
    if (!(r.d > 0))
      throw InputError(where + ": key d = " + core::number_text(r.d, 4) + ": must be > 0");
    m.runs.push_back(r);
  }
  if (j.contains("fig1")) {
    const auto f1 = j["fig1"];
    if (!f1.is_array()) throw InputError(path + ": key fig1: must be an array");
    for (std::size_t i = 0; i < f1.size(); ++i) {
      const std::string where = path + ": fig1[" + std::to_string(i) + "]";
      m.fig1.push_back(
          {json_get<double>(f1[i], "d", where), 0, json_get<std::string>(f1[i], "dir", where)});
    }
  }
  return m;
}

}  // namespace io
