// Simulation (see simulation.hpp): model checks, initial states, the macro step, outputs.
//   x = (q4, q̇4, z) ∈ R¹⁰,  ẋ = (q̇4, q̈4, θd − θ); one step() advances t by exactly dt
//   through the integrator of the model (integrator.cpp: adaptive DOPRI5 substeps or one
//   fixed RK4 step, each followed by the projections onto g = 0 and G q̇ = 0).
//   τ = controller(x) is re-evaluated at every stage.
#include "fivebar/simulation.hpp"

#include "dynamics_detail.hpp"
#include "integrator.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace fivebar {

namespace {

bool finite4(const Vec4& v) { return v.allFinite(); }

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
  if (!omega.allFinite() || std::fabs(omega.x()) > kMaxOmega || std::fabs(omega.y()) > kMaxOmega)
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

const char* integratorName(Integrator i) { return i == Integrator::Fixed ? "fixed" : "adaptive"; }

bool parseIntegrator(const char* text, Integrator& out) {
  if (!text) return false;
  for (Integrator i : {Integrator::Adaptive, Integrator::Fixed}) {
    if (!std::strcmp(text, integratorName(i))) {
      out = i;
      return true;
    }
  }
  return false;
}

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
  if (m.integrator != Integrator::Adaptive && m.integrator != Integrator::Fixed)
    return {false, "integrator: must be \"adaptive\" or \"fixed\""};
  if (!std::isfinite(m.tolerance) || m.tolerance < kMinTolerance || m.tolerance > kMaxTolerance) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "tolerance = %g: must be a finite number in [%g, %g]", m.tolerance,
                  kMinTolerance, kMaxTolerance);
    return {false, buf};
  }
  // Stiffness vs the (largest) step. The reduced inertia seen by actuator i is at least that of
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
         sameBitsV(a.force, b.force) && sameBitsV(a.tau, b.tau) && sameBits(a.hNext, b.hNext);
}

Check initStateFromAngles(const Model& m, const Vec2& theta, Sign assembly, const Vec2& omega,
                          State& out) {
  const Check mc = checkModel(m);
  if (!mc.ok) return mc;
  if (!theta.allFinite() || std::fabs(theta.x()) > kMaxSetpoint || std::fabs(theta.y()) > kMaxSetpoint)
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
  if (!p.allFinite()) return {false, "P: must be finite numbers"};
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
  if (!finite4(s.q) || !finite4(s.qd) || !s.integral.allFinite() || !s.setpoint.allFinite() ||
      !s.force.allFinite() || !s.tau.allFinite() || !std::isfinite(s.t))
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
  detail::Vars v{s.q, s.qd, s.integral};
  double hNext = s.hNext;
  detail::AdaptiveStats stats;
  const detail::Outcome o = m.integrator == Integrator::Fixed
                                ? detail::integrateFixed(m, s, v)
                                : detail::integrateAdaptive(m, s, v, hNext, stats);
  StepResult r;
  switch (o) {
    case detail::Outcome::Ok: break;
    case detail::Outcome::Locked:
      return {false, "the loop locked: all four bars are parallel (constraints lose rank)", 0, stats.rejected};
    case detail::Outcome::LeftLoop:
      return {false, "the step left the loop (motion too fast for dt): lower dt, the gains or the force", 0,
              stats.rejected};
    case detail::Outcome::Diverged: return {false, "the motion diverged (non-finite state)", 0, stats.rejected};
    case detail::Outcome::StepTooSmall:
      return {false, "the adaptive step size collapsed (below 1e-10 dt): the motion is not resolvable", 0,
              stats.rejected};
    case detail::Outcome::TooManySubsteps:
      return {false, "the adaptive integrator needed more than 200000 substeps in one step", 0, stats.rejected};
  }
  State n = s;
  n.q = v.q;
  n.qd = v.qd;
  n.integral = v.z;
  n.step = s.step + 1;
  n.t = static_cast<double>(n.step) * m.dt;
  if (m.integrator == Integrator::Adaptive) n.hNext = hNext;
  n.tau = torqueAt(m, n);
  if (!n.tau.allFinite()) return {false, "the controller diverged (non-finite torque)", 0, stats.rejected};
  s = n;
  if (m.integrator == Integrator::Adaptive) {
    r.substeps = stats.substeps;
    r.rejected = stats.rejected;
  }
  return r;
}

Outputs observe(const Model& m, const State& s) {
  Outputs o;
  const Design& d = m.design;
  o.t = s.t;
  // One evaluation of sin/cos and M serves the pose, P's velocity, the energy and the loop
  // residual (the same values poseOf, kineticEnergy and loopClosure compute one by one).
  detail::Terms t;
  detail::evalTerms(d, m.dynamics, s.q, t);
  const auto u = [&t](int i) { return Vec2(t.c[i], t.s[i]); };
  o.pose.q = Vec2(s.q[kTheta1], s.q[kTheta2]);
  o.pose.b1 = d.l1 * u(kTheta1);
  o.pose.b2 = Vec2(d.l5, 0.0) + d.l4 * u(kTheta2);
  o.pose.p = o.pose.b1 + d.l2 * u(kAlpha1);
  o.theta = o.pose.q;
  o.omega = Vec2(s.qd[kTheta1], s.qd[kTheta2]);
  o.pVelocity = d.l1 * perp(u(kTheta1)) * s.qd[kTheta1] + d.l2 * perp(u(kAlpha1)) * s.qd[kAlpha1];
  o.setpoint = s.setpoint;
  o.tau = s.tau;
  o.force = s.force;
  const Vec2 v1(s.qd[kTheta1], s.qd[kAlpha1]), v2(s.qd[kTheta2], s.qd[kAlpha2]);
  o.energy = 0.5 * (v1.dot(t.M1 * v1) + v2.dot(t.M2 * v2));
  o.constraintError = (d.l1 * u(kTheta1) + d.l2 * u(kAlpha1) - Vec2(d.l5, 0.0) - d.l4 * u(kTheta2) -
                       d.l3 * u(kAlpha2)).norm();
  const VelocityMatrices vm = computeVelocityMatrices(d, o.pose);
  o.detA = vm.detA;
  o.detB = vm.detB;
  o.branch = branchOf(d, o.pose);
  computeControlTorque(d, m.dynamics, m.control, s.q, s.qd, s.integral, s.setpoint, &o.control);
  return o;
}

Check setSetpoint(const Model& m, State& s, const Vec2& sp) {
  if (!sp.allFinite() || std::fabs(sp.x()) > kMaxSetpoint || std::fabs(sp.y()) > kMaxSetpoint)
    return {false, "setpoint: must be finite numbers with |θd| ≤ 1000 rad"};
  const ForwardSolutions fk = solveForward(m.design, sp);
  if (fk.count == 0) return {false, prefixed("setpoint: ", describe(fk.reach, true))};
  s.setpoint = sp;
  s.tau = torqueAt(m, s);
  return {};
}

Check setForce(const Model& m, State& s, const Vec2& f) {
  if (!f.allFinite() || std::fabs(f.x()) > kMaxForce || std::fabs(f.y()) > kMaxForce)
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
