// The live checks of the 3-RRR lessons (rrr_lessons.hpp), the five-bar's rules carried over:
//   (a) statics (4) τ = −Jᵀw = 0 for a force along a stretched leg: |τ| and |θ − θd|;
//   (b) eq. (16) generalised: at the setpoint's pose (det A = 0) the torques that balance w are
//       the affine set τ0 + span(basis), τ = Bᵀλ with Aᵀλ = w (solveStatics); the distance of τ
//       from it, with |θ − θd|;
//   (c) |τ| over time (samples every kRrrLessonHistoryDt), judged over the last two windows, with
//       solveStatics saying NotResistible at the setpoint's pose;
//   (d) kinetostatics of the shown pose at three L: σmin/σmax of A_h = A diag(1, 1, 1/L) and
//       det A (SI, independent of L by construction: A does not contain L).
// The setpoint's pose: the lesson's exact start pose when the setpoint is its start (FK is
// ill-conditioned where two assembly modes merge), else the FK solution nearest the robot.
#include "io/rrr_lessons.hpp"

#include "fivebar/rrr/kinetostatics.hpp"

#include <array>
#include <cmath>

namespace fivebar {

namespace {

using rrr::Vec3;

std::string fmt(double v, int digits = 4) { return formatLessonNumber(v, digits); }
std::string vec(const Vec3& v, int digits = 4) {
  return "(" + fmt(v.x(), digits) + ", " + fmt(v.y(), digits) + ", " + fmt(v.z(), digits) + ")";
}
LessonCheck done(bool holds, std::string text) {
  if (holds) text += " ✓";
  return {holds, std::move(text)};
}

bool setpointPose(const rrr::Model& m, const RrrScenario& sc, const rrr::State& s, const Vec3& now, rrr::Pose& out) {
  if (m.design == sc.design && s.setpoint == sc.start.q) {
    out = sc.start;
    return true;
  }
  const rrr::ForwardSolutions fk = rrr::solveForward(m.design, s.setpoint);
  if (fk.count == 0) return false;
  const double r = rrr::platformCircumradius(m.design);
  auto gap = [&](const Vec3& x) { return (x.head<2>() - now.head<2>()).norm() + r * std::fabs(rrr::wrapPi(x.z() - now.z())); };
  int best = 0;
  for (int i = 1; i < fk.count; ++i)
    if (gap(fk.pose[i].x) < gap(fk.pose[best].x)) best = i;
  out = fk.pose[best];
  return true;
}

LessonCheck unitsCheck(const rrr::Design& d, const rrr::Pose& pose, double L) {
  if (!pose.q.allFinite() || !pose.x.allFinite()) return {false, "the pose is not finite"};
  const std::array<double, 3> Ls{{kRrrUnitsShortL, L, kRrrUnitsLongL}};
  std::array<rrr::Kinetostatics, 3> k;
  for (std::size_t i = 0; i < 3; ++i) rrr::computeKinetostatics(d, pose, Ls[i], k[i]);
  const double detA = k[1].m.detA;
  bool same = true;
  for (const rrr::Kinetostatics& ki : k) same = same && std::fabs(ki.m.detA - detA) <= kRrrDetASameTol * std::fabs(detA);
  const double here = k[1].h.parallelProximity;
  const bool regularHere = here >= kLessonRegularProximity;
  const bool looksSingular = k[0].h.parallelProximity < kLessonRegularProximity ||
                             k[2].h.parallelProximity < kLessonRegularProximity;
  const bool singular = k[1].h.kind == SingularityKind::Parallel || k[1].h.kind == SingularityKind::Both;
  std::string text = "σmin/σmax of A_h = " + fmt(k[0].h.parallelProximity, 2) + " at L = " + fmt(Ls[0]) + " m, " +
                     fmt(here, 2) + " at L = " + fmt(L) + " m (in use), " + fmt(k[2].h.parallelProximity, 2) +
                     " at L = " + fmt(Ls[2]) + " m; det A = " + fmt(detA) + " m⁴/rad" +
                     (same ? " at all three" : " changed with L") + " (det A_h = det A / L = " + fmt(k[0].detAh, 3) +
                     " … " + fmt(k[2].detAh, 3) + " m³)";
  if (singular) return {false, "det A = 0: the pose is singular at every L; " + text};
  if (!regularHere) return {false, "looks near-singular at the L in use (need ≥ 0.1 there); " + text};
  if (!looksSingular) return {false, "looks regular at every L tried (need one below 0.1); " + text};
  return done(same, std::string(same ? "near-singular or not, depending on L: " : "") + text);
}

}  // namespace

RrrLessonWatch::RrrLessonWatch(const Lesson& lesson) : lesson_(&lesson) {}

void RrrLessonWatch::reset() {
  started_ = false;
  lastT_ = 0.0;
  history_.clear();
}

LessonCheck RrrLessonWatch::update(const rrr::Model& m, const rrr::State& s, const rrr::Pose* shownPose, double L) {
  if (!lesson_) return {false, "no lesson"};
  if (lesson_->scenario.robot != Robot::Rrr) return {false, "a five-bar lesson: its check reads the five-bar's run"};
  if (started_ && s.t < lastT_) reset();
  started_ = true;
  lastT_ = s.t;
  const RrrScenario& sc = lesson_->scenario.rrr;
  const double Luse = L > 0.0 && std::isfinite(L) ? L : characteristicLength(sc);
  if (!s.q.allFinite() || !s.tau.allFinite() || !s.wrench.allFinite() || !s.setpoint.allFinite())
    return {false, "the simulation is not finite"};
  const rrr::Outputs o = rrr::observe(m, s);

  switch (lesson_->goal) {
    case LessonGoal::UnitsLength:
      return unitsCheck(m.design, shownPose ? *shownPose : rrr::makePose(m.design, o.theta, o.pose), Luse);

    case LessonGoal::ZeroTorque:
    case LessonGoal::TorqueLine:
    case LessonGoal::TorqueGrows: {
      const double tau = s.tau.norm();
      const double err = (o.setpoint - o.theta).norm();
      if (s.wrench.norm() == 0.0) {
        history_.clear();
        return {false, "no force yet (it comes at t = " + fmt(lesson_->forceTime) + " s); t = " + fmt(s.t) +
                           " s, |θ − θd| = " + fmt(err, 2) + " rad, |τ| = " + fmt(tau, 3) + " N·m"};
      }
      if (lesson_->goal == LessonGoal::ZeroTorque) {
        const bool holds = tau < kLessonZeroTorque && err < kLessonReturnTol;
        return done(holds, std::string(holds ? "τ → 0: " : "τ not yet 0: ") + "|τ| = " + fmt(tau, 2) +
                               " N·m, |θ − θd| = " + fmt(err, 2) + " rad" +
                               (holds ? "" : " (need |τ| < 10⁻⁴ N·m, |θ − θd| < 10⁻⁴ rad)"));
      }
      rrr::Pose sp;
      if (!setpointPose(m, sc, s, o.pose, sp)) return {false, "the setpoint cannot be assembled"};
      rrr::Kinetostatics k;
      rrr::computeKinetostatics(m.design, sp, Luse, k);
      rrr::Statics st;
      rrr::solveStatics(k, s.wrench, st);
      const bool resistible = st.parallel && st.s.result != StaticsCase::NotResistible;
      if (lesson_->goal == LessonGoal::TorqueLine) {
        if (!st.parallel)
          return {false, "the setpoint is not a parallel singularity: one torque balances the wrench, τ = " +
                             vec(st.s.tau) + " N·m; now τ = " + vec(s.tau) + " N·m"};
        if (!resistible)
          return {false, "the wrench does work on the platform's free motion (off by " + fmt(st.s.residual, 2) +
                             " of |w_h|): no torque balances it; |τ| = " + fmt(tau, 3) + " N·m"};
        const Vec3 r = s.tau - st.s.tau;
        Vec3 off = r;
        for (int i = 0; i < st.s.nullity; ++i) off -= st.s.basis.col(i).dot(r) * st.s.basis.col(i);
        const double dist = off.norm();
        const bool holds = dist < kLessonTorqueLineTol && err < kLessonReturnTol;
        return done(holds, std::string(holds ? "τ on the torque set " : "τ not yet on the torque set ") + "τ0 + s·" +
                               vec(st.s.basis.col(0), 3) + ", τ0 = " + vec(st.s.tau) + " N·m: distance " +
                               fmt(dist, 2) + " N·m, τ = " + vec(s.tau) + " N·m, |θ − θd| = " + fmt(err, 2) + " rad");
      }
      // TorqueGrows: |τ| every kRrrLessonHistoryDt of simulated time after the force.
      if (history_.empty() || s.t >= history_.back().t + kRrrLessonHistoryDt) {
        if (history_.size() >= kLessonHistoryMax) history_.erase(history_.begin());
        history_.push_back({s.t, tau});
      }
      const std::string statics = resistible ? "this wrench can be balanced at the setpoint"
                                             : "no τ balances this wrench at the setpoint";
      const double judgedFrom = history_.front().t + kRrrLessonTransient + 2.0 * kRrrLessonGrowthWindow;
      if (s.t < judgedFrom)
        return {false, "|τ| = " + fmt(tau, 4) + " N·m, |θ − θd| = " + fmt(err, 3) + " rad; " + statics +
                           "; growth is judged from t = " + fmt(judgedFrom) + " s"};
      auto tauAt = [&](double t) {  // the remembered sample nearest before t
        const Sample* best = &history_.front();
        for (const Sample& x : history_)
          if (x.t <= t) best = &x;
        return best->tau;
      };
      const double t1 = tauAt(s.t - 2.0 * kRrrLessonGrowthWindow), t2 = tauAt(s.t - kRrrLessonGrowthWindow);
      const bool grows = t1 < t2 && t2 < tau;
      const bool holds = grows && err > kLessonNeverReachedTol && !resistible;
      return done(holds, std::string(grows ? "|τ| keeps growing: " : "|τ| is not growing: ") + fmt(t1, 4) + " → " +
                             fmt(t2, 4) + " → " + fmt(tau, 4) + " N·m over the last " +
                             fmt(2.0 * kRrrLessonGrowthWindow) + " s; |θ − θd| = " + fmt(err, 3) + " rad" +
                             (err > kLessonNeverReachedTol ? ", not reached; " : "; ") + statics);
    }

    default:
      break;
  }
  return {false, "not a 3-RRR lesson goal"};
}

}  // namespace fivebar
