#include "ui/setpoint_snap.hpp"

#include "ui/interaction.hpp"

#include <cmath>
#include <limits>

namespace fivebar::ui {

double roundToGrid(double theta1, double grid) {
  if (!(grid > 0.0) || !std::isfinite(grid) || !std::isfinite(theta1)) return theta1;
  return std::round(theta1 / grid) * grid;
}

SnappedSetpoint snapSetpoint(const Design& d, const LociSet& loci, const View2D& v, const Rect& r,
                             const Vec2& mouse, double radiusPx, double grid) {
  SnappedSetpoint out;
  const Vec2 w = v.toWorld(mouse, r);
  out.q = w;
  // The nearest joint-plane polyline says which locus was meant (kind, leg, alignment).
  double best = std::numeric_limits<double>::infinity();
  const LocusCurve* curve = nullptr;
  for (const LocusCurve& c : loci.curves) {
    if (c.plane != LociPlane::Joint || c.count == 0) continue;
    for (std::uint32_t i = 0; i + 1 < c.count || (c.count == 1 && i == 0); ++i) {
      const Vec2 a = v.toScreen(loci.points[c.begin + i], r);
      const Vec2 b = c.count == 1 ? a : v.toScreen(loci.points[c.begin + i + 1], r);
      const double dist = distanceToSegment(mouse, a, b);
      if (dist < best) { best = dist; curve = &c; }
    }
  }
  if (!curve || best > radiusPx) return out;
  const double tries[2] = {roundToGrid(w.x(), grid), w.x()};
  for (int k = 0; k < 2; ++k) {
    if (k == 1 && tries[1] == tries[0]) break;
    double theta2 = 0.0;
    LocusBranch b;
    if (!nearestLocusBranch(d, Vec2(tries[k], w.y()), curve->kind, curve->leg, b, theta2, &curve->alignment))
      continue;
    if ((v.toScreen(Vec2(tries[k], theta2), r) - mouse).norm() > kSnapMaxOffsetFactor * radiusPx) continue;
    out.q = Vec2(tries[k], theta2);
    out.onLocus = true;
    out.branch = b;
    out.rounded = k == 0 && tries[0] != w.x();
    return out;
  }
  return out;
}

}  // namespace fivebar::ui
