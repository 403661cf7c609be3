// Jacobians in homogenised units, ellipsoids, their plane views, the translational ellipses
// and the statics of the 3-RRR (rrr/kinetostatics.hpp, eqs. (2)–(8), (15), (16) for N = 3).
#include "fivebar/rrr/kinetostatics.hpp"

#include "fivebar/svd2.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace fivebar::rrr {

namespace {

constexpr double kAxisEps = 1e-12;  // a projected unit direction this short is zero

// The two ellipses below come from symmetric positive semi-definite 2×2 matrices, whose
// eigen-decomposition is their SVD: the closed-form computeSvd2 (svd2.hpp) gives it, with
// the values decreasing and unit vectors in V. (Eigen's SelfAdjointEigenSolver, used here
// before, weighed ~17 KB of wasm for these 2×2s: issue 12.)

// Ellipse {z : zᵀ S⁻¹ z ≤ 1} from its shape matrix S (semi-axes √eig S), PSD.
Ellipse fromShape(const Mat2& S) {
  Ellipse e;
  const Svd2 es = computeSvd2(S);
  e.major.length = std::sqrt(es.s(0));
  e.major.dir = es.V.col(0);
  e.minor.length = std::sqrt(es.s(1));
  e.minor.dir = es.V.col(1);
  return e;
}

// Ellipse {z : zᵀ Q z ≤ 1} (semi-axes 1/√eig Q); a zero eigenvalue is an unbounded axis.
Ellipse fromForm(const Mat2& Q) {
  Ellipse e;
  const Svd2 es = computeSvd2(Q);
  const Vec2 mu(es.s(1), es.s(0));  // increasing: the smallest is the major axis
  const double tr = std::max(std::fabs(mu(0)) + std::fabs(mu(1)), 1e-300);
  const bool inf0 = !(mu(0) > 1e-14 * tr), inf1 = !(mu(1) > 1e-14 * tr) || !(tr > 1e-300);
  e.major.dir = es.V.col(1);
  e.minor.dir = es.V.col(0);
  e.major.unbounded = inf0;
  e.major.length = inf0 ? 0.0 : 1.0 / std::sqrt(mu(0));
  e.minor.unbounded = inf1;
  e.minor.length = inf1 ? 0.0 : 1.0 / std::sqrt(mu(1));
  return e;
}

}  // namespace

void computeKinetostatics(const Design& d, const Pose& pose, double L, Kinetostatics& out,
                          const SingularityTolerances& tol) {
  out = Kinetostatics{};
  if (!(std::isfinite(L) && L > 0.0)) L = platformCircumradius(d);
  out.L = L;
  out.x = pose.x;
  out.m = computeVelocityMatrices(d, pose);
  if (!out.m.A.allFinite() || !out.m.B.allFinite()) {
    out.m = VelocityMatrices{};
    out.h.kind = SingularityKind::Both;
    out.h.parallelProximity = out.h.serialProximity = 0.0;
    return;
  }
  out.Ah = out.m.A;
  out.Ah.col(2) /= L;
  out.detAh = out.Ah.determinant();
  computeKinetostaticsN<3>(out.Ah, out.m.B, out.h, tol);
  const Vec3 Dinv(1.0, 1.0, 1.0 / L), D(1.0, 1.0, L);
  if (out.h.J) out.J = Mat3(Dinv.asDiagonal() * *out.h.J);
  if (out.h.Jinv) out.Jinv = Mat3(*out.h.Jinv * D.asDiagonal());
  EllipsoidsN<3> e;
  computeEllipsoidsN<3>(out.h, e);
  if (e.defined) {
    out.sigma = e.xdot.lengths;
    for (int i = 0; i < 3; ++i) out.sigmaUnbounded += e.xdot.unbounded[i] ? 1 : 0;
  }
}

void computeEllipsoids(const Kinetostatics& k, EllipsoidsN<3>& out) { computeEllipsoidsN<3>(k.h, out); }

PlaneView viewInPlane(const EllipsoidN<3>& e, int i, int j) {
  PlaneView v;
  const int n = 3 - i - j;
  Mat2 S = Mat2::Zero(), Q = Mat2::Zero();
  double normal2 = 0.0;
  int nUnb = 0, nFlat = 0;
  Vec2 unbDir[3], flatDir[3];
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = e.axes.col(k);
    const Vec2 aP(a(i), a(j));
    const double len = e.lengths(k);
    if (e.unbounded[k]) {
      if (std::fabs(a(n)) > kAxisEps) v.normalUnbounded = true;
      if (aP.norm() > kAxisEps) unbDir[nUnb++] = aP.normalized();
      continue;
    }
    S += len * len * aP * aP.transpose();
    normal2 += len * len * a(n) * a(n);
    if (len > 0.0) Q += aP * aP.transpose() / (len * len);
    else if (aP.norm() > kAxisEps) flatDir[nFlat++] = aP.normalized();
  }
  v.normalHalfExtent = v.normalUnbounded ? 0.0 : std::sqrt(normal2);
  // Projection: the shadow of the bounded part, swept along the projected unbounded axes.
  if (nUnb == 0) {
    v.projection = fromShape(S);
  } else if (nUnb == 1 || std::fabs(cross(unbDir[0], unbDir[1])) <= kAxisEps) {
    const Vec2 nd = perp(unbDir[0]);
    v.projection.major = SemiAxis{0.0, unbDir[0], true};
    v.projection.minor = SemiAxis{std::sqrt(std::max(0.0, nd.dot(S * nd))), nd, false};
  } else {
    v.projection.major = SemiAxis{0.0, Vec2(1, 0), true};
    v.projection.minor = SemiAxis{0.0, Vec2(0, 1), true};
  }
  // Section through the centre: zᵀ Q z ≤ 1 within the plane, with the flat axes' constraints.
  if (nFlat == 0) {
    v.section = fromForm(Q);
  } else if (nFlat == 1 || std::fabs(cross(flatDir[0], flatDir[1])) <= kAxisEps) {
    const Vec2 u = perp(flatDir[0]);
    const double q = u.dot(Q * u);
    const bool inf = !(q > 1e-14 * std::max(Q.trace(), 1e-300));
    v.section.major = SemiAxis{inf ? 0.0 : 1.0 / std::sqrt(q), u, inf};
    v.section.minor = SemiAxis{0.0, flatDir[0], false};
  } else {
    v.section.major = SemiAxis{0.0, Vec2(1, 0), false};
    v.section.minor = SemiAxis{0.0, Vec2(0, 1), false};
  }
  return v;
}

void computeTranslationalEllipses(const Kinetostatics& k, TranslationalEllipses& out) {
  out = TranslationalEllipses{};
  if (k.Jinv) {
    const Eigen::Matrix<double, 3, 2> Jt = k.Jinv->leftCols<2>();
    out.velocityDefined = true;
    out.velocity = fromForm(Jt.transpose() * Jt);
  }
  if (k.J) {
    const Eigen::Matrix<double, 2, 3> Jt = k.J->topRows<2>();
    out.forceDefined = true;
    out.force = fromForm(Jt * Jt.transpose());
  }
}

void solveStatics(const Kinetostatics& k, const Vec3& w, Statics& out, double resistTol) {
  out = Statics{};
  const Vec3 wh(w.x(), w.y(), w.z() / k.L);
  solveStaticsN<3>(k.Ah, k.m.B, k.h, wh, out.s, resistTol);
  out.parallel = k.h.kind == SingularityKind::Parallel || k.h.kind == SingularityKind::Both;
  if (!out.parallel || !k.Ah.allFinite()) return;
  Eigen::JacobiSVD<Mat3> svd(k.Ah, Eigen::ComputeFullV);
  const Vec3 s = svd.singularValues();
  out.rankA = 0;
  for (int i = 0; i < 3; ++i) out.rankA += s(i) > SingularityTolerances{}.parallel * s(0) ? 1 : 0;
  const Vec3 th = svd.matrixV().col(2);  // A_h t_h = 0, |t_h| = 1
  out.twist = Vec3(th(0), th(1), th(2) / k.L);
  const Vec2 v(out.twist(0), out.twist(1));
  if (std::fabs(th(2)) > 1e-9) {
    out.concurrent = true;
    out.centre = Vec2(k.x.x(), k.x.y()) + perp(v) / out.twist(2);
  } else {
    out.forceDir = perp(v).normalized();
  }
  const double whn = wh.norm();
  out.work = whn > 0.0 && std::isfinite(whn) ? std::fabs(wh.dot(th)) / whn : 0.0;
}

}  // namespace fivebar::rrr
