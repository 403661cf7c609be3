// The strict JSON reading helper (json_reader.hpp).
#include "io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>
#include <utility>
#include <vector>

namespace fivebar::json {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

namespace {

// The DOM builder of nlohmann (no callback), watched for nesting and duplicate keys. The
// callback parser (Json::parse with a callback) scans the whole parent after every object,
// to drop discarded values: 30,000 events took 1.5 s to read in Release and 100 s under
// ASan. This one is linear. A handler returning false stops the parse.
class StrictSax {
 public:
  explicit StrictSax(Json& root) : dom_(root, true) {}
  bool tooDeep = false;
  std::string duplicate;

  bool null() { return dom_.null(); }
  bool boolean(bool v) { return dom_.boolean(v); }
  bool number_integer(Json::number_integer_t v) { return dom_.number_integer(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return dom_.number_unsigned(v); }
  bool number_float(Json::number_float_t v, const Json::string_t& s) { return dom_.number_float(v, s); }
  bool string(Json::string_t& v) { return dom_.string(v); }
  bool binary(Json::binary_t& v) { return dom_.binary(v); }
  bool start_object(std::size_t n) {
    keys_.emplace_back();
    return deeper() && dom_.start_object(n);
  }
  bool key(Json::string_t& k) {
    if (!keys_.back().insert(k).second) {  // the first duplicate is the one reported
      duplicate = k;
      return false;
    }
    return dom_.key(k);
  }
  bool end_object() {
    keys_.pop_back();
    --depth_;
    return dom_.end_object();
  }
  bool start_array(std::size_t n) { return deeper() && dom_.start_array(n); }
  bool end_array() {
    --depth_;
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t at, const std::string& token, const Exception& e) {
    return dom_.parse_error(at, token, e);  // throws: the message says where and why
  }

 private:
  // Bounds dump()/destruction recursion of what is built.
  bool deeper() {
    if (++depth_ > kMaxJsonDepth) tooDeep = true;
    return !tooDeep;
  }
  nlohmann::detail::json_sax_dom_parser<Json> dom_;
  std::vector<std::unordered_set<std::string>> keys_;
  int depth_ = 0;
};

}  // namespace

bool parseStrict(const std::string& text, std::size_t maxBytes, Json& j, std::string& message) {
  if (text.size() > maxBytes) {
    message = "scenario too large: " + std::to_string(text.size()) + " bytes > " + std::to_string(maxBytes) +
              " bytes (1 MiB)";
    return false;
  }
  Json parsed;
  StrictSax sax(parsed);
  try {
    Json::sax_parse(text, &sax);
  } catch (const Json::exception& e) {
    message = std::string("not valid JSON: ") + e.what();
    return false;
  }
  if (sax.tooDeep) { message = "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels"; return false; }
  if (!sax.duplicate.empty()) { message = "duplicate key \"" + sax.duplicate + "\""; return false; }
  if (!parsed.is_object()) { message = "(top level): must be an object"; return false; }
  j = std::move(parsed);
  return true;
}

bool Reader::fail(const std::string& path, const std::string& why) {
  if (error.empty()) error = path + ": " + why;
  return false;
}

bool Reader::object(const Json& j, const std::string& path, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return fail(path.empty() ? "(top level)" : path, "must be an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) {
      std::string list;
      for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
      return fail(join(path, it.key()), "unknown key (allowed here: " + list + ")");
    }
  }
  return true;
}

bool Reader::number(const Json& j, const std::string& path, double lo, double hi, const char* unit, double& out) {
  if (!j.is_number()) return fail(path, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
    return fail(path, "must be a finite number in [" + num(lo) + ", " + num(hi) + "]" +
                          (unit[0] ? std::string(" ") + unit : std::string()) + ", got " + num(v));
  out = v;
  return true;
}

bool Reader::positive(const Json& j, const std::string& path, double hi, const char* unit, double& out) {
  if (!j.is_number()) return fail(path, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v <= 0.0 || v > hi)
    return fail(path, "must be a finite number > 0 and ≤ " + num(hi) + " " + unit + ", got " + num(v));
  out = v;
  return true;
}

bool Reader::sign(const Json& j, const std::string& path, Sign& out) {
  if (!j.is_string() || !parseSign(j.get<std::string>().c_str(), out)) return fail(path, "must be \"+\" or \"-\"");
  return true;
}

}  // namespace fivebar::json
