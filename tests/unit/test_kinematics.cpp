// Identities of the position kinematics (eq. 10) at thousands of configurations, and the
// hardened edge cases (indeterminate, NaN).
#include "fivebar/kinematics.hpp"

#include "kin_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kPosTol = 1e-12;   // m
constexpr double kAngleTol = 1e-9;  // rad (IK angles of a pose 1e-12 m from a fold lose digits)
constexpr int kRandomPoses = 5000;
}  // namespace

TEST_CASE("FK(IK(P)) = P and IK(FK(q)) contains q / with labels / at thousands of configurations") {
  std::mt19937 rng(21);
  for (int design = 0; design < 3; ++design) {
    const Design d = design == 0 ? Design{} : randomDesign(rng);
    for (const Pose& s : randomPoses(d, kRandomPoses, 100 + design)) {
      const Branch b = branchOf(d, s);
      const InverseSolutions ik = solveInverse(d, s.p);
      REQUIRE(ik.count >= 1);
      bool found = false;
      for (int k = 0; k < ik.count; ++k) {
        const Pose& c = ik.pose[k];
        CHECK(closureError(d, c) < kPosTol);
        CHECK(c.q.x() >= 0.0);
        CHECK(c.q.x() < kTwoPi);
        if (std::fabs(unwrapNear(c.q.x(), s.q.x()) - s.q.x()) < kAngleTol &&
            std::fabs(unwrapNear(c.q.y(), s.q.y()) - s.q.y()) < kAngleTol) {
          found = true;
          CHECK(ik.working1[k] == b.working1);
          CHECK(ik.working2[k] == b.working2);
        }
        // FK of each IK solution gives P back, on the branch with that pose's assembly label.
        const ForwardSolutions fk = solveForward(d, c.q);
        bool back = false;
        for (int j = 0; j < fk.count; ++j) back = back || (fk.pose[j].p - s.p).norm() < kPosTol * 100;
        CHECK(back);
      }
      CHECK(found);
    }
  }
}

TEST_CASE("IK at P = A1 with l1 = l2 is indeterminate with a clear message (not 'too close')") {
  const Design d;  // l1 = l2 = 0.2
  const InverseSolutions ik = solveInverse(d, Vec2(0.0, 0.0));
  CHECK(ik.count == 0);
  CHECK(ik.reach.why == Reach::Indeterminate);
  CHECK(ik.reach.leg == 1);
  CHECK(describe(ik.reach, false).find("any value") != std::string::npos);
  // With l1 ≠ l2 it is a genuine "too close".
  Design e = d;
  e.l2 = 0.15;
  const InverseSolutions ik2 = solveInverse(e, Vec2(0.0, 0.0));
  CHECK(ik2.reach.why == Reach::TooClose);
}

TEST_CASE("FK with B1 = B2 and l2 = l3 is indeterminate") {
  Design d;
  d.l5 = 0.2;  // then θ1 = π/3, θ2 = 2π/3 put B1 = B2 = (0.1, 0.1732)
  const ForwardSolutions fk = solveForward(d, Vec2(kPi / 3.0, 2.0 * kPi / 3.0));
  CHECK(fk.count == 0);
  CHECK(fk.reach.why == Reach::Indeterminate);
  CHECK(describe(fk.reach, true).find("indeterminate") != std::string::npos);
}

TEST_CASE("NaN and infinite inputs give no solutions and a reason / never NaN") {
  const Design d;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(solveForward(d, Vec2(nan, 1.0)).reach.why == Reach::NotFinite);
  CHECK(solveForward(d, Vec2(1.0, inf)).count == 0);
  CHECK(solveInverse(d, Vec2(nan, 0.1)).reach.why == Reach::NotFinite);
  CHECK(solveInverse(d, Vec2(5.0, 0.1)).reach.why == Reach::TooFar);
}
