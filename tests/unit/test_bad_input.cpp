// The bad-input table of docs/bad-input.md, one test per row: each bad input that the core,
// io and command-line layers see is refused with the message the user gets (a substring is
// checked), and the state stays the last valid one (compared bit for bit), so nothing is lost.
// The command-line rows are in tests/headless/bad_input.sh.
#include "fivebar/continuation.hpp"
#include "fivebar/simulation.hpp"
#include "io/scenario.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

using namespace fivebar;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The paper's robot at rest at θ = (1.2, 2.0), assembly "+", as the default scenario starts.
struct Running {
  Model model;
  State state;
  Running() {
    const Check c = initStateFromAngles(model, Vec2(1.2, 2.0), Sign::Plus, Vec2::Zero(), state);
    REQUIRE(c.ok);
    // A few steps so the state is not a trivial one.
    REQUIRE(setSetpoint(model, state, Vec2(1.3, 2.1)).ok);
    for (int i = 0; i < 50; ++i) REQUIRE(step(model, state).ok);
  }
};

bool sameModel(const Model& a, const Model& b) {
  return a.design == b.design && a.dynamics.mass == b.dynamics.mass &&
         a.dynamics.friction.A1 == b.dynamics.friction.A1 && a.dynamics.friction.A2 == b.dynamics.friction.A2 &&
         a.dynamics.friction.B1 == b.dynamics.friction.B1 && a.dynamics.friction.B2 == b.dynamics.friction.B2 &&
         a.dynamics.friction.P == b.dynamics.friction.P && a.control == b.control && a.dt == b.dt;
}

// A design row: checkDesign names the problem; a model with it is refused, and starting a
// simulation with it leaves the running state untouched.
void checkBadDesign(const Design& d, const std::string& message) {
  const DesignCheck dc = checkDesign(d);
  CHECK_FALSE(dc.ok);
  INFO(dc.message);
  CHECK(contains(dc.message, message));
  Running r;
  Model bad = r.model;
  bad.design = d;
  const Check mc = checkModel(bad);
  CHECK_FALSE(mc.ok);
  CHECK(contains(mc.message, "design." + message));
  const State before = r.state;
  const Check ic = initStateFromAngles(bad, Vec2(1.2, 2.0), Sign::Plus, Vec2::Zero(), r.state);
  CHECK_FALSE(ic.ok);
  CHECK(r.state == before);
}

// A dynamics row: setDynamics refuses it, model and state unchanged.
void checkBadDynamics(const DynamicsParams& p, const std::string& message) {
  Running r;
  const Model modelBefore = r.model;
  const State before = r.state;
  const Check c = setDynamics(r.model, r.state, p);
  CHECK_FALSE(c.ok);
  INFO(c.message);
  CHECK(contains(c.message, message));
  CHECK(sameModel(r.model, modelBefore));
  CHECK(r.state == before);
}

// A control row: setControl refuses it, model and state unchanged.
void checkBadControl(const ControlParams& cp, const std::string& message) {
  Running r;
  const Model modelBefore = r.model;
  const State before = r.state;
  const Check c = setControl(r.model, r.state, cp);
  CHECK_FALSE(c.ok);
  INFO(c.message);
  CHECK(contains(c.message, message));
  CHECK(sameModel(r.model, modelBefore));
  CHECK(r.state == before);
}

// A scenario row: parseScenario refuses the text with the message; nothing of it is kept
// (the result's scenario is the untouched default).
void checkBadScenario(const std::string& text, const std::string& message) {
  const ScenarioParse p = parseScenario(text);
  CHECK_FALSE(p.ok);
  INFO(p.message.substr(0, 300));
  CHECK(contains(p.message, message));
  CHECK(p.scenario == Scenario{});
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kDefaultScenario = std::string(FIVEBAR_SOURCE_DIR) + "/tests/scenarios/default.json";

}  // namespace

// ---- lengths ----
TEST_CASE("bad input: zero length") {
  Design d;
  d.l1 = 0.0;
  checkBadDesign(d, "l1 = 0 m: a length must be positive");
}
TEST_CASE("bad input: negative length") {
  Design d;
  d.l2 = -0.2;
  checkBadDesign(d, "l2 = -0.2 m: a length must be positive");
}
TEST_CASE("bad input: NaN length") {
  Design d;
  d.l3 = kNaN;
  checkBadDesign(d, "l3 is not a finite number");
}
TEST_CASE("bad input: infinite length") {
  Design d;
  d.l4 = kInf;
  checkBadDesign(d, "l4 is not a finite number");
}
TEST_CASE("bad input: huge length") {
  Design d;
  d.l5 = 1e9;
  checkBadDesign(d, "l5 = 1e+09 m is longer than the maximum 10 m");
}
TEST_CASE("bad input: tiny length") {
  Design d;
  d.l1 = 1e-6;
  checkBadDesign(d, "l1 = 1e-06 m is shorter than the minimum 0.001 m");
}
TEST_CASE("bad input: design whose legs cannot reach across the base") {
  Design d;
  d.l5 = 2.0;
  checkBadDesign(d, "cannot assemble: the legs reach at most l1+l2+l3+l4 = 0.8 m, less than the base l5 = 2 m");
}
TEST_CASE("bad input: design whose leg 1 cannot fold close enough") {
  Design d{1.0, 0.1, 0.1, 0.1, 0.1};
  checkBadDesign(d, "cannot assemble: leg 1 never comes closer to A1 than |l1−l2| = 0.9 m");
}

// ---- masses and friction ----
TEST_CASE("bad input: zero mass") {
  DynamicsParams p;
  p.mass[0] = 0.0;
  checkBadDynamics(p, "dynamics.mass[0] = 0: a bar mass must be a finite number in [1e-4, 1000] kg");
}
TEST_CASE("bad input: negative mass") {
  DynamicsParams p;
  p.mass[2] = -1.0;
  checkBadDynamics(p, "dynamics.mass[2] = -1: a bar mass must be");
}
TEST_CASE("bad input: NaN mass") {
  DynamicsParams p;
  p.mass[3] = kNaN;
  checkBadDynamics(p, "dynamics.mass[3] = nan: a bar mass must be");
}
TEST_CASE("bad input: negative friction") {
  DynamicsParams p;
  p.friction.P = -0.001;
  checkBadDynamics(p, "dynamics.friction.P = -0.001: a friction coefficient must be a finite number in [0, 100]");
}
TEST_CASE("bad input: friction too strong for the time step") {
  DynamicsParams p;
  p.friction.B1 = 50.0;
  checkBadDynamics(p, "dynamics.friction: too strong for dt = 0.001 s");
}

// ---- gains ----
TEST_CASE("bad input: NaN gain") {
  ControlParams c;
  c.P[0] = kNaN;
  checkBadControl(c, "control.P[0] = nan: must be a finite number in [0, 1e+06]");
}
TEST_CASE("bad input: huge gain") {
  ControlParams c;
  c.D[1] = 1e300;
  checkBadControl(c, "control.D[1] = 1e+300: must be a finite number in [0, 1e+06]");
}
TEST_CASE("bad input: gain too stiff for the time step") {
  ControlParams c;
  c.P[0] = 1e5;
  checkBadControl(c, "control.P[0] = 100000, D[0] = 2: too stiff for dt = 0.001 s");
}
TEST_CASE("bad input: negative torque limit") {
  ControlParams c;
  c.torqueLimit[1] = -1.0;
  checkBadControl(c, "control.torque_limit[1] = -1: must be a finite number in [0, 1e+06]");
}

// ---- forces ----
TEST_CASE("bad input: force of 1e9 N") {
  Running r;
  const State before = r.state;
  const Check c = setForce(r.model, r.state, Vec2(1e9, 0.0));
  CHECK_FALSE(c.ok);
  CHECK(c.message == "force: must be finite numbers with |f| ≤ 1000 N per component");
  CHECK(r.state == before);
}
TEST_CASE("bad input: NaN force") {
  Running r;
  const State before = r.state;
  const Check c = setForce(r.model, r.state, Vec2(0.0, kNaN));
  CHECK_FALSE(c.ok);
  CHECK(contains(c.message, "force: must be finite numbers"));
  CHECK(r.state == before);
}

// ---- setpoints ----
TEST_CASE("bad input: setpoint outside the reachable joint set") {
  Running r;
  const State before = r.state;
  const Check c = setSetpoint(r.model, r.state, Vec2(kPi, 0.0));  // B1 = (−0.2, 0), B2 = (0.68, 0)
  CHECK_FALSE(c.ok);
  CHECK(c.message == "setpoint: unreachable: |B1B2| = 0.8800 m > l2 + l3 = 0.4000 m");
  CHECK(r.state == before);
}
TEST_CASE("bad input: setpoint not finite or huge") {
  Running r;
  const State before = r.state;
  for (const Vec2& sp : {Vec2(kNaN, 1.0), Vec2(1.0, kInf), Vec2(1e4, 1.0)}) {
    const Check c = setSetpoint(r.model, r.state, sp);
    CHECK_FALSE(c.ok);
    CHECK(c.message == "setpoint: must be finite numbers with |θd| ≤ 1000 rad");
  }
  CHECK(r.state == before);
}
TEST_CASE("bad input: start angles that cannot assemble") {
  Running r;
  const State before = r.state;
  const Check c = initStateFromAngles(r.model, Vec2(kPi, 0.0), Sign::Plus, Vec2::Zero(), r.state);
  CHECK_FALSE(c.ok);
  CHECK(c.message == "theta: unreachable: |B1B2| = 0.8800 m > l2 + l3 = 0.4000 m");
  CHECK(r.state == before);
}

// ---- drags ----
TEST_CASE("bad input: IK drag to an unreachable point") {
  const Design d;
  const ForwardSolutions fk = solveForward(d, Vec2(1.2, 2.0));
  REQUIRE(fk.count == 2);
  const Pose start = fk.pose[0];
  const Branch br = branchOf(d, start);
  KinematicStep st;
  continueInverse(d, start, br, Vec2(0.0, 1.0), st);  // |P − A1| = 1 m > l1 + l2 = 0.4 m
  CHECK(st.status == StepStatus::Unreachable);
  CHECK(st.pose.q == start.q);
  CHECK(st.pose.p == start.p);
  CHECK(contains(describe(st.reach, false), "unreachable: |P − A"));
  // The drag helper goes as far as the branch allows and says why it stopped there.
  DragResult dr;
  dragFarthest(d, start, br, DragMode::Inverse, Vec2(0.0, 1.0), dr);
  CHECK_FALSE(dr.reachedTarget);
  CHECK(dr.fraction > 0.0);
  CHECK(dr.fraction < 1.0);
  // from (1.2, 2.0) toward (0, 1) leg 2 is the first to reach full extension
  // At the edge the two lengths print alike with 4 decimals: the message gives the excess
  // instead of "0.4000 m > 0.4000 m" (issue 13).
  CHECK(contains(dr.why(), "unreachable: |P − A2| exceeds l4 + l3 = 0.4000 m by "));
}
TEST_CASE("bad input: FK drag to unreachable angles") {
  const Design d;
  const ForwardSolutions fk = solveForward(d, Vec2(1.2, 2.0));
  REQUIRE(fk.count == 2);
  const Pose start = fk.pose[0];
  KinematicStep st;
  continueForward(d, start, branchOf(d, start), Vec2(kPi, 0.0), st);
  CHECK(st.status == StepStatus::Unreachable);
  CHECK(st.pose.q == start.q);
  CHECK(st.pose.p == start.p);
  CHECK(contains(describe(st.reach, true), "unreachable: |B1B2|"));
}
TEST_CASE("bad input: drag to a NaN target") {
  const Design d;
  const ForwardSolutions fk = solveForward(d, Vec2(1.2, 2.0));
  REQUIRE(fk.count == 2);
  const Pose start = fk.pose[0];
  DragResult dr;
  dragFarthest(d, start, branchOf(d, start), DragMode::Inverse, Vec2(kNaN, 0.1), dr);
  CHECK_FALSE(dr.reachedTarget);
  CHECK(dr.fraction == 0.0);
  CHECK(dr.step.pose.p == start.p);
  CHECK(dr.why() == "unreachable: an input is not a finite number");
}

// ---- scenario JSON ----
TEST_CASE("bad input: malformed scenario JSON") {
  checkBadScenario(R"({"design": {"l1": 0.2,, "l2": 0.2}})", "not valid JSON: ");
}
TEST_CASE("bad input: truncated scenario JSON") {
  const std::string full = readFile(kDefaultScenario);
  REQUIRE(full.size() > 300);
  checkBadScenario(full.substr(0, 300), "not valid JSON: ");
}
TEST_CASE("bad input: empty scenario file") { checkBadScenario("", "not valid JSON: "); }
TEST_CASE("bad input: oversized scenario JSON") {
  std::string big = readFile(kDefaultScenario);
  big.insert(big.rfind('}'), ", \"lab\": {\"pad\": \"" + std::string(kMaxScenarioBytes, 'x') + "\"}");
  checkBadScenario(big, "scenario too large: ");
  checkBadScenario(big, "bytes > 1048576 bytes (1 MiB)");
}
TEST_CASE("bad input: scenario with a string where a number belongs") {
  checkBadScenario(R"({"design": {"l1": "0.2"}})", "design.l1: must be a number");
}
TEST_CASE("bad input: scenario with an array where an object belongs") {
  checkBadScenario(R"({"design": [0.2, 0.2, 0.2, 0.2, 0.48]})", "design: must be an object");
}
TEST_CASE("bad input: scenario with a number where an array belongs") {
  checkBadScenario(R"({"dynamics": {"mass": 0.5}})", "dynamics.mass: must be an array of 4 numbers");
}
TEST_CASE("bad input: scenario that is not an object") {
  checkBadScenario("[1, 2, 3]", "(top level): must be an object");
}
TEST_CASE("bad input: scenario with NaN or an overflowing number") {
  checkBadScenario(R"({"design": {"l1": NaN}})", "not valid JSON: ");
  checkBadScenario(R"({"design": {"l1": 1e999}})", "not valid JSON: line 1, column 19: number overflow parsing '1e999'");
}
TEST_CASE("bad input: scenario with a duplicate key") {
  checkBadScenario(R"({"design": {"l1": 0.2, "l1": 0.3}})", "duplicate key \"l1\"");
}
TEST_CASE("bad input: scenario with an unknown key") {
  checkBadScenario(R"({"design": {"l6": 0.2}})", "design.l6: unknown key (allowed here: l1, l2, l3, l4, l5)");
}
TEST_CASE("bad input: scenario nested too deeply") {
  checkBadScenario(R"({"lab": {"x": )" + std::string(1000, '[') + std::string(1000, ']') + "}}",
                   "nesting deeper than 64 levels");
}
TEST_CASE("bad input: scenario design that cannot assemble") {
  checkBadScenario(R"({"design": {"l5": 2}})", "design: cannot assemble: the legs reach at most");
}
TEST_CASE("bad input: scenario with a zero mass") {
  checkBadScenario(R"({"dynamics": {"mass": [0.5, 0, 0.5, 0.5]}})",
                   "dynamics.mass[1]: must be a finite number in [0.0001, 1000] kg, got 0");
}
TEST_CASE("bad input: scenario with negative friction") {
  checkBadScenario(R"({"dynamics": {"friction": {"P": -1}}})",
                   "dynamics.friction.P: must be a finite number in [0, 100] N·m·s/rad, got -1");
}
TEST_CASE("bad input: scenario with a huge gain") {
  checkBadScenario(R"({"control": {"P": [1e300, 10]}})", "control.P[0]: must be a finite number in [0, 1e+06], got 1e+300");
}
TEST_CASE("bad input: scenario with a force of 1e9 N") {
  checkBadScenario(R"({"events": [{"t": 0, "force": [1e9, 0]}]})",
                   "events[0].force[0]: must be a finite number in [-1000, 1000] N, got 1e+09");
}
TEST_CASE("bad input: scenario with an unreachable setpoint") {
  checkBadScenario(R"({"events": [{"t": 0, "setpoint": [3.141592653589793, 0]}]})",
                   "events[0].setpoint: unreachable: |B1B2| = 0.8800 m > l2 + l3 = 0.4000 m");
}
TEST_CASE("bad input: scenario starting where the robot cannot assemble") {
  checkBadScenario(R"({"initial": {"P": [1, 1], "working": ["+", "+"]}})", "initial.P: unreachable: |P − A1|");
}
TEST_CASE("bad input: scenario file that does not exist") {
  const ScenarioParse p = loadScenarioFile("/nonexistent/scenario.json");
  CHECK_FALSE(p.ok);
  CHECK(p.message == "/nonexistent/scenario.json: cannot open the file");
  CHECK(p.scenario == Scenario{});
}
