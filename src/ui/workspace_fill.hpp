// Shading of the reachable sets, as horizontal runs (ImGui fills only convex shapes):
//   workspace plane: annulus(A1; |l1−l2|, l1+l2) ∩ annulus(A2; |l4−l3|, l4+l3), exact per row;
//   joint plane: {(θ1, θ2) : |l2−l3| ≤ |B1B2| ≤ l2+l3} (forward kinematics exists), per cell.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/types.hpp"

#include <vector>

namespace fivebar::ui {

struct Run {
  double y0, y1;  // world rows [y0, y1]
  double x0, x1;  // world columns [x0, x1]
};

// Exact x-intervals of the workspace at height y (up to 4), appended to out as [x0, x1] pairs.
int workspaceIntervalsAt(const Design& d, double y, double* x0, double* x1, int max);

// Runs of the joint-plane reachable set over [lo, hi]² on an n × n grid of cells.
void jointReachableRuns(const Design& d, const Vec2& lo, const Vec2& hi, int n, std::vector<Run>& out);

}  // namespace fivebar::ui
