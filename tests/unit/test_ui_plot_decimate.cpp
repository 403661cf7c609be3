// M4 pixel-column decimation (ui/plot_decimate.hpp): each column keeps its first, lowest,
// highest and last points in order, so the drawn pixels are those of the full line.
#include "ui/plot_decimate.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

using fivebar::ui::decimateColumns;

TEST_CASE("plot decimation: at most four points a column with the same extremes") {
  std::vector<ImVec2> in;
  for (int i = 0; i < 12000; ++i) {  // 12,000 samples over 300 px, a noisy sine
    const float x = 10.0f + 300.0f * static_cast<float>(i) / 12000.0f;
    in.push_back(ImVec2(x, 100.0f + 50.0f * std::sin(0.05f * static_cast<float>(i)) + static_cast<float>((i * 7919) % 13)));
  }
  std::vector<ImVec2> out;
  decimateColumns(in.data(), static_cast<int>(in.size()), 10.0f, 1.0f, out);
  REQUIRE(out.size() <= 4 * 300);
  REQUIRE(out.size() >= 2 * 300);
  // the same first and last point, x never decreasing
  REQUIRE(out.front().x == in.front().x);
  REQUIRE(out.front().y == in.front().y);
  REQUIRE(out.back().x == in.back().x);
  REQUIRE(out.back().y == in.back().y);
  for (std::size_t i = 1; i < out.size(); ++i) REQUIRE(out[i].x >= out[i - 1].x);
  // per column: the same lowest and highest y
  std::map<int, std::pair<float, float>> full, kept;
  auto add = [](std::map<int, std::pair<float, float>>& m, const ImVec2& p) {
    const int c = static_cast<int>(std::floor(p.x - 10.0f));
    auto it = m.find(c);
    if (it == m.end()) m[c] = {p.y, p.y};
    else it->second = {std::min(it->second.first, p.y), std::max(it->second.second, p.y)};
  };
  for (const ImVec2& p : in) add(full, p);
  for (const ImVec2& p : out) add(kept, p);
  REQUIRE(full == kept);
}

TEST_CASE("plot decimation: sparse points pass through unchanged") {
  std::vector<ImVec2> in;
  for (int i = 0; i < 50; ++i) in.push_back(ImVec2(3.0f * static_cast<float>(i), static_cast<float>(i % 5)));
  std::vector<ImVec2> out;
  decimateColumns(in.data(), static_cast<int>(in.size()), 0.0f, 1.0f, out);
  REQUIRE(out.size() == in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    REQUIRE(out[i].x == in[i].x);
    REQUIRE(out[i].y == in[i].y);
  }
  out.clear();
  decimateColumns(in.data(), 0, 0.0f, 1.0f, out);
  REQUIRE(out.empty());
}
