// Strict scenario JSON (README.md, "Scenario files") ↔ Scenario, and the timeline player.
// Every key is optional with the paper's defaults; unknown keys, duplicate keys, wrong
// types and out-of-range values are errors naming the key path.
#include "io/scenario.hpp"

#include "io/json_reader.hpp"
#include "io/json_writer.hpp"
#include "io/rrr_scenario_json.hpp"
#include "io/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <sstream>
#include <utility>

namespace fivebar {

namespace {

using json::Json;
using json::Reader;
using json::num;

bool onGrid(double t, double dt, std::int64_t& n) { return onStepGrid(t, dt, n); }

void readDesign(Reader& r, const Json& j, Design& d) {
  if (!r.object(j, "design", {"l1", "l2", "l3", "l4", "l5"})) return;
  double* f[5] = {&d.l1, &d.l2, &d.l3, &d.l4, &d.l5};
  const char* names[5] = {"l1", "l2", "l3", "l4", "l5"};
  for (int i = 0; i < 5; ++i) {
    if (j.contains(names[i]))
      r.number(j[names[i]], std::string("design.") + names[i], kMinLength, kMaxLength, "m", *f[i]);
  }
  if (r.error.empty()) {
    const DesignCheck dc = checkDesign(d);
    if (!dc.ok) r.fail("design", dc.message);
  }
}

void readDynamics(Reader& r, const Json& j, DynamicsParams& p) {
  if (!r.object(j, "dynamics", {"mass", "friction"})) return;
  if (j.contains("mass")) r.numbers(j["mass"], "dynamics.mass", kMinMass, kMaxMass, "kg", p.mass);
  if (j.contains("friction")) {
    const Json& f = j["friction"];
    if (!r.object(f, "dynamics.friction", {"A1", "A2", "B1", "B2", "P"})) return;
    const char* names[5] = {"A1", "A2", "B1", "B2", "P"};
    double* v[5] = {&p.friction.A1, &p.friction.A2, &p.friction.B1, &p.friction.B2, &p.friction.P};
    for (int i = 0; i < 5; ++i)
      if (f.contains(names[i]))
        r.number(f[names[i]], std::string("dynamics.friction.") + names[i], 0.0, kMaxFriction,
                 "N·m·s/rad", *v[i]);
  }
}

void readControl(Reader& r, const Json& j, ControlParams& c) {
  if (!r.object(j, "control", {"type", "P", "I", "D", "torque_limit"})) return;
  if (j.contains("type")) {
    const Json& t = j["type"];
    if (!t.is_string() || !parseControlType(t.get<std::string>().c_str(), c.type)) {
      r.fail("control.type", "must be \"none\", \"pid\" or \"computed_torque\"");
      return;
    }
  }
  if (j.contains("P")) r.numbers(j["P"], "control.P", 0.0, kMaxGain, "", c.P);
  if (j.contains("I")) r.numbers(j["I"], "control.I", 0.0, kMaxGain, "", c.I);
  if (j.contains("D")) r.numbers(j["D"], "control.D", 0.0, kMaxGain, "", c.D);
  if (j.contains("torque_limit"))
    r.numbers(j["torque_limit"], "control.torque_limit", 0.0, kMaxTorqueLimit, "N·m (0 = unlimited)",
              c.torqueLimit);
}

void readInitial(Reader& r, const Json& j, InitialState& s) {
  if (!r.object(j, "initial", {"theta", "assembly", "P", "working", "omega"})) return;
  const bool byTheta = j.contains("theta"), byP = j.contains("P");
  if (byTheta == byP) {
    r.fail("initial", "give either \"theta\" with \"assembly\" or \"P\" with \"working\"");
    return;
  }
  if (byTheta) {
    s.kind = InitialState::Kind::Angles;
    if (!r.vec2(j["theta"], "initial.theta", -kMaxSetpoint, kMaxSetpoint, "rad", s.theta)) return;
    if (!j.contains("assembly")) { r.fail("initial.assembly", "missing (\"+\" or \"-\")"); return; }
  } else {
    s.kind = InitialState::Kind::Point;
    if (!r.vec2(j["P"], "initial.P", -4.0 * kMaxLength, 4.0 * kMaxLength, "m", s.p)) return;
    if (!j.contains("working")) { r.fail("initial.working", "missing ([\"+\"|\"-\", \"+\"|\"-\"])"); return; }
  }
  if (j.contains("assembly")) {
    if (!r.sign(j["assembly"], "initial.assembly", s.assembly)) return;
  }
  if (j.contains("working")) {
    const Json& w = j["working"];
    if (!w.is_array() || w.size() != 2) { r.fail("initial.working", "must be an array of 2 signs"); return; }
    if (!r.sign(w[0], "initial.working[0]", s.working1)) return;
    if (!r.sign(w[1], "initial.working[1]", s.working2)) return;
  }
  if (j.contains("omega")) r.vec2(j["omega"], "initial.omega", -kMaxOmega, kMaxOmega, "rad/s", s.omega);
}

}  // namespace

void completeInitialLabels(Scenario& s) {
  InitialState& in = s.initial;
  Pose pose;
  if (!initialPose(s, pose)) return;  // validation reports it with the core's reason
  const Branch b = branchOf(s.model.design, pose);
  auto settle = [](Sign& label, Sign of) { if (of != Sign::Zero) label = of; };
  if (in.kind == InitialState::Kind::Angles) {
    settle(in.working1, b.working1);
    settle(in.working2, b.working2);
  } else {
    settle(in.assembly, b.assembly);
  }
}

namespace {

void readEvents(Reader& r, const Json& j, std::vector<Event>& out) {
  if (!j.is_array()) { r.fail("events", "must be an array"); return; }
  out.clear();
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string path = "events[" + std::to_string(i) + "]";
    const Json& e = j[i];
    if (!r.object(e, path, {"t", "setpoint", "force"})) return;
    Event ev;
    if (!e.contains("t")) { r.fail(path + ".t", "missing (event time in s)"); return; }
    if (!r.number(e["t"], path + ".t", 0.0, kMaxDuration, "s", ev.t)) return;
    if (e.contains("setpoint")) {
      ev.hasSetpoint = true;
      if (!r.vec2(e["setpoint"], path + ".setpoint", -kMaxSetpoint, kMaxSetpoint, "rad", ev.setpoint)) return;
    }
    if (e.contains("force")) {
      ev.hasForce = true;
      if (!r.vec2(e["force"], path + ".force", -kMaxForce, kMaxForce, "N", ev.force)) return;
    }
    if (!ev.hasSetpoint && !ev.hasForce) { r.fail(path, "needs \"setpoint\" and/or \"force\""); return; }
    if (!out.empty() && ev.t < out.back().t) {
      r.fail(path + ".t", "events must be in time order (" + num(ev.t) + " s < " + num(out.back().t) + " s)");
      return;
    }
    out.push_back(ev);
  }
}

// Bounds of a run snapshot beyond those of the core's checkState (finite, loop closed).
constexpr double kMaxRunAngle = 1e9;     // rad: passive bars may spin for a long time
constexpr double kMaxRunRate = 1e6;      // rad/s
constexpr double kMaxRunIntegral = 1e12; // rad·s

template <int N>
bool readFixed(Reader& r, const Json& j, const std::string& path, double bound, const char* unit,
               Eigen::Matrix<double, N, 1>& out) {
  return r.vec<N>(j, path, -bound, bound, unit, out);
}

// The "run" snapshot of either robot: one format, one reader, one writer. The robot's State
// gives the sizes (q, qd: 4 for the five-bar, 9 for the 3-RRR; integral, setpoint, force, tau:
// 2 or 3); "force" is the five-bar's force at P or the 3-RRR's wrench (f_x, f_y, m_z).
const char* const kRunKeys[] = {"step", "t", "q", "qd", "integral", "setpoint", "force", "tau", "h_next", "next_event"};
Vec2& forceOf(State& s) { return s.force; }
const Vec2& forceOf(const State& s) { return s.force; }
rrr::Vec3& forceOf(rrr::State& s) { return s.wrench; }
const rrr::Vec3& forceOf(const rrr::State& s) { return s.wrench; }

template <class St>
bool readRunSnapshot(Reader& r, const Json& j, double setpointBound, double forceBound, const char* forceUnit, St& st,
                     std::size_t& nextEvent) {
  if (!r.object(j, "run", {"step", "t", "q", "qd", "integral", "setpoint", "force", "tau", "h_next", "next_event"}))
    return false;
  for (const char* k : kRunKeys)
    if (!j.contains(k)) return r.fail(std::string("run.") + k, "missing (a run snapshot is written whole)");
  St out;
  const Json& n = j["step"];
  if (!n.is_number_integer() || n.get<long long>() < 0) return r.fail("run.step", "must be an integer ≥ 0");
  out.step = n.get<std::int64_t>();
  if (!r.number(j["t"], "run.t", 0.0, kMaxDuration, "s", out.t)) return false;
  if (!readFixed(r, j["q"], "run.q", kMaxRunAngle, "rad", out.q)) return false;
  if (!readFixed(r, j["qd"], "run.qd", kMaxRunRate, "rad/s", out.qd)) return false;
  if (!readFixed(r, j["integral"], "run.integral", kMaxRunIntegral, "rad·s", out.integral)) return false;
  if (!readFixed(r, j["setpoint"], "run.setpoint", setpointBound, "rad", out.setpoint)) return false;
  if (!readFixed(r, j["force"], "run.force", forceBound, forceUnit, forceOf(out))) return false;
  if (!readFixed(r, j["tau"], "run.tau", kMaxRunIntegral, "N·m", out.tau)) return false;
  // The adaptive integrator's proposed substep (0 = start from dt), so a continued run
  // takes the very substeps the uninterrupted one takes.
  if (!r.number(j["h_next"], "run.h_next", 0.0, kMaxDt, "s", out.hNext)) return false;
  const Json& e = j["next_event"];
  if (!e.is_number_integer() || e.get<long long>() < 0) return r.fail("run.next_event", "must be an integer ≥ 0");
  nextEvent = e.get<std::size_t>();
  st = out;
  return true;
}

template <class V>
void writeN(json::Writer& w, const V& v) {
  w.beginArray();
  for (int i = 0; i < v.size(); ++i) w.value(static_cast<double>(v[i]));
  w.endArray();
}

template <class St>
void writeRunSnapshot(json::Writer& w, const St& st, std::size_t nextEvent) {
  w.beginObject().field("step", static_cast<long long>(st.step)).field("t", st.t);
  writeN(w.key("q"), st.q);
  writeN(w.key("qd"), st.qd);
  writeN(w.key("integral"), st.integral);
  writeN(w.key("setpoint"), st.setpoint);
  writeN(w.key("force"), forceOf(st));
  writeN(w.key("tau"), st.tau);
  w.field("h_next", st.hNext).field("next_event", nextEvent).endObject();
}

void readRun(Reader& r, const Json& j, std::optional<ScenarioRun>& out) {
  ScenarioRun run;
  if (readRunSnapshot(r, j, kMaxSetpoint, kMaxForce, "N", run.state, run.nextEvent)) out = run;
}

void readRrrRun(Reader& r, const Json& j, std::optional<ScenarioRun>& out) {
  ScenarioRun run;
  if (readRunSnapshot(r, j, kMaxRrrAngle, rrr::kMaxWrench, "N, N, N·m", run.rrr.state, run.rrr.nextEvent)) out = run;
}

// The timeline cursor where the timeline puts it: events[i] is applied iff it is due at or
// before the run's step (eventStep: its step index).
template <class Ev, class StepOf>
void validateCursor(Reader& r, const std::vector<Ev>& events, std::size_t nextEvent, std::int64_t step, double t,
                    StepOf eventStepOf) {
  if (nextEvent > events.size()) {
    r.fail("run.next_event", "must be ≤ the number of events (" + std::to_string(events.size()) + ")");
    return;
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    const bool applied = i < nextEvent, due = eventStepOf(events[i]) <= step;
    if (applied != due) {
      r.fail("run.next_event", "events[" + std::to_string(i) + "] at t = " + num(events[i].t) + " s " +
                                   (applied ? "is after" : "is due at or before") + " the run's t = " + num(t) + " s");
      return;
    }
  }
}

// The 3-RRR's snapshot against its scenario, as validateRun does the five-bar's.
void validateRrrRun(Reader& r, const RrrScenario& s, const RrrRun& run) {
  const rrr::State& st = run.state;
  const std::int64_t last = totalRrrSteps(s);
  if (st.step > last) { r.fail("run.step", "after the end (duration / dt = " + std::to_string(last) + ")"); return; }
  const double t = static_cast<double>(st.step) * s.dt;
  if (std::fabs(st.t - t) > 1e-9 * std::max(1.0, t)) { r.fail("run.t", "must be step · dt = " + num(t) + " s"); return; }
  validateCursor(r, s.events, run.nextEvent, st.step, t, [&](const RrrEvent& e) { return rrrEventStep(s, e); });
  if (!r.error.empty()) return;
  const rrr::Model m = rrrModel(s);
  const Check c = rrr::checkState(m, st);
  if (!c.ok) { r.fail("run", c.message); return; }
  rrr::State probe = st;
  const Check sp = rrr::setSetpoint(m, probe, st.setpoint);
  if (!sp.ok) { r.fail("run.setpoint", sp.message); return; }
  const Check w = rrr::setWrench(m, probe, st.wrench);
  if (!w.ok) r.fail("run.force", w.message);
}

// The snapshot against the rest of the scenario: on the step grid, within the duration,
// the timeline cursor where the timeline puts it, a closed loop, a reachable setpoint.
void validateRun(Reader& r, const Scenario& s) {
  const ScenarioRun& run = *s.run;
  const State& st = run.state;
  const std::int64_t last = totalSteps(s);
  if (st.step > last) { r.fail("run.step", "after the end (duration / dt = " + std::to_string(last) + ")"); return; }
  const double t = static_cast<double>(st.step) * s.model.dt;
  if (std::fabs(st.t - t) > 1e-9 * std::max(1.0, t)) { r.fail("run.t", "must be step · dt = " + num(t) + " s"); return; }
  validateCursor(r, s.events, run.nextEvent, st.step, t, [&](const Event& e) { return eventStep(s, e); });
  if (!r.error.empty()) return;
  const Check c = checkState(s.model, st);
  if (!c.ok) { r.fail("run", c.message); return; }
  State probe = st;
  const Check sp = setSetpoint(s.model, probe, st.setpoint);
  if (!sp.ok) { r.fail("run.setpoint", sp.message); return; }
}

// Cross-field checks: grid alignment, initial state, every event against the model.
void validate(Reader& r, const Scenario& s) {
  const Model& m = s.model;
  const double dt = m.dt;
  std::int64_t n = 0;
  if (!onGrid(s.duration, dt, n)) { r.fail("duration", "must be a multiple of dt = " + num(dt) + " s"); return; }
  if (!onGrid(s.outputDt, dt, n)) { r.fail("output_dt", "must be a multiple of dt = " + num(dt) + " s"); return; }
  if (s.outputDt > s.duration) { r.fail("output_dt", "must not exceed duration"); return; }
  const Check mc = checkModel(m);
  if (!mc.ok) { r.error = mc.message; return; }  // starts with its key path
  Scenario initialOnly = s;  // the initial state alone (events are checked one by one below)
  initialOnly.events.clear();
  initialOnly.run.reset();
  ScenarioRun run;
  const Check sc = startFromInitial(initialOnly, run);
  if (!sc.ok) { r.error = "initial." + sc.message; return; }
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const Event& e = s.events[i];
    const std::string path = "events[" + std::to_string(i) + "]";
    if (e.t > s.duration) { r.fail(path + ".t", "after the end (duration = " + num(s.duration) + " s)"); return; }
    if (!onGrid(e.t, dt, n)) { r.fail(path + ".t", "must be a multiple of dt = " + num(dt) + " s"); return; }
    if (e.hasSetpoint) {
      const Check c = setSetpoint(m, run.state, e.setpoint);
      if (!c.ok) { r.error = path + "." + c.message; return; }
    }
    if (e.hasForce) {
      const Check c = setForce(m, run.state, e.force);
      if (!c.ok) { r.error = path + "." + c.message; return; }
    }
  }
  if (s.run) validateRun(r, s);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameV(const Vec2& a, const Vec2& b) { return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()); }


// The "lab" object (its text kept as read, or as the UI wrote it), laid out like the rest.
// Text that is not a JSON object (only code can set it) is left out: the UI's part is lost,
// never the file.
void writeLab(json::Writer& w, const std::string& lab) {
  Json j;
  if (!json::parse(lab, json::kMaxJsonDepth, j).ok() || !j.is_object()) return;
  json::write(w.key("lab"), j);
}
std::string signText(Sign s) { return std::string(1, signChar(s)); }  // ASCII in files

}  // namespace

bool initialPose(const Scenario& s, Pose& out) {
  const Design& d = s.model.design;
  const InitialState& in = s.initial;
  if (in.kind == InitialState::Kind::Angles) {
    const ForwardSolutions fk = solveForward(d, in.theta);
    for (int k = 0; k < fk.count; ++k)
      if (fk.count == 1 || fk.assembly[k] == in.assembly) { out = fk.pose[k]; return true; }
  } else {
    const InverseSolutions ik = solveInverse(d, in.p);
    for (int k = 0; k < ik.count; ++k)
      if (ik.working1[k] == in.working1 && ik.working2[k] == in.working2) { out = ik.pose[k]; return true; }
  }
  return false;
}

bool operator==(const ScenarioRun& a, const ScenarioRun& b) {
  return a.state == b.state && a.nextEvent == b.nextEvent && a.rrr == b.rrr;
}

const char* robotName(Robot r) { return r == Robot::Rrr ? "3-RRR" : "five-bar"; }

bool parseRobot(const std::string& text, Robot& out) {
  if (text == "five-bar") { out = Robot::FiveBar; return true; }
  if (text == "3-RRR") { out = Robot::Rrr; return true; }
  return false;
}

Check validateScenario(const Scenario& s) {
  if (s.robot == Robot::Rrr) {
    RrrScenario copy = s.rrr;
    const Check c = resolveRrrStart(copy);
    if (!c.ok || !s.run) return c;
    Reader r;
    validateRrrRun(r, copy, s.run->rrr);
    return r.error.empty() ? Check{} : Check{false, r.error};
  }
  Reader r;
  validate(r, s);
  return r.error.empty() ? Check{} : Check{false, r.error};
}

bool operator==(const Scenario& a, const Scenario& b) {
  const Model &ma = a.model, &mb = b.model;
  const bool model = ma.design == mb.design && ma.dynamics.mass == mb.dynamics.mass &&
                     ma.dynamics.friction.A1 == mb.dynamics.friction.A1 &&
                     ma.dynamics.friction.A2 == mb.dynamics.friction.A2 &&
                     ma.dynamics.friction.B1 == mb.dynamics.friction.B1 &&
                     ma.dynamics.friction.B2 == mb.dynamics.friction.B2 &&
                     ma.dynamics.friction.P == mb.dynamics.friction.P &&
                     ma.control == mb.control && sameBits(ma.dt, mb.dt) &&
                     ma.integrator == mb.integrator && sameBits(ma.tolerance, mb.tolerance);
  const InitialState &ia = a.initial, &ib = b.initial;
  bool initial = ia.kind == ib.kind && sameV(ia.omega, ib.omega) && ia.assembly == ib.assembly &&
                 ia.working1 == ib.working1 && ia.working2 == ib.working2;
  if (ia.kind == InitialState::Kind::Angles)
    initial = initial && sameV(ia.theta, ib.theta);
  else
    initial = initial && sameV(ia.p, ib.p);
  if (a.events.size() != b.events.size()) return false;
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    const Event &x = a.events[i], &y = b.events[i];
    if (!sameBits(x.t, y.t) || x.hasSetpoint != y.hasSetpoint || x.hasForce != y.hasForce ||
        (x.hasSetpoint && !sameV(x.setpoint, y.setpoint)) || (x.hasForce && !sameV(x.force, y.force)))
      return false;
  }
  return model && initial && sameBits(a.duration, b.duration) && sameBits(a.outputDt, b.outputDt) &&
         a.lab == b.lab && a.run == b.run && a.robot == b.robot && a.rrr == b.rrr;
}

ScenarioParse parseScenario(const std::string& text) {
  ScenarioParse out;
  Json j;
  if (!json::parseStrict(text, kMaxScenarioBytes, j, out.message)) return out;
  Reader r;
  Scenario s;
  long long version = 1;
  if (j.contains("version")) {
    const Json& v = j["version"];
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kScenarioVersion)
      r.fail("version", "must be 1 or " + std::to_string(kScenarioVersion));
    else version = v.get<long long>();
  }
  if (j.contains("robot") && (!j["robot"].is_string() || !parseRobot(j["robot"].get<std::string>(), s.robot)))
    r.fail("robot", "must be \"five-bar\" or \"3-RRR\"");
  if (r.error.empty() && s.robot == Robot::Rrr) {
    // The 3-RRR's keys (rrr_scenario.hpp), then its run snapshot in the one "run" format.
    readRrrScenario(r, j, s.rrr);
    if (r.error.empty() && j.contains("lab")) {
      if (!j["lab"].is_object()) r.fail("lab", "must be an object");
      else s.lab = j["lab"].dump();
    }
    if (r.error.empty() && j.contains("run")) {
      if (version < 2) r.fail("run", "needs \"version\": 2 (version 1 files have no run snapshot)");
      else readRrrRun(r, j["run"], s.run);
      if (r.error.empty()) validateRrrRun(r, s.rrr, s.run->rrr);
      // The core keeps t = step · dt exactly; a hand-written t within round-off takes that value.
      if (r.error.empty()) s.run->rrr.state.t = static_cast<double>(s.run->rrr.state.step) * s.rrr.dt;
    }
    if (!r.error.empty()) { out.message = r.error; return out; }
    out.ok = true;
    out.scenario = std::move(s);
    return out;
  }
  if (!r.object(j, "", {"version", "robot", "design", "dynamics", "control", "initial", "events",
                        "duration", "output_dt", "dt", "integrator", "tolerance", "lab", "run"})) {
    out.message = r.error;
    return out;
  }
  if (j.contains("run")) {
    if (version < 2) r.fail("run", "needs \"version\": 2 (version 1 files have no run snapshot)");
    else readRun(r, j["run"], s.run);
  }
  if (j.contains("design")) readDesign(r, j["design"], s.model.design);
  if (j.contains("dynamics")) readDynamics(r, j["dynamics"], s.model.dynamics);
  if (j.contains("control")) readControl(r, j["control"], s.model.control);
  if (j.contains("dt")) r.number(j["dt"], "dt", kMinDt, kMaxDt, "s", s.model.dt);
  if (j.contains("integrator")) {
    const Json& t = j["integrator"];
    if (!t.is_string() || !parseIntegrator(t.get<std::string>().c_str(), s.model.integrator))
      r.fail("integrator", "must be \"adaptive\" or \"fixed\"");
  }
  if (j.contains("tolerance"))
    r.number(j["tolerance"], "tolerance", kMinTolerance, kMaxTolerance, "", s.model.tolerance);
  if (j.contains("initial")) readInitial(r, j["initial"], s.initial);
  if (j.contains("events")) readEvents(r, j["events"], s.events);
  if (j.contains("duration")) r.positive(j["duration"], "duration", kMaxDuration, "s", s.duration);
  if (j.contains("output_dt")) r.positive(j["output_dt"], "output_dt", kMaxDuration, "s", s.outputDt);
  if (j.contains("lab")) {
    if (!j["lab"].is_object()) r.fail("lab", "must be an object");
    else s.lab = j["lab"].dump();
  }
  if (r.error.empty()) completeInitialLabels(s);
  if (r.error.empty()) validate(r, s);
  // The core keeps t = step · dt exactly; a hand-written t within round-off takes that value.
  if (r.error.empty() && s.run) s.run->state.t = static_cast<double>(s.run->state.step) * s.model.dt;
  if (!r.error.empty()) {
    out.message = r.error;
    return out;
  }
  // What is accepted must load back once saved: serialiseScenario writes every key and
  // numbers as doubles ("0" becomes "0.0"), so a file just under the limit can save over it.
  const std::size_t saved = serialiseScenario(s).size();
  if (saved > kMaxScenarioBytes) {
    out.message = "scenario too large: saved it would take " + std::to_string(saved) + " bytes > " +
                  std::to_string(kMaxScenarioBytes) + " bytes (1 MiB)";
    return out;
  }
  out.ok = true;
  out.scenario = std::move(s);
  return out;
}

ScenarioParse loadScenarioFile(const std::string& path) {
  ScenarioParse out;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.message = path + ": cannot open the file";
    return out;
  }
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes) {
      out.message = path + ": scenario too large (> " + std::to_string(kMaxScenarioBytes) +
                    " bytes, 1 MiB)";
      return out;
    }
  }
  out = parseScenario(text);
  if (!out.ok) out.message = path + ": " + out.message;
  return out;
}

namespace {

// The whole file into w: "version", then one robot's keys, "lab", "run".
void writeScenario(json::Writer& w, const Scenario& s) {
  const Model& m = s.model;
  w.beginObject().field("version", kScenarioVersion);
  if (s.robot == Robot::Rrr) {  // a file holds one robot: the 3-RRR's keys only
    w.field("robot", robotName(s.robot));
    writeRrrScenario(s.rrr, w);
    if (!s.lab.empty()) writeLab(w, s.lab);
    if (s.run) writeRunSnapshot(w.key("run"), s.run->rrr.state, s.run->rrr.nextEvent);
    w.endObject();
    return;
  }
  w.key("design").beginObject().field("l1", m.design.l1).field("l2", m.design.l2).field("l3", m.design.l3)
      .field("l4", m.design.l4).field("l5", m.design.l5).endObject();
  const Friction& f = m.dynamics.friction;
  w.key("dynamics").beginObject();
  w.key("mass").value(m.dynamics.mass);
  w.key("friction").beginObject().field("A1", f.A1).field("A2", f.A2).field("B1", f.B1).field("B2", f.B2)
      .field("P", f.P).endObject().endObject();
  w.key("control").beginObject().field("type", controlTypeName(m.control.type));
  w.key("P").value(m.control.P);
  w.key("I").value(m.control.I);
  w.key("D").value(m.control.D);
  w.key("torque_limit").value(m.control.torqueLimit);
  w.endObject();
  w.field("dt", m.dt);
  w.field("integrator", integratorName(m.integrator));
  w.field("tolerance", m.tolerance);
  auto working = [&s](json::Writer& out) {
    out.beginArray().value(signText(s.initial.working1)).value(signText(s.initial.working2)).endArray();
  };
  w.key("initial").beginObject();
  if (s.initial.kind == InitialState::Kind::Angles) {
    w.key("theta").value(s.initial.theta);
    w.field("assembly", signText(s.initial.assembly));
    working(w.key("working"));
  } else {
    w.key("P").value(s.initial.p);
    working(w.key("working"));
    w.field("assembly", signText(s.initial.assembly));
  }
  w.key("omega").value(s.initial.omega);
  w.endObject();
  w.key("events").beginArray();
  for (const Event& e : s.events) {
    w.beginObject().field("t", e.t);
    if (e.hasSetpoint) w.key("setpoint").value(e.setpoint);
    if (e.hasForce) w.key("force").value(e.force);
    w.endObject();
  }
  w.endArray();
  w.field("duration", s.duration);
  w.field("output_dt", s.outputDt);
  if (!s.lab.empty()) writeLab(w, s.lab);
  if (s.run) writeRunSnapshot(w.key("run"), s.run->state, s.run->nextEvent);
  w.endObject();
}

std::string scenarioText(const Scenario& s, int indent) {
  json::Writer w(indent);
  writeScenario(w, s);
  return w.take();
}

}  // namespace

std::string serialiseScenario(const Scenario& s) {
  // Indented for people; compact when indenting would push an accepted scenario (e.g. one
  // with tens of thousands of events) past kMaxScenarioBytes, so that it still loads back.
  std::string text = scenarioText(s, 2) + "\n";
  if (text.size() > kMaxScenarioBytes) text = scenarioText(s, -1) + "\n";
  return text;
}

std::string serialiseScenarioCompact(const Scenario& s) { return scenarioText(s, -1); }

}  // namespace fivebar
