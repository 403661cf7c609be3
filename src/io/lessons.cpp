// The lesson catalogue (lessons.hpp) and the live checks.
//   Fig. 2a/3/4: kinetostatics of the shown pose (proximities = sines of bar angles).
//   Fig. 6: |τ| and |θ − θd| under the force (statics (4): τ = −Jᵀf = 0 for f ∈ ker Jᵀ).
//   Fig. 7: distance of τ to the torque line τ = τ0 + s d of (15)/(16), from solveStatics at
//           the setpoint pose and the current force.
//   Fig. 8: |τ| over time; statics at the setpoint is NotResistible.
//   Crossings: sign changes of det A (assembly mode) / det B (working modes) between updates.
#include "io/lessons.hpp"

#include "io/lab_settings.hpp"

#include "fivebar/kinetostatics.hpp"
#include "fivebar/loci.hpp"
#include "fivebar/statics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace fivebar {

namespace {


// Section IV's chosen points and experiment timing.
constexpr double kSerialTheta1 = 0.4;        // rad, Fig. 4 / 6
constexpr double kSerialTheta2Near = 3.2636; // rad, which root (the paper's rounded value)
constexpr double kParallelTheta1 = 1.3508;   // rad, Fig. 3 / 7 / 8
constexpr double kParallelTheta2Near = 3.6883;
constexpr double kPaperForce = 10.0;         // N
constexpr double kUnbalancedFx = -3.6381;    // N, Fig. 8
constexpr double kSerialForceAt = 60.0;      // s: settled by then (test_paper_experiments)
constexpr double kParallelForceAt = 100.0;   // s
constexpr double kControlSpeed = 10.0;       // simulated s per wall s in the app
constexpr double kCrossingSpeed = 0.25;      // slow motion for the 1 s crossings

std::string signText(Sign s) { return signSymbol(s); }
int sgn(double v) { return (v > 0.0) - (v < 0.0); }

std::string labJson(const char* mode, const char* tab, bool running, double speed, bool plots) {
  LabSettings l;
  l.mode = mode;
  l.tab = tab;
  l.running = running;
  if (speed > 0.0) l.speed = speed;
  l.showEllipses = true;
  l.showPlots = plots;
  return writeLabSettings(l);  // compact: exactly what parseScenario keeps, so round trips are exact
}

Scenario kinematicScenario(const Vec2& theta, const char* mode, const char* tab) {
  Scenario s;
  s.initial.kind = InitialState::Kind::Angles;
  s.initial.theta = theta;
  s.initial.assembly = Sign::Plus;
  s.duration = 1.0;
  s.outputDt = 0.01;
  s.lab = labJson(mode, tab, false, 0.0, false);
  return s;
}

Scenario controlScenario(const Vec2& setpoint, double forceAt, const Vec2& force, double duration,
                         double outputDt) {
  Scenario s;  // paper defaults: design, masses, friction, PI-D 10/1/2, start (1.2, 2.0) "+"
  Event sp;
  sp.t = 0.0;
  sp.hasSetpoint = true;
  sp.setpoint = setpoint;
  Event f;
  f.t = forceAt;
  f.hasForce = true;
  f.force = force;
  s.events = {sp, f};
  s.duration = duration;
  s.outputDt = outputDt;
  s.lab = labJson("forward", "Control", true, kControlSpeed, true);
  return s;
}

std::vector<Lesson> buildLessons() {
  const Design d;
  double t2s = kSerialTheta2Near, t2p = kParallelTheta2Near;
  singularTheta2(d, kSerialTheta1, LocusKind::Serial, 1, Alignment::Extended, kSerialTheta2Near, t2s);
  singularTheta2(d, kParallelTheta1, LocusKind::Parallel, 0, Alignment::Extended, kParallelTheta2Near, t2p);
  const Vec2 qs(kSerialTheta1, t2s), qp(kParallelTheta1, t2p);
  const double phi = barAngle(d, qp);  // eq. (12)
  const Vec2 fSerial = -kPaperForce * unit(kSerialTheta1);
  const Vec2 fAlong = kPaperForce * unit(phi);
  const Vec2 fOff(kUnbalancedFx, fAlong.y());

  std::vector<Lesson> v;
  auto add = [&](const char* id, const char* title, const char* watch, LessonGoal goal, bool kinematic,
                 Scenario s, double forceAt, const char* text) {
    Lesson l;
    l.id = id;
    l.title = title;
    l.watch = watch;
    l.goal = goal;
    l.kinematic = kinematic;
    l.scenario = std::move(s);
    l.forceTime = forceAt;
    l.text = text;
    v.push_back(std::move(l));
  };

  add("fig2a-regular", "Fig. 2a — a regular configuration", "all four ellipses are proper ellipses",
      LessonGoal::Regular, true, kinematicScenario(Vec2(1.2, 2.0), "forward", "Kinematics"), 0.0,
      "The robot at θ1 = 1.2 rad, θ2 = 2.0 rad, away from every singularity. Drag the point ROBOT "
      "in the θ1–θ2 plane (or bar l1 or l4) and watch the four ellipses: near this point all of "
      "them keep two nonzero semi-axes, so the robot can move P in every direction and resists "
      "any force with finite torques. In the Jacobian tab both det A and det B are nonzero. The "
      "check turns false when you come close to a singularity curve.");
  add("fig3-parallel-inverse", "Fig. 3 — a parallel singularity (inverse kinematics)",
      "det A = 0", LessonGoal::ParallelSingular, true,
      kinematicScenario(qp, "inverse", "Jacobian"), 0.0,
      "θ1 = 1.3508 rad with θ2 on the parallel singularity curve: bars l2 and l3 are aligned. "
      "The force ellipse E_f and the input-velocity ellipse E_q̇ have collapsed into segments, "
      "E_ẋ and E_τ have become infinitely large. E_f lies along the aligned bars: only forces "
      "along them can be resisted (P1f), and P can move across them even with l1 and l4 locked "
      "(P1v). In the Jacobian tab det A = 0, so J = −A⁻¹B does not exist. Drag P away and back "
      "onto the curve.");
  add("fig4-serial-forward", "Fig. 4 — a serial singularity (forward kinematics)", "det B = 0",
      LessonGoal::SerialSingular, true, kinematicScenario(qs, "forward", "Kinematics"), 0.0,
      "θ1 = 0.4 rad with θ2 on the serial singularity curve: the chain A1B1P is fully "
      "extended. Now E_ẋ and E_τ are segments and E_q̇, E_f are infinitely large. P cannot move "
      "along the extended chain (S2v), and a force along the chain is resisted with zero "
      "torque (S2f): the next lesson shows it under control. In the Jacobian tab det B = 0.");
  add("fig6-serial-force", "Fig. 6 — a force resisted with zero torque (serial singularity)",
      "τ → 0", LessonGoal::ZeroTorque, false,
      controlScenario(qs, kSerialForceAt, fSerial, 120.0, 0.01), kSerialForceAt,
      "The PI-D controllers take the robot to the serial singularity of Fig. 4 (θ1 = 0.4 rad, "
      "chain A1B1P extended). At t = 60 s a force of 10 N pushes P along the extended chain, "
      "towards the inside of the workspace: f = −10 (cos 0.4, sin 0.4) N. Watch the torque "
      "plots: after a small disturbance the robot is back at the setpoint and both torques go "
      "to zero — the structure itself carries the force (property S2f).");
  add("fig7-parallel-force", "Fig. 7 — a force along the aligned bars (parallel singularity)",
      "τ settles on the torque line", LessonGoal::TorqueLine, false,
      controlScenario(qp, kParallelForceAt, fAlong, 300.0, 0.01), kParallelForceAt,
      "The controllers take the robot to the parallel singularity of Fig. 3 (θ1 = 1.3508 rad, "
      "bars l2 and l3 aligned at angle φ of eq. 12). At t = 100 s a force of 10 N along the "
      "bars is applied. The robot is disturbed, comes back, and the torques settle at constant "
      "values. At a parallel singularity these are not unique: every τ on the line of eq. (16) "
      "balances the force. Which point of the line you reach depends on the history.");
  add("fig8-parallel-unbalanced", "Fig. 8 — a force across the aligned bars cannot be balanced",
      "|τ| keeps growing", LessonGoal::TorqueGrows, false,
      controlScenario(qp, kParallelForceAt, fOff, 500.0, 0.1), kParallelForceAt,
      "The same parallel singularity, but at t = 100 s the force has fx = −3.6381 N instead of "
      "−6.6381 N, so it is no longer along the bars. No finite torque balances it at the "
      "setpoint (P1f). Watch θ creep towards the setpoint without ever reaching it, while "
      "both torques keep growing without settling.");

  Scenario cp;  // tests/scenarios/crossing_parallel.json: passive, ω = (1, −1) from (1.2, 2.0)
  cp.model.control.type = ControlType::None;
  cp.initial.omega = Vec2(1.0, -1.0);
  cp.duration = 1.0;
  cp.outputDt = 0.001;
  cp.lab = labJson("forward", "Control", true, kCrossingSpeed, true);
  add("cross-parallel", "Crossing a parallel singularity: the assembly mode changes",
      "the assembly mode changes", LessonGoal::AssemblyChange, false, cp, 0.0,
      "No control: the robot is thrown with input velocities (1, −1) rad/s and moves freely. "
      "Watch |B1B2| grow until bars l2 and l3 are aligned (|B1B2| = l2 + l3): the robot passes "
      "the parallel singularity and comes out in the other assembly mode. The dynamics carry it "
      "through; a pure kinematic simulation could not choose the branch there.");

  Scenario cs;  // tests/scenarios/crossing_serial.json: PI-D to (1.0, 2.8)
  Event e;
  e.t = 0.0;
  e.hasSetpoint = true;
  e.setpoint = Vec2(1.0, 2.8);
  cs.events = {e};
  cs.duration = 5.0;
  cs.outputDt = 0.001;
  cs.lab = labJson("forward", "Control", true, kCrossingSpeed, true);
  add("cross-serial", "Crossing a serial singularity: a working mode changes",
      "a working mode changes", LessonGoal::WorkingChange, false, cs, 0.0,
      "The controllers move the robot from (1.2, 2.0) to the setpoint (1.0, 2.8). On the way "
      "leg A2B2P passes its fully extended position: its elbow flips and the working mode of "
      "leg 2 changes from + to −. det B changes sign there, while the motion stays smooth.");
  return v;
}

// Pose of the setpoint nearest to `near` (FK has 1 solution on the parallel singularity).
bool setpointPose(const Design& d, const Vec2& setpoint, const Vec2& near, Pose& out) {
  const ForwardSolutions fk = solveForward(d, setpoint);
  if (fk.count == 0) return false;
  int best = 0;
  for (int i = 1; i < fk.count; ++i)
    if ((fk.pose[i].p - near).squaredNorm() < (fk.pose[best].p - near).squaredNorm()) best = i;
  out = fk.pose[best];
  return true;
}

std::string fmt(double v, int digits = 4) { return formatLessonNumber(v, digits); }
std::string vec(const Vec2& v) { return "(" + fmt(v.x()) + ", " + fmt(v.y()) + ")"; }
LessonCheck done(bool holds, std::string text) {
  if (holds) text += " ✓";
  return {holds, std::move(text)};
}

}  // namespace

std::string formatLessonNumber(double v, int digits) {
  if (!std::isfinite(v)) return "not finite";
  if (v == 0.0) return "0";
  digits = std::clamp(digits, 1, 17);
  const double a = std::fabs(v);
  char buf[64];
  if (a >= 1e-3 && a < 1e5) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);  // e.g. 3.100e-05
  std::string s(buf);
  const std::size_t e = s.find('e');
  std::string mant = s.substr(0, e);
  if (mant.find('.') != std::string::npos) {  // 3.100 → 3.1, 8.000 → 8
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  int exp = std::atoi(s.c_str() + e + 1);
  static const char* const sup[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = mant + "·10";
  if (exp < 0) { out += "⁻"; exp = -exp; }
  const std::string digitsText = std::to_string(exp);
  for (char c : digitsText) out += sup[c - '0'];
  return out;
}

const std::vector<Lesson>& lessons() {
  static const std::vector<Lesson> all = [] {
    std::vector<Lesson> ls = buildLessons();
    for (Lesson& l : ls) completeInitialLabels(l.scenario);  // as a file of it reads back
    return ls;
  }();
  return all;
}

const Lesson* findLesson(const std::string& id) {
  for (const Lesson& l : lessons())
    if (l.id == id) return &l;
  return nullptr;
}

std::string lessonIds() {
  std::string s;
  for (const Lesson& l : lessons()) s += (s.empty() ? "" : ", ") + l.id;
  return s;
}

LessonWatch::LessonWatch(const Lesson& lesson) : lesson_(&lesson) {}

void LessonWatch::reset() {
  started_ = false;
  lastT_ = 0.0;
  crossings_ = 0;
  crossingT_ = 0.0;
  lastDetA_ = lastDetB_ = 0.0;
  history_.clear();
}

LessonCheck LessonWatch::update(const Model& m, const State& s, const Pose* shownPose) {
  if (!lesson_) return {false, "no lesson"};
  if (lesson_->scenario.robot != Robot::FiveBar || lesson_->goal == LessonGoal::UnitsLength)
    return {false, "a 3-RRR lesson: its check reads the 3-RRR's run"};
  if (started_ && s.t < lastT_) reset();
  const Outputs o = observe(m, s);
  const Design& d = m.design;
  const bool first = !started_;
  if (first) {
    started_ = true;
    first_ = o.branch;
    lastDetA_ = o.detA;
    lastDetB_ = o.detB;
  }
  lastT_ = s.t;

  switch (lesson_->goal) {
    case LessonGoal::Regular:
    case LessonGoal::ParallelSingular:
    case LessonGoal::SerialSingular: {
      const Pose& pose = shownPose ? *shownPose : o.pose;
      Kinetostatics k;
      computeKinetostatics(d, pose, k);
      const double par = k.parallelProximity, ser = k.serialProximityMin;
      if (!pose.q.allFinite() || !pose.p.allFinite()) return {false, "the pose is not finite"};
      if (lesson_->goal == LessonGoal::Regular) {
        const bool holds = par >= kLessonRegularProximity && ser >= kLessonRegularProximity;
        return done(holds, std::string(holds ? "regular: " : "near a singularity: ") +
                               "det A = " + fmt(k.m.detA) + " m², det B = " + fmt(k.m.detB) +
                               " m⁴/rad²; sin∠(l2, l3) = " + fmt(par, 3) + ", sin∠ legs = " +
                               fmt(k.serialProximity[0], 3) + ", " + fmt(k.serialProximity[1], 3) +
                               (holds ? " (all ≥ 0.1)" : " (need all ≥ 0.1)"));
      }
      if (lesson_->goal == LessonGoal::ParallelSingular) {
        const bool holds = par <= kLessonSingularProximity;
        return done(holds, std::string(holds ? "det A = 0: the robot is at a parallel singularity"
                                             : "not at a parallel singularity") +
                               " (det A = " + fmt(k.m.detA) + " m², sin∠(l2, l3) = " + fmt(par, 3) +
                               ", φ = " + fmt(barAngle(d, pose.q), 5) + " rad)");
      }
      const int leg = k.serialProximity[0] <= k.serialProximity[1] ? 1 : 2;
      const bool holds = ser <= kLessonSingularProximity;
      return done(holds, std::string(holds ? "det B = 0: the robot is at a serial singularity"
                                           : "not at a serial singularity") +
                             " (det B = " + fmt(k.m.detB) + " m⁴/rad², leg " + std::to_string(leg) +
                             (holds ? " extended or folded" : "") + ": sin∠ = " + fmt(ser, 3) + ")");
    }

    case LessonGoal::ZeroTorque:
    case LessonGoal::TorqueLine:
    case LessonGoal::TorqueGrows: {
      if (!s.tau.allFinite() || !s.q.allFinite()) return {false, "the simulation is not finite"};
      const double tau = s.tau.norm();
      const double err = (o.setpoint - o.theta).norm();
      if (s.force.norm() == 0.0) {
        history_.clear();
        return {false, "no force yet (it comes at t = " + fmt(lesson_->forceTime) + " s); t = " +
                           fmt(s.t) + " s, |θ − θd| = " + fmt(err, 2) + " rad, |τ| = " + fmt(tau, 3) +
                           " N·m"};
      }
      if (lesson_->goal == LessonGoal::ZeroTorque) {
        const bool holds = tau < kLessonZeroTorque && err < kLessonReturnTol;
        return done(holds, std::string(holds ? "τ → 0: " : "τ not yet 0: ") + "|τ| = " + fmt(tau, 2) +
                               " N·m, |θ − θd| = " + fmt(err, 2) + " rad" +
                               (holds ? "" : " (need |τ| < 10⁻⁴ N·m, |θ − θd| < 10⁻⁴ rad)"));
      }
      Pose sp;
      if (!setpointPose(d, s.setpoint, o.pose.p, sp)) return {false, "the setpoint is unreachable"};
      Kinetostatics k;
      computeKinetostatics(d, sp, k);
      StaticsResult st;
      solveStatics(k, s.force, st);
      if (lesson_->goal == LessonGoal::TorqueLine) {
        if (st.result == StaticsCase::Unique)
          return {false, "the setpoint is not a parallel singularity: one torque balances f, τ = " +
                             vec(st.tau) + " N·m; now τ = " + vec(s.tau) + " N·m"};
        if (st.result == StaticsCase::NotResistible)
          return {false, "f is not along the aligned bars (off by " + fmt(st.residual, 2) +
                             " of |f|): no torque balances it"};
        const Vec2 r = s.tau - st.tau;
        const double dist = (r - r.dot(st.lineDir) * st.lineDir).norm();
        const bool holds = dist < kLessonTorqueLineTol && err < kLessonReturnTol;
        const std::string line = st.hasSlope ? "τ2 = " + fmt(st.slope, 5) + "·τ1 " +
                                                   (st.intercept < 0 ? "− " : "+ ") +
                                                   fmt(std::fabs(st.intercept), 4)
                                             : "τ1 = " + fmt(st.tau.x(), 4);
        return done(holds, std::string(holds ? "τ on the line " : "τ not yet on the line ") + line +
                               ": distance " + fmt(dist, 2) + " N·m, τ = " + vec(s.tau) +
                               " N·m, |θ − θd| = " + fmt(err, 2) + " rad");
      }
      // TorqueGrows: remember |τ| every kLessonHistoryDt of simulated time after the force.
      if (history_.empty() || s.t >= history_.back().t + kLessonHistoryDt) {
        if (history_.size() >= kLessonHistoryMax) history_.erase(history_.begin());
        history_.push_back({s.t, tau});
      }
      const double since = s.t - history_.front().t;
      const std::string statics = st.result == StaticsCase::NotResistible
                                      ? "no τ balances f at the setpoint"
                                      : "f can be balanced at the setpoint";
      if (since < kLessonTransient + 2.0 * kLessonGrowthWindow)
        return {false, "|τ| = " + fmt(tau, 4) + " N·m, |θ − θd| = " + fmt(err, 3) + " rad; " + statics +
                           "; growth is judged from t = " +
                           fmt(history_.front().t + kLessonTransient + 2.0 * kLessonGrowthWindow) + " s"};
      auto tauAt = [&](double t) {  // the remembered sample nearest before t
        const Sample* best = &history_.front();
        for (const Sample& x : history_)
          if (x.t <= t) best = &x;
        return best->tau;
      };
      const double t1 = tauAt(s.t - 2.0 * kLessonGrowthWindow), t2 = tauAt(s.t - kLessonGrowthWindow);
      const bool grows = t1 < t2 && t2 < tau;
      const bool holds = grows && err > kLessonNeverReachedTol && st.result == StaticsCase::NotResistible;
      return done(holds, std::string(grows ? "|τ| keeps growing: " : "|τ| is not growing: ") + fmt(t1, 4) +
                             " → " + fmt(t2, 4) + " → " + fmt(tau, 4) + " N·m over the last " +
                             fmt(2.0 * kLessonGrowthWindow) + " s; |θ − θd| = " + fmt(err, 3) +
                             " rad, not reached; " + statics);
    }

    case LessonGoal::AssemblyChange:
    case LessonGoal::WorkingChange: {
      const bool assembly = lesson_->goal == LessonGoal::AssemblyChange;
      const double det = assembly ? o.detA : o.detB;
      double& last = assembly ? lastDetA_ : lastDetB_;
      if (!first && sgn(det) != 0 && sgn(last) != 0 && sgn(det) != sgn(last)) {
        if (crossings_ == 0) crossingT_ = s.t;
        ++crossings_;
      }
      if (sgn(det) != 0) last = det;
      last_ = o.branch;
      const std::string when = crossings_ > 0 ? " at t ≈ " + fmt(crossingT_) + " s" : "";
      const std::string times = crossings_ > 1 ? " (" + std::to_string(crossings_) + " crossings)" : "";
      if (assembly) {
        const double b1b2 = (o.pose.b2 - o.pose.b1).norm();
        const std::string bars = "|B1B2| = " + fmt(b1b2) + " m, l2 + l3 = " + fmt(d.l2 + d.l3) + " m";
        if (crossings_ > 0)
          return done(true, "assembly mode changed " + signText(first_.assembly) + " → " +
                                signText(o.branch.assembly) + when + times + ": det A changed sign; " + bars);
        return {false, "assembly mode " + signText(o.branch.assembly) + ", det A = " + fmt(o.detA) +
                           " m²; " + bars};
      }
      const std::string modes0 = "(" + signText(first_.working1) + ", " + signText(first_.working2) + ")";
      const std::string modes = "(" + signText(o.branch.working1) + ", " + signText(o.branch.working2) + ")";
      if (crossings_ > 0)
        return done(true, "working modes changed " + modes0 + " → " + modes + when + times +
                              ": det B changed sign");
      Kinetostatics k;
      computeKinetostatics(d, o.pose, k);
      return {false, "working modes " + modes + ", det B = " + fmt(o.detB) + " m⁴/rad²; sin∠ legs = " +
                         fmt(k.serialProximity[0], 3) + ", " + fmt(k.serialProximity[1], 3)};
    }

    case LessonGoal::UnitsLength:
      break;  // 3-RRR only, answered above
  }
  return {false, "unknown lesson goal"};
}

}  // namespace fivebar
