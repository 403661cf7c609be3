// Time stepping of the 3-RRR (rrr/simulation.hpp): the model check, the start states, the
// two integrators over the DAE of rrr_dynamics_detail.hpp (DOPRI5 substeps through the
// shared fivebar::detail::dopri5::macroStep, or one RK4 step), the projections, and the outputs.
#include "fivebar/rrr/simulation.hpp"

#include "dopri5.hpp"
#include "rrr_dynamics_detail.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace fivebar::rrr {

namespace {

using X = Eigen::Matrix<double, 21, 1>;  // (q9, q̇9, z)

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <int N>
bool sameBitsV(const Eigen::Matrix<double, N, 1>& a, const Eigen::Matrix<double, N, 1>& b) {
  for (int i = 0; i < N; ++i)
    if (!sameBits(a[i], b[i])) return false;
  return true;
}

constexpr int kMaxProjectionIters = 4;
constexpr double kProjectionUlps = 64.0;        // |g|∞ target: 64 ulp of the robot's size
constexpr double kOneNewtonResidual = 1e-11;     // relative: one Newton step is final below
constexpr double kMaxProjectedResidual = 1e-12;  // relative: above it, the step went too far

// The DAE as a first-order system for the integrators, with the macro step's setpoint and
// wrench; trig of the stages by angle addition from the substep's first point.
class System {
 public:
  System(const Model& m, const State& s)
      : m_(m), s_(s), k_(detail::makeConstants(m.design, m.dynamics)), size_(designSize(m.design)) {}

  bool begin(const X& x0, X& k0) {
    x0_ = x0;
    detail::evalTerms(m_.design, k_, x0.head<9>(), base_);
    return deriv(base_, x0, k0);
  }
  bool stage(const X& x, X& k) {
    detail::evalTermsOffset(m_.design, k_, base_, x.head<9>(), x.head<9>() - x0_.head<9>(), last_);
    lastQ_ = x.head<9>();
    return deriv(last_, x, k);
  }
  // 0 ok, 1 not converged (shrink the step), 2 singular.
  int project(X& x) {
    const double tol = kProjectionUlps * std::numeric_limits<double>::epsilon() * size_;
    Vec9 q = x.head<9>();
    Vec9 qt = x0_.head<9>();
    // Each evaluation offsets from the previous one: two buffers in turn, so the one being
    // written is never the one it offsets from (and no Terms is copied).
    detail::Terms buf[2];
    int next = 0;
    const detail::Terms* from = &base_;
    const detail::Terms* t = nullptr;
    bool stepped = false;
    for (int it = 0;; ++it) {
      // The last stage of a DOPRI5 substep is evaluated at x₁ itself: its terms are the
      // ones this evaluation would compute (same base, same offset), so they are reused.
      if (it == 0 && lastQ_ == q) {
        t = &last_;
      } else {
        detail::evalTermsOffset(m_.design, k_, *from, q, q - qt, buf[next]);
        t = &buf[next];
        next ^= 1;
      }
      qt = q;
      if (!t->regular) return 2;
      const Vec6 g = detail::closureFromTerms(m_.design, k_, *t, q);
      const double gmax = g.cwiseAbs().maxCoeff();
      if (gmax <= tol) {
        stepped = false;
        break;
      }
      if (it == kMaxProjectionIters) {
        if (!(gmax <= kMaxProjectedResidual * size_)) return 1;
        stepped = false;
        break;
      }
      q -= detail::minvGt(*t, t->solveS(g));
      stepped = true;
      from = t;
      if (gmax <= kOneNewtonResidual * size_) break;
    }
    if (stepped) {  // the velocity projection needs G at the final q
      detail::evalTermsOffset(m_.design, k_, *from, q, q - qt, buf[next]);
      t = &buf[next];
      if (!t->regular) return 2;
    }
    Vec9 qd = x.segment<9>(9);
    qd -= detail::minvGt(*t, t->solveS(detail::applyG(*t, qd)));
    x.head<9>() = q;
    x.segment<9>(9) = qd;
    return x.allFinite() ? 0 : 2;
  }

 private:
  bool deriv(const detail::Terms& t, const X& x, X& k) const {
    const Vec9 q = x.head<9>(), qd = x.segment<9>(9);
    const Vec3 z = x.tail<3>();
    const Vec3 tau = computeControlTorque(m_, q, qd, z, s_.setpoint);
    Vec9 qdd;
    if (!detail::solveAccelerations(t, detail::forcesMinusBias(k_, m_.dynamics, t, qd, tau, s_.wrench),
                                    detail::gdotQd(m_.design, k_, t, qd), qdd))
      return false;
    k.head<9>() = qd;
    k.segment<9>(9) = qdd;
    k.tail<3>() = s_.setpoint - q.head<3>();
    return true;
  }

  const Model& m_;
  const State& s_;
  detail::Constants k_;
  double size_;
  X x0_;
  detail::Terms base_;
  detail::Terms last_;  // of the latest stage, at lastQ_
  Vec9 lastQ_ = Vec9::Constant(std::numeric_limits<double>::quiet_NaN());  // NaN: none
};

enum class Outcome { Ok, Locked, LeftLoop, StepTooSmall, TooManySubsteps };

Outcome integrateFixed(System& sys, double h, X& x) {
  X k1, k2, k3, k4;
  if (!sys.begin(x, k1)) return Outcome::Locked;
  if (!sys.stage(x + 0.5 * h * k1, k2)) return Outcome::Locked;
  if (!sys.stage(x + 0.5 * h * k2, k3)) return Outcome::Locked;
  if (!sys.stage(x + h * k3, k4)) return Outcome::Locked;
  X x1 = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  const int pr = sys.project(x1);
  if (pr == 1) return Outcome::LeftLoop;
  if (pr != 0) return Outcome::Locked;
  x = x1;
  return Outcome::Ok;
}

Check checkOmega(const Vec3& omega) {
  if (!omega.allFinite() || omega.cwiseAbs().maxCoeff() > kMaxOmega)
    return {false, "omega: must be finite numbers with |ω| ≤ 1000 rad/s"};
  return {};
}

Check finishInit(const Model& m, const Pose& pose, const Vec3& omega, State& out) {
  State s;
  s.q = jointAnglesOf(m.design, pose);
  const Check v = jointRatesOf(m.design, s.q, omega, s.qd);
  if (!v.ok) return {false, "omega: " + v.message};
  s.setpoint = pose.q;
  s.tau = computeControlTorque(m, s.q, s.qd, s.integral, s.setpoint);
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
  char buf[300];
  if (!std::isfinite(m.dt) || m.dt < kMinDt || m.dt > kMaxDt) {
    std::snprintf(buf, sizeof buf, "dt = %g s: the step must be a finite number in [%g, %g] s", m.dt, kMinDt, kMaxDt);
    return {false, buf};
  }
  if (m.integrator != Integrator::Adaptive && m.integrator != Integrator::Fixed)
    return {false, "integrator: must be \"adaptive\" or \"fixed\""};
  if (!std::isfinite(m.tolerance) || m.tolerance < kMinTolerance || m.tolerance > kMaxTolerance) {
    std::snprintf(buf, sizeof buf, "tolerance = %g: must be a finite number in [%g, %g]", m.tolerance, kMinTolerance,
                  kMaxTolerance);
    return {false, buf};
  }
  // Stiffness vs the (largest) step, as the five-bar's checkModel: actuator i sees at least
  // its own bar's inertia J = m1 l1²/3; friction damps a rod at most at Σc / (m l²/12).
  if (m.control.type != ControlType::None) {
    for (int i = 0; i < 3; ++i) {
      const size_t u = static_cast<size_t>(i);
      const double J = m.control.type == ControlType::ComputedTorque
                           ? 1.0
                           : m.dynamics.l1Mass[u] * m.design.l1[u] * m.design.l1[u] / 3.0;
      const double rate = m.control.D[u] / J + std::sqrt(m.control.P[u] / J);
      if (rate * m.dt > kMaxStiffness) {
        std::snprintf(buf, sizeof buf,
                      "control.P[%d] = %g, D[%d] = %g: too stiff for dt = %g s (closed-loop rate up to %.3g 1/s, "
                      "the integrator allows %.3g 1/s); lower the gains or dt",
                      i, m.control.P[u], i, m.control.D[u], m.dt, rate, kMaxStiffness / m.dt);
        return {false, buf};
      }
    }
  }
  double jMin = 1e300, cSum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const size_t u = static_cast<size_t>(i);
    jMin = std::fmin(jMin, m.dynamics.l1Mass[u] * m.design.l1[u] * m.design.l1[u] / 12.0);
    jMin = std::fmin(jMin, m.dynamics.l2Mass[u] * m.design.l2[u] * m.design.l2[u] / 12.0);
    cSum += m.dynamics.friction.A[u] + m.dynamics.friction.B[u] + m.dynamics.friction.C[u];
  }
  if (cSum / jMin * m.dt > kMaxStiffness) {
    std::snprintf(buf, sizeof buf,
                  "dynamics.friction: too strong for dt = %g s (damping rate up to %.3g 1/s, the integrator allows "
                  "%.3g 1/s); lower the friction or dt",
                  m.dt, cSum / jMin, kMaxStiffness / m.dt);
    return {false, buf};
  }
  return {};
}

bool operator==(const State& a, const State& b) {
  return a.step == b.step && sameBits(a.t, b.t) && sameBitsV(a.q, b.q) && sameBitsV(a.qd, b.qd) &&
         sameBitsV(a.integral, b.integral) && sameBitsV(a.setpoint, b.setpoint) && sameBitsV(a.wrench, b.wrench) &&
         sameBitsV(a.tau, b.tau) && sameBits(a.hNext, b.hNext);
}

Check initStateFromAngles(const Model& m, const Vec3& theta, const Vec3& poseGuess, const Vec3& omega, State& out) {
  const Check mc = checkModel(m);
  if (!mc.ok) return mc;
  if (!theta.allFinite() || theta.cwiseAbs().maxCoeff() > kMaxSetpoint)
    return {false, "theta: must be finite numbers with |θ| ≤ 1000 rad"};
  if (!poseGuess.allFinite()) return {false, "pose_guess: must be finite numbers"};
  const Check oc = checkOmega(omega);
  if (!oc.ok) return oc;
  const ForwardSolutions fk = solveForward(m.design, theta);
  if (fk.count == 0) return {false, "theta: " + describe(fk.reach)};
  const double L = platformCircumradius(m.design);
  int best = 0;
  double bestDist = std::numeric_limits<double>::infinity();
  for (int k = 0; k < fk.count; ++k) {
    const Vec3& x = fk.pose[static_cast<size_t>(k)].x;
    const double dist = (x.head<2>() - poseGuess.head<2>()).norm() + L * std::fabs(wrapPi(x.z() - poseGuess.z()));
    if (dist < bestDist) {
      bestDist = dist;
      best = k;
    }
  }
  return finishInit(m, fk.pose[static_cast<size_t>(best)], omega, out);
}

Check initStateFromPose(const Model& m, const Vec3& pose, const Working& working, const Vec3& omega, State& out) {
  const Check mc = checkModel(m);
  if (!mc.ok) return mc;
  if (!pose.allFinite()) return {false, "pose: must be finite numbers"};
  const Check oc = checkOmega(omega);
  if (!oc.ok) return oc;
  const InverseSolutions ik = solveInverse(m.design, pose);
  if (ik.count == 0) return {false, "pose: " + describe(ik.reach)};
  for (int k = 0; k < ik.count; ++k) {
    const size_t u = static_cast<size_t>(k);
    bool match = true;
    for (size_t i = 0; i < 3; ++i) match = match && (ik.working[u][i] == Sign::Zero || ik.working[u][i] == working[i]);
    if (match) return finishInit(m, ik.pose[u], omega, out);
  }
  return {false, "working: no inverse-kinematics solution with these working modes"};
}

Check checkState(const Model& m, const State& s) {
  if (!s.q.allFinite() || !s.qd.allFinite() || !s.integral.allFinite() || !s.setpoint.allFinite() ||
      !s.wrench.allFinite() || !s.tau.allFinite() || !std::isfinite(s.t) || !std::isfinite(s.hNext))
    return {false, "state: every number must be finite"};
  if (loopClosure(m.design, s.q).norm() > kStateClosureTol)
    return {false, "state: the loop is not closed (q does not satisfy the constraints)"};
  const Vec6 v = constraintJacobian(m.design, s.q) * s.qd;
  if (v.norm() > kStateClosureTol * (1.0 + s.qd.norm())) return {false, "state: the velocities violate the constraints"};
  return {};
}

StepResult step(const Model& m, State& s) {
  X x;
  x << s.q, s.qd, s.integral;
  System sys(m, s);
  double hNext = s.hNext;
  fivebar::detail::dopri5::Stats stats;
  Outcome o = Outcome::Ok;
  if (m.integrator == Integrator::Fixed) {
    o = integrateFixed(sys, m.dt, x);
  } else {
    switch (fivebar::detail::dopri5::macroStep<21>(sys, x, m.dt, m.tolerance, hNext, stats)) {
      case fivebar::detail::dopri5::Result::Ok: break;
      case fivebar::detail::dopri5::Result::Failed: o = Outcome::Locked; break;
      case fivebar::detail::dopri5::Result::StepTooSmall: o = Outcome::StepTooSmall; break;
      case fivebar::detail::dopri5::Result::TooManySubsteps: o = Outcome::TooManySubsteps; break;
    }
  }
  switch (o) {
    case Outcome::Ok: break;
    case Outcome::Locked:
      return {false, "the legs locked (the loop constraints lost rank) or the step left the loop", 0, stats.rejected};
    case Outcome::LeftLoop:
      return {false, "the step left the loop (motion too fast for dt): lower dt, the gains or the wrench", 0,
              stats.rejected};
    case Outcome::StepTooSmall:
      return {false, "the adaptive step size collapsed (below 1e-10 dt): the motion is not resolvable", 0,
              stats.rejected};
    case Outcome::TooManySubsteps:
      return {false, "the adaptive integrator needed more than 200000 substeps in one step", 0, stats.rejected};
  }
  State n = s;
  n.q = x.head<9>();
  n.qd = x.segment<9>(9);
  n.integral = x.tail<3>();
  n.step = s.step + 1;
  n.t = static_cast<double>(n.step) * m.dt;
  if (m.integrator == Integrator::Adaptive) n.hNext = hNext;
  n.tau = computeControlTorque(m, n.q, n.qd, n.integral, n.setpoint);
  if (!n.tau.allFinite()) return {false, "the controller diverged (non-finite torque)", 0, stats.rejected};
  s = n;
  StepResult r;
  if (m.integrator == Integrator::Adaptive) {
    r.substeps = stats.substeps;
    r.rejected = stats.rejected;
  }
  return r;
}

Check setSetpoint(const Model& m, State& s, const Vec3& sp) {
  if (!sp.allFinite() || sp.cwiseAbs().maxCoeff() > kMaxSetpoint)
    return {false, "setpoint: must be finite numbers with |θd| ≤ 1000 rad"};
  const ForwardSolutions fk = solveForward(m.design, sp);
  if (fk.count == 0) return {false, "setpoint: " + describe(fk.reach)};
  s.setpoint = sp;
  s.tau = computeControlTorque(m, s.q, s.qd, s.integral, s.setpoint);
  return {};
}

Check setWrench(const Model& m, State& s, const Vec3& w) {
  if (!w.allFinite() || w.cwiseAbs().maxCoeff() > kMaxWrench)
    return {false, "force: must be finite numbers with |fx|, |fy| ≤ 1000 N and |mz| ≤ 1000 N·m"};
  s.wrench = w;
  s.tau = computeControlTorque(m, s.q, s.qd, s.integral, s.setpoint);
  return {};
}

Outputs observe(const Model& m, const State& s) {
  Outputs o;
  o.t = s.t;
  o.theta = s.q.head<3>();
  o.setpoint = s.setpoint;
  o.omega = s.qd.head<3>();
  o.pose = s.q.tail<3>();
  o.tau = s.tau;
  o.wrench = s.wrench;
  const VelocityMatrices vm = computeVelocityMatrices(m.design, makePose(m.design, o.theta, o.pose));
  o.detA = vm.detA;
  o.detB = vm.detB;
  o.energy = kineticEnergy(m.design, m.dynamics, s.q, s.qd);
  o.constraintError = loopClosure(m.design, s.q).norm();
  computeControlTorque(m, s.q, s.qd, s.integral, s.setpoint, &o.control);
  return o;
}

}  // namespace fivebar::rrr
