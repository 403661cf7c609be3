// The paper's control experiments of Section IV (defaults: l = 0.2, l5 = 0.48, m = 0.5 kg,
// friction 0.0005, PI-D P=10, I=1, D=2), run from the scenario files with exact singular
// setpoints, all starting at rest from θ = (1.2, 2.0), assembly "+":
//   A (Fig. 6) serial singularity (0.4, θ2s), f = −10(cos 0.4, sin 0.4) at 60 s: τ → 0.
//   B (Fig. 7) parallel singularity (1.3508, θ2*), 10 N along the aligned bars at 100 s:
//     back at the setpoint, τ on the exact torque line f = Aᵀμ, τ = Bᵀμ.
//   C (Fig. 8) as B with fx = −3.6381: never settles, |τ| grows.
#include "fivebar/jacobian.hpp"
#include "fivebar/simulation.hpp"

#include "sim_fixture.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

using namespace fivebar;
using namespace fivebar::testing;

namespace {

constexpr double kSetpointTol = 1e-14;       // rad, file value vs root found here
constexpr double kSingularDetTol = 1e-14;    // |det| at the exact singular setpoint
constexpr double kZeroTorqueTol = 1e-4;      // N·m, experiment A after settling (issue 4)
constexpr double kTorqueLineTol = 1e-3;      // N·m, experiment B, distance to the line (issue 4)
constexpr double kReturnTol = 1e-5;          // rad, |θ − θd| at the end of A and B
constexpr double kSettledTol = 1e-4;         // rad, |θ − θd| just before the force
constexpr double kResidualTol = 1e-10;       // m
constexpr double kNeverReachedTol = 1e-3;    // rad, experiment C keeps at least this error

const Sample& at(const std::vector<Sample>& v, double t) {
  const Sample* best = &v.front();
  for (const Sample& s : v)
    if (std::fabs(s.out.t - t) < std::fabs(best->out.t - t)) best = &s;
  REQUIRE(std::fabs(best->out.t - t) < 1e-9);
  return *best;
}

double maxResidual(const std::vector<Sample>& v) {
  double r = 0.0;
  for (const Sample& s : v) r = std::fmax(r, s.out.constraintError);
  return r;
}

Vec2 errorOf(const Sample& s) { return s.out.setpoint - s.out.theta; }

// The exact torque line at a parallel singularity: statics f = Aᵀμ, τ = Bᵀμ with A rank 1.
struct TorqueLine {
  Vec2 point, direction;  // τ = point + s·direction
  double fResidual;       // |Aᵀμ0 − f|: 0 iff f can be resisted at all
};
TorqueLine torqueLine(const Design& d, const Pose& pose, const Vec2& f) {
  const VelocityMatrices vm = computeVelocityMatrices(d, pose);
  const Eigen::JacobiSVD<Mat2> svd(vm.A.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec2 u0 = svd.matrixU().col(0), v0 = svd.matrixV().col(0);
  const Vec2 mu0 = v0 * (u0.dot(f) / svd.singularValues()[0]);  // min-norm solution
  const Vec2 n = svd.matrixV().col(1);                             // ker Aᵀ
  TorqueLine l;
  l.point = vm.B.transpose() * mu0;
  l.direction = (vm.B.transpose() * n).normalized();
  l.fResidual = (vm.A.transpose() * mu0 - f).norm();
  return l;
}
double distance(const TorqueLine& l, const Vec2& tau) {
  const Vec2 r = tau - l.point;
  return (r - r.dot(l.direction) * l.direction).norm();
}

}  // namespace

TEST_CASE("experiment A: a force along the extended leg at a serial singularity needs zero torque") {
  const Scenario s = loadScenario("paper_a_serial.json");
  const double t2s = serialSingularTheta2(s.model.design, 0.4);
  REQUIRE(s.events.size() == 2);
  CHECK(std::fabs(s.events[0].setpoint.y() - t2s) < kSetpointTol);
  CHECK(s.events[0].setpoint.x() == 0.4);
  CHECK(s.events[1].force.x() == Approx(-10.0 * std::cos(0.4)).epsilon(1e-15));
  CHECK(s.events[1].force.y() == Approx(-10.0 * std::sin(0.4)).epsilon(1e-15));
  const double tForce = s.events[1].t;

  const std::vector<Sample> v = runToSamples(s);
  const Sample& settled = at(v, tForce - s.outputDt);
  CHECK(errorOf(settled).norm() < kSettledTol);
  CHECK(std::fabs(settled.out.detB) < 1e-8);  // it really sits on the serial singularity
  // the force perturbs it slightly (from the settled state the structure takes almost all)...
  double maxErr = 0.0;
  for (const Sample& x : v)
    if (x.out.t > tForce) maxErr = std::fmax(maxErr, errorOf(x).norm());
  CHECK(maxErr > errorOf(settled).norm());
  // ...and it comes back with vanishing torque, as statics (4) predicts for this f, whereas
  // the same 10 N turned by 90° would need torque
  const VelocityMatrices vm = computeVelocityMatrices(s.model.design, v.back().out.pose);
  const Mat2 J = -vm.A.inverse() * vm.B;
  const Vec2 f = s.events[1].force;
  CHECK((J.transpose() * f).norm() < 1e-6);
  CHECK((J.transpose() * perp(f)).norm() > 1.0);
  const Sample& end = v.back();
  INFO("A at t = " << end.out.t << ": tau = (" << end.out.tau.x() << ", " << end.out.tau.y()
                   << "), |theta - theta_d| = " << errorOf(end).norm());
  CHECK(end.out.tau.norm() < kZeroTorqueTol);
  CHECK(errorOf(end).norm() < kReturnTol);
  CHECK(end.out.force.norm() == Approx(10.0));
  CHECK(std::fabs(end.out.detB) < kSingularDetTol * 1e6);
  CHECK(maxResidual(v) <= kResidualTol);
}

TEST_CASE("experiment B: a force along the aligned bars at a parallel singularity, torques on the line") {
  const Scenario s = loadScenario("paper_b_parallel.json");
  const Design& d = s.model.design;
  const double t2p = parallelSingularTheta2(d, 1.3508);
  REQUIRE(s.events.size() == 2);
  CHECK(std::fabs(s.events[0].setpoint.y() - t2p) < kSetpointTol);
  const ForwardSolutions fk = solveForward(d, Vec2(1.3508, t2p));
  REQUIRE(fk.count == 1);  // on the boundary: the two assembly modes coincide
  CHECK(std::fabs(computeVelocityMatrices(d, fk.pose[0]).detA) < kSingularDetTol);
  // φ of eq. (12) and the paper's force
  const double phi = std::atan2(d.l1 * std::sin(1.3508) - d.l4 * std::sin(t2p),
                                d.l1 * std::cos(1.3508) - d.l5 - d.l4 * std::cos(t2p));
  CHECK(phi == Approx(2.2967).margin(5e-5));
  const Vec2 f = s.events[1].force;
  CHECK((f - 10.0 * unit(phi)).norm() < 1e-13);
  const TorqueLine line = torqueLine(d, fk.pose[0], f);
  CHECK(line.fResidual < 1e-12);  // f is resistible at the singularity
  // the paper's rounded line τ2 = 1.2126 τ1 + 1.97 (eq. 16) agrees with the exact one
  CHECK(line.direction.y() / line.direction.x() == Approx(1.2126).margin(1e-3));
  CHECK(line.point.y() - line.direction.y() / line.direction.x() * line.point.x() ==
        Approx(1.97).margin(5e-3));

  const double tForce = s.events[1].t;
  const std::vector<Sample> v = runToSamples(s);
  const Sample& settled = at(v, tForce - s.outputDt);
  CHECK(errorOf(settled).norm() < kSettledTol);
  const Sample& end = v.back();
  const Sample& before = at(v, end.out.t - 20.0);
  INFO("B at t = " << end.out.t << ": tau = (" << end.out.tau.x() << ", " << end.out.tau.y()
                   << "), distance to line = " << distance(line, end.out.tau)
                   << ", |theta - theta_d| = " << errorOf(end).norm()
                   << "; settled before the force with tau = (" << settled.out.tau.x() << ", "
                   << settled.out.tau.y() << ")");
  CHECK(errorOf(end).norm() < kReturnTol);
  CHECK(distance(line, end.out.tau) < kTorqueLineTol);
  CHECK((end.out.tau - before.out.tau).norm() < 1e-4);  // steady
  CHECK(end.out.tau.norm() > 0.5);  // it does take torque (unlike A)
  CHECK(maxResidual(v) <= kResidualTol);
}

TEST_CASE("experiment C: a force across the aligned bars is never balanced, |τ| keeps growing") {
  const Scenario s = loadScenario("paper_c_parallel_unbalanced.json");
  const Design& d = s.model.design;
  REQUIRE(s.events.size() == 2);
  CHECK(s.events[1].force.x() == -3.6381);
  const ForwardSolutions fk = solveForward(d, s.events[0].setpoint);
  REQUIRE(fk.count == 1);
  // statics at the setpoint is inconsistent: no torque balances this f (rank 1 ≠ 2)
  CHECK(torqueLine(d, fk.pose[0], s.events[1].force).fResidual > 1.0);

  const std::vector<Sample> v = runToSamples(s);
  double lastTau = 0.0, lastErr = 1e9;
  for (double t : {150.0, 200.0, 300.0, 400.0, 500.0}) {
    const Sample& x = at(v, t);
    INFO("C at t = " << t << ": |tau| = " << x.out.tau.norm() << ", |theta - theta_d| = " << errorOf(x).norm());
    CHECK(x.out.tau.norm() > lastTau);           // grows
    CHECK(errorOf(x).norm() > kNeverReachedTol); // never reaches the setpoint
    CHECK(errorOf(x).norm() < lastErr);          // though it keeps creeping toward it
    lastTau = x.out.tau.norm();
    lastErr = errorOf(x).norm();
  }
  bool finite = true;
  for (const Sample& x : v) finite = finite && x.state.q.allFinite() && x.state.tau.allFinite();
  CHECK(finite);
  CHECK(maxResidual(v) <= kResidualTol);
}
