// The generic N-DOF formulation (mechanism.hpp) agrees with the five-bar's 2×2 fast path.
#include "fivebar/mechanism.hpp"

#include "fivebar/ellipses.hpp"
#include "kin_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kRelTol = 1e-10;  // generic vs fast path, relative
constexpr double kClosureTol = 1e-12;
constexpr int kRandomPoses = 2000;
}  // namespace

TEST_CASE("FiveBarMechanism: C(x / q) = 0 at every FK/IK solution / A and B as eq. (10)") {
  const Design d;
  const FiveBarMechanism mech(d);
  const ParallelMechanism<2>& m = mech;  // through the interface
  for (const Pose& p : randomPoses(d, 500, 31)) {
    ParallelMechanism<2>::Solutions xs, qs;
    m.forwardSolutions(p.q, xs);
    REQUIRE(xs.count >= 1);
    for (int k = 0; k < xs.count; ++k) CHECK(m.constraints(xs.v[k], p.q).cwiseAbs().maxCoeff() < kClosureTol);
    m.inverseSolutions(p.p, qs);
    REQUIRE(qs.count >= 1);
    for (int k = 0; k < qs.count; ++k) CHECK(m.constraints(p.p, qs.v[k]).cwiseAbs().maxCoeff() < kClosureTol);
    Mat2 A, B;
    m.velocityMatrices(p.p, p.q, A, B);
    const VelocityMatrices vm = computeVelocityMatrices(d, p);
    CHECK((A - vm.A).norm() == 0.0);
    CHECK((B - vm.B).norm() == 0.0);
  }
  ParallelMechanism<2>::Solutions none;
  m.inverseSolutions(Vec2(3.0, 0.0), none);
  CHECK(none.count == 0);
  CHECK(none.reach.why == Reach::TooFar);
}

TEST_CASE("generic JacobiSVD path = closed-form 2x2 path: classification / ellipses / statics") {
  const Design d;
  std::vector<Pose> poses = randomPoses(d, kRandomPoses, 32);
  poses.push_back(paperSerialPose(d));
  poses.push_back(paperParallelPose(d));
  for (const Pose& p : poses) {
    Kinetostatics k;
    computeKinetostatics(d, p, k);
    KinetostaticsN<2> g;
    computeKinetostaticsN<2>(k.m.A, k.m.B, g);
    REQUIRE(g.kind == k.kind);
    REQUIRE(g.J.has_value() == k.J.has_value());
    REQUIRE(g.Jinv.has_value() == k.Jinv.has_value());
    if (k.J) CHECK((*g.J - *k.J).norm() <= kRelTol * k.J->norm());
    if (k.Jinv) CHECK((*g.Jinv - *k.Jinv).norm() <= kRelTol * k.Jinv->norm());
    Ellipses e;
    computeEllipses(k, e);
    EllipsoidsN<2> ge;
    computeEllipsoidsN<2>(g, ge);
    REQUIRE(ge.defined == e.defined);
    const Ellipse* fast[4] = {&e.xdot, &e.f, &e.qdot, &e.tau};
    const EllipsoidN<2>* gen[4] = {&ge.xdot, &ge.f, &ge.qdot, &ge.tau};
    for (int i = 0; i < 4; ++i) {
      const SemiAxis* ax[2] = {&fast[i]->major, &fast[i]->minor};
      for (int a = 0; a < 2; ++a) {
        CHECK(ax[a]->unbounded == gen[i]->unbounded[a]);
        const double L = ax[a]->length;
        CHECK(std::fabs(L - gen[i]->lengths(a)) <= kRelTol * (1.0 + L));
        CHECK(std::fabs(cross(ax[a]->dir, gen[i]->axes.col(a))) <= 1e-7);
      }
    }
    const Vec2 f(3.0, -4.0);
    StaticsResult st;
    solveStatics(k, f, st);
    StaticsN<2> gs;
    solveStaticsN<2>(k.m.A, k.m.B, g, f, gs);
    CHECK(int(gs.result) == int(st.result));
    CHECK((gs.tau - st.tau).norm() <= kRelTol * (1.0 + st.tau.norm()));
  }
  // The paper's resisted force: both give the same torque line.
  Kinetostatics k;
  computeKinetostatics(d, paperParallelPose(d), k);
  KinetostaticsN<2> g;
  computeKinetostaticsN<2>(k.m.A, k.m.B, g);
  StaticsResult st;
  solveStatics(k, Vec2(-6.6381, 7.4790), st);
  StaticsN<2> gs;
  solveStaticsN<2>(k.m.A, k.m.B, g, Vec2(-6.6381, 7.4790), gs);
  CHECK(gs.result == StaticsCase::Line);
  CHECK(gs.nullity == 1);
  CHECK((gs.tau - st.tau).norm() <= 1e-9);
  CHECK(std::fabs(cross(gs.basis.col(0), st.lineDir)) <= 1e-9);
  CHECK(gs.residual == Approx(st.residual).epsilon(1e-6));
}

TEST_CASE("generic path compiles and runs for N = 3 (a 3-RRR-sized problem)") {
  using Mat3 = Eigen::Matrix3d;
  Mat3 A = Mat3::Identity(), B = 2.0 * Mat3::Identity();
  A(2, 2) = 0.0;  // a parallel singularity
  KinetostaticsN<3> g;
  computeKinetostaticsN<3>(A, B, g);
  CHECK(g.kind == SingularityKind::Parallel);
  EllipsoidsN<3> e;
  computeEllipsoidsN<3>(g, e);
  CHECK(e.defined);
  CHECK(e.xdot.unbounded[0]);
  CHECK(e.f.lengths(2) == 0.0);
  StaticsN<3> s;
  solveStaticsN<3>(A, B, g, Eigen::Vector3d(1, 1, 0), s);
  CHECK(s.result == StaticsCase::Line);
  solveStaticsN<3>(A, B, g, Eigen::Vector3d(0, 0, 1), s);
  CHECK(s.result == StaticsCase::NotResistible);
}
