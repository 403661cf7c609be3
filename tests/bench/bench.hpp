// Minimal benchmark harness: each bench file registers functions that measure and
// return figures; fivebar_bench runs them all, prints one table and writes JSON.
// A figure carries its target and, where there is one, a baseline measured in the
// same run (so a ratio survives a noisy machine).
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace fivebar::bench {

struct Figure {
  std::string name;        // e.g. "sim.steps_per_s"
  double value = 0.0;
  std::string unit;        // e.g. "steps/s", "us", "ms"
  double target = 0.0;     // 0: no target
  bool higherIsBetter = false;
  std::string baselineName;  // empty: no baseline
  double baseline = 0.0;
};

using BenchFn = std::vector<Figure> (*)();
bool registerBench(const char* name, BenchFn fn);

// Seconds per call of f, best of `repeats` batches of `n` calls.
template <class F>
double secondsPerCall(F&& f, long n, int repeats = 5) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < n; ++i) f(i);
    const auto t1 = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(t1 - t0).count() / static_cast<double>(n);
    if (s < best) best = s;
  }
  return best;
}

// Keeps the optimiser from deleting a computed value.
template <class T>
inline void keep(const T& v) {
  asm volatile("" : : "g"(&v) : "memory");
}

}  // namespace fivebar::bench

#define FIVEBAR_BENCH(fn)                                                      \
  static std::vector<::fivebar::bench::Figure> fn();                           \
  static const bool fn##_registered = ::fivebar::bench::registerBench(#fn, fn); \
  static std::vector<::fivebar::bench::Figure> fn()
