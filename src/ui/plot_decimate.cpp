// M4 pixel-column decimation of plot lines (see plot_decimate.hpp).
#include "ui/plot_decimate.hpp"

#include <cmath>

namespace fivebar::ui {

void decimateColumns(const ImVec2* in, int n, float x0, float columnWidth, std::vector<ImVec2>& out) {
  const float w = columnWidth > 0.0f ? columnWidth : 1.0f;
  int i = 0;
  while (i < n) {
    const float column = std::floor((in[i].x - x0) / w);
    int j = i + 1;  // the column is [i, j)
    int lo = i, hi = i;
    while (j < n && std::floor((in[j].x - x0) / w) == column) {
      if (in[j].y < in[lo].y) lo = j;
      if (in[j].y > in[hi].y) hi = j;
      ++j;
    }
    const int last = j - 1;
    out.push_back(in[i]);
    // the extremes in the order they were drawn, each once, never repeating first or last
    const int a = lo < hi ? lo : hi, b = lo < hi ? hi : lo;
    if (a != i && a != last) out.push_back(in[a]);
    if (b != i && b != last && b != a) out.push_back(in[b]);
    if (last != i) out.push_back(in[last]);
    i = j;
  }
}

}  // namespace fivebar::ui
