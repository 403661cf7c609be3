// Shading of a proximity map (fivebar/proximity_map.hpp) as horizontal runs of equal band,
// and the colour of each band. Bands of width 1/kProximityBands: band 0 holds the cells
// within 0.1 of a singularity and is drawn strongest; the last is nearly transparent. A neutral
// grey–white ramp (not a hue of the lab's meanings: red, blue, purple, green, yellow), so the
// red and blue loci stay readable on top of it.
#pragma once

#include "fivebar/proximity_map.hpp"
#include "ui/theme.hpp"
#include "ui/workspace_fill.hpp"

#include <vector>

namespace fivebar::ui {

constexpr int kProximityBands = 10;

struct ShadedRun {
  Run run;        // world box of the run
  int band = 0;   // 0 … kProximityBands − 1
};

// Band of a proximity in [0, 1]; −1 for an unreachable cell.
int proximityBand(float v);
// Merges the cells of each row into runs of one band.
void shadeRuns(const ProximityGrid& g, std::vector<ShadedRun>& out);
// The colour of a band in a theme (translucent, to lie over the canvas).
ImU32 bandColour(int band, ThemeKind theme);

}  // namespace fivebar::ui
