// Fixed-step simulation (see simulation.hpp):
//   x = (q4, q̇4, z) ∈ R¹⁰,  ẋ = (q̇4, q̈4, θd − θ),  RK4 with step dt,
//   then q ← q − M⁻¹Gᵀ S⁻¹ g(q) (Newton, until |g| ≤ tol) and q̇ ← q̇ − M⁻¹Gᵀ S⁻¹ G q̇,
//   S = G M⁻¹ Gᵀ. τ = controller(x) is re-evaluated at every RK4 stage.
#include "fivebar/simulation.hpp"

#include "dynamics_detail.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace fivebar {

namespace {

constexpr int kMaxProjectionIters = 4;
// Newton stops when |g|∞ is at round-off of the bar lengths (64 ulp of their sum).
constexpr double kProjectionUlps = 64.0;
// Below this residual (relative to the bar lengths) one Newton step is final. The velocity
// projection then uses G before that step, off by ~|g| per unit q̇: 1e-11 of ≤ 50 m keeps
// |G q̇| ≤ 5e-10 |q̇|, inside checkState's 1e-9 (1 + |q̇|). (1e-9 broke it; found by fuzzing.)
constexpr double kOneNewtonResidual = 1e-11;
// A projection that leaves more than this residual (relative to the bar lengths; converged
// ones leave ~1e-16) has not converged — the step moved too far for Newton to come back — and
// the step fails instead of returning an open loop. ≤ 5e-11 m for the longest designs.
constexpr double kMaxProjectedResidual = 1e-12;

struct Deriv {
  Vec4 dq, dqd;
  Vec2 dz;
};

bool finite4(const Vec4& v) { return v.allFinite(); }
bool finite2v(const Vec2& v) { return v.allFinite(); }

// ẋ at (q, q̇, z) with the configuration terms t already evaluated at q.
bool evalDeriv(const Model& m, const detail::Terms& t, const Vec4& q, const Vec4& qd, const Vec2& z,
               const State& s, Deriv& out) {
  const Vec2 tau = computeControlTorque(m.design, m.dynamics, m.control, q, qd, z, s.setpoint);
  Vec2 lambda;
  if (!detail::solveAccelerations(t, detail::forcesMinusBias(m.design, m.dynamics, t, qd, tau, s.force),
                                  detail::gdotQd(m.design, t, qd), out.dqd, lambda))
    return false;
  out.dq = qd;
  out.dz = Vec2(s.setpoint.x() - q[kTheta1], s.setpoint.y() - q[kTheta2]);
  return true;
}

Vec2 closureFromTerms(const Design& d, const detail::Terms& t) {
  return Vec2(d.l1 * t.c[kTheta1] + d.l2 * t.c[kAlpha1] - d.l5 - d.l4 * t.c[kTheta2] -
                  d.l3 * t.c[kAlpha2],
              d.l1 * t.s[kTheta1] + d.l2 * t.s[kAlpha1] - d.l4 * t.s[kTheta2] -
                  d.l3 * t.s[kAlpha2]);
}

Mat2 inv2(const Mat2& a, double det) {
  Mat2 r;
  r << a(1, 1), -a(0, 1), -a(1, 0), a(0, 0);
  return r / det;
}

enum class Projection { Ok, Singular, NotConverged };

// Projects q onto g = 0 and q̇ onto G q̇ = 0 (mass-weighted). Singular if S is singular,
// NotConverged if |g| is still above kMaxProjectedResidual after kMaxProjectionIters.
// After an RK4 step |g| is ~1e-13 m, so one Newton step leaves ~|g|²/l ≈ 1e-25 m: the
// terms are then not re-evaluated (G at the uncorrected q is used for the velocity
// projection, an O(|Δq|) ≈ 1e-13 relative difference). Larger residuals iterate.
// `base`/`q0`: the step's stage-1 terms and angles (the first evaluation is an offset from them).
Projection project(const Model& m, const detail::Terms& base, const Vec4& q0, Vec4& q, Vec4& qd) {
  const Design& d = m.design;
  const double tol = kProjectionUlps * std::numeric_limits<double>::epsilon() *
                     (d.l1 + d.l2 + d.l3 + d.l4 + d.l5);
  detail::Terms t;
  bool stepped = false;  // q moved after t was evaluated
  for (int it = 0;; ++it) {
    if (it == 0)
      detail::evalTermsOffset(d, m.dynamics, base, q, q - q0, t);
    else
      detail::evalTerms(d, m.dynamics, q, t);
    if (!(std::fabs(t.detS) > detail::kRankTol * t.scaleS)) return Projection::Singular;
    const Vec2 g = closureFromTerms(d, t);
    const double gmax = g.cwiseAbs().maxCoeff();
    if (gmax <= tol) break;
    if (it == kMaxProjectionIters) {
      if (!(gmax <= kMaxProjectedResidual * (d.l1 + d.l2 + d.l3 + d.l4 + d.l5))) return Projection::NotConverged;
      break;
    }
    const Vec2 mu = inv2(t.S, t.detS) * g;
    const Vec2 d1 = t.W1 * mu, d2 = t.W2 * mu;
    q[kTheta1] -= d1.x();
    q[kAlpha1] -= d1.y();
    q[kTheta2] -= d2.x();
    q[kAlpha2] -= d2.y();
    stepped = true;
    if (gmax <= kOneNewtonResidual * (d.l1 + d.l2 + d.l3 + d.l4 + d.l5)) break;
    stepped = false;  // the next iteration re-evaluates t at the new q
  }
  // The velocity projection needs G at the final q: with G from before the last Newton step
  // a near-degenerate loop (G M⁻¹ Gᵀ badly conditioned) left |G q̇| above checkState's bound
  // (found by fuzzing: 1.4e-8 at |q̇| = 6, dt = 0.01 s, computed torque).
  if (stepped) {
    detail::evalTerms(d, m.dynamics, q, t);
    if (!(std::fabs(t.detS) > detail::kRankTol * t.scaleS)) return Projection::Singular;
  }
  const Vec2 v = t.G1 * Vec2(qd[kTheta1], qd[kAlpha1]) + t.G2 * Vec2(qd[kTheta2], qd[kAlpha2]);
  const Vec2 mu = inv2(t.S, t.detS) * v;
  const Vec2 d1 = t.W1 * mu, d2 = t.W2 * mu;
  qd[kTheta1] -= d1.x();
  qd[kAlpha1] -= d1.y();
  qd[kTheta2] -= d2.x();
  qd[kAlpha2] -= d2.y();
  return Projection::Ok;
}

Vec2 torqueAt(const Model& m, const State& s) {
  return computeControlTorque(m.design, m.dynamics, m.control, s.q, s.qd, s.integral, s.setpoint);
}

std::string prefixed(const char* prefix, const std::string& msg) { return std::string(prefix) + msg; }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <int N>
bool sameBitsV(const Eigen::Matrix<double, N, 1>& a, const Eigen::Matrix<double, N, 1>& b) {
  for (int i = 0; i < N; ++i)
    if (!sameBits(a[i], b[i])) return false;
  return true;
}

Check checkOmega(const Vec2& omega) {
  if (!finite2v(omega) || std::fabs(omega.x()) > kMaxOmega || std::fabs(omega.y()) > kMaxOmega)
    return {false, "omega: must be finite numbers with |ω| ≤ 1000 rad/s"};
  return {};
}

Check finishInit(const Model& m, const Pose& pose, const Vec2& omega, State& out) {
  State s;
  s.q = barAnglesOf(pose);
  const Check v = barRatesOf(m.design, s.q, omega, s.qd);
  if (!v.ok) return {false, "omega: " + v.message};
  s.setpoint = pose.q;
  s.tau = torqueAt(m, s);
  out = s;
  return {};
}

}  // namespace

Check checkModel(const Model& m) {
  const DesignCheck dc = checkDesign(m.design);
  if (!dc.ok) return {false, "design." + dc.message};
  const Check dy = checkDynamics(m.dynamics);
  if (!dy.ok) return {false, "dynamics." + dy.message};
  const Check co = checkControl(m.control);
  if (!co.ok) return {false, "control." + co.message};
  if (!std::isfinite(m.dt) || m.dt < kMinDt || m.dt > kMaxDt) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "dt = %g s: the step must be a finite number in [%g, %g] s",
                  m.dt, kMinDt, kMaxDt);
    return {false, buf};
  }
  // Stiffness vs the fixed step. The reduced inertia seen by actuator i is at least that of
  // its own bar about its pivot, J = m l²/3 (the other bars only add kinetic energy), so the
  // closed-loop rates are bounded by D/J + √(P/J) (computed torque: D + √P, the gains being
  // accelerations). Friction damps a rod at most at rate Σc / (m l²/12).
  char buf[300];
  if (m.control.type != ControlType::None) {
    const double J[2] = {m.dynamics.mass[0] * m.design.l1 * m.design.l1 / 3.0,
                         m.dynamics.mass[3] * m.design.l4 * m.design.l4 / 3.0};
    for (int i = 0; i < 2; ++i) {
      const size_t k = static_cast<size_t>(i);
      const double j = m.control.type == ControlType::ComputedTorque ? 1.0 : J[i];
      const double rate = m.control.D[k] / j + std::sqrt(m.control.P[k] / j);
      if (rate * m.dt > kMaxStiffness) {
        std::snprintf(buf, sizeof buf,
                      "control.P[%d] = %g, D[%d] = %g: too stiff for dt = %g s (closed-loop rate up to "
                      "%.3g 1/s, the integrator allows %.3g 1/s); lower the gains or dt",
                      i, m.control.P[k], i, m.control.D[k], m.dt, rate, kMaxStiffness / m.dt);
        return {false, buf};
      }
    }
  }
  const Friction& f = m.dynamics.friction;
  const double len[4] = {m.design.l1, m.design.l2, m.design.l3, m.design.l4};
  double jMin = 1e300;
  for (int i = 0; i < 4; ++i)
    jMin = std::fmin(jMin, m.dynamics.mass[static_cast<size_t>(i)] * len[i] * len[i] / 12.0);
  const double damping = (f.A1 + f.A2 + f.B1 + f.B2 + f.P) / jMin;
  if (damping * m.dt > kMaxStiffness) {
    std::snprintf(buf, sizeof buf,
                  "dynamics.friction: too strong for dt = %g s (damping rate up to %.3g 1/s, the "
                  "integrator allows %.3g 1/s); lower the friction or dt",
                  m.dt, damping, kMaxStiffness / m.dt);
    return {false, buf};
  }
  return {};
}

bool operator==(const State& a, const State& b) {
  return a.step == b.step && sameBits(a.t, b.t) && sameBitsV(a.q, b.q) && sameBitsV(a.qd, b.qd) &&
         sameBitsV(a.integral, b.integral) && sameBitsV(a.setpoint, b.setpoint) &&
         sameBitsV(a.force, b.force) && sameBitsV(a.tau, b.tau);
}

Check initStateFromAngles(const Model& m, const Vec2& theta, Sign assembly, const Vec2& omega,
                          State& out) {
  const Check mc = checkModel(m);
  if (!mc.ok) return mc;
  if (!finite2v(theta) || std::fabs(theta.x()) > kMaxSetpoint || std::fabs(theta.y()) > kMaxSetpoint)
    return {false, "theta: must be finite numbers with |θ| ≤ 1000 rad"};
  const Check oc = checkOmega(omega);
  if (!oc.ok) return oc;
  const ForwardSolutions fk = solveForward(m.design, theta);
  if (fk.count == 0) return {false, "theta: " + describe(fk.reach, true)};
  int k = 0;
  if (fk.count == 2) {
    if (assembly == Sign::Zero)
      return {false, "assembly: must be \"+\" or \"-\" (theta is not on a parallel singularity)"};
    k = assembly == Sign::Plus ? 0 : 1;
  }
  return finishInit(m, fk.pose[static_cast<size_t>(k)], omega, out);
}

Check initStateFromPoint(const Model& m, const Vec2& p, Sign working1, Sign working2,
                         const Vec2& omega, State& out) {
  const Check mc = checkModel(m);
  if (!mc.ok) return mc;
  if (!finite2v(p)) return {false, "P: must be finite numbers"};
  const Check oc = checkOmega(omega);
  if (!oc.ok) return oc;
  const InverseSolutions ik = solveInverse(m.design, p);
  if (ik.count == 0) return {false, "P: " + describe(ik.reach, false)};
  for (int k = 0; k < ik.count; ++k) {
    const size_t i = static_cast<size_t>(k);
    const bool ok1 = ik.working1[i] == Sign::Zero || ik.working1[i] == working1;
    const bool ok2 = ik.working2[i] == Sign::Zero || ik.working2[i] == working2;
    if (ok1 && ok2) return finishInit(m, ik.pose[i], omega, out);
  }
  return {false, "working: no inverse-kinematics solution with these working modes"};
}

Check checkState(const Model& m, const State& s) {
  if (!finite4(s.q) || !finite4(s.qd) || !finite2v(s.integral) || !finite2v(s.setpoint) ||
      !finite2v(s.force) || !finite2v(s.tau) || !std::isfinite(s.t))
    return {false, "state: a field is not a finite number"};
  if (s.step < 0) return {false, "state: negative step count"};
  if (loopClosure(m.design, s.q).norm() > kStateClosureTol)
    return {false, "state: the loop is not closed (q does not satisfy the constraints)"};
  const Vec2 v = constraintJacobian(m.design, s.q) * s.qd;
  if (v.norm() > kStateClosureTol * (1.0 + s.qd.norm()))
    return {false, "state: the velocities violate the constraints"};
  return {};
}

StepResult step(const Model& m, State& s) {
  const double h = m.dt;
  const Design& d = m.design;
  const DynamicsParams& p = m.dynamics;
  constexpr StepResult kLocked{false, "the loop locked: all four bars are parallel (constraints lose rank)"};
  detail::Terms t1, t2, t3, t4;
  Deriv k1, k2, k3, k4;
  detail::evalTerms(d, p, s.q, t1);
  if (!evalDeriv(m, t1, s.q, s.qd, s.integral, s, k1)) return kLocked;
  const Vec4 dq2 = 0.5 * h * k1.dq, q2 = s.q + dq2;
  detail::evalTermsOffset(d, p, t1, q2, dq2, t2);
  if (!evalDeriv(m, t2, q2, s.qd + 0.5 * h * k1.dqd, s.integral + 0.5 * h * k1.dz, s, k2)) return kLocked;
  const Vec4 dq3 = 0.5 * h * k2.dq, q3 = s.q + dq3;
  detail::evalTermsOffset(d, p, t1, q3, dq3, t3);
  if (!evalDeriv(m, t3, q3, s.qd + 0.5 * h * k2.dqd, s.integral + 0.5 * h * k2.dz, s, k3)) return kLocked;
  const Vec4 dq4 = h * k3.dq, q4 = s.q + dq4;
  detail::evalTermsOffset(d, p, t1, q4, dq4, t4);
  if (!evalDeriv(m, t4, q4, s.qd + h * k3.dqd, s.integral + h * k3.dz, s, k4)) return kLocked;
  const double w = h / 6.0;
  Vec4 q = s.q + w * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq);
  Vec4 qd = s.qd + w * (k1.dqd + 2.0 * k2.dqd + 2.0 * k3.dqd + k4.dqd);
  const Vec2 z = s.integral + w * (k1.dz + 2.0 * k2.dz + 2.0 * k3.dz + k4.dz);
  const Projection pr = project(m, t1, s.q, q, qd);
  if (pr == Projection::Singular) return kLocked;
  if (pr == Projection::NotConverged)
    return {false, "the step left the loop (motion too fast for dt): lower dt, the gains or the force"};
  if (!finite4(q) || !finite4(qd) || !finite2v(z))
    return {false, "the motion diverged (non-finite state)"};
  State n = s;
  n.q = q;
  n.qd = qd;
  n.integral = z;
  n.step = s.step + 1;
  n.t = static_cast<double>(n.step) * h;
  n.tau = torqueAt(m, n);
  if (!finite2v(n.tau)) return {false, "the controller diverged (non-finite torque)"};
  s = n;
  return {};
}

Outputs observe(const Model& m, const State& s) {
  Outputs o;
  const Design& d = m.design;
  o.t = s.t;
  o.pose = poseOf(d, s.q);
  o.theta = o.pose.q;
  o.omega = Vec2(s.qd[kTheta1], s.qd[kTheta2]);
  o.pVelocity = d.l1 * perp(unit(s.q[kTheta1])) * s.qd[kTheta1] +
                d.l2 * perp(unit(s.q[kAlpha1])) * s.qd[kAlpha1];
  o.setpoint = s.setpoint;
  o.tau = s.tau;
  o.force = s.force;
  o.energy = kineticEnergy(d, m.dynamics, s.q, s.qd);
  o.constraintError = loopClosure(d, s.q).norm();
  const VelocityMatrices vm = computeVelocityMatrices(d, o.pose);
  o.detA = vm.detA;
  o.detB = vm.detB;
  o.branch = branchOf(d, o.pose);
  return o;
}

Check setSetpoint(const Model& m, State& s, const Vec2& sp) {
  if (!finite2v(sp) || std::fabs(sp.x()) > kMaxSetpoint || std::fabs(sp.y()) > kMaxSetpoint)
    return {false, "setpoint: must be finite numbers with |θd| ≤ 1000 rad"};
  const ForwardSolutions fk = solveForward(m.design, sp);
  if (fk.count == 0) return {false, prefixed("setpoint: ", describe(fk.reach, true))};
  s.setpoint = sp;
  s.tau = torqueAt(m, s);
  return {};
}

Check setForce(const Model& m, State& s, const Vec2& f) {
  if (!finite2v(f) || std::fabs(f.x()) > kMaxForce || std::fabs(f.y()) > kMaxForce)
    return {false, "force: must be finite numbers with |f| ≤ 1000 N per component"};
  s.force = f;
  s.tau = torqueAt(m, s);
  return {};
}

Check setControl(Model& m, State& s, const ControlParams& c) {
  const Check cc = checkControl(c);
  if (!cc.ok) return {false, "control." + cc.message};
  Model candidate = m;
  candidate.control = c;
  const Check mc = checkModel(candidate);
  if (!mc.ok) return mc;
  m.control = c;
  s.tau = torqueAt(m, s);
  return {};
}

Check setDynamics(Model& m, State& s, const DynamicsParams& p) {
  const Check dc = checkDynamics(p);
  if (!dc.ok) return {false, "dynamics." + dc.message};
  Model candidate = m;
  candidate.dynamics = p;
  const Check mc = checkModel(candidate);
  if (!mc.ok) return mc;
  m.dynamics = p;
  s.tau = torqueAt(m, s);
  return {};
}

}  // namespace fivebar
