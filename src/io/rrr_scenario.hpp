// The 3-RRR part of a scenario file (issue 15, "Contracts"); the one scenario parser
// (scenario.hpp's parseScenario) reads it when the file says "robot": "3-RRR":
//   {"version": 2, "robot": "3-RRR",
//    "design": {"base": [[x,y],[x,y],[x,y]], "platform": [[x,y],[x,y],[x,y]], "l1": [a,b,c], "l2": [a,b,c]},
//    "initial": {"theta": [t1,t2,t3], "pose_guess": [x,y,phi]}   (the FK solution nearest the guess)
//            or {"pose": [x,y,phi], "working": ["+","-","+"]},
//    "characteristic_length": L,        (optional, m; absent: the platform's circumradius)
//    "wrench": [fx, fy, mz],            (optional, N, N, N·m at p; default zero)
//    "lab": {...}}
// in m and rad, platform points in the platform frame. Every key but "robot" is optional
// (defaults: rrr/design.hpp's design, initial pose [0, 0, 0] with working ["+","+","+"]).
// Unknown keys (the five-bar's "dynamics", "control", … included: the 3-RRR has no dynamics
// yet), duplicate keys, wrong types, values out of range, a design that does not assemble and
// an initial state that cannot be reached are errors whose message starts with the key path.
#pragma once

#include "fivebar/dynamics.hpp"
#include "fivebar/rrr/kinematics.hpp"

#include <optional>
#include <string>

namespace fivebar {

constexpr double kMaxRrrAngle = 1e3;     // rad, |θ_i|, |φ| in a file
constexpr double kMaxRrrWrench = 1e6;    // N, N·m
constexpr double kMinCharacteristicLength = 1e-3;  // m
constexpr double kMaxCharacteristicLength = 10.0;  // m

struct RrrScenario {
  rrr::Design design;
  enum class Initial : std::uint8_t { Theta, Pose };
  Initial initial = Initial::Pose;
  rrr::Vec3 theta = rrr::Vec3::Zero();      // Initial::Theta, rad
  bool hasGuess = false;
  rrr::Vec3 poseGuess = rrr::Vec3::Zero();  // Initial::Theta, optional
  rrr::Vec3 pose = rrr::Vec3::Zero();       // Initial::Pose, (m, m, rad)
  rrr::Working working{Sign::Plus, Sign::Plus, Sign::Plus};  // Initial::Pose
  std::optional<double> L;                  // characteristic length, m (absent: circumradius)
  rrr::Vec3 wrench = rrr::Vec3::Zero();     // (f_x, f_y, m_z) at p: N, N, N·m
  rrr::Pose start;  // derived: the resolved initial configuration (resolveRrrStart); not compared
};
// Exact (bitwise on numbers) on every field but `start`, which the others determine.
bool operator==(const RrrScenario& a, const RrrScenario& b);
inline bool operator!=(const RrrScenario& a, const RrrScenario& b) { return !(a == b); }

// Checks the design and resolves the initial configuration into s.start; the message starts
// with the key path ("design: …", "initial.theta: cannot be assembled: …").
Check resolveRrrStart(RrrScenario& s);
// L in use: s.L, or the platform's circumradius.
double characteristicLength(const RrrScenario& s);

struct RrrScenarioParse {
  bool ok = false;
  std::string message;  // key path and reason when !ok
  RrrScenario scenario;
};
// parseScenario for a text that must be a 3-RRR file.
RrrScenarioParse parseRrrScenario(const std::string& text);

// Which robot a scenario's text is for: "five-bar" (no "robot" key, or "robot": "five-bar")
// or "3-RRR". False, with the reason, for text that is not a JSON object within the limits
// (1 MiB, 64 levels, no duplicate keys) or names another robot.
bool scenarioRobot(const std::string& text, std::string& robot, std::string& message);

}  // namespace fivebar
