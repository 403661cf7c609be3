// The strict 3-RRR scenario reader (rrr_scenario.hpp), with the same JSON limits and the
// same style of messages as scenario.cpp.
#include "io/rrr_scenario.hpp"

#include "io/scenario.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <vector>

namespace fivebar {

namespace {

using Json = nlohmann::ordered_json;

constexpr int kMaxJsonDepth = 64;
constexpr double kMaxAngle = 1e3;  // rad, |θ|, |φ| in a file

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Parses with the limits of scenario.cpp: size, depth, duplicate keys.
bool parseStrict(const std::string& text, Json& j, std::string& message) {
  if (text.size() > kMaxScenarioBytes) {
    message = "scenario too large: " + std::to_string(text.size()) + " bytes > " +
              std::to_string(kMaxScenarioBytes) + " bytes (1 MiB)";
    return false;
  }
  std::vector<std::vector<std::string>> keys;
  std::string duplicate;
  bool tooDeep = false;
  const Json::parser_callback_t cb = [&](int depth, Json::parse_event_t ev, Json& parsed) {
    if (depth > kMaxJsonDepth) tooDeep = true;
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
  try {
    j = Json::parse(text, cb, true, false);
  } catch (const Json::exception& e) {
    message = std::string("not valid JSON: ") + e.what();
    return false;
  }
  if (tooDeep) { message = "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels"; return false; }
  if (!duplicate.empty()) { message = "duplicate key \"" + duplicate + "\""; return false; }
  if (!j.is_object()) { message = "(top level): must be an object"; return false; }
  return true;
}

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
        return fail(path.empty() ? it.key() : path + "." + it.key(), "unknown key (allowed here: " + list + ")");
      }
    }
    return true;
  }
  bool number(const Json& j, const std::string& path, double lo, double hi, const char* unit, double& out) {
    if (!j.is_number()) return fail(path, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      return fail(path, "must be a finite number in [" + num(lo) + ", " + num(hi) + "] " + unit + ", got " + num(v));
    out = v;
    return true;
  }
  template <int N>
  bool vec(const Json& j, const std::string& path, double lo, double hi, const char* unit, Eigen::Matrix<double, N, 1>& out) {
    if (!j.is_array() || j.size() != static_cast<size_t>(N))
      return fail(path, "must be an array of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i)
      if (!number(j[static_cast<size_t>(i)], path + "[" + std::to_string(i) + "]", lo, hi, unit, v(i))) return false;
    out = v;
    return true;
  }
  bool points(const Json& j, const std::string& path, std::array<Vec2, 3>& out) {
    if (!j.is_array() || j.size() != 3) return fail(path, "must be an array of 3 points [x, y]");
    for (size_t i = 0; i < 3; ++i)
      if (!vec<2>(j[i], path + "[" + std::to_string(i) + "]", -rrr::kMaxCoordinate, rrr::kMaxCoordinate, "m", out[i]))
        return false;
    return true;
  }
  bool lengths(const Json& j, const std::string& path, std::array<double, 3>& out) {
    rrr::Vec3 v;
    if (!vec<3>(j, path, kMinLength, kMaxLength, "m", v)) return false;
    out = {v(0), v(1), v(2)};
    return true;
  }
};

}  // namespace

bool scenarioRobot(const std::string& text, std::string& robot, std::string& message) {
  Json j;
  if (!parseStrict(text, j, message)) return false;
  robot = "five-bar";
  if (!j.contains("robot")) return true;
  const Json& r = j["robot"];
  if (!r.is_string() || (r.get<std::string>() != "five-bar" && r.get<std::string>() != "3-RRR")) {
    message = "robot: must be \"five-bar\" or \"3-RRR\"";
    return false;
  }
  robot = r.get<std::string>();
  return true;
}

RrrScenarioParse parseRrrScenario(const std::string& text) {
  RrrScenarioParse out;
  Json j;
  if (!parseStrict(text, j, out.message)) return out;
  Reader r;
  RrrScenario s;
  r.object(j, "", {"version", "robot", "design", "initial", "lab"});
  if (j.contains("version") && (!j["version"].is_number_integer() || j["version"].get<long long>() < 1 ||
                                 j["version"].get<long long>() > kScenarioVersion))
    r.fail("version", "must be 1 or " + std::to_string(kScenarioVersion));
  if (!j.contains("robot") || !j["robot"].is_string() || j["robot"].get<std::string>() != "3-RRR")
    r.fail("robot", "must be \"3-RRR\" for this reader");
  if (j.contains("lab") && !j["lab"].is_object()) r.fail("lab", "must be an object");
  if (r.error.empty() && j.contains("design")) {
    const Json& d = j["design"];
    if (r.object(d, "design", {"base", "platform", "l1", "l2"})) {
      if (d.contains("base")) r.points(d["base"], "design.base", s.design.base);
      if (r.error.empty() && d.contains("platform")) r.points(d["platform"], "design.platform", s.design.platform);
      if (r.error.empty() && d.contains("l1")) r.lengths(d["l1"], "design.l1", s.design.l1);
      if (r.error.empty() && d.contains("l2")) r.lengths(d["l2"], "design.l2", s.design.l2);
    }
  }
  if (r.error.empty()) {
    const rrr::DesignCheck c = rrr::checkDesign(s.design);
    if (!c.ok) r.fail("design", c.message);
  }
  if (r.error.empty() && j.contains("initial")) {
    const Json& in = j["initial"];
    if (r.object(in, "initial", {"theta", "pose_guess", "pose", "working"})) {
      const bool byTheta = in.contains("theta"), byPose = in.contains("pose");
      if (byTheta == byPose) {
        r.fail("initial", "give either \"theta\" (with an optional \"pose_guess\") or \"pose\" with \"working\"");
      } else if (byTheta) {
        s.initial = RrrScenario::Initial::Theta;
        if (in.contains("working")) r.fail("initial.working", "goes with \"pose\", not with \"theta\"");
        else if (r.vec<3>(in["theta"], "initial.theta", -kMaxAngle, kMaxAngle, "rad", s.theta) && in.contains("pose_guess")) {
          s.hasGuess = true;
          r.vec<3>(in["pose_guess"], "initial.pose_guess", -4.0 * rrr::kMaxCoordinate, 4.0 * rrr::kMaxCoordinate, "m, m, rad", s.poseGuess);
        }
      } else {
        s.initial = RrrScenario::Initial::Pose;
        if (in.contains("pose_guess")) r.fail("initial.pose_guess", "goes with \"theta\", not with \"pose\"");
        else if (r.vec<3>(in["pose"], "initial.pose", -4.0 * rrr::kMaxCoordinate, 4.0 * rrr::kMaxCoordinate, "m, m, rad", s.pose)) {
          if (!in.contains("working")) {
            r.fail("initial.working", "missing ([\"+\"|\"-\", \"+\"|\"-\", \"+\"|\"-\"])");
          } else {
            const Json& w = in["working"];
            if (!w.is_array() || w.size() != 3) r.fail("initial.working", "must be an array of 3 signs");
            for (size_t i = 0; i < 3 && r.error.empty(); ++i)
              if (!w[i].is_string() || !parseSign(w[i].get<std::string>().c_str(), s.working[i]))
                r.fail("initial.working[" + std::to_string(i) + "]", "must be \"+\" or \"-\"");
          }
        }
      }
    }
  }
  // Resolve the initial configuration.
  if (r.error.empty()) {
    if (s.initial == RrrScenario::Initial::Theta) {
      const rrr::ForwardSolutions fk = rrr::solveForward(s.design, s.theta);
      if (fk.count == 0) {
        r.fail("initial.theta", "cannot be assembled: " + rrr::describe(fk.reach));
      } else {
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
      }
    } else {
      const rrr::InverseSolutions ik = rrr::solveInverse(s.design, s.pose);
      if (ik.count == 0) {
        r.fail("initial.pose", "unreachable: " + rrr::describe(ik.reach));
      } else {
        bool found = false;
        for (int k = 0; k < ik.count && !found; ++k) {
          bool match = true;
          for (int i = 0; i < 3; ++i) match = match && (ik.working[k][i] == s.working[i] || ik.working[k][i] == Sign::Zero);
          if (match) { s.start = ik.pose[k]; found = true; }
        }
        if (!found) r.fail("initial.working", "no such branch at this pose");
      }
    }
  }
  if (!r.error.empty()) {
    out.message = r.error;
    return out;
  }
  out.ok = true;
  out.scenario = s;
  return out;
}

}  // namespace fivebar
