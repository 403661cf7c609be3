// The 3-RRR keys of a scenario file (rrr_scenario.hpp): reading with the shared strict
// reader (json_reader.hpp), writing, equality and the resolved initial configuration.
#include "io/rrr_scenario.hpp"

#include "io/rrr_scenario_json.hpp"
#include "io/scenario.hpp"

#include <cmath>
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

Json pointsJson(const std::array<Vec2, 3>& p) {
  Json a = Json::array();
  for (const Vec2& v : p) a.push_back(Json::array({v.x(), v.y()}));
  return a;
}
Json arr3(const rrr::Vec3& v) { return Json::array({v(0), v(1), v(2)}); }
Json arr3(const std::array<double, 3>& v) { return Json::array({v[0], v[1], v[2]}); }

}  // namespace

bool operator==(const RrrScenario& a, const RrrScenario& b) {
  bool same = a.design == b.design && a.initial == b.initial && a.L.has_value() == b.L.has_value() &&
              sameV(a.wrench, b.wrench);
  if (same && a.L) same = sameBits(*a.L, *b.L);
  if (a.initial == RrrScenario::Initial::Theta)
    return same && sameV(a.theta, b.theta) && a.hasGuess == b.hasGuess && (!a.hasGuess || sameV(a.poseGuess, b.poseGuess));
  return same && sameV(a.pose, b.pose) && a.working == b.working;
}

double characteristicLength(const RrrScenario& s) { return s.L ? *s.L : rrr::platformCircumradius(s.design); }

Check resolveRrrStart(RrrScenario& s) {
  const rrr::DesignCheck c = rrr::checkDesign(s.design);
  if (!c.ok) return {false, "design: " + c.message};
  if (s.L && !(*s.L >= kMinCharacteristicLength && *s.L <= kMaxCharacteristicLength))
    return {false, "characteristic_length: must be a finite number in [0.001, 10] m"};
  if (!s.wrench.allFinite()) return {false, "wrench: must be finite numbers"};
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

void readRrrScenario(json::Reader& r, const Json& j, RrrScenario& s) {
  if (!r.object(j, "", {"version", "robot", "design", "initial", "characteristic_length", "wrench", "lab"})) return;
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
    if (!r.object(in, "initial", {"theta", "pose_guess", "pose", "working"})) return;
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

void writeRrrScenario(const RrrScenario& s, Json& j) {
  const rrr::Design& d = s.design;
  j["design"] = {{"base", pointsJson(d.base)}, {"platform", pointsJson(d.platform)}, {"l1", arr3(d.l1)}, {"l2", arr3(d.l2)}};
  if (s.initial == RrrScenario::Initial::Theta) {
    j["initial"] = {{"theta", arr3(s.theta)}};
    if (s.hasGuess) j["initial"]["pose_guess"] = arr3(s.poseGuess);
  } else {
    Json w = Json::array();
    for (Sign x : s.working) w.push_back(std::string(1, signChar(x)));
    j["initial"] = {{"pose", arr3(s.pose)}, {"working", w}};
  }
  if (s.L) j["characteristic_length"] = *s.L;
  j["wrench"] = arr3(s.wrench);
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
