#include "ui/interaction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fivebar::ui {

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

MechanismHandle hitMechanism(const Design& d, const Pose& s, bool inverseMode, const View2D& v,
                             const Rect& r, const Vec2& mouse, double radiusPx) {
  if (!r.contains(mouse)) return MechanismHandle::None;
  if (inverseMode) {
    return (v.toScreen(s.p, r) - mouse).norm() <= radiusPx ? MechanismHandle::P : MechanismHandle::None;
  }
  const Vec2 a1 = v.toScreen(Vec2(0, 0), r), a2 = v.toScreen(Vec2(d.l5, 0), r);
  const Vec2 b1 = v.toScreen(s.b1, r), b2 = v.toScreen(s.b2, r);
  const double d1 = distanceToSegment(mouse, a1, b1), d4 = distanceToSegment(mouse, a2, b2);
  // Near the base joints the bar is hard to turn precisely: require a little distance.
  const bool ok1 = d1 <= radiusPx && (mouse - a1).norm() > 0.5 * radiusPx;
  const bool ok4 = d4 <= radiusPx && (mouse - a2).norm() > 0.5 * radiusPx;
  if (ok1 && (!ok4 || d1 <= d4)) return MechanismHandle::Link1;
  if (ok4) return MechanismHandle::Link4;
  return MechanismHandle::None;
}

Vec2 inputsForLinkDrag(const Design& d, const Pose& s, MechanismHandle h, const Vec2& w) {
  Vec2 q = s.q;
  if (h == MechanismHandle::Link1 && w.norm() > 0.0) {
    q.x() = unwrapNear(std::atan2(w.y(), w.x()), s.q.x());
  } else if (h == MechanismHandle::Link4) {
    const Vec2 rel = w - Vec2(d.l5, 0.0);
    if (rel.norm() > 0.0) q.y() = unwrapNear(std::atan2(rel.y(), rel.x()), s.q.y());
  }
  return q;
}

bool snapToLocus(const Design& d, const LociSet& loci, const View2D& v, const Rect& r, const Vec2& mouse,
                 double radiusPx, Vec2& out, LocusKind& kind) {
  // The nearest joint-plane curve vertex/segment decides which locus was meant ...
  double best = std::numeric_limits<double>::infinity();
  const LocusCurve* bestCurve = nullptr;
  Vec2 bestPoint = Vec2::Zero();
  for (const LocusCurve& c : loci.curves) {
    if (c.plane != LociPlane::Joint || c.count == 0) continue;
    for (std::uint32_t i = 0; i + 1 < c.count || (c.count == 1 && i == 0); ++i) {
      const Vec2 a = v.toScreen(loci.points[c.begin + i], r);
      const Vec2 b = c.count == 1 ? a : v.toScreen(loci.points[c.begin + i + 1], r);
      const double dist = distanceToSegment(mouse, a, b);
      if (dist < best) {
        best = dist;
        bestCurve = &c;
        bestPoint = loci.points[c.begin + i];
      }
    }
  }
  if (!bestCurve || best > radiusPx) return false;
  // ... and the core's closed form gives the exact singular θ2 on the click's θ1.
  const Vec2 w = v.toWorld(mouse, r);
  double theta2 = 0.0;
  if (!singularTheta2(d, w.x(), bestCurve->kind, bestCurve->leg, bestCurve->alignment, w.y(), theta2)) {
    return false;
  }
  theta2 = unwrapNear(theta2, w.y());
  if ((v.toScreen(Vec2(w.x(), theta2), r) - mouse).norm() > 3.0 * radiusPx) {
    (void)bestPoint;
    return false;  // the locus is steep here: the exact point on this θ1 is too far away
  }
  out = Vec2(w.x(), theta2);
  kind = bestCurve->kind;
  return true;
}

double wheelZoomFactor(double wheel) {
  if (!std::isfinite(wheel)) return 1.0;
  return std::pow(kWheelZoomStep, std::clamp(wheel, -10.0, 10.0));
}

}  // namespace fivebar::ui
