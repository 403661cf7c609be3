// Tick layout of a plot axis: the finest "nice" step (1, 2, 5 × 10^k) whose labels, measured
// by the caller (ImGui::CalcTextSize in the UI, a fixed width in tests), do not overlap.
// Pure logic, unit tested.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace fivebar::ui {

struct Tick {
  double value = 0.0;
  double pos = 0.0;  // px along the axis from the `lo` end
  std::string label;
  double extent = 0.0;  // label size along the axis, px
};

// Ticks for values [lo, hi] drawn over `lengthPx` px; `measure(label)` gives a label's size
// along the axis in px; adjacent labels keep ≥ gapPx between them. `valueScale` multiplies
// the value for the label only (rad → ° for instance). At most maxTicks ticks.
std::vector<Tick> layoutTicks(double lo, double hi, double lengthPx,
                              const std::function<double(const std::string&)>& measure, double gapPx,
                              int maxTicks = 12);

// The label of value v on a grid of step `step`: just enough decimals to tell steps apart.
std::string tickLabel(double v, double step);

}  // namespace fivebar::ui
