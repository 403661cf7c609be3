// The document of a lab session: everything a scenario file holds that the student sets
// up — robot, dynamics, control, initial state, the timeline of events, the mode, the speed
// and the lesson it came from. Plain data, compared bit for bit: undo restores it exactly,
// save → load gives it back exactly.
//
// Not in the document: the run (what evolves: core State and timeline cursor, run.hpp in
// io's ScenarioRun), everything derived from the two (kinematics, loci, plots), and how the UI shows
// it (tab, theme, views), which the UI owns and saves alongside in the same "lab" object.
#pragma once

#include "io/scenario.hpp"

#include <string>

namespace fivebar {

enum class KinematicsMode { Forward, Inverse };
const char* modeName(KinematicsMode m);  // "forward" / "inverse"

constexpr double kMinSpeed = 0.05;  // simulated s per wall s
constexpr double kMaxSpeed = 20.0;

struct Document {
  Scenario setup;                 // model, initial, events, duration, output_dt; its `lab` is
                                  // empty and its `run` absent (the session owns those)
  KinematicsMode mode = KinematicsMode::Forward;
  double speed = 1.0;             // simulated s per wall s, [kMinSpeed, kMaxSpeed]
  std::string lesson;             // id of the lesson the setup came from, "" = none
  bool lessonAttached = false;    // the lesson's live check is on (off once the setup is edited)
};
bool operator==(const Document& a, const Document& b);  // bitwise on every number
inline bool operator!=(const Document& a, const Document& b) { return !(a == b); }

// The setpoint and force in effect at t = 0 (the last events at step 0 that set them; the
// initial θ and zero force without such events).
struct StartConditions {
  bool hasSetpoint = false;
  Vec2 setpoint = Vec2::Zero();
  bool hasForce = false;
  Vec2 force = Vec2::Zero();
};
StartConditions startConditions(const Scenario& s);
// Sets the setpoint and/or force at t = 0: edits the last step-0 event that sets it, or adds
// one at the end of the step-0 events.
void setStartSetpoint(Scenario& s, const Vec2& setpoint);
void setStartForce(Scenario& s, const Vec2& force);

}  // namespace fivebar
