#include "io/json_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/number_text.h"
#include "io/errors.h"
#include "io/file_kind.h"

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
    if (const auto kind = identify_file(file); kind != FileKind::unknown)
      throw InputError(file + " is " + kind_text(kind) + ", not a JSON file");
    throw InputError(file + ": malformed JSON: " + e.what());
  }
}

Keys::Keys(std::initializer_list<std::pair<const std::string, Keys>> known)
    : known_(std::make_shared<const std::map<std::string, Keys>>(known)) {}

Keys Keys::each(Keys member) {
  Keys k;
  k.each_ = std::make_shared<const Keys>(std::move(member));
  return k;
}

const Keys* Keys::find(const std::string& key) const {
  if (each_) return each_.get();
  if (!known_) return this;  // below a leaf nothing is checked
  const auto it = known_->find(key);
  return it == known_->end() ? nullptr : &it->second;
}

std::vector<std::string> Keys::names() const {
  std::vector<std::string> out;
  if (known_)
    for (const auto& [name, keys] : *known_) out.push_back(name);
  return out;
}

Keys Keys::with(const Keys& more) const {
  auto known = known_ ? *known_ : std::map<std::string, Keys>{};
  if (more.known_)
    for (const auto& [name, keys] : *more.known_) known.insert_or_assign(name, keys);
  Keys out;
  out.known_ = std::make_shared<const std::map<std::string, Keys>>(std::move(known));
  return out;
}

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Optimal string alignment distance: insertions, deletions, replacements and swaps of two
// neighbours, each 1 (a swap is the commonest typo: t_mesa for t_meas).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// "key a.b: unknown key (did you mean "c"?)"; `object` is the object holding the key.
std::string unknown_key_message(const std::string& path, const std::string& key,
                                const std::vector<std::string>& known,
                                const nlohmann::json& object) {
  std::string m = "key " + path + ": unknown key";
  if (const auto guess = closest_key(key, known); !guess.empty())
    m += " (did you mean \"" + guess + "\"" + (object.contains(guess) ? "" : ", which is absent") +
         "?)";
  return m;
}

void collect_unknown(const nlohmann::json& value, const Keys& keys, const std::string& path,
                     std::vector<std::string>& out) {
  if (!keys.checked()) return;
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      collect_unknown(value[i], keys, path + "[" + std::to_string(i) + "]", out);
    return;
  }
  if (!value.is_object()) return;  // the reader says what it should be
  for (auto it = value.begin(); it != value.end(); ++it) {
    const auto sub = path.empty() ? it.key() : path + "." + it.key();
    if (const Keys* k = keys.find(it.key()))
      collect_unknown(it.value(), *k, sub, out);
    else
      out.push_back(unknown_key_message(sub, it.key(), keys.names(), value));
  }
}

std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : "; ") + p;
  return s;
}

}  // namespace

std::string closest_key(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& k : known) {
    const auto d = edit_distance(lower(key), lower(k));
    if (d < best_d) best = k, best_d = d;
  }
  // Close: at most one edit per three letters (at least one), and not every letter replaced.
  const bool close = best_d <= std::max<std::size_t>(1, key.size() / 3) && best_d < key.size();
  return close ? best : "";
}

std::vector<std::string> unknown_keys(const nlohmann::json& value, const Keys& keys,
                                      const std::string& path) {
  std::vector<std::string> out;
  collect_unknown(value, keys, path, out);
  return out;
}

JsonObject::JsonObject(const nlohmann::json& value, std::string file, const Keys& keys)
    : JsonObject(value, std::move(file), "", keys) {
  if (const auto unknown = unknown_keys(value_, keys_); !unknown.empty())
    throw InputError(file_ + ": " + joined(unknown));
}

JsonObject::JsonObject(const nlohmann::json& value, std::string file, std::string path, Keys keys)
    : value_(value),
      file_(std::move(file)),
      path_(std::move(path)),
      keys_(std::move(keys)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (!value_.is_object())
    throw InputError(file_ + ": " + (path_.empty() ? "the top level" : "key " + path_) +
                     " must be a JSON object");
}

std::string JsonObject::where(const std::string& key) const {
  return file_ + ": key " + sub(key);
}

void JsonObject::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key) + ": " + message);
}

// A reader that asks for a key its Keys do not list is wrong (its file would be refused before
// the key is read): a programming error, not bad input.
void JsonObject::require_listed(const std::string& key) const {
  if (keys_.checked() && !keys_.find(key))
    throw std::logic_error(where(key) + ": read, but not listed in the reader's Keys");
}

bool JsonObject::has(const std::string& key) const {
  require_listed(key);
  return value_.contains(key);
}

const nlohmann::json& JsonObject::get(const std::string& key) const {
  require_listed(key);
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
  return JsonObject(v, file_, sub(key), *keys_.find(key));
}

std::vector<JsonObject> JsonObject::objects(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_array()) fail(key, "must be an array of JSON objects, got " + v.dump());
  std::vector<JsonObject> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!v[i].is_object()) fail(item, "must be a JSON object, got " + v[i].dump());
    out.emplace_back(v[i], file_, sub(item), *keys_.find(key));
  }
  return out;
}

std::vector<std::string> JsonObject::keys() const {
  std::vector<std::string> out;
  for (auto it = value_.begin(); it != value_.end(); ++it) out.push_back(it.key());
  return out;
}

void JsonObject::finish() const {
  // Keys known to the file but not read here belong to another scene or variant (system.L in a
  // leidenfrost run); without Keys, the keys read are the known ones.
  const std::vector<std::string> known =
      keys_.checked() ? keys_.names() : std::vector<std::string>(used_->begin(), used_->end());
  std::vector<std::string> unused;
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (used_->count(it.key())) continue;
    if (keys_.checked() && keys_.find(it.key()))
      unused.push_back("key " + sub(it.key()) +
                       ": not used here (it belongs to another scene or variant)");
    else
      unused.push_back(unknown_key_message(sub(it.key()), it.key(), known, value_));
  }
  if (!unused.empty()) throw InputError(file_ + ": " + joined(unused));
}

}  // namespace io
