// A stable insertion sort for short arrays (a few dozen items; a few hundred sorted once).
// For up to 16 items it is what libstdc++'s std::sort does, so the native builds keep their
// order exactly; the web build gains the same order for equal keys, and loses libc++'s
// introsort and merge-sort instantiations (~20 KB of wasm, issue 12: size).
#pragma once

#include <utility>

namespace fivebar {

template <class It, class Less>
void smallSort(It first, It last, Less less) {
  for (It i = first; i != last; ++i) {
    auto v = std::move(*i);
    It j = i;
    for (; j != first && less(v, *(j - 1)); --j) *j = std::move(*(j - 1));
    *j = std::move(v);
  }
}

}  // namespace fivebar
