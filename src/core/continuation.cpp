// Branch-keeping continuation of eq. (10) for dragging; the rules are in continuation.hpp.
#include "fivebar/continuation.hpp"

#include <cmath>

namespace fivebar {

namespace {


bool matches(Sign want, Sign have) { return want == Sign::Zero || have == Sign::Zero || want == have; }

// Tracked label after a move: the pose's own label unless it is exactly Zero.
Sign track(Sign before, Sign now) { return now == Sign::Zero ? before : now; }

bool accept(const Design& d, const Pose& next, Branch& tracked, DragMode mode, KinematicStep& out);

// IK at P = A_leg with equal bars of that leg: keep θ_leg from prev, solve the other leg
// (circle(Aj, lj) ∩ circle(P, l_distal)) on the tracked working mode, nearest to prev.
bool indeterminateLeg(const Design& d, const Pose& prev, const Branch& tracked, const Vec2& p, int leg,
                      Pose& next) {
  const bool first = leg == 1;
  const Vec2 aj = first ? Vec2(d.l5, 0.0) : Vec2(0.0, 0.0);
  const double lj = first ? d.l4 : d.l1, dj = first ? d.l3 : d.l2;
  const Vec2 e = p - aj;
  const double D = e.norm();
  if (!(D > 0.0) || D > lj + dj || D < std::fabs(lj - dj)) return false;
  const Vec2 u = e / D;
  const double a = (lj * lj - dj * dj + D * D) / (2.0 * D);
  const double h2 = lj * lj - a * a;
  const double h = h2 > 0.0 ? std::sqrt(h2) : 0.0;
  // cross(Bj − Aj, P − Bj) = −h·D for the +perp solution: working "+" is the −perp one.
  const Sign want = first ? tracked.working2 : tracked.working1;
  const Vec2 plus = aj + a * u - h * perp(u), minus = aj + a * u + h * perp(u);
  const Vec2 prevBj = first ? prev.b2 : prev.b1;
  const Vec2 bj = want == Sign::Plus    ? plus
                  : want == Sign::Minus ? minus
                  : ((plus - prevBj).squaredNorm() <= (minus - prevBj).squaredNorm() ? plus : minus);
  const double tj = std::atan2(bj.y() - aj.y(), bj.x() - aj.x());
  if (first) next = Pose{Vec2(prev.q.x(), tj), p, jointB1(d, prev.q.x()), bj};
  else next = Pose{Vec2(tj, prev.q.y()), p, bj, jointB2(d, prev.q.y())};
  return true;
}

// One unsubdivided move; `out` accumulates the label-change flags.
bool stepOnce(const Design& d, const Pose& prev, Branch& tracked, DragMode mode, const Vec2& target,
              KinematicStep& out) {
  Pose next;
  if (mode == DragMode::Forward) {
    const ForwardSolutions fk = solveForward(d, target);
    if (fk.count == 0) { out.reach = fk.reach; return false; }
    int best = -1;
    double bestDist = 0.0;
    for (int k = 0; k < fk.count; ++k) {
      if (!matches(tracked.assembly, fk.assembly[k])) continue;
      const double dist = (fk.pose[k].p - prev.p).squaredNorm();
      if (best < 0 || dist < bestDist) { best = k; bestDist = dist; }
    }
    next = fk.pose[best < 0 ? 0 : best];
  } else {
    const InverseSolutions ik = solveInverse(d, target);
    if (ik.count == 0 && ik.reach.why == Reach::Indeterminate) {
      // P = Ai with equal bars: θi is free, so keep the previous one (the drag goes on).
      if (!indeterminateLeg(d, prev, tracked, target, ik.reach.leg, next)) { out.reach = ik.reach; return false; }
      next.q = Vec2(unwrapNear(next.q.x(), prev.q.x()), unwrapNear(next.q.y(), prev.q.y()));
      return accept(d, next, tracked, mode, out);
    }
    if (ik.count == 0) { out.reach = ik.reach; return false; }
    int best = -1;
    double bestDist = 0.0;
    for (int k = 0; k < ik.count; ++k) {
      if (!matches(tracked.working1, ik.working1[k]) || !matches(tracked.working2, ik.working2[k]))
        continue;
      const double dist = (ik.pose[k].b1 - prev.b1).squaredNorm() + (ik.pose[k].b2 - prev.b2).squaredNorm();
      if (best < 0 || dist < bestDist) { best = k; bestDist = dist; }
    }
    next = ik.pose[best < 0 ? 0 : best];
    next.q = Vec2(unwrapNear(next.q.x(), prev.q.x()), unwrapNear(next.q.y(), prev.q.y()));
  }
  return accept(d, next, tracked, mode, out);
}

bool accept(const Design& d, const Pose& next, Branch& tracked, DragMode mode, KinematicStep& out) {
  const Branch lab = branchOf(d, next);
  const Branch after{track(tracked.assembly, lab.assembly), track(tracked.working1, lab.working1),
                     track(tracked.working2, lab.working2)};
  if (mode == DragMode::Forward) {
    out.working1Changed |= after.working1 != tracked.working1;
    out.working2Changed |= after.working2 != tracked.working2;
  } else {
    out.assemblyChanged |= after.assembly != tracked.assembly;
  }
  tracked = after;
  out.pose = next;
  out.poseLabels = lab;
  return true;
}

void finish(KinematicStep& out, const Branch& tracked) {
  out.branch = tracked;
  out.onSingularity = out.poseLabels.assembly == Sign::Zero || out.poseLabels.working1 == Sign::Zero ||
                      out.poseLabels.working2 == Sign::Zero;
  if (out.status != StepStatus::Unreachable)
    out.status = (out.assemblyChanged || out.working1Changed || out.working2Changed)
                     ? StepStatus::CrossedSingularity
                     : StepStatus::Ok;
}

Vec2 startOf(const Pose& prev, DragMode mode) { return mode == DragMode::Forward ? prev.q : prev.p; }

// Unwrapped FK target (shortest angular path), or the P target as is.
Vec2 goalOf(const Pose& prev, DragMode mode, const Vec2& target) {
  if (mode == DragMode::Inverse) return target;
  return Vec2(unwrapNear(target.x(), prev.q.x()), unwrapNear(target.y(), prev.q.y()));
}

int substeps(const Design& d, DragMode mode, const Vec2& delta) {
  const double h = mode == DragMode::Forward ? kMaxSubstep
                                             : kMaxSubstepFrac * (d.l1 + d.l2 + d.l3 + d.l4);
  const double n = std::ceil(delta.norm() / h);
  return n < 1.0 ? 1 : (n > 4096.0 ? 4096 : static_cast<int>(n));
}

void continueAny(const Design& d, const Pose& prev, const Branch& branch, DragMode mode,
                 const Vec2& target, KinematicStep& out) {
  out = KinematicStep{};
  out.pose = prev;
  out.poseLabels = branchOf(d, prev);
  Branch tracked = branch;
  if (!target.allFinite()) {
    out.status = StepStatus::Unreachable;
    out.reach.why = Reach::NotFinite;
    finish(out, tracked);
    return;
  }
  const Vec2 a = startOf(prev, mode), b = goalOf(prev, mode, target);
  const int n = substeps(d, mode, b - a);
  Pose cur = prev;
  for (int i = 1; i <= n; ++i) {
    const Vec2 t = i == n ? b : Vec2(a + (b - a) * (static_cast<double>(i) / n));
    if (!stepOnce(d, cur, tracked, mode, t, out)) {
      out.status = StepStatus::Unreachable;
      out.pose = prev;
      out.poseLabels = branchOf(d, prev);
      out.assemblyChanged = out.working1Changed = out.working2Changed = false;
      finish(out, branch);
      return;
    }
    cur = out.pose;
  }
  if (mode == DragMode::Forward) out.pose.q = target;  // the caller's angles, not unwrapped
  finish(out, tracked);
}

}  // namespace

void continueForward(const Design& d, const Pose& prev, const Branch& branch, const Vec2& q,
                     KinematicStep& out) {
  continueAny(d, prev, branch, DragMode::Forward, q, out);
}

void continueInverse(const Design& d, const Pose& prev, const Branch& branch, const Vec2& p,
                     KinematicStep& out) {
  continueAny(d, prev, branch, DragMode::Inverse, p, out);
}

void dragFarthest(const Design& d, const Pose& prev, const Branch& branch, DragMode mode,
                  const Vec2& target, DragResult& out) {
  out = DragResult{};
  const Vec2 a = startOf(prev, mode);
  if (!target.allFinite()) {
    continueAny(d, prev, branch, mode, target, out.step);
    out.reachedTarget = false;
    out.fraction = 0.0;
    out.reached = a;
    out.blocked = out.step.reach;
    out.step.status = StepStatus::Ok;
    return;
  }
  const Vec2 b = goalOf(prev, mode, target);
  const int n = substeps(d, mode, b - a);
  KinematicStep acc;  // accumulates label changes over the whole drag
  acc.pose = prev;
  acc.poseLabels = branchOf(d, prev);
  Branch tracked = branch;
  Pose cur = prev;
  double reached = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double fr = static_cast<double>(i) / n;
    Branch tr = tracked;
    KinematicStep trial = acc;
    if (stepOnce(d, cur, tr, mode, a + (b - a) * fr, trial)) {
      acc = trial;
      tracked = tr;
      cur = trial.pose;
      reached = fr;
      continue;
    }
    // First exit lies in (reached, fr]: bisect, stepping from the last good pose.
    double lo = reached, hi = fr;
    out.blocked = trial.reach;
    for (int k = 0; k < kDragBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      Branch tm = tracked;
      KinematicStep probe = acc;
      if (stepOnce(d, cur, tm, mode, a + (b - a) * mid, probe)) {
        acc = probe;
        tracked = tm;
        cur = probe.pose;
        lo = mid;
      } else {
        out.blocked = probe.reach;
        hi = mid;
      }
    }
    reached = lo;
    out.reachedTarget = false;
    break;
  }
  out.fraction = reached;
  out.reached = reached == 1.0 ? b : Vec2(a + (b - a) * reached);
  if (out.reachedTarget && mode == DragMode::Forward) {
    acc.pose.q = target;
    out.reached = target;
  }
  out.step = acc;
  out.step.reach = out.reachedTarget ? ReachInfo{} : out.blocked;
  finish(out.step, tracked);
}

std::string DragResult::why() const {
  if (reachedTarget) return "";
  return describe(blocked, blocked.leg == 0);  // IK reasons name their leg, FK ones do not
}

}  // namespace fivebar
