// Controllers (control.hpp): eq. (11) exactly, limits, validation, computed torque θ̈ = v
// away from singularities and bounded at a parallel one, and a PI-D static equilibrium
// whose torques are −Jᵀf (eq. 4).
#include "fivebar/control.hpp"
#include "fivebar/jacobian.hpp"
#include "fivebar/simulation.hpp"

#include "sim_fixture.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <limits>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kExactTol = 1e-15;         // N·m, eq. (11) evaluated by hand
constexpr double kCtAccelTol = 1e-9;        // rad/s², θ̈ − v under computed torque
constexpr double kStaticTorqueTol = 1e-6;   // N·m, steady PI-D torque vs −Jᵀf
constexpr double kStaticThetaTol = 1e-7;    // rad, steady θ vs setpoint

State stateAt(const Model& m, const Vec2& theta, const Vec2& omega) {
  State s;
  const Check c = initStateFromAngles(m, theta, Sign::Plus, omega, s);
  INFO(c.message);
  REQUIRE(c.ok);
  return s;
}
}  // namespace

TEST_CASE("PI-D torque is eq. (11) term by term") {
  Model m;
  m.control.P = {{10.0, 7.0}};
  m.control.I = {{1.0, 0.5}};
  m.control.D = {{2.0, 3.0}};
  State s = stateAt(m, Vec2(1.2, 2.0), Vec2(0.5, -0.25));
  s.integral = Vec2(0.1, -0.2);
  const Vec2 sp(1.3, 2.2);
  const Vec2 tau = computeControlTorque(m.design, m.dynamics, m.control, s.q, s.qd, s.integral, sp);
  CHECK(std::fabs(tau.x() - (10.0 * (1.3 - 1.2) + 1.0 * 0.1 - 2.0 * 0.5)) < kExactTol);
  CHECK(std::fabs(tau.y() - (7.0 * (2.2 - 2.0) + 0.5 * -0.2 - 3.0 * -0.25)) < kExactTol);
  m.control.type = ControlType::None;
  CHECK(computeControlTorque(m.design, m.dynamics, m.control, s.q, s.qd, s.integral, sp).norm() == 0.0);
}

TEST_CASE("torque limits clamp each actuator, 0 means unlimited") {
  Model m;
  m.control.torqueLimit = {{0.5, 0.0}};
  const State s = stateAt(m, Vec2(1.2, 2.0), Vec2::Zero());
  const Vec2 tau = computeControlTorque(m.design, m.dynamics, m.control, s.q, s.qd, s.integral,
                                        Vec2(1.5, 2.5));
  CHECK(tau.x() == 0.5);                 // 10·0.3 = 3 clamped
  CHECK(tau.y() == Approx(10.0 * 0.5));  // unlimited
}

TEST_CASE("control parameters are validated with the field named") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ControlParams c;
  c.P[1] = -3.0;
  CHECK(checkControl(c).message.find("P[1]") == 0);
  c = ControlParams{};
  c.I[0] = nan;
  CHECK(checkControl(c).message.find("I[0]") == 0);
  c = ControlParams{};
  c.D[1] = 1e9;
  CHECK(checkControl(c).message.find("D[1]") == 0);
  c = ControlParams{};
  c.torqueLimit[0] = std::numeric_limits<double>::infinity();
  CHECK(checkControl(c).message.find("torque_limit[0]") == 0);
  CHECK(checkControl(ControlParams{}).ok);
  ControlType t;
  CHECK(parseControlType("computed_torque", t));
  CHECK(t == ControlType::ComputedTorque);
  CHECK_FALSE(parseControlType("PID", t));
}

TEST_CASE("computed torque produces θ̈ = P e + I z − D θ̇ away from singularities") {
  Model m;
  m.control.type = ControlType::ComputedTorque;
  m.control.P = {{100.0, 80.0}};
  m.control.I = {{5.0, 4.0}};
  m.control.D = {{20.0, 15.0}};
  for (const Vec2& th : {Vec2(1.2, 2.0), Vec2(0.9, 2.4), Vec2(1.4, 1.9)}) {
    State s = stateAt(m, th, Vec2(0.7, -0.4));
    s.integral = Vec2(0.01, 0.02);
    const Vec2 sp(1.0, 2.2);
    const Vec2 tau = computeControlTorque(m.design, m.dynamics, m.control, s.q, s.qd, s.integral, sp);
    const Accelerations a = computeAccelerations(m.design, m.dynamics, s.q, s.qd, tau, Vec2::Zero());
    REQUIRE(a.ok);
    for (int i = 0; i < 2; ++i) {
      const size_t k = static_cast<size_t>(i);
      const double v = m.control.P[k] * (sp[i] - th[i]) + m.control.I[k] * s.integral[i] -
                       m.control.D[k] * (i == 0 ? s.qd[kTheta1] : s.qd[kTheta2]);
      CHECK(std::fabs(a.qdd[i == 0 ? kTheta1 : kTheta2] - v) < kCtAccelTol);
    }
  }
}

TEST_CASE("computed torque stays finite at and through a parallel singularity") {
  Model m;
  m.control.type = ControlType::ComputedTorque;
  m.control.P = {{100.0, 100.0}};
  m.control.I = {{50.0, 50.0}};
  m.control.D = {{20.0, 20.0}};
  const double t2 = parallelSingularTheta2(m.design, 1.3508);
  // exactly on the singularity: the reduced inverse inertia K is rank deficient
  const ForwardSolutions fk = solveForward(m.design, Vec2(1.3508, t2));
  REQUIRE(fk.count == 1);
  const Vec4 q = barAnglesOf(fk.pose[0]);
  const Vec2 tau = computeControlTorque(m.design, m.dynamics, m.control, q, Vec4::Zero(), Vec2::Zero(),
                                        Vec2(1.2, 2.0));
  CHECK(tau.allFinite());
  CHECK(tau.norm() < 1e3);
  // driven onto it from (1.2, 2.0): bounded, loop closed, no NaN
  State s = stateAt(m, Vec2(1.2, 2.0), Vec2::Zero());
  REQUIRE(setSetpoint(m, s, Vec2(1.3508, t2)).ok);
  for (int n = 0; n < 5000; ++n) {
    REQUIRE(step(m, s).ok);
    REQUIRE(loopClosure(m.design, s.q).norm() < 1e-10);
  }
  CHECK(s.tau.allFinite());
  CHECK((observe(m, s).theta - Vec2(1.3508, t2)).norm() < 0.05);
}

TEST_CASE("PI-D static equilibrium at a regular configuration: τ = −Jᵀ f, eq. (4)") {
  Model m;
  m.control.I = {{5.0, 5.0}};  // faster integral than the paper's so the test settles in 60 s
  State s = stateAt(m, Vec2(1.2, 2.0), Vec2::Zero());
  const Vec2 sp(1.1, 2.1), f(2.0, -3.0);
  REQUIRE(setSetpoint(m, s, sp).ok);
  REQUIRE(setForce(m, s, f).ok);
  for (int n = 0; n < 60000; ++n) REQUIRE(step(m, s).ok);
  const Outputs o = observe(m, s);
  CHECK((o.theta - sp).norm() < kStaticThetaTol);
  const VelocityMatrices vm = computeVelocityMatrices(m.design, o.pose);
  const Mat2 J = -vm.A.inverse() * vm.B;
  const Vec2 expected = -J.transpose() * f;
  INFO("tau = (" << o.tau.x() << ", " << o.tau.y() << "), -J^T f = (" << expected.x() << ", " << expected.y() << ")");
  CHECK((o.tau - expected).norm() < kStaticTorqueTol);
  CHECK(expected.norm() > 0.1);
}
