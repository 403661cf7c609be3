// First identities of the position kinematics (eq. 10): FK and IK agree, labels as defined.
#include "fivebar/kinematics.hpp"

#include <catch2/catch.hpp>

using namespace fivebar;

namespace {
constexpr double kClosureTol = 1e-12;  // m, loop closure of a computed pose
}

TEST_CASE("forward kinematics of the paper's design closes the loop and labels both modes") {
  const Design d;
  const ForwardSolutions fk = solveForward(d, Vec2(1.2, 2.0));
  REQUIRE(fk.count == 2);
  for (int k = 0; k < 2; ++k) {
    CHECK(closureError(d, fk.pose[k]) < kClosureTol);
    CHECK(branchOf(d, fk.pose[k]).assembly == fk.assembly[k]);
  }
  CHECK(fk.assembly[0] == Sign::Plus);
  CHECK(fk.assembly[1] == Sign::Minus);
}

TEST_CASE("unreachable forward kinematics says why instead of returning NaN") {
  const Design d;
  const ForwardSolutions fk = solveForward(d, Vec2(kPi, 0.0));  // legs pointing apart
  CHECK(fk.count == 0);
  CHECK(fk.reach.why == Reach::TooFar);
  CHECK(fk.reach.value == Approx(0.88));
  CHECK(describe(fk.reach, true).find("l2 + l3") != std::string::npos);
}
