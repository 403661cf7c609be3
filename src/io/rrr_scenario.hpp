// Strict reader of the 3-RRR keys of a scenario file (issue 15, "Contracts"):
//   {"robot": "3-RRR",
//    "design": {"base": [[x,y],[x,y],[x,y]], "platform": [[x,y],[x,y],[x,y]], "l1": [a,b,c], "l2": [a,b,c]},
//    "initial": {"theta": [t1,t2,t3], "pose_guess": [x,y,phi]}   (the FK solution nearest the guess)
//            or {"pose": [x,y,phi], "working": ["+","-","+"]}}
// in m and rad, platform points in the platform frame. Every key but "robot" is optional
// (defaults: rrr/design.hpp's design, initial pose [0, 0, 0] with working ["+","+","+"]);
// "version" (1) and "lab" (an object, UI state, not read here) are allowed. Unknown keys,
// duplicate keys, wrong types, values out of range, a design that does not assemble and an
// initial state that cannot be reached are errors whose message starts with the key path,
// as the five-bar's parser (scenario.hpp) gives them. Kept apart from scenario.cpp until
// both robots share one scenario parser.
#pragma once

#include "fivebar/rrr/kinematics.hpp"

#include <string>

namespace fivebar {

struct RrrScenario {
  rrr::Design design;
  enum class Initial : std::uint8_t { Theta, Pose };
  Initial initial = Initial::Pose;
  rrr::Vec3 theta = rrr::Vec3::Zero();      // Initial::Theta, rad
  bool hasGuess = false;
  rrr::Vec3 poseGuess = rrr::Vec3::Zero();  // Initial::Theta, optional
  rrr::Vec3 pose = rrr::Vec3::Zero();       // Initial::Pose, (m, m, rad)
  rrr::Working working{Sign::Plus, Sign::Plus, Sign::Plus};  // Initial::Pose
  rrr::Pose start;  // the resolved initial configuration
};

struct RrrScenarioParse {
  bool ok = false;
  std::string message;  // key path and reason when !ok
  RrrScenario scenario;
};
RrrScenarioParse parseRrrScenario(const std::string& text);

// Which robot a scenario's text is for: "five-bar" (no "robot" key, or "robot": "five-bar")
// or "3-RRR". False, with the reason, for text that is not a JSON object within the limits
// (1 MiB, 64 levels, no duplicate keys) or names another robot.
bool scenarioRobot(const std::string& text, std::string& robot, std::string& message);

}  // namespace fivebar
