// libFuzzer target: the kinematics / kinetostatics / statics / loci entry points fed arbitrary
// doubles. A design is used only when checkDesign accepts it (as the app does); then no
// entry point may crash or let NaN/inf escape into a result, and the documented invariants
// hold: FK/IK poses close the loop, an unreachable continuation leaves the pose unchanged,
// tracked labels are never Zero, proximities lie in [0, 1], ellipse axes are unit vectors.
#include "fuzz_input.hpp"

#include "fivebar/continuation.hpp"
#include "fivebar/ellipses.hpp"
#include "fivebar/kinetostatics.hpp"
#include "fivebar/loci.hpp"
#include "fivebar/statics.hpp"

#include <cstddef>
#include <cstdint>
#include <initializer_list>

namespace fivebar::fuzz {
namespace {

// Loop-closure residual allowed for a computed pose, relative to the design's size
// (|l| ≤ 10 m, so this is ≤ 5e-8 m; rounding gives ~1e-15 relative).
constexpr double kClosureRel = 1e-9;
// Slack on "unit vector" and "in [0, 1]".
constexpr double kUnitTol = 1e-9;
// An arbitrary pose is a pose the app never builds: its finite coordinates are kept within
// this (m or rad), larger ones become NaN (products of 1e300 overflow, which is not a bug).
constexpr double kWildBound = 100.0;
// Upper bound on the loci samples per turn fed by the fuzzer (the UI's range is far below).
constexpr int kMaxFuzzSamples = 1440;

double designScale(const Design& d) { return d.l1 + d.l2 + d.l3 + d.l4 + d.l5; }

Vec2 wildVec(Input& in, double lo, double hi) {
  Vec2 v = in.vec2(lo, hi);
  for (int i = 0; i < 2; ++i)
    if (finite(v[i]) && std::fabs(v[i]) > kWildBound) v[i] = std::numeric_limits<double>::quiet_NaN();
  return v;
}

bool isLabel(Sign s) { return s == Sign::Plus || s == Sign::Minus || s == Sign::Zero; }

void checkAxis(const SemiAxis& a) {
  FUZZ_CHECK(finite(a.length) && a.length >= 0.0);
  FUZZ_CHECK(finite(a.dir));
  FUZZ_CHECK(std::fabs(a.dir.norm() - 1.0) <= kUnitTol);
}

// For a non-finite pose the velocity matrices echo the NaN (documented: kind Both,
// proximities 0, no Jacobians); everything derived must still be finite.
void checkKinetostatics(const Kinetostatics& k, bool finitePose) {
  if (finitePose) FUZZ_CHECK(finite(k.m.A) && finite(k.m.B) && finite(k.m.detA) && finite(k.m.detB));
  else FUZZ_CHECK(k.kind == SingularityKind::Both && !k.J && !k.Jinv && k.parallelProximity == 0.0);
  FUZZ_CHECK(k.parallelProximity >= 0.0 && k.parallelProximity <= 1.0 + kUnitTol);
  for (double s : k.serialProximity) FUZZ_CHECK(s >= 0.0 && s <= 1.0 + kUnitTol);
  FUZZ_CHECK(k.serialProximityMin >= 0.0 && k.serialProximityMin <= 1.0 + kUnitTol);
  FUZZ_CHECK(k.serialLeg >= 0 && k.serialLeg <= 3);
  if (k.J) FUZZ_CHECK(finite(*k.J));
  if (k.Jinv) FUZZ_CHECK(finite(*k.Jinv));
}

void checkEllipses(const Ellipses& e) {
  FUZZ_CHECK(finite(e.svdJ.U) && finite(e.svdJ.s) && finite(e.svdJ.V));
  FUZZ_CHECK(e.jUnbounded >= 0 && e.jUnbounded <= 2);
  if (!e.defined) return;
  for (const Ellipse* el : {&e.xdot, &e.f, &e.qdot, &e.tau}) {
    checkAxis(el->major);
    checkAxis(el->minor);
  }
}

void checkStatics(const StaticsResult& s) {
  FUZZ_CHECK(finite(s.tau) && finite(s.lineDir) && finite(s.slope) && finite(s.intercept));
  FUZZ_CHECK(finite(s.lambda) && finite(s.residual) && finite(s.rangeDir) &&
             finite(s.zeroTorqueForceDir));
}

// Kinetostatics, ellipses and statics of one pose, with a force from the fuzz bytes.
void analysePose(const Design& d, const Pose& pose, Input& in) {
  Kinetostatics k;
  computeKinetostatics(d, pose, k);
  checkKinetostatics(k, finite(pose));
  Ellipses e;
  computeEllipses(k, e);
  checkEllipses(e);
  StaticsResult s;
  solveStatics(k, in.vec2(-1e3, 1e3), s);
  checkStatics(s);
}

// For a failed drag check: the case in hex floats (exact, for a regression test).
std::string describeDrag(const Design& d, const Pose& start, const Branch& br, DragMode mode,
                         const DragResult& dr, double residual) {
  char buf[700];
  std::snprintf(buf, sizeof buf,
                "\n  residual %.3g m, mode %s, fraction %.17g, reached %d\n  design %a %a %a %a %a\n"
                "  start q %a %a p %a %a branch %d %d %d\n  reached %a %a pose q %a %a p %a %a",
                residual, mode == DragMode::Forward ? "forward" : "inverse", dr.fraction,
                static_cast<int>(dr.reachedTarget), d.l1, d.l2, d.l3, d.l4, d.l5, start.q.x(),
                start.q.y(), start.p.x(), start.p.y(), static_cast<int>(br.assembly),
                static_cast<int>(br.working1), static_cast<int>(br.working2), dr.reached.x(),
                dr.reached.y(), dr.step.pose.q.x(), dr.step.pose.q.y(), dr.step.pose.p.x(),
                dr.step.pose.p.y());
  return buf;
}

void checkStep(const Design& d, const Pose& prev, const KinematicStep& st) {
  FUZZ_CHECK(finite(st.pose));
  FUZZ_CHECK(isLabel(st.poseLabels.assembly) && isLabel(st.poseLabels.working1) &&
             isLabel(st.poseLabels.working2));
  if (st.status == StepStatus::Unreachable) {
    FUZZ_CHECK(st.pose.q == prev.q && st.pose.p == prev.p);
  } else {
    FUZZ_CHECK(closureError(d, st.pose) <= kClosureRel * designScale(d));
  }
}

void fuzzOne(Input& in) {
  Design d;
  d.l1 = in.real(0.0, 1.0);
  d.l2 = in.real(0.0, 1.0);
  d.l3 = in.real(0.0, 1.0);
  d.l4 = in.real(0.0, 1.0);
  d.l5 = in.real(0.0, 1.0);
  const DesignCheck dc = checkDesign(d);
  if (!dc.ok) {
    FUZZ_CHECK(!dc.message.empty());
    return;  // the app never uses a rejected design
  }
  const double tol = kClosureRel * designScale(d);

  // Forward kinematics at arbitrary inputs.
  const Vec2 q = in.vec2(-10.0, 10.0);
  const ForwardSolutions fk = solveForward(d, q);
  FUZZ_CHECK(fk.count >= 0 && fk.count <= 2);
  if (fk.count == 0) FUZZ_CHECK(fk.reach.why != Reach::Ok || !finite(q));
  if (!finite(q)) FUZZ_CHECK(fk.count == 0);
  for (int i = 0; i < fk.count; ++i) {
    const Pose& pose = fk.pose[static_cast<std::size_t>(i)];
    FUZZ_CHECK(finite(pose));
    FUZZ_CHECK(closureError(d, pose) <= tol);
    analysePose(d, pose, in);
  }
  FUZZ_CHECK(!describe(fk.reach, true).empty() || fk.count > 0);

  // Inverse kinematics at an arbitrary point.
  const Vec2 p = in.vec2(-2.0, 2.0);
  const InverseSolutions ik = solveInverse(d, p);
  FUZZ_CHECK(ik.count >= 0 && ik.count <= 4);
  if (!finite(p)) FUZZ_CHECK(ik.count == 0);
  for (int i = 0; i < ik.count; ++i) {
    const Pose& pose = ik.pose[static_cast<std::size_t>(i)];
    FUZZ_CHECK(finite(pose));
    FUZZ_CHECK(closureError(d, pose) <= tol);
    FUZZ_CHECK(pose.q.x() >= 0.0 && pose.q.x() < kTwoPi && pose.q.y() >= 0.0 && pose.q.y() < kTwoPi);
  }
  (void)describe(ik.reach, false);

  // An arbitrary (possibly non-finite, non-closed) pose must not produce NaN either.
  Pose wild;
  wild.q = wildVec(in, -10.0, 10.0);
  wild.p = wildVec(in, -2.0, 2.0);
  wild.b1 = wildVec(in, -2.0, 2.0);
  wild.b2 = wildVec(in, -2.0, 2.0);
  analysePose(d, wild, in);

  // Continuation and drag from a valid pose (one of the solutions found above).
  const Pose* start = nullptr;
  if (fk.count > 0) start = &fk.pose[in.byte() % static_cast<unsigned>(fk.count)];
  else if (ik.count > 0) start = &ik.pose[in.byte() % static_cast<unsigned>(ik.count)];
  if (start) {
    Branch br = branchOf(d, *start);
    for (Sign* s : {&br.assembly, &br.working1, &br.working2})
      if (*s == Sign::Zero) *s = (in.byte() & 1) ? Sign::Plus : Sign::Minus;
    KinematicStep st;
    const Vec2 tq = in.vec2(-10.0, 10.0);
    continueForward(d, *start, br, tq, st);
    checkStep(d, *start, st);
    if (st.status != StepStatus::Unreachable) FUZZ_CHECK(st.branch.assembly == br.assembly);
    continueInverse(d, *start, br, in.vec2(-2.0, 2.0), st);
    checkStep(d, *start, st);
    if (st.status != StepStatus::Unreachable)
      FUZZ_CHECK(st.branch.working1 == br.working1 && st.branch.working2 == br.working2);
    DragResult dr;
    const DragMode mode = (in.byte() & 1) ? DragMode::Forward : DragMode::Inverse;
    dragFarthest(d, *start, br, mode, mode == DragMode::Forward ? in.vec2(-10.0, 10.0) : in.vec2(-2.0, 2.0), dr);
    FUZZ_CHECK(finite(dr.step.pose) && finite(dr.reached));
    FUZZ_CHECK(dr.fraction >= 0.0 && dr.fraction <= 1.0);
    FUZZ_CHECK(dr.step.status != StepStatus::Unreachable);
    FUZZ_CHECK_MSG(closureError(d, dr.step.pose) <= tol,
                   describeDrag(d, *start, br, mode, dr, closureError(d, dr.step.pose)));
    FUZZ_CHECK(dr.reachedTarget == dr.why().empty());
    analysePose(d, dr.step.pose, in);
  }

  // Exact singular setpoints on a vertical line of the joint plane.
  SingularSetpoints ss;
  findSingularTheta2(d, in.real(-10.0, 10.0), ss);
  FUZZ_CHECK(ss.count >= 0 && ss.count <= static_cast<int>(ss.item.size()));
  for (int i = 0; i < ss.count; ++i) {
    const SingularSetpoint& s = ss.item[static_cast<std::size_t>(i)];
    FUZZ_CHECK(finite(s.theta2) && s.theta2 >= 0.0 && s.theta2 < kTwoPi);
    FUZZ_CHECK(finite(s.pose));
    FUZZ_CHECK(closureError(d, s.pose) <= tol);
  }

  // Loci (the most expensive part): only for a few inputs, with a bounded sample count.
  if (in.byte() % 4 == 0) {
    LociSettings ls;
    ls.samplesPerTurn = static_cast<int>(in.u32() % static_cast<std::uint32_t>(kMaxFuzzSamples + 1));
    ls.domain = (in.byte() & 1) ? JointDomain::MinusPiToPi : JointDomain::ZeroToTwoPi;
    LociSet set;
    computeLoci(d, set, ls);
    for (const Vec2& v : set.points) FUZZ_CHECK(finite(v));
    for (const LocusCurve& c : set.curves) {
      FUZZ_CHECK(c.count >= 1);
      FUZZ_CHECK(static_cast<std::size_t>(c.begin) + c.count <= set.points.size());
    }
  }
}

}  // namespace
}  // namespace fivebar::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fivebar::fuzz::Input in(data, size);
  fivebar::fuzz::fuzzOne(in);
  return 0;
}
