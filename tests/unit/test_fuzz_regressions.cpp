// Regressions found by the libFuzzer targets (tests/fuzz/); one test per finding.
#include "fivebar/ellipses.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/kinetostatics.hpp"
#include "fivebar/loci.hpp"
#include "fivebar/statics.hpp"
#include "io/scenario.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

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

// Round trip of a large accepted scenario (the fuzz_scenario invariant, at a size the fuzzer's
// 8 KB inputs cannot reach): 40000 compact events (880 KB) were accepted, but the indented
// save was 3.2 MB (compact: 1.12 MB, "0" is written "0.0") and its own parser refused it.
// Now a scenario is accepted only if its save fits, and the save is compact when needed.
TEST_CASE("an accepted scenario always saves to text that loads back") {
  const auto eventsText = [](int n) {
    std::string text = "{\"events\":[";
    for (int i = 0; i < n; ++i) text += std::string(i ? "," : "") + "{\"t\":0,\"force\":[1,2]}";
    return text + "]}";
  };
  constexpr int kTooMany = 40000;  // 880 KB as given, 1.12 MB once saved
  constexpr int kMany = 30000;     // 660 KB as given, 2.4 MB indented, 0.84 MB compact
  const std::string big = eventsText(kTooMany);
  REQUIRE(big.size() <= kMaxScenarioBytes);
  const ScenarioParse refused = parseScenario(big);
  CHECK_FALSE(refused.ok);
  CHECK(refused.message.find("scenario too large: saved it would take ") == 0);

  const ScenarioParse p = parseScenario(eventsText(kMany));
  INFO(p.message);
  REQUIRE(p.ok);
  const std::string saved = serialiseScenario(p.scenario);
  CHECK(saved.size() <= kMaxScenarioBytes);
  const ScenarioParse back = parseScenario(saved);
  INFO(back.message);
  CHECK(back.ok);
  CHECK(back.scenario == p.scenario);
}

// fuzz_kinematics: IK at the folded boundary of a leg whose inner circle is tiny
// (|l1 − l2| = 4.4 µm), P 1.6e-12 m inside it (within the boundary slack): the merged
// solution B1 was 2.9e-7 m off its circle. Now both residuals stay at the slack.
TEST_CASE("IK on a tiny inner boundary circle keeps the loop closed") {
  const Design d{0x1.999804999998p-1, 0x1.999898059998ap-1, 0x1.999998059999ap-1, 0x1.999999999999ap-1,
                 0x1.980499999804ap-1};
  REQUIRE(checkDesign(d).ok);
  constexpr double kClosureRel = 1e-9;  // of the design's size, as in tests/fuzz/fuzz_kinematics.cpp
  const double tol = kClosureRel * (d.l1 + d.l2 + d.l3 + d.l4 + d.l5);
  const InverseSolutions ik = solveInverse(d, Vec2(0x1.14be3365cp-18, 0x1.96dcf724cp-20));
  REQUIRE(ik.count == 2);
  for (int k = 0; k < ik.count; ++k) {
    CHECK(ik.working1[static_cast<std::size_t>(k)] == Sign::Zero);
    CHECK(closureError(d, ik.pose[static_cast<std::size_t>(k)]) <= tol);
  }
}

// fuzz_kinematics (issue 14; corpus kinematics/regression-folded-parallel-setpoint): an exact
// folded parallel setpoint with l2 ≈ l3 at the tangent edge of θ1's range left the loop by
// 0.22 m (B1→B2 divided by the tiny rm = l3 − l2), then by 2.7e-9 m (circle intersection
// measured from the larger circle: h ~ √ε·l4 ≈ rm). Now every bar keeps its length.
TEST_CASE("exact singular setpoints close the loop also for a folded parallel locus with l2 nearly l3") {
  constexpr double kClosureRel = 1e-9;  // relative to the sum of the bar lengths (the fuzzer's bound)
  const Design d{0x1p-1, 0x1.3333333333333p-2, 0x1.333333733fcfcp-2, 0x1.999999598bbb8p-2, 0x1.999999999999ap-4};
  REQUIRE(checkDesign(d).ok);
  SingularSetpoints sp;
  findSingularTheta2(d, 0.0, sp);
  int parallel = 0;
  for (int i = 0; i < sp.count; ++i) {
    const Pose& p = sp.item[static_cast<std::size_t>(i)].pose;
    const double err = std::fmax(std::fmax(std::fabs(p.b1.norm() - d.l1), std::fabs((p.p - p.b1).norm() - d.l2)),
                                 std::fmax(std::fabs((p.p - p.b2).norm() - d.l3),
                                           std::fabs((p.b2 - Vec2(d.l5, 0.0)).norm() - d.l4)));
    INFO("setpoint " << i << " closure " << err);
    CHECK(err <= kClosureRel * (d.l1 + d.l2 + d.l3 + d.l4 + d.l5));
    parallel += sp.item[static_cast<std::size_t>(i)].kind == LocusKind::Parallel;
  }
  CHECK(parallel >= 2);
}
