// 3-RRR Jacobians, units, ellipsoids and statics (rrr/kinetostatics.hpp): J·J_inv = I, A, B,
// J and J_inv against finite differences, the characteristic-length identities, the plane
// views of the ellipsoids, and the statics at a parallel singularity (eqs. 15–16 generalised).
#include "fivebar/rrr/kinetostatics.hpp"
#include "fivebar/rrr/slices.hpp"
#include "rrr_fixtures.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

using fivebar::kPi;
using fivebar::LocusKind;
using fivebar::Sign;
using fivebar::SingularityKind;
using fivebar::StaticsCase;
using fivebar::EllipsoidsN;
using fivebar::Mat2;
using fivebar::Vec2;
using fivebar::rrr::Vec3;
using fivebar::cross;
using namespace fivebar::rrr;
using namespace fivebar::rrr::testing;

namespace {
constexpr double kIdentityTol = 1e-9;   // |J J_inv − I|
constexpr double kFdStep = 1e-6;        // central differences, m or rad
constexpr double kFdTol = 1e-6;         // relative to the matrix norm
constexpr double kFdMinProximity = 0.05;  // σmin/σmax of A_h, and each leg's |sin elbow|, for finite differences
constexpr double kUnitsTol = 1e-12;     // relative: identities exact up to rounding
constexpr double kMonotoneSlack = 1e-12;
constexpr double kStaticsTol = 1e-9;    // relative equilibrium residual
constexpr double kConcurrencyTol = 1e-9;  // m: distance of O to each distal bar's line
const double kLengths[] = {0.005, 0.02, 0.05, 0.2, 1.0, 10.0};  // m

// A pose exactly on a parallel curve of the default design at φ = 0 (a traced vertex).
Pose parallelPose(const Design& d, Working& w) {
  SliceSet s;
  computeWorkspaceSlice(d, 0.0, s);
  for (const SliceCurve& c : s.curves) {
    if (c.kind != LocusKind::Parallel || c.count < 5) continue;
    const Vec2 p = s.points[c.begin + c.count / 2];
    const InverseSolutions ik = solveInverse(d, Vec3(p.x(), p.y(), 0.0));
    for (int k = 0; k < ik.count; ++k)
      if (ik.working[k] == c.working) { w = c.working; return ik.pose[k]; }
  }
  return Pose{};
}
}  // namespace

TEST_CASE("rrr Jacobians: J J_inv = I / A and B against finite differences of C / J and J_inv against finite differences of FK and IK") {
  std::mt19937 rng(4);
  for (int t = 0; t < 300; ++t) {
    const Design d = t < 100 ? Design{} : randomDesign(rng);
    Working w;
    const Pose p = randomPose(d, rng, &w);
    Kinetostatics k;
    computeKinetostatics(d, p, platformCircumradius(d), k);
    if (k.h.kind != SingularityKind::Regular) continue;
    REQUIRE(k.J);
    REQUIRE(k.Jinv);
    CHECK((*k.J * *k.Jinv - Mat3::Identity()).norm() < kIdentityTol * (1.0 + k.J->norm() * k.Jinv->norm()));
    // Finite differences need room: skip poses near a singularity (their O(h²) error grows).
    if (k.h.parallelProximity < kFdMinProximity) continue;
    bool legNearSerial = false;  // |sin| of a leg's elbow angle
    for (int i = 0; i < 3; ++i) legNearSerial = legNearSerial || std::fabs(k.m.B(i, i)) < kFdMinProximity * 2.0 * d.l1[i] * d.l2[i];
    if (legNearSerial) continue;
    CHECK((*k.h.J * *k.h.Jinv - Mat3::Identity()).norm() < kIdentityTol);
    // A = ∂C/∂x and B = ∂C/∂q.
    Mat3 Afd, Bfd;
    for (int j = 0; j < 3; ++j) {
      Vec3 e = Vec3::Zero();
      e(j) = kFdStep;
      Afd.col(j) = (constraints(d, p.q, p.x + e) - constraints(d, p.q, p.x - e)) / (2 * kFdStep);
      Bfd.col(j) = (constraints(d, p.q + e, p.x) - constraints(d, p.q - e, p.x)) / (2 * kFdStep);
    }
    CHECK((Afd - k.m.A).norm() <= kFdTol * k.m.A.norm());
    CHECK((Bfd - k.m.B).norm() <= kFdTol * k.m.B.norm());
    // J = ∂x/∂q along the FK branch, J_inv = ∂q/∂x along the IK branch.
    Mat3 Jfd, Jifd;
    for (int j = 0; j < 3; ++j) {
      Vec3 e = Vec3::Zero();
      e(j) = kFdStep;
      Vec3 xp = p.x, xm = p.x;
      REQUIRE(refineForward(d, p.q + e, xp));
      REQUIRE(refineForward(d, p.q - e, xm));
      Jfd.col(j) = (xp - xm) / (2 * kFdStep);
      Vec3 qs[2];
      for (int s = 0; s < 2; ++s) {
        const InverseSolutions ik = solveInverse(d, p.x + (s ? -e : e));
        for (int m = 0; m < ik.count; ++m)
          if (ik.working[m] == w) qs[s] = ik.pose[m].q;
      }
      Jifd.col(j) = Vec3(wrapPi(qs[0](0) - qs[1](0)), wrapPi(qs[0](1) - qs[1](1)), wrapPi(qs[0](2) - qs[1](2))) / (2 * kFdStep);
    }
    CHECK((Jfd - *k.J).norm() <= kFdTol * k.J->norm());
    CHECK((Jifd - *k.Jinv).norm() <= kFdTol * k.Jinv->norm());
  }
}

TEST_CASE("rrr units: det A does not depend on L / sigma(J_h) changes with L as predicted / the translational ellipses do not") {
  std::mt19937 rng(8);
  for (int t = 0; t < 200; ++t) {
    const Design d = t < 50 ? Design{} : randomDesign(rng);
    const Pose p = randomPose(d, rng);
    Kinetostatics k1;
    computeKinetostatics(d, p, 1.0, k1);
    if (k1.h.kind != SingularityKind::Regular) continue;
    const double detJ = k1.J->determinant();
    const Vec3 row3 = k1.J->row(2).transpose();
    Vec3 prev = Vec3::Zero();
    TranslationalEllipses t1;
    computeTranslationalEllipses(k1, t1);
    for (double L : kLengths) {
      Kinetostatics k;
      computeKinetostatics(d, p, L, k);
      CHECK(k.m.detA == k1.m.detA);                                   // the SI det A: no L in it
      CHECK(std::fabs(k.detAh * L - k.m.detA) <= kUnitsTol * std::fabs(k.m.detA));  // det A_h = det A / L
      CHECK((*k.J - *k1.J).norm() <= kUnitsTol * k1.J->norm());       // J in SI does not change
      // Π σ_i(J_h) = |det J_h| = L |det J|
      CHECK(std::fabs(k.sigma.prod() - L * std::fabs(detJ)) <= 1e-9 * L * std::fabs(detJ));
      // each σ_i is non-decreasing in L (J_hᵀJ_h = Jᵀ diag(1, 1, L²) J grows with L)
      for (int i = 0; i < 3; ++i) CHECK(k.sigma(i) >= prev(i) * (1.0 - kMonotoneSlack));
      prev = k.sigma;
      // E_ẋ: its projection on the (ẋ, ẏ) plane does not depend on L; its third semi-axis
      // (the reach along L φ̇) is L |row 3 of J|.
      EllipsoidsN<3> e;
      computeEllipsoids(k, e);
      REQUIRE(e.defined);
      const PlaneView v = viewInPlane(e.xdot, 0, 1);
      CHECK(v.normalHalfExtent == Approx(L * row3.norm()).epsilon(1e-9));
      const Eigen::Matrix<double, 2, 3> Jt = k1.J->topRows<2>();
      const Eigen::SelfAdjointEigenSolver<Mat2> es(Jt * Jt.transpose());
      CHECK(v.projection.major.length == Approx(std::sqrt(es.eigenvalues()(1))).epsilon(1e-9));
      CHECK(v.projection.minor.length == Approx(std::sqrt(es.eigenvalues()(0))).epsilon(1e-9));
      TranslationalEllipses tr;
      computeTranslationalEllipses(k, tr);
      REQUIRE(tr.velocityDefined);
      CHECK(tr.velocity.major.length == Approx(t1.velocity.major.length).epsilon(1e-9));
      CHECK(tr.force.minor.length == Approx(t1.force.minor.length).epsilon(1e-9));
      // Statics at a regular pose: τ = −Jᵀ w whatever L.
      const Vec3 wr(1.0, -2.0, 0.05);
      Statics st;
      solveStatics(k, wr, st);
      CHECK(st.s.result == StaticsCase::Unique);
      CHECK((st.s.tau + k1.J->transpose() * wr).norm() <= 1e-9 * (1.0 + st.s.tau.norm()));
    }
    // σ_max(L) / L → |row 3 of J| as L → ∞
    Kinetostatics big;
    computeKinetostatics(d, p, 1e3, big);
    if (big.h.J) CHECK(big.sigma(0) / 1e3 == Approx(row3.norm()).epsilon(1e-4));
  }
}

TEST_CASE("rrr ellipsoids: the velocity ellipsoid in the plane / the section is inside the projection / reciprocal lengths") {
  std::mt19937 rng(12);
  const Design d;
  for (int t = 0; t < 100; ++t) {
    const Pose p = randomPose(d, rng);
    Kinetostatics k;
    computeKinetostatics(d, p, platformCircumradius(d), k);
    EllipsoidsN<3> e;
    computeEllipsoids(k, e);
    if (!e.defined) continue;
    for (int i = 0; i < 3; ++i) {
      CHECK(e.f.lengths(i) * e.xdot.lengths(2 - i) == Approx(1.0).epsilon(1e-9));
      CHECK(e.xdot.lengths(i) == Approx(e.tau.lengths(i)).epsilon(1e-12));
    }
    const PlaneView v = viewInPlane(e.xdot, 0, 1);
    CHECK(v.section.major.length <= v.projection.major.length * (1 + 1e-12));
    CHECK(v.section.minor.length <= v.projection.minor.length * (1 + 1e-12));
    CHECK(v.projection.major.length <= e.xdot.lengths(0) * (1 + 1e-12));
  }
}

TEST_CASE("rrr statics at a parallel singularity: resisted wrenches pass through the instant centre / the torques form a line") {
  const Design d;
  Working w;
  const Pose p = parallelPose(d, w);
  REQUIRE(closureError(d, p) < 1e-12);
  for (double L : kLengths) {
    Kinetostatics k;
    computeKinetostatics(d, p, L, k);
    REQUIRE((k.h.kind == SingularityKind::Parallel));
    Statics st;
    const Vec2 f(0.7, -1.3);
    // A force through O: m_z about p = cross(O − p, f).
    Statics probe;
    solveStatics(k, Vec3(1, 0, 0), probe);
    REQUIRE(probe.parallel);
    REQUIRE(probe.rankA == 2);
    REQUIRE(probe.concurrent);
    const Vec2 O = probe.centre, pp(p.x.x(), p.x.y());
    for (int i = 0; i < 3; ++i) {  // the three distal bars' lines meet at O
      const Vec2 dir = (p.c[i] - p.b[i]).normalized();
      CHECK(std::fabs(cross(dir, O - p.c[i])) < kConcurrencyTol);
    }
    const Vec3 wr(f.x(), f.y(), cross(O - pp, f));
    solveStatics(k, wr, st);
    REQUIRE(st.s.result == StaticsCase::Line);
    CHECK(st.s.nullity == 1);
    CHECK(st.work < 1e-9);
    // Every τ = τ0 + s d balances w: λ = B⁻ᵀτ gives Aᵀλ = w (eq. 15 generalised).
    for (double s : {-3.0, 0.0, 2.5}) {
      const Vec3 tau = st.s.tau + s * st.s.basis.col(0);
      const Vec3 lambda = k.m.B.transpose().fullPivLu().solve(tau);
      CHECK((k.m.A.transpose() * lambda - wr).norm() <= kStaticsTol * wr.norm() * 10.0);
    }
    // A wrench that does work on the uncontrolled twist is not resisted.
    solveStatics(k, Vec3(f.x(), f.y(), cross(O - pp, f) + 0.5), st);
    CHECK(st.s.result == StaticsCase::NotResistible);
    CHECK(st.s.tau.norm() == 0.0);
  }
  // Never NaN: a non-finite wrench.
  Kinetostatics k;
  computeKinetostatics(d, p, 0.05, k);
  Statics st;
  solveStatics(k, Vec3(std::nan(""), 0, 0), st);
  CHECK(st.s.result == StaticsCase::NotResistible);
  CHECK(st.s.tau.allFinite());
}

TEST_CASE("rrr at a parallel singularity: det A = 0 whatever L / E_xdot is unbounded / the projection is a strip") {
  const Design d;
  Working w;
  const Pose p = parallelPose(d, w);
  for (double L : kLengths) {
    Kinetostatics k;
    computeKinetostatics(d, p, L, k);
    const double scale = k.m.A.row(0).norm() * k.m.A.row(1).norm() * k.m.A.row(2).norm();
    CHECK(std::fabs(k.m.detA) / scale < 1e-12);
    CHECK(k.sigmaUnbounded == 1);
    EllipsoidsN<3> e;
    computeEllipsoids(k, e);
    REQUIRE(e.defined);
    CHECK(e.xdot.unbounded[0]);
    CHECK(e.f.lengths(2) == 0.0);  // E_f flat: the wrenches it cannot produce
    const PlaneView v = viewInPlane(e.xdot, 0, 1);
    CHECK((v.projection.major.unbounded || v.normalUnbounded));
  }
}

TEST_CASE("rrr FK near a tangency: at a parallel singularity the merged mode is found / just beside it both modes are") {
  const Design d;
  Working w;
  const Pose p = parallelPose(d, w);
  const double r = platformCircumradius(d);
  const ForwardSolutions at = solveForward(d, p.q);
  double best = 1e9;
  for (int m = 0; m < at.count; ++m) best = std::min(best, poseGap(at.pose[m].x, p.x, r));
  CHECK(best < 1e-6);  // a double root: found to about √ε
  for (double eps : {1e-3, 1e-5, 1e-7, 1e-9}) {
    int bestPair = 0;
    for (int k = 0; k < 3; ++k)
      for (double sgn : {-1.0, 1.0}) {
        Vec3 q = p.q;
        q(k) += sgn * eps;
        const ForwardSolutions fk = solveForward(d, q);
        int near = 0, pos = 0;
        for (int m = 0; m < fk.count; ++m)
          if (poseGap(fk.pose[m].x, p.x, r) < 1e-2) {
            ++near;
            pos += fk.detA[m] > 0.0 ? 1 : 0;
          }
        if (near == 2 && pos == 1) bestPair = 2;  // the two modes about to merge, det A of both signs
      }
    INFO("eps = " << eps);
    CHECK(bestPair == 2);
  }
}
