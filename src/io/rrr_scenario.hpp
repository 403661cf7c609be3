// The 3-RRR part of a scenario file (issue 15, "Contracts"); the one scenario parser
// (scenario.hpp's parseScenario) reads it when the file says "robot": "3-RRR":
//   {"version": 2, "robot": "3-RRR",
//    "design": {"base": [[x,y],[x,y],[x,y]], "platform": [[x,y],[x,y],[x,y]], "l1": [a,b,c], "l2": [a,b,c]},
//    "initial": {"theta": [t1,t2,t3], "pose_guess": [x,y,phi]}   (the FK solution nearest the guess)
//            or {"pose": [x,y,phi], "working": ["+","-","+"]},
//    "characteristic_length": L,        (optional, m; absent: the platform's circumradius)
//    "wrench": [fx, fy, mz],            (optional, N, N, N·m at p; default zero; the wrench
//                                        the run starts with)
//    issue 16, the dynamics (every key optional, defaults of rrr/dynamics.hpp, rrr/simulation.hpp):
//    "dynamics": {"l1_mass": [m,m,m], "l2_mass": [m,m,m], "platform_mass": m,
//                 "platform_inertia": I (kg·m² about the centroid; absent: the uniform plate's),
//                 "friction": {"A": [c,c,c], "B": [c,c,c], "C": [c,c,c]}},
//    "control": {"type": "none"|"pid"|"computed_torque", "P": [..3], "I": [..3], "D": [..3],
//                "torque_limit": [..3]},
//    "initial": {..., "omega": [w1,w2,w3]}       (input rates, rad/s)
//    "events": [{"t": s, "setpoint": [t1,t2,t3], "force": [fx,fy,mz]}, ...],
//    "dt", "integrator", "tolerance", "duration", "output_dt"   (as the five-bar's)
//    "run": {"step", "t", "q" (9: θ1..3, β1..3, x, y, φ), "qd" (9), "integral", "setpoint",
//            "force" (the wrench), "tau" (3 each), "h_next", "next_event"}   (version 2: the
//            five-bar's run snapshot format with the 3-RRR's sizes; saved mid-run, it continues
//            bit for bit)
//    "lab": {...}}
// in m and rad, platform points in the platform frame. Every key but "robot" is optional
// (defaults: rrr/design.hpp's design, initial pose [0, 0, 0] with working ["+","+","+"]).
// Unknown keys (the five-bar's "mass" or "P1" included), duplicate keys, wrong types, values out of range, a design that does not assemble and
// an initial state that cannot be reached are errors whose message starts with the key path.
#pragma once

#include "fivebar/dynamics.hpp"
#include "fivebar/rrr/kinematics.hpp"
#include "fivebar/rrr/simulation.hpp"

#include <optional>
#include <string>
#include <vector>

namespace fivebar {

constexpr double kMaxRrrAngle = 1e3;     // rad, |θ_i|, |φ| in a file
constexpr double kMaxRrrWrench = 1e6;    // N, N·m
constexpr double kMinCharacteristicLength = 1e-3;  // m
constexpr double kMaxCharacteristicLength = 10.0;  // m

// A step change at t (on the dt grid): setpoint θd (rad) and/or the wrench at p.
struct RrrEvent {
  double t = 0.0;
  bool hasSetpoint = false;
  rrr::Vec3 setpoint = rrr::Vec3::Zero();
  bool hasForce = false;
  rrr::Vec3 force = rrr::Vec3::Zero();  // (f_x, f_y, m_z): N, N, N·m
};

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
  // the dynamics and the timeline (issue 16)
  rrr::DynamicsParams dynamics;
  rrr::ControlParams control;
  double dt = kDefaultDt;
  Integrator integrator = Integrator::Adaptive;
  double tolerance = kDefaultTolerance;
  rrr::Vec3 omega = rrr::Vec3::Zero();      // initial input rates, rad/s
  std::vector<RrrEvent> events;             // non-decreasing t
  double duration = 20.0;                   // s, a multiple of dt
  double outputDt = 0.01;                   // s, a multiple of dt
  rrr::Pose start;  // derived: the resolved initial configuration (resolveRrrStart); not compared
};
// Exact (bitwise on numbers) on every field but `start`, which the others determine.
bool operator==(const RrrScenario& a, const RrrScenario& b);
inline bool operator!=(const RrrScenario& a, const RrrScenario& b) { return !(a == b); }

// A 3-RRR scenario being played (the five-bar's ScenarioRun, scenario.hpp, carries one): the
// core State and the timeline cursor, with the events due at state.step applied.
struct RrrRun {
  rrr::State state;
  std::size_t nextEvent = 0;  // index of the first event not applied yet
};
bool operator==(const RrrRun& a, const RrrRun& b);  // bitwise on the State
inline bool operator!=(const RrrRun& a, const RrrRun& b) { return !(a == b); }

// Checks the design and resolves the initial configuration into s.start; the message starts
// with the key path ("design: …", "initial.theta: cannot be assembled: …").
Check resolveRrrStart(RrrScenario& s);
// The model of the run: the design with the dynamics, control, dt and integrator.
rrr::Model rrrModel(const RrrScenario& s);
// The state at t = 0: the resolved start with ω, the wrench, the events due at step 0.
Check rrrStartState(const RrrScenario& s, rrr::State& out, std::size_t& nextEvent);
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
