// The four ellipses (Section II, III-A): the eight properties S1v…P2f at the paper's two
// singular setpoints, and the SVD identities at random configurations.
#include "fivebar/ellipses.hpp"

#include "fivebar/loci.hpp"
#include "fivebar/statics.hpp"
#include "kin_fixtures.hpp"

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kDirTol = 1e-9;      // |sin| between directions that must be parallel
constexpr double kZeroTol = 1e-12;    // relative: a quantity that must vanish
constexpr double kTangentStep = 1e-6; // rad, for the numerical tangent of the parallel locus
constexpr double kTangentTol = 1e-5;  // |sin| of angle, numerical tangent vs E_qdot
constexpr double kSvTol = 1e-10;      // relative: semi-axes vs Eigen's singular values
constexpr int kRandomPoses = 4000;

bool parallelDirs(const Vec2& a, const Vec2& b, double tol = kDirTol) {
  return std::fabs(cross(a.normalized(), b.normalized())) <= tol;
}

struct At {
  Design d;
  Pose pose;
  Kinetostatics k;
  Ellipses e;
  explicit At(const Pose& p) : pose(p) {
    computeKinetostatics(d, pose, k);
    computeEllipses(k, e);
  }
};
}  // namespace

// ---- serial singularity (0.4, 3.263642…), leg 1 extended: E_xdot, E_tau segments ----

TEST_CASE("S1v: input velocities perpendicular to E_tau (q_dot = (theta1_dot / 0)) do not move P") {
  const At s(paperSerialPose());
  REQUIRE(s.e.defined);
  CHECK(s.e.tau.segment());
  CHECK(parallelDirs(s.e.tau.major.dir, Vec2(0, 1)));  // E_tau vertical
  const Vec2 qdot = s.e.tau.minor.dir;                   // ⊥ E_tau
  CHECK(parallelDirs(qdot, Vec2(1, 0)));
  CHECK((*s.k.J * qdot).norm() <= kZeroTol * s.k.J->norm());
}

TEST_CASE("S1f: every external force is balanced by torques with tau1 = 0 (E_tau vertical)") {
  const At s(paperSerialPose());
  for (double a = 0.0; a < kTwoPi; a += 0.1) {
    const Vec2 f = 10.0 * unit(a);
    StaticsResult st;
    solveStatics(s.k, f, st);
    REQUIRE(st.result == StaticsCase::Unique);
    CHECK(std::fabs(st.tau.x()) <= kZeroTol * 10.0 * s.k.J->norm());
    CHECK((st.tau + s.k.J->transpose() * f).norm() <= kZeroTol * 10.0 * s.k.J->norm());  // eq. (4)
  }
}

TEST_CASE("S2v: E_xdot is a segment perpendicular to the extended chain - P cannot move along it") {
  const At s(paperSerialPose());
  CHECK(s.e.xdot.segment());
  CHECK(s.e.xdot.minor.length == 0.0);
  const Vec2 chain = unit(kPaperSerialTheta1);
  CHECK(std::fabs(s.e.xdot.major.dir.dot(chain)) <= kDirTol);
  for (double a = 0.0; a < kTwoPi; a += 0.1)  // the range of J is ⊥ the chain
    CHECK(std::fabs((*s.k.J * unit(a)).dot(chain)) <= kZeroTol * s.k.J->norm());
  CHECK(s.e.f.unbounded());  // its reciprocal E_f is infinitely long along the chain
  CHECK(parallelDirs(s.e.f.major.dir, chain));
}

TEST_CASE("S2f: forces perpendicular to E_xdot (f = -10 (cos 0.4 / sin 0.4)) need zero torque") {
  const At s(paperSerialPose());
  const Vec2 f = -10.0 * unit(kPaperSerialTheta1);  // Section IV-A's force
  StaticsResult st;
  solveStatics(s.k, f, st);
  CHECK(st.result == StaticsCase::Unique);
  CHECK(st.tau.norm() <= kZeroTol * 10.0 * s.k.J->norm());
  CHECK(parallelDirs(st.zeroTorqueForceDir, s.e.xdot.minor.dir));
  CHECK(parallelDirs(st.zeroTorqueForceDir, unit(kPaperSerialTheta1)));
}

// ---- parallel singularity (1.3508, 3.688379…): E_f, E_qdot segments ----

TEST_CASE("P1v: with the actuators locked P still admits velocities perpendicular to E_f") {
  const At s(paperParallelPose());
  REQUIRE(s.e.defined);
  CHECK(s.e.f.segment());
  const Vec2 bars = s.pose.b1 - s.pose.b2;
  CHECK(parallelDirs(s.e.f.major.dir, bars));  // E_f along bars l2–l3
  const Vec2 xdot = s.e.f.minor.dir;            // ⊥ E_f
  CHECK((s.k.m.A * xdot).norm() <= kZeroTol * s.k.m.A.norm());  // A ẋ = 0 with q̇ = 0
  CHECK((*s.k.Jinv * xdot).norm() <= kZeroTol * s.k.Jinv->norm());
  CHECK(s.e.xdot.unbounded());
  CHECK(parallelDirs(s.e.xdot.major.dir, xdot));
}

TEST_CASE("P1f: forces along E_f are resisted / forces perpendicular to it are not") {
  const At s(paperParallelPose());
  StaticsResult st;
  solveStatics(s.k, 10.0 * s.e.f.major.dir, st);
  CHECK(st.result == StaticsCase::Line);
  CHECK(st.residual <= kZeroTol);
  solveStatics(s.k, 10.0 * s.e.f.minor.dir, st);
  CHECK(st.result == StaticsCase::NotResistible);
  CHECK(st.residual == Approx(1.0));
}

TEST_CASE("P2v: E_qdot is a segment tangent to the parallel locus in the joint plane") {
  const At s(paperParallelPose());
  CHECK(s.e.qdot.segment());
  double ta = 0.0, tb = 0.0;
  const Design d;
  REQUIRE(singularTheta2(d, kPaperParallelTheta1 + kTangentStep, LocusKind::Parallel, 0,
                         Alignment::Extended, s.pose.q.y(), ta));
  REQUIRE(singularTheta2(d, kPaperParallelTheta1 - kTangentStep, LocusKind::Parallel, 0,
                         Alignment::Extended, s.pose.q.y(), tb));
  const Vec2 tangent(2.0 * kTangentStep, ta - tb);
  CHECK(parallelDirs(s.e.qdot.major.dir, tangent, kTangentTol));
  for (double a = 0.0; a < kTwoPi; a += 0.1)  // every feasible q̇ = J_inv ẋ lies along it
    CHECK(std::fabs(cross(s.e.qdot.major.dir, *s.k.Jinv * unit(a))) <= kZeroTol * s.k.Jinv->norm());
}

TEST_CASE("P2f: torques perpendicular to E_qdot transmit no force to P") {
  const At s(paperParallelPose());
  const Vec2 tau = s.e.qdot.minor.dir;
  const Vec2 f = -s.k.Jinv->transpose() * tau;  // eq. (8)
  CHECK(f.norm() <= kZeroTol * s.k.Jinv->norm());
  CHECK(parallelDirs(tau, s.e.tau.major.dir));  // E_tau, unbounded, points along them
  CHECK(s.e.tau.unbounded());
}

// ---- identities ----

TEST_CASE("semi-axes are the singular values of J - the true ellipse dualities hold") {
  const Design d;
  for (const Pose& p : randomPoses(d, kRandomPoses, 11)) {
    Kinetostatics k;
    computeKinetostatics(d, p, k);
    Ellipses e;
    computeEllipses(k, e);
    REQUIRE(e.defined);
    const Eigen::JacobiSVD<Mat2> ref(*k.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const double s0 = ref.singularValues()(0), s1 = ref.singularValues()(1);
    // E_xdot = J{|q̇|=1} and E_tau = Jᵀ{|f|=1}: lengths = singular values of J.
    CHECK(e.xdot.major.length == Approx(s0).epsilon(kSvTol));
    CHECK(e.xdot.minor.length == Approx(s1).epsilon(kSvTol));
    // "E_xdot and E_tau": equal lengths (not reciprocal), axes U vs V.
    CHECK(e.tau.major.length == Approx(e.xdot.major.length).epsilon(kSvTol));
    CHECK(e.tau.minor.length == Approx(e.xdot.minor.length).epsilon(kSvTol));
    // Reciprocal pairs with shared axes: E_xdot ↔ E_f (axes U), E_tau ↔ E_qdot (axes V).
    CHECK(e.f.major.length * e.xdot.minor.length == Approx(1.0).epsilon(kSvTol));
    CHECK(e.f.minor.length * e.xdot.major.length == Approx(1.0).epsilon(kSvTol));
    CHECK(parallelDirs(e.f.major.dir, e.xdot.minor.dir));
    CHECK(e.qdot.major.length * e.tau.minor.length == Approx(1.0).epsilon(kSvTol));
    CHECK(parallelDirs(e.qdot.major.dir, e.tau.minor.dir));
    // "E_qdot and E_f": equal lengths, 1/s.
    CHECK(e.qdot.major.length == Approx(e.f.major.length).epsilon(kSvTol));
    // Axes: image of the input unit vector along V is s·U.
    CHECK((*k.J * e.tau.major.dir).norm() == Approx(e.xdot.major.length).epsilon(kSvTol));
    CHECK(parallelDirs(*k.J * e.tau.major.dir, e.xdot.major.dir, 1e-7));
    // Each ellipse is the image of the unit circle: |M v| for unit v stays within the axes.
    CHECK((*k.Jinv * e.xdot.minor.dir).norm() == Approx(e.qdot.major.length).epsilon(kSvTol));
  }
}

TEST_CASE("ellipses at a 'both' singularity are reported undefined / never NaN") {
  const Design d;
  // Leg 1 extended and bars l2, l3 aligned at once: B2 = 0.6 u(θ1) with |B2 − A2| = l4.
  const double t1 = std::acos((0.36 + d.l5 * d.l5 - d.l4 * d.l4) / (2.0 * 0.6 * d.l5));
  const Vec2 b2 = 0.6 * unit(t1);
  const Pose p{Vec2(t1, std::atan2(b2.y(), b2.x() - d.l5)), 0.4 * unit(t1), 0.2 * unit(t1), b2};
  Kinetostatics k;
  computeKinetostatics(d, p, k);
  CHECK(k.kind == SingularityKind::Both);
  Ellipses e;
  computeEllipses(k, e);
  CHECK(!e.defined);
  CHECK(std::isfinite(e.xdot.major.length));
}
