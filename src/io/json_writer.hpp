// A streaming JSON writer: keys and values appended to a string in the order they are written,
// with no document in memory. The state JSON (ui/state_json.cpp) and the scenario files
// (io/scenario.cpp) are written with it: built as nlohmann documents, they were ~90 KB of
// inlined wasm (issue 12: size).
// Its text is nlohmann's dump() — or dump(indent) for the scenario files: numbers in their
// shortest round-trip form (1.0, 1e-07), a non-finite number as null, strings with nlohmann's
// escapes (UTF-8 kept as it is; an ill-formed sequence becomes U+FFFD, as with nlohmann's
// error_handler_t::replace, so that the text is valid JSON that our reader reads back).
#pragma once

#include "fivebar/types.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace fivebar::json {

class Writer {
 public:
  // indent < 0: compact, as dump(); else one element per line, as dump(indent).
  explicit Writer(int indent = -1);
  // Inside an object: the next value's key.
  Writer& key(std::string_view k);
  Writer& beginObject();
  Writer& endObject();
  Writer& beginArray();
  Writer& endArray();
  Writer& value(double v);
  Writer& value(float v) { return value(static_cast<double>(v)); }
  Writer& value(long long v);
  Writer& value(unsigned long long v);
  Writer& value(int v) { return value(static_cast<long long>(v)); }
  Writer& value(long v) { return value(static_cast<long long>(v)); }
  Writer& value(unsigned v) { return value(static_cast<unsigned long long>(v)); }
  Writer& value(unsigned long v) { return value(static_cast<unsigned long long>(v)); }
  Writer& value(bool v);
  Writer& value(std::string_view v);
  Writer& value(const char* v) { return value(std::string_view(v)); }
  Writer& value(const std::string& v) { return value(std::string_view(v)); }
  Writer& null();
  // key(k).value(v)
  template <class T>
  Writer& field(std::string_view k, const T& v) {
    return key(k).value(v);
  }
  // An array of n numbers.
  Writer& numbers(const double* v, std::size_t n);
  template <std::size_t N>
  Writer& numbers(const std::array<double, N>& v) {
    return numbers(v.data(), N);
  }
  Writer& vec2(const Vec2& v);                       // [x, y]
  Writer& vec3(const Eigen::Vector3d& v);            // [a, b, c]
  Writer& points(const std::array<Vec2, 3>& p);      // [[x, y], [x, y], [x, y]]
  // A vector of the core as an array (an Eigen expression: vec2/vec3, it would be ambiguous).
  Writer& value(const Vec2& v) { return vec2(v); }
  Writer& value(const Eigen::Vector3d& v) { return vec3(v); }
  template <std::size_t N>
  Writer& value(const std::array<double, N>& v) {
    return numbers(v.data(), N);
  }
  // A document read earlier (json::Value) is written with json::write (json_value.hpp).
  // The text; the writer is empty afterwards. Every begin must have had its end.
  std::string take();

 private:
  void separate();  // a comma (and a new line when indenting) before an element
  void newLine(std::size_t depth);
  void quoted(std::string_view v);  // v as a JSON string
  std::string out_;
  std::vector<bool> first_;  // per open container: no element yet
  bool afterKey_ = false;
  int indent_ = -1;
};

}  // namespace fivebar::json
