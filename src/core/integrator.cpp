// The integrators of step() (see integrator.hpp, simulation.hpp).
//
// Fixed: classical RK4, x₁ = x₀ + h/6 (k1 + 2k2 + 2k3 + k4), then the projections.
//
// Adaptive: Dormand–Prince 5(4) (the coefficients of DOPRI5, Hairer–Nørsett–Wanner table
// 5.2), stages k1…k7 with k7 = f(x₁); the 5th-order solution x₁ = x₀ + h Σ bᵢkᵢ is kept
// (local extrapolation), the error estimate is ε = h Σ eᵢkᵢ (eᵢ = bᵢ − b̂ᵢ, b̂ the embedded
// 4th-order weights) and
//     err = maxᵢ |εᵢ| / (tol · max(1, |x₀ᵢ|, |x₁ᵢ|))           (mixed abs./rel., max norm)
// A substep is accepted when err ≤ 1, then projected; the next size is
//     h ← h · min(5, max(0.2, 0.9 · err^(−1/5)))  (after a rejection at most h),  h ≤ dt.
// Substeps land exactly on the end of the macro step (the last one is cut, or stretched
// by at most 1 % to avoid a sliver), so the run stays on the grid t = n·dt where events
// apply. Everything is a deterministic function of (Model, State): bit-identical results.
// k1 is evaluated afresh at the start of each substep, at the projected state (no FSAL
// reuse: the projection moves x₁ slightly and events change θd, f between macro steps).
#include "integrator.hpp"

#include "dopri5.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fivebar::detail {

namespace {

constexpr int kMaxProjectionIters = 4;
// Newton stops when |g|∞ is at round-off of the bar lengths (64 ulp of their sum).
constexpr double kProjectionUlps = 64.0;
// Below this residual (relative to the bar lengths) one Newton step is final.
constexpr double kOneNewtonResidual = 1e-11;
// A projection that leaves more than this residual (relative to the bar lengths; converged
// ones leave ~1e-16) has not converged — the step moved too far for Newton to come back.
constexpr double kMaxProjectedResidual = 1e-12;

// The tableau, the error norm and the step-size controller: dopri5.hpp (shared with the 3-RRR).
using dopri5::kA;
using dopri5::kE;
using dopri5::kMaxShrink;
using dopri5::kMaxSubsteps;
using dopri5::kMinSubstepFraction;
using dopri5::kStretch;
using dopri5::fmaxInline;
using dopri5::scaled;

struct Deriv {
  Vec4 dq, dqd;
  Vec2 dz;
};

// ẋ at (q, q̇, z) with the configuration terms t already evaluated at q.
bool evalDeriv(const Model& m, const Terms& t, const Vars& x, const State& s, Deriv& out) {
  const Vec2 tau = computeControlTorque(m.design, m.dynamics, m.control, x.q, x.qd, x.z, s.setpoint);
  Vec2 lambda;
  if (!solveAccelerations(t, forcesMinusBias(m.design, m.dynamics, t, x.qd, tau, s.force),
                          gdotQd(m.design, t, x.qd), out.dqd, lambda))
    return false;
  out.dq = x.qd;
  out.dz = Vec2(s.setpoint.x() - x.q[kTheta1], s.setpoint.y() - x.q[kTheta2]);
  return true;
}

Vec2 closureFromTerms(const Design& d, const Terms& t) {
  return Vec2(d.l1 * t.c[kTheta1] + d.l2 * t.c[kAlpha1] - d.l5 - d.l4 * t.c[kTheta2] -
                  d.l3 * t.c[kAlpha2],
              d.l1 * t.s[kTheta1] + d.l2 * t.s[kAlpha1] - d.l4 * t.s[kTheta2] -
                  d.l3 * t.s[kAlpha2]);
}

enum class Projection { Ok, Singular, NotConverged };

// Projects q onto g = 0 and q̇ onto G q̇ = 0 (mass-weighted). Singular if S is singular,
// NotConverged if |g| is still above kMaxProjectedResidual after kMaxProjectionIters.
// After a step |g| is ~1e-13 m, so one Newton step leaves ~|g|²/l ≈ 1e-25 m.
// `base`/`q0`: the step's stage-1 terms and angles (the first evaluation is an offset from them).
Projection project(const Model& m, const Terms& base, const Vec4& q0, Vec4& q, Vec4& qd) {
  const Design& d = m.design;
  const double lsum = d.l1 + d.l2 + d.l3 + d.l4 + d.l5;
  const double tol = kProjectionUlps * std::numeric_limits<double>::epsilon() * lsum;
  Terms t;
  Vec4 qt = q;           // where t was evaluated
  bool stepped = false;  // q moved after t was evaluated
  // Later evaluations are offsets from the previous one too (Newton moves q by ~|g|/l, far
  // below kMaxOffset): no libm sin/cos in the projection.
  const auto reeval = [&] {
    Terms prev = t;
    evalTermsOffset(d, m.dynamics, prev, q, q - qt, t);
    qt = q;
  };
  for (int it = 0;; ++it) {
    if (it == 0)
      evalTermsOffset(d, m.dynamics, base, q, q - q0, t);
    else
      reeval();
    if (!(std::fabs(t.detS) > kRankTol * t.scaleS)) return Projection::Singular;
    const Vec2 g = closureFromTerms(d, t);
    const double gmax = g.cwiseAbs().maxCoeff();
    if (gmax <= tol) break;
    if (it == kMaxProjectionIters) {
      if (!(gmax <= kMaxProjectedResidual * lsum)) return Projection::NotConverged;
      break;
    }
    const Vec2 mu = inverse2(t.S, t.detS) * g;
    const Vec2 d1 = t.W1 * mu, d2 = t.W2 * mu;
    q[kTheta1] -= d1.x();
    q[kAlpha1] -= d1.y();
    q[kTheta2] -= d2.x();
    q[kAlpha2] -= d2.y();
    stepped = true;
    if (gmax <= kOneNewtonResidual * lsum) break;
    stepped = false;  // the next iteration re-evaluates t at the new q
  }
  // The velocity projection needs G at the final q (a near-degenerate loop otherwise left
  // |G q̇| above checkState's bound; found by fuzzing).
  if (stepped) {
    reeval();
    if (!(std::fabs(t.detS) > kRankTol * t.scaleS)) return Projection::Singular;
  }
  const Vec2 v = t.G1 * Vec2(qd[kTheta1], qd[kAlpha1]) + t.G2 * Vec2(qd[kTheta2], qd[kAlpha2]);
  const Vec2 mu = inverse2(t.S, t.detS) * v;
  const Vec2 d1 = t.W1 * mu, d2 = t.W2 * mu;
  qd[kTheta1] -= d1.x();
  qd[kAlpha1] -= d1.y();
  qd[kTheta2] -= d2.x();
  qd[kAlpha2] -= d2.y();
  return Projection::Ok;
}

Outcome projected(const Model& m, const Terms& base, const Vec4& q0, Vars& x) {
  const Projection pr = project(m, base, q0, x.q, x.qd);
  if (pr == Projection::Singular) return Outcome::Locked;
  if (pr == Projection::NotConverged) return Outcome::LeftLoop;
  if (!x.q.allFinite() || !x.qd.allFinite() || !x.z.allFinite()) return Outcome::Diverged;
  return Outcome::Ok;
}

// x0 + Σ h aⱼ kⱼ over the first n stages.
Vars combine(const Vars& x0, double h, const Deriv* k, const double* a, int n) {
  Vars r = x0;
  for (int j = 0; j < n; ++j) {
    if (a[j] == 0.0) continue;
    const double w = h * a[j];
    r.q += w * k[j].dq;
    r.qd += w * k[j].dqd;
    r.z += w * k[j].dz;
  }
  return r;
}

// Stage j at x: terms by angle addition from the substep's first point, then ẋ.
bool stage(const Model& m, const State& s, const Terms& t1, const Vars& x0, const Vars& x, Deriv& k) {
  Terms t;
  evalTermsOffset(m.design, m.dynamics, t1, x.q, x.q - x0.q, t);
  return evalDeriv(m, t, x, s, k);
}

// One DOPRI5 trial of size h from x0 (terms t1, derivative k[0] at x0). Fills x1 (not
// projected) and err; false if a stage failed (locked loop).
bool trialDopri(const Model& m, const State& s, const Terms& t1, const Vars& x0, double h, Deriv* k,
                Vars& x1, double& err) {
  for (int i = 1; i < 7; ++i) {
    const Vars xi = combine(x0, h, k, kA[i], i);
    if (!stage(m, s, t1, x0, xi, k[i])) return false;
    if (i == 6) x1 = xi;  // the 7th stage point is the 5th-order solution
  }
  const Vars e = combine(Vars{Vec4::Zero(), Vec4::Zero(), Vec2::Zero()}, h, k, kE, 7);
  const double tol = m.tolerance;
  err = 0.0;
  for (int i = 0; i < 4; ++i) {
    err = fmaxInline(err, scaled(e.q[i], x0.q[i], x1.q[i], tol));
    err = fmaxInline(err, scaled(e.qd[i], x0.qd[i], x1.qd[i], tol));
  }
  for (int i = 0; i < 2; ++i) err = fmaxInline(err, scaled(e.z[i], x0.z[i], x1.z[i], tol));
  if (!(err == err)) err = std::numeric_limits<double>::infinity();  // NaN: reject, shrink
  return true;
}

}  // namespace

Outcome integrateFixed(const Model& m, const State& s, Vars& v) {
  const double h = m.dt;
  const Design& d = m.design;
  const DynamicsParams& p = m.dynamics;
  Terms t1, t2, t3, t4;
  Deriv k1, k2, k3, k4;
  evalTerms(d, p, v.q, t1);
  if (!evalDeriv(m, t1, v, s, k1)) return Outcome::Locked;
  const Vec4 dq2 = 0.5 * h * k1.dq;
  const Vars x2{v.q + dq2, v.qd + 0.5 * h * k1.dqd, v.z + 0.5 * h * k1.dz};
  evalTermsOffset(d, p, t1, x2.q, dq2, t2);
  if (!evalDeriv(m, t2, x2, s, k2)) return Outcome::Locked;
  const Vec4 dq3 = 0.5 * h * k2.dq;
  const Vars x3{v.q + dq3, v.qd + 0.5 * h * k2.dqd, v.z + 0.5 * h * k2.dz};
  evalTermsOffset(d, p, t1, x3.q, dq3, t3);
  if (!evalDeriv(m, t3, x3, s, k3)) return Outcome::Locked;
  const Vec4 dq4 = h * k3.dq;
  const Vars x4{v.q + dq4, v.qd + h * k3.dqd, v.z + h * k3.dz};
  evalTermsOffset(d, p, t1, x4.q, dq4, t4);
  if (!evalDeriv(m, t4, x4, s, k4)) return Outcome::Locked;
  const double w = h / 6.0;
  Vars x{v.q + w * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq),
         v.qd + w * (k1.dqd + 2.0 * k2.dqd + 2.0 * k3.dqd + k4.dqd),
         v.z + w * (k1.dz + 2.0 * k2.dz + 2.0 * k3.dz + k4.dz)};
  const Outcome o = projected(m, t1, v.q, x);
  if (o == Outcome::Ok) v = x;
  return o;
}

Outcome integrateAdaptive(const Model& m, const State& s, Vars& v, double& hNext, AdaptiveStats& stats) {
  const double dt = m.dt;
  const double hMin = kMinSubstepFraction * dt;
  double h = hNext > 0.0 ? std::fmin(hNext, dt) : dt;
  double done = 0.0;  // time covered within the macro step, s
  Vars x = v;
  Terms t1;
  Deriv k[7];
  bool fresh = false;  // t1, k[0] valid at x
  bool rejectedLast = false;
  while (true) {
    if (stats.substeps + stats.rejected >= kMaxSubsteps) return Outcome::TooManySubsteps;
    if (!fresh) {
      evalTerms(m.design, m.dynamics, x.q, t1);
      if (!evalDeriv(m, t1, x, s, k[0])) return Outcome::Locked;
      fresh = true;
    }
    const double left = dt - done;
    const bool last = h * kStretch >= left;
    const double hs = last ? left : h;
    Vars x1;
    double err = 0.0;
    if (!trialDopri(m, s, t1, x, hs, k, x1, err)) return Outcome::Locked;
    // 0.9 · err^(−1/5), bounded; err = 0 gives the largest growth.
    const double fac = dopri5::growth(err);
    if (err <= 1.0) {
      Outcome o = projected(m, t1, x.q, x1);
      if (o == Outcome::LeftLoop || o == Outcome::Diverged) {  // too far for Newton: shrink
        ++stats.rejected;
        h = kMaxShrink * hs;
        rejectedLast = true;
        if (h < hMin) return o;
        continue;
      }
      if (o != Outcome::Ok) return o;
      ++stats.substeps;
      x = x1;
      fresh = false;
      // The proposal after a cut last substep comes from the size it would have had.
      const double grown = (rejectedLast ? std::fmin(1.0, fac) : fac) * hs;
      rejectedLast = false;
      if (last) {
        hNext = std::fmin(dt, hs < h ? std::fmax(grown, h) : grown);
        v = x;
        return Outcome::Ok;
      }
      done += hs;
      h = std::fmin(dt, grown);
    } else {
      ++stats.rejected;
      rejectedLast = true;
      h = fac * hs;
      if (h < hMin) return Outcome::StepTooSmall;
    }
  }
}

}  // namespace fivebar::detail
