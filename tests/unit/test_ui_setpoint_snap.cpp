// Setpoint clicks (setpoint_snap.hpp): the click near (0.4, 3.2636) gives the exact
// point (0.4, 3.2636421918936…) to 1e-12, Alt-click keeps θ1, far clicks stay free.
#include "ui/setpoint_snap.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
constexpr double kExactTol = 1e-12;
constexpr double kPaperTheta2 = 3.2636421918936573;
const Rect kRect{Vec2(100, 50), Vec2(700, 450)};
}  // namespace

TEST_CASE("snap: a click near (0.4 — 3.2636) on the serial locus gives (0.4 — 3.26364219189…) exactly") {
  const Design d;
  LociSet loci;
  computeLoci(d, loci);
  View2D v;
  v.fit(Box{Vec2(0, 0), Vec2(kTwoPi, kTwoPi)}, kRect);
  const Vec2 click = v.toScreen(Vec2(0.4, 3.2636), kRect) + Vec2(1.0, 3.0);  // a few px off
  const SnappedSetpoint s = snapSetpoint(d, loci, v, kRect, click, 10.0, kSetpointGridRad);
  REQUIRE(s.onLocus);
  CHECK(s.branch.kind == LocusKind::Serial);
  CHECK(s.q.x() == 0.4);
  CHECK(std::fabs(s.q.y() - kPaperTheta2) < kExactTol);
  CHECK(s.rounded);
  // Alt-click: θ1 is the pointer's, θ2 still exact on the same branch.
  const SnappedSetpoint alt = snapSetpoint(d, loci, v, kRect, click, 10.0, 0.0);
  REQUIRE(alt.onLocus);
  CHECK(alt.q.x() == Approx(v.toWorld(click, kRect).x()));
  CHECK_FALSE(alt.rounded);
  double t2 = 0.0;
  REQUIRE(locusPointAt(d, alt.q.x(), alt.branch, t2));
  CHECK(std::fabs(unwrapNear(t2, alt.q.y()) - alt.q.y()) < kExactTol);
}

TEST_CASE("snap: degree mode rounds θ1 to 1 degree — a click far from every locus is free") {
  const Design d;
  LociSet loci;
  computeLoci(d, loci);
  View2D v;
  v.fit(Box{Vec2(0, 0), Vec2(kTwoPi, kTwoPi)}, kRect);
  const Vec2 click = v.toScreen(Vec2(0.4, 3.2636), kRect) + Vec2(1.0, 3.0);
  const SnappedSetpoint s = snapSetpoint(d, loci, v, kRect, click, 10.0, kSetpointGridDeg);
  REQUIRE(s.onLocus);
  CHECK(std::fabs(s.q.x() * 180.0 / kPi - std::round(s.q.x() * 180.0 / kPi)) < 1e-9);
  const Vec2 far = v.toScreen(Vec2(1.2, 2.0), kRect);  // the regular pose of Fig. 2a
  const SnappedSetpoint f = snapSetpoint(d, loci, v, kRect, far, 10.0, kSetpointGridRad);
  CHECK_FALSE(f.onLocus);
  CHECK((f.q - v.toWorld(far, kRect)).norm() == 0.0);
  CHECK(roundToGrid(0.412, 0.05) == 0.4);
  CHECK(roundToGrid(0.412, 0.0) == 0.412);
}
