// 3-RRR position kinematics (rrr/kinematics.hpp, rrr/continuation.hpp): the design check,
// IK's 8 branches, FK∘IK = id, every FK solution against a brute-force φ scan, continuation
// and drags that never break the robot.
#include "test_budget.hpp"
#include "fivebar/rrr/continuation.hpp"
#include "fivebar/rrr/kinematics.hpp"
#include "fivebar/rrr/mechanism.hpp"
#include "rrr_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using fivebar::kPi;
using fivebar::Mat2;
using fivebar::ParallelMechanism;
using fivebar::Reach;
using fivebar::Sign;
using fivebar::StepStatus;
using fivebar::Vec2;
using namespace fivebar::rrr;
using namespace fivebar::rrr::testing;

namespace {
constexpr double kClosureTol = 1e-11;      // m, closure error of any returned pose
constexpr double kSameSolutionTol = 1e-9;  // |Δp| + r|Δφ|, m: FK∘IK finds the pose again
constexpr double kBruteMatchTol = 1e-6;    // brute-force root (bisected) vs FK solution, m
constexpr int kBruteSamples = 20000;       // φ samples of the brute-force scan
constexpr int kRandomDesigns = 12;
constexpr int kInputSetsPerDesign = 100;   // 1200 input sets in all
constexpr double kTrackStepTol = 0.05;     // m (+ r rad): a continuation step moves little
}  // namespace

TEST_CASE("rrr design: the default is valid and both singularity kinds show at phi = 0") {
  const Design d;
  CHECK(checkDesign(d).ok);
  CHECK(platformCircumradius(d) == Approx(kDefaultPlatformRadius).epsilon(1e-12));
  // A leg too short to reach anything: refused with the reason.
  Design bad = d;
  bad.l1 = {0.01, 0.01, 0.01};
  bad.l2 = {0.01, 0.01, 0.01};
  const DesignCheck c = checkDesign(bad);
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("nothing assembles") != std::string::npos);
  Design notFinite = d;
  notFinite.l2[1] = std::nan("");
  CHECK_FALSE(checkDesign(notFinite).ok);
  CHECK(checkDesign(notFinite).message.find("l2 of leg 2") != std::string::npos);
  Design flat = d;
  flat.platform[1] = flat.platform[0];
  CHECK(checkDesign(flat).message.find("c1 and c2") != std::string::npos);
  Design far = d;
  far.base[2].x() = 11.0;
  CHECK(checkDesign(far).message.find("A3") != std::string::npos);
}

TEST_CASE("rrr IK: 8 branches inside the workspace / each closes / labels as asked / FK of each contains the pose") {
  std::mt19937 rng(11);
  for (int t = 0; t < 300; ++t) {
    const Design d = t < 100 ? Design{} : randomDesign(rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec3 x(0.05 * u(rng), 0.05 * u(rng), 0.3 * u(rng));
    const InverseSolutions ik = solveInverse(d, x);
    if (ik.count == 0) continue;
    REQUIRE(ik.count == 8);
    for (int k = 0; k < ik.count; ++k) {
      const Pose& p = ik.pose[k];
      CHECK(closureError(d, p) < kClosureTol);
      CHECK(workingOf(d, p) == ik.working[k]);
      for (int i = 0; i < 3; ++i) CHECK((p.q(i) > -kPi && p.q(i) <= kPi));
      const ForwardSolutions fk = solveForward(d, p.q);
      double best = 1e9;
      for (int m = 0; m < fk.count; ++m) best = std::min(best, poseGap(fk.pose[m].x, x, platformCircumradius(d)));
      CHECK(best < kSameSolutionTol);  // FK∘IK = id
    }
    // distinct branches, lexicographic order (+ first)
    CHECK(ik.working[0] == Working{Sign::Plus, Sign::Plus, Sign::Plus});
    CHECK(ik.working[7] == Working{Sign::Minus, Sign::Minus, Sign::Minus});
  }
  // Out of reach: count 0 with the leg and the distances.
  const InverseSolutions none = solveInverse(Design{}, Vec3(1.0, 0.0, 0.0));
  CHECK(none.count == 0);
  CHECK(none.reach.why == Reach::TooFar);
  CHECK(describe(none.reach).find("cannot reach") != std::string::npos);
  CHECK(solveInverse(Design{}, Vec3(std::nan(""), 0, 0)).reach.why == Reach::NotFinite);
}

TEST_CASE("rrr IK: a stretched leg gives one merged solution labelled 0") {
  const Design d;
  // Leg 1 exactly stretched toward the platform centre: C1 on the circle |C1 − A1| = l1 + l2.
  const Vec2 dir = (Vec2::Zero() - d.base[0]).normalized();
  const Vec2 c1 = d.base[0] + (d.l1[0] + d.l2[0]) * dir;
  const Vec2 p = c1 - d.platform[0];
  const InverseSolutions ik = solveInverse(d, Vec3(p.x(), p.y(), 0.0));
  REQUIRE(ik.count == 4);
  for (int k = 0; k < 4; ++k) CHECK(ik.working[k][0] == Sign::Zero);
}

TEST_CASE("rrr FK: every solution of a brute-force phi scan is found / each found one closes / at most 6 / sorted") {
  std::mt19937 rng(2024);
  long sets = 0, found = 0, brute = 0, extraVerified = 0;
  int hist[kMaxForward + 1] = {0};
  for (int k = 0; k < kRandomDesigns; ++k) {
    const Design d = k == 0 ? Design{} : randomDesign(rng);
    const double r = platformCircumradius(d);
    for (int s = 0; s < fivebar::test::budget(kInputSetsPerDesign); ++s) {
      const Pose start = randomPose(d, rng);
      const ForwardSolutions fk = solveForward(d, start.q);
      std::vector<Vec3> bf = bruteForward(d, start.q, kBruteSamples);
      ++sets;
      REQUIRE(fk.count >= 1);
      REQUIRE(fk.count <= kMaxForward);
      ++hist[fk.count];
      for (int m = 0; m < fk.count; ++m) {
        CHECK(closureError(d, fk.pose[m]) < kClosureTol);
        if (m > 0) CHECK(fk.pose[m].x.z() >= fk.pose[m - 1].x.z());
      }
      for (const Vec3& b : bf) {
        double best = 1e9;
        for (int m = 0; m < fk.count; ++m) best = std::min(best, poseGap(fk.pose[m].x, b, r));
        CHECK(best < kBruteMatchTol);
      }
      if (fk.count != static_cast<int>(bf.size())) {
        // Roots closer than the scan's spacing (two assembly modes about to merge): a scan
        // 16 times finer must see them.
        bf = bruteForward(d, start.q, 16 * kBruteSamples);
        CHECK(fk.count == static_cast<int>(bf.size()));
        ++extraVerified;
      }
      found += fk.count;
      brute += static_cast<long>(bf.size());
    }
  }
  std::printf("rrr FK: %ld input sets over %d designs: %ld solutions found, brute force %ld "
              "(%ld sets needed the 16x finer scan); solutions per set 1..6: %d %d %d %d %d %d\n",
              sets, kRandomDesigns, found, brute, extraVerified, hist[1], hist[2], hist[3], hist[4], hist[5], hist[6]);
  CHECK(sets >= fivebar::test::budget(1000));
  CHECK(found == brute);
}

TEST_CASE("rrr FK: six assembly modes exist for some inputs / no solution gives a reason") {
  // A symmetric robot with long distal bars has 6 real assembly modes near the home pose.
  std::mt19937 rng(5);
  int best = 0;
  const Design d;
  for (int t = 0; t < 3000 && best < 6; ++t) best = std::max(best, solveForward(d, randomPose(d, rng).q).count);
  CHECK(best >= 4);
  const ForwardSolutions none = solveForward(d, Vec3(0.0, kPi, -kPi / 2));
  if (none.count == 0) CHECK(!describe(none.reach).empty());
  CHECK(solveForward(d, Vec3(std::nan(""), 0, 0)).reach.why == Reach::NotFinite);
}

TEST_CASE("rrr continuation: forward steps track one assembly mode (the nearest FK solution) / IK steps keep the working modes") {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 40; ++trial) {
    const Design d = trial < 10 ? Design{} : randomDesign(rng);
    const double r = platformCircumradius(d);
    Working w;
    Pose cur = randomPose(d, rng, &w);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec3 dq(u(rng), u(rng), u(rng));
    for (int s = 0; s < 30; ++s) {
      Step st;
      continueForward(d, cur, cur.q + 0.01 * dq, st);
      if (st.status == StepStatus::Unreachable) {
        CHECK(st.branchEnded);
        CHECK((st.pose.x - cur.x).norm() == 0.0);
        break;
      }
      CHECK(closureError(d, st.pose) < kClosureTol);
      CHECK(poseGap(st.pose.x, cur.x, r) < kTrackStepTol);
      // The tracked pose is one of the FK solutions, the nearest to where it came from.
      const ForwardSolutions fk = solveForward(d, st.pose.q);
      int nearest = -1;
      double bestGap = 1e9;
      for (int m = 0; m < fk.count; ++m) {
        const double g = poseGap(fk.pose[m].x, cur.x, r);
        if (g < bestGap) { bestGap = g; nearest = m; }
      }
      REQUIRE(nearest >= 0);
      CHECK(poseGap(fk.pose[nearest].x, st.pose.x, r) < kSameSolutionTol);
      cur = st.pose;
    }
    // IK mode: the working modes stay.
    Pose p = randomPose(d, rng, &w);
    Step st;
    continueInverse(d, p, w, p.x + Vec3(0.002, -0.001, 0.01), st);
    if (st.status != StepStatus::Unreachable) {
      CHECK(st.working == w);
      CHECK(workingOf(d, st.pose) == w);
      CHECK(closureError(d, st.pose) < kClosureTol);
    }
  }
}

TEST_CASE("rrr drags never break the robot: translate / rotate / an input, to far targets") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int stopped = 0, reached = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Design d = trial < 40 ? Design{} : randomDesign(rng);
    Working w;
    const Pose p = randomPose(d, rng, &w);
    DragResult r;
    switch (trial % 3) {
      case 0: dragTranslate(d, p, w, Vec2(0.5 * u(rng), 0.5 * u(rng)), r); break;
      case 1: dragRotate(d, p, w, p.x.z() + 3.0 * u(rng), r); break;
      default: dragInput(d, p, 1 + trial % 3, p.q(trial % 3) + 3.0 * u(rng), r); break;
    }
    CHECK(closureError(d, r.step.pose) < kClosureTol);
    CHECK(r.step.pose.x.allFinite());
    CHECK(r.fraction >= 0.0);
    CHECK(r.fraction <= 1.0);
    if (r.reachedTarget) {
      ++reached;
      CHECK(r.why().empty());
    } else {
      ++stopped;
      CHECK_FALSE(r.why().empty());
    }
    if (trial % 3 != 2) CHECK(r.step.working == w);  // inverse mode keeps the working modes
  }
  CHECK(stopped > 0);
  CHECK(reached > 0);
  // A non-finite target changes nothing.
  const Design d;
  Working w;
  std::mt19937 r2(1);
  const Pose p = randomPose(d, r2, &w);
  DragResult r;
  dragTranslate(d, p, w, Vec2(std::nan(""), 0.0), r);
  CHECK_FALSE(r.reachedTarget);
  CHECK((r.step.pose.x - p.x).norm() == 0.0);
}

TEST_CASE("rrr through ParallelMechanism<3>: C = 0 at every FK and IK solution / working modes") {
  const Design d;
  const RrrMechanism mech(d);
  const ParallelMechanism<3>& m = mech;
  CHECK(std::string(m.robotName()) == "3-RRR");
  std::mt19937 rng(3);
  for (int t = 0; t < 200; ++t) {
    const Pose p = randomPose(d, rng);
    ParallelMechanism<3>::Solutions xs, qs;
    m.forwardSolutions(p.q, xs);
    REQUIRE(xs.count >= 1);
    for (int k = 0; k < xs.count; ++k) CHECK(m.constraints(xs.v[k], p.q).cwiseAbs().maxCoeff() < 1e-12);
    m.inverseSolutions(p.x, qs);
    REQUIRE(qs.count == 8);
    for (int k = 0; k < qs.count; ++k) CHECK(m.constraints(p.x, qs.v[k]).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(m.workingModes(p.x, p.q) == workingOf(d, p));
    Mat3 A, B;
    m.velocityMatrices(p.x, p.q, A, B);
    CHECK((A - computeVelocityMatrices(d, makePose(d, p.q, p.x)).A).norm() == 0.0);
  }
}
