// json::Writer (json_writer.hpp): JSON text as nlohmann's dump() or dump(indent) writes it. Numbers go
// through nlohmann's own shortest round-trip formatting, so a value reads the same in both.
#include "io/json_writer.hpp"

#include "io/utf8.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace fivebar::json {

Writer::Writer(int indent) : indent_(indent) { out_.reserve(4096); }

void Writer::newLine(std::size_t depth) {
  out_ += '\n';
  out_.append(depth * static_cast<std::size_t>(indent_), ' ');
}

void Writer::separate() {
  if (afterKey_) {  // the value of a key: the key wrote the comma
    afterKey_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    if (indent_ >= 0) newLine(first_.size());
  }
}

Writer& Writer::key(std::string_view k) {
  separate();
  quoted(k);
  out_ += indent_ >= 0 ? ": " : ":";
  afterKey_ = true;
  return *this;
}

Writer& Writer::beginObject() {
  separate();
  out_ += '{';
  first_.push_back(true);
  return *this;
}

Writer& Writer::endObject() {
  assert(!first_.empty());
  const bool empty = first_.back();
  first_.pop_back();
  if (indent_ >= 0 && !empty) newLine(first_.size());  // "{}" and "[]" stay on their line
  out_ += '}';
  return *this;
}

Writer& Writer::beginArray() {
  separate();
  out_ += '[';
  first_.push_back(true);
  return *this;
}

Writer& Writer::endArray() {
  assert(!first_.empty());
  const bool empty = first_.back();
  first_.pop_back();
  if (indent_ >= 0 && !empty) newLine(first_.size());  // "{}" and "[]" stay on their line
  out_ += ']';
  return *this;
}

Writer& Writer::value(double v) {
  separate();
  if (!std::isfinite(v)) {
    out_ += "null";  // as nlohmann writes NaN and ±inf
    return *this;
  }
  std::array<char, 64> buf{};
  char* end = nlohmann::detail::to_chars(buf.data(), buf.data() + buf.size(), v);
  out_.append(buf.data(), static_cast<std::size_t>(end - buf.data()));
  return *this;
}

Writer& Writer::value(long long v) {
  separate();
  out_ += std::to_string(v);
  return *this;
}

Writer& Writer::value(unsigned long long v) {
  separate();
  out_ += std::to_string(v);
  return *this;
}

Writer& Writer::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  return *this;
}

Writer& Writer::value(std::string_view v) {
  separate();
  quoted(v);
  return *this;
}

void Writer::quoted(std::string_view v) {
  out_ += '"';
  const auto* const end = reinterpret_cast<const unsigned char*>(v.data() + v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const char ch = v[i];
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x80) {  // UTF-8 as it is; an ill-formed sequence as U+FFFD, as nlohmann's replace does
      const utf8::Sequence q = utf8::scan(reinterpret_cast<const unsigned char*>(v.data() + i), end);
      if (q.wellFormed) out_.append(v.data() + i, q.length);
      else out_ += utf8::kReplacement;
      i += q.length - 1;
      continue;
    }
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\b': out_ += "\\b"; break;
      case '\f': out_ += "\\f"; break;
      case '\n': out_ += "\\n"; break;
      case '\r': out_ += "\\r"; break;
      case '\t': out_ += "\\t"; break;
      default:
        if (c < 0x20) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(c));
          out_ += esc;
        } else {
          out_ += ch;
        }
    }
  }
  out_ += '"';
}

Writer& Writer::null() {
  separate();
  out_ += "null";
  return *this;
}

Writer& Writer::numbers(const double* v, std::size_t n) {
  beginArray();
  for (std::size_t i = 0; i < n; ++i) value(v[i]);
  return endArray();
}

Writer& Writer::vec2(const Vec2& v) { return beginArray().value(v.x()).value(v.y()).endArray(); }

Writer& Writer::vec3(const Eigen::Vector3d& v) { return beginArray().value(v(0)).value(v(1)).value(v(2)).endArray(); }

Writer& Writer::points(const std::array<Vec2, 3>& p) {
  beginArray();
  for (const Vec2& v : p) vec2(v);
  return endArray();
}

std::string Writer::take() {
  assert(first_.empty() && !afterKey_);
  std::string s = std::move(out_);
  out_.clear();
  return s;
}

}  // namespace fivebar::json
