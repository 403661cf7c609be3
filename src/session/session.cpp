// The lab session (session.hpp): edits of the document, the run on the one timeline
// (io/timeline.hpp), undo/redo by snapshots, and every derived result in refresh().
#include "session/session.hpp"

#include "io/timeline.hpp"
#include "session/session_edit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

namespace fivebar {

namespace {

bool sameBits(const Vec2& a, const Vec2& b) { return std::memcmp(a.data(), b.data(), 2 * sizeof(double)) == 0; }

// A kept label must never be Zero where something better is known.
Sign nonZeroOr(Sign now, Sign fallback) { return now == Sign::Zero ? fallback : now; }

// Some valid pose of a design: the centre of the workspace first, then a coarse search.
bool findAnyPose(const Design& d, Pose& out) {
  const double r1 = 0.5 * (std::fabs(d.l1 - d.l2) + d.l1 + d.l2);
  const Vec2 tries[] = {Vec2(0.5 * d.l5, 0.5 * r1), Vec2(0.5 * d.l5, r1), Vec2(0.0, r1),
                        Vec2(d.l5, r1), Vec2(0.5 * d.l5, 0.0)};
  for (const Vec2& p : tries) {
    const InverseSolutions ik = solveInverse(d, p);
    if (ik.count > 0) { out = ik.pose[0]; return true; }
  }
  for (int i = 0; i < 48; ++i)
    for (int j = 0; j < 48; ++j) {
      const ForwardSolutions fk = solveForward(d, Vec2(kTwoPi * i / 48, kTwoPi * j / 48));
      if (fk.count == 2) { out = fk.pose[0]; return true; }
    }
  return false;
}

// The initial state becomes `pose` at rest: P in the working modes when the student set P
// (inverse mode) and it reproduces the pose, else θ in its assembly mode. Every label is the
// pose's, or on a singularity (label 0) the tracked one of `b`, so the lab follows the same
// branch from there.
void setInitialPose(Scenario& s, const Pose& pose, const Branch& b, bool byPoint) {
  InitialState& in = s.initial;
  in.omega = Vec2::Zero();
  const bool wrapped = pose.q.x() >= 0.0 && pose.q.x() < kTwoPi && pose.q.y() >= 0.0 && pose.q.y() < kTwoPi;
  const Branch labels = branchOf(s.model.design, pose);
  in.assembly = nonZeroOr(labels.assembly, nonZeroOr(b.assembly, Sign::Plus));
  in.working1 = nonZeroOr(labels.working1, nonZeroOr(b.working1, Sign::Plus));
  in.working2 = nonZeroOr(labels.working2, nonZeroOr(b.working2, Sign::Plus));
  if (byPoint && wrapped && labels.working1 != Sign::Zero && labels.working2 != Sign::Zero) {
    in.kind = InitialState::Kind::Point;
    in.p = pose.p;
  } else {
    in.kind = InitialState::Kind::Angles;
    in.theta = pose.q;
  }
  completeInitialLabels(s);  // the labels of the pose the document gives (equal to pose's but
                             // for round-off near a singularity), as a file of it reads back
}

// Moving the robot by hand makes it hold the new position: no step-0 setpoint event.
void clearStartSetpoint(Scenario& s) {
  std::vector<Event> kept;
  for (const Event& e : s.events) {
    Event k = e;
    if (eventStep(s, e) <= 0) k.hasSetpoint = false;
    if (k.hasSetpoint || k.hasForce) kept.push_back(k);
  }
  s.events = kept;
}

// Events whose setpoint the design can no longer reach are dropped; returns how many.
std::size_t dropUnreachableEvents(Scenario& s, const State& probe) {
  std::vector<Event> kept;
  for (const Event& e : s.events) {
    State st = probe;
    if (!e.hasSetpoint || setSetpoint(s.model, st, e.setpoint).ok) kept.push_back(e);
  }
  const std::size_t dropped = s.events.size() - kept.size();
  s.events = kept;
  return dropped;
}

bool sameDynamics(const DynamicsParams& a, const DynamicsParams& b) {
  const Friction &f = a.friction, &g = b.friction;
  return a.mass == b.mass && f.A1 == g.A1 && f.A2 == g.A2 && f.B1 == g.B1 && f.B2 == g.B2 && f.P == g.P;
}

std::string timeText(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

}  // namespace

Session::Session() {
  completeInitialLabels(doc_.setup);
  ScenarioRun r;
  if (startFromInitial(doc_.setup, r).ok) run_ = r;
  RrrRun rr;
  if (startRrrFromInitial(doc_.setup.rrr, rr).ok) run_.rrr = rr;  // the 3-RRR's, ready for a switch
  recordSample();
  refresh();
}

void Session::post(const std::string& text, Severity s) {
  if (!messages_.empty() && messages_.back().text == text) {
    messages_.back().wallTime = wall_;  // the same message again: refresh, don't repeat
    messages_.back().commitsBefore = commits_;
    return;
  }
  messages_.push_back({text, s, wall_, commits_});
  if (messages_.size() > 64) messages_.erase(messages_.begin(), messages_.begin() + 32);
}

const Lesson* Session::lesson() const { return doc_.lesson.empty() ? nullptr : findAnyLesson(doc_.lesson); }

bool Session::rrrLessonAttached() const { return lessonAttached() && lesson()->scenario.robot == Robot::Rrr; }

// A kinematic lesson's check reads the shown pose, so it follows every change. A control
// lesson's follows the samples alone (recordSample), as `simulate --lesson` does, once it has
// its first: updated at a frame's end too, it saw a crossing at a step the frame rate set
// (t = 0.078 s instead of the sample's 0.08 s when the frames were slow).
bool Session::checkFollowsFrames() const { return lesson()->kinematic || lessonCheck_.text.empty(); }

void Session::restartLessonWatch() {
  const Lesson* l = lesson();
  const bool rrrLesson = l && l->scenario.robot == Robot::Rrr;
  watch_ = l && !rrrLesson ? LessonWatch(*l) : LessonWatch();
  rrrWatch_ = rrrLesson ? RrrLessonWatch(*l) : RrrLessonWatch();
  lessonCheck_ = LessonCheck{};
}

// ---- the edit machinery ------------------------------------------------------------------

Check Session::restartFrom(Document& d, ScenarioRun& r) const {
  if (d.setup.robot == Robot::Rrr) {
    RrrRun fresh;
    const Check c = startRrrFromInitial(d.setup.rrr, fresh);
    if (c.ok) r.rrr = fresh;
    return c;
  }
  ScenarioRun fresh;
  const Check c = startFromInitial(d.setup, fresh);
  if (c.ok) {
    r.state = fresh.state;
    r.nextEvent = fresh.nextEvent;
  }
  return c;
}

void Session::detachLesson(Document& d) { d.lessonAttached = false; }

void Session::commit(Document doc, ScenarioRun run, EditKind kind) {
  const bool lessonChanged = doc.lesson != doc_.lesson;
  ++commits_;
  doc_ = std::move(doc);
  run_ = std::move(run);
  if (kind == EditKind::Restart) {
    running_ = false;
    clearPlots();
    ++runId_;
    recordSample();
  }
  if (lessonChanged || kind == EditKind::Restart) restartLessonWatch();
  refresh();
}

void Session::beginGesture() {
  gestureOpen_ = true;
  gestureRecorded_ = false;
}

void Session::endGesture() { gestureOpen_ = gestureRecorded_ = false; }

void Session::restore(const UndoEntry& e) {
  const bool lessonChanged = e.document.lesson != doc_.lesson;
  doc_ = e.document;
  if (e.kind != EditKind::Setting) {
    running_ = false;
    if (e.runId == runId_ && e.run.rrr.state.step <= run_.rrr.state.step) {
      const double t = e.run.rrr.state.t;  // the 3-RRR's samples up to the restored moment
      Ring<rrr::Outputs> sm(rrrSamples_.capacity());
      for (std::size_t i = 0; i < rrrSamples_.size(); ++i)
        if (rrrSamples_[i].t <= t) sm.push(rrrSamples_[i]);
      rrrSamples_ = std::move(sm);
      lastRrrSampleStep_ = rrrSamples_.empty() ? -1 : std::llround(rrrSamples_.back().t / doc_.setup.rrr.dt);
    } else {
      rrrSamples_.clear();
      lastRrrSampleStep_ = -1;
    }
    if (e.runId == runId_ && e.run.state.step <= run_.state.step) {
      // An earlier moment of the plotted run: keep the plots up to it.
      const double t = e.run.state.t;
      Ring<PlotSample> p(plots_.capacity(), ui::RingPolicy::Decimate);
      Ring<Vec2> tr(trace_.capacity(), ui::RingPolicy::Decimate);  // the trace is the plots' θ
      for (std::size_t i = 0; i < plots_.size() && plots_[i].t <= t; ++i) {
        p.push(plots_[i]);
        tr.push(Vec2(plots_[i].theta[0], plots_[i].theta[1]));
      }
      Ring<Outputs> sm(samples_.capacity());
      for (std::size_t i = 0; i < samples_.size(); ++i)
        if (samples_[i].t <= t) sm.push(samples_[i]);
      plots_ = std::move(p);
      trace_ = std::move(tr);
      samples_ = std::move(sm);
      lastSampleStep_ = plots_.empty() ? -1 : std::llround(plots_.back().t / doc_.setup.model.dt);
    } else {
      plots_.clear();
      trace_.clear();
      samples_.clear();
      lastSampleStep_ = -1;
    }
    run_ = e.run;
    ++runId_;
    // the lesson's watch and check as they were at that moment of its run (a fresh watch
    // would forget a crossing before it); recordSample below leaves a sample it has seen
    watch_ = e.lesson.watch;
    rrrWatch_ = e.lesson.rrrWatch;
    lessonCheck_ = e.lesson.check;
    if (doc_.setup.robot == Robot::Rrr ? rrrSamples_.empty() : plots_.empty()) recordSample();
  } else if (lessonChanged) {
    restartLessonWatch();
  }
  refresh();
}

bool Session::undo() {
  if (undo_.empty()) {
    post("nothing to undo");
    return false;
  }
  UndoEntry e = undo_.pop();
  redo_.push({e.label, e.kind, doc_, run_, runId_, lessonProgress()});
  restore(e);
  post("undone: " + e.label + (e.kind == EditKind::Setting ? "" : " — paused at t = " + timeText(run_.state.t)));
  return true;
}

bool Session::redo() {
  if (redo_.empty()) {
    post("nothing to redo");
    return false;
  }
  UndoEntry e = redo_.pop();
  undo_.push({e.label, e.kind, doc_, run_, runId_, lessonProgress()});
  restore(e);
  post("redone: " + e.label + (e.kind == EditKind::Setting ? "" : " — paused at t = " + timeText(run_.state.t)));
  return true;
}

// ---- derived results ---------------------------------------------------------------------

void Session::refresh() {
  const Design& d = doc_.setup.model.design;
  if (lociVersion_ == 0 || !(d == lociDesign_)) {
    computeLoci(d, loci_);
    lociDesign_ = d;
    ++lociVersion_;
  }
  out_ = observe(doc_.setup.model, run_.state);
  // At t = 0 the configuration is shown exactly as the document gives it.
  if (run_.state.step != 0 || !initialPose(doc_.setup, pose_)) pose_ = out_.pose;
  labels_ = branchOf(d, pose_);
  const InitialState& in = doc_.setup.initial;
  branch_ = {nonZeroOr(labels_.assembly, in.assembly), nonZeroOr(labels_.working1, in.working1),
             nonZeroOr(labels_.working2, in.working2)};
  computeKinetostatics(d, pose_, kin_);
  computeEllipses(kin_, ell_);
  solveStatics(kin_, run_.state.force, statics_);
  fk_ = solveForward(d, pose_.q);
  ik_ = solveInverse(d, pose_.p);
  if (lessonAttached() && !rrrLessonAttached() && checkFollowsFrames())
    lessonCheck_ = watch_.update(doc_.setup.model, run_.state, &pose_);
  if (doc_.setup.robot == Robot::Rrr) refreshRrr();
}

void Session::clearPlots() {  // both robots' records: a restart may restart both runs (a load)
  plots_.clear();
  trace_.clear();
  samples_.clear();
  lastSampleStep_ = -1;
  rrrSamples_.clear();
  lastRrrSampleStep_ = -1;
}

void Session::recordRrrSample() {
  const RrrScenario& sc = doc_.setup.rrr;
  const rrr::State& s = run_.rrr.state;
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(ui::kPlotPeriod / sc.dt));
  if (lastRrrSampleStep_ >= 0 && s.step - lastRrrSampleStep_ < every && s.step >= lastRrrSampleStep_) return;
  lastRrrSampleStep_ = s.step;
  const rrr::Model m = rrrModel(sc);
  rrrSamples_.push(rrr::observe(m, s));
  // a control lesson's check on every sample, as `simulate --lesson` (a kinematic one reads the
  // shown pose: refreshRrr)
  if (rrrLessonAttached() && !lesson()->kinematic) lessonCheck_ = rrrWatch_.update(m, s, nullptr, characteristicLength(sc));
}

void Session::recordSample() {
  if (doc_.setup.robot == Robot::Rrr) {
    recordRrrSample();
    return;
  }
  const Model& m = doc_.setup.model;
  const State& s = run_.state;
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(ui::kPlotPeriod / m.dt));
  if (lastSampleStep_ >= 0 && s.step - lastSampleStep_ < every && s.step >= lastSampleStep_) return;
  lastSampleStep_ = s.step;
  PlotSample p;
  p.t = s.t;
  p.thetaD[0] = s.setpoint.x();
  p.thetaD[1] = s.setpoint.y();
  p.theta[0] = s.q[kTheta1];
  p.theta[1] = s.q[kTheta2];
  p.tau[0] = s.tau.x();
  p.tau[1] = s.tau.y();
  p.force[0] = s.force.x();  // the plots mark force changes
  p.force[1] = s.force.y();
  plots_.push(p);
  trace_.push(Vec2(s.q[kTheta1], s.q[kTheta2]));
  samples_.push(observe(m, s));
  if (lessonAttached() && !rrrLessonAttached()) lessonCheck_ = watch_.update(m, s, &pose_);
}

// ---- the run -----------------------------------------------------------------------------

bool Session::stepOnceRrr() {
  RrrScenario& sc = doc_.setup.rrr;
  if (run_.rrr.state.t >= kMaxDuration) {
    post("the run reached the longest duration a scenario holds (1e5 s): Reset to run again", Severity::Warning);
    running_ = false;
    return false;
  }
  const Check c = stepRrrRun(sc, rrrModel(sc), run_.rrr);
  if (!c.ok) {
    post("simulation stopped: " + c.message, Severity::Error);
    running_ = false;
    return false;
  }
  if (run_.rrr.state.step > totalRrrSteps(sc)) {  // the experiment is as long as it has run
    const std::int64_t every = rrrOutputEvery(sc);
    const std::int64_t n = (run_.rrr.state.step + every - 1) / every * every;
    sc.duration = std::min(kMaxDuration, static_cast<double>(n) * sc.dt);
  }
  ++stepsTaken_;
  recordRrrSample();
  return true;
}

bool Session::stepOnce() {
  if (doc_.setup.robot == Robot::Rrr) return stepOnceRrr();
  Scenario& sc = doc_.setup;
  if (run_.state.t >= kMaxDuration) {
    post("the run reached the longest duration a scenario holds (1e5 s): Reset to run again", Severity::Warning);
    running_ = false;
    return false;
  }
  const Check c = stepRun(sc, run_);
  if (!c.ok) {
    post("simulation stopped: " + c.message, Severity::Error);
    running_ = false;
    return false;
  }
  // The experiment is as long as it has run (the duration of a file saved now covers it).
  if (run_.state.step > totalSteps(sc)) {
    const std::int64_t every = outputEvery(sc);
    const std::int64_t n = (run_.state.step + every - 1) / every * every;
    sc.duration = std::min(kMaxDuration, static_cast<double>(n) * sc.model.dt);
  }
  ++stepsTaken_;
  recordSample();
  return true;
}

void Session::start() {
  running_ = true;
  stepDebt_ = 0.0;
}

void Session::pause() {
  if (!running_) return;
  running_ = false;
  if (doc_.setup.robot == Robot::Rrr) refreshRrr();  // its slices exact for the paused state
}

void Session::reset() {
  running_ = false;
  ScenarioRun r = run_;  // the other robot's run stays
  if (!restartFrom(doc_, r).ok) return;  // the document is valid: cannot happen
  run_ = r;
  clearPlots();
  ++runId_;
  watch_.reset();
  rrrWatch_.reset();
  lessonCheck_ = LessonCheck{};
  recordSample();
  refresh();
}

void Session::advance(double wallSeconds) {
  if (!(wallSeconds >= 0.0) || !std::isfinite(wallSeconds)) wallSeconds = 0.0;
  wall_ += wallSeconds;
  if (!running_) return;
  const double dt = robotDt();
  stepDebt_ += std::min(wallSeconds, kMaxFrameSeconds) * doc_.speed;
  long n = static_cast<long>(std::floor(stepDebt_ / dt));
  if (n > kMaxStepsPerFrame) { n = kMaxStepsPerFrame; stepDebt_ = 0.0; }
  else stepDebt_ -= static_cast<double>(n) * dt;
  for (long i = 0; i < n && running_; ++i) stepOnce();
  refresh();
}

bool Session::runUntil(double t) {
  if (!std::isfinite(t) || t < 0.0 || t > kMaxDuration) return false;
  const std::int64_t target = std::llround(t / robotDt());
  running_ = true;
  bool ok = true;
  while (ok && robotStep() < target) ok = stepOnce();
  running_ = false;
  refresh();
  return ok;
}

// ---- edits of the setup ------------------------------------------------------------------

bool Session::setDesign(const Design& d) {
  const DesignCheck check = checkDesign(d);
  if (!check.ok) {
    post("design not applied: " + check.message, Severity::Error);
    return false;
  }
  if (d == design()) return true;
  Model trial = model();
  trial.design = d;
  const Check mc = checkModel(trial);  // e.g. a bar so short that the dynamics get too stiff
  if (!mc.ok) {
    post("design not applied: " + mc.message, Severity::Error);
    return false;
  }
  // Re-solve the configuration on the same branch: same θ (FK), else same P (IK), else anywhere.
  Pose next;
  bool found = false;
  const ForwardSolutions fk = solveForward(d, pose_.q);
  for (int k = 0; k < fk.count && !found; ++k)
    if (fk.assembly[k] == branch_.assembly || fk.count == 1) { next = fk.pose[k]; found = true; }
  if (!found) {
    const InverseSolutions ik = solveInverse(d, pose_.p);
    for (int k = 0; k < ik.count && !found; ++k)
      if (ik.working1[k] == branch_.working1 && ik.working2[k] == branch_.working2) {
        next = ik.pose[k];
        next.q = Vec2(unwrapNear(next.q.x(), pose_.q.x()), unwrapNear(next.q.y(), pose_.q.y()));
        found = true;
      }
  }
  if (!found && !findAnyPose(d, next)) {
    post("design not applied: no configuration of it could be found", Severity::Error);
    return false;
  }
  std::size_t dropped = 0;
  const bool ok = edit("design", EditKind::Restart, "design not applied: ", [&](Document& doc, ScenarioRun& r) {
    Scenario& s = doc.setup;
    s.model.design = d;
    const Branch b = branchOf(d, next);
    setInitialPose(s, next, {nonZeroOr(b.assembly, branch_.assembly), b.working1, b.working2}, false);
    clearStartSetpoint(s);
    State probe;
    const Check c = initStateFromAngles(s.model, next.q, s.initial.assembly, Vec2::Zero(), probe);
    if (!c.ok) return c;
    dropped = dropUnreachableEvents(s, probe);
    detachLesson(doc);
    return restartFrom(doc, r);
  });
  if (ok && dropped > 0)
    post(std::to_string(dropped) + " event(s) of the timeline dropped: their setpoints are out of reach of this design",
         Severity::Warning);
  return ok;
}

void Session::resetDesign() { setDesign(Design{}); }

bool Session::setMode(KinematicsMode m) {
  return edit("mode", EditKind::Setting, "", [&](Document& doc, ScenarioRun&) {
    doc.mode = m;
    return Check{};
  });
}

bool Session::moveTo(const Vec2& target, DragMode how) {
  const bool forward = how == DragMode::Forward;
  if (!target.allFinite()) {
    post(forward ? "θ must be finite numbers" : "x, y must be finite numbers", Severity::Error);
    return false;
  }
  if (running_) {
    post("pause the control simulation to move the robot by hand", Severity::Warning);
    return false;
  }
  DragResult r;
  dragFarthest(design(), pose_, branch_, how, target, r);
  if (r.step.status == StepStatus::Unreachable) {
    post(describe(r.step.reach, forward), Severity::Warning);
    return false;
  }
  if (r.fraction <= 0.0 && !r.reachedTarget) {
    post("drag stopped at the edge: " + r.why(), Severity::Warning);
    return false;
  }
  const bool ok = edit(forward ? "drag θ" : "drag P", EditKind::Restart, "", [&](Document& doc, ScenarioRun& run) {
    setInitialPose(doc.setup, r.step.pose, r.step.branch, !forward);
    clearStartSetpoint(doc.setup);
    detachLesson(doc);
    return restartFrom(doc, run);
  });
  if (!ok) return false;
  if (forward && (r.step.working1Changed || r.step.working2Changed)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "crossed a serial singularity: working modes now (%s, %s)",
                  signSymbol(branch_.working1), signSymbol(branch_.working2));
    post(buf);
  }
  if (!forward && r.step.assemblyChanged)
    post(std::string("crossed a parallel singularity: assembly mode now ") + signSymbol(branch_.assembly));
  if (!r.reachedTarget) post("drag stopped at the edge: " + r.why(), Severity::Warning);
  return r.fraction > 0.0;
}

bool Session::moveInputs(const Vec2& q) { return moveTo(q, DragMode::Forward); }
bool Session::moveOutput(const Vec2& p) { return moveTo(p, DragMode::Inverse); }

bool Session::selectAssembly(Sign s) {
  if (running_) { post("pause the control simulation first", Severity::Warning); return false; }
  for (int k = 0; k < fk_.count; ++k) {
    if (fk_.assembly[k] != s) continue;
    const Pose next = fk_.pose[k];
    return edit("assembly mode", EditKind::Restart, "", [&](Document& doc, ScenarioRun& r) {
      setInitialPose(doc.setup, next, {s, Sign::Plus, Sign::Plus}, false);
      clearStartSetpoint(doc.setup);
      detachLesson(doc);
      return restartFrom(doc, r);
    });
  }
  post(std::string("no forward solution with assembly mode ") + signSymbol(s) + " here", Severity::Warning);
  return false;
}

bool Session::selectWorking(Sign w1, Sign w2) {
  if (running_) { post("pause the control simulation first", Severity::Warning); return false; }
  for (int k = 0; k < ik_.count; ++k) {
    if (ik_.working1[k] != w1 || ik_.working2[k] != w2) continue;
    const Pose next = ik_.pose[k];  // θ in [0, 2π): P in these working modes is stored exactly
    return edit("working modes", EditKind::Restart, "", [&](Document& doc, ScenarioRun& r) {
      setInitialPose(doc.setup, next, {branch_.assembly, w1, w2}, true);
      clearStartSetpoint(doc.setup);
      detachLesson(doc);
      return restartFrom(doc, r);
    });
  }
  post(std::string("no inverse solution with working modes (") + signSymbol(w1) + ", " + signSymbol(w2) + ") here",
       Severity::Warning);
  return false;
}

bool Session::setDynamics(const DynamicsParams& p) {
  return edit("dynamics", EditKind::Live, "dynamics not applied: ", [&](Document& doc, ScenarioRun& r) {
    Model m = doc.setup.model;
    State s = r.state;
    const Check c = fivebar::setDynamics(m, s, p);
    if (!c.ok) return c;
    if (sameDynamics(m.dynamics, doc.setup.model.dynamics)) return Check{};  // the same values: no edit
    doc.setup.model = m;
    detachLesson(doc);
    if (r.state.step == 0) return restartFrom(doc, r);
    r.state = s;
    return Check{};
  });
}

bool Session::setControl(const ControlParams& cp) {
  if (cp == model().control) return true;
  return edit("controller", EditKind::Live, "control not applied: ", [&](Document& doc, ScenarioRun& r) {
    Model m = doc.setup.model;
    State s = r.state;
    const Check c = fivebar::setControl(m, s, cp);
    if (!c.ok) return c;
    doc.setup.model = m;
    detachLesson(doc);
    if (r.state.step == 0) return restartFrom(doc, r);
    r.state = s;
    return Check{};
  });
}

bool Session::setSetpoint(const Vec2& thetaD) {
  if (sameBits(thetaD, run_.state.setpoint)) return true;
  return edit("setpoint", EditKind::Live, "setpoint not applied: ", [&](Document& doc, ScenarioRun& r) {
    State s = r.state;
    const Check c = fivebar::setSetpoint(doc.setup.model, s, thetaD);
    if (!c.ok) return c;
    detachLesson(doc);
    if (r.state.step == 0) {  // the start of the experiment: part of the document
      setStartSetpoint(doc.setup, thetaD);
      return restartFrom(doc, r);
    }
    r.state = s;
    return Check{};
  });
}

bool Session::setForce(const Vec2& f) {
  if (sameBits(f, run_.state.force)) return true;
  return edit("force", EditKind::Live, "force not applied: ", [&](Document& doc, ScenarioRun& r) {
    State s = r.state;
    const Check c = fivebar::setForce(doc.setup.model, s, f);
    if (!c.ok) return c;
    detachLesson(doc);
    if (r.state.step == 0) {
      setStartForce(doc.setup, f);
      return restartFrom(doc, r);
    }
    r.state = s;
    return Check{};
  });
}

bool Session::setSpeed(double s) {
  if (!std::isfinite(s) || s < kMinSpeed || s > kMaxSpeed) {
    post("speed must be between 0.05× and 20×", Severity::Error);
    return false;
  }
  return edit("speed", EditKind::Setting, "", [&](Document& doc, ScenarioRun&) {
    doc.speed = s;
    return Check{};
  });
}

// ---- lessons, files, links ---------------------------------------------------------------

bool Session::load(const Scenario& s, const std::string& label, LabSettings* display) {
  std::vector<std::string> ignored;
  LabSettings lab = readLabSettings(s.lab, ignored);
  for (const std::string& why : ignored) post("scenario: " + why, Severity::Warning);
  if (lab.speed && !(*lab.speed >= kMinSpeed && *lab.speed <= kMaxSpeed)) {
    post("scenario: lab.speed ignored (must be between 0.05 and 20)", Severity::Warning);
    lab.speed.reset();
  }
  if (lab.lesson && !findAnyLesson(*lab.lesson)) {
    post("scenario: lab.lesson ignored (no lesson '" + *lab.lesson + "')", Severity::Warning);
    lab.lesson.reset();
  }
  const Check valid = validateScenario(s);
  if (!valid.ok) {
    post("scenario not loaded: " + valid.message, Severity::Error);
    return false;
  }
  const bool ok = edit(label.c_str(), EditKind::Restart, "scenario not loaded: ", [&](Document& doc, ScenarioRun& r) {
    doc.setup = s;
    doc.setup.lab.clear();
    doc.setup.run.reset();
    completeInitialLabels(doc.setup);  // as a file of it reads back
    if (lab.mode) doc.mode = *lab.mode == "inverse" ? KinematicsMode::Inverse : KinematicsMode::Forward;
    if (lab.speed) doc.speed = *lab.speed;
    doc.lesson = lab.lesson.value_or("");
    doc.lessonAttached = !doc.lesson.empty() && lab.lessonAttached.value_or(true);
    // Both robots start from the file's setup (the other robot's part has its defaults); the
    // file's run snapshot, if any, is the run of its robot.
    ScenarioRun fresh;
    Check c = startFromInitial(doc.setup, fresh);
    if (!c.ok) return c;
    c = startRrrFromInitial(doc.setup.rrr, fresh.rrr);
    if (!c.ok) return c;
    if (s.run && s.robot == Robot::Rrr) fresh.rrr = s.run->rrr;
    if (s.run && s.robot == Robot::FiveBar) {
      fresh.state = s.run->state;
      fresh.nextEvent = s.run->nextEvent;
    }
    r = fresh;
    return Check{};
  });
  if (!ok) return false;
  running_ = lab.running.value_or(false);
  stepDebt_ = 0.0;
  if (display) *display = lab;
  return true;
}

Scenario Session::save(const LabSettings& display) const {
  Scenario s = doc_.setup;
  LabSettings lab = display;
  lab.mode = modeName(doc_.mode);
  lab.speed = doc_.speed;
  lab.running = running_;
  if (!doc_.lesson.empty()) {
    lab.lesson = doc_.lesson;
    lab.lessonAttached = doc_.lessonAttached;
  }
  s.lab = writeLabSettings(lab);
  // The run snapshot of the robot the file holds, when that run is not at its start.
  ScenarioRun snapshot;  // the other robot's part keeps its defaults, as a parsed file's does
  if (doc_.setup.robot == Robot::Rrr) {
    RrrRun start;
    snapshot.rrr = run_.rrr;
    if (!startRrrFromInitial(doc_.setup.rrr, start).ok || start != run_.rrr) s.run = snapshot;
  } else {
    ScenarioRun start;
    snapshot.state = run_.state;
    snapshot.nextEvent = run_.nextEvent;
    if (!startFromInitial(doc_.setup, start).ok || start.state != run_.state || start.nextEvent != run_.nextEvent)
      s.run = snapshot;
  }
  return s;
}

bool Session::startLesson(const std::string& id) {
  const Lesson* l = findAnyLesson(id);  // either robot's: the lesson's file switches the robot
  if (!l) {
    post("no lesson '" + id + "'", Severity::Error);
    return false;
  }
  Scenario s = l->scenario;
  std::vector<std::string> ignored;
  LabSettings lab = readLabSettings(s.lab, ignored);
  lab.lesson = l->id;
  lab.lessonAttached = true;
  s.lab = writeLabSettings(lab);
  if (!load(s, "start lesson", nullptr)) return false;
  post("lesson: " + l->title);
  return true;
}

bool Session::restartLesson() {
  if (doc_.lesson.empty()) {
    post("no lesson to restart", Severity::Warning);
    return false;
  }
  return startLesson(doc_.lesson);
}

bool Session::closeLesson() {
  if (doc_.lesson.empty()) return false;
  const bool ok = edit("close lesson", EditKind::Live, "", [&](Document& doc, ScenarioRun& r) {
    Scenario& s = doc.setup;
    if (s.robot == Robot::Rrr) {  // a 3-RRR lesson: the same rule on its timeline
      std::vector<RrrEvent> kept;
      for (const RrrEvent& e : s.rrr.events)
        if (rrrEventStep(s.rrr, e) <= 0) kept.push_back(e);
      s.rrr.events = kept;
      r.rrr.nextEvent = std::min(r.rrr.nextEvent, kept.size());
    } else {
      std::vector<Event> kept;
      for (const Event& e : s.events)
        if (eventStep(s, e) <= 0) kept.push_back(e);  // the start stays; the timeline goes
      s.events = kept;
      r.nextEvent = kept.size();
    }
    doc.lesson.clear();
    doc.lessonAttached = false;
    return Check{};
  });
  if (ok) post("lesson closed: its timeline and check are removed");
  return ok;
}

}  // namespace fivebar
