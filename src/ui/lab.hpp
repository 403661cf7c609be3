// The lab's state and the actions a student takes on it, without any drawing:
// input (a drag, a slider, a button) → an action here → core computation → the panels
// read the results. Every action validates first; on bad input it returns false, leaves
// the state as it was and posts a message saying why.
#pragma once

#include "fivebar/continuation.hpp"
#include "fivebar/design.hpp"
#include "fivebar/ellipses.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/kinetostatics.hpp"
#include "fivebar/loci.hpp"
#include "fivebar/simulation.hpp"
#include "fivebar/statics.hpp"
#include "io/scenario.hpp"
#include "ui/history.hpp"

#include <string>
#include <vector>

namespace fivebar::ui {

enum class KinematicsMode { Forward, Inverse };
const char* modeName(KinematicsMode m);  // "forward" / "inverse"

enum class Severity { Info, Warning, Error };
struct Message {
  std::string text;
  Severity severity = Severity::Info;
  double wallTime = 0.0;  // s, Lab::wallClock() when posted
};

constexpr double kMinSpeed = 0.05;         // simulated s per wall s
constexpr double kMaxSpeed = 20.0;
constexpr int kMaxStepsPerFrame = 20000;   // catch-up cap: a stalled tab never freezes
constexpr double kMaxFrameSeconds = 0.25;  // wall time taken into account per frame

class Lab {
 public:
  Lab();

  // ---- design and kinematics -------------------------------------------------------
  bool setDesign(const Design& d);   // keeps the last valid design when d is impossible
  void resetDesign();                // the paper's defaults
  void setMode(KinematicsMode m);
  // FK mode: move the inputs toward q on the current branch (drag the ROBOT point or a
  // link, or type θ). Stops at the edge of the branch and says why. False if it did not move.
  bool moveInputs(const Vec2& q);
  // IK mode: move P toward p on the current working modes.
  bool moveOutput(const Vec2& p);
  // Switch to another solution: FK mode picks the assembly mode, IK mode the working modes.
  bool selectAssembly(Sign s);
  bool selectWorking(Sign w1, Sign w2);

  // ---- dynamics and control ----------------------------------------------------------
  bool setDynamics(const DynamicsParams& p);
  bool setControl(const ControlParams& c);
  bool setSetpoint(const Vec2& thetaD);
  bool setForce(const Vec2& f);
  bool setSpeed(double simSecondsPerWallSecond);
  void start();   // begins (or resumes) the control simulation from the current pose
  void pause();
  void togglePause() { running_ ? pause() : start(); }
  void reset();   // back to the pose the simulation started from, time 0
  // Advances the simulation by wall time × speed in fixed steps (capped catch-up),
  // plays scenario events due, and refreshes every derived result.
  void advance(double wallSeconds);
  // Runs the simulation (not the wall clock) until simulated time t (headless render).
  bool runUntil(double t);

  // Loads a validated scenario (design, dynamics, control, initial state, events).
  bool loadScenario(const Scenario& s);

  // ---- results, read by the panels ---------------------------------------------------
  const Design& design() const { return design_; }
  KinematicsMode mode() const { return mode_; }
  const Pose& pose() const { return pose_; }
  const Branch& branch() const { return branch_; }      // tracked labels
  const Branch& poseLabels() const { return labels_; }  // labels of pose() (Zero on a singularity)
  const Kinetostatics& kinetostatics() const { return kin_; }
  const Ellipses& ellipses() const { return ell_; }
  const StaticsResult& statics() const { return statics_; }  // for the current force
  const LociSet& loci() const { return loci_; }
  long lociVersion() const { return lociVersion_; }
  const ForwardSolutions& forwardSolutions() const { return fk_; }
  const InverseSolutions& inverseSolutions() const { return ik_; }

  const Model& model() const { return model_; }
  const State& simState() const { return sim_; }
  const Outputs& simOutputs() const { return out_; }
  bool running() const { return running_; }
  bool simulationActive() const { return simActive_; }  // started and not reset
  double speed() const { return speed_; }
  const Vec2& setpoint() const { return sim_.setpoint; }
  const Vec2& force() const { return sim_.force; }
  double simTime() const { return sim_.t; }
  const Ring<PlotSample>& plots() const { return plots_; }
  const Ring<Vec2>& trace() const { return trace_; }
  const Ring<Outputs>& samples() const { return samples_; }  // for the CSV export

  const std::vector<Message>& messages() const { return messages_; }
  const Message* lastMessage() const { return messages_.empty() ? nullptr : &messages_.back(); }
  void post(const std::string& text, Severity s = Severity::Info);
  double wallClock() const { return wall_; }
  long stepsTaken() const { return stepsTaken_; }

 private:
  void refreshDerived();   // kinetostatics, ellipses, statics, other solutions
  void recomputeLoci();
  bool syncSimulationToPose(bool holdPose);  // kinematic pose → a resting simulation state
  void recordSample();
  bool stepOnce();

  Design design_;
  KinematicsMode mode_ = KinematicsMode::Forward;
  Pose pose_;
  Branch branch_, labels_;
  Kinetostatics kin_;
  Ellipses ell_;
  StaticsResult statics_;
  ForwardSolutions fk_;
  InverseSolutions ik_;
  LociSet loci_;
  long lociVersion_ = 0;

  Model model_;
  State sim_, simStart_;
  Outputs out_;
  bool running_ = false, simActive_ = false;
  double speed_ = 1.0;
  double stepDebt_ = 0.0;   // simulated seconds owed to the wall clock
  std::vector<Event> events_;  // scenario timeline still to play (sorted)
  std::size_t nextEvent_ = 0;
  Ring<PlotSample> plots_{kPlotCapacity, RingPolicy::Decimate};  // the whole run (issue 13)
  Ring<Vec2> trace_{kTraceCapacity, RingPolicy::Decimate};
  Ring<Outputs> samples_{kCsvCapacity};
  std::int64_t lastSampleStep_ = -1;

  std::vector<Message> messages_;
  double wall_ = 0.0;
  long stepsTaken_ = 0;
};

}  // namespace fivebar::ui
