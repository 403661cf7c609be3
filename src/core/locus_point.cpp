// Exact locus points on a vertical θ1 = const and the place of a setpoint; see locus_point.hpp.
#include "fivebar/locus_point.hpp"

#include "fivebar/kinetostatics.hpp"

#include <cmath>

namespace fivebar {

bool operator==(const LocusBranch& a, const LocusBranch& b) {
  return a.kind == b.kind && a.leg == b.leg && a.alignment == b.alignment && a.root == b.root;
}

namespace {
bool sameBranch(const SingularSetpoint& s, const LocusBranch& b) {
  return s.kind == b.kind && s.alignment == b.alignment && s.root == b.root &&
         (b.kind == LocusKind::Parallel || s.leg == b.leg);
}
LocusBranch branchOfItem(const SingularSetpoint& s) { return LocusBranch{s.kind, s.leg, s.alignment, s.root}; }
double angularGap(double a, double b) { return std::fabs(unwrapNear(a, b) - b); }
}  // namespace

bool locusPointAt(const Design& d, double theta1, const LocusBranch& b, double& theta2) {
  SingularSetpoints all;
  findSingularTheta2(d, theta1, all);
  for (int i = 0; i < all.count; ++i)
    if (sameBranch(all.item[i], b)) { theta2 = all.item[i].theta2; return true; }
  return false;
}

bool nearestLocusBranch(const Design& d, const Vec2& q, LocusKind kind, int leg, LocusBranch& out,
                        double& theta2, const Alignment* alignment) {
  SingularSetpoints all;
  findSingularTheta2(d, q.x(), all);
  int best = -1;
  for (int i = 0; i < all.count; ++i) {
    const SingularSetpoint& s = all.item[i];
    if (s.kind != kind || (kind == LocusKind::Serial && leg != 0 && s.leg != leg)) continue;
    if (alignment && s.alignment != *alignment) continue;
    if (best < 0 || angularGap(s.theta2, q.y()) < angularGap(all.item[best].theta2, q.y())) best = i;
  }
  if (best < 0) return false;
  out = branchOfItem(all.item[best]);
  theta2 = unwrapNear(all.item[best].theta2, q.y());
  return true;
}

const char* setpointSourceName(SetpointSource s) {
  return s == SetpointSource::Serial ? "serial" : s == SetpointSource::Parallel ? "parallel" : "free";
}

SetpointPlace locateSetpoint(const Design& d, const Vec2& thetaD, Sign assembly) {
  SetpointPlace out;
  if (!std::isfinite(thetaD.x()) || !std::isfinite(thetaD.y())) return out;
  SingularSetpoints all;
  findSingularTheta2(d, thetaD.x(), all);
  double bestGap = INFINITY;
  int onSerial = -1, onParallel = -1;
  for (int i = 0; i < all.count; ++i) {
    const double gap = angularGap(all.item[i].theta2, thetaD.y());
    if (gap < bestGap) {
      bestGap = gap;
      out.offset = unwrapNear(thetaD.y(), all.item[i].theta2) - all.item[i].theta2;
    }
    if (gap <= kOnLocusTol) (all.item[i].kind == LocusKind::Serial ? onSerial : onParallel) = i;
  }
  if (onSerial >= 0) {
    out.source = SetpointSource::Serial;
    out.branch = branchOfItem(all.item[onSerial]);
  } else if (onParallel >= 0) {
    out.source = SetpointSource::Parallel;
    out.branch = branchOfItem(all.item[onParallel]);
  }
  const ForwardSolutions fk = solveForward(d, thetaD);
  if (fk.count > 0) {
    int k = 0;
    for (int i = 0; i < fk.count; ++i)
      if (fk.assembly[i] == assembly) k = i;
    Kinetostatics kin;
    computeKinetostatics(d, fk.pose[k], kin);
    out.assemblable = true;
    out.detA = kin.m.detA;
    out.detB = kin.m.detB;
    out.proximity = std::fmin(kin.parallelProximity, kin.serialProximityMin);
  }
  return out;
}

}  // namespace fivebar
