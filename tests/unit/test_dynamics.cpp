// Identities of the bar-angle DAE (dynamics.hpp): G vs finite differences, M vs the rods'
// kinetic energy, power balance (checks h), forward ∘ inverse dynamics = id, the static
// sign convention of eq. (4), and an inverse-dynamics trajectory round trip.
#include "fivebar/dynamics.hpp"
#include "fivebar/jacobian.hpp"
#include "fivebar/kinematics.hpp"

#include "sim_fixture.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

using namespace fivebar;
using namespace fivebar::testing;

namespace {

constexpr double kFdStep = 1e-6;           // rad, central differences
constexpr double kFdTol = 1e-8;            // m/rad, |G − G_fd|
constexpr double kEnergyFormulaTol = 1e-14; // relative, M vs the rods' energy formula
constexpr double kPowerTol = 1e-6;         // relative, dE/dt (finite difference) vs power
constexpr double kRoundTripTol = 1e-9;     // relative, forward ∘ inverse dynamics
constexpr double kStaticAccelTol = 1e-10;  // rad/s², q̈ at a static equilibrium
constexpr double kMinRankGap = 1e-3;       // m², λmin(G Gᵀ) at the singular poses
constexpr double kTrajectoryTol = 1e-8;    // rad, prescribed vs integrated θ

struct Sampled {
  Vec4 q, qd;
};

// Closed configurations with consistent velocities, away from singularities.
std::vector<Sampled> randomStates(int n) {
  const Design d;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> th1(0.6, 1.8), th2(1.6, 2.8), w(-3.0, 3.0);
  std::vector<Sampled> out;
  while (static_cast<int>(out.size()) < n) {
    const ForwardSolutions fk = solveForward(d, Vec2(th1(rng), th2(rng)));
    if (fk.count != 2) continue;
    const Pose& pose = fk.pose[out.size() % 2];
    const VelocityMatrices vm = computeVelocityMatrices(d, pose);
    if (std::fabs(vm.detA) < 0.02 || std::fabs(vm.detB) < 1e-4) continue;
    Sampled s;
    s.q = barAnglesOf(pose);
    REQUIRE(barRatesOf(d, s.q, Vec2(w(rng), w(rng)), s.qd).ok);
    out.push_back(s);
  }
  return out;
}

double rodEnergy(double m, const Vec2& va, const Vec2& vb) {
  return m * (va.squaredNorm() + va.dot(vb) + vb.squaredNorm()) / 6.0;
}

Mat2 gramOf(const Mat24& G) { return G * G.transpose(); }
double minEig(const Mat2& S) {
  const double tr = S.trace(), det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
  return 0.5 * tr - std::sqrt(std::fmax(0.0, 0.25 * tr * tr - det));
}

}  // namespace

TEST_CASE("constraint Jacobian G matches finite differences of the loop closure") {
  const Design d;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> a(-4.0, 4.0);
  for (int k = 0; k < 50; ++k) {
    const Vec4 q(a(rng), a(rng), a(rng), a(rng));  // any q4, closed or not
    const Mat24 G = constraintJacobian(d, q);
    for (int j = 0; j < 4; ++j) {
      Vec4 qp = q, qm = q;
      qp[j] += kFdStep;
      qm[j] -= kFdStep;
      const Vec2 fd = (loopClosure(d, qp) - loopClosure(d, qm)) / (2.0 * kFdStep);
      CHECK((G.col(j) - fd).norm() < kFdTol);
    }
  }
}

TEST_CASE("G keeps rank 2 at the serial and the parallel singularity of the paper") {
  const Design d;
  const double t2s = serialSingularTheta2(d, 0.4), t2p = parallelSingularTheta2(d, 1.3508);
  const ForwardSolutions serial = solveForward(d, Vec2(0.4, t2s));
  const ForwardSolutions parallel = solveForward(d, Vec2(1.3508, t2p));
  REQUIRE(serial.count >= 1);
  REQUIRE(parallel.count == 1);
  const Pose& ps = serial.pose[0];  // the leg-1-extended solution (working1 = 0)
  REQUIRE(branchOf(d, ps).working1 == Sign::Zero);
  const VelocityMatrices vs = computeVelocityMatrices(d, ps), vp = computeVelocityMatrices(d, parallel.pose[0]);
  CHECK(std::fabs(vs.detB) < 1e-15);
  CHECK(std::fabs(vp.detA) < 1e-14);
  CHECK(minEig(gramOf(constraintJacobian(d, barAnglesOf(ps)))) > kMinRankGap);
  CHECK(minEig(gramOf(constraintJacobian(d, barAnglesOf(parallel.pose[0])))) > kMinRankGap);
}

TEST_CASE("mass matrix: symmetric positive definite, and ½q̇ᵀMq̇ equals the rods' energy") {
  const Design d;
  DynamicsParams p;
  p.mass = {{0.3, 0.7, 1.1, 0.45}};
  for (const Sampled& s : randomStates(40)) {
    const Mat4 M = massMatrix(d, p, s.q);
    CHECK((M - M.transpose()).norm() == 0.0);
    CHECK(M.llt().info() == Eigen::Success);
    // Endpoint velocities of each rod, from the joint kinematics only.
    const Vec2 vB1 = d.l1 * perp(unit(s.q[kTheta1])) * s.qd[kTheta1];
    const Vec2 vB2 = d.l4 * perp(unit(s.q[kTheta2])) * s.qd[kTheta2];
    const Vec2 vP1 = vB1 + d.l2 * perp(unit(s.q[kAlpha1])) * s.qd[kAlpha1];
    const Vec2 vP2 = vB2 + d.l3 * perp(unit(s.q[kAlpha2])) * s.qd[kAlpha2];
    const Vec2 zero = Vec2::Zero();
    const double e = rodEnergy(p.mass[0], zero, vB1) + rodEnergy(p.mass[1], vB1, vP1) +
                     rodEnergy(p.mass[2], vB2, vP2) + rodEnergy(p.mass[3], zero, vB2);
    CHECK(kineticEnergy(d, p, s.q, s.qd) == Approx(e).epsilon(kEnergyFormulaTol));
  }
}

TEST_CASE("power balance: dE/dt = τ·θ̇ + f·Ṗ − friction losses (checks the Coriolis terms)") {
  const Design d;
  DynamicsParams p;
  p.friction = {0.01, 0.02, 0.03, 0.04, 0.05};
  const Vec2 tau(0.3, -0.2), f(1.5, -2.0);
  for (const Sampled& s : randomStates(30)) {
    const Accelerations a = computeAccelerations(d, p, s.q, s.qd, tau, f);
    REQUIRE(a.ok);
    const double eps = 1e-6;  // s
    const double ep = kineticEnergy(d, p, s.q + eps * s.qd, s.qd + eps * a.qdd);
    const double em = kineticEnergy(d, p, s.q - eps * s.qd, s.qd - eps * a.qdd);
    const double dEdt = (ep - em) / (2.0 * eps);
    const Vec4& w = s.qd;
    const Vec2 vP = d.l1 * perp(unit(s.q[kTheta1])) * w[kTheta1] +
                    d.l2 * perp(unit(s.q[kAlpha1])) * w[kAlpha1];
    const double loss = p.friction.A1 * w[kTheta1] * w[kTheta1] + p.friction.A2 * w[kTheta2] * w[kTheta2] +
                        p.friction.B1 * std::pow(w[kAlpha1] - w[kTheta1], 2) +
                        p.friction.B2 * std::pow(w[kAlpha2] - w[kTheta2], 2) +
                        p.friction.P * std::pow(w[kAlpha1] - w[kAlpha2], 2);
    const double power = tau.x() * w[kTheta1] + tau.y() * w[kTheta2] + f.dot(vP) - loss;
    CHECK(dEdt == Approx(power).epsilon(kPowerTol).margin(kPowerTol));
    // and the accelerations keep the velocity constraint: G q̈ + Ġ q̇ = 0
    const Mat24 G = constraintJacobian(d, s.q);
    const Vec2 gdd = (constraintJacobian(d, s.q + eps * s.qd) - constraintJacobian(d, s.q - eps * s.qd)) /
                     (2.0 * eps) * s.qd;
    CHECK((G * a.qdd + gdd).norm() < 1e-6);
  }
}

TEST_CASE("forward dynamics then inverse dynamics returns the torques and multipliers") {
  const Design d;
  const DynamicsParams p;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (const Sampled& s : randomStates(40)) {
    const Vec2 tau(u(rng), u(rng)), f(5 * u(rng), 5 * u(rng));
    const Accelerations a = computeAccelerations(d, p, s.q, s.qd, tau, f);
    REQUIRE(a.ok);
    const InverseDynamics inv = computeInverseDynamics(d, p, s.q, s.qd, a.qdd, f);
    REQUIRE(inv.ok);
    CHECK((inv.tau - tau).norm() <= kRoundTripTol * (1.0 + tau.norm()));
    CHECK((inv.lambda - a.lambda).norm() <= kRoundTripTol * (1.0 + a.lambda.norm()));
  }
}

TEST_CASE("sign convention of eq. (4): τ = −Jᵀf holds the robot at rest with q̈ = 0") {
  const Design d;
  const DynamicsParams p;
  const Vec2 f(-3.0, 4.5);
  for (const Sampled& s : randomStates(20)) {
    const Pose pose = poseOf(d, s.q);
    const VelocityMatrices vm = computeVelocityMatrices(d, pose);
    const Mat2 J = -vm.A.inverse() * vm.B;  // eq. (3)
    const Vec2 tau = -J.transpose() * f;   // eq. (4)
    const Accelerations a = computeAccelerations(d, p, s.q, Vec4::Zero(), tau, f);
    REQUIRE(a.ok);
    CHECK(a.qdd.norm() < kStaticAccelTol);
    // and the opposite sign does not
    const Accelerations wrong = computeAccelerations(d, p, s.q, Vec4::Zero(), -tau, f);
    CHECK(wrong.qdd.norm() > 1.0);
  }
}

TEST_CASE("input velocities at a parallel singularity: tangent ones only") {
  const Design d;
  const ForwardSolutions fk = solveForward(d, Vec2(1.3508, parallelSingularTheta2(d, 1.3508)));
  REQUIRE(fk.count == 1);
  const Vec4 q = barAnglesOf(fk.pose[0]);
  Vec4 qd;
  CHECK(barRatesOf(d, q, Vec2::Zero(), qd).ok);
  CHECK(qd.norm() == 0.0);
  const Check bad = barRatesOf(d, q, Vec2(1.0, 1.0), qd);  // not tangent to the locus
  CHECK_FALSE(bad.ok);
  CHECK(bad.message.find("tangent") != std::string::npos);
  // The admissible direction: B = A ker, i.e. the input rates that keep |B1B2| constant.
  const Vec2 b1 = fk.pose[0].b1, b2 = fk.pose[0].b2, u = (b1 - b2).normalized();
  const Vec2 t(d.l4 * u.dot(perp(unit(q[kTheta2]))), d.l1 * u.dot(perp(unit(q[kTheta1]))));
  CHECK(barRatesOf(d, q, t, qd).ok);
  CHECK((constraintJacobian(d, q) * qd).norm() < 1e-12);
}

TEST_CASE("inverse dynamics of a prescribed trajectory, fed back, reproduces it") {
  // θ(t) = θ0 + a sin(ω t); α from the forward kinematics (assembly +), α̇ from G q̇ = 0,
  // α̈ from G q̈ = −Ġ q̇; τ(t) by inverse dynamics; then RK4 of the forward dynamics with τ(t).
  const Design d;
  const DynamicsParams p;
  const Vec2 th0(1.2, 2.0), amp(0.15, -0.2), om(2.0, 3.0);
  const auto prescribed = [&](double t, Vec4& q, Vec4& qd, Vec4& qdd) {
    const Vec2 th(th0.x() + amp.x() * std::sin(om.x() * t), th0.y() + amp.y() * std::sin(om.y() * t));
    const Vec2 w(amp.x() * om.x() * std::cos(om.x() * t), amp.y() * om.y() * std::cos(om.y() * t));
    const Vec2 acc(-amp.x() * om.x() * om.x() * std::sin(om.x() * t),
                   -amp.y() * om.y() * om.y() * std::sin(om.y() * t));
    const ForwardSolutions fk = solveForward(d, th);
    REQUIRE(fk.count == 2);
    q = barAnglesOf(fk.pose[0]);
    REQUIRE(barRatesOf(d, q, w, qd).ok);
    const Mat24 G = constraintJacobian(d, q);
    Vec2 gdqd = Vec2::Zero();
    for (int j = 0; j < 4; ++j) {
      const double l = j == kTheta1 ? d.l1 : j == kAlpha1 ? d.l2 : j == kAlpha2 ? -d.l3 : -d.l4;
      gdqd += -l * unit(q[j]) * qd[j] * qd[j];
    }
    Mat2 Ga;
    Ga << G(0, kAlpha1), G(0, kAlpha2), G(1, kAlpha1), G(1, kAlpha2);
    const Vec2 ad = Ga.inverse() * (-gdqd - G.col(kTheta1) * acc.x() - G.col(kTheta2) * acc.y());
    qdd << acc.x(), ad.x(), ad.y(), acc.y();
  };
  const auto torque = [&](double t) {
    Vec4 q, qd, qdd;
    prescribed(t, q, qd, qdd);
    const InverseDynamics inv = computeInverseDynamics(d, p, q, qd, qdd, Vec2::Zero());
    REQUIRE(inv.ok);
    return inv.tau;
  };
  Vec4 q, qd, qdd;
  prescribed(0.0, q, qd, qdd);
  const double h = 1e-3, T = 2.0;
  const int n = static_cast<int>(std::lround(T / h));
  const auto f = [&](double t, const Vec4& x, const Vec4& v, Vec4& a) {
    const Accelerations acc = computeAccelerations(d, p, x, v, torque(t), Vec2::Zero());
    REQUIRE(acc.ok);
    a = acc.qdd;
  };
  double maxErr = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    Vec4 a1, a2, a3, a4;
    f(t, q, qd, a1);
    f(t + h / 2, q + h / 2 * qd, qd + h / 2 * a1, a2);
    f(t + h / 2, q + h / 2 * (qd + h / 2 * a1), qd + h / 2 * a2, a3);
    f(t + h, q + h * (qd + h / 2 * a2), qd + h * a3, a4);
    const Vec4 v1 = qd, v2 = qd + h / 2 * a1, v3 = qd + h / 2 * a2, v4 = qd + h * a3;
    q += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    Vec4 qr, qdr, qddr;
    prescribed(t + h, qr, qdr, qddr);
    maxErr = std::fmax(maxErr, std::fabs(q[kTheta1] - qr[kTheta1]));
    maxErr = std::fmax(maxErr, std::fabs(q[kTheta2] - qr[kTheta2]));
  }
  CHECK(maxErr < kTrajectoryTol);
  CHECK(torque(0.3).norm() > 0.01);  // the trajectory really needs torque
}
