// The 3-RRR's pointer logic (ui/rrr_interaction.hpp): what a press grabs, and the targets of
// the handle and bar drags (exact angles, unwrapped next to the current ones).
#include "fivebar/rrr/kinematics.hpp"
#include "ui/rrr_interaction.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
constexpr double kAngleTol = 1e-12;  // rad
constexpr double kGrabPx = 14.0;
}  // namespace

TEST_CASE("ui rrr: the handle / the platform / a bar in forward mode only / nothing") {
  const rrr::Design d;
  const rrr::InverseSolutions ik = rrr::solveInverse(d, rrr::Vec3(0.01, 0.02, 0.3));
  REQUIRE(ik.count == 8);
  const rrr::Pose& pose = ik.pose[0];
  const Rect r{Vec2(0, 0), Vec2(800, 800)};
  View2D v;
  v.center = Vec2::Zero();
  v.pixelsPerUnit = 1500.0;
  const Vec2 handle = v.toScreen(rrrRotateHandle(d, pose), r);
  CHECK(hitRrr(d, pose, true, v, r, handle, kGrabPx) == RrrHandle::Rotate);
  CHECK(hitRrr(d, pose, false, v, r, v.toScreen(pose.x.head<2>(), r), kGrabPx) == RrrHandle::Platform);
  const Vec2 midBar2 = v.toScreen(0.5 * (d.base[1] + pose.b[1]), r);
  CHECK(hitRrr(d, pose, true, v, r, midBar2, kGrabPx) == RrrHandle::Input2);
  CHECK(hitRrr(d, pose, false, v, r, midBar2, kGrabPx) == RrrHandle::None);
  CHECK(hitRrr(d, pose, true, v, r, Vec2(2, 2), kGrabPx) == RrrHandle::None);
  // the handle lies along the platform's x axis
  const Vec2 dir = (rrrRotateHandle(d, pose) - pose.x.head<2>()).normalized();
  CHECK(std::fabs(std::atan2(dir.y(), dir.x()) - 0.3) < kAngleTol);
}

TEST_CASE("ui rrr: drag targets point at the pointer and never jump a turn") {
  const rrr::Design d;
  rrr::Pose pose = rrr::solveInverse(d, rrr::Vec3(0.0, 0.0, 3.1)).pose[0];
  const double phi = pose.x.z();
  const Vec2 p = pose.x.head<2>();
  // pointer just past +π from the platform: φ continues above π instead of jumping to −π
  const double target = phi + 0.1;
  CHECK(std::fabs(rotationForHandleDrag(pose, p + Vec2(std::cos(target), std::sin(target))) - target) < kAngleTol);
  const double t2 = pose.q(1) + 0.2;
  const Vec2 a2 = d.base[1];
  CHECK(std::fabs(inputForBarDrag(d, pose, 2, a2 + 0.1 * Vec2(std::cos(t2), std::sin(t2))) - t2) < 1e-9);
  CHECK(inputForBarDrag(d, pose, 2, a2) == pose.q(1));  // at the joint itself: no change
}
