// Dynamics of the five-bar in the bar angles q4 = (θ1, α1, α2, θ2) (see dynamics.hpp):
//   M q̈ + h = Q + Gᵀλ,  G q̈ = −Ġq̇   →   S λ = −Ġq̇ − G M⁻¹(Q − h),  S = G M⁻¹ Gᵀ,
//   q̈ = M⁻¹(Q − h + Gᵀλ).
// Everything is fixed-size 2×2 algebra on the two leg blocks (θ1, α1) and (θ2, α2).
#include "fivebar/dynamics.hpp"

#include "dynamics_detail.hpp"
#include "fivebar/small_lu.hpp"

#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar {

namespace {

std::string fmtField(const char* name, double v, const char* rule) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s = %g: %s", name, v, rule);
  return buf;
}

}  // namespace

Check checkDynamics(const DynamicsParams& p) {
  static const char* massNames[4] = {"mass[0]", "mass[1]", "mass[2]", "mass[3]"};
  for (int i = 0; i < 4; ++i) {
    const double m = p.mass[static_cast<size_t>(i)];
    if (!std::isfinite(m) || m < kMinMass || m > kMaxMass)
      return {false, fmtField(massNames[i], m, "a bar mass must be a finite number in [1e-4, 1000] kg")};
  }
  const struct {
    const char* name;
    double v;
  } fr[5] = {{"friction.A1", p.friction.A1}, {"friction.A2", p.friction.A2},
             {"friction.B1", p.friction.B1}, {"friction.B2", p.friction.B2},
             {"friction.P", p.friction.P}};
  for (const auto& f : fr) {
    if (!std::isfinite(f.v) || f.v < 0.0 || f.v > kMaxFriction)
      return {false, fmtField(f.name, f.v, "a friction coefficient must be a finite number in [0, 100] N·m·s/rad")};
  }
  return {};
}

Vec4 barAnglesOf(const Pose& s) {
  const Vec2 u1 = s.p - s.b1, u2 = s.p - s.b2;
  Vec4 q;
  q << s.q.x(), std::atan2(u1.y(), u1.x()), std::atan2(u2.y(), u2.x()), s.q.y();
  return q;
}

Pose poseOf(const Design& d, const Vec4& q) {
  Pose s;
  s.q = Vec2(q[kTheta1], q[kTheta2]);
  s.b1 = d.l1 * unit(q[kTheta1]);
  s.b2 = Vec2(d.l5, 0.0) + d.l4 * unit(q[kTheta2]);
  s.p = s.b1 + d.l2 * unit(q[kAlpha1]);
  return s;
}

Vec2 loopClosure(const Design& d, const Vec4& q) {
  return d.l1 * unit(q[kTheta1]) + d.l2 * unit(q[kAlpha1]) - Vec2(d.l5, 0.0) -
         d.l4 * unit(q[kTheta2]) - d.l3 * unit(q[kAlpha2]);
}

Mat24 constraintJacobian(const Design& d, const Vec4& q) {
  Mat24 G;
  G.col(kTheta1) = d.l1 * perp(unit(q[kTheta1]));
  G.col(kAlpha1) = d.l2 * perp(unit(q[kAlpha1]));
  G.col(kAlpha2) = -d.l3 * perp(unit(q[kAlpha2]));
  G.col(kTheta2) = -d.l4 * perp(unit(q[kTheta2]));
  return G;
}

Mat4 massMatrix(const Design& d, const DynamicsParams& p, const Vec4& q) {
  detail::Terms t;
  detail::evalTerms(d, p, q, t);
  Mat4 M = Mat4::Zero();
  M(kTheta1, kTheta1) = t.M1(0, 0);
  M(kTheta1, kAlpha1) = M(kAlpha1, kTheta1) = t.M1(0, 1);
  M(kAlpha1, kAlpha1) = t.M1(1, 1);
  M(kTheta2, kTheta2) = t.M2(0, 0);
  M(kTheta2, kAlpha2) = M(kAlpha2, kTheta2) = t.M2(0, 1);
  M(kAlpha2, kAlpha2) = t.M2(1, 1);
  return M;
}

double kineticEnergy(const Design& d, const DynamicsParams& p, const Vec4& q, const Vec4& qd) {
  detail::Terms t;
  detail::evalTerms(d, p, q, t);
  const Vec2 v1(qd[kTheta1], qd[kAlpha1]), v2(qd[kTheta2], qd[kAlpha2]);
  return 0.5 * (v1.dot(t.M1 * v1) + v2.dot(t.M2 * v2));
}

Check barRatesOf(const Design& d, const Vec4& q, const Vec2& omega, Vec4& qd) {
  // G_α (α̇1, α̇2) = −(G_θ1 θ̇1 + G_θ2 θ̇2)
  const Mat24 G = constraintJacobian(d, q);
  Mat2 Ga;
  Ga.col(0) = G.col(kAlpha1);
  Ga.col(1) = G.col(kAlpha2);
  const Vec2 rhs = -(G.col(kTheta1) * omega.x() + G.col(kTheta2) * omega.y());
  const double det = Ga.determinant();
  Vec2 ad;
  constexpr double kParallelTol = 1e-9;  // relative: |det G_α| / (l2 l3)
  constexpr double kAdmissibleTol = 1e-9;  // relative residual of the velocity equation
  if (std::fabs(det) > kParallelTol * d.l2 * d.l3) {
    ad = inverse2(Ga, det) * rhs;
  } else {
    // α1 ∥ α2: G_α has rank 1 with column space n = e⊥(α1); min-norm least squares.
    const Vec2 n = perp(unit(q[kAlpha1]));
    const Vec2 coef(d.l2, -d.l3 * n.dot(perp(unit(q[kAlpha2]))));  // G_α = n coefᵀ
    const double r = n.dot(rhs);
    ad = coef * (r / coef.squaredNorm());
    const double scale = d.l1 * std::fabs(omega.x()) + d.l4 * std::fabs(omega.y());
    if ((Ga * ad - rhs).norm() > kAdmissibleTol * (scale > 0.0 ? scale : 1.0))
      return {false, "at a parallel singularity the input velocity omega must be tangent to the "
                     "singularity locus (the aligned bars l2, l3 cannot stretch)"};
  }
  qd << omega.x(), ad.x(), ad.y(), omega.y();
  return {};
}

namespace detail {

void evalTerms(const Design& d, const DynamicsParams& p, const Vec4& q, Terms& t) {
  for (int i = 0; i < 4; ++i) {
    t.s[i] = std::sin(q[i]);
    t.c[i] = std::cos(q[i]);
  }
  finishTerms(d, p, t);
}

void evalTermsOffset(const Design& d, const DynamicsParams& p, const Terms& base, const Vec4& q,
                     const Vec4& delta, Terms& t) {
  for (int i = 0; i < 4; ++i) {
    const double x = delta[i];
    if (!(std::fabs(x) <= kMaxOffset)) {  // large (or NaN) increment: plain libm
      t.s[i] = std::sin(q[i]);
      t.c[i] = std::cos(q[i]);
      continue;
    }
    sinCosOffset(base.s[i], base.c[i], x, t.s[i], t.c[i]);
  }
  finishTerms(d, p, t);
}

void finishTerms(const Design& d, const DynamicsParams& p, Terms& t) {
  const double m1 = p.mass[0], m2 = p.mass[1], m3 = p.mass[2], m4 = p.mass[3];
  // cos(θ1 − α1), cos(θ2 − α2)
  const double c1 = t.c[kTheta1] * t.c[kAlpha1] + t.s[kTheta1] * t.s[kAlpha1];
  const double c2 = t.c[kTheta2] * t.c[kAlpha2] + t.s[kTheta2] * t.s[kAlpha2];
  const double k1 = 0.5 * m2 * d.l1 * d.l2, k2 = 0.5 * m3 * d.l4 * d.l3;
  t.M1 << (m1 / 3.0 + m2) * d.l1 * d.l1, k1 * c1, k1 * c1, m2 * d.l2 * d.l2 / 3.0;
  t.M2 << (m4 / 3.0 + m3) * d.l4 * d.l4, k2 * c2, k2 * c2, m3 * d.l3 * d.l3 / 3.0;
  t.M1inv = inverse2(t.M1, t.M1(0, 0) * t.M1(1, 1) - t.M1(0, 1) * t.M1(1, 0));
  t.M2inv = inverse2(t.M2, t.M2(0, 0) * t.M2(1, 1) - t.M2(0, 1) * t.M2(1, 0));
  // columns l e⊥(angle) = l (−s, c); leg 2 enters g with a minus sign
  t.G1 << -d.l1 * t.s[kTheta1], -d.l2 * t.s[kAlpha1], d.l1 * t.c[kTheta1], d.l2 * t.c[kAlpha1];
  t.G2 << d.l4 * t.s[kTheta2], d.l3 * t.s[kAlpha2], -d.l4 * t.c[kTheta2], -d.l3 * t.c[kAlpha2];
  t.W1 = t.M1inv * t.G1.transpose();
  t.W2 = t.M2inv * t.G2.transpose();
  t.S = t.G1 * t.W1 + t.G2 * t.W2;
  t.detS = t.S(0, 0) * t.S(1, 1) - t.S(0, 1) * t.S(1, 0);
  t.scaleS = (t.S(0, 0) + t.S(1, 1)) * (t.S(0, 0) + t.S(1, 1));  // det/trace² ∈ [0, 1/4]
}

Vec4 forcesMinusBias(const Design& d, const DynamicsParams& p, const Terms& t, const Vec4& qd,
                     const Vec2& tau, const Vec2& f) {
  const Friction& fr = p.friction;
  const double wB1 = qd[kAlpha1] - qd[kTheta1];
  const double wP = qd[kAlpha1] - qd[kAlpha2];
  const double wB2 = qd[kAlpha2] - qd[kTheta2];
  // sin(θ1 − α1), sin(θ2 − α2)
  const double s1 = t.s[kTheta1] * t.c[kAlpha1] - t.c[kTheta1] * t.s[kAlpha1];
  const double s2 = t.s[kTheta2] * t.c[kAlpha2] - t.c[kTheta2] * t.s[kAlpha2];
  const double k1 = 0.5 * p.mass[1] * d.l1 * d.l2, k2 = 0.5 * p.mass[2] * d.l4 * d.l3;
  Vec4 r;
  // f · l e⊥(angle) with e⊥ = (−s, c)
  r[kTheta1] = tau.x() - fr.A1 * qd[kTheta1] + fr.B1 * wB1 +
               d.l1 * (-f.x() * t.s[kTheta1] + f.y() * t.c[kTheta1]) -
               k1 * s1 * qd[kAlpha1] * qd[kAlpha1];
  r[kAlpha1] = -fr.B1 * wB1 - fr.P * wP + d.l2 * (-f.x() * t.s[kAlpha1] + f.y() * t.c[kAlpha1]) +
               k1 * s1 * qd[kTheta1] * qd[kTheta1];
  r[kAlpha2] = fr.P * wP - fr.B2 * wB2 + k2 * s2 * qd[kTheta2] * qd[kTheta2];
  r[kTheta2] = tau.y() - fr.A2 * qd[kTheta2] + fr.B2 * wB2 - k2 * s2 * qd[kAlpha2] * qd[kAlpha2];
  return r;
}

Vec2 gdotQd(const Design& d, const Terms& t, const Vec4& qd) {
  const double w0 = qd[kTheta1] * qd[kTheta1] * d.l1, w1 = qd[kAlpha1] * qd[kAlpha1] * d.l2;
  const double w2 = qd[kAlpha2] * qd[kAlpha2] * d.l3, w3 = qd[kTheta2] * qd[kTheta2] * d.l4;
  return Vec2(-w0 * t.c[kTheta1] - w1 * t.c[kAlpha1] + w2 * t.c[kAlpha2] + w3 * t.c[kTheta2],
              -w0 * t.s[kTheta1] - w1 * t.s[kAlpha1] + w2 * t.s[kAlpha2] + w3 * t.s[kTheta2]);
}

bool solveAccelerations(const Terms& t, const Vec4& r, const Vec2& gdotqd, Vec4& qdd,
                        Vec2& lambda) {
  if (!(std::fabs(t.detS) > kRankTol * t.scaleS)) return false;
  const Vec2 y1 = t.M1inv * Vec2(r[kTheta1], r[kAlpha1]);
  const Vec2 y2 = t.M2inv * Vec2(r[kTheta2], r[kAlpha2]);
  const Vec2 rhs = -gdotqd - t.G1 * y1 - t.G2 * y2;
  lambda = inverse2(t.S, t.detS) * rhs;
  const Vec2 a1 = y1 + t.W1 * lambda, a2 = y2 + t.W2 * lambda;
  qdd << a1.x(), a1.y(), a2.y(), a2.x();
  return true;
}

}  // namespace detail

Accelerations computeAccelerations(const Design& d, const DynamicsParams& p, const Vec4& q,
                                   const Vec4& qd, const Vec2& tau, const Vec2& force) {
  detail::Terms t;
  detail::evalTerms(d, p, q, t);
  Accelerations a;
  a.ok = detail::solveAccelerations(t, detail::forcesMinusBias(d, p, t, qd, tau, force),
                                    detail::gdotQd(d, t, qd), a.qdd, a.lambda);
  return a;
}

InverseDynamics computeInverseDynamics(const Design& d, const DynamicsParams& p, const Vec4& q,
                                       const Vec4& qd, const Vec4& qdd, const Vec2& force) {
  // M q̈ − (Q − h)|τ=0 = E τ + Gᵀ λ  →  [E Gᵀ] (τ, λ) = b
  detail::Terms t;
  detail::evalTerms(d, p, q, t);
  const Vec4 r0 = detail::forcesMinusBias(d, p, t, qd, Vec2::Zero(), force);
  const Vec4 b = massMatrix(d, p, q) * qdd - r0;
  Mat4 K = Mat4::Zero();
  K(kTheta1, 0) = 1.0;
  K(kTheta2, 1) = 1.0;
  K.block<4, 2>(0, 2) = constraintJacobian(d, q).transpose();
  InverseDynamics out;
  const SmallLu<4> lu(K);
  if (!lu.isInvertible()) return out;
  const Vec4 x = lu.solve(b);
  out.tau = Vec2(x[0], x[1]);
  out.lambda = Vec2(x[2], x[3]);
  out.ok = true;
  return out;
}

}  // namespace fivebar
