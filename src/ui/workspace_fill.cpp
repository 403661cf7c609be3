#include "ui/workspace_fill.hpp"

#include "fivebar/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

namespace {
// Intervals of |(x, y) − (cx, 0)| ∈ [rIn, rOut] on the row y: 0, 1 or 2 intervals.
int annulusRow(double cx, double rIn, double rOut, double y, double* a, double* b) {
  if (std::fabs(y) > rOut) return 0;
  const double outer = std::sqrt(rOut * rOut - y * y);
  if (std::fabs(y) >= rIn) {
    a[0] = cx - outer; b[0] = cx + outer;
    return 1;
  }
  const double inner = std::sqrt(rIn * rIn - y * y);
  a[0] = cx - outer; b[0] = cx - inner;
  a[1] = cx + inner; b[1] = cx + outer;
  return 2;
}
}  // namespace

int workspaceIntervalsAt(const Design& d, double y, double* x0, double* x1, int max) {
  double a1[2], b1[2], a2[2], b2[2];
  const int n1 = annulusRow(0.0, std::fabs(d.l1 - d.l2), d.l1 + d.l2, y, a1, b1);
  const int n2 = annulusRow(d.l5, std::fabs(d.l4 - d.l3), d.l4 + d.l3, y, a2, b2);
  int n = 0;
  for (int i = 0; i < n1; ++i)
    for (int j = 0; j < n2; ++j) {
      const double lo = std::max(a1[i], a2[j]), hi = std::min(b1[i], b2[j]);
      if (lo < hi && n < max) { x0[n] = lo; x1[n] = hi; ++n; }
    }
  return n;
}

void jointReachableRuns(const Design& d, const Vec2& lo, const Vec2& hi, int n, std::vector<Run>& out) {
  out.clear();
  if (n <= 0) return;
  const double far = d.l2 + d.l3, near = std::fabs(d.l2 - d.l3);
  const double cw = (hi.x() - lo.x()) / n, ch = (hi.y() - lo.y()) / n;
  for (int j = 0; j < n; ++j) {
    const double t2 = lo.y() + (j + 0.5) * ch;
    const Vec2 b2 = jointB2(d, t2);
    int start = -1;
    for (int i = 0; i <= n; ++i) {
      bool in = false;
      if (i < n) {
        const double D = (b2 - jointB1(d, lo.x() + (i + 0.5) * cw)).norm();
        in = D <= far && D >= near;
      }
      if (in && start < 0) start = i;
      if (!in && start >= 0) {
        out.push_back({lo.y() + j * ch, lo.y() + (j + 1) * ch, lo.x() + start * cw, lo.x() + i * cw});
        start = -1;
      }
    }
  }
}

}  // namespace fivebar::ui
