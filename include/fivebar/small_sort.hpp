// A stable insertion sort for short arrays (a few dozen items; a few hundred sorted once).
// For up to 16 items it is what libstdc++'s std::sort does, so the native builds keep their
// order exactly; the web build gains the same order for equal keys, and loses libc++'s
// introsort and merge-sort instantiations (~20 KB of wasm, issue 12: size).
#pragma once

#include <utility>

namespace fivebar {

// Indices, not a decremented iterator: with the latter, g++ -O1's UBSan object-size check
// reported a false "insufficient space" for a local std::array of Eigen vectors.
template <class It, class Less>
void smallSort(It first, It last, Less less) {
  const auto n = last - first;
  for (decltype(last - first) i = 1; i < n; ++i) {
    auto v = std::move(first[i]);
    auto j = i;
    for (; j > 0 && less(v, first[j - 1]); --j) first[j] = std::move(first[j - 1]);
    first[j] = std::move(v);
  }
}

}  // namespace fivebar
