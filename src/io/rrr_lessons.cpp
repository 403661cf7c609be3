// The 3-RRR lesson catalogue (rrr_lessons.hpp): four scenarios built from the core's singular
// poses. Serial (a): the vertex of the workspace slice's arc "leg 1 stretched" (φ = 0) nearest
// the home position, so |C1 − A1| = l1 + l2 to round-off; IK labels leg 1 Zero. Parallel (b,
// c): the vertex of the slice's det A = 0 curve of working modes + + + nearest home (refined
// onto det A = 0 by the slice); solveStatics gives the instant centre O there. Each control
// lesson starts AT its singular setpoint (an exact pose, Initial::Pose) and applies the force
// at kForceAt, so the runs stay short (the five-bar's first settles 60–100 s under control).
#include "io/rrr_lessons.hpp"

#include "io/lab_settings.hpp"
#include "io/scenario.hpp"

#include "fivebar/rrr/kinetostatics.hpp"
#include "fivebar/rrr/slices.hpp"

#include <utility>

namespace fivebar {

namespace {

using rrr::Vec3;

constexpr double kForceAt = 2.0;           // s: the robot rests on the setpoint before it
constexpr double kSerialForce = 10.0;      // N, (a), the paper's magnitude
constexpr double kParallelForce = 5.0;     // N, (b), (c)
constexpr double kSerialDuration = 10.0;   // s
constexpr double kParallelDuration = 60.0; // s: (b) is back within 10⁻⁴ rad after ≈ 48 s
constexpr double kOutputDt = 0.01;         // s
constexpr double kControlSpeed = 5.0;      // simulated s per wall s in the app

std::string labJson(const char* tab, bool running) {
  LabSettings l;
  l.mode = "forward";
  l.tab = tab;
  l.running = running;
  if (running) l.speed = kControlSpeed;
  l.showEllipses = true;
  l.showPlots = running;
  return writeLabSettings(l);
}

// The slice vertex nearest `near` on the curves of one kind: serial = leg `leg` stretched,
// parallel = working modes `w`.
bool nearestVertex(const rrr::SliceSet& ss, LocusKind kind, int leg, const rrr::Working& w, const Vec2& near,
                   Vec2& out) {
  double best = -1.0;
  for (const rrr::SliceCurve& c : ss.curves) {
    if (c.kind != kind) continue;
    if (kind == LocusKind::Serial && (c.leg != leg || c.alignment != Alignment::Extended)) continue;
    if (kind == LocusKind::Parallel && c.working != w) continue;
    for (std::uint32_t i = c.begin; i < c.begin + c.count; ++i) {
      const double dist = (ss.points[i] - near).norm();
      if (best < 0.0 || dist < best) {
        best = dist;
        out = ss.points[i];
      }
    }
  }
  return best >= 0.0;
}

// The IK solution at x whose labels match w (a Zero label matches either sign).
bool poseIn(const rrr::Design& d, const Vec3& x, const rrr::Working& w, rrr::Pose& out) {
  const rrr::InverseSolutions ik = rrr::solveInverse(d, x);
  for (int k = 0; k < ik.count; ++k) {
    bool match = true;
    for (int i = 0; i < 3; ++i) match = match && (ik.working[k][i] == Sign::Zero || ik.working[k][i] == w[i]);
    if (match) {
      out = ik.pose[k];
      return true;
    }
  }
  return false;
}

// The wrench at the platform origin p of a force F whose line passes through c.
Vec3 wrenchOfForce(const Vec3& pose, const Vec2& c, const Vec2& F) {
  return Vec3(F.x(), F.y(), cross(c - pose.head<2>(), F));
}

// A scenario that starts at `pose` (its working modes `w`), holds it as the setpoint and,
// if force is given, applies it at kForceAt.
Scenario rrrScenario(const rrr::Pose& pose, const rrr::Working& w, const Vec3* force, double duration,
                     const char* tab) {
  Scenario s;
  s.robot = Robot::Rrr;
  RrrScenario& r = s.rrr;
  r.initial = RrrScenario::Initial::Pose;
  r.pose = pose.x;
  r.working = w;
  RrrEvent sp;
  sp.t = 0.0;
  sp.hasSetpoint = true;
  sp.setpoint = pose.q;
  r.events = {sp};
  if (force) {
    RrrEvent f;
    f.t = kForceAt;
    f.hasForce = true;
    f.force = *force;
    r.events.push_back(f);
  }
  r.duration = duration;
  r.outputDt = kOutputDt;
  s.lab = labJson(tab, force != nullptr);
  return s;
}

std::vector<Lesson> buildRrrLessons() {
  const rrr::Design d;
  const RrrScenario defaults;
  const Vec2 home = defaults.pose.head<2>();
  const rrr::Working plus{Sign::Plus, Sign::Plus, Sign::Plus};
  rrr::SliceSet ss;
  rrr::computeWorkspaceSlice(d, defaults.pose.z(), ss);
  rrr::Pose serial, parallel, homePose;
  Vec2 p;
  if (!nearestVertex(ss, LocusKind::Serial, 1, plus, home, p) ||
      !poseIn(d, Vec3(p.x(), p.y(), defaults.pose.z()), plus, serial))
    return {};
  if (!nearestVertex(ss, LocusKind::Parallel, 0, plus, home, p) ||
      !poseIn(d, Vec3(p.x(), p.y(), defaults.pose.z()), plus, parallel))
    return {};
  if (!poseIn(d, defaults.pose, plus, homePose)) return {};

  // (a) along leg 1, through C1, towards A1 (into the workspace, as the paper's Fig. 6)
  const Vec2 along = (d.base[0] - serial.c[0]).normalized();
  const Vec3 fSerial = wrenchOfForce(serial.x, serial.c[0], kSerialForce * along);
  // (b) through O, along distal bar 1 (its line passes through O); (c) the same force moved
  // sideways by kRrrLessonOffLine
  rrr::Kinetostatics k;
  rrr::computeKinetostatics(d, parallel, characteristicLength(defaults), k);
  rrr::Statics st;
  rrr::solveStatics(k, Vec3(1.0, 0.0, 0.0), st);
  if (!st.parallel || !st.concurrent) return {};
  const Vec2 bar = (parallel.b[0] - parallel.c[0]).normalized();
  const Vec3 fHeld = wrenchOfForce(parallel.x, st.centre, kParallelForce * bar);
  const Vec3 fOff = wrenchOfForce(parallel.x, st.centre + kRrrLessonOffLine * perp(bar), kParallelForce * bar);

  std::vector<Lesson> v;
  auto add = [&](const char* id, const char* title, const char* watch, LessonGoal goal, Scenario s,
                 const char* text) {
    Lesson l;
    l.id = id;
    l.title = title;
    l.watch = watch;
    l.goal = goal;
    l.kinematic = goal == LessonGoal::UnitsLength;
    l.scenario = std::move(s);
    l.forceTime = l.kinematic ? 0.0 : kForceAt;
    l.text = text;
    v.push_back(std::move(l));
  };
  add("rrr-a-serial-force", "3-RRR (a) — a force along a stretched leg, resisted with zero torques", "τ → 0",
      LessonGoal::ZeroTorque, rrrScenario(serial, plus, &fSerial, kSerialDuration, "Control"),
      "The controllers hold the 3-RRR where leg 1 is fully stretched: A1, B1 and C1 are aligned, "
      "a serial singularity (det B = 0). At t = 2 s a force of 10 N pushes the platform at C1 "
      "along the stretched leg, towards A1. Watch the three torques: they stay at zero and the "
      "robot does not leave its setpoint. The aligned bars carry the force to the base; the motors "
      "take none of it (property S2f of the five-bar's Fig. 6, now with three legs). Turn the force "
      "a little away from the leg and the torques are no longer zero.");
  add("rrr-b-parallel-held", "3-RRR (b) — a force through the meeting point of the bars is held",
      "τ settles on the torque set", LessonGoal::TorqueLine,
      rrrScenario(parallel, plus, &fHeld, kParallelDuration, "Control"),
      "The controllers hold the 3-RRR at a parallel singularity (det A = 0): the lines of the three "
      "distal bars B_iC_i meet in one point O, and the platform could turn about O even with the "
      "motors locked. At t = 2 s a force of 5 N along bar B1C1, so through O, is applied: it does "
      "no work on that free turn, so the structure can resist it. The robot is disturbed, comes "
      "back and the torques settle. They are not unique: every τ of a line in torque space "
      "balances the force (eq. 16 of the paper, generalised to three motors). Which point of the "
      "line you reach depends on the history.");
  add("rrr-c-parallel-unbalanced", "3-RRR (c) — the same force beside the meeting point cannot be balanced",
      "|τ| keeps growing", LessonGoal::TorqueGrows,
      rrrScenario(parallel, plus, &fOff, kParallelDuration, "Control"),
      "The same parallel singularity and the same 5 N force, but its line now passes 2 cm beside "
      "O. It does work on the free turn of the platform about O, so no finite torques balance it "
      "at the setpoint (property P1f, the five-bar's Fig. 8). Watch θ creep back towards the "
      "setpoint without reaching it, while the torques keep growing without settling.");
  Scenario units = rrrScenario(homePose, plus, nullptr, 1.0, "Jacobian");
  add("rrr-d-units", "3-RRR (d) — units: near-singular or not, depending on the length L",
      "the proximity depends on L, det A does not", LessonGoal::UnitsLength, std::move(units),
      "The 3-RRR in its home pose, far from every singularity. Its task velocity mixes m/s with "
      "rad/s, so how close to a singularity it looks depends on how a rotation is turned into a "
      "length: x_h = (x, y, L φ) with a characteristic length L (default: the platform's "
      "circumradius, 5 cm). In the Jacobian tab change L: at 5 cm the ellipsoids are round and "
      "σmin/σmax of A_h is about 0.8; at 5 mm or at 1 m the same pose looks nearly singular "
      "(σmin/σmax below 0.1, as near a singularity curve of the five-bar's Fig. 2a). det A, in SI units, does not change at all: the singularities "
      "themselves do not depend on L, only the distance to them does.");
  return v;
}

}  // namespace

const std::vector<Lesson>& rrrLessons() {
  static const std::vector<Lesson> all = [] {
    std::vector<Lesson> ls = buildRrrLessons();
    for (Lesson& l : ls) resolveRrrStart(l.scenario.rrr);  // the start pose, as parsing sets it
    return ls;
  }();
  return all;
}

const Lesson* findRrrLesson(const std::string& id) {
  for (const Lesson& l : rrrLessons())
    if (l.id == id) return &l;
  return nullptr;
}

std::vector<const Lesson*> allLessons() {
  std::vector<const Lesson*> v;
  for (const Lesson& l : lessons()) v.push_back(&l);
  for (const Lesson& l : rrrLessons()) v.push_back(&l);
  return v;
}

const Lesson* findAnyLesson(const std::string& id) {
  const Lesson* l = findLesson(id);
  return l ? l : findRrrLesson(id);
}

std::string allLessonIds() {
  std::string s;
  for (const Lesson* l : allLessons()) s += (s.empty() ? "" : ", ") + l->id;
  return s;
}

}  // namespace fivebar
