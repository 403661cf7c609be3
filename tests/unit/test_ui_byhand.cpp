// Fig. 6 done by hand through the Lab (issue 13): the setpoint from a locus click (θ1 rounded
// to 0.4, θ2 exact on the clicked branch), Start, the paper's force typed with 6 significant
// digits and applied at once after 1 s: |τ| < 1e-4 N·m at t = 100 s. The old snap (θ1 = 0.394099,
// the pointer's θ1) leaves τ2 ≈ −0.015 N·m: the force is then off the chain by 5.9 mrad.
#include "fivebar/classification.hpp"
#include "fivebar/locus_point.hpp"
#include "session/session.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
constexpr double kTorqueTol = 1e-4;    // N·m, issue 13
constexpr double kOldSnapTheta1 = 0.394099;
constexpr double kOldTorqueMin = 1e-2;
constexpr double kThereTol = 1e-5;     // rad: the robot "is at" the setpoint  // N·m: the old snap's |τ2| was 0.0149
const Vec2 kTypedForce(-9.21061, -3.89418);  // −10 (cos 0.4, sin 0.4) N as a student types it

Vec2 runByHand(double theta1) {
  Session lab;
  LocusBranch b;
  double t2 = 0.0;
  REQUIRE(nearestLocusBranch(lab.design(), Vec2(theta1, 3.26), LocusKind::Serial, 1, b, t2));
  REQUIRE(lab.setSetpoint(Vec2(theta1, t2)));
  lab.start();
  REQUIRE(lab.runUntil(1.0));
  REQUIRE(lab.setForce(kTypedForce));
  REQUIRE(lab.runUntil(100.0));
  return lab.simState().tau;
}
}  // namespace

TEST_CASE("by hand Fig. 6: the exact setpoint at θ1 = 0.4 and the typed force give |τ| < 1e-4 N·m") {
  const Vec2 tau = runByHand(0.4);
  const Vec2 old = runByHand(kOldSnapTheta1);
  std::printf("by hand Fig. 6 at t = 100 s: θ1d = 0.4: τ = (%+.3e, %+.3e) N·m; θ1d = 0.394099: τ = (%+.4f, %+.4f)\n",
              tau.x(), tau.y(), old.x(), old.y());
  CHECK(tau.norm() < kTorqueTol);
  CHECK(old.norm() > kOldTorqueMin);
}

TEST_CASE("by hand Fig. 6: the status rule says serial from the first sample at the setpoint — no flicker") {
  Session lab;
  LocusBranch b;
  double t2 = 0.0;
  REQUIRE(nearestLocusBranch(lab.design(), Vec2(0.4, 3.26), LocusKind::Serial, 1, b, t2));
  REQUIRE(lab.setSetpoint(Vec2(0.4, t2)));
  lab.start();
  ClassifierState st;
  double there = -1.0;  // first time within kThereTol of the setpoint
  int notSerialAfter = 0;
  for (int i = 1; i <= 10000; ++i) {  // 100 s in frames of 10 ms of simulated time
    if (i == 100) REQUIRE(lab.setForce(kTypedForce));
    REQUIRE(lab.runUntil(0.01 * i));
    const Classification c = classify(lab.kinetostatics(), st);
    const double err = (lab.pose().q - lab.setpoint()).cwiseAbs().maxCoeff();
    if (there < 0.0 && err < kThereTol) there = lab.simTime();
    if (there >= 0.0 && c.kind != SingularityKind::Serial) ++notSerialAfter;
  }
  std::printf("by hand Fig. 6: within %.0e rad of the setpoint from t = %.2f s; not serial after: %d samples\n",
              kThereTol, there, notSerialAfter);
  CHECK(there >= 0.0);
  CHECK(notSerialAfter == 0);
}
