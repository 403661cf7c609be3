// The fixed-step simulation (simulation.hpp): energy, loop closure at every sample of every
// scenario, RK4 convergence order, branch changes exactly at determinant sign changes,
// determinism and save/restore, validation of setters and initial states.
#include "fivebar/simulation.hpp"

#include "io/csv.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"
#include "sim_fixture.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

using namespace fivebar;
using namespace fivebar::testing;

namespace {

constexpr double kEnergyDriftTol = 1e-8;     // relative, 10 s passive frictionless (issue 4)
constexpr double kEnergyRoundoff = 1e-15;    // relative to E0: "never increases" up to rounding
constexpr double kResidualTol = 1e-10;       // m, loop closure at every output sample (issue 4)
// RK4: global error C·h⁴, so halving h divides the change by 2⁴ = 16. We require the
// measured ratio of successive changes to be ≥ 16/2 (order 4 within a factor 2) and the
// Richardson error estimate of the default step, |θ_h − θ_{h/2}|·16/15, ≤ kDefaultStepErr.
constexpr double kMinHalvingRatio = 8.0;
constexpr double kDefaultStepErr = 1e-8;     // rad at t = 2 s with dt = 1 ms

int sgn(double v) { return (v > 0) - (v < 0); }
int sgn(Sign s) { return static_cast<int>(s); }

std::string csvOf(const Scenario& s) {
  std::string out = std::string(kCsvHeader) + "\n";
  const Check c = runScenario(s, [&](const Model& m, const State& st) { appendCsvRow(out, observe(m, st)); });
  REQUIRE(c.ok);
  return out;
}

Vec2 thetaAfter(Model m, double dt, double T, const Vec2& theta0, const Vec2& omega0, const Vec2* setpoint) {
  m.dt = dt;
  State s;
  REQUIRE(initStateFromAngles(m, theta0, Sign::Plus, omega0, s).ok);
  if (setpoint) REQUIRE(setSetpoint(m, s, *setpoint).ok);
  const long n = std::lround(T / dt);
  for (long i = 0; i < n; ++i) REQUIRE(step(m, s).ok);
  REQUIRE(s.t == Approx(T).epsilon(1e-15));
  return Vec2(s.q[kTheta1], s.q[kTheta2]);
}

}  // namespace

TEST_CASE("passive frictionless motion conserves energy within 1e-8 over 10 s, through singularities") {
  const Scenario s = loadScenario("passive_frictionless.json");
  REQUIRE(s.model.control.type == ControlType::None);
  const std::vector<Sample> v = runToSamples(s);
  REQUIRE(v.back().out.t == Approx(10.0));
  const double e0 = v.front().out.energy;
  REQUIRE(e0 > 1e-3);
  double drift = 0.0;
  int assemblyChanges = 0, workingChanges = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    drift = std::fmax(drift, std::fabs(v[i].out.energy - e0) / e0);
    if (i) {
      assemblyChanges += v[i].out.branch.assembly != v[i - 1].out.branch.assembly;
      workingChanges += v[i].out.branch.working1 != v[i - 1].out.branch.working1 ||
                        v[i].out.branch.working2 != v[i - 1].out.branch.working2;
    }
  }
  INFO("relative drift " << drift);
  CHECK(drift <= kEnergyDriftTol);
  CHECK(assemblyChanges >= 1);  // the test means something: it crosses both kinds
  CHECK(workingChanges >= 1);
}

TEST_CASE("with friction the kinetic energy never increases (every step)") {
  const Scenario sc = loadScenario("passive_friction.json");
  ScenarioRun run;
  REQUIRE(startRun(sc, run).ok);
  const Model& m = sc.model;
  double e = kineticEnergy(m.design, m.dynamics, run.state.q, run.state.qd);
  const double e0 = e;
  int increases = 0;
  for (std::int64_t n = 0; n < totalSteps(sc); ++n) {
    REQUIRE(stepRun(sc, run).ok);
    const double en = kineticEnergy(m.design, m.dynamics, run.state.q, run.state.qd);
    increases += en > e + kEnergyRoundoff * e0;
    e = en;
  }
  CHECK(increases == 0);
  CHECK(e < 0.9 * e0);  // and friction really dissipates
}

TEST_CASE("loop-closure residual ≤ 1e-10 m at every output sample of every scenario file") {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenarioPath(""))) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const Scenario s = loadScenario(entry.path().filename().string());
    double worst = 0.0;
    bool finite = true;
    const Check c = runScenario(s, [&](const Model& m, const State& st) {
      const Outputs o = observe(m, st);
      worst = std::fmax(worst, o.constraintError);
      finite = finite && st.q.allFinite() && st.qd.allFinite() && st.tau.allFinite();
    });
    INFO(entry.path().filename().string() << ": worst residual " << worst);
    CHECK(c.ok);
    CHECK(finite);
    CHECK(worst <= kResidualTol);
  }
  CHECK(files >= 9);
}

TEST_CASE("halving the step: RK4 converges with order 4 (θ at t = 2 s)") {
  Model pid;  // PI-D to a setpoint across a serial singularity, the fixed-step integrator
  pid.integrator = Integrator::Fixed;
  Model passive = pid;
  passive.control.type = ControlType::None;
  const Vec2 sp(1.0, 2.8);
  // (8 ms is too stiff for the default PI-D gains: checkModel rejects it, so PI-D starts at 4 ms)
  struct Case {
    const Model* m;
    Vec2 omega;
    const Vec2* sp;
    std::vector<double> dts;
  } cases[2] = {{&pid, Vec2::Zero(), &sp, {4e-3, 2e-3, 1e-3, 5e-4}},
                {&passive, Vec2(1.0, -1.0), nullptr, {8e-3, 4e-3, 2e-3, 1e-3, 5e-4}}};
  for (const Case& c : cases) {
    std::vector<Vec2> th;
    for (double dt : c.dts) th.push_back(thetaAfter(*c.m, dt, 2.0, Vec2(1.2, 2.0), c.omega, c.sp));
    std::vector<double> diff;
    for (size_t i = 1; i < th.size(); ++i) diff.push_back((th[i] - th[i - 1]).norm());
    for (size_t i = 1; i < diff.size(); ++i) {
      INFO("change " << diff[i - 1] << " -> " << diff[i]);
      CHECK(diff[i] * kMinHalvingRatio <= diff[i - 1]);
    }
    const double errDefault = diff.back() * 16.0 / 15.0;  // Richardson estimate for dt = 1 ms
    INFO("estimated error at dt = 1 ms: " << errDefault);
    CHECK(errDefault <= kDefaultStepErr);
  }
}

TEST_CASE("the branch label changes exactly where the determinant changes sign") {
  for (const char* name : {"crossing_parallel.json", "crossing_serial.json"}) {
    const std::vector<Sample> v = runToSamples(loadScenario(name));
    int assemblyFlips = 0, workingFlips = 0;
    for (size_t i = 1; i < v.size(); ++i) {
      const Outputs &a = v[i - 1].out, &b = v[i].out;
      REQUIRE(b.theta.allFinite());
      // assembly label ⇔ sign det A (parallel); w1·w2 ⇔ sign det B (serial)
      CHECK(sgn(b.branch.assembly) == sgn(b.detA));
      CHECK(sgn(b.branch.working1) * sgn(b.branch.working2) == sgn(b.detB));
      const bool asmFlip = a.branch.assembly != b.branch.assembly;
      const bool detAFlip = sgn(a.detA) != sgn(b.detA);
      const bool wFlip = a.branch.working1 != b.branch.working1 || a.branch.working2 != b.branch.working2;
      const bool detBFlip = sgn(a.detB) != sgn(b.detB);
      CHECK(asmFlip == detAFlip);
      CHECK(wFlip == detBFlip);
      assemblyFlips += asmFlip;
      workingFlips += wFlip;
    }
    INFO(name);
    if (std::string(name) == "crossing_parallel.json") {
      CHECK(assemblyFlips == 1);
      CHECK(workingFlips == 0);
    } else {
      CHECK(assemblyFlips == 0);
      CHECK(workingFlips == 1);
    }
  }
}

TEST_CASE("determinism: the same scenario twice gives a bit-identical CSV") {
  const Scenario s = loadScenario("default.json");
  const std::string a = csvOf(s), b = csvOf(s);
  CHECK(a.size() > 100000);
  CHECK(a == b);
}

TEST_CASE("save / restore / re-step gives an identical state") {
  Model m;
  State s;
  REQUIRE(initStateFromAngles(m, Vec2(1.2, 2.0), Sign::Plus, Vec2(0.3, 0.1), s).ok);
  REQUIRE(setSetpoint(m, s, Vec2(1.3508, parallelSingularTheta2(m.design, 1.3508))).ok);
  for (int i = 0; i < 1234; ++i) REQUIRE(step(m, s).ok);
  REQUIRE(setForce(m, s, Vec2(-6.6, 7.5)).ok);
  const State saved = s;  // save
  for (int i = 0; i < 5000; ++i) REQUIRE(step(m, s).ok);
  const State first = s;
  s = saved;  // restore
  CHECK(s == saved);
  for (int i = 0; i < 5000; ++i) REQUIRE(step(m, s).ok);
  CHECK(s == first);
  CHECK(first != saved);
  CHECK(first.step == 6234);
  CHECK(first.t == 6234 * m.dt);
}

TEST_CASE("setters reject bad values with a message and leave the state unchanged") {
  Model m;
  State s;
  REQUIRE(initStateFromAngles(m, Vec2(1.2, 2.0), Sign::Plus, Vec2::Zero(), s).ok);
  const State before = s;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Check c = setSetpoint(m, s, Vec2(nan, 2.0));
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("setpoint") == 0);
  c = setSetpoint(m, s, Vec2(kPi, 0.0));  // legs pointing apart: unreachable
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("unreachable") != std::string::npos);
  c = setForce(m, s, Vec2(1e9, 0.0));
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("force") == 0);
  CHECK_FALSE(setForce(m, s, Vec2(0.0, inf)).ok);
  ControlParams bad;
  bad.P[0] = nan;
  const Model mBefore = m;
  c = setControl(m, s, bad);
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("control.P[0]") == 0);
  DynamicsParams dp;
  dp.mass[2] = -1.0;
  c = setDynamics(m, s, dp);
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("dynamics.mass[2]") == 0);
  CHECK(s == before);
  CHECK(m.control == mBefore.control);
  CHECK(m.dynamics.mass == mBefore.dynamics.mass);
  // a valid change is applied and keeps τ current
  REQUIRE(setSetpoint(m, s, Vec2(1.25, 2.0)).ok);
  CHECK(s.tau.x() == Approx(10.0 * 0.05));
}

TEST_CASE("impossible initial states and models are rejected with a message") {
  Model m;
  State s, untouched;
  Check c = initStateFromAngles(m, Vec2(kPi, 0.0), Sign::Plus, Vec2::Zero(), s);
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("theta: unreachable") == 0);
  c = initStateFromAngles(m, Vec2(1.2, 2.0), Sign::Zero, Vec2::Zero(), s);
  CHECK(c.message.find("assembly") == 0);
  c = initStateFromAngles(m, Vec2(1.2, 2.0), Sign::Plus, Vec2(std::nan(""), 0.0), s);
  CHECK(c.message.find("omega") == 0);
  c = initStateFromPoint(m, Vec2(5.0, 5.0), Sign::Plus, Sign::Plus, Vec2::Zero(), s);
  CHECK(c.message.find("P: unreachable") == 0);
  const double t2 = parallelSingularTheta2(m.design, 1.3508);
  c = initStateFromAngles(m, Vec2(1.3508, t2), Sign::Plus, Vec2(1.0, 1.0), s);
  CHECK(c.message.find("omega") == 0);
  CHECK(s == untouched);
  Model bad = m;
  bad.dt = 0.5;
  CHECK(checkModel(bad).message.find("dt") == 0);
  bad = m;
  bad.design.l5 = 2.0;
  CHECK(checkModel(bad).message.find("design.") == 0);
  // gains or friction too stiff for the fixed step
  bad = m;
  bad.control.P[1] = 1e6;
  CHECK(checkModel(bad).message.find("control.P[1]") == 0);
  CHECK(checkModel(bad).message.find("too stiff") != std::string::npos);
  bad = m;
  bad.control.D[0] = 20.0;
  CHECK_FALSE(checkModel(bad).ok);
  bad.dt = 1e-4;  // a smaller step makes the same gains acceptable
  CHECK(checkModel(bad).ok);
  bad = m;
  bad.dynamics.friction.P = 50.0;
  CHECK(checkModel(bad).message.find("dynamics.friction") == 0);
  State kept;
  REQUIRE(initStateFromAngles(m, Vec2(1.2, 2.0), Sign::Plus, Vec2::Zero(), kept).ok);
  Model live = m;
  ControlParams stiff;
  stiff.P[0] = 1e6;
  CHECK_FALSE(setControl(live, kept, stiff).ok);
  CHECK(live.control == m.control);
  // a P start lands where the inverse kinematics says, in the requested working modes
  REQUIRE(initStateFromPoint(m, Vec2(0.24, 0.3), Sign::Minus, Sign::Plus, Vec2::Zero(), s).ok);
  const Outputs o = observe(m, s);
  CHECK((o.pose.p - Vec2(0.24, 0.3)).norm() < 1e-14);
  CHECK(o.branch.working1 == Sign::Minus);
  CHECK(o.branch.working2 == Sign::Plus);
  CHECK(checkState(m, s).ok);
}

TEST_CASE("a locked loop (all four bars parallel) fails the step and keeps the state") {
  Model m;
  m.design.l5 = 0.4;  // bars can line up: θ1 = α1 = 0, θ2 = π, α2 = 0 puts P on A2
  m.control.type = ControlType::None;
  State s;
  s.q << 0.0, 0.0, 0.0, kPi;
  REQUIRE(loopClosure(m.design, s.q).norm() < 1e-15);
  const State before = s;
  const StepResult r = step(m, s);
  CHECK_FALSE(r.ok);
  CHECK(std::string(r.reason).find("parallel") != std::string::npos);
  CHECK(s == before);
}
