// Scenario files: the whole input of a simulation run as strict JSON (schema in
// README.md, "Scenario files"), shared by the command line, the tests, the app's lessons
// and the benchmarks. Parsing validates everything before anything runs; each message
// names the key path, e.g. "control.P[1]: must be a finite number in [0, 1e+06]".
//
// Version 2 adds the optional "run" snapshot (everything that evolves: the core State and
// the timeline cursor), so a saved lab or a link continues exactly where it was. Version-1
// files (no "run") load as before. The timeline that plays a scenario is in timeline.hpp.
//
// "robot" says which robot the file is for: absent or "five-bar" (every file before issue 15),
// or "3-RRR", whose keys are in rrr_scenario.hpp. One parser reads both; a file holds one robot.
#pragma once

#include "fivebar/simulation.hpp"
#include "io/rrr_scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fivebar {

constexpr std::size_t kMaxScenarioBytes = 1u << 20;  // 1 MiB: larger files are rejected
constexpr double kMaxDuration = 1e5;                 // s
constexpr int kScenarioVersion = 2;      // written; 1 and 2 are read

// How the robot starts: from the inputs θ in an assembly mode, or from P in working modes.
// The other labels (working modes with θ, assembly with P) are those of the pose, except
// exactly on a singularity, where the pose's own label is 0 and they say which branch the
// lab follows from there (version 2 writes them; a version-1 file takes the pose's, or "+").
struct InitialState {
  enum class Kind : std::uint8_t { Angles, Point };
  Kind kind = Kind::Angles;
  Vec2 theta = Vec2(1.2, 2.0);  // rad (Kind::Angles)
  Vec2 p = Vec2::Zero();        // m   (Kind::Point)
  Sign assembly = Sign::Plus;   // solves θ (Kind::Angles), follows (Kind::Point)
  Sign working1 = Sign::Plus;   // solve P (Kind::Point), follow (Kind::Angles)
  Sign working2 = Sign::Plus;
  Vec2 omega = Vec2::Zero();    // (θ̇1, θ̇2), rad/s
};

// A step change applied at the step boundary n = t / dt (t must lie on the step grid).
struct Event {
  double t = 0.0;  // s
  bool hasSetpoint = false;
  Vec2 setpoint = Vec2::Zero();  // θd, rad
  bool hasForce = false;
  Vec2 force = Vec2::Zero();  // f at P, N
};

// A scenario being played (MuJoCo's mjData): the core State and the timeline cursor.
// Invariant: the events due at state.step are applied (nextEvent is past them), so a ScenarioRun
// saved at any step continues exactly like the uninterrupted one.
// Each robot has its run, side by side as in Scenario: the five-bar's (state, nextEvent) and
// the 3-RRR's (rrr, issue 16). A file's "run" holds the part of the robot it is for (the
// other part keeps its defaults); the lab session keeps both robots' runs going.
struct ScenarioRun {
  State state;
  std::size_t nextEvent = 0;  // index of the first event not applied yet
  RrrRun rrr;                 // the 3-RRR's run
};
bool operator==(const ScenarioRun& a, const ScenarioRun& b);  // bitwise on both robots' States
inline bool operator!=(const ScenarioRun& a, const ScenarioRun& b) { return !(a == b); }

enum class Robot : std::uint8_t { FiveBar, Rrr };
const char* robotName(Robot r);                      // "five-bar" / "3-RRR" (the file's text)
bool parseRobot(const std::string& text, Robot& out);

struct Scenario {
  Robot robot = Robot::FiveBar;  // which part below the file holds (the other keeps its defaults)
  RrrScenario rrr;            // Robot::Rrr: design, initial state, L, wrench
  Model model;                // design, dynamics, control, dt
  InitialState initial;
  std::vector<Event> events;  // in time order (non-decreasing t)
  double duration = 20.0;     // s, a multiple of dt
  double outputDt = 0.01;     // s, a multiple of dt: one CSV row every outputDt (and t = 0)
  std::string lab;            // raw JSON text of the optional "lab" object (UI state), "" = absent
  std::optional<ScenarioRun> run;     // version 2: where the run is (absent: at the initial state, t = 0);
                                      // the part of `robot` (state/nextEvent, or rrr)
};
bool operator==(const Scenario& a, const Scenario& b);  // exact, every field
inline bool operator!=(const Scenario& a, const Scenario& b) { return !(a == b); }

struct ScenarioParse {
  bool ok = false;
  std::string message;  // key path and reason when !ok
  Scenario scenario;    // valid when ok
};
// Parses and fully validates (including the initial state and every event) JSON text.
ScenarioParse parseScenario(const std::string& text);
// Reads a file (≤ kMaxScenarioBytes) and parses it; the message starts with the path.
ScenarioParse loadScenarioFile(const std::string& path);

// JSON text that parses back to an identical Scenario (numbers in shortest round-trip form);
// indented, or compact if the indented text would exceed kMaxScenarioBytes.
std::string serialiseScenario(const Scenario& s);
// The same on one line, no spaces (a link's text).
std::string serialiseScenarioCompact(const Scenario& s);

// The configuration exactly as the initial state gives it: θ through FK in its assembly
// mode, or P through IK in its working modes. False if no solution has those labels.
bool initialPose(const Scenario& s, Pose& out);
// Sets the labels that do not solve the pose to the pose's own (where they are not 0), as
// parsing does; a scenario built in code and then compared with its parsed copy needs it.
void completeInitialLabels(Scenario& s);

// Cross-field validation of a scenario built in code (the parser runs it too): grid
// alignment, the model, the initial state, every event, and the run snapshot if any.
// The message starts with the key path.
Check validateScenario(const Scenario& s);

}  // namespace fivebar
