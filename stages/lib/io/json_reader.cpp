#include "io/json_reader.h"

#include <cmath>
#include <fstream>

#include "core/number_text.h"
#include "io/errors.h"

namespace io {

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::str() const {
  return std::string(lo_open ? "(" : "[") + (std::isinf(lo) ? "-inf" : core::number_text(lo)) +
         ", " + (std::isinf(hi) ? "inf" : core::number_text(hi)) + (hi_open ? ")" : "]");
}

nlohmann::json parse_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw InputError(file + ": malformed JSON: " + e.what());
  }
}

JsonObject::JsonObject(const nlohmann::json& value, std::string file, std::string path)
    : value_(value),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (!value_.is_object())
    throw InputError(file_ + ": " + (path_.empty() ? "the top level" : "key " + path_) +
                     " must be a JSON object");
}

std::string JsonObject::where(const std::string& key) const {
  return file_ + ": key " + (path_.empty() ? key : path_ + "." + key);
}

void JsonObject::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key) + ": " + message);
}

bool JsonObject::has(const std::string& key) const {
  return value_.contains(key);
}

const nlohmann::json& JsonObject::get(const std::string& key) const {
  if (!value_.contains(key)) fail(key, "missing (required)");
  used_->insert(key);
  return value_.at(key);
}

const nlohmann::json& JsonObject::raw(const std::string& key) const {
  return get(key);
}

double JsonObject::number(const std::string& key, Range range) const {
  const auto& v = get(key);
  if (!v.is_number()) fail(key, "must be a number, got " + v.dump());
  const double x = v.get<double>();
  if (!range.contains(x))
    fail(key, "value " + core::number_text(x) + " is outside the allowed range " + range.str());
  return x;
}

double JsonObject::number_or(const std::string& key, Range range, double fallback) const {
  return has(key) ? number(key, range) : fallback;
}

std::int64_t JsonObject::integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
  const auto& v = get(key);
  if (!v.is_number_integer()) fail(key, "must be an integer, got " + v.dump());
  const auto x = v.get<std::int64_t>();
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
    fail(key, "value " + v.dump() + " is outside the allowed range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  if (x < lo || x > hi)
    fail(key, "value " + std::to_string(x) + " is outside the allowed range [" +
                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool JsonObject::boolean(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_boolean()) fail(key, "must be true or false, got " + v.dump());
  return v.get<bool>();
}

std::string JsonObject::string(const std::string& key,
                               const std::vector<std::string>& allowed) const {
  const auto& v = get(key);
  if (!v.is_string()) fail(key, "must be a string, got " + v.dump());
  auto s = v.get<std::string>();
  if (!allowed.empty()) {
    for (const auto& a : allowed)
      if (a == s) return s;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    fail(key, "value \"" + s + "\" is not one of " + list);
  }
  return s;
}

std::vector<double> JsonObject::numbers(const std::string& key, Range range) const {
  return number_list(key, range, false);
}

std::vector<double> JsonObject::numbers_or_fractions(const std::string& key, Range range) const {
  return number_list(key, range, true);
}

std::vector<double> JsonObject::number_list(const std::string& key, Range range,
                                            bool fractions) const {
  const auto& v = get(key);
  const std::string what =
      fractions ? "a number or a fraction \"p/q\" of positive integers" : "a number";
  if (!v.is_array() || v.empty())
    fail(key, std::string("must be a non-empty array of ") +
                  (fractions ? "numbers or fractions" : "numbers"));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    std::optional<double> x;
    if (v[i].is_number()) x = v[i].get<double>();
    if (fractions && v[i].is_string()) x = parse_fraction(v[i].get<std::string>());
    if (!x) fail(item, "must be " + what + ", got " + v[i].dump());
    if (!range.contains(*x))
      fail(item, "value " + core::number_text(*x) + " is outside the allowed range " + range.str());
    out.push_back(*x);
  }
  return out;
}

std::optional<double> parse_fraction(const std::string& s) {
  const auto slash = s.find('/');
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 15 && t[0] != '0' &&
           t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash == std::string::npos) return std::nullopt;
  const std::string p = s.substr(0, slash), q = s.substr(slash + 1);
  if (!digits(p) || !digits(q)) return std::nullopt;
  return std::stod(p) / std::stod(q);
}

std::vector<std::int64_t> JsonObject::integers(const std::string& key, std::int64_t lo,
                                               std::int64_t hi) const {
  const auto& v = get(key);
  if (!v.is_array() || v.empty()) fail(key, "must be a non-empty array of integers");
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!v[i].is_number_integer()) fail(item, "must be an integer, got " + v[i].dump());
    const auto x = v[i].get<std::int64_t>();
    if (x < lo || x > hi)
      fail(item, "value " + std::to_string(x) + " is outside the allowed range [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out.push_back(x);
  }
  return out;
}

JsonObject JsonObject::object(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_object()) fail(key, "must be a JSON object, got " + v.dump());
  return JsonObject(v, file_, path_.empty() ? key : path_ + "." + key);
}

std::vector<std::string> JsonObject::keys() const {
  std::vector<std::string> out;
  for (auto it = value_.begin(); it != value_.end(); ++it) out.push_back(it.key());
  return out;
}

void JsonObject::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it)
    if (!used_->count(it.key())) fail(it.key(), "unknown key (check its spelling)");
}

}  // namespace io
