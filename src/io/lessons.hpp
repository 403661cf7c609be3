// Built-in lessons: the paper's figures (Peidró et al., ETFA 2019, Sections III and IV) as
// complete scenarios a student opens with one click, each with a short text of what to do
// and what to observe, and a LIVE CHECK computed from the running simulation.
//
//   id                      figure   what the check measures (turns true when …)
//   fig2a-regular           Fig. 2a  both proximities (sines of the bar angles) ≥ 0.1: regular
//   fig3-parallel-inverse   Fig. 3   det A = 0 (|sin ∠(l2, l3)| ≤ 1e-6): parallel singularity
//   fig4-serial-forward     Fig. 4   det B = 0 (|sin ∠(l1, l2)| ≤ 1e-6): serial singularity
//   fig6-serial-force       Fig. 6   after the force: |τ| < 1e-4 N·m and θ back at θd
//   fig7-parallel-force     Fig. 7   after the force: τ within 1e-3 N·m of the torque line of
//                                    eq. (16) and θ back at θd
//   fig8-parallel-unbalanced Fig. 8  after the force: |τ| grew over each of the last two
//                                    50 s windows and θ never reached θd
//   cross-parallel          —        the assembly mode changed (det A changed sign)
//   cross-serial            —        a working mode changed (det B changed sign)
// The 3-RRR's four lessons (the same struct, their own catalogue and watch): rrr_lessons.hpp.
//
// Nothing is hard-coded that the core computes: singular setpoints come from
// singularTheta2 (loci.hpp), φ of eq. (12) from barAngle (kinetostatics.hpp), the torque
// line from solveStatics (statics.hpp) at the current setpoint and force, so a check stays
// right when the student edits the setpoint or the force.
//
// Use (UI, headless, tests):
//   const Lesson* l = findLesson("fig6-serial-force");
//   app.loadScenarioText(serialiseScenario(l->scenario));   // incl. its "lab" object
//   LessonWatch watch(*l);                                   // once per load / reset
//   each frame (or each output sample):  LessonCheck c = watch.update(model, state, &shownPose);
//   show c.text, ✓ when c.holds.
#pragma once

#include "fivebar/kinematics.hpp"
#include "fivebar/simulation.hpp"
#include "io/scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fivebar {

// What a lesson's check looks at.
enum class LessonGoal : std::uint8_t {
  Regular,          // the shown pose is far from both singularities
  ParallelSingular, // the shown pose is at a parallel singularity (det A = 0)
  SerialSingular,   // the shown pose is at a serial singularity (det B = 0)
  ZeroTorque,       // under the force, the robot holds the setpoint with τ → 0
  TorqueLine,       // under the force, τ settles on the torque line (16)
  TorqueGrows,      // under the force, |τ| keeps growing, θd never reached
  AssemblyChange,   // the assembly mode changes while moving (a parallel crossing)
  WorkingChange,    // a working mode changes while moving (a serial crossing)
  UnitsLength,      // 3-RRR (rrr_lessons.hpp): the proximity depends on L, det A does not
};

struct Lesson {
  std::string id;      // stable, for the command line and links, e.g. "fig6-serial-force"
  std::string title;   // one line, e.g. "Fig. 6 — a force the robot resists with zero torque"
  std::string text;    // what to do and what to observe, plain words, a few sentences
  std::string watch;   // the observation the check turns true on, e.g. "τ → 0"
  LessonGoal goal = LessonGoal::Regular;
  bool kinematic = false;  // true: the check reads the shown pose (t = 0 is enough)
  Scenario scenario;       // complete and valid (parseScenario(serialiseScenario(s)) ok),
                           // with "lab": {"mode", "tab", "running", …}
  double forceTime = 0.0;  // s, time of the force event (control lessons), else 0
};

// The catalogue, built once on first use (exact setpoints from the core), in display order.
const std::vector<Lesson>& lessons();
// The lesson with this id, or nullptr.
const Lesson* findLesson(const std::string& id);
// "fig2a-regular, fig3-parallel-inverse, …" for messages.
std::string lessonIds();

// Thresholds of the checks (named, shared with the tests).
constexpr double kLessonRegularProximity = 0.1;   // sines ≥ this: clearly regular
constexpr double kLessonSingularProximity = 1e-6; // sine ≤ this: at the singularity
constexpr double kLessonZeroTorque = 1e-4;        // N·m, Fig. 6 (issue 4)
constexpr double kLessonTorqueLineTol = 1e-3;     // N·m, Fig. 7 distance to the line (issue 4)
constexpr double kLessonReturnTol = 1e-4;         // rad, |θ − θd| "back at the setpoint"
constexpr double kLessonNeverReachedTol = 1e-3;   // rad, Fig. 8 keeps at least this error
constexpr double kLessonGrowthWindow = 50.0;      // s of simulated time per growth window
constexpr double kLessonTransient = 50.0;         // s after the force before Fig. 8 is judged
constexpr double kLessonHistoryDt = 1.0;          // s between remembered samples (Fig. 8)
constexpr std::size_t kLessonHistoryMax = 4096;   // remembered samples (oldest dropped)

struct LessonCheck {
  bool holds = false;
  std::string text;  // measured numbers in plain words, e.g. "τ → 0: |τ| = 3·10⁻⁵ N·m ✓";
                     // never "nan"; ends with " ✓" exactly when holds
};

// The live check of one lesson. It keeps the little history some checks need (|τ| over
// time for Fig. 8, the first branch seen for the crossings), sampled on simulated time, so
// any update cadence works (every step, every output sample or every frame). A state earlier
// than the last one seen (reload, reset, rewind) restarts the history.
class LessonWatch {
 public:
  LessonWatch() = default;
  explicit LessonWatch(const Lesson& lesson);

  // Feeds the current simulation and returns the check. `shownPose`: the pose the lab shows
  // (the dragged configuration in the kinematics tabs); nullptr = observe(m, s).pose.
  // Kinematic lessons judge only the pose; control lessons only (m, s). A 3-RRR lesson
  // (scenario.robot == Robot::Rrr) is judged by RrrLessonWatch (rrr_lessons.hpp): false here.
  LessonCheck update(const Model& m, const State& s, const Pose* shownPose = nullptr);
  void reset();

  const Lesson* lesson() const { return lesson_; }
  std::size_t heapBytes() const { return history_.capacity() * sizeof(Sample); }  // the undo stack's measure

 private:
  struct Sample {
    double t = 0.0;
    double tau = 0.0;  // |τ|, N·m
  };
  const Lesson* lesson_ = nullptr;
  bool started_ = false;
  double lastT_ = 0.0;
  Branch first_;          // labels at the first update
  Branch last_;           // labels at the last update
  double lastDetA_ = 0.0, lastDetB_ = 0.0;
  int crossings_ = 0;     // sign changes of det A (AssemblyChange) / det B (WorkingChange)
  double crossingT_ = 0.0;  // s, of the first crossing
  std::vector<Sample> history_;  // Fig. 8: |τ| every kLessonHistoryDt after the force
};

// Number as a student reads it: `digits` significant digits (trailing zeros dropped), 1.2·10⁻⁵
// style below 1e-3 and from 1e5 (Unicode superscripts), "0" for zero; never "nan" ("not finite" instead).
std::string formatLessonNumber(double v, int digits = 4);

}  // namespace fivebar
