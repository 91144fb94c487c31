// Strict reading of JSON parameter files. Every accessor validates type and range and throws
// InputError naming the file, the key (as a path like "system.floor.A"), the value and the
// allowed range; finish() rejects keys that were never read (typos are errors, not defaults).
#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace io {

// An interval of allowed values, printed as e.g. "(0, 1]".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;
  bool contains(double v) const;
  std::string str() const;
  static Range positive() { return {0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range non_negative() { return {0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range unit_open_closed() { return {0, 1, true, false}; }  // (0, 1]
};

// "p/q" with p, q positive integers (no sign, no spaces) as p / q; nullopt for anything else.
std::optional<double> parse_fraction(const std::string& s);

// Parses a whole file; a syntax error names the file and the byte where it happened.
nlohmann::json parse_json_file(const std::string& file);

class JsonObject {
 public:
  JsonObject(const nlohmann::json& value, std::string file, std::string path = "");

  bool has(const std::string& key) const;
  double number(const std::string& key, Range range) const;
  double number_or(const std::string& key, Range range, double fallback) const;
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key, const std::vector<std::string>& allowed = {}) const;
  std::vector<double> numbers(const std::string& key, Range range) const;
  // Like numbers, but each entry may also be a fraction "p/q" of positive integers (a diameter
  // such as "1/3", which no decimal number gives exactly).
  std::vector<double> numbers_or_fractions(const std::string& key, Range range) const;
  std::vector<std::int64_t> integers(const std::string& key, std::int64_t lo,
                                     std::int64_t hi) const;
  JsonObject object(const std::string& key) const;
  const nlohmann::json& raw(const std::string& key) const;  // any value, marked as read
  std::vector<std::string> keys() const;

  // Throws for every key present in the object that no accessor asked for.
  void finish() const;

  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const;  // "file: key a.b.c"
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const nlohmann::json& get(const std::string& key) const;
  std::vector<double> number_list(const std::string& key, Range range, bool fractions) const;
  const nlohmann::json& value_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
};

}  // namespace io
