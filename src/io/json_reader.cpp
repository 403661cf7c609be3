// The strict JSON reading helper (json_reader.hpp).
#include "io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace fivebar::json {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool parseStrict(const std::string& text, std::size_t maxBytes, Json& j, std::string& message) {
  if (text.size() > maxBytes) {
    message = "scenario too large: " + std::to_string(text.size()) + " bytes > " + std::to_string(maxBytes) +
              " bytes (1 MiB)";
    return false;
  }
  Json parsed;
  const ParseResult p = parse(text, kMaxJsonDepth, parsed);
  switch (p.error) {
    case ParseError::None: break;
    case ParseError::Syntax: message = "not valid JSON: " + p.message; return false;
    case ParseError::TooDeep: message = "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels"; return false;
    case ParseError::DuplicateKey: message = "duplicate key \"" + p.message + "\""; return false;
  }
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
