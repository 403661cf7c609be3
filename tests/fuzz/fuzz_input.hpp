// Shared by the libFuzzer targets: turns the fuzz bytes into doubles, integers and signs.
// A double is one tag byte and then, by tag, either 8 raw bytes (any bit pattern: NaN, ±inf,
// subnormals, 1e308), a special value (0, −0, the length bounds, the paper's lengths, ...)
// or a 4-byte fraction scaled into a range, so the fuzzer reaches valid designs and deep
// code paths often while every value of a double stays possible. Out of bytes → 0.
#pragma once

#include "fivebar/kinematics.hpp"
#include "fivebar/types.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace fivebar::fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
    return v;
  }

  // A double in [lo, hi] most of the time, anything at all some of the time.
  double real(double lo, double hi) {
    const std::uint8_t tag = byte();
    switch (tag % 8) {
      case 0: {  // raw bits
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        return v;
      }
      case 1: return special(byte());
      default: {  // 4-byte fraction in [lo, hi]
        const double u = static_cast<double>(u32()) / 4294967295.0;
        return lo + (hi - lo) * u;
      }
    }
  }

  Vec2 vec2(double lo, double hi) {
    const double x = real(lo, hi);
    return Vec2(x, real(lo, hi));
  }

  Sign sign() {
    switch (byte() % 3) {
      case 0: return Sign::Plus;
      case 1: return Sign::Minus;
      default: return Sign::Zero;
    }
  }

  Branch branch() {
    Branch b;
    b.assembly = sign();
    b.working1 = sign();
    b.working2 = sign();
    return b;
  }

 private:
  static double special(std::uint8_t k) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double table[] = {0.0, -0.0, 1.0, -1.0, 0.2, 0.48, 1e-3, 10.0, 1e-300, -1e-300,
                            5e-324, 1e300, -1e300, kInf, -kInf,
                            std::numeric_limits<double>::quiet_NaN(), kPi, kTwoPi, 1e9, -1e9,
                            1e3, 1e6, 0.4, 0.0999999999999};
    return table[k % (sizeof table / sizeof table[0])];
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

inline bool finite(double v) { return std::isfinite(v); }
template <class M>
bool finite(const Eigen::MatrixBase<M>& m) {
  return m.allFinite();
}
inline bool finite(const Pose& p) { return p.q.allFinite() && p.p.allFinite() && p.b1.allFinite() && p.b2.allFinite(); }

// A broken invariant: print it and abort, so libFuzzer records the input as a crash.
[[noreturn]] inline void fail(const char* what, const char* file, int line, const char* detail = "") {
  std::fprintf(stderr, "fuzz invariant broken at %s:%d: %s %s\n", file, line, what, detail);
  std::abort();
}

}  // namespace fivebar::fuzz

#define FUZZ_CHECK(cond) ((cond) ? static_cast<void>(0) : ::fivebar::fuzz::fail(#cond, __FILE__, __LINE__))
// Same, printing a std::string detail (e.g. a Check's message) when it fails.
#define FUZZ_CHECK_MSG(cond, detail) \
  ((cond) ? static_cast<void>(0) : ::fivebar::fuzz::fail(#cond, __FILE__, __LINE__, std::string(detail).c_str()))
