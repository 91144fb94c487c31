#include "io/json_diff.h"

namespace io {

namespace {

void diff_into(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
               std::vector<JsonDifference>& out) {
  if (!a.is_object() || !b.is_object()) {
    if (a != b) out.push_back({path, a, b});
    return;
  }
  const auto sub = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (b.contains(it.key()))
      diff_into(it.value(), b.at(it.key()), sub(it.key()), out);
    else
      out.push_back({sub(it.key()), it.value(), nullptr, true, false});
  }
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) out.push_back({sub(it.key()), nullptr, it.value(), false, true});
}

}  // namespace

std::vector<JsonDifference> json_diff(const nlohmann::json& a, const nlohmann::json& b) {
  std::vector<JsonDifference> out;
  diff_into(a, b, "", out);
  return out;
}

std::string diff_lines(const std::vector<JsonDifference>& diff, const std::string& a_name,
                       const std::string& b_name) {
  std::string s;
  for (const auto& d : diff)
    s += "  " + (d.key.empty() ? std::string("(the whole file)") : d.key) + ": " +
         (d.in_a ? d.a.dump() : "absent") + " in " + a_name + ", " +
         (d.in_b ? d.b.dump() : "absent") + " in " + b_name + "\n";
  return s;
}

}  // namespace io
