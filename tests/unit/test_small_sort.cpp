// smallSort (small_sort.hpp): sorted, stable, and the same order as std::stable_sort, on
// random short arrays full of equal keys; findSingularTheta2's list comes out sorted.
#include "fivebar/loci.hpp"
#include "fivebar/small_sort.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>
#include <utility>
#include <vector>

using namespace fivebar;

TEST_CASE("smallSort: the order of std::stable_sort, equal keys kept in place") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> len(0, 24), key(0, 5);
  int withTies = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::pair<int, int>> v(static_cast<std::size_t>(len(rng)));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = {key(rng), static_cast<int>(i)};  // second = arrival
    auto expected = v;
    const auto byKey = [](const std::pair<int, int>& a, const std::pair<int, int>& b) { return a.first < b.first; };
    std::stable_sort(expected.begin(), expected.end(), byKey);
    smallSort(v.begin(), v.end(), byKey);
    REQUIRE(v == expected);
    for (std::size_t i = 1; i < v.size(); ++i) withTies += v[i].first == v[i - 1].first ? 1 : 0;
  }
  CHECK(withTies > 1000);  // the trials did test stability
}

TEST_CASE("smallSort: findSingularTheta2 lists its θ2 in increasing order") {
  const Design d;  // the paper's
  int seen = 0;
  for (int k = 0; k < 64; ++k) {
    SingularSetpoints s;
    findSingularTheta2(d, -kPi + kTwoPi * k / 64.0, s);
    for (int i = 1; i < s.count; ++i) CHECK(s.item[i - 1].theta2 <= s.item[i].theta2);
    seen += s.count;
  }
  CHECK(seen > 64);
}
