// The strict 3-RRR scenario reader (io/rrr_scenario.hpp): defaults, the two kinds of initial
// state, pose_guess, robot detection, and messages that start with the key path.
#include "io/permalink.hpp"
#include "io/rrr_scenario.hpp"
#include "io/scenario.hpp"

#include <catch2/catch.hpp>

#include <string>

using fivebar::RrrScenario;
using fivebar::RrrScenarioParse;
using fivebar::parseRrrScenario;
using fivebar::scenarioRobot;
namespace rrr = fivebar::rrr;

namespace {
constexpr double kSameTol = 1e-9;  // |Δx| of the resolved pose, m / rad

std::string messageOf(const std::string& text) {
  const RrrScenarioParse p = parseRrrScenario(text);
  return p.ok ? std::string("(accepted)") : p.message;
}
}  // namespace

TEST_CASE("rrr scenario: defaults / initial pose / initial theta with a guess picks the nearest FK solution") {
  const RrrScenarioParse p = parseRrrScenario(R"({"robot": "3-RRR"})");
  REQUIRE(p.ok);
  CHECK(p.scenario.design == rrr::Design{});
  CHECK(p.scenario.initial == RrrScenario::Initial::Pose);
  CHECK(p.scenario.start.x.norm() == 0.0);
  CHECK(rrr::closureError(p.scenario.design, p.scenario.start) < 1e-12);
  // theta of a known pose; the guess selects that pose among the FK solutions
  const rrr::InverseSolutions ik = rrr::solveInverse(rrr::Design{}, rrr::Vec3(0.01, 0.02, 0.1));
  REQUIRE(ik.count == 8);
  const rrr::Vec3 q = ik.pose[0].q;
  char text[256];
  std::snprintf(text, sizeof text, R"({"robot": "3-RRR", "initial": {"theta": [%.17g, %.17g, %.17g], "pose_guess": [0.0, 0.0, 0.0]}})",
                q(0), q(1), q(2));
  const RrrScenarioParse t = parseRrrScenario(text);
  REQUIRE(t.ok);
  CHECK((t.scenario.start.x - rrr::Vec3(0.01, 0.02, 0.1)).norm() < kSameTol);
  const RrrScenarioParse w = parseRrrScenario(R"({"robot": "3-RRR", "initial": {"pose": [0.01, 0.02, 0.1], "working": ["-", "+", "-"]}})");
  REQUIRE(w.ok);
  CHECK(rrr::workingOf(w.scenario.design, w.scenario.start) == rrr::Working{fivebar::Sign::Minus, fivebar::Sign::Plus, fivebar::Sign::Minus});
}

TEST_CASE("rrr scenario: every bad input names its key path") {
  CHECK(messageOf(R"({"robot": "3-RRR", "design": {"l2": [0.12, 0.12, 20]}})").rfind("design.l2[2]: must be a finite number in [0.001, 10] m", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "design": {"base": [[0, 0], [1, 0], [0, "x"]]}})").rfind("design.base[2][1]: must be a number", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "design": {"legs": 3}})").rfind("design.legs: unknown key", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "design": {"platform": [[0, 0], [0, 0], [0.05, 0]]}})").rfind("design: platform points c1 and c2", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "initial": {"theta": [0, 0, 0], "pose": [0, 0, 0]}})").rfind("initial: give either", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "initial": {"pose": [0, 0, 0]}})").rfind("initial.working: missing", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "initial": {"pose": [0, 0, 0], "working": ["+", "+"]}})").rfind("initial.working: must be an array of 3 signs", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "initial": {"theta": [0, 0, 0], "working": ["+", "+", "+"]}})").rfind("initial.working: goes with", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "initial": {"pose": [0.5, 0, 0], "working": ["+", "+", "+"]}})").rfind("initial.pose: unreachable", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "version": 3})").rfind("version: must be 1 or 2", 0) == 0);
  CHECK(messageOf(R"({"robot": "five-bar"})").rfind("robot: must be \"3-RRR\"", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "dynamics": {"mass": [1, 1, 1, 1]}})").rfind("dynamics", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "design": {"l1": [0.1, 0.1, 0.1], "l1": [0.1, 0.1, 0.1]}})") == "duplicate key \"l1\"");
  CHECK(messageOf(R"({"robot": "3-RRR", )").rfind("not valid JSON", 0) == 0);
  CHECK(messageOf(std::string(70, '[') + std::string(70, ']')).rfind("nesting deeper than 64", 0) == 0);
}

TEST_CASE("scenario robot: absent means the five-bar / 3-RRR / anything else is refused") {
  std::string robot, message;
  CHECK(scenarioRobot(R"({"design": {"l1": 0.2}})", robot, message));
  CHECK(robot == "five-bar");
  CHECK(scenarioRobot(R"({"robot": "3-RRR"})", robot, message));
  CHECK(robot == "3-RRR");
  CHECK_FALSE(scenarioRobot(R"({"robot": 3})", robot, message));
  CHECK(message == "robot: must be \"five-bar\" or \"3-RRR\"");
  CHECK_FALSE(scenarioRobot("[1, 2]", robot, message));
  CHECK(message == "(top level): must be an object");
}

TEST_CASE("one scenario parser: robot key / 3-RRR save and link round-trip exactly / five-bar files unchanged") {
  using fivebar::Robot;
  using fivebar::Scenario;
  using fivebar::parseScenario;
  // no "robot" and "robot": "five-bar" are the same five-bar scenario
  const fivebar::ScenarioParse a = parseScenario(R"({"version": 1, "design": {"l1": 0.2}})");
  const fivebar::ScenarioParse b = parseScenario(R"({"version": 1, "robot": "five-bar", "design": {"l1": 0.2}})");
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  CHECK(a.scenario.robot == Robot::FiveBar);
  CHECK(a.scenario == b.scenario);
  CHECK(fivebar::serialiseScenario(a.scenario).find("\"robot\"") == std::string::npos);  // five-bar files as before
  CHECK(parseScenario(R"({"robot": "delta"})").message == "robot: must be \"five-bar\" or \"3-RRR\"");
  CHECK(parseScenario(R"({"robot": "five-bar", "characteristic_length": 0.1})").message.rfind("characteristic_length: unknown key", 0) == 0);
  // a 3-RRR with every kind of field set, both initial kinds
  Scenario s;
  s.robot = Robot::Rrr;
  s.rrr.design.l1 = {0.15, 0.13, 0.14};
  s.rrr.initial = RrrScenario::Initial::Pose;
  s.rrr.pose = rrr::Vec3(0.01, -0.02, 0.1);
  s.rrr.working = {fivebar::Sign::Minus, fivebar::Sign::Plus, fivebar::Sign::Minus};
  s.rrr.L = 0.0731;
  s.rrr.wrench = rrr::Vec3(1.5, -2.0, 0.25);
  s.lab = R"({"tab":"Jacobian"})";
  REQUIRE(fivebar::resolveRrrStart(s.rrr).ok);
  const std::string text = fivebar::serialiseScenario(s);
  CHECK(text.find("\"robot\": \"3-RRR\"") != std::string::npos);
  const fivebar::ScenarioParse back = parseScenario(text);
  REQUIRE(back.ok);
  CHECK(back.scenario == s);
  CHECK(back.scenario.rrr.start.x == s.rrr.start.x);
  const fivebar::PermalinkDecode link = fivebar::decodePermalink(fivebar::encodePermalink(s));
  REQUIRE(link.ok);
  CHECK(link.scenario == s);
  s.rrr.initial = RrrScenario::Initial::Theta;
  s.rrr.theta = s.rrr.start.q;
  s.rrr.hasGuess = true;
  s.rrr.poseGuess = s.rrr.start.x;
  s.rrr.L.reset();
  const fivebar::ScenarioParse back2 = parseScenario(fivebar::serialiseScenario(s));
  REQUIRE(back2.ok);
  CHECK(back2.scenario == s);
  CHECK((back2.scenario.rrr.start.x - rrr::Vec3(0.01, -0.02, 0.1)).norm() < kSameTol);
  CHECK(fivebar::characteristicLength(back2.scenario.rrr) == rrr::platformCircumradius(s.rrr.design));
  // every tests/scenarios/rrr file goes through the one parser
  CHECK(messageOf(R"({"robot": "3-RRR", "characteristic_length": 0})").rfind("characteristic_length: must be a finite number in [0.001, 10] m", 0) == 0);
  CHECK(messageOf(R"({"robot": "3-RRR", "wrench": [0, 0]})").rfind("wrench: must be an array of 3 numbers", 0) == 0);
}
