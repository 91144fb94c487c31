// What differs between two JSON documents, key by key (scale's report of a RUN.json edited by
// hand against the one it would write).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace io {

struct JsonDifference {
  std::string key;      // as "system.floor.A" ("" for the whole document)
  nlohmann::json a, b;  // the two values (null where that side has no such key)
  bool in_a = true, in_b = true;
};

// Every key path at which `a` and `b` differ: objects are compared key by key (the keys of both,
// in order), any other value (a number, a string, an array) as a whole. Empty when a == b.
std::vector<JsonDifference> json_diff(const nlohmann::json& a, const nlohmann::json& b);

// One line per difference, "  system.r: 0.85 in <a_name>, 0.9 in <b_name>" ("absent" for a key
// one side lacks), each line ending in a newline.
std::string diff_lines(const std::vector<JsonDifference>& diff, const std::string& a_name,
                       const std::string& b_name);

}  // namespace io
