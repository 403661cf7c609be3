// The 3-RRR in the lab session (session.hpp, issues 15 and 16): switching robots, the 3-RRR's
// edits (design, drags, choice of solution, L; setpoint, wrench, dynamics, control), all
// validated through Session::edit so that undo, save → load and links reproduce them exactly
// (the run with them), and its derived results (refreshRrr). Its run is stepped in session.cpp
// on the one timeline (io/timeline.hpp), as the five-bar's.
// The document stores the pose as a file does: inverse drags as "pose" + "working" (closed-form
// IK gives it back bit for bit), forward drags as "theta" + "pose_guess" (the FK solution
// nearest the continued pose: the same assembly mode).
#include "session/session.hpp"

#include "io/timeline.hpp"
#include "session/session_edit.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace fivebar {

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(const rrr::Vec3& a, const rrr::Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

rrr::Working keptLabels(const rrr::Working& labels, const rrr::Working& fallback) {
  rrr::Working w = labels;
  for (int i = 0; i < 3; ++i)
    if (w[i] == Sign::Zero) w[i] = fallback[i] == Sign::Zero ? Sign::Plus : fallback[i];
  return w;
}

std::string workingText(const rrr::Working& w) {
  return std::string("(") + signSymbol(w[0]) + ", " + signSymbol(w[1]) + ", " + signSymbol(w[2]) + ")";
}

// Some reachable pose of a design that passed checkDesign: IK over a grid of positions and a
// few orientations (checkDesign found one at some φ, so this search ends on a real design).
bool findAnyRrrPose(const rrr::Design& d, double phiFirst, rrr::Pose& out, rrr::Working& w) {
  Vec2 lo = d.base[0], hi = d.base[0];
  for (int i = 0; i < 3; ++i) {
    const double r = d.l1[static_cast<std::size_t>(i)] + d.l2[static_cast<std::size_t>(i)];
    lo = lo.cwiseMin(d.base[static_cast<std::size_t>(i)] - Vec2(r, r));
    hi = hi.cwiseMax(d.base[static_cast<std::size_t>(i)] + Vec2(r, r));
  }
  constexpr int kGrid = 40, kTurns = 36;
  for (int t = 0; t <= kTurns; ++t) {
    const double phi = t == 0 ? phiFirst : -kPi + kTwoPi * (t - 1) / kTurns;
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; j <= kGrid; ++j) {
        const Vec2 p = lo + (hi - lo).cwiseProduct(Vec2(double(i) / kGrid, double(j) / kGrid));
        const rrr::InverseSolutions ik = rrr::solveInverse(d, rrr::Vec3(p.x(), p.y(), phi));
        if (ik.count > 0) {
          out = ik.pose[0];
          w = keptLabels(ik.working[0], {Sign::Plus, Sign::Plus, Sign::Plus});
          return true;
        }
      }
  }
  return false;
}

// Moving the robot by hand makes it hold the new position: no step-0 setpoint event (the
// initial state's setpoint is its θ).
void clearRrrStartSetpoint(RrrScenario& s) {
  std::vector<RrrEvent> kept;
  for (const RrrEvent& e : s.events) {
    RrrEvent k = e;
    if (rrrEventStep(s, e) <= 0) k.hasSetpoint = false;
    if (k.hasSetpoint || k.hasForce) kept.push_back(k);
  }
  s.events = kept;
}

// Events whose setpoint the design cannot assemble are dropped; returns how many.
std::size_t dropUnreachableRrrEvents(RrrScenario& s) {
  std::vector<RrrEvent> kept;
  for (const RrrEvent& e : s.events)
    if (!e.hasSetpoint || rrr::solveForward(s.design, e.setpoint).count > 0) kept.push_back(e);
  const std::size_t dropped = s.events.size() - kept.size();
  s.events = kept;
  return dropped;
}

// The last step-0 event that sets the setpoint (setpoint) or the wrench (!setpoint), or null.
RrrEvent* lastStartEvent(RrrScenario& s, bool setpoint, std::size_t& end) {
  RrrEvent* found = nullptr;
  end = 0;
  for (std::size_t i = 0; i < s.events.size() && rrrEventStep(s, s.events[i]) <= 0; ++i) {
    end = i + 1;
    if (setpoint ? s.events[i].hasSetpoint : s.events[i].hasForce) found = &s.events[i];
  }
  return found;
}

// θd at t = 0: the last step-0 setpoint event, or one added after the step-0 events.
void setRrrStartSetpoint(RrrScenario& s, const rrr::Vec3& sp) {
  std::size_t end = 0;
  RrrEvent* e = lastStartEvent(s, true, end);
  if (!e) {
    RrrEvent fresh;
    e = &*s.events.insert(s.events.begin() + static_cast<std::ptrdiff_t>(end), fresh);
  }
  e->hasSetpoint = true;
  e->setpoint = sp;
}

// The wrench at t = 0: the last step-0 event that sets it, else the file's "wrench".
void setRrrStartWrench(RrrScenario& s, const rrr::Vec3& w) {
  std::size_t end = 0;
  if (RrrEvent* e = lastStartEvent(s, false, end)) e->force = w;
  else s.wrench = w;
}

void setPoseStart(RrrScenario& s, const rrr::Pose& p, bool byPose, const rrr::Working& w) {
  if (byPose) {
    s.initial = RrrScenario::Initial::Pose;
    s.pose = p.x;
    s.working = w;
  } else {
    s.initial = RrrScenario::Initial::Theta;
    s.theta = p.q;
    s.hasGuess = true;
    s.poseGuess = p.x;
  }
}

}  // namespace

bool Session::setRobot(Robot r) {
  if (r == robot()) return true;
  running_ = false;
  const bool ok = edit("robot", EditKind::Setting, "robot not changed: ", [&](Document& doc, ScenarioRun&) {
    doc.setup.robot = r;
    const Lesson* l = doc.lesson.empty() ? nullptr : findAnyLesson(doc.lesson);
    if (l && l->scenario.robot != r) detachLesson(doc);  // a lesson checks its own robot's run
    RrrScenario probe = doc.setup.rrr;
    return resolveRrrStart(probe);
  });
  if (ok && r == Robot::Rrr) post("3-RRR: kinematics, Jacobians, singularities, statics and its control simulation (Start)");
  return ok;
}

bool Session::rrrSetStart(const char* label, const rrr::Pose& next, bool byPose, const rrr::Working& w) {
  return edit(label, EditKind::Restart, "", [&](Document& doc, ScenarioRun& r) {
    setPoseStart(doc.setup.rrr, next, byPose, w);
    clearRrrStartSetpoint(doc.setup.rrr);
    detachLesson(doc);
    return restartFrom(doc, r);  // resolves the new start
  });
}

bool Session::setRrrDesign(const rrr::Design& d) {
  const rrr::DesignCheck check = rrr::checkDesign(d);
  if (!check.ok) {
    post("design not applied: " + check.message, Severity::Error);
    return false;
  }
  if (d == rrrDesign()) return true;
  // Same θ in the nearest assembly mode, else the same pose in the same working modes, else anywhere.
  rrr::Pose next;
  bool byPose = false, found = false;
  rrr::Working w = rrrWorking_;
  const rrr::ForwardSolutions fk = rrr::solveForward(d, rrrPose_.q);
  double best = 1e300;
  for (int k = 0; k < fk.count; ++k) {
    const double gap = (fk.pose[k].x - rrrPose_.x).norm();
    if (gap < best) { best = gap; next = fk.pose[k]; found = true; }
  }
  if (!found) {
    const rrr::InverseSolutions ik = rrr::solveInverse(d, rrrPose_.x);
    for (int k = 0; k < ik.count && !found; ++k)
      if (keptLabels(ik.working[k], w) == w) { next = ik.pose[k]; found = byPose = true; }
  }
  if (!found) {
    if (!findAnyRrrPose(d, rrrPose_.x.z(), next, w)) {
      post("design not applied: no configuration of it could be found", Severity::Error);
      return false;
    }
    byPose = true;
  }
  std::size_t dropped = 0;
  const bool ok = edit("design", EditKind::Restart, "design not applied: ", [&](Document& doc, ScenarioRun& r) {
    doc.setup.rrr.design = d;
    setPoseStart(doc.setup.rrr, next, byPose, w);
    clearRrrStartSetpoint(doc.setup.rrr);
    dropped = dropUnreachableRrrEvents(doc.setup.rrr);
    detachLesson(doc);
    return restartFrom(doc, r);
  });
  if (ok && dropped > 0)
    post(std::to_string(dropped) + " event(s) of the timeline dropped: their setpoints are out of reach of this design",
         Severity::Warning);
  return ok;
}

void Session::resetRrrDesign() { setRrrDesign(rrr::Design{}); }

bool Session::rrrApplyDrag(const rrr::DragResult& r, bool forward, const char* label) {
  if (running_) {
    post("pause the control simulation to move the robot by hand", Severity::Warning);
    return false;
  }
  if (r.step.status == StepStatus::Unreachable || (r.fraction <= 0.0 && !r.reachedTarget)) {
    const std::string why = r.why();
    post("drag stopped at the edge: " + (why.empty() ? rrr::describe(r.step.reach) : why), Severity::Warning);
    return false;
  }
  const rrr::Working before = rrrWorking_;
  const rrr::Working w = forward ? keptLabels(rrr::workingOf(rrrDesign(), r.step.pose), before) : rrrWorking_;
  if (!rrrSetStart(label, r.step.pose, !forward, w)) return false;
  if (forward && r.step.status == StepStatus::CrossedSingularity && !(rrrWorking_ == before))
    post("crossed a serial singularity: working modes now " + workingText(rrrWorking_));
  if (!forward && r.step.parallelCrossed) post("crossed a parallel singularity (det A changed sign)");
  if (!r.reachedTarget) post("drag stopped at the edge: " + r.why(), Severity::Warning);
  return r.fraction > 0.0;
}

bool Session::rrrTranslate(const Vec2& p) {
  if (!p.allFinite()) { post("x, y must be finite numbers", Severity::Error); return false; }
  rrr::DragResult r;
  rrr::dragTranslate(rrrDesign(), rrrPose_, rrrWorking_, p, r);
  return rrrApplyDrag(r, false, "move platform");
}

bool Session::rrrRotate(double phi) {
  if (!std::isfinite(phi)) { post("φ must be a finite number", Severity::Error); return false; }
  rrr::DragResult r;
  rrr::dragRotate(rrrDesign(), rrrPose_, rrrWorking_, phi, r);
  return rrrApplyDrag(r, false, "rotate platform");
}

bool Session::rrrTurnInput(int leg, double theta) {
  if (leg < 1 || leg > 3 || !std::isfinite(theta)) { post("θ must be a finite number", Severity::Error); return false; }
  rrr::DragResult r;
  rrr::dragInput(rrrDesign(), rrrPose_, leg, theta, r);
  return rrrApplyDrag(r, true, "drag θ");
}

bool Session::rrrMoveInputs(const rrr::Vec3& q) {
  if (!q.allFinite()) { post("θ must be finite numbers", Severity::Error); return false; }
  rrr::DragResult r;
  rrr::dragFarthest(rrrDesign(), rrrPose_, rrrWorking_, rrr::DragMode::Forward, q, r);
  return rrrApplyDrag(r, true, "set θ");
}

bool Session::rrrMovePose(const rrr::Vec3& x) {
  if (!x.allFinite()) { post("x, y, φ must be finite numbers", Severity::Error); return false; }
  rrr::DragResult r;
  rrr::dragFarthest(rrrDesign(), rrrPose_, rrrWorking_, rrr::DragMode::Inverse, x, r);
  return rrrApplyDrag(r, false, "set pose");
}

bool Session::selectRrrAssembly(int k) {
  if (running_) { post("pause the control simulation first", Severity::Warning); return false; }
  if (k < 0 || k >= rrrFk_.count) {
    post("no such assembly mode here (" + std::to_string(rrrFk_.count) + " at these θ)", Severity::Warning);
    return false;
  }
  const rrr::Pose next = rrrFk_.pose[k];
  return rrrSetStart("assembly mode", next, false, keptLabels(rrrFk_.working[k], rrrWorking_));
}

bool Session::selectRrrWorking(const rrr::Working& w) {
  if (running_) { post("pause the control simulation first", Severity::Warning); return false; }
  for (int k = 0; k < rrrIk_.count; ++k) {
    if (!(keptLabels(rrrIk_.working[k], w) == w)) continue;
    return rrrSetStart("working modes", rrrIk_.pose[k], true, w);
  }
  post("no inverse solution with working modes " + workingText(w) + " here", Severity::Warning);
  return false;
}

bool Session::setCharacteristicLength(double L) {
  if (!(L >= kMinCharacteristicLength && L <= kMaxCharacteristicLength)) {
    post("L must be between 0.001 m and 10 m", Severity::Error);
    return false;
  }
  if (rrrSetup().L && sameBits(*rrrSetup().L, L)) return true;
  return edit("L", EditKind::Setting, "", [&](Document& doc, ScenarioRun&) {
    doc.setup.rrr.L = L;
    return Check{};
  });
}

bool Session::resetCharacteristicLength() {
  return edit("L", EditKind::Setting, "", [&](Document& doc, ScenarioRun&) {
    doc.setup.rrr.L.reset();
    return Check{};
  });
}

// An edit of the running experiment (Live): at t = 0 `change` edits the document and the run
// restarts from it; later it edits the run's state only (Reset forgets it). change(scenario,
// state, atStart) validates; as the five-bar's edits, it detaches a lesson's check.
template <class F>
bool Session::rrrLiveEdit(const char* label, const char* refusal, F&& change) {
  return edit(label, EditKind::Live, refusal, [&](Document& doc, ScenarioRun& r) {
    const bool atStart = r.rrr.state.step == 0;
    rrr::State st = r.rrr.state;
    const Check c = change(doc.setup.rrr, st, atStart);
    if (!c.ok) return c;
    detachLesson(doc);
    if (atStart) return restartFrom(doc, r);
    r.rrr.state = st;
    return Check{};
  });
}

bool Session::setRrrWrench(const rrr::Vec3& w) {
  if (!w.allFinite() || w.cwiseAbs().maxCoeff() > rrr::kMaxWrench) {
    post("wrench not applied: each component must be a finite number within ±1000 (N, N, N·m)", Severity::Error);
    return false;
  }
  if (sameBits(w, run_.rrr.state.wrench)) return true;
  return rrrLiveEdit("wrench", "wrench not applied: ", [&](RrrScenario& sc, rrr::State& st, bool atStart) {
    if (atStart) {
      setRrrStartWrench(sc, w);
      return Check{};
    }
    return rrr::setWrench(rrrModel(sc), st, w);
  });
}

bool Session::setRrrSetpoint(const rrr::Vec3& thetaD) {
  if (sameBits(thetaD, run_.rrr.state.setpoint)) return true;
  return rrrLiveEdit("setpoint", "setpoint not applied: ", [&](RrrScenario& sc, rrr::State& st, bool atStart) {
    const Check c = rrr::setSetpoint(rrrModel(sc), st, thetaD);  // finite, in range, FK-reachable
    if (c.ok && atStart) setRrrStartSetpoint(sc, thetaD);
    return c;
  });
}

bool Session::setRrrDynamics(const rrr::DynamicsParams& p) {
  if (p == rrrSetup().dynamics) return true;
  return rrrLiveEdit("dynamics", "dynamics not applied: ", [&](RrrScenario& sc, rrr::State& st, bool) {
    rrr::Model m = rrrModel(sc);
    m.dynamics = p;
    const Check c = rrr::checkModel(m);
    if (!c.ok) return c;
    sc.dynamics = p;
    st.tau = rrr::computeControlTorque(m, st.q, st.qd, st.integral, st.setpoint);  // τ of this state
    return Check{};
  });
}

bool Session::setRrrControl(const rrr::ControlParams& cp) {
  if (cp == rrrSetup().control) return true;
  return rrrLiveEdit("controller", "control not applied: ", [&](RrrScenario& sc, rrr::State& st, bool) {
    rrr::Model m = rrrModel(sc);
    m.control = cp;
    const Check c = rrr::checkModel(m);  // the law, gain ranges, and gains too stiff for dt
    if (!c.ok) return c;
    sc.control = cp;
    st.tau = rrr::computeControlTorque(m, st.q, st.qd, st.integral, st.setpoint);
    return Check{};
  });
}

void Session::refreshRrr() {
  RrrScenario s = doc_.setup.rrr;
  const rrr::State& st = run_.rrr.state;
  const bool started = st.step != 0;  // at t = 0 the configuration is shown exactly as the document gives it
  if (started) rrrPose_ = rrr::makePose(s.design, st.q.head<3>(), st.q.tail<3>());
  else if (resolveRrrStart(s).ok) rrrPose_ = s.start;  // the document is valid: always
  rrrOut_ = rrr::observe(rrrModel(s), st);
  const rrr::Design& d = s.design;
  rrrLabels_ = rrr::workingOf(d, rrrPose_);
  rrrWorking_ = s.initial == RrrScenario::Initial::Pose && !started ? keptLabels(s.working, rrrWorking_)
                                                                  : keptLabels(rrrLabels_, rrrWorking_);
  rrr::computeKinetostatics(d, rrrPose_, characteristicLength(s), rrrKin_);
  rrr::computeEllipsoids(rrrKin_, rrrEll_);
  for (std::size_t i = 0; i < kRrrLScan.size(); ++i) {
    rrr::Kinetostatics k;
    rrr::computeKinetostatics(d, rrrPose_, kRrrLScan[i] * rrrKin_.L, k);
    rrrSigmaScan_[i] = k.sigma;
  }
  rrr::computeTranslationalEllipses(rrrKin_, rrrTrans_);
  rrr::solveStatics(rrrKin_, st.wrench, rrrStatics_);  // the run's wrench (the document's at t = 0)
  rrrFk_ = rrr::solveForward(d, rrrPose_.q);
  rrrIk_ = rrr::solveInverse(d, rrrPose_.x);
  // a kinematic lesson (d) reads the shown pose at the L in use; a control lesson's check is
  // fed by the samples (recordRrrSample), here only for its first (checkFollowsFrames)
  if (rrrLessonAttached() && checkFollowsFrames()) lessonCheck_ = rrrWatch_.update(rrrModel(s), st, &rrrPose_, rrrKin_.L);
  rrrAssembly_ = -1;
  double best = 1e300;
  for (int k = 0; k < rrrFk_.count; ++k) {
    const double gap = (rrrFk_.pose[k].x - rrrPose_.x).norm();
    if (gap < best) { best = gap; rrrAssembly_ = k; }
  }
  // The slices follow φ and θ3; recomputed only when they (or the design) change — while the
  // run goes, only once they moved by kRrrSliceFollow (a few ms each: not at every frame);
  // paused, exactly (pause() refreshes).
  const double phi = rrrPose_.x.z(), theta3 = rrrPose_.q.z();
  auto moved = [&](double now, double then) {
    return running_ ? !(std::fabs(now - then) < kRrrSliceFollow) : !sameBits(now, then);
  };
  const auto t0 = std::chrono::steady_clock::now();
  bool changed = false;
  if (!rrrWsValid_ || !(d == rrrWsDesign_) || moved(phi, rrrWsPhi_)) {
    rrr::computeWorkspaceSlice(d, phi, rrrWs_);
    rrrWsDesign_ = d;
    rrrWsPhi_ = phi;
    rrrWsValid_ = changed = true;
  }
  if (!rrrJsValid_ || !(d == rrrJsDesign_) || moved(theta3, rrrJsTheta3_)) {
    rrr::computeJointSlice(d, theta3, rrrJs_);
    rrrJsDesign_ = d;
    rrrJsTheta3_ = theta3;
    rrrJsValid_ = changed = true;
  }
  if (changed) {
    ++rrrSliceVersion_;
    rrrSliceMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
}

}  // namespace fivebar
