// 3-RRR dynamics and simulation (rrr/dynamics.hpp, rrr/simulation.hpp): the mass matrix
// against the bodies' energies by finite differences, G against finite differences of the
// loop, energy conservation of passive frictionless motion through both kinds of
// singularity (several designs), the loop residual at every step, step halving, the error
// control against a 1000× tighter run, the power balance with friction, control and a
// wrench, and bitwise save/restore.
#include "fivebar/rrr/dynamics.hpp"
#include "fivebar/rrr/kinetostatics.hpp"
#include "fivebar/rrr/simulation.hpp"
#include "fivebar/rrr/slices.hpp"
#include "io/csv.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"
#include "rrr_fixtures.hpp"

#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using fivebar::ControlType;
using fivebar::Integrator;
using fivebar::kPi;
using fivebar::Mat2;
using fivebar::Sign;
using fivebar::StepResult;
using fivebar::Vec2;
using namespace fivebar::rrr;
using namespace fivebar::rrr::testing;

namespace {

constexpr double kFdStep = 1e-6;               // finite-difference step (rad, m)
constexpr double kEnergyFdTol = 1e-8;          // relative: M against the bodies' energies
constexpr double kJacobianFdTol = 1e-8;        // m/rad: G against central differences
constexpr double kDriftTol = 1e-10;            // relative energy drift, 10 s passive (issue 16)
constexpr double kResidualTol = 1e-10;         // m, loop residual at every step
constexpr double kTightTrajectoryTol = 1e-8;   // rad: default vs 1000× tighter tolerance
constexpr double kMinHalvingRatio = 8.0;       // RK4: successive changes shrink ≥ 2⁴/2
constexpr double kPowerBalanceTol = 1e-7;      // relative to the work done
constexpr double kPassiveSeconds = 10.0;

Model passiveModel(const Design& d) {
  Model m;
  m.design = d;
  m.control.type = ControlType::None;
  m.dynamics.friction = Friction{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  return m;
}

// The bodies' kinetic energy from centre velocities by central differences along q̇.
double bodiesEnergy(const Design& d, const DynamicsParams& p, const Vec9& q, const Vec9& qd) {
  const auto centres = [&](const Vec9& x, Vec2* rod1, Vec2* rod2, Vec2& plate) {
    for (int i = 0; i < 3; ++i) {
      const Vec2 b = d.base[i] + d.l1[i] * Vec2(std::cos(x[kTheta0 + i]), std::sin(x[kTheta0 + i]));
      rod1[i] = d.base[i] + 0.5 * d.l1[i] * Vec2(std::cos(x[kTheta0 + i]), std::sin(x[kTheta0 + i]));
      rod2[i] = b + 0.5 * d.l2[i] * Vec2(std::cos(x[kBeta0 + i]), std::sin(x[kBeta0 + i]));
    }
    plate = Vec2(x[kX], x[kY]) + rotation(x[kPhi]) * platformCentroid(d);
  };
  Vec2 r1p[3], r2p[3], pp, r1m[3], r2m[3], pm;
  centres(q + kFdStep * qd, r1p, r2p, pp);
  centres(q - kFdStep * qd, r1m, r2m, pm);
  double e = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vec2 v1 = (r1p[i] - r1m[i]) / (2 * kFdStep), v2 = (r2p[i] - r2m[i]) / (2 * kFdStep);
    e += 0.5 * p.l1Mass[i] * v1.squaredNorm() + 0.5 * p.l1Mass[i] * d.l1[i] * d.l1[i] / 12.0 * qd[kTheta0 + i] * qd[kTheta0 + i];
    e += 0.5 * p.l2Mass[i] * v2.squaredNorm() + 0.5 * p.l2Mass[i] * d.l2[i] * d.l2[i] / 12.0 * qd[kBeta0 + i] * qd[kBeta0 + i];
  }
  const Vec2 vp = (pp - pm) / (2 * kFdStep);
  e += 0.5 * p.platformMass * vp.squaredNorm() + 0.5 * platformInertia(d, p) * qd[kPhi] * qd[kPhi];
  return e;
}

struct Run {
  double drift = 0.0;        // max |E − E0| / E0
  double residual = 0.0;     // max loop residual, m
  double minAbsDetA = 1e300, minAbsDetB = 1e300;
  bool crossedA = false, crossedB = false;  // sign changes of det A, det B along the run
  long substeps = 0;
  State end;
};

Run simulate(const Model& m, State s, double seconds) {
  Run r;
  const Outputs o0 = observe(m, s);
  const double e0 = o0.energy;
  double lastA = o0.detA, lastB = o0.detB;
  const long n = std::lround(seconds / m.dt);
  for (long i = 0; i < n; ++i) {
    const StepResult sr = step(m, s);
    REQUIRE(sr.ok);
    r.substeps += sr.substeps;
    const Outputs o = observe(m, s);
    r.drift = std::fmax(r.drift, std::fabs(o.energy - e0) / e0);
    r.residual = std::fmax(r.residual, o.constraintError);
    r.minAbsDetA = std::fmin(r.minAbsDetA, std::fabs(o.detA));
    r.minAbsDetB = std::fmin(r.minAbsDetB, std::fabs(o.detB));
    if (o.detA * lastA < 0) r.crossedA = true;
    if (o.detB * lastB < 0) r.crossedB = true;
    lastA = o.detA;
    lastB = o.detB;
  }
  r.end = s;
  return r;
}

}  // namespace

TEST_CASE("3-RRR mass matrix: the kinetic energy of the rods and the plate by finite differences") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Design d = trial == 0 ? Design{} : randomDesign(rng);
    DynamicsParams p;
    for (int i = 0; i < 3; ++i) {
      p.l1Mass[i] = 0.1 + 0.5 * (u(rng) + 1);
      p.l2Mass[i] = 0.1 + 0.5 * (u(rng) + 1);
    }
    p.platformMass = 0.2 + 0.4 * (u(rng) + 1);
    const Pose pose = randomPose(d, rng);
    const Vec9 q = jointAnglesOf(d, pose);
    Vec9 qd;
    for (int i = 0; i < 9; ++i) qd[i] = u(rng);
    const double e = kineticEnergy(d, p, q, qd), ref = bodiesEnergy(d, p, q, qd);
    INFO("trial " << trial << ": " << e << " vs " << ref);
    CHECK(std::fabs(e - ref) <= kEnergyFdTol * ref);
    const Mat9 M = massMatrix(d, p, q);
    CHECK((M - M.transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK(0.5 * qd.dot(M * qd) == Approx(e).epsilon(1e-14));
  }
}

TEST_CASE("3-RRR constraint Jacobian G against central differences of the loop residual") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Design d = randomDesign(rng);
    const Vec9 q = jointAnglesOf(d, randomPose(d, rng));
    CHECK(loopClosure(d, q).cwiseAbs().maxCoeff() < 1e-12);
    const Mat69 G = constraintJacobian(d, q);
    for (int j = 0; j < 9; ++j) {
      Vec9 e = Vec9::Zero();
      e[j] = kFdStep;
      const Vec6 fd = (loopClosure(d, q + e) - loopClosure(d, q - e)) / (2 * kFdStep);
      CHECK((G.col(j) - fd).cwiseAbs().maxCoeff() < kJacobianFdTol);
    }
  }
}

TEST_CASE("3-RRR passive frictionless motion keeps its energy through both kinds of singularity") {
  // Three designs, each started fast enough to sweep the workspace: the runs must cross
  // det A = 0 and det B = 0 (sign changes) and keep the energy within kDriftTol over 10 s.
  std::mt19937 rng(3);
  const Design designs[3] = {Design{}, randomDesign(rng), randomDesign(rng)};
  int crossedBoth = 0;
  for (int k = 0; k < 3; ++k) {
    const Model m = passiveModel(designs[k]);
    const Pose pose = randomPose(designs[k], rng);
    State s;
    REQUIRE(initStateFromAngles(m, pose.q, pose.x, Vec3(4.0, -3.0, 2.5), s).ok);
    const Run r = simulate(m, s, kPassiveSeconds);
    INFO("design " << k << ": drift " << r.drift << ", residual " << r.residual << ", crossed det A "
                   << r.crossedA << " det B " << r.crossedB << ", substeps/step " << r.substeps / 10000.0);
    CHECK(r.drift <= kDriftTol);
    CHECK(r.residual <= kResidualTol);
    if (r.crossedA && r.crossedB) ++crossedBoth;
  }
  CHECK(crossedBoth >= 2);
}

TEST_CASE("3-RRR fixed RK4: halving the step divides the change by about 16") {
  Model m = passiveModel(Design{});
  m.integrator = Integrator::Fixed;
  m.dynamics.friction.B = {0.0005, 0.0005, 0.0005};
  std::mt19937 rng(5);
  const Pose pose = randomPose(m.design, rng);
  const auto thetaAfter = [&](double dt) {
    Model mm = m;
    mm.dt = dt;
    State s;
    REQUIRE(initStateFromAngles(mm, pose.q, pose.x, Vec3(1.0, -0.5, 0.8), s).ok);
    const long n = std::lround(0.5 / dt);
    for (long i = 0; i < n; ++i) REQUIRE(step(mm, s).ok);
    return Vec3(s.q.head<3>());
  };
  const Vec3 a = thetaAfter(4e-3), b = thetaAfter(2e-3), c = thetaAfter(1e-3);
  const double d1 = (a - b).cwiseAbs().maxCoeff(), d2 = (b - c).cwiseAbs().maxCoeff();
  INFO("changes " << d1 << " then " << d2 << ", ratio " << d1 / d2);
  CHECK(d1 / d2 >= kMinHalvingRatio);
  CHECK(d2 > 0.0);
}

TEST_CASE("3-RRR error control: the default tolerance within 1e-8 rad of a 1000x tighter run") {
  Model m = passiveModel(Design{});
  std::mt19937 rng(9);
  const Pose pose = randomPose(m.design, rng);
  State s;
  REQUIRE(initStateFromAngles(m, pose.q, pose.x, Vec3(3.0, -2.0, 1.5), s).ok);
  Model tight = m;
  tight.tolerance = m.tolerance / 1000.0;
  State a = s, b = s;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    REQUIRE(step(m, a).ok);
    REQUIRE(step(tight, b).ok);
    worst = std::fmax(worst, (a.q.head<6>() - b.q.head<6>()).cwiseAbs().maxCoeff());
  }
  INFO("worst |Δθ, Δβ| over 3 s: " << worst);
  CHECK(worst <= kTightTrajectoryTol);
}

TEST_CASE("3-RRR power balance: the energy change equals the work of torques and wrench minus friction") {
  Model m;  // default friction at B and C, PI-D
  m.dynamics.friction.A = {0.001, 0.002, 0.0015};
  // The PI-D's fastest mode on an input bar alone is D/J ≈ 1000 1/s: sample the power at
  // 0.1 ms so that Simpson's rule resolves it (the check is on the physics, not the quadrature).
  m.dt = 1e-4;
  State s;
  REQUIRE(initStateFromPose(m, Vec3(0.01, -0.005, 0.05), Working{Sign::Plus, Sign::Plus, Sign::Plus}, Vec3::Zero(), s).ok);
  const fivebar::Check sp = setSetpoint(m, s, s.setpoint + Vec3(0.06, -0.05, 0.04));
  INFO(sp.message);
  REQUIRE(sp.ok);
  REQUIRE(setWrench(m, s, Vec3(0.5, -0.3, 0.02)).ok);
  const auto power = [&](const State& st) {
    return st.tau.dot(st.qd.head<3>()) + st.wrench.dot(st.qd.tail<3>()) - frictionPower(m.dynamics, st.qd);
  };
  const double e0 = observe(m, s).energy;
  // Simpson over pairs of 1 ms steps (the integrand is smooth: τ from the smooth state).
  double work = 0.0, workAbs = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double p0 = power(s);
    REQUIRE(step(m, s).ok);
    const double p1 = power(s);
    REQUIRE(step(m, s).ok);
    const double p2 = power(s);
    const double w = 2 * m.dt / 6.0 * (p0 + 4 * p1 + p2);
    work += w;
    workAbs += std::fabs(w);
  }
  const double de = observe(m, s).energy - e0;
  INFO("ΔE " << de << " J, work " << work << " J (|work| summed " << workAbs << ")");
  CHECK(workAbs > 1e-3);
  CHECK(std::fabs(de - work) <= kPowerBalanceTol * workAbs);
}

TEST_CASE("3-RRR PI-D reaches its setpoint and a state copy re-steps bit for bit") {
  Model m;
  m.control.I = {5.0, 5.0, 5.0};  // the integral pole near −I/P = −0.5 1/s: settled in 40 s
  std::mt19937 rng(17);
  const Pose pose = randomPose(m.design, rng);
  State s;
  REQUIRE(initStateFromAngles(m, pose.q, pose.x, Vec3::Zero(), s).ok);
  const Vec3 target = pose.q + Vec3(0.1, 0.05, -0.08);
  REQUIRE(setSetpoint(m, s, target).ok);
  for (int i = 0; i < 5000; ++i) REQUIRE(step(m, s).ok);
  State copy = s;
  for (int i = 0; i < 35000; ++i) REQUIRE(step(m, s).ok);
  INFO("error " << (s.q.head<3>() - target).transpose());
  CHECK((s.q.head<3>() - target).cwiseAbs().maxCoeff() < 1e-8);
  for (int i = 0; i < 35000; ++i) REQUIRE(step(m, copy).ok);
  CHECK(copy == s);
}

TEST_CASE("3-RRR bad input changes nothing: start states, setpoints, wrenches, models") {
  Model m;
  State s;
  REQUIRE(initStateFromPose(m, Vec3(0, 0, 0), Working{Sign::Plus, Sign::Plus, Sign::Plus}, Vec3::Zero(), s).ok);
  const State before = s;
  CHECK_FALSE(setSetpoint(m, s, Vec3(NAN, 0, 0)).ok);
  CHECK_FALSE(setSetpoint(m, s, Vec3(1e4, 0, 0)).ok);
  CHECK_FALSE(setWrench(m, s, Vec3(0, 2e3, 0)).ok);
  CHECK(s == before);
  Model bad = m;
  bad.dynamics.l2Mass[1] = -1.0;
  const fivebar::Check c = checkModel(bad);
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("l2_mass[1]") != std::string::npos);
  bad = m;
  bad.dynamics.platformInertia = 0.0;
  CHECK_FALSE(checkModel(bad).ok);
  bad = m;
  bad.control.P[2] = 1e9;
  CHECK_FALSE(checkModel(bad).ok);
  State t;
  CHECK_FALSE(initStateFromPose(m, Vec3(5.0, 0, 0), Working{Sign::Plus, Sign::Plus, Sign::Plus}, Vec3::Zero(), t).ok);
}

TEST_CASE("3-RRR computed torque tracks its setpoint with the gains as accelerations") {
  Model m;
  m.control.type = ControlType::ComputedTorque;
  m.control.P = {100, 100, 100};
  m.control.I = {50, 50, 50};
  m.control.D = {20, 20, 20};
  State s;
  REQUIRE(initStateFromPose(m, Vec3(0.01, -0.005, 0.05), Working{Sign::Plus, Sign::Plus, Sign::Plus}, Vec3::Zero(), s).ok);
  const Vec3 target = s.setpoint + Vec3(0.06, -0.05, 0.04);
  REQUIRE(setSetpoint(m, s, target).ok);
  // e⃛ + D ë + P ė + I e = 0 per joint, independent of the robot's inertia: after 3 s the
  // error is what the decoupled third-order law gives, the same for each joint relative to its step.
  for (int i = 0; i < 3000; ++i) REQUIRE(step(m, s).ok);
  const fivebar::ControlStatus status = observe(m, s).control;
  CHECK_FALSE(status.regularised);
  const Vec3 err = target - s.q.head<3>();
  const Vec3 rel(err[0] / 0.06, err[1] / -0.05, err[2] / 0.04);
  INFO("relative errors " << rel.transpose());
  // The error law integrated on its own (RK4, h = 10 µs): y = (e, z, ė), ż = e,
  // ë = −θ̈ = −(P e + I z + D ė), from e = 1 (the step), z = 0, ė = 0.
  double y[3] = {1.0, 0.0, 0.0};
  const auto f = [&](const double* x, double* dx) {
    dx[0] = x[2];
    dx[1] = x[0];
    dx[2] = -(100.0 * x[0] + 50.0 * x[1] + 20.0 * x[2]);
  };
  constexpr double h = 1e-5;
  for (int i = 0; i < 300000; ++i) {
    double k1[3], k2[3], k3[3], k4[3], t[3];
    f(y, k1);
    for (int j = 0; j < 3; ++j) t[j] = y[j] + 0.5 * h * k1[j];
    f(t, k2);
    for (int j = 0; j < 3; ++j) t[j] = y[j] + 0.5 * h * k2[j];
    f(t, k3);
    for (int j = 0; j < 3; ++j) t[j] = y[j] + h * k3[j];
    f(t, k4);
    for (int j = 0; j < 3; ++j) y[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  INFO("linear error law: " << y[0]);
  CHECK(std::fabs(rel[0] - y[0]) < 1e-6);
  CHECK(std::fabs(rel[0] - rel[1]) < 1e-6);  // decoupled: the same normalised response
  CHECK(std::fabs(rel[0] - rel[2]) < 1e-6);
}

TEST_CASE("3-RRR CSV: the header of issue 16 and one exact row per sample") {
  CHECK(std::string(fivebar::kRrrCsvHeader) ==
        "t,theta1,theta2,theta3,theta1_d,theta2_d,theta3_d,omega1,omega2,omega3,x,y,phi,tau1,tau2,tau3,fx,fy,mz,"
        "detA,detB,energy,constraint_error");
  Model m;
  State s;
  REQUIRE(initStateFromPose(m, Vec3(0.01, -0.005, 0.05), Working{Sign::Plus, Sign::Plus, Sign::Plus}, Vec3::Zero(), s).ok);
  REQUIRE(setWrench(m, s, Vec3(0.5, -0.25, 0.125)).ok);
  fivebar::RrrCsvRowWriter rows;
  std::string csv;
  for (int i = 0; i < 3; ++i) {
    rows.append(csv, observe(m, s));
    REQUIRE(step(m, s).ok);
  }
  // 3 rows of 23 numbers; each reads back exactly (shortest round-trip digits)
  int lines = 0;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    REQUIRE(end != std::string::npos);
    const std::string line = csv.substr(start, end - start);
    CHECK(std::count(line.begin(), line.end(), ',') == 22);
    CHECK(line.find(",0.5,-0.25,0.125,") != std::string::npos);  // the wrench columns
    ++lines;
    start = end + 1;
  }
  CHECK(lines == 3);
}

// ---- the physics of the carried-over lessons (issue 16, 3a–3c) ----
namespace {

// A pose of the default robot exactly on its parallel singularity: det A of a working mode
// at φ = 0 changes sign along a horizontal line of the workspace; bisected to round-off.
Pose parallelSingularPose(const Design& d) {
  constexpr double kStep = 0.0005;
  for (int wi = 0; wi < 8; ++wi) {
    const Working w{wi & 1 ? Sign::Minus : Sign::Plus, wi & 2 ? Sign::Minus : Sign::Plus,
                    wi & 4 ? Sign::Minus : Sign::Plus};
    for (int row = 0; row <= 40; ++row) {
      const double y = -0.1 + 0.005 * row;
      double prev = 0.0;
      bool havePrev = false;
      for (int i = 0; i <= 400; ++i) {
        const double x = -0.1 + kStep * i;
        double detA;
        if (!workspaceDetA(d, Vec2(x, y), 0.0, w, detA)) {
          havePrev = false;
          continue;
        }
        if (havePrev && (detA > 0) != (prev > 0)) {
          double lo = x - kStep, hi = x, a0 = prev;
          for (int it = 0; it < 80; ++it) {
            const double mid = 0.5 * (lo + hi);
            double dm;
            if (!workspaceDetA(d, Vec2(mid, y), 0.0, w, dm)) break;
            if ((dm > 0) == (a0 > 0)) lo = mid; else hi = mid;
          }
          const InverseSolutions ik = solveInverse(d, Vec3(0.5 * (lo + hi), y, 0.0));
          for (int k = 0; k < ik.count; ++k)
            if (ik.working[k] == w) return ik.pose[k];
        }
        prev = detA;
        havePrev = true;
      }
    }
  }
  FAIL("no parallel singularity found at φ = 0");
  return Pose{};
}

// The wrench at the platform origin p of a force F whose line passes through point c.
Vec3 wrenchOfForce(const Vec3& pose, const Vec2& c, const Vec2& F) {
  const Vec2 r = c - pose.head<2>();
  return Vec3(F.x(), F.y(), r.x() * F.y() - r.y() * F.x());
}

}  // namespace

TEST_CASE("3-RRR lesson physics (a): a stretched leg resists a force along it with zero torques") {
  Model m;
  const Design& d = m.design;
  // leg 1 stretched: C1 at l1 + l2 from A1 towards the centre, φ = 0
  const Vec2 dir = (Vec2::Zero() - d.base[0]).normalized();
  const Vec2 c1 = d.base[0] + (d.l1[0] + d.l2[0]) * dir;
  const Vec3 x(c1.x() - d.platform[0].x(), c1.y() - d.platform[0].y(), 0.0);
  const InverseSolutions ik = solveInverse(d, x);
  REQUIRE(ik.count > 0);
  CHECK(ik.working[0][0] == Sign::Zero);  // leg 1 on its serial singularity
  State s;
  REQUIRE(initStateFromAngles(m, ik.pose[0].q, x, Vec3::Zero(), s).ok);
  const Outputs o0 = observe(m, s);
  INFO("det B at the start " << o0.detB);
  CHECK(std::fabs(o0.detB) < 1e-12);
  // 5 N along the leg (compression), through C1
  REQUIRE(setWrench(m, s, wrenchOfForce(x, c1, -5.0 * dir)).ok);
  for (int i = 0; i < 60000; ++i) REQUIRE(step(m, s).ok);
  const Outputs o = observe(m, s);
  INFO("after 60 s: tau = " << o.tau.transpose() << ", moved " << (o.pose - x).transpose());
  CHECK(o.tau.cwiseAbs().maxCoeff() < 1e-6);
  CHECK((o.theta - ik.pose[0].q).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("3-RRR lesson physics (b, c): at a parallel singularity a wrench through the bars' meeting point is held, one across it is not") {
  Model m;
  const Pose sp = parallelSingularPose(m.design);
  Kinetostatics ks;
  computeKinetostatics(m.design, sp, platformCircumradius(m.design), ks);
  Statics probe;
  solveStatics(ks, Vec3(1.0, 0.0, 0.0), probe);
  REQUIRE(probe.parallel);
  REQUIRE(probe.concurrent);
  const Vec2 O = probe.centre;
  INFO("singular pose " << sp.x.transpose() << ", det A " << ks.m.detA << ", bars meet at " << O.transpose());
  const Vec2 F(0.0, 2.0);
  // (b) through O: resisted, the torques settle on the line of eq. (16) generalised
  const Vec3 held = wrenchOfForce(sp.x, O, F);
  Statics st;
  solveStatics(ks, held, st);
  CHECK(st.s.result != fivebar::StaticsCase::NotResistible);
  State s;
  REQUIRE(initStateFromAngles(m, sp.q, sp.x, Vec3::Zero(), s).ok);
  REQUIRE(setWrench(m, s, held).ok);
  Vec3 tauAt100 = Vec3::Zero();  // (at 50 s; the end is 100 s)
  for (int i = 1; i <= 100000; ++i) {
    REQUIRE(step(m, s).ok);
    if (i == 50000) tauAt100 = s.tau;
  }
  // distance of τ from the torque line τ0 + s·d, relative to |τ|
  const Vec3 tau0 = st.s.tau, dline = st.s.basis.col(0).normalized();
  const Vec3 off = (s.tau - tau0) - dline * dline.dot(s.tau - tau0);
  INFO("(b) tau(50 s) " << tauAt100.transpose() << ", tau(100 s) " << s.tau.transpose() << ", off the line "
                         << off.norm());
  CHECK((s.tau - tauAt100).norm() < 1e-3 * (1.0 + s.tau.norm()));
  CHECK(off.norm() < 1e-2 * (1.0 + s.tau.norm()));
  // (c) the same force 3 cm beside O: it works on the uncontrolled twist; |τ| keeps growing
  const Vec2 beside = O + 0.03 * Vec2(1.0, 0.0);
  State c;
  REQUIRE(initStateFromAngles(m, sp.q, sp.x, Vec3::Zero(), c).ok);
  REQUIRE(setWrench(m, c, wrenchOfForce(sp.x, beside, F)).ok);
  double at100 = 0.0, at200 = 0.0, last = 0.0;
  bool growing = true;  // |τ| sampled every 12.5 s rises each time
  for (int i = 1; i <= 100000; ++i) {
    REQUIRE(step(m, c).ok);
    if (i % 12500 == 0) {
      growing = growing && c.tau.norm() > last;
      last = c.tau.norm();
    }
    if (i == 50000) at100 = c.tau.norm();
  }
  at200 = c.tau.norm();
  CHECK(growing);
  INFO("(c) |tau| at 50 s " << at100 << ", at 100 s " << at200);
  CHECK(at200 > 1.2 * at100);
}

TEST_CASE("3-RRR scenario with dynamics: keys round-trip, events on the timeline, rows every output_dt") {
  const fivebar::ScenarioParse p =
      fivebar::loadScenarioFile(std::string(FIVEBAR_SOURCE_DIR) + "/tests/scenarios/rrr/pid_wrench.json");
  INFO(p.message);
  REQUIRE(p.ok);
  const fivebar::RrrScenario& sc = p.scenario.rrr;
  REQUIRE(sc.events.size() == 2);
  const fivebar::ScenarioParse again = fivebar::parseScenario(fivebar::serialiseScenario(p.scenario));
  REQUIRE(again.ok);
  CHECK(again.scenario == p.scenario);
  long rows = 0;
  double worst = 0.0;
  Outputs last;
  REQUIRE(fivebar::runRrrScenario(sc, [&](const Model& m, const State& s) {
            last = observe(m, s);
            worst = std::fmax(worst, last.constraintError);
            if (std::fabs(last.t - 10.0) < 1e-12) CHECK(last.wrench.isApprox(Vec3(0.5, -0.3, 0.02)));
            if (std::fabs(last.t - 9.99) < 1e-9) CHECK(last.wrench.isZero());
            ++rows;
          }).ok);
  CHECK(rows == 2001);
  CHECK(worst <= kResidualTol);
  CHECK(last.setpoint.isApprox(Vec3(-0.3176, 1.6558, -2.3136)));
  CHECK((last.theta - last.setpoint).cwiseAbs().maxCoeff() < 1e-3);  // held under the wrench
  // bad keys: a message with the key path, nothing else
  const char* bad[] = {
      R"({"robot": "3-RRR", "dynamics": {"l1_mass": [1, -1, 1]}})",
      R"({"robot": "3-RRR", "control": {"P": [1, 2]}})",
      R"({"robot": "3-RRR", "events": [{"t": 0.0005, "force": [0, 0, 0]}]})",
      R"({"robot": "3-RRR", "events": [{"t": 1, "setpoint": [9, 9, 9]}]})",
      R"({"robot": "3-RRR", "dynamics": {"mass": [1, 1, 1, 1]}})"};
  const char* paths[] = {"dynamics.l1_mass[1]", "control.P", "events[0].t", "events[0].setpoint", "dynamics"};
  for (int i = 0; i < 5; ++i) {
    const fivebar::ScenarioParse b = fivebar::parseScenario(bad[i]);
    INFO(bad[i] << " -> " << b.message);
    CHECK_FALSE(b.ok);
    CHECK(b.message.rfind(paths[i], 0) == 0);
  }
}
