// The error-controlled integrator (integrator.hpp, simulation.hpp, issue 14): energy drift
// of passive frictionless motion through both kinds of singularity on several designs, the
// trajectory against the same run at a 1000× tighter tolerance, the loop residual at every
// step, the grid contract (one step() = one dt, events on the grid), determinism and
// independence of output_dt, and what the fixed step teaches.
#include "test_budget.hpp"
#include "fivebar/loci.hpp"
#include "fivebar/simulation.hpp"
#include "io/scenario.hpp"
#include "sim_fixture.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

using namespace fivebar;
using namespace fivebar::testing;

namespace {

constexpr double kDriftTol = 1e-10;         // relative energy drift over 10 s (issue 14)
constexpr double kViolentDriftTol = 1e-9;   // the same, violent starts next to a parallel singularity
constexpr double kTightTrajTol = 1e-8;      // rad, vs the same run at tolerance / 1000
constexpr double kTighterFactor = 1e-3;     // "1000× tighter"
constexpr double kResidualTol = 1e-10;      // m, loop closure at every step
constexpr double kFixedStepLoss = 1e-6;     // the fixed 1 ms RK4 loses more than this on them

// A passive frictionless start: design, inputs θ (θ2 possibly as an offset from an exact
// singular θ2 of findSingularTheta2, of the kind named), input rates ω.
struct Case {
  const char* name;
  Design design;
  double theta1;
  int singularIndex;  // −1: theta2 absolute; else index into findSingularTheta2(theta1)
  LocusKind kind;     // of that singular θ2
  double theta2;      // rad (absolute, or offset from the singular θ2)
  Vec2 omega;         // rad/s
  bool violent;
  double horizon;     // s, of the tolerance/1000 comparison: 10 s, or less for a motion so
                      // sensitive that runs 1e-12 apart part by 1e-8 rad sooner (measured:
                      // 9.7 s, 8.5 s for the two serial passes, 1.6, 0.29, 0.53 s violent)
};

constexpr LocusKind kSer = LocusKind::Serial, kPar = LocusKind::Parallel;
const Case kCases[] = {
    {"default robot, omega (1, -1) (passive_frictionless.json)", {0.2, 0.2, 0.2, 0.2, 0.48}, 1.2, -1, kSer, 2.0,
     Vec2(1, -1), false, 10.0},
    {"default robot at speed, omega (3, -2)", {0.2, 0.2, 0.2, 0.2, 0.48}, 1.2, -1, kSer, 2.0, Vec2(3, -2), false, 10.0},
    {"default robot 1 mrad from a parallel singularity, omega (2, 2)", {0.2, 0.2, 0.2, 0.2, 0.48}, 1.3508, 0,
     kPar, 1e-3, Vec2(2, 2), false, 10.0},
    {"long-coupler design 0.2 mrad from a serial singularity", {0.1, 0.3, 0.3, 0.1, 0.2}, 1.5, 0, kSer, 2e-4,
     Vec2(2, 2), false, 10.0},
    {"asymmetric design 1 mrad from a serial singularity", {0.3, 0.15, 0.35, 0.25, 0.2}, 1.0, 1, kSer, 1e-3,
     Vec2(2, 2), false, 8.0},
    {"design 0.25/0.3/0.3/0.25/0.3 0.5 mrad from a serial singularity", {0.25, 0.3, 0.3, 0.25, 0.3}, 2.0, 1,
     kSer, 5e-4, Vec2(2, -2), false, 8.0},
    {"violent: asymmetric design 1 mrad from a parallel singularity", {0.3, 0.15, 0.35, 0.25, 0.2}, 1.0, 3, kPar,
     1e-3, Vec2(2, 2), true, 1.0},
    {"violent: design 0.25/0.3/0.3/0.25/0.3 0.5 mrad from a parallel singularity (~130 rad/s)",
     {0.25, 0.3, 0.3, 0.25, 0.3}, 2.0, 0, kPar, 5e-4, Vec2(2, -2), true, 0.2},
    {"violent: default robot 0.1 mrad from a parallel singularity (passive rates ~300 rad/s)",
     {0.2, 0.2, 0.2, 0.2, 0.48}, 1.3508, 0, kPar, 1e-4, Vec2(2, -2), true, 0.3},
};

Model passiveModel(const Case& c) {
  Model m;
  m.design = c.design;
  m.control.type = ControlType::None;
  m.dynamics.friction = Friction{0, 0, 0, 0, 0};
  return m;
}

State startOf(const Model& m, const Case& c) {
  double th2 = c.theta2;
  if (c.singularIndex >= 0) {
    SingularSetpoints sp;
    findSingularTheta2(m.design, c.theta1, sp);
    REQUIRE(sp.count > c.singularIndex);
    REQUIRE(sp.item[static_cast<size_t>(c.singularIndex)].kind == c.kind);
    th2 += sp.item[static_cast<size_t>(c.singularIndex)].theta2;
  }
  State s;
  const Check ck = initStateFromAngles(m, Vec2(c.theta1, th2), Sign::Plus, c.omega, s);
  INFO(ck.message);
  REQUIRE(ck.ok);
  return s;
}

struct Run {
  std::vector<Vec4> q;  // after every step
  double drift = 0.0, residual = 0.0;
  int parallelCrossings = 0, serialCrossings = 0;
  long substeps = 0;
};

Run runCase(const Model& m, const Case& c, double T) {
  State s = startOf(m, c);
  Run r;
  const double e0 = kineticEnergy(m.design, m.dynamics, s.q, s.qd);
  Outputs prev = observe(m, s);
  const long n = std::lround(T / m.dt);
  for (long i = 0; i < n; ++i) {
    const StepResult sr = step(m, s);
    INFO(c.name << ": " << sr.reason << " at t = " << s.t);
    REQUIRE(sr.ok);
    r.substeps += sr.substeps;
    const Outputs o = observe(m, s);
    r.drift = std::fmax(r.drift, std::fabs(o.energy - e0) / e0);
    r.residual = std::fmax(r.residual, o.constraintError);
    r.parallelCrossings += (o.detA > 0) != (prev.detA > 0);
    r.serialCrossings += (o.detB > 0) != (prev.detB > 0);
    prev = o;
    r.q.push_back(s.q);
  }
  return r;
}

}  // namespace

TEST_CASE("adaptive: passive energy drift ≤ 1e-10 over 10 s through both singularities (≤ 1e-9 violent)") {
  int parallel = 0, serial = 0;
  for (const Case& c : kCases) {
    const Model m = passiveModel(c);
    REQUIRE(m.integrator == Integrator::Adaptive);  // the default
    const Run r = runCase(m, c, 10.0);
    INFO(c.name << ": drift " << r.drift << ", residual " << r.residual << " m, crossings parallel "
                << r.parallelCrossings << " serial " << r.serialCrossings << ", substeps " << r.substeps);
    CHECK(r.drift <= (c.violent ? kViolentDriftTol : kDriftTol));
    CHECK(r.residual <= kResidualTol);
    CHECK(r.serialCrossings >= 1);
    parallel += r.parallelCrossings;
    serial += r.serialCrossings;
  }
  CHECK(parallel >= 4);  // the set crosses parallel singularities, not only serial ones
  CHECK(serial >= 8);
}

TEST_CASE("adaptive: the trajectory is within 1e-8 rad of the same run at a 1000x tighter tolerance") {
  for (const Case& c : kCases) {
    const Model m = passiveModel(c);
    Model tight = m;
    tight.tolerance = m.tolerance * kTighterFactor;
    const double T = c.horizon;
    const Run a = runCase(m, c, T), b = runCase(tight, c, T);
    double worst = 0.0;
    for (size_t i = 0; i < a.q.size(); ++i) worst = std::fmax(worst, (a.q[i] - b.q[i]).cwiseAbs().maxCoeff());
    INFO(c.name << ": max |dq| " << worst << " rad over " << T << " s (substeps " << a.substeps << " vs "
                << b.substeps << ")");
    CHECK(worst <= kTightTrajTol);
    CHECK(b.substeps > a.substeps);  // the tighter run really took smaller steps
  }
}

TEST_CASE("the fixed 1 ms RK4 step, kept for teaching, loses far more energy on the violent starts") {
  for (const Case& c : kCases) {
    if (!c.violent) continue;
    Model m = passiveModel(c);
    m.integrator = Integrator::Fixed;
    const Run r = runCase(m, c, 10.0);
    INFO(c.name << ": fixed-step drift " << r.drift);
    CHECK(r.drift > kFixedStepLoss);
    CHECK(r.substeps == 10000);
  }
}

TEST_CASE("adaptive: one step advances exactly dt, and results do not depend on output_dt") {
  Scenario s = loadScenario("default.json");  // events at 0 and 8 s, PI-D
  s.duration = 10.0;
  std::vector<Sample> fine, coarse;
  s.outputDt = s.model.dt;
  fine = runToSamples(s);
  s.outputDt = 0.5;
  coarse = runToSamples(s);
  REQUIRE(coarse.size() == 21);
  for (const Sample& c : coarse) {
    const std::int64_t n = c.state.step;
    REQUIRE(c.state.t == static_cast<double>(n) * s.model.dt);  // on the grid, bit for bit
    CHECK(c.state == fine[static_cast<size_t>(n)].state);
  }
  // The event at t = 8 s applies at step 8000 exactly.
  CHECK(fine[7999].state.force == Vec2::Zero());
  CHECK(fine[8000].state.force != Vec2::Zero());
}

TEST_CASE("adaptive: bit-identical run to run, and save / restore re-steps identically") {
  const Case& c = kCases[8];  // the hardest: many substeps, rejections
  const Model m = passiveModel(c);
  State a = startOf(m, c), b = startOf(m, c);
  REQUIRE(a == b);
  for (int i = 0; i < 300; ++i) {
    REQUIRE(step(m, a).ok);
    REQUIRE(step(m, b).ok);
  }
  CHECK(a == b);
  CHECK(a.hNext > 0.0);
  CHECK(a.hNext < m.dt);  // the controller carries a reduced substep across macro steps
  const State saved = a;
  for (int i = 0; i < 200; ++i) REQUIRE(step(m, a).ok);
  State restored = saved;
  for (int i = 0; i < 200; ++i) REQUIRE(step(m, restored).ok);
  CHECK(restored == a);
  // hNext is part of the state: a different one re-steps differently (so a snapshot must keep it)
  State other = saved;
  other.hNext = 0.0;
  for (int i = 0; i < 200; ++i) REQUIRE(step(m, other).ok);
  CHECK(!(other == a));
}

TEST_CASE("scenario keys integrator and tolerance: defaults, parse, round trip, bad values") {
  const ScenarioParse d = parseScenario("{}");
  REQUIRE(d.ok);
  CHECK(d.scenario.model.integrator == Integrator::Adaptive);
  CHECK(d.scenario.model.tolerance == kDefaultTolerance);
  const ScenarioParse f = parseScenario(R"({"integrator":"fixed","tolerance":1e-9})");
  REQUIRE(f.ok);
  CHECK(f.scenario.model.integrator == Integrator::Fixed);
  CHECK(f.scenario.model.tolerance == 1e-9);
  const ScenarioParse back = parseScenario(serialiseScenario(f.scenario));
  REQUIRE(back.ok);
  CHECK(back.scenario == f.scenario);
  Scenario other = f.scenario;
  other.model.tolerance = 2e-9;
  CHECK(!(other == f.scenario));
  const struct {
    const char* text;
    const char* prefix;
  } bad[] = {{R"({"integrator":"euler"})", "integrator: must be"},
             {R"({"integrator":1})", "integrator: must be"},
             {R"({"tolerance":0})", "tolerance: must be a finite number in [1e-15, 0.001]"},
             {R"({"tolerance":1})", "tolerance: must be"},
             {R"({"tolerance":"1e-9"})", "tolerance: must be a number"}};
  for (const auto& b : bad) {
    const ScenarioParse p = parseScenario(b.text);
    INFO(b.text << " -> " << p.message);
    CHECK(!p.ok);
    CHECK(p.message.rfind(b.prefix, 0) == 0);
  }
}

TEST_CASE("computed torque to exact singular setpoints: every step succeeds, motion bounded, flagged") {
  constexpr double kMaxRate = 200.0;  // rad/s (measured ≤ 101; the issue saw ~1000 rad/s and failed steps)
  for (const char* name : {"paper_a_serial.json", "paper_b_parallel.json", "paper_c_parallel_unbalanced.json"}) {
    Scenario s = loadScenario(name);  // exact serial / parallel singular setpoints, then forces
    s.model.control.type = ControlType::ComputedTorque;
    // Both gain sets take the same code paths: the sanitizer build runs the stiff one only.
    const std::array<std::array<double, 3>, 2> gainSets{{{10, 1, 2}, {100, 50, 20}}};
    for (std::size_t g = test::kBudgetShare > 1 ? 1 : 0; g < gainSets.size(); ++g) {
      const std::array<double, 3>& gains = gainSets[g];
      s.model.control.P = {gains[0], gains[0]};
      s.model.control.I = {gains[1], gains[1]};
      s.model.control.D = {gains[2], gains[2]};
      s.duration = std::fmin(s.duration, 120.0);
      double maxRate = 0.0;
      int regularised = 0;
      const Check c = runScenario(s, [&](const Model& m, const State& st) {
        maxRate = std::fmax(maxRate, st.qd.cwiseAbs().maxCoeff());
        regularised += observe(m, st).control.regularised;
      });
      INFO(name << " gains " << gains[0] << "/" << gains[1] << "/" << gains[2] << ": " << c.message << ", max rate "
                << maxRate << " rad/s, regularised samples " << regularised);
      CHECK(c.ok);
      CHECK(maxRate <= kMaxRate);
    }
  }
}
