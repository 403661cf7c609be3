// Branch-keeping continuation and the drag helper (continuation.hpp).
#include "fivebar/continuation.hpp"

#include "fivebar/loci.hpp"
#include "kin_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kEdgeTol = 1e-9;    // rad or m: where the drag stops vs the exact edge
constexpr double kJumpFactor = 3.0;  // |ΔP| ≤ this·|J|·|Δq| + slack: no branch jump
constexpr double kPosTol = 1e-12;    // m

Pose poseOn(const Design& d, const Vec2& q, Sign assembly) {
  const ForwardSolutions fk = solveForward(d, q);
  for (int k = 0; k < fk.count; ++k)
    if (fk.assembly[k] == assembly) return fk.pose[k];
  return Pose{};
}
}  // namespace

TEST_CASE("FK mode keeps the assembly mode and reports a serial crossing (theta1 = 0.4)") {
  const Design d;
  const Pose start = poseOn(d, Vec2(0.4, 3.0), Sign::Plus);
  Branch b = branchOf(d, start);
  REQUIRE(b.assembly == Sign::Plus);
  KinematicStep r;
  continueForward(d, start, b, Vec2(0.4, 3.5), r);  // crosses θ2 = 3.263642 (leg 1 extended)
  CHECK(r.status == StepStatus::CrossedSingularity);
  CHECK(r.working1Changed);
  CHECK(!r.working2Changed);
  CHECK(r.branch.assembly == Sign::Plus);
  CHECK(branchOf(d, r.pose).assembly == Sign::Plus);
  CHECK(r.branch.working1 != b.working1);
  CHECK(closureError(d, r.pose) < kPosTol);
  // And back: the same pose again (no branch jump).
  KinematicStep back;
  continueForward(d, r.pose, r.branch, start.q, back);
  CHECK((back.pose.p - start.p).norm() < kPosTol);
  CHECK(back.branch == b);
}

TEST_CASE("FK mode stops at the parallel locus: unreachable with the reason / drag stops at the edge") {
  const Design d;
  const Pose start = poseOn(d, Vec2(0.4, 4.0), Sign::Minus);
  const Branch b = branchOf(d, start);
  KinematicStep r;
  continueForward(d, start, b, Vec2(0.4, 5.0), r);
  CHECK(r.status == StepStatus::Unreachable);
  CHECK(r.reach.why != Reach::Ok);
  CHECK((r.pose.p - start.p).norm() == 0.0);  // unchanged
  DragResult dr;
  dragFarthest(d, start, b, DragMode::Forward, Vec2(0.4, 5.0), dr);
  CHECK(!dr.reachedTarget);
  double edge = 0.0;
  REQUIRE(singularTheta2(d, 0.4, LocusKind::Parallel, 0, Alignment::Extended, 4.6, edge));
  CHECK(std::fabs(dr.reached.y() - edge) < kEdgeTol);
  CHECK(dr.fraction > 0.0);
  CHECK(dr.fraction < 1.0);
  CHECK(dr.why().find("unreachable") != std::string::npos);
  CHECK(std::fabs(dr.step.pose.q.y() - edge) < kEdgeTol);
}

TEST_CASE("FK mode along a long smooth path never jumps branches") {
  const Design d;
  Pose cur = poseOn(d, Vec2(1.2, 2.0), Sign::Plus);
  Branch b = branchOf(d, cur);
  for (int i = 1; i <= 2000; ++i) {
    const double s = 0.002 * i;
    const Vec2 q(1.2 + 0.3 * std::sin(3.0 * s), 2.0 + 0.4 * std::sin(2.0 * s));
    KinematicStep r;
    continueForward(d, cur, b, q, r);
    if (r.status == StepStatus::Unreachable) break;
    const double dq = (q - cur.q).norm();
    CHECK((r.pose.p - cur.p).norm() <= kJumpFactor * (d.l1 + d.l2 + d.l3) * 20.0 * dq + kPosTol);
    CHECK(r.branch.assembly == Sign::Plus);
    cur = r.pose;
    b = r.branch;
  }
}

TEST_CASE("IK mode keeps the working modes and reports a parallel crossing") {
  const Design d;
  const Pose sing = paperParallelPose(d);
  const Vec2 n = perp((sing.b1 - sing.b2).normalized());  // across the parallel locus
  const Vec2 p0 = sing.p - 0.01 * n, p1 = sing.p + 0.01 * n;
  const InverseSolutions ik = solveInverse(d, p0);
  int k = 0;
  while (k < ik.count && !(ik.working1[k] == Sign::Minus && ik.working2[k] == Sign::Minus)) ++k;
  REQUIRE(k < ik.count);
  const Pose start = ik.pose[k];
  const Branch b = branchOf(d, start);
  KinematicStep r;
  continueInverse(d, start, b, p1, r);
  CHECK(r.status == StepStatus::CrossedSingularity);
  CHECK(r.assemblyChanged);
  CHECK(r.branch.working1 == Sign::Minus);
  CHECK(r.branch.working2 == Sign::Minus);
  CHECK(r.branch.assembly != b.assembly);
  CHECK((r.pose.p - p1).norm() < kPosTol);
  // θ continuous (unwrapped near the start), no jump of 2π.
  CHECK(std::fabs(r.pose.q.x() - start.q.x()) < 0.5);
  CHECK(std::fabs(r.pose.q.y() - start.q.y()) < 0.5);
}

TEST_CASE("IK drag out of the workspace stops on its boundary and says which leg") {
  const Design d;
  const Pose start = poseOn(d, Vec2(1.2, 2.0), Sign::Plus);
  DragResult dr;
  dragFarthest(d, start, branchOf(d, start), DragMode::Inverse, Vec2(-1.0, 0.3), dr);
  CHECK(!dr.reachedTarget);
  REQUIRE(dr.blocked.leg >= 1);
  const Vec2 a = dr.blocked.leg == 1 ? Vec2(0, 0) : Vec2(d.l5, 0);
  CHECK(std::fabs((dr.reached - a).norm() - dr.blocked.limit) < kEdgeTol);
  CHECK(dr.why().find("A" + std::to_string(dr.blocked.leg)) != std::string::npos);
  CHECK(closureError(d, dr.step.pose) < kPosTol);
  // A reachable target is reached exactly.
  DragResult ok;
  dragFarthest(d, start, branchOf(d, start), DragMode::Inverse, start.p + Vec2(0.01, 0.0), ok);
  CHECK(ok.reachedTarget);
  CHECK(ok.fraction == 1.0);
  CHECK(ok.why().empty());
}

TEST_CASE("continuation with a NaN target reports it and keeps the previous pose") {
  const Design d;
  const Pose start = poseOn(d, Vec2(1.2, 2.0), Sign::Plus);
  KinematicStep r;
  continueInverse(d, start, branchOf(d, start), Vec2(std::numeric_limits<double>::quiet_NaN(), 0), r);
  CHECK(r.status == StepStatus::Unreachable);
  CHECK(r.reach.why == Reach::NotFinite);
  CHECK(r.pose.p.allFinite());
  DragResult dr;
  dragFarthest(d, start, branchOf(d, start), DragMode::Forward,
               Vec2(0.0, std::numeric_limits<double>::infinity()), dr);
  CHECK(!dr.reachedTarget);
  CHECK(dr.step.pose.q.allFinite());
}

TEST_CASE("IK drag straight through A1 with l1 = l2 keeps theta1 (indeterminate point) and goes on") {
  const Design d;  // l1 = l2: at P = A1 leg 1 folds onto A1 and θ1 is free
  // Leg 2 must reach A1: shorten the base.
  Design e = d;
  e.l5 = 0.3;
  const InverseSolutions ik = solveInverse(e, Vec2(-0.02, 0.0));
  REQUIRE(ik.count == 4);
  const Pose start = ik.pose[0];
  KinematicStep r;
  continueInverse(e, start, branchOf(e, start), Vec2(0.0, 0.0), r);  // exactly onto A1
  CHECK(r.status != StepStatus::Unreachable);
  CHECK(closureError(e, r.pose) < kPosTol);
  CHECK(r.pose.q.x() == Approx(start.q.x()).margin(0.2));
  DragResult dr;
  dragFarthest(e, start, branchOf(e, start), DragMode::Inverse, Vec2(0.02, 0.0), dr);
  CHECK(dr.reachedTarget);
  CHECK(closureError(e, dr.step.pose) < kPosTol);
}
