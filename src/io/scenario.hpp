// Scenario files: the whole input of a simulation run as strict JSON (schema in
// README.md, "Scenario files"), shared by the command line, the tests, the app's lessons
// and the benchmarks. Parsing validates everything before anything runs; each message
// names the key path, e.g. "control.P[1]: must be a finite number in [0, 1e+06]".
#pragma once

#include "fivebar/simulation.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fivebar {

constexpr std::size_t kMaxScenarioBytes = 1u << 20;  // 1 MiB: larger files are rejected
constexpr double kMaxDuration = 1e5;                 // s
constexpr int kScenarioVersion = 1;

// How the robot starts: from the inputs θ in an assembly mode, or from P in working modes.
struct InitialState {
  enum class Kind : std::uint8_t { Angles, Point };
  Kind kind = Kind::Angles;
  Vec2 theta = Vec2(1.2, 2.0);  // rad (Kind::Angles)
  Sign assembly = Sign::Plus;   //     (Kind::Angles)
  Vec2 p = Vec2::Zero();        // m   (Kind::Point)
  Sign working1 = Sign::Plus;   //     (Kind::Point)
  Sign working2 = Sign::Plus;   //     (Kind::Point)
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

struct Scenario {
  Model model;                // design, dynamics, control, dt
  InitialState initial;
  std::vector<Event> events;  // in time order (non-decreasing t)
  double duration = 20.0;     // s, a multiple of dt
  double outputDt = 0.01;     // s, a multiple of dt: one CSV row every outputDt (and t = 0)
  std::string lab;            // raw JSON text of the optional "lab" object (UI state), "" = absent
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

// A scenario being played: model, state and the timeline position.
struct ScenarioRun {
  Model model;
  State state;
  std::size_t nextEvent = 0;     // index of the first event not applied yet
  std::int64_t totalSteps = 0;   // duration / dt
  std::int64_t outputEvery = 1;  // output_dt / dt
};
// Initial state; applies nothing yet. Fails only for a scenario that was not validated.
Check startScenario(const Scenario& s, ScenarioRun& run);
// Applies the events due at run.state.step (t = step·dt), in file order.
Check applyDueEvents(const Scenario& s, ScenarioRun& run);
// The step index of an event time.
std::int64_t eventStep(const Scenario& s, const Event& e);

// Plays the whole scenario: for n = 0..N apply the events due at n, report a sample when
// n is a multiple of outputEvery (n = 0 included), then step if n < N. Stops with a
// message if a step fails.
using SampleFn = std::function<void(const Model&, const State&)>;
Check runScenario(const Scenario& s, const SampleFn& onSample);

}  // namespace fivebar
