// Classification, proximities and Jacobians (eqs. 2, 3, 7, 10, 12) — with the paper's numbers.
#include "fivebar/kinetostatics.hpp"

#include "kin_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kPaper4 = 5e-5;      // the paper's 4-decimal numbers: half a unit in the last digit
constexpr double kPaper5 = 5e-6;      // 5-decimal numbers
constexpr double kIdentityTol = 1e-9; // J·J_inv = I, relative
constexpr double kFdStep = 1e-7;      // rad, central differences of FK
constexpr double kFdTol = 1e-6;       // relative to |J|
constexpr double kFarFromSingular = 0.05;  // FD only where both proximities exceed this (the
                                           // truncation error grows like proximity^-5)
constexpr int kRandomPoses = 4000;
}  // namespace

TEST_CASE("paper Section IV-B: the parallel singularity at theta1 = 1.3508 (eqs. 10 / 12 / 13)") {
  const Design d;
  const Pose s = paperParallelPose(d);
  INFO("theta2* = " << s.q.y());
  CHECK(std::fabs(s.q.y() - 3.688379) < 1e-6);   // the exact value 3.688379…
  CHECK(s.q.y() > 3.6883);                       // the paper's 3.6883 lies just inside
  CHECK(std::fabs(s.p.x() - 0.17640) < kPaper5);
  CHECK(std::fabs(s.p.y() - 0.04560) < kPaper5);
  Kinetostatics k;
  computeKinetostatics(d, s, k);
  CHECK(k.kind == SingularityKind::Parallel);
  CHECK(!k.J.has_value());
  REQUIRE(k.Jinv.has_value());
  CHECK(std::fabs(k.m.A(0, 0) - 0.2655) < kPaper4);
  CHECK(std::fabs(k.m.A(0, 1) + 0.2992) < kPaper4);
  CHECK(std::fabs(k.m.A(1, 0) + 0.2655) < kPaper4);
  CHECK(std::fabs(k.m.A(1, 1) - 0.2992) < kPaper4);
  CHECK(std::fabs(k.m.B(0, 0) - 0.06488) < kPaper5);
  CHECK(std::fabs(k.m.B(1, 1) - 0.07872) < kPaper5);
  CHECK(k.m.B(0, 1) == 0.0);
  CHECK(k.m.B(1, 0) == 0.0);
  CHECK(std::fabs(barAngle(d, s.q) - 2.29667) < kPaper5);  // eq. (12)
  CHECK(10.0 * std::cos(barAngle(d, s.q)) == Approx(-6.6381).margin(kPaper4 * 10));
  CHECK(10.0 * std::sin(barAngle(d, s.q)) == Approx(7.4790).margin(kPaper4 * 10));
  CHECK(k.parallelProximity < 1e-12);
}

TEST_CASE("paper Section IV-A: the serial singularity at theta1 = 0.4 has chain A1B1P extended") {
  const Design d;
  const Pose s = paperSerialPose(d);
  CHECK(std::fabs(s.q.y() - 3.263642) < 1e-6);
  CHECK((s.p - s.b1).dot(s.b1) > 0.0);  // B1→P continues A1→B1
  CHECK(s.p.norm() == Approx(d.l1 + d.l2).epsilon(1e-14));
  Kinetostatics k;
  computeKinetostatics(d, s, k);
  CHECK(k.kind == SingularityKind::Serial);
  CHECK(k.serialLeg == 1);
  CHECK(k.J.has_value());
  CHECK(!k.Jinv.has_value());
}

TEST_CASE("J times J_inv = I and J = -A^-1 B at thousands of random configurations") {
  const Design d;
  for (const Pose& s : randomPoses(d, kRandomPoses)) {
    Kinetostatics k;
    computeKinetostatics(d, s, k);
    REQUIRE(k.kind == SingularityKind::Regular);
    REQUIRE(k.J.has_value());
    REQUIRE(k.Jinv.has_value());
    const double scale = k.J->norm() * k.Jinv->norm();
    CHECK((*k.J * *k.Jinv - Mat2::Identity()).norm() <= kIdentityTol * scale);
    CHECK((k.m.A * *k.J + k.m.B).norm() <= kIdentityTol * k.m.A.norm() * k.J->norm());
    CHECK(k.parallelProximity >= 0.0);
    CHECK(k.parallelProximity <= 1.0);
    CHECK(k.serialProximityMin <= 1.0);
  }
}

TEST_CASE("J equals the finite-difference derivative of FK along the branch") {
  const Design d;
  int compared = 0;
  for (const Pose& s : randomPoses(d, kRandomPoses, 3)) {
    Kinetostatics k;
    computeKinetostatics(d, s, k);
    if (k.parallelProximity < kFarFromSingular || k.serialProximityMin < kFarFromSingular) continue;
    const Sign a = branchOf(d, s).assembly;
    Mat2 fd;
    bool ok = true;
    for (int i = 0; i < 2; ++i) {
      Vec2 p[2];
      for (int side = 0; side < 2; ++side) {
        Vec2 q = s.q;
        q[i] += side == 0 ? kFdStep : -kFdStep;
        const ForwardSolutions fk = solveForward(d, q);
        ok = ok && fk.count == 2;
        if (!ok) break;
        p[side] = fk.assembly[0] == a ? fk.pose[0].p : fk.pose[1].p;
      }
      if (!ok) break;
      fd.col(i) = (p[0] - p[1]) / (2.0 * kFdStep);
    }
    if (!ok) continue;
    ++compared;
    INFO("q = " << s.q.transpose() << " P = " << s.p.transpose() << " prox " << k.parallelProximity
                << " " << k.serialProximityMin << "\nfd " << fd << "\nJ " << *k.J);
    CHECK((fd - *k.J).norm() <= kFdTol * k.J->norm());
  }
  CHECK(compared > kRandomPoses / 2);
}

TEST_CASE("serial proximity of leg i is |sin| of the elbow angle and matches the working label") {
  const Design d;
  for (const Pose& s : randomPoses(d, 500, 5)) {
    Kinetostatics k;
    computeKinetostatics(d, s, k);
    const double sin1 = std::fabs(cross((s.b1).normalized(), (s.p - s.b1).normalized()));
    CHECK(k.serialProximity[0] == Approx(sin1).margin(1e-12));
    // B11 = −2 cross(B1 − A1, P − B1): its sign is minus the working label.
    CHECK((k.m.B(0, 0) < 0.0) == (branchOf(d, s).working1 == Sign::Plus));
  }
}

TEST_CASE("bad input never yields NaN: classification of a non-finite pose") {
  const Design d;
  Pose s;
  s.p = Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0);
  Kinetostatics k;
  computeKinetostatics(d, s, k);
  CHECK(k.kind == SingularityKind::Both);
  CHECK(!k.J.has_value());
  CHECK(!k.Jinv.has_value());
  CHECK(k.parallelProximity == 0.0);
  CHECK(k.serialProximityMin == 0.0);
  CHECK(std::string(singularityName(k.kind)) == "both");
}
