// Strict reading of JSON parameter files. Every accessor validates type and range and throws
// InputError naming the file, the key (as a path like "system.floor.A"), the value and the
// allowed range; finish() rejects keys that were never read (typos are errors, not defaults).
// A reader that gives the root object its Keys (the keys every object of the file may hold) has
// the whole file checked first: every unknown key of every object is named in one message, each
// with the closest known key, before a missing or wrong value can stop the reader (a typo of a
// required key would otherwise be reported as that key missing).
#pragma once
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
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

// Parses a whole file; a syntax error names the file and the byte where it happened, or says
// what the file is when it is a pipeline file that is no JSON (a RUN.h5: file_kind.h).
nlohmann::json parse_json_file(const std::string& file);

// The keys a JSON value may hold: a leaf (any value, or a free-form object such as provenance:
// not checked), an object of known keys (each with the Keys of its value), or an object whose
// members have any name (a study's families) and each the same Keys. The Keys of an object also
// apply to each object in an array value (the runs of a manifest).
class Keys {
 public:
  Keys() = default;
  Keys(std::initializer_list<std::pair<const std::string, Keys>> known);
  static Keys each(Keys member);
  // The Keys of an object's member `key`, nullptr when the object has no such key; a leaf knows
  // every key (nothing below it is checked).
  const Keys* find(const std::string& key) const;
  bool checked() const { return known_ || each_; }
  std::vector<std::string> names() const;  // the known keys, sorted ({} for each() and leaves)
  // This object's keys and those of `more` (`more`'s Keys where both have a key).
  Keys with(const Keys& more) const;

 private:
  std::shared_ptr<const std::map<std::string, Keys>> known_;
  std::shared_ptr<const Keys> each_;
};

// Every key in `value` (and in its objects, as deep as `keys` describes them) that `keys` does
// not know, each as "key a.b.c: unknown key (did you mean \"d\"?)" below `path`.
std::vector<std::string> unknown_keys(const nlohmann::json& value, const Keys& keys,
                                      const std::string& path = "");

// The known key closest to `key` by edit distance (letters swapped, inserted, deleted or
// replaced; case ignored), when close enough to be a typo of it; "" otherwise.
std::string closest_key(const std::string& key, const std::vector<std::string>& known);

class JsonObject {
 public:
  // The root object of `file` with the Keys of the whole file: InputError naming every unknown
  // key of it at once (see unknown_keys). Without Keys (or with a leaf) no key is checked ahead.
  JsonObject(const nlohmann::json& value, std::string file, const Keys& keys);
  JsonObject(const nlohmann::json& value, std::string file, std::string path = "",
             Keys keys = Keys());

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
  // An array of objects (each as "key[i]", with the Keys of `key`).
  std::vector<JsonObject> objects(const std::string& key) const;
  const nlohmann::json& raw(const std::string& key) const;  // any value, marked as read
  std::vector<std::string> keys() const;

  // Throws for the keys present in the object that no accessor asked for, all in one message.
  void finish() const;

  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const;  // "file: key a.b.c"
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const nlohmann::json& get(const std::string& key) const;
  void require_listed(const std::string& key) const;
  std::vector<double> number_list(const std::string& key, Range range, bool fractions) const;
  std::string sub(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const nlohmann::json& value_;
  std::string file_;
  std::string path_;
  Keys keys_;  // what this object may hold (a leaf: not checked ahead)
  std::shared_ptr<std::set<std::string>> used_;
};

}  // namespace io
