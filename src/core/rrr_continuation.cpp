// Continuation and drags of the 3-RRR (rrr/continuation.hpp).
// Forward substep q0 → q1 from x0: predictor x_p = x0 + J (q1 − q0), J = −A⁻¹B (eq. 3);
// Newton corrector; accepted iff it converges, |x1 − x_p| ≤ ½|x_p − x0| + ε (measured as
// |Δp| + r_p |Δφ|) and sign det A is unchanged: otherwise the branch is taken to end there.
#include "fivebar/rrr/continuation.hpp"

#include "fivebar/small_lu.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar::rrr {

namespace {

int signOf(double v, double scale) {
  if (!(std::fabs(v) > 1e-13 * scale)) return 0;
  return v > 0.0 ? 1 : -1;
}

double detScale(const VelocityMatrices& m) {
  return m.A.row(0).norm() * m.A.row(1).norm() * m.A.row(2).norm();
}

double poseDistance(const Design& d, const Vec3& a, const Vec3& b) {
  return (a.head<2>() - b.head<2>()).norm() + platformCircumradius(d) * std::fabs(a.z() - b.z());
}

// One forward substep; false when the branch does not go on to q1.
bool forwardOnce(const Design& d, const Pose& cur, int sign, const Vec3& q1, Pose& next) {
  const VelocityMatrices m = computeVelocityMatrices(d, cur);
  Vec3 xp = cur.x;
  const SmallLu<3> lu(m.A);
  if (lu.rank() == 3) {
    const Vec3 dx = -lu.solve(Vec3(m.B * (q1 - cur.q)));
    if (dx.allFinite()) xp += dx;
  }
  Vec3 x = xp;
  if (!refineForward(d, q1, x)) return false;
  const double size = designSize(d);
  if (poseDistance(d, x, xp) > 0.5 * poseDistance(d, xp, cur.x) + 1e-9 * size) return false;
  const Pose p = makePose(d, q1, x);
  const VelocityMatrices m1 = computeVelocityMatrices(d, p);
  const int s1 = signOf(m1.detA, detScale(m1));
  if (sign != 0 && s1 != 0 && s1 != sign) return false;
  next = p;
  return true;
}

bool inverseOnce(const Design& d, const Pose& cur, const Working& w, const Vec3& x1, Pose& next,
                 ReachInfo& why) {
  Pose p;
  p.x = x1;
  const Mat2 R = rotation(x1.z());
  for (int i = 0; i < 3; ++i) {
    p.c[i] = Vec2(x1.x(), x1.y()) + R * d.platform[i];
    if (!solveLeg(d, i, p.c[i], w[i] == Sign::Minus ? Sign::Minus : Sign::Plus, p.b[i], &why)) return false;
    const Vec2 u = p.b[i] - d.base[i];
    p.q(i) = unwrapNear(std::atan2(u.y(), u.x()), cur.q(i));
  }
  next = p;
  return true;
}

int substeps(const Design& d, DragMode mode, const Vec3& delta) {
  double n = 1.0;
  if (mode == DragMode::Forward) {
    n = delta.cwiseAbs().maxCoeff() / kRrrMaxAngleStep;
  } else {
    n = std::max(delta.head<2>().norm() / (kRrrMaxMoveFrac * designSize(d)), std::fabs(delta.z()) / kRrrMaxAngleStep);
  }
  if (!std::isfinite(n)) return 1;
  return std::max(1, static_cast<int>(std::ceil(std::min(n, 1e6))));
}

// Moves `acc` one substep to `target`; updates the reported changes.
bool stepOnce(const Design& d, DragMode mode, const Vec3& target, Step& acc) {
  Pose next;
  if (mode == DragMode::Forward) {
    if (!forwardOnce(d, acc.pose, acc.assemblySign, target, next)) {
      acc.branchEnded = true;
      return false;
    }
    const Working w = workingOf(d, next);
    for (int i = 0; i < 3; ++i)
      if (w[i] != acc.working[i] && w[i] != Sign::Zero) {
        if (acc.working[i] != Sign::Zero) acc.workingChanged[i] = true;
        acc.working[i] = w[i];
      }
    if (acc.assemblySign == 0) {
      const VelocityMatrices m = computeVelocityMatrices(d, next);
      acc.assemblySign = signOf(m.detA, detScale(m));
    }
  } else {
    ReachInfo why;
    if (!inverseOnce(d, acc.pose, acc.working, target, next, why)) {
      acc.reach = why;
      return false;
    }
    const VelocityMatrices m0 = computeVelocityMatrices(d, acc.pose), m1 = computeVelocityMatrices(d, next);
    const int s0 = signOf(m0.detA, detScale(m0)), s1 = signOf(m1.detA, detScale(m1));
    if (s1 != 0 && s1 != acc.assemblySign && acc.assemblySign != 0) acc.parallelCrossed = true;
    if (s1 != 0) acc.assemblySign = s1;
    else if (s0 != 0) acc.assemblySign = s0;
  }
  acc.pose = next;
  return true;
}

Step startStep(const Design& d, const Pose& prev, const Working& w, DragMode mode) {
  Step s;
  s.pose = prev;
  const VelocityMatrices m = computeVelocityMatrices(d, prev);
  s.assemblySign = signOf(m.detA, detScale(m));
  s.working = mode == DragMode::Forward ? workingOf(d, prev) : w;
  if (mode == DragMode::Inverse)
    for (Sign& x : s.working) x = x == Sign::Minus ? Sign::Minus : Sign::Plus;
  return s;
}

void runMove(const Design& d, const Pose& prev, const Working& w, DragMode mode, const Vec3& target, Step& out) {
  const Vec3 a = mode == DragMode::Forward ? prev.q : prev.x;
  out = startStep(d, prev, w, mode);
  if (!target.allFinite()) {
    out.status = StepStatus::Unreachable;
    out.reach.why = Reach::NotFinite;
    return;
  }
  const int n = substeps(d, mode, target - a);
  Step acc = out;
  for (int i = 1; i <= n; ++i) {
    if (!stepOnce(d, mode, a + (target - a) * (static_cast<double>(i) / n), acc)) {
      out.status = StepStatus::Unreachable;
      out.branchEnded = acc.branchEnded;
      out.reach = acc.reach;
      return;
    }
  }
  out = acc;
  const bool changed = out.parallelCrossed || out.workingChanged[0] || out.workingChanged[1] || out.workingChanged[2];
  out.status = changed ? StepStatus::CrossedSingularity : StepStatus::Ok;
}

}  // namespace

std::string Step::why() const {
  if (status != StepStatus::Unreachable) return "";
  if (branchEnded) return "this assembly mode ends here: two assembly modes merge (parallel singularity, det A = 0)";
  return describe(reach);
}

std::string DragResult::why() const {
  if (reachedTarget) return "";
  if (step.branchEnded) return "stopped: this assembly mode ends here (parallel singularity, det A = 0)";
  return "stopped at the workspace boundary: " + describe(step.reach);
}

void continueForward(const Design& d, const Pose& prev, const Vec3& q, Step& out) {
  runMove(d, prev, Working{}, DragMode::Forward, q, out);
}

void continueInverse(const Design& d, const Pose& prev, const Working& w, const Vec3& x, Step& out) {
  runMove(d, prev, w, DragMode::Inverse, x, out);
}

void dragFarthest(const Design& d, const Pose& prev, const Working& w, DragMode mode, const Vec3& target,
                  DragResult& out) {
  out = DragResult{};
  const Vec3 a = mode == DragMode::Forward ? prev.q : prev.x;
  Step acc = startStep(d, prev, w, mode);
  if (!target.allFinite()) {
    out.step = acc;
    out.step.reach.why = Reach::NotFinite;
    out.reachedTarget = false;
    out.fraction = 0.0;
    return;
  }
  const int n = substeps(d, mode, target - a);
  double reached = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double fr = static_cast<double>(i) / n;
    Step trial = acc;
    if (stepOnce(d, mode, a + (target - a) * fr, trial)) {
      acc = trial;
      reached = fr;
      continue;
    }
    double lo = reached, hi = fr;
    Step blocked = trial;
    for (int k = 0; k < kRrrDragBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      Step probe = acc;
      if (stepOnce(d, mode, a + (target - a) * mid, probe)) {
        acc = probe;
        lo = mid;
      } else {
        blocked = probe;
        hi = mid;
      }
    }
    reached = lo;
    out.reachedTarget = false;
    acc.branchEnded = blocked.branchEnded;
    acc.reach = blocked.reach;
    break;
  }
  out.fraction = reached;
  out.step = acc;
  const bool changed = acc.parallelCrossed || acc.workingChanged[0] || acc.workingChanged[1] || acc.workingChanged[2];
  out.step.status = changed ? StepStatus::CrossedSingularity : StepStatus::Ok;
}

void dragTranslate(const Design& d, const Pose& prev, const Working& w, const Vec2& p, DragResult& out) {
  dragFarthest(d, prev, w, DragMode::Inverse, Vec3(p.x(), p.y(), prev.x.z()), out);
}

void dragRotate(const Design& d, const Pose& prev, const Working& w, double phi, DragResult& out) {
  dragFarthest(d, prev, w, DragMode::Inverse, Vec3(prev.x.x(), prev.x.y(), phi), out);
}

void dragInput(const Design& d, const Pose& prev, int leg, double theta, DragResult& out) {
  Vec3 q = prev.q;
  if (leg >= 1 && leg <= 3) q(leg - 1) = theta;
  dragFarthest(d, prev, Working{}, DragMode::Forward, q, out);
}

}  // namespace fivebar::rrr
