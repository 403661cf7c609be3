// 3-RRR hit tests and drag targets (rrr_interaction.hpp).
#include "ui/rrr_interaction.hpp"

#include "fivebar/rrr/design.hpp"
#include "ui/interaction.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

namespace {
double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

Vec2 rrrRotateHandle(const rrr::Design& d, const rrr::Pose& pose) {
  const double reach = std::max(kRrrMinHandleMetres, kRrrHandleReach * rrr::platformCircumradius(d));
  const double phi = pose.x.z();
  return pose.x.head<2>() + reach * Vec2(std::cos(phi), std::sin(phi));
}

bool overPlatform(const rrr::Pose& pose, const View2D& v, const Rect& r, const Vec2& mouse, double radiusPx) {
  const Vec2 c0 = v.toScreen(pose.c[0], r), c1 = v.toScreen(pose.c[1], r), c2 = v.toScreen(pose.c[2], r);
  const double s0 = cross2(c1 - c0, mouse - c0), s1 = cross2(c2 - c1, mouse - c1), s2 = cross2(c0 - c2, mouse - c2);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return true;
  if ((v.toScreen(pose.x.head<2>(), r) - mouse).norm() <= radiusPx) return true;
  return distanceToSegment(mouse, c0, c1) <= radiusPx || distanceToSegment(mouse, c1, c2) <= radiusPx ||
         distanceToSegment(mouse, c2, c0) <= radiusPx;
}

RrrHandle hitRrr(const rrr::Design& d, const rrr::Pose& pose, bool forwardMode, const View2D& v, const Rect& r,
                 const Vec2& mouse, double radiusPx) {
  if ((v.toScreen(rrrRotateHandle(d, pose), r) - mouse).norm() <= radiusPx) return RrrHandle::Rotate;
  if (overPlatform(pose, v, r, mouse, radiusPx)) return RrrHandle::Platform;
  if (!forwardMode) return RrrHandle::None;
  int best = -1;
  double bestD = radiusPx;
  for (int i = 0; i < 3; ++i) {
    const double dist = distanceToSegment(mouse, v.toScreen(d.base[static_cast<std::size_t>(i)], r),
                                          v.toScreen(pose.b[static_cast<std::size_t>(i)], r));
    if (dist <= bestD) { bestD = dist; best = i; }
  }
  return best < 0 ? RrrHandle::None : static_cast<RrrHandle>(static_cast<int>(RrrHandle::Input1) + best);
}

double inputForBarDrag(const rrr::Design& d, const rrr::Pose& pose, int leg, const Vec2& world) {
  const int i = std::clamp(leg, 1, 3) - 1;
  const Vec2 v = world - d.base[static_cast<std::size_t>(i)];
  if (!(v.norm() > 0.0)) return pose.q(i);
  return unwrapNear(std::atan2(v.y(), v.x()), pose.q(i));
}

double rotationForHandleDrag(const rrr::Pose& pose, const Vec2& world) {
  const Vec2 v = world - pose.x.head<2>();
  if (!(v.norm() > 0.0)) return pose.x.z();
  return unwrapNear(std::atan2(v.y(), v.x()), pose.x.z());
}

}  // namespace fivebar::ui
