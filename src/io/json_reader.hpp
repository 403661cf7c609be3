// The one strict JSON reading helper of the io layer, shared by the scenario reader of both
// robots (scenario.cpp, rrr_scenario.cpp): text → JSON within the limits (size, nesting,
// no duplicate keys), and a Reader that collects the first error with its key path, e.g.
// "design.l2[2]: must be a finite number in [0.001, 10] m, got 20". Internal to src/io.
#pragma once

#include "fivebar/types.hpp"

#include "io/json_value.hpp"

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>

namespace fivebar::json {

using Json = Value;

constexpr int kMaxJsonDepth = 64;  // arrays/objects inside each other (also inside "lab")

std::string num(double v);  // "%g"

// Parses text of at most `maxBytes` bytes; false with the reason for invalid JSON, nesting
// deeper than kMaxJsonDepth, a duplicate key (they would silently overwrite each other) or a
// top level that is not an object.
bool parseStrict(const std::string& text, std::size_t maxBytes, Json& j, std::string& message);

// Collects the first error; every reader returns false once an error is set.
class Reader {
 public:
  std::string error;

  bool fail(const std::string& path, const std::string& why);
  // j is an object whose keys are all in `keys`.
  bool object(const Json& j, const std::string& path, std::initializer_list<const char*> keys);
  // A number in [lo, hi]; `unit` for the message ("" for none).
  bool number(const Json& j, const std::string& path, double lo, double hi, const char* unit, double& out);
  // A number > 0 and ≤ hi.
  bool positive(const Json& j, const std::string& path, double hi, const char* unit, double& out);
  bool sign(const Json& j, const std::string& path, Sign& out);

  template <std::size_t N>
  bool numbers(const Json& j, const std::string& path, double lo, double hi, const char* unit,
               std::array<double, N>& out) {
    if (!j.is_array() || j.size() != N) return fail(path, "must be an array of " + std::to_string(N) + " numbers");
    std::array<double, N> v{};
    for (std::size_t i = 0; i < N; ++i)
      if (!number(j[i], path + "[" + std::to_string(i) + "]", lo, hi, unit, v[i])) return false;
    out = v;
    return true;
  }
  template <int N>
  bool vec(const Json& j, const std::string& path, double lo, double hi, const char* unit,
           Eigen::Matrix<double, N, 1>& out) {
    std::array<double, static_cast<std::size_t>(N)> a{};
    if (!numbers(j, path, lo, hi, unit, a)) return false;
    for (int i = 0; i < N; ++i) out[i] = a[static_cast<std::size_t>(i)];
    return true;
  }
  bool vec2(const Json& j, const std::string& path, double lo, double hi, const char* unit, Vec2& out) {
    return vec<2>(j, path, lo, hi, unit, out);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
};

}  // namespace fivebar::json
