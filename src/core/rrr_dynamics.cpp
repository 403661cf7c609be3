// The 3-RRR's DAE terms (rrr/dynamics.hpp, rrr_dynamics_detail.hpp): mass blocks, constraint
// Jacobian blocks, S = G M⁻¹ Gᵀ, forces, accelerations; and the public helpers over them.
#include "fivebar/rrr/dynamics.hpp"

#include "rrr_dynamics_detail.hpp"
#include "trig_offset.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar::rrr {

namespace {

std::string fieldMessage(const char* name, int i, double v, const char* rule) {
  char buf[192];
  if (i >= 0)
    std::snprintf(buf, sizeof buf, "%s[%d] = %g: %s", name, i, v, rule);
  else
    std::snprintf(buf, sizeof buf, "%s = %g: %s", name, v, rule);
  return buf;
}

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

bool operator==(const DynamicsParams& a, const DynamicsParams& b) {
  return a.l1Mass == b.l1Mass && a.l2Mass == b.l2Mass && a.platformMass == b.platformMass &&
         a.platformInertia == b.platformInertia && a.friction.A == b.friction.A && a.friction.B == b.friction.B &&
         a.friction.C == b.friction.C;
}

Check checkDynamics(const DynamicsParams& p) {
  constexpr const char* kMassRule = "a mass must be a finite number in [1e-4, 1000] kg";
  for (int i = 0; i < 3; ++i) {
    if (!inRange(p.l1Mass[static_cast<size_t>(i)], kMinMass, kMaxMass))
      return {false, fieldMessage("l1_mass", i, p.l1Mass[static_cast<size_t>(i)], kMassRule)};
    if (!inRange(p.l2Mass[static_cast<size_t>(i)], kMinMass, kMaxMass))
      return {false, fieldMessage("l2_mass", i, p.l2Mass[static_cast<size_t>(i)], kMassRule)};
  }
  if (!inRange(p.platformMass, kMinMass, kMaxMass)) return {false, fieldMessage("platform_mass", -1, p.platformMass, kMassRule)};
  if (p.platformInertia && !(inRange(*p.platformInertia, 0.0, kMaxInertia) && *p.platformInertia > 0.0))
    return {false, fieldMessage("platform_inertia", -1, *p.platformInertia,
                                "the platform's inertia about its centroid must be a finite number in (0, 1000] kg·m²")};
  const struct {
    const char* name;
    const std::array<double, 3>& v;
  } fr[3] = {{"friction.A", p.friction.A}, {"friction.B", p.friction.B}, {"friction.C", p.friction.C}};
  for (const auto& f : fr)
    for (int i = 0; i < 3; ++i)
      if (!inRange(f.v[static_cast<size_t>(i)], 0.0, kMaxFriction))
        return {false, fieldMessage(f.name, i, f.v[static_cast<size_t>(i)],
                                    "a friction coefficient must be a finite number in [0, 100] N·m·s/rad")};
  return {};
}

Vec2 platformCentroid(const Design& d) { return (d.platform[0] + d.platform[1] + d.platform[2]) / 3.0; }

double platformInertia(const Design& d, const DynamicsParams& p) {
  if (p.platformInertia) return *p.platformInertia;
  const Vec2 &c1 = d.platform[0], &c2 = d.platform[1], &c3 = d.platform[2];
  return p.platformMass * ((c1 - c2).squaredNorm() + (c2 - c3).squaredNorm() + (c3 - c1).squaredNorm()) / 36.0;
}

namespace detail {

Constants makeConstants(const Design& d, const DynamicsParams& p) {
  Constants k;
  for (int i = 0; i < 3; ++i) {
    const size_t u = static_cast<size_t>(i);
    const double a = d.l1[u], b = d.l2[u], m1 = p.l1Mass[u], m2 = p.l2Mass[u];
    k.a[i] = a;
    k.b[i] = b;
    k.leg11[i] = (m1 / 3.0 + m2) * a * a;
    k.leg12k[i] = 0.5 * m2 * a * b;
    k.leg22[i] = m2 * b * b / 3.0;
  }
  k.mp = p.platformMass;
  k.ig = platformInertia(d, p);
  k.invMp = 1.0 / k.mp;
  k.invIg = 1.0 / k.ig;
  k.g = platformCentroid(d);
  return k;
}

namespace {

int angleIndex(int j) { return j < 6 ? j : kPhi; }  // trig slot j → q9 index

// S = L D Lᵀ of the lower triangle `S` (row-major), into t.l, t.dd, t.dinv, t.regular. On
// locals: stores to t would otherwise be reloaded (the compiler cannot tell they do not
// alias S), and the factorisation is a serial chain a stage waits on.
void factorS(const double (&S)[6][6], Terms& t) {
  double l[6][6], dd[6], dinv[6];
  double smax = 0.0;
  for (int i = 0; i < 6; ++i) smax = S[i][i] > smax ? S[i][i] : smax;  // fmax, inlined (NaN ignored)
  t.regular = smax > 0.0;
  // Fully unrolled (GCC kept the triangular loops, with l in memory): the same operations in
  // the same order, so the same bits.
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
    double dj = S[j][j];
#pragma GCC unroll 6
    for (int k = 0; k < j; ++k) dj -= l[j][k] * l[j][k] * dd[k];
    if (!(dj > kRankTol * smax)) {
      t.regular = false;
      return;
    }
    dd[j] = dj;
    dinv[j] = 1.0 / dj;
#pragma GCC unroll 6
    for (int i = j + 1; i < 6; ++i) {
      double v = S[i][j];
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) v -= l[i][k] * l[j][k] * dd[k];
      l[i][j] = v * dinv[j];
    }
  }
  for (int i = 0; i < 6; ++i) {
    t.dd[i] = dd[i];
    t.dinv[i] = dinv[i];
    for (int k = 0; k < i; ++k) t.l[i][k] = l[i][k];
  }
}

void finishTerms(const Design& d, const Constants& k, Terms& t) {
  for (int i = 0; i < 3; ++i) {
    const double st = t.s[i], ct = t.c[i], sb = t.s[3 + i], cb = t.c[3 + i];
    const double cdiff = ct * cb + st * sb;  // cos(θ − β)
    const double m12 = k.leg12k[i] * cdiff;
    t.M[i] << k.leg11[i], m12, m12, k.leg22[i];
    t.Minv[i] = inverse2(t.M[i], k.leg11[i] * k.leg22[i] - m12 * m12);
    t.L[i] << -k.a[i] * st, -k.b[i] * sb, k.a[i] * ct, k.b[i] * cb;
    t.W[i] = t.Minv[i] * t.L[i].transpose();
  }
  const double sp = t.s[6], cp = t.c[6];
  Mat2 R;
  R << cp, -sp, sp, cp;
  for (int i = 0; i < 3; ++i) t.rc[i] = R * d.platform[static_cast<size_t>(i)];
  t.rg = R * k.g;
  t.invMass = k.invMp;
  t.invInertia = k.invIg;
  t.u = Vec2(-t.rg.y(), t.rg.x());
  for (int i = 0; i < 3; ++i) t.v[i] = Vec2(-(t.rg.y() - t.rc[i].y()), t.rg.x() - t.rc[i].x());
  // The lower triangle of S (all factorS reads; S is symmetric).
  double S[6][6];
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i)
#pragma GCC unroll 3
    for (int j = 0; j <= i; ++j) {
      Mat2 b = (t.invInertia * t.v[i]) * t.v[j].transpose();
      b(0, 0) += t.invMass;
      b(1, 1) += t.invMass;
      if (i == j) b += t.L[i] * t.W[i];
      S[2 * i][2 * j] = b(0, 0);
      S[2 * i + 1][2 * j] = b(1, 0);
      S[2 * i + 1][2 * j + 1] = b(1, 1);
      if (i != j) S[2 * i][2 * j + 1] = b(0, 1);
    }
  factorS(S, t);
}

// The platform's 3×3 mass block about the frame origin (M_p; the dynamics use its closed-form
// inverse instead, see Terms).
Mat3 platformMassBlock(const Constants& k, const Terms& t) {
  const double mp = k.mp;
  Mat3 Mp;
  Mp << mp, 0.0, -mp * t.rg.y(), 0.0, mp, mp * t.rg.x(), -mp * t.rg.y(), mp * t.rg.x(),
      k.ig + mp * t.rg.squaredNorm();
  return Mp;
}

}  // namespace

void evalTerms(const Design& d, const Constants& k, const Vec9& q, Terms& t) {
  for (int j = 0; j < kAngles; ++j) {
#if defined(__GLIBC__)
    // one call for both (g++ did not merge these two): glibc's sincos shares sin's and
    // cos's argument reduction and kernels, so the values are the same bits
    ::sincos(q[angleIndex(j)], &t.s[j], &t.c[j]);
#else
    t.s[j] = std::sin(q[angleIndex(j)]);
    t.c[j] = std::cos(q[angleIndex(j)]);
#endif
  }
  finishTerms(d, k, t);
}

void evalTermsOffset(const Design& d, const Constants& k, const Terms& base, const Vec9& q, const Vec9& delta,
                     Terms& t) {
  for (int j = 0; j < kAngles; ++j) {
    const double x = delta[angleIndex(j)];
    if (!(std::fabs(x) <= fivebar::detail::kMaxOffset)) {
      t.s[j] = std::sin(q[angleIndex(j)]);
      t.c[j] = std::cos(q[angleIndex(j)]);
    } else {
      fivebar::detail::sinCosOffset(base.s[j], base.c[j], x, t.s[j], t.c[j]);
    }
  }
  finishTerms(d, k, t);
}

Vec9 forcesMinusBias(const Constants& k, const DynamicsParams& p, const Terms& t, const Vec9& qd, const Vec3& tau,
                     const Vec3& wrench) {
  Vec9 r = Vec9::Zero();
  const double phid = qd[kPhi];
  for (int i = 0; i < 3; ++i) {
    const size_t u = static_cast<size_t>(i);
    const double th = qd[kTheta0 + i], be = qd[kBeta0 + i];
    const double wB = be - th, wC = phid - be;
    const double sdiff = t.s[i] * t.c[3 + i] - t.c[i] * t.s[3 + i];  // sin(θ − β)
    r[kTheta0 + i] = tau[i] - p.friction.A[u] * th + p.friction.B[u] * wB - k.leg12k[i] * sdiff * be * be;
    r[kBeta0 + i] = -p.friction.B[u] * wB + p.friction.C[u] * wC + k.leg12k[i] * sdiff * th * th;
    r[kPhi] -= p.friction.C[u] * wC;
  }
  r[kX] += wrench.x() + k.mp * phid * phid * t.rg.x();
  r[kY] += wrench.y() + k.mp * phid * phid * t.rg.y();
  r[kPhi] += wrench.z();
  return r;
}

Vec6 gdotQd(const Design&, const Constants& k, const Terms& t, const Vec9& qd) {
  Vec6 g;
  const double w2 = qd[kPhi] * qd[kPhi];
  for (int i = 0; i < 3; ++i) {
    const double th = qd[kTheta0 + i], be = qd[kBeta0 + i];
    const double at = k.a[i] * th * th, bb = k.b[i] * be * be;
    g[2 * i] = -at * t.c[i] - bb * t.c[3 + i] + w2 * t.rc[i].x();
    g[2 * i + 1] = -at * t.s[i] - bb * t.s[3 + i] + w2 * t.rc[i].y();
  }
  return g;
}

Vec9 applyMinv(const Terms& t, const Vec9& v) {
  Vec9 r;
  for (int i = 0; i < 3; ++i) {
    const Vec2 m = t.Minv[i] * Vec2(v[kTheta0 + i], v[kBeta0 + i]);
    r[kTheta0 + i] = m.x();
    r[kBeta0 + i] = m.y();
  }
  const Vec2 vxy(v[kX], v[kY]);
  const double a = (t.u.dot(vxy) - v[kPhi]) * t.invInertia;
  r[kX] = vxy.x() * t.invMass + t.u.x() * a;
  r[kY] = vxy.y() * t.invMass + t.u.y() * a;
  r[kPhi] = -a;
  return r;
}

Vec6 applyG(const Terms& t, const Vec9& v) {
  Vec6 r;
  for (int i = 0; i < 3; ++i) {
    const Vec2 n(t.rc[i].y(), -t.rc[i].x());  // ∂g_i/∂φ = −J R c_i
    r.segment<2>(2 * i) = t.L[i] * Vec2(v[kTheta0 + i], v[kBeta0 + i]) - Vec2(v[kX], v[kY]) + n * v[kPhi];
  }
  return r;
}

Vec9 minvGt(const Terms& t, const Vec6& mu) {
  Vec9 r;
  for (int i = 0; i < 3; ++i) {
    const Vec2 m = t.W[i] * mu.segment<2>(2 * i);
    r[kTheta0 + i] = m.x();
    r[kBeta0 + i] = m.y();
  }
  // the platform rows of M⁻¹Gᵀ: Σ_i (P_i M_p⁻¹)ᵀ μ_i with P_i M_p⁻¹ = [−I/m_p − v_i uᵀ/I_G, v_i/I_G]
  Vec2 msum = Vec2::Zero();
  double sigma = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vec2 mi = mu.segment<2>(2 * i);
    msum += mi;
    sigma += t.v[i].dot(mi);
  }
  sigma *= t.invInertia;
  r[kX] = -msum.x() * t.invMass - t.u.x() * sigma;
  r[kY] = -msum.y() * t.invMass - t.u.y() * sigma;
  r[kPhi] = sigma;
  return r;
}

bool solveAccelerations(const Terms& t, const Vec9& rhs, const Vec6& gdotqd, Vec9& qdd) {
  if (!t.regular) return false;
  const Vec9 a0 = applyMinv(t, rhs);
  const Vec6 lambda = t.solveS(-gdotqd - applyG(t, a0));
  qdd = a0 + minvGt(t, lambda);
  return true;
}

Vec6 closureFromTerms(const Design& d, const Constants& k, const Terms& t, const Vec9& q) {
  Vec6 g;
  for (int i = 0; i < 3; ++i) {
    const Vec2 r = d.base[static_cast<size_t>(i)] + k.a[i] * Vec2(t.c[i], t.s[i]) +
                   k.b[i] * Vec2(t.c[3 + i], t.s[3 + i]) - Vec2(q[kX], q[kY]) - t.rc[i];
    g.segment<2>(2 * i) = r;
  }
  return g;
}

}  // namespace detail

Vec9 jointAnglesOf(const Design&, const Pose& pose) {
  Vec9 q;
  for (int i = 0; i < 3; ++i) {
    const Vec2 bc = pose.c[static_cast<size_t>(i)] - pose.b[static_cast<size_t>(i)];
    q[kTheta0 + i] = pose.q[i];
    q[kBeta0 + i] = std::atan2(bc.y(), bc.x());
  }
  q.tail<3>() = pose.x;
  return q;
}

Vec6 loopClosure(const Design& d, const Vec9& q9) {
  const detail::Constants k = detail::makeConstants(d, DynamicsParams{});
  detail::Terms t;
  detail::evalTerms(d, k, q9, t);
  return detail::closureFromTerms(d, k, t, q9);
}

Mat69 constraintJacobian(const Design& d, const Vec9& q9) {
  const detail::Constants k = detail::makeConstants(d, DynamicsParams{});
  detail::Terms t;
  detail::evalTerms(d, k, q9, t);
  Mat69 G = Mat69::Zero();
  for (int i = 0; i < 3; ++i) {
    G.block<2, 1>(2 * i, kTheta0 + i) = t.L[i].col(0);
    G.block<2, 1>(2 * i, kBeta0 + i) = t.L[i].col(1);
  }
  for (int i = 0; i < 3; ++i) {
    G.block<2, 2>(2 * i, kX) = -Eigen::Matrix2d::Identity();
    G(2 * i, kPhi) = t.rc[i].y();
    G(2 * i + 1, kPhi) = -t.rc[i].x();
  }
  return G;
}

Mat9 massMatrix(const Design& d, const DynamicsParams& p, const Vec9& q9) {
  const detail::Constants k = detail::makeConstants(d, p);
  detail::Terms t;
  detail::evalTerms(d, k, q9, t);
  Mat9 M = Mat9::Zero();
  for (int i = 0; i < 3; ++i) {
    M(kTheta0 + i, kTheta0 + i) = t.M[i](0, 0);
    M(kTheta0 + i, kBeta0 + i) = M(kBeta0 + i, kTheta0 + i) = t.M[i](0, 1);
    M(kBeta0 + i, kBeta0 + i) = t.M[i](1, 1);
  }
  M.bottomRightCorner<3, 3>() = detail::platformMassBlock(k, t);
  return M;
}

double kineticEnergy(const Design& d, const DynamicsParams& p, const Vec9& q9, const Vec9& qd9) {
  const detail::Constants k = detail::makeConstants(d, p);
  detail::Terms t;
  detail::evalTerms(d, k, q9, t);
  double e = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vec2 v(qd9[kTheta0 + i], qd9[kBeta0 + i]);
    e += v.dot(t.M[i] * v);
  }
  const Vec3 vp = qd9.tail<3>();
  return 0.5 * (e + vp.dot(detail::platformMassBlock(k, t) * vp));
}

Check jointRatesOf(const Design& d, const Vec9& q9, const Vec3& omega, Vec9& qd9) {
  if (!omega.allFinite()) return {false, "omega: the input rates must be finite numbers"};
  const Mat69 G = constraintJacobian(d, q9);
  // columns β1..3, x, y, φ: the rates the inputs determine
  Eigen::Matrix<double, 6, 6> Gr;
  Gr.leftCols<3>() = G.middleCols<3>(kBeta0);
  Gr.rightCols<3>() = G.rightCols<3>();
  const Vec6 rhs = -(G.leftCols<3>() * omega);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 6, 6>> cod(Gr);
  const Vec6 v = cod.solve(rhs);
  const double scale = designSize(d) * (1.0 + omega.cwiseAbs().maxCoeff());
  constexpr double kAdmissibleTol = 1e-9;  // relative residual of the velocity equations
  if (!v.allFinite() || (Gr * v - rhs).norm() > kAdmissibleTol * scale)
    return {false, "at a parallel singularity the input rates omega must be ones the platform can follow "
                   "(the distal bars are concurrent: one platform motion is not determined by the inputs)"};
  qd9.head<3>() = omega;
  qd9.segment<3>(kBeta0) = v.head<3>();
  qd9.tail<3>() = v.tail<3>();
  return {};
}

double frictionPower(const DynamicsParams& p, const Vec9& qd) {
  double w = 0.0;
  for (int i = 0; i < 3; ++i) {
    const size_t u = static_cast<size_t>(i);
    const double th = qd[kTheta0 + i], be = qd[kBeta0 + i], wB = be - th, wC = qd[kPhi] - be;
    w += p.friction.A[u] * th * th + p.friction.B[u] * wB * wB + p.friction.C[u] * wC * wC;
  }
  return w;
}

}  // namespace fivebar::rrr
