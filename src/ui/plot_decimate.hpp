// Pixel-column decimation of a time plot (M4: Jugel et al., "M4: A Visualization-Oriented Time
// Series Data Aggregation", VLDB 2014). A run at 20× fills the plot ring with 12,000 samples
// while a plot is a few hundred pixels wide; a line through every sample costs ~10 ms a frame
// in wasm. Per column of `columnWidth` px, the first, lowest, highest and last points (in
// their order) draw the same pixels as all of them, so at most 4 points per column remain.
#pragma once

#include <imgui.h>

#include <vector>

namespace fivebar::ui {

// Appends to `out` the M4 points of `in` (x non-decreasing, screen coordinates), columns
// counted from x0. A column with one or two points keeps them as they are.
void decimateColumns(const ImVec2* in, int n, float x0, float columnWidth, std::vector<ImVec2>& out);

}  // namespace fivebar::ui
