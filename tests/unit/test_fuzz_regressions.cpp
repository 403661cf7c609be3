// Regressions found by the libFuzzer targets (tests/fuzz/); one test per finding.
#include "fivebar/ellipses.hpp"
#include "fivebar/kinetostatics.hpp"
#include "fivebar/statics.hpp"

#include <catch2/catch.hpp>

#include <limits>

using namespace fivebar;

// fuzz_kinematics: a pose whose angles alone are NaN (P, B1, B2 finite) gave a finite A, a NaN
// B, kind Serial and a Jacobian J full of NaN. kinetostatics.hpp promises kind Both,
// proximities 0 and no Jacobians for any non-finite pose.
TEST_CASE("a pose with only its angles NaN is classified both with no Jacobians") {
  const Design d;
  const ForwardSolutions fk = solveForward(d, Vec2(1.2, 2.0));
  REQUIRE(fk.count == 2);
  Pose pose = fk.pose[0];
  pose.q.x() = std::numeric_limits<double>::quiet_NaN();
  Kinetostatics k;
  computeKinetostatics(d, pose, k);
  CHECK(k.kind == SingularityKind::Both);
  CHECK_FALSE(k.J.has_value());
  CHECK_FALSE(k.Jinv.has_value());
  CHECK(k.parallelProximity == 0.0);
  CHECK(k.serialProximityMin == 0.0);
  Ellipses e;
  computeEllipses(k, e);
  CHECK_FALSE(e.defined);
  StaticsResult s;
  solveStatics(k, Vec2(1.0, 0.0), s);
  CHECK(s.result == StaticsCase::NotResistible);
  CHECK(s.tau.allFinite());
}
