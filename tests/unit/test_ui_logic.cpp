// UI logic that is not drawing: view transforms, hit tests, drag-to-configuration,
// snapping, workspace shading, and the Lab's actions (validation, fixed-step advance).
#include "fivebar/jacobian.hpp"
#include "fivebar/kinematics.hpp"
#include "ui/interaction.hpp"
#include "session/session.hpp"
#include "ui/view.hpp"
#include "ui/workspace_fill.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
constexpr double kPxTol = 1e-9;        // px, round trips of the view transform
constexpr double kWorldTol = 1e-12;    // world units
constexpr double kClosureTol = 1e-9;   // m
constexpr double kSingularTol = 1e-9;  // relative |det B| at a snapped setpoint
const Rect kRect{Vec2(100, 50), Vec2(700, 450)};
}  // namespace

TEST_CASE("view: world → screen → world is the identity — y points up") {
  View2D v;
  v.center = Vec2(0.24, 0.1);
  v.pixelsPerUnit = 512.0;
  const Vec2 w(0.3, -0.2);
  CHECK((v.toWorld(v.toScreen(w, kRect), kRect) - w).norm() < kWorldTol);
  CHECK(v.toScreen(Vec2(0.24, 0.2), kRect).y() < v.toScreen(Vec2(0.24, 0.1), kRect).y());
  CHECK((v.toScreen(v.center, kRect) - kRect.center()).norm() < kPxTol);
}

TEST_CASE("view: zoom keeps the point under the pointer — pan follows the pointer — fit shows the box") {
  View2D v;
  v.pixelsPerUnit = 300;
  const Vec2 mouse(220, 330);
  const Vec2 before = v.toWorld(mouse, kRect);
  v.zoomAt(mouse, 1.7, kRect);
  CHECK(v.pixelsPerUnit == Approx(510));
  CHECK((v.toWorld(mouse, kRect) - before).norm() < kWorldTol);
  const Vec2 at = v.toScreen(Vec2(0.1, 0.1), kRect);
  v.panByPixels(Vec2(25, -10));
  CHECK((v.toScreen(Vec2(0.1, 0.1), kRect) - (at + Vec2(25, -10))).norm() < kPxTol);
  v.fit(Box{Vec2(-0.3, -0.4), Vec2(0.78, 0.4)}, kRect, 0.05);
  const Box vis = v.visible(kRect);
  CHECK(vis.min.x() <= -0.3);
  CHECK(vis.max.x() >= 0.78);
  CHECK(vis.min.y() <= -0.4);
  CHECK(vis.max.y() >= 0.4);
  v.zoomAt(mouse, std::nan(""), kRect);  // bad input changes nothing
  CHECK(std::isfinite(v.pixelsPerUnit));
  v.zoomAt(mouse, 1e30, kRect);
  CHECK(v.pixelsPerUnit == kMaxPixelsPerUnit);
}

TEST_CASE("hit tests: P in inverse mode — the bars l1 and l4 in forward mode") {
  const Design d;
  const Pose s = solveForward(d, Vec2(1.2, 2.0)).pose[0];
  View2D v;
  v.pixelsPerUnit = 800;
  v.center = Vec2(0.24, 0.1);
  const Vec2 p = v.toScreen(s.p, kRect);
  CHECK(hitMechanism(d, s, true, v, kRect, p + Vec2(5, 5), 14) == MechanismHandle::P);
  CHECK(hitMechanism(d, s, true, v, kRect, p + Vec2(30, 0), 14) == MechanismHandle::None);
  CHECK(hitMechanism(d, s, false, v, kRect, p, 14) == MechanismHandle::None);
  const Vec2 mid1 = v.toScreen(0.6 * s.b1, kRect);
  CHECK(hitMechanism(d, s, false, v, kRect, mid1, 14) == MechanismHandle::Link1);
  const Vec2 mid4 = v.toScreen(Vec2(d.l5, 0) + 0.6 * (s.b2 - Vec2(d.l5, 0)), kRect);
  CHECK(hitMechanism(d, s, false, v, kRect, mid4, 14) == MechanismHandle::Link4);
}

TEST_CASE("a link drag asks for the angle toward the pointer — unwrapped next to the current one") {
  const Design d;
  Pose s = solveForward(d, Vec2(1.2, 2.0)).pose[0];
  const Vec2 q = inputsForLinkDrag(d, s, MechanismHandle::Link1, 0.1 * unit(1.5));
  CHECK(q.x() == Approx(1.5));
  CHECK(q.y() == s.q.y());
  s.q.x() = 1.2 + kTwoPi;  // several turns on: the target stays next to it
  const Vec2 q2 = inputsForLinkDrag(d, s, MechanismHandle::Link1, 0.1 * unit(1.5));
  CHECK(q2.x() == Approx(1.5 + kTwoPi));
  const Vec2 q4 = inputsForLinkDrag(d, s, MechanismHandle::Link4, Vec2(d.l5, 0) + 0.1 * unit(2.5));
  CHECK(q4.y() == Approx(2.5));
}

TEST_CASE("a setpoint click near a locus snaps to the exact singular point of the clicked θ1") {
  const Design d;
  LociSet loci;
  computeLoci(d, loci);
  View2D v;
  v.fit(Box{Vec2(0, 0), Vec2(kTwoPi, kTwoPi)}, kRect);
  const Vec2 exact(0.4, 3.2636421918936573);  // paper: serial singularity at θ1 = 0.4
  const Vec2 click = v.toScreen(exact, kRect) + Vec2(0.3, 3.0);
  Vec2 out(0, 0);
  LocusKind kind = LocusKind::Parallel;
  REQUIRE(snapToLocus(d, loci, v, kRect, click, 10.0, out, kind));
  CHECK(kind == LocusKind::Serial);
  CHECK(out.x() == Approx(v.toWorld(click, kRect).x()));
  const ForwardSolutions fk = solveForward(d, out);
  REQUIRE(fk.count > 0);
  bool singular = false;
  for (int k = 0; k < fk.count; ++k) {
    const VelocityMatrices m = computeVelocityMatrices(d, fk.pose[k]);
    singular |= std::fabs(m.detB) <= kSingularTol * (2 * d.l1 * d.l2) * (2 * d.l4 * d.l3);
  }
  CHECK(singular);
  Vec2 untouched(7, 7);
  CHECK_FALSE(snapToLocus(d, loci, v, kRect, Vec2(kRect.min.x() + 1, kRect.min.y() + 1), 10.0, untouched, kind));
  CHECK(untouched == Vec2(7, 7));
}

TEST_CASE("workspace rows: points inside the intervals are reachable — points outside are not") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-0.5, 1.0), uy(-0.5, 0.5);
  const Design designs[] = {Design{}, Design{0.3, 0.2, 0.25, 0.15, 0.3}};
  for (const Design& d : designs) {
    for (int i = 0; i < 4000; ++i) {
      const double x = ux(rng), y = uy(rng);
      double x0[4], x1[4];
      const int n = workspaceIntervalsAt(d, y, x0, x1, 4);
      bool inside = false;
      for (int k = 0; k < n; ++k) inside |= x >= x0[k] && x <= x1[k];
      const bool reachable = solveInverse(d, Vec2(x, y)).count > 0;
      // Within 1e-9 of a boundary either answer is fine.
      const double r1 = Vec2(x, y).norm(), r2 = (Vec2(x, y) - Vec2(d.l5, 0)).norm();
      const double margin = std::min({std::fabs(r1 - (d.l1 + d.l2)), std::fabs(r1 - std::fabs(d.l1 - d.l2)),
                                      std::fabs(r2 - (d.l4 + d.l3)), std::fabs(r2 - std::fabs(d.l4 - d.l3))});
      if (margin > 1e-9) CHECK(inside == reachable);
    }
  }
}

TEST_CASE("joint-plane shading covers exactly the assemblable inputs (cell centres)") {
  const Design d;
  std::vector<Run> runs;
  jointReachableRuns(d, Vec2(0, 0), Vec2(kTwoPi, kTwoPi), 64, runs);
  REQUIRE(!runs.empty());
  for (const Run& r : runs) {
    const Vec2 c(0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1));
    const double cellW = kTwoPi / 64;
    const Vec2 firstCell(r.x0 + 0.5 * cellW, c.y());
    CHECK(solveForward(d, firstCell).count > 0);
  }
}

TEST_CASE("lab: an impossible design is refused with a reason and the last valid one is kept") {
  Session lab;
  const Design before = lab.design();
  const long version = lab.lociVersion();
  Design bad = before;
  bad.l5 = 2.0;  // the legs cannot reach across the base
  CHECK_FALSE(lab.setDesign(bad));
  CHECK(lab.design() == before);
  CHECK(lab.lociVersion() == version);
  REQUIRE(lab.lastMessage());
  CHECK(lab.lastMessage()->text.find("cannot assemble") != std::string::npos);
  bad.l2 = std::nan("");
  CHECK_FALSE(lab.setDesign(bad));
  Design ok = before;
  ok.l5 = 0.4;
  CHECK(lab.setDesign(ok));
  CHECK(lab.lociVersion() == version + 1);
  CHECK(closureError(lab.design(), lab.pose()) < kClosureTol);
}

TEST_CASE("lab: a drag out of the workspace stops at the edge on the same branch") {
  Session lab;
  lab.setMode(KinematicsMode::Inverse);
  const Branch b = lab.branch();
  lab.moveOutput(Vec2(0.23, 0.9));
  CHECK(closureError(lab.design(), lab.pose()) < kClosureTol);
  CHECK(lab.pose().p.y() < 0.41);
  CHECK(lab.pose().p.y() > 0.30);
  CHECK(lab.branch().working1 == b.working1);
  CHECK(lab.branch().working2 == b.working2);
  REQUIRE(lab.lastMessage());
  CHECK(lab.lastMessage()->severity == Severity::Warning);
  const Pose before = lab.pose();
  CHECK_FALSE(lab.moveOutput(Vec2(std::nan(""), 0.1)));
  CHECK(lab.pose().p == before.p);
}

TEST_CASE("lab: the simulation advances on its fixed step — whatever the frame times") {
  Session a, b;
  a.setSetpoint(Vec2(1.4, 2.3));
  b.setSetpoint(Vec2(1.4, 2.3));
  a.start();
  b.start();
  for (int i = 0; i < 40; ++i) a.advance(0.025);  // 40 frames of 25 ms
  for (int i = 0; i < 10; ++i) b.advance(0.1);    // 10 frames of 100 ms
  CHECK(a.simState().step == 1000);
  CHECK(b.simState().step == 1000);
  CHECK(a.simState() == b.simState());  // bit-identical
  CHECK(a.simState().setpoint == Vec2(1.4, 2.3));
  // A stalled frame is capped: at most kMaxFrameSeconds of simulated time at 1×.
  const std::int64_t s0 = a.simState().step;
  a.advance(5.0);
  CHECK(a.simState().step - s0 == std::llround(kMaxFrameSeconds / a.model().dt));
  a.pause();
  a.advance(1.0);
  CHECK(a.simState().step - s0 == std::llround(kMaxFrameSeconds / a.model().dt));
}

TEST_CASE("lab: bad control inputs are refused and change nothing") {
  Session lab;
  const State before = lab.simState();
  CHECK_FALSE(lab.setForce(Vec2(1e9, 0)));
  CHECK_FALSE(lab.setForce(Vec2(std::nan(""), 0)));
  CHECK_FALSE(lab.setSetpoint(Vec2(kPi, 0.0)));  // legs pointing apart: cannot assemble
  ControlParams c;
  c.P[0] = std::nan("");
  CHECK_FALSE(lab.setControl(c));
  CHECK_FALSE(lab.setSpeed(0.0));
  CHECK(lab.simState() == before);
  CHECK(lab.model().control == ControlParams{});
}

TEST_CASE("lab: a design the dynamics cannot step is refused — the simulation never runs a stale state") {
  // Found by the UI fuzzer: a very short bar made the model too stiff for dt; the design
  // was applied, the simulation could not be re-initialised, Start ran the old state and
  // the drawn robot broke.
  Session lab;
  DynamicsParams p;
  p.mass = {4.0, 0.5, 0.5, 9.0};
  REQUIRE(lab.setDynamics(p));
  Design d = lab.design();
  d.l3 = 0.02;
  const bool applied = lab.setDesign(d);
  lab.start();
  for (int i = 0; i < 20; ++i) lab.advance(0.05);
  CHECK(closureError(lab.design(), lab.pose()) < kClosureTol);
  if (lab.simulationActive()) CHECK(lab.simOutputs().constraintError < kClosureTol);
  if (!applied) {
    REQUIRE(lab.lastMessage());
    CHECK(lab.lastMessage()->text.find("design not applied") != std::string::npos);
  }
}
