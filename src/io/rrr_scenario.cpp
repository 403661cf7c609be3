// The 3-RRR keys of a scenario file (rrr_scenario.hpp): reading with the shared strict
// reader (json_reader.hpp), writing, equality and the resolved initial configuration.
#include "io/rrr_scenario.hpp"

#include "io/rrr_scenario_json.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace fivebar {

namespace {

using json::Json;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameV(const rrr::Vec3& a, const rrr::Vec3& b) {
  return sameBits(a(0), b(0)) && sameBits(a(1), b(1)) && sameBits(a(2), b(2));
}

bool points(json::Reader& r, const Json& j, const std::string& path, std::array<Vec2, 3>& out) {
  if (!j.is_array() || j.size() != 3) return r.fail(path, "must be an array of 3 points [x, y]");
  std::array<Vec2, 3> v;
  for (std::size_t i = 0; i < 3; ++i)
    if (!r.vec2(j[i], path + "[" + std::to_string(i) + "]", -rrr::kMaxCoordinate, rrr::kMaxCoordinate, "m", v[i]))
      return false;
  out = v;
  return true;
}


}  // namespace

bool operator==(const RrrScenario& a, const RrrScenario& b) {
  bool same = a.design == b.design && a.initial == b.initial && a.L.has_value() == b.L.has_value() &&
              sameV(a.wrench, b.wrench) && a.dynamics == b.dynamics && a.control == b.control &&
              sameBits(a.dt, b.dt) && a.integrator == b.integrator && sameBits(a.tolerance, b.tolerance) &&
              sameV(a.omega, b.omega) && sameBits(a.duration, b.duration) && sameBits(a.outputDt, b.outputDt) &&
              a.events.size() == b.events.size();
  for (std::size_t i = 0; same && i < a.events.size(); ++i) {
    const RrrEvent &x = a.events[i], &y = b.events[i];
    same = sameBits(x.t, y.t) && x.hasSetpoint == y.hasSetpoint && x.hasForce == y.hasForce &&
           (!x.hasSetpoint || sameV(x.setpoint, y.setpoint)) && (!x.hasForce || sameV(x.force, y.force));
  }
  if (same && a.L) same = sameBits(*a.L, *b.L);
  if (a.initial == RrrScenario::Initial::Theta)
    return same && sameV(a.theta, b.theta) && a.hasGuess == b.hasGuess && (!a.hasGuess || sameV(a.poseGuess, b.poseGuess));
  return same && sameV(a.pose, b.pose) && a.working == b.working;
}

bool operator==(const RrrRun& a, const RrrRun& b) { return a.state == b.state && a.nextEvent == b.nextEvent; }

rrr::Model rrrModel(const RrrScenario& s) {
  rrr::Model m;
  m.design = s.design;
  m.dynamics = s.dynamics;
  m.control = s.control;
  m.dt = s.dt;
  m.integrator = s.integrator;
  m.tolerance = s.tolerance;
  return m;
}

namespace {

// The model, the grid and every event (setpoints reachable, forces in range); the message
// starts with the key path.
Check checkRrrTimeline(const RrrScenario& s) {
  const rrr::Model m = rrrModel(s);
  const Check mc = rrr::checkModel(m);
  if (!mc.ok) return mc;  // "design.…", "dynamics.…", "control.…", "dt …"
  std::int64_t n = 0;
  char dtText[64];
  std::snprintf(dtText, sizeof dtText, "%g", s.dt);
  if (!onStepGrid(s.duration, s.dt, n)) return {false, std::string("duration: must be a multiple of dt = ") + dtText + " s"};
  if (!onStepGrid(s.outputDt, s.dt, n)) return {false, std::string("output_dt: must be a multiple of dt = ") + dtText + " s"};
  if (s.outputDt > s.duration) return {false, "output_dt: must not exceed duration"};
  double last = 0.0;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const RrrEvent& e = s.events[i];
    const std::string path = "events[" + std::to_string(i) + "]";
    if (!onStepGrid(e.t, s.dt, n)) return {false, path + ".t: must be a multiple of dt = " + dtText + " s"};
    if (e.t < last) return {false, path + ".t: events must be in time order"};
    if (e.t > s.duration) return {false, path + ".t: after the end (duration)"};
    last = e.t;
    if (e.hasSetpoint) {
      const rrr::ForwardSolutions fk = rrr::solveForward(s.design, e.setpoint);
      if (fk.count == 0) return {false, path + ".setpoint: cannot be assembled: " + rrr::describe(fk.reach)};
    }
    if (e.hasForce && !(e.force.allFinite() && e.force.cwiseAbs().maxCoeff() <= rrr::kMaxWrench))
      return {false, path + ".force: must be finite numbers with |fx|, |fy| ≤ 1000 N, |mz| ≤ 1000 N·m"};
  }
  if (!(s.wrench.cwiseAbs().maxCoeff() <= rrr::kMaxWrench))
    return {false, "wrench: must be finite numbers with |fx|, |fy| ≤ 1000 N, |mz| ≤ 1000 N·m"};
  if (!(s.omega.allFinite() && s.omega.cwiseAbs().maxCoeff() <= kMaxOmega))
    return {false, "initial.omega: must be finite numbers with |ω| ≤ 1000 rad/s"};
  return {};
}

}  // namespace

Check rrrStartState(const RrrScenario& s, rrr::State& out, std::size_t& nextEvent) {
  const rrr::Model m = rrrModel(s);
  rrr::State st;
  Check c = rrr::initStateFromAngles(m, s.start.q, s.start.x, s.omega, st);
  if (!c.ok) return {false, "initial: " + c.message};
  c = rrr::setWrench(m, st, s.wrench);
  if (!c.ok) return {false, "wrench: " + c.message};
  RrrRun run{st, 0};
  c = applyRrrDueEvents(s, m, run);  // the timeline's one rule for events (timeline.hpp)
  if (!c.ok) return c;
  out = run.state;
  nextEvent = run.nextEvent;
  return {};
}

double characteristicLength(const RrrScenario& s) { return s.L ? *s.L : rrr::platformCircumradius(s.design); }

Check resolveRrrStart(RrrScenario& s) {
  const rrr::DesignCheck c = rrr::checkDesign(s.design);
  if (!c.ok) return {false, "design: " + c.message};
  if (s.L && !(*s.L >= kMinCharacteristicLength && *s.L <= kMaxCharacteristicLength))
    return {false, "characteristic_length: must be a finite number in [0.001, 10] m"};
  if (!s.wrench.allFinite()) return {false, "wrench: must be finite numbers"};
  const Check timeline = checkRrrTimeline(s);
  if (!timeline.ok) return timeline;
  if (s.initial == RrrScenario::Initial::Theta) {
    const rrr::ForwardSolutions fk = rrr::solveForward(s.design, s.theta);
    if (fk.count == 0) return {false, "initial.theta: cannot be assembled: " + rrr::describe(fk.reach)};
    int best = 0;
    if (s.hasGuess) {
      const double rp = rrr::platformCircumradius(s.design);
      double g = 1e300;
      for (int k = 0; k < fk.count; ++k) {
        const rrr::Vec3& x = fk.pose[k].x;
        const double gap = (x.head<2>() - s.poseGuess.head<2>()).norm() + rp * std::fabs(rrr::wrapPi(x.z() - s.poseGuess.z()));
        if (gap < g) { g = gap; best = k; }
      }
    }
    s.start = fk.pose[best];
    return {};
  }
  const rrr::InverseSolutions ik = rrr::solveInverse(s.design, s.pose);
  if (ik.count == 0) return {false, "initial.pose: unreachable: " + rrr::describe(ik.reach)};
  for (int k = 0; k < ik.count; ++k) {
    bool match = true;
    for (int i = 0; i < 3; ++i) match = match && (ik.working[k][i] == s.working[i] || ik.working[k][i] == Sign::Zero);
    if (match) { s.start = ik.pose[k]; return {}; }
  }
  return {false, "initial.working: no such branch at this pose"};
}

namespace {

// "dynamics", "control", "events" and the timeline keys (rrr_scenario.hpp).
void readRrrDynamics(json::Reader& r, const Json& j, RrrScenario& s) {
  if (j.contains("dynamics")) {
    const Json& d = j["dynamics"];
    if (!r.object(d, "dynamics", {"l1_mass", "l2_mass", "platform_mass", "platform_inertia", "friction"})) return;
    rrr::DynamicsParams& p = s.dynamics;
    if (d.contains("l1_mass") && !r.numbers(d["l1_mass"], "dynamics.l1_mass", kMinMass, kMaxMass, "kg", p.l1Mass)) return;
    if (d.contains("l2_mass") && !r.numbers(d["l2_mass"], "dynamics.l2_mass", kMinMass, kMaxMass, "kg", p.l2Mass)) return;
    if (d.contains("platform_mass") &&
        !r.number(d["platform_mass"], "dynamics.platform_mass", kMinMass, kMaxMass, "kg", p.platformMass))
      return;
    if (d.contains("platform_inertia")) {
      double I = 0.0;
      if (!r.positive(d["platform_inertia"], "dynamics.platform_inertia", rrr::kMaxInertia, "kg·m²", I)) return;
      p.platformInertia = I;
    }
    if (d.contains("friction")) {
      const Json& f = d["friction"];
      if (!r.object(f, "dynamics.friction", {"A", "B", "C"})) return;
      if (f.contains("A") && !r.numbers(f["A"], "dynamics.friction.A", 0.0, kMaxFriction, "N·m·s/rad", p.friction.A)) return;
      if (f.contains("B") && !r.numbers(f["B"], "dynamics.friction.B", 0.0, kMaxFriction, "N·m·s/rad", p.friction.B)) return;
      if (f.contains("C") && !r.numbers(f["C"], "dynamics.friction.C", 0.0, kMaxFriction, "N·m·s/rad", p.friction.C)) return;
    }
  }
  if (j.contains("control")) {
    const Json& c = j["control"];
    if (!r.object(c, "control", {"type", "P", "I", "D", "torque_limit"})) return;
    rrr::ControlParams& k = s.control;
    if (c.contains("type") && (!c["type"].is_string() || !parseControlType(c["type"].get<std::string>().c_str(), k.type))) {
      r.fail("control.type", "must be \"none\", \"pid\" or \"computed_torque\"");
      return;
    }
    if (c.contains("P") && !r.numbers(c["P"], "control.P", 0.0, kMaxGain, "", k.P)) return;
    if (c.contains("I") && !r.numbers(c["I"], "control.I", 0.0, kMaxGain, "", k.I)) return;
    if (c.contains("D") && !r.numbers(c["D"], "control.D", 0.0, kMaxGain, "", k.D)) return;
    if (c.contains("torque_limit") &&
        !r.numbers(c["torque_limit"], "control.torque_limit", 0.0, kMaxTorqueLimit, "N·m (0 = unlimited)", k.torqueLimit))
      return;
  }
  if (j.contains("dt") && !r.number(j["dt"], "dt", kMinDt, kMaxDt, "s", s.dt)) return;
  if (j.contains("integrator") &&
      (!j["integrator"].is_string() || !parseIntegrator(j["integrator"].get<std::string>().c_str(), s.integrator))) {
    r.fail("integrator", "must be \"adaptive\" or \"fixed\"");
    return;
  }
  if (j.contains("tolerance") && !r.number(j["tolerance"], "tolerance", kMinTolerance, kMaxTolerance, "", s.tolerance))
    return;
  if (j.contains("duration") && !r.positive(j["duration"], "duration", kMaxDuration, "s", s.duration)) return;
  if (j.contains("output_dt") && !r.positive(j["output_dt"], "output_dt", kMaxDuration, "s", s.outputDt)) return;
  if (j.contains("events")) {
    const Json& ev = j["events"];
    if (!ev.is_array()) { r.fail("events", "must be an array"); return; }
    s.events.clear();
    for (std::size_t i = 0; i < ev.size(); ++i) {
      const std::string path = "events[" + std::to_string(i) + "]";
      const Json& e = ev[i];
      if (!r.object(e, path, {"t", "setpoint", "force"})) return;
      RrrEvent x;
      if (!e.contains("t")) { r.fail(path + ".t", "missing (event time in s)"); return; }
      if (!r.number(e["t"], path + ".t", 0.0, kMaxDuration, "s", x.t)) return;
      if (e.contains("setpoint")) {
        x.hasSetpoint = true;
        if (!r.vec<3>(e["setpoint"], path + ".setpoint", -kMaxRrrAngle, kMaxRrrAngle, "rad", x.setpoint)) return;
      }
      if (e.contains("force")) {
        x.hasForce = true;
        if (!r.vec<3>(e["force"], path + ".force", -rrr::kMaxWrench, rrr::kMaxWrench, "N, N, N·m", x.force)) return;
      }
      if (!x.hasSetpoint && !x.hasForce) { r.fail(path, "needs \"setpoint\" and/or \"force\""); return; }
      s.events.push_back(x);
    }
  }
}

}  // namespace

void readRrrScenario(json::Reader& r, const Json& j, RrrScenario& s) {
  if (!r.object(j, "", {"version", "robot", "design", "initial", "characteristic_length", "wrench", "dynamics",
                        "control", "events", "dt", "integrator", "tolerance", "duration", "output_dt", "lab",
                        "run"}))  // "run": read by scenario.cpp, the one reader of the run snapshot
    return;
  readRrrDynamics(r, j, s);
  if (!r.error.empty()) return;
  if (j.contains("design")) {
    const Json& d = j["design"];
    if (r.object(d, "design", {"base", "platform", "l1", "l2"})) {
      if (d.contains("base")) points(r, d["base"], "design.base", s.design.base);
      if (r.error.empty() && d.contains("platform")) points(r, d["platform"], "design.platform", s.design.platform);
      if (r.error.empty() && d.contains("l1")) r.numbers(d["l1"], "design.l1", kMinLength, kMaxLength, "m", s.design.l1);
      if (r.error.empty() && d.contains("l2")) r.numbers(d["l2"], "design.l2", kMinLength, kMaxLength, "m", s.design.l2);
    }
  }
  if (!r.error.empty()) return;
  const rrr::DesignCheck c = rrr::checkDesign(s.design);
  if (!c.ok) { r.fail("design", c.message); return; }
  if (j.contains("characteristic_length")) {
    double L = 0.0;
    if (!r.number(j["characteristic_length"], "characteristic_length", kMinCharacteristicLength,
                  kMaxCharacteristicLength, "m", L))
      return;
    s.L = L;
  }
  if (j.contains("wrench") && !r.vec<3>(j["wrench"], "wrench", -kMaxRrrWrench, kMaxRrrWrench, "N, N, N·m", s.wrench)) return;
  constexpr double kMaxPosition = 4.0 * rrr::kMaxCoordinate;
  if (j.contains("initial")) {
    const Json& in = j["initial"];
    if (!r.object(in, "initial", {"theta", "pose_guess", "pose", "working", "omega"})) return;
    if (in.contains("omega") && !r.vec<3>(in["omega"], "initial.omega", -kMaxOmega, kMaxOmega, "rad/s", s.omega)) return;
    const bool byTheta = in.contains("theta"), byPose = in.contains("pose");
    if (byTheta == byPose) {
      r.fail("initial", "give either \"theta\" (with an optional \"pose_guess\") or \"pose\" with \"working\"");
      return;
    }
    if (byTheta) {
      s.initial = RrrScenario::Initial::Theta;
      if (in.contains("working")) { r.fail("initial.working", "goes with \"pose\", not with \"theta\""); return; }
      if (!r.vec<3>(in["theta"], "initial.theta", -kMaxRrrAngle, kMaxRrrAngle, "rad", s.theta)) return;
      if (in.contains("pose_guess")) {
        s.hasGuess = true;
        if (!r.vec<3>(in["pose_guess"], "initial.pose_guess", -kMaxPosition, kMaxPosition, "m, m, rad", s.poseGuess)) return;
      }
    } else {
      s.initial = RrrScenario::Initial::Pose;
      if (in.contains("pose_guess")) { r.fail("initial.pose_guess", "goes with \"theta\", not with \"pose\""); return; }
      if (!r.vec<3>(in["pose"], "initial.pose", -kMaxPosition, kMaxPosition, "m, m, rad", s.pose)) return;
      if (!in.contains("working")) { r.fail("initial.working", "missing ([\"+\"|\"-\", \"+\"|\"-\", \"+\"|\"-\"])"); return; }
      const Json& w = in["working"];
      if (!w.is_array() || w.size() != 3) { r.fail("initial.working", "must be an array of 3 signs"); return; }
      for (std::size_t i = 0; i < 3; ++i)
        if (!r.sign(w[i], "initial.working[" + std::to_string(i) + "]", s.working[i])) return;
    }
  }
  const Check start = resolveRrrStart(s);
  if (!start.ok) r.error = start.message;  // starts with its key path
}

void writeRrrScenario(const RrrScenario& s, json::Writer& w) {
  const rrr::Design& d = s.design;
  w.key("design").beginObject();
  w.key("base").points(d.base);
  w.key("platform").points(d.platform);
  w.key("l1").value(d.l1);
  w.key("l2").value(d.l2);
  w.endObject();
  w.key("initial").beginObject();
  if (s.initial == RrrScenario::Initial::Theta) {
    w.key("theta").value(s.theta);
    if (s.hasGuess) w.key("pose_guess").value(s.poseGuess);
  } else {
    w.key("pose").value(s.pose);
    w.key("working").beginArray();
    for (Sign x : s.working) w.value(std::string(1, signChar(x)));
    w.endArray();
  }
  if (!s.omega.isZero()) w.key("omega").value(s.omega);
  w.endObject();
  if (s.L) w.field("characteristic_length", *s.L);
  w.key("wrench").value(s.wrench);
  const rrr::DynamicsParams& p = s.dynamics;
  w.key("dynamics").beginObject();
  w.key("l1_mass").value(p.l1Mass);
  w.key("l2_mass").value(p.l2Mass);
  w.field("platform_mass", p.platformMass);
  w.key("friction").beginObject();
  w.key("A").value(p.friction.A);
  w.key("B").value(p.friction.B);
  w.key("C").value(p.friction.C);
  w.endObject();
  if (p.platformInertia) w.field("platform_inertia", *p.platformInertia);
  w.endObject();
  const rrr::ControlParams& c = s.control;
  w.key("control").beginObject().field("type", controlTypeName(c.type));
  w.key("P").value(c.P);
  w.key("I").value(c.I);
  w.key("D").value(c.D);
  w.key("torque_limit").value(c.torqueLimit);
  w.endObject();
  w.field("dt", s.dt);
  w.field("integrator", integratorName(s.integrator));
  w.field("tolerance", s.tolerance);
  w.key("events").beginArray();
  for (const RrrEvent& e : s.events) {
    w.beginObject().field("t", e.t);
    if (e.hasSetpoint) w.key("setpoint").value(e.setpoint);
    if (e.hasForce) w.key("force").value(e.force);
    w.endObject();
  }
  w.endArray();
  w.field("duration", s.duration);
  w.field("output_dt", s.outputDt);
}

RrrScenarioParse parseRrrScenario(const std::string& text) {
  RrrScenarioParse out;
  const ScenarioParse p = parseScenario(text);
  if (!p.ok) { out.message = p.message; return out; }
  if (p.scenario.robot != Robot::Rrr) { out.message = "robot: must be \"3-RRR\" for this reader"; return out; }
  out.ok = true;
  out.scenario = p.scenario.rrr;
  return out;
}

bool scenarioRobot(const std::string& text, std::string& robot, std::string& message) {
  Json j;
  if (!json::parseStrict(text, kMaxScenarioBytes, j, message)) return false;
  robot = "five-bar";
  if (!j.contains("robot")) return true;
  Robot r = Robot::FiveBar;
  if (!j["robot"].is_string() || !parseRobot(j["robot"].get<std::string>(), r)) {
    message = "robot: must be \"five-bar\" or \"3-RRR\"";
    return false;
  }
  robot = robotName(r);
  return true;
}

}  // namespace fivebar
