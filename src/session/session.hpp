// One lab session: the document (what a file holds, document.hpp), the run (io's ScenarioRun: the
// core State and the timeline cursor), the results derived from the two (computed in one
// place, refresh()), the undo history and the messages. No ImGui, GL or browser here: the
// UI reads the session and reports edits, the platform calls advance() once per frame.
//
// Every student action is one validated edit: on bad input it returns false, changes
// nothing and posts a message saying why. The lifecycle rules (README, "Lifecycle"):
// - Reset returns to the document's initial state (its ω included) at t = 0 with the
//   timeline rewound and the plots cleared.
// - Setpoint and force edits at t = 0 edit the document's step-0 events; later they act on
//   the running experiment only (Reset forgets them). Gains, friction and masses edit the
//   document and act at once. A design change, a drag, a choice of solution, a lesson or a
//   file restarts the run from the edited document (a design change clears the plots).
// - Any edit of the setup while a lesson is attached detaches its check, with a note.
//   Close lesson removes the lesson's timeline (events after t = 0) and its check.
// - Undo restores the document bit for bit; for edits of the experiment it also restores
//   the run as it was just before the edit, paused. One drag or slider gesture = one step.
//
// The robot (issue 15): the document holds either robot (Scenario::robot; the five-bar part
// and the 3-RRR part, RrrScenario, side by side). Switching is an edit (undoable) that keeps the
// other robot's setup in memory; a saved file or link holds the robot in use. Each robot has
// its run (ScenarioRun's two parts, issue 16): Start, Stop, Reset, a step, the speed and
// runUntil run the robot in use on its timeline (io/timeline.hpp), the other's run waits in
// memory; a saved file or link holds the run of its robot. The 3-RRR follows the five-bar's
// lifecycle rules above: its setpoint and wrench are live edits (the document's at t = 0),
// its gains and masses act at once, its design, drags and choices of solution restart its
// run; L is a setting. Its derived results (pose — the run's once it has moved —, FK/IK
// solutions, Jacobians, ellipsoids at L, statics for the run's wrench, the two slices, the
// controller's status) are computed in refresh() as the five-bar's are.
#pragma once

#include "fivebar/continuation.hpp"
#include "fivebar/ellipses.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/kinetostatics.hpp"
#include "fivebar/loci.hpp"
#include "fivebar/rrr/continuation.hpp"
#include "fivebar/rrr/kinetostatics.hpp"
#include "fivebar/rrr/slices.hpp"
#include "fivebar/simulation.hpp"
#include "fivebar/statics.hpp"
#include "io/lab_settings.hpp"
#include "io/lessons.hpp"
#include "io/rrr_lessons.hpp"
#include "io/scenario.hpp"
#include "session/document.hpp"
#include "session/undo.hpp"
#include "ui/history.hpp"

#include <string>
#include <vector>

namespace fivebar {

using ui::PlotSample;
using ui::Ring;

enum class Severity { Info, Warning, Error };
struct Message {
  std::string text;
  Severity severity = Severity::Info;
  double wallTime = 0.0;  // s, Session::wallClock() when posted
  long commitsBefore = 0;  // Session::commits() when posted: a later accepted edit supersedes it
};

constexpr int kMaxStepsPerFrame = 20000;   // catch-up cap: a stalled tab never freezes
constexpr double kMaxFrameSeconds = 0.25;  // wall time taken into account per frame

// The note shown when an edit detaches a lesson's check.
constexpr const char* kLessonDetachedNote =
    "you changed the setup: the check is off; Restart lesson runs it again";

class Session {
 public:
  Session();

  // ---- edits of the setup -----------------------------------------------------------
  bool setDesign(const Design& d);   // keeps the last valid design when d is impossible
  void resetDesign();                // the paper's defaults
  bool setMode(KinematicsMode m);
  // Forward mode: move the inputs toward q on the current branch (drag ROBOT or a link, or
  // type θ). Stops at the edge of the branch and says why. False if it did not move.
  bool moveInputs(const Vec2& q);
  // Inverse mode: move P toward p on the current working modes.
  bool moveOutput(const Vec2& p);
  // Another solution: forward mode picks the assembly mode, inverse mode the working modes.
  bool selectAssembly(Sign s);
  bool selectWorking(Sign w1, Sign w2);
  bool setDynamics(const DynamicsParams& p);
  bool setControl(const ControlParams& c);
  bool setSetpoint(const Vec2& thetaD);
  bool setForce(const Vec2& f);
  bool setSpeed(double simSecondsPerWallSecond);

  // ---- the robot and the 3-RRR's edits ---------------------------------------------------
  Robot robot() const { return doc_.setup.robot; }
  bool setRobot(Robot r);  // pauses the five-bar's run; the other robot's setup is kept
  // Keeps the last valid design when d is impossible (the reason is posted); the pose is
  // re-solved on the same branch where it can be (same θ, else same pose), else anywhere.
  bool setRrrDesign(const rrr::Design& d);
  void resetRrrDesign();
  // Drags that never break the robot: they stop at the edge of the branch and say why.
  bool rrrTranslate(const Vec2& p);                 // platform to p, φ kept (working modes kept)
  bool rrrRotate(double phi);                       // platform to φ, p kept (working modes kept)
  bool rrrTurnInput(int leg, double theta);         // leg 1..3's input, forward (assembly kept)
  bool rrrMoveInputs(const rrr::Vec3& q);           // typed θ1..3 (forward)
  bool rrrMovePose(const rrr::Vec3& x);             // typed (x, y, φ) (inverse)
  bool selectRrrAssembly(int k);                    // the k-th FK solution at the current θ
  bool selectRrrWorking(const rrr::Working& w);     // the IK branch w at the current pose
  bool setCharacteristicLength(double L);           // m, [kMinCharacteristicLength, kMax…]
  bool resetCharacteristicLength();                 // back to the platform's circumradius
  bool setRrrWrench(const rrr::Vec3& w);            // (f_x, f_y, m_z): N, N, N·m; live (t = 0: the document's)
  bool setRrrSetpoint(const rrr::Vec3& thetaD);     // θd, rad, FK-reachable; live (t = 0: the document's)
  bool setRrrDynamics(const rrr::DynamicsParams& p);  // masses, inertia, friction: act at once
  bool setRrrControl(const rrr::ControlParams& c);    // gains, law, torque limits: act at once

  const RrrScenario& rrrSetup() const { return doc_.setup.rrr; }
  const rrr::Design& rrrDesign() const { return doc_.setup.rrr.design; }
  const rrr::Pose& rrrPose() const { return rrrPose_; }
  const rrr::Working& rrrWorking() const { return rrrWorking_; }       // kept (never Zero)
  const rrr::Working& rrrPoseLabels() const { return rrrLabels_; }     // of the pose (Zero on a serial singularity)
  int rrrAssembly() const { return rrrAssembly_; }                     // index in rrrForward(), -1 unknown
  double rrrL() const { return rrrKin_.L; }
  const rrr::Kinetostatics& rrrKinetostatics() const { return rrrKin_; }
  const EllipsoidsN<3>& rrrEllipsoids() const { return rrrEll_; }
  const rrr::TranslationalEllipses& rrrTranslational() const { return rrrTrans_; }
  const rrr::Statics& rrrStatics() const { return rrrStatics_; }
  const rrr::ForwardSolutions& rrrForward() const { return rrrFk_; }
  const rrr::InverseSolutions& rrrInverse() const { return rrrIk_; }
  const rrr::SliceSet& rrrWorkspaceSlice() const { return rrrWs_; }  // at the pose's φ
  const rrr::SliceSet& rrrJointSlice() const { return rrrJs_; }      // at the pose's θ3
  // σ(J_h) at L/2, L, 2L (how the singular values change with L; decreasing, 0 for +∞).
  static constexpr std::array<double, 3> kRrrLScan{0.5, 1.0, 2.0};
  // While the 3-RRR runs, its slices follow φ and θ3 once they moved this much (rad); paused,
  // they are exact.
  static constexpr double kRrrSliceFollow = 2e-3;
  const std::array<rrr::Vec3, 3>& rrrSigmaScan() const { return rrrSigmaScan_; }
  // The 3-RRR's run (issue 16): state, timeline cursor, observed outputs (controller status:
  // torque limit active, computed torque regularised), samples at the plot period.
  const RrrRun& rrrRun() const { return run_.rrr; }
  const rrr::State& rrrSimState() const { return run_.rrr.state; }
  const rrr::Outputs& rrrSimOutputs() const { return rrrOut_; }
  const Ring<rrr::Outputs>& rrrSamples() const { return rrrSamples_; }
  long rrrSliceVersion() const { return rrrSliceVersion_; }
  double rrrSliceMs() const { return rrrSliceMs_; }  // wall time of the last slice update, ms

  // ---- lessons, files, links ---------------------------------------------------------
  bool startLesson(const std::string& id);
  bool restartLesson();   // the lesson the setup came from, from t = 0 with its check
  bool closeLesson();
  // A validated scenario (a file or a link): document, run snapshot, and the "lab" fields
  // the session owns (mode, speed, running, lesson). The rest of the "lab" object goes to
  // `display` for the UI. `label` names the edit ("load file.json", "open link").
  bool load(const Scenario& s, const std::string& label, LabSettings* display = nullptr);
  // The whole session as a scenario: the document, the run snapshot (when the run is not at
  // its start), and the "lab" object: `display` (the UI's fields) plus the session's.
  Scenario save(const LabSettings& display) const;

  // ---- undo and redo -----------------------------------------------------------------
  // The edits between begin and end of one gesture (a drag, a slider) make one undo step.
  void beginGesture();
  void endGesture();
  bool undo();
  bool redo();
  std::size_t undoCount() const { return undo_.size(); }
  std::size_t redoCount() const { return redo_.size(); }
  std::size_t undoBytes() const { return undo_.bytes() + redo_.bytes(); }

  // ---- the run (not edits) -----------------------------------------------------------
  void start();   // runs (or resumes) the experiment from where the run is
  void pause();
  void togglePause() { running_ ? pause() : start(); }
  void reset();   // the document's initial state at t = 0, timeline rewound, plots cleared
  // Advances by wall time × speed in steps of dt (capped catch-up), plays the events due
  // and refreshes every derived result.
  void advance(double wallSeconds);
  // Runs (not the wall clock) until simulated time t; paused afterwards.
  bool runUntil(double t);

  // ---- reads -------------------------------------------------------------------------
  const Document& document() const { return doc_; }
  const ScenarioRun& run() const { return run_; }
  const Design& design() const { return doc_.setup.model.design; }
  const Model& model() const { return doc_.setup.model; }
  KinematicsMode mode() const { return doc_.mode; }
  double speed() const { return doc_.speed; }
  const Pose& pose() const { return pose_; }
  const Branch& branch() const { return branch_; }      // tracked labels (never 0 where known)
  const Branch& poseLabels() const { return labels_; }  // labels of pose() (0 on a singularity)
  const Kinetostatics& kinetostatics() const { return kin_; }
  const Ellipses& ellipses() const { return ell_; }
  const StaticsResult& statics() const { return statics_; }  // for the current force
  const LociSet& loci() const { return loci_; }
  long lociVersion() const { return lociVersion_; }
  const ForwardSolutions& forwardSolutions() const { return fk_; }
  const InverseSolutions& inverseSolutions() const { return ik_; }
  const State& simState() const { return run_.state; }
  const Outputs& simOutputs() const { return out_; }
  bool running() const { return running_; }
  // Of the robot in use: started and not reset; simulated time.
  bool simulationActive() const { return running_ || robotStep() > 0; }
  const Vec2& setpoint() const { return run_.state.setpoint; }
  const Vec2& force() const { return run_.state.force; }
  double simTime() const { return doc_.setup.robot == Robot::Rrr ? run_.rrr.state.t : run_.state.t; }
  const Ring<PlotSample>& plots() const { return plots_; }
  const Ring<Vec2>& trace() const { return trace_; }
  const Ring<Outputs>& samples() const { return samples_; }  // for the CSV export
  const Lesson* lesson() const;                // the lesson the setup came from (either robot's), or nullptr
  bool lessonAttached() const { return doc_.lessonAttached && lesson() != nullptr; }
  const LessonCheck& lessonCheck() const { return lessonCheck_; }

  const std::vector<Message>& messages() const { return messages_; }
  const Message* lastMessage() const { return messages_.empty() ? nullptr : &messages_.back(); }
  void post(const std::string& text, Severity s = Severity::Info);
  double wallClock() const { return wall_; }
  // Accepted edits so far. A refusal shown beside its fields stays until the next accepted edit
  // (or another message), never on a timer: a layout that moves by itself moves a finger's target.
  long commits() const { return commits_; }
  bool unsuperseded(const Message& m) const { return m.commitsBefore == commits_; }
  long stepsTaken() const { return stepsTaken_; }

 private:
  // Applies `change` to copies of the document and run; if it succeeds and changed
  // anything, records the undo step, commits, and refreshes. `change` returns a Check whose
  // message (prefixed by `refusal`) is posted on failure.
  template <class F>
  bool edit(const char* label, EditKind kind, const char* refusal, F&& change);
  void commit(Document doc, ScenarioRun run, EditKind kind);
  void restore(const UndoEntry& e);
  void refresh();          // every derived result, from the document and the run
  void recordSample();     // plots, trace, CSV samples, lesson check: on simulated time
  bool stepOnce();
  void clearPlots();
  void detachLesson(Document& d);
  void restartLessonWatch();  // a new lesson or a restarted run: its watch from scratch
  LessonProgress lessonProgress() const { return {watch_, rrrWatch_, lessonCheck_}; }
  bool checkFollowsFrames() const;  // the lesson check is updated in refresh() too
  bool rrrLessonAttached() const;  // an attached lesson of the 3-RRR
  bool moveTo(const Vec2& target, DragMode how);
  Check restartFrom(Document& d, ScenarioRun& r) const;  // r's part of d's robot = the start of d
  std::int64_t robotStep() const { return doc_.setup.robot == Robot::Rrr ? run_.rrr.state.step : run_.state.step; }
  double robotDt() const { return doc_.setup.robot == Robot::Rrr ? doc_.setup.rrr.dt : doc_.setup.model.dt; }
  bool stepOnceRrr();
  void recordRrrSample();
  template <class F>
  bool rrrLiveEdit(const char* label, const char* refusal, F&& change);
  void refreshRrr();
  bool rrrApplyDrag(const rrr::DragResult& r, bool forward, const char* label);
  bool rrrSetStart(const char* label, const rrr::Pose& next, bool byPose, const rrr::Working& w);

  Document doc_;
  ScenarioRun run_;
  bool running_ = false;
  double stepDebt_ = 0.0;  // simulated seconds owed to the wall clock
  long runId_ = 0;         // changes when the plotted run stops being one continuous run

  // derived (refresh)
  Pose pose_;
  Branch branch_, labels_;
  Kinetostatics kin_;
  Ellipses ell_;
  StaticsResult statics_;
  ForwardSolutions fk_;
  InverseSolutions ik_;
  LociSet loci_;
  Design lociDesign_;
  long lociVersion_ = 0;
  Outputs out_;
  LessonWatch watch_;
  RrrLessonWatch rrrWatch_;  // the 3-RRR's lessons (rrr_lessons.hpp): the check of the robot's own run
  LessonCheck lessonCheck_;
  // derived, 3-RRR (refreshRrr)
  rrr::Pose rrrPose_;
  rrr::Working rrrWorking_{Sign::Plus, Sign::Plus, Sign::Plus}, rrrLabels_{};
  int rrrAssembly_ = -1;
  rrr::Kinetostatics rrrKin_;
  EllipsoidsN<3> rrrEll_;
  rrr::TranslationalEllipses rrrTrans_;
  rrr::Statics rrrStatics_;
  rrr::ForwardSolutions rrrFk_;
  rrr::InverseSolutions rrrIk_;
  rrr::SliceSet rrrWs_, rrrJs_;
  // zeros until the 3-RRR is first refreshed (Eigen leaves a vector it default-constructs unset)
  std::array<rrr::Vec3, 3> rrrSigmaScan_{rrr::Vec3::Zero(), rrr::Vec3::Zero(), rrr::Vec3::Zero()};
  rrr::Design rrrWsDesign_, rrrJsDesign_;
  double rrrWsPhi_ = 0.0, rrrJsTheta3_ = 0.0;
  bool rrrWsValid_ = false, rrrJsValid_ = false;
  long rrrSliceVersion_ = 0;
  double rrrSliceMs_ = 0.0;
  rrr::Outputs rrrOut_;

  // the record of the run (cleared by reset, design changes and restores to another run)
  Ring<PlotSample> plots_{ui::kPlotCapacity, ui::RingPolicy::Decimate};  // the whole run, thinned
  Ring<Vec2> trace_{ui::kTraceCapacity, ui::RingPolicy::Decimate};
  Ring<Outputs> samples_{ui::kCsvCapacity};
  std::int64_t lastSampleStep_ = -1;
  Ring<rrr::Outputs> rrrSamples_{ui::kCsvCapacity};  // the 3-RRR's run, at the plot period
  std::int64_t lastRrrSampleStep_ = -1;

  UndoStack undo_, redo_;
  bool gestureOpen_ = false, gestureRecorded_ = false;

  std::vector<Message> messages_;
  double wall_ = 0.0;
  long commits_ = 0;
  long stepsTaken_ = 0;
};

}  // namespace fivebar
