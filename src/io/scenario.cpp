// Strict scenario JSON (README.md, "Scenario files") ↔ Scenario, and the timeline player.
// Every key is optional with the paper's defaults; unknown keys, duplicate keys, wrong
// types and out-of-range values are errors naming the key path.
#include "io/scenario.hpp"

#include <nlohmann/json.hpp>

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

using Json = nlohmann::ordered_json;

constexpr int kMaxJsonDepth = 64;  // arrays/objects inside each other (also inside "lab")

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Collects the first error; every reader returns false once an error is set.
class Reader {
 public:
  std::string error;

  bool fail(const std::string& path, const std::string& why) {
    if (error.empty()) error = path + ": " + why;
    return false;
  }

  bool object(const Json& j, const std::string& path, std::initializer_list<const char*> keys) {
    if (!j.is_object()) return fail(path.empty() ? "(top level)" : path, "must be an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool known = false;
      for (const char* k : keys) known = known || it.key() == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
        return fail(join(path, it.key()), "unknown key (allowed here: " + list + ")");
      }
    }
    return true;
  }

  // A number in [lo, hi]; `unit` for the message.
  bool number(const Json& j, const std::string& path, double lo, double hi, const char* unit,
              double& out) {
    if (!j.is_number()) return fail(path, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      return fail(path, "must be a finite number in [" + num(lo) + ", " + num(hi) + "]" +
                            (unit[0] ? std::string(" ") + unit : std::string()) + ", got " + num(v));
    out = v;
    return true;
  }

  // A number > lo (exclusive) and ≤ hi.
  bool positive(const Json& j, const std::string& path, double hi, const char* unit, double& out) {
    if (!j.is_number()) return fail(path, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v <= 0.0 || v > hi)
      return fail(path, "must be a finite number > 0 and ≤ " + num(hi) + " " + unit + ", got " +
                            num(v));
    out = v;
    return true;
  }

  template <std::size_t N>
  bool numbers(const Json& j, const std::string& path, double lo, double hi, const char* unit,
               std::array<double, N>& out) {
    if (!j.is_array() || j.size() != N)
      return fail(path, "must be an array of " + std::to_string(N) + " numbers");
    std::array<double, N> v{};
    for (std::size_t i = 0; i < N; ++i)
      if (!number(j[i], path + "[" + std::to_string(i) + "]", lo, hi, unit, v[i])) return false;
    out = v;
    return true;
  }

  bool vec2(const Json& j, const std::string& path, double lo, double hi, const char* unit,
            Vec2& out) {
    std::array<double, 2> a{};
    if (!numbers(j, path, lo, hi, unit, a)) return false;
    out = Vec2(a[0], a[1]);
    return true;
  }

  bool sign(const Json& j, const std::string& path, Sign& out) {
    if (!j.is_string() || !parseSign(j.get<std::string>().c_str(), out))
      return fail(path, "must be \"+\" or \"-\"");
    return true;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
};

bool onGrid(double t, double dt, std::int64_t& n) {
  const double r = std::round(t / dt);
  n = static_cast<std::int64_t>(r);
  return std::fabs(r * dt - t) <= 1e-9 * std::max(1.0, std::fabs(t));
}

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
    if (j.contains("working")) { r.fail("initial.working", "goes with \"P\", not with \"theta\""); return; }
    if (!r.vec2(j["theta"], "initial.theta", -kMaxSetpoint, kMaxSetpoint, "rad", s.theta)) return;
    if (!j.contains("assembly")) { r.fail("initial.assembly", "missing (\"+\" or \"-\")"); return; }
    if (!r.sign(j["assembly"], "initial.assembly", s.assembly)) return;
  } else {
    s.kind = InitialState::Kind::Point;
    if (j.contains("assembly")) { r.fail("initial.assembly", "goes with \"theta\", not with \"P\""); return; }
    if (!r.vec2(j["P"], "initial.P", -4.0 * kMaxLength, 4.0 * kMaxLength, "m", s.p)) return;
    if (!j.contains("working")) { r.fail("initial.working", "missing ([\"+\"|\"-\", \"+\"|\"-\"])"); return; }
    const Json& w = j["working"];
    if (!w.is_array() || w.size() != 2) { r.fail("initial.working", "must be an array of 2 signs"); return; }
    if (!r.sign(w[0], "initial.working[0]", s.working1)) return;
    if (!r.sign(w[1], "initial.working[1]", s.working2)) return;
  }
  if (j.contains("omega")) r.vec2(j["omega"], "initial.omega", -kMaxOmega, kMaxOmega, "rad/s", s.omega);
}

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
  ScenarioRun run;
  const Check sc = startScenario(s, run);
  if (!sc.ok) { r.error = "initial." + sc.message; return; }
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const Event& e = s.events[i];
    const std::string path = "events[" + std::to_string(i) + "]";
    if (e.t > s.duration) { r.fail(path + ".t", "after the end (duration = " + num(s.duration) + " s)"); return; }
    if (!onGrid(e.t, dt, n)) { r.fail(path + ".t", "must be a multiple of dt = " + num(dt) + " s"); return; }
    if (e.hasSetpoint) {
      const Check c = setSetpoint(run.model, run.state, e.setpoint);
      if (!c.ok) { r.error = path + "." + c.message; return; }
    }
    if (e.hasForce) {
      const Check c = setForce(run.model, run.state, e.force);
      if (!c.ok) { r.error = path + "." + c.message; return; }
    }
  }
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameV(const Vec2& a, const Vec2& b) { return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()); }

Json arr(const Vec2& v) { return Json::array({v.x(), v.y()}); }
template <std::size_t N>
Json arr(const std::array<double, N>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(x);
  return a;
}
std::string signText(Sign s) { return std::string(1, signChar(s)); }

}  // namespace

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
  bool initial = ia.kind == ib.kind && sameV(ia.omega, ib.omega);
  if (ia.kind == InitialState::Kind::Angles)
    initial = initial && sameV(ia.theta, ib.theta) && ia.assembly == ib.assembly;
  else
    initial = initial && sameV(ia.p, ib.p) && ia.working1 == ib.working1 && ia.working2 == ib.working2;
  if (a.events.size() != b.events.size()) return false;
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    const Event &x = a.events[i], &y = b.events[i];
    if (!sameBits(x.t, y.t) || x.hasSetpoint != y.hasSetpoint || x.hasForce != y.hasForce ||
        (x.hasSetpoint && !sameV(x.setpoint, y.setpoint)) || (x.hasForce && !sameV(x.force, y.force)))
      return false;
  }
  return model && initial && sameBits(a.duration, b.duration) && sameBits(a.outputDt, b.outputDt) &&
         a.lab == b.lab;
}

ScenarioParse parseScenario(const std::string& text) {
  ScenarioParse out;
  if (text.size() > kMaxScenarioBytes) {
    out.message = "scenario too large: " + std::to_string(text.size()) + " bytes > " +
                  std::to_string(kMaxScenarioBytes) + " bytes (1 MiB)";
    return out;
  }
  // Duplicate keys would silently overwrite each other: reject them.
  std::vector<std::vector<std::string>> keys;
  std::string duplicate;
  bool tooDeep = false;
  const Json::parser_callback_t cb = [&](int depth, Json::parse_event_t ev, Json& parsed) {
    if (depth > kMaxJsonDepth) tooDeep = true;  // keeps dump()/destruction recursion bounded
    if (ev == Json::parse_event_t::object_start) {
      keys.emplace_back();
    } else if (ev == Json::parse_event_t::object_end) {
      if (!keys.empty()) keys.pop_back();
    } else if (ev == Json::parse_event_t::key && !keys.empty()) {
      const std::string k = parsed.get<std::string>();
      auto& level = keys.back();
      if (std::find(level.begin(), level.end(), k) != level.end()) {
        if (duplicate.empty()) duplicate = k;
      } else {
        level.push_back(k);
      }
    }
    return true;
  };
  Json j;
  try {
    j = Json::parse(text, cb, true, false);
  } catch (const Json::exception& e) {
    out.message = std::string("not valid JSON: ") + e.what();
    return out;
  }
  if (tooDeep) {
    out.message = "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels";
    return out;
  }
  if (!duplicate.empty()) {
    out.message = "duplicate key \"" + duplicate + "\"";
    return out;
  }
  Reader r;
  Scenario s;
  if (!r.object(j, "", {"version", "design", "dynamics", "control", "initial", "events",
                                    "duration", "output_dt", "dt", "integrator", "tolerance", "lab"})) {
    out.message = r.error;
    return out;
  }
  if (j.contains("version")) {
    const Json& v = j["version"];
    if (!v.is_number_integer() || v.get<long long>() != kScenarioVersion)
      r.fail("version", "must be " + std::to_string(kScenarioVersion));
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
  if (r.error.empty()) validate(r, s);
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

std::string serialiseScenario(const Scenario& s) {
  const Model& m = s.model;
  Json j;
  j["version"] = kScenarioVersion;
  j["design"] = {{"l1", m.design.l1}, {"l2", m.design.l2}, {"l3", m.design.l3},
                 {"l4", m.design.l4}, {"l5", m.design.l5}};
  const Friction& f = m.dynamics.friction;
  j["dynamics"] = {{"mass", arr(m.dynamics.mass)},
                   {"friction", {{"A1", f.A1}, {"A2", f.A2}, {"B1", f.B1}, {"B2", f.B2}, {"P", f.P}}}};
  j["control"] = {{"type", controlTypeName(m.control.type)}, {"P", arr(m.control.P)},
                  {"I", arr(m.control.I)}, {"D", arr(m.control.D)},
                  {"torque_limit", arr(m.control.torqueLimit)}};
  j["dt"] = m.dt;
  j["integrator"] = integratorName(m.integrator);
  j["tolerance"] = m.tolerance;
  if (s.initial.kind == InitialState::Kind::Angles) {
    j["initial"] = {{"theta", arr(s.initial.theta)}, {"assembly", signText(s.initial.assembly)},
                    {"omega", arr(s.initial.omega)}};
  } else {
    j["initial"] = {{"P", arr(s.initial.p)},
                    {"working", Json::array({signText(s.initial.working1), signText(s.initial.working2)})},
                    {"omega", arr(s.initial.omega)}};
  }
  Json ev = Json::array();
  for (const Event& e : s.events) {
    Json o;
    o["t"] = e.t;
    if (e.hasSetpoint) o["setpoint"] = arr(e.setpoint);
    if (e.hasForce) o["force"] = arr(e.force);
    ev.push_back(o);
  }
  j["events"] = ev;
  j["duration"] = s.duration;
  j["output_dt"] = s.outputDt;
  if (!s.lab.empty()) j["lab"] = Json::parse(s.lab);
  // Indented for people; compact when indenting would push an accepted scenario (e.g. one
  // with tens of thousands of events) past kMaxScenarioBytes, so that it still loads back.
  std::string text = j.dump(2) + "\n";
  if (text.size() > kMaxScenarioBytes) text = j.dump() + "\n";
  return text;
}

std::int64_t eventStep(const Scenario& s, const Event& e) {
  return static_cast<std::int64_t>(std::llround(e.t / s.model.dt));
}

Check startScenario(const Scenario& s, ScenarioRun& run) {
  ScenarioRun r;
  r.model = s.model;
  const InitialState& i = s.initial;
  const Check c = i.kind == InitialState::Kind::Angles
                      ? initStateFromAngles(r.model, i.theta, i.assembly, i.omega, r.state)
                      : initStateFromPoint(r.model, i.p, i.working1, i.working2, i.omega, r.state);
  if (!c.ok) return c;
  r.totalSteps = std::llround(s.duration / s.model.dt);
  r.outputEvery = std::max<std::int64_t>(1, std::llround(s.outputDt / s.model.dt));
  run = r;
  return {};
}

Check applyDueEvents(const Scenario& s, ScenarioRun& run) {
  while (run.nextEvent < s.events.size() &&
         eventStep(s, s.events[run.nextEvent]) <= run.state.step) {
    const Event& e = s.events[run.nextEvent++];
    if (e.hasSetpoint) {
      const Check c = setSetpoint(run.model, run.state, e.setpoint);
      if (!c.ok) return c;
    }
    if (e.hasForce) {
      const Check c = setForce(run.model, run.state, e.force);
      if (!c.ok) return c;
    }
  }
  return {};
}

Check runScenario(const Scenario& s, const SampleFn& onSample) {
  ScenarioRun run;
  Check c = startScenario(s, run);
  if (!c.ok) return c;
  for (std::int64_t n = 0; n <= run.totalSteps; ++n) {
    c = applyDueEvents(s, run);
    if (!c.ok) return c;
    if (n % run.outputEvery == 0) onSample(run.model, run.state);
    if (n == run.totalSteps) break;
    const StepResult sr = step(run.model, run.state);
    if (!sr.ok) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "at t = %.6g s: ", run.state.t);
      return {false, std::string(buf) + sr.reason};
    }
  }
  return {};
}

}  // namespace fivebar
