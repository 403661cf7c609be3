#include "ui/lab.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {

const char* signWord(Sign s) { return s == Sign::Plus ? "+" : (s == Sign::Minus ? "−" : "0"); }

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// A kept label must never be Zero: on a singularity keep the one we came with.
Sign keepNonZero(Sign now, Sign before) { return now == Sign::Zero ? before : now; }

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

}  // namespace

const char* modeName(KinematicsMode m) { return m == KinematicsMode::Forward ? "forward" : "inverse"; }

Lab::Lab() {
  const ForwardSolutions fk = solveForward(design_, Vec2(1.2, 2.0));
  pose_ = fk.pose[0];
  branch_ = labels_ = branchOf(design_, pose_);
  model_.design = design_;
  recomputeLoci();
  syncSimulationToPose(true);
  refreshDerived();
}

void Lab::post(const std::string& text, Severity s) {
  if (!messages_.empty() && messages_.back().text == text) {
    messages_.back().wallTime = wall_;  // the same message again: refresh, don't repeat
    return;
  }
  messages_.push_back({text, s, wall_});
  if (messages_.size() > 64) messages_.erase(messages_.begin(), messages_.begin() + 32);
}

void Lab::recomputeLoci() {
  computeLoci(design_, loci_);
  ++lociVersion_;
}

void Lab::refreshDerived() {
  labels_ = branchOf(design_, pose_);
  computeKinetostatics(design_, pose_, kin_);
  computeEllipses(kin_, ell_);
  solveStatics(kin_, sim_.force, statics_);
  fk_ = solveForward(design_, pose_.q);
  ik_ = solveInverse(design_, pose_.p);
}

bool Lab::syncSimulationToPose(bool holdPose) {
  // Moving the robot by hand makes it hold the new position; Start keeps the chosen setpoint.
  const Vec2 keepSetpoint = holdPose ? pose_.q : sim_.setpoint;
  const Vec2 keepForce = sim_.force;
  State s;
  const Sign asm_ = labels_.assembly == Sign::Zero ? branch_.assembly : labels_.assembly;
  const Check c = initStateFromAngles(model_, pose_.q, asm_, Vec2::Zero(), s);
  if (!c.ok) {
    post("cannot start the simulation here: " + c.message, Severity::Error);
    return false;
  }
  sim_ = s;
  fivebar::setSetpoint(model_, sim_, keepSetpoint);  // may fail if unreachable now: keeps θ
  fivebar::setForce(model_, sim_, keepForce);
  out_ = observe(model_, sim_);
  return true;
}

// ---- design and kinematics ------------------------------------------------------------

bool Lab::setDesign(const Design& d) {
  const DesignCheck check = checkDesign(d);
  if (!check.ok) {
    post("design not applied: " + check.message, Severity::Error);
    return false;
  }
  if (d == design_) return true;
  Model trial = model_;
  trial.design = d;
  const Check mc = checkModel(trial);  // e.g. a bar so short that the dynamics get too stiff
  if (!mc.ok) {
    post("design not applied: " + mc.message, Severity::Error);
    return false;
  }
  // Re-solve the configuration on the same branch: same q (FK), else same P (IK), else anywhere.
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
  design_ = d;
  model_.design = d;
  pose_ = next;
  const Branch b = branchOf(d, pose_);
  branch_ = {keepNonZero(b.assembly, branch_.assembly), keepNonZero(b.working1, branch_.working1),
             keepNonZero(b.working2, branch_.working2)};
  running_ = simActive_ = false;
  recomputeLoci();
  syncSimulationToPose(true);
  refreshDerived();
  return true;
}

void Lab::resetDesign() { setDesign(Design{}); }

void Lab::setMode(KinematicsMode m) { mode_ = m; }

bool Lab::moveInputs(const Vec2& q) {
  if (!finite(q)) { post("θ must be finite numbers", Severity::Error); return false; }
  if (running_) { post("pause the control simulation to move the robot by hand", Severity::Warning); return false; }
  DragResult r;
  dragFarthest(design_, pose_, branch_, DragMode::Forward, q, r);
  if (r.step.status == StepStatus::Unreachable) {
    post(describe(r.step.reach, true), Severity::Warning);
    return false;
  }
  simActive_ = false;
  pose_ = r.step.pose;
  branch_ = r.step.branch;
  if (r.step.working1Changed || r.step.working2Changed) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "crossed a serial singularity: working modes now (%s, %s)",
                  signWord(branch_.working1), signWord(branch_.working2));
    post(buf);
  }
  if (!r.reachedTarget) post("drag stopped at the edge: " + r.why(), Severity::Warning);
  syncSimulationToPose(true);
  refreshDerived();
  return r.fraction > 0.0;
}

bool Lab::moveOutput(const Vec2& p) {
  if (!finite(p)) { post("x, y must be finite numbers", Severity::Error); return false; }
  if (running_) { post("pause the control simulation to move the robot by hand", Severity::Warning); return false; }
  DragResult r;
  dragFarthest(design_, pose_, branch_, DragMode::Inverse, p, r);
  if (r.step.status == StepStatus::Unreachable) {
    post(describe(r.step.reach, false), Severity::Warning);
    return false;
  }
  simActive_ = false;
  pose_ = r.step.pose;
  branch_ = r.step.branch;
  if (r.step.assemblyChanged) {
    post(std::string("crossed a parallel singularity: assembly mode now ") + signWord(branch_.assembly));
  }
  if (!r.reachedTarget) post("drag stopped at the edge: " + r.why(), Severity::Warning);
  syncSimulationToPose(true);
  refreshDerived();
  return r.fraction > 0.0;
}

bool Lab::selectAssembly(Sign s) {
  if (running_) { post("pause the control simulation first", Severity::Warning); return false; }
  for (int k = 0; k < fk_.count; ++k) {
    if (fk_.assembly[k] == s) {
      simActive_ = false;
      pose_ = fk_.pose[k];
      const Branch b = branchOf(design_, pose_);
      branch_ = {s, keepNonZero(b.working1, branch_.working1), keepNonZero(b.working2, branch_.working2)};
      syncSimulationToPose(true);
      refreshDerived();
      return true;
    }
  }
  post(std::string("no forward solution with assembly mode ") + signWord(s) + " here", Severity::Warning);
  return false;
}

bool Lab::selectWorking(Sign w1, Sign w2) {
  if (running_) { post("pause the control simulation first", Severity::Warning); return false; }
  for (int k = 0; k < ik_.count; ++k) {
    if (ik_.working1[k] == w1 && ik_.working2[k] == w2) {
      simActive_ = false;
      Pose next = ik_.pose[k];
      next.q = Vec2(unwrapNear(next.q.x(), pose_.q.x()), unwrapNear(next.q.y(), pose_.q.y()));
      pose_ = next;
      const Branch b = branchOf(design_, pose_);
      branch_ = {keepNonZero(b.assembly, branch_.assembly), w1, w2};
      syncSimulationToPose(true);
      refreshDerived();
      return true;
    }
  }
  post(std::string("no inverse solution with working modes (") + signWord(w1) + ", " + signWord(w2) + ") here",
       Severity::Warning);
  return false;
}

// ---- dynamics and control -------------------------------------------------------------

bool Lab::setDynamics(const DynamicsParams& p) {
  const Check c = fivebar::setDynamics(model_, sim_, p);
  if (!c.ok) { post("dynamics not applied: " + c.message, Severity::Error); return false; }
  return true;
}

bool Lab::setControl(const ControlParams& cp) {
  const Check c = fivebar::setControl(model_, sim_, cp);
  if (!c.ok) { post("control not applied: " + c.message, Severity::Error); return false; }
  return true;
}

bool Lab::setSetpoint(const Vec2& thetaD) {
  const Check c = fivebar::setSetpoint(model_, sim_, thetaD);
  if (!c.ok) { post("setpoint not applied: " + c.message, Severity::Error); return false; }
  if (!simActive_) simStart_.setpoint = sim_.setpoint;
  return true;
}

bool Lab::setForce(const Vec2& f) {
  const Check c = fivebar::setForce(model_, sim_, f);
  if (!c.ok) { post("force not applied: " + c.message, Severity::Error); return false; }
  solveStatics(kin_, sim_.force, statics_);
  return true;
}

bool Lab::setSpeed(double s) {
  if (!std::isfinite(s) || s < kMinSpeed || s > kMaxSpeed) {
    post("speed must be between 0.05× and 20×", Severity::Error);
    return false;
  }
  speed_ = s;
  return true;
}

void Lab::start() {
  if (!simActive_) {
    if (!syncSimulationToPose(false)) return;  // the message says why; nothing runs
    simStart_ = sim_;
    plots_.clear();
    trace_.clear();
    samples_.clear();
    lastSampleStep_ = -1;
    simActive_ = true;
    recordSample();
  }
  running_ = true;
  stepDebt_ = 0.0;
}

void Lab::pause() { running_ = false; }

void Lab::reset() {
  running_ = false;
  if (!simActive_) return;
  sim_ = simStart_;
  nextEvent_ = 0;
  plots_.clear();
  trace_.clear();
  samples_.clear();
  lastSampleStep_ = -1;
  out_ = observe(model_, sim_);
  pose_ = out_.pose;
  simActive_ = false;
  refreshDerived();
}

bool Lab::stepOnce() {
  while (nextEvent_ < events_.size() &&
         std::llround(events_[nextEvent_].t / model_.dt) <= sim_.step) {
    const Event& e = events_[nextEvent_++];
    if (e.hasSetpoint) fivebar::setSetpoint(model_, sim_, e.setpoint);
    if (e.hasForce) fivebar::setForce(model_, sim_, e.force);
  }
  const fivebar::StepResult r = step(model_, sim_);
  if (!r.ok) {
    post(std::string("simulation stopped: ") + r.reason, Severity::Error);
    running_ = false;
    return false;
  }
  ++stepsTaken_;
  recordSample();
  return true;
}

void Lab::recordSample() {
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(kPlotPeriod / model_.dt));
  if (lastSampleStep_ >= 0 && sim_.step - lastSampleStep_ < every) return;
  lastSampleStep_ = sim_.step;
  PlotSample p;
  p.t = sim_.t;
  p.thetaD[0] = sim_.setpoint.x();
  p.thetaD[1] = sim_.setpoint.y();
  p.theta[0] = sim_.q[kTheta1];
  p.theta[1] = sim_.q[kTheta2];
  p.tau[0] = sim_.tau.x();
  p.tau[1] = sim_.tau.y();
  p.force[0] = sim_.force.x();  // issue 13: the plots mark force changes
  p.force[1] = sim_.force.y();
  plots_.push(p);
  trace_.push(Vec2(sim_.q[kTheta1], sim_.q[kTheta2]));
  samples_.push(observe(model_, sim_));
}

void Lab::advance(double wallSeconds) {
  if (!(wallSeconds >= 0.0) || !std::isfinite(wallSeconds)) wallSeconds = 0.0;
  wall_ += wallSeconds;
  if (!running_) return;
  stepDebt_ += std::min(wallSeconds, kMaxFrameSeconds) * speed_;
  long n = static_cast<long>(std::floor(stepDebt_ / model_.dt));
  if (n > kMaxStepsPerFrame) { n = kMaxStepsPerFrame; stepDebt_ = 0.0; }
  else stepDebt_ -= static_cast<double>(n) * model_.dt;
  for (long i = 0; i < n && running_; ++i) stepOnce();
  out_ = observe(model_, sim_);
  pose_ = out_.pose;
  const Branch b = out_.branch;
  branch_ = {keepNonZero(b.assembly, branch_.assembly), keepNonZero(b.working1, branch_.working1),
             keepNonZero(b.working2, branch_.working2)};
  refreshDerived();
}

bool Lab::runUntil(double t) {
  if (!std::isfinite(t) || t < 0.0) return false;
  if (!simActive_) start();
  running_ = true;
  const std::int64_t target = std::llround(t / model_.dt);
  while (sim_.step < target)
    if (!stepOnce()) return false;
  running_ = false;
  out_ = observe(model_, sim_);
  pose_ = out_.pose;
  branch_ = out_.branch;
  refreshDerived();
  return true;
}

bool Lab::loadScenario(const Scenario& s) {
  const DesignCheck dc = checkDesign(s.model.design);
  if (!dc.ok) { post("scenario not loaded: " + dc.message, Severity::Error); return false; }
  State st;
  const InitialState& in = s.initial;
  const Check c = in.kind == InitialState::Kind::Angles
                      ? initStateFromAngles(s.model, in.theta, in.assembly, in.omega, st)
                      : initStateFromPoint(s.model, in.p, in.working1, in.working2, in.omega, st);
  if (!c.ok) { post("scenario not loaded: " + c.message, Severity::Error); return false; }
  const bool newDesign = s.model.design != design_;
  model_ = s.model;
  design_ = s.model.design;
  sim_ = simStart_ = st;
  events_ = s.events;
  nextEvent_ = 0;
  plots_.clear();
  trace_.clear();
  samples_.clear();
  lastSampleStep_ = -1;
  running_ = false;
  simActive_ = true;
  // Events at t = 0 take effect at once (the setpoint shows before Start).
  while (nextEvent_ < events_.size() && std::llround(events_[nextEvent_].t / model_.dt) <= 0) {
    const Event& e = events_[nextEvent_++];
    if (e.hasSetpoint) fivebar::setSetpoint(model_, sim_, e.setpoint);
    if (e.hasForce) fivebar::setForce(model_, sim_, e.force);
  }
  simStart_ = sim_;
  simStart_.setpoint = sim_.setpoint;
  out_ = observe(model_, sim_);
  // Show the configuration exactly as the file gives it (θ via FK, or P via IK), not as
  // the simulation's bar angles reproduce it to rounding; the two agree to ~1e-16 m.
  pose_ = out_.pose;
  if (in.kind == InitialState::Kind::Angles) {
    const ForwardSolutions fk = solveForward(design_, in.theta);
    for (int k = 0; k < fk.count; ++k)
      if (fk.count == 1 || fk.assembly[k] == in.assembly) { pose_ = fk.pose[k]; break; }
  } else {
    const InverseSolutions ik = solveInverse(design_, in.p);
    for (int k = 0; k < ik.count; ++k)
      if (ik.working1[k] == in.working1 && ik.working2[k] == in.working2) { pose_ = ik.pose[k]; break; }
  }
  branch_ = branchOf(design_, pose_);
  if (branch_.assembly == Sign::Zero) branch_.assembly = in.kind == InitialState::Kind::Angles ? in.assembly : Sign::Plus;
  if (in.kind == InitialState::Kind::Point) {
    if (branch_.working1 == Sign::Zero) branch_.working1 = in.working1;
    if (branch_.working2 == Sign::Zero) branch_.working2 = in.working2;
  }
  if (newDesign) recomputeLoci();
  recordSample();
  refreshDerived();
  return true;
}

}  // namespace fivebar::ui
