#include "ui/proximity_shading.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

int proximityBand(float v) {
  if (!(v >= 0.0f)) return -1;
  return std::min(kProximityBands - 1, static_cast<int>(v * kProximityBands));
}

void shadeRuns(const ProximityGrid& g, std::vector<ShadedRun>& out) {
  out.clear();
  if (g.nx <= 0 || g.ny <= 0) return;
  const double cw = (g.hi.x() - g.lo.x()) / g.nx, ch = (g.hi.y() - g.lo.y()) / g.ny;
  for (int j = 0; j < g.ny; ++j) {
    int start = 0, band = proximityBand(g.at(0, j));
    for (int i = 1; i <= g.nx; ++i) {
      const int b = i < g.nx ? proximityBand(g.at(i, j)) : -2;
      if (b == band) continue;
      if (band >= 0)
        out.push_back({Run{g.lo.y() + j * ch, g.lo.y() + (j + 1) * ch, g.lo.x() + start * cw, g.lo.x() + i * cw}, band});
      start = i;
      band = b;
    }
  }
}

ImU32 bandColour(int band, ThemeKind theme) {
  const double f = 1.0 - (std::clamp(band, 0, kProximityBands - 1) + 0.5) / kProximityBands;  // 1 near
  const int alpha = static_cast<int>(std::lround(12.0 + 150.0 * f * f));
  return theme == ThemeKind::Dark ? IM_COL32(255, 255, 255, alpha) : IM_COL32(20, 20, 30, alpha);
}

}  // namespace fivebar::ui
