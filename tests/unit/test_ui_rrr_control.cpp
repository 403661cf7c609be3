// The 3-RRR Control tab's helper wrenches and its setpoint click (ui/rrr_wrench_helpers.hpp),
// at the very singular poses of the 3-RRR lessons (io/rrr_lessons.hpp, built from the core):
// along a stretched leg the torques are zero; at a parallel singularity the resisted wrench is
// balanced by finite torques and the one across is not resisted; a click near a slice curve
// gives that curve's vertex exactly, θ3 the robot's.
#include "fivebar/rrr/kinetostatics.hpp"
#include "fivebar/rrr/slices.hpp"
#include "io/rrr_lessons.hpp"
#include "io/rrr_scenario.hpp"
#include "ui/rrr_wrench_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
constexpr double kForce = 10.0;            // N, the helpers' magnitude here
constexpr double kZeroTorqueTol = 1e-9;    // N·m: along a stretched leg, |τ| for 10 N (round-off)
constexpr double kMinLegTorque = 1e-3;     // N·m: the same force along another leg takes torque
constexpr double kMaxFiniteTorque = 1e3;   // N·m: "finite" resisting torques for 10 N
constexpr double kMagnitudeTol = 1e-12;    // relative
constexpr double kWorkTol = 1e-12;         // the resisted wrench does no work on the free twist
constexpr double kSnapPx = 10.0;

const rrr::Pose& startOf(const char* id) {
  const Lesson* l = findRrrLesson(id);
  REQUIRE(l != nullptr);
  return l->scenario.rrr.start;
}

rrr::Kinetostatics kinAt(const rrr::Pose& pose) {
  rrr::Kinetostatics k;
  rrr::computeKinetostatics(rrr::Design{}, pose, characteristicLength(RrrScenario{}), k);
  return k;
}

rrr::Statics staticsOf(const rrr::Kinetostatics& k, const rrr::Vec3& w) {
  rrr::Statics st;
  rrr::solveStatics(k, w, st);
  return st;
}
}  // namespace

TEST_CASE("ui rrr control: a force along the stretched leg is resisted with zero torques") {
  const rrr::Pose& pose = startOf("rrr-a-serial-force");  // leg 1 stretched
  const rrr::Kinetostatics k = kinAt(pose);
  const auto w = rrrWrenchAlongLeg(pose, 1, kForce);
  REQUIRE(w);
  CHECK(w->head<2>().norm() == Approx(kForce).epsilon(kMagnitudeTol));
  // its line passes through C1 and along B1C1
  CHECK(w->z() == Approx(cross(pose.c[0] - pose.x.head<2>(), w->head<2>())).margin(1e-15));
  CHECK(std::fabs(cross(w->head<2>(), pose.b[0] - pose.c[0])) < 1e-12);
  const rrr::Statics st = staticsOf(k, *w);
  REQUIRE(st.s.result == StaticsCase::Unique);
  INFO("τ = " << st.s.tau.transpose());
  CHECK(st.s.tau.norm() < kZeroTorqueTol);
  // the same helper for leg 2 (not stretched) takes torque: the check can fail
  const auto w2 = rrrWrenchAlongLeg(pose, 2, kForce);
  REQUIRE(w2);
  CHECK(staticsOf(k, *w2).s.tau.norm() > kMinLegTorque);
  CHECK_FALSE(rrrWrenchAlongLeg(pose, 0, kForce));
  CHECK_FALSE(rrrWrenchAlongLeg(pose, 4, kForce));
  // not parallel here: no resisted / across helpers
  CHECK_FALSE(rrrResistedWrench(k, pose, kForce));
  CHECK_FALSE(rrrAcrossWrench(k, pose, kForce));
}

TEST_CASE("ui rrr control: at a parallel singularity the resisted wrench is held and the one across is not") {
  const rrr::Pose& pose = startOf("rrr-b-parallel-held");
  const rrr::Kinetostatics k = kinAt(pose);
  const auto held = rrrResistedWrench(k, pose, kForce);
  const auto across = rrrAcrossWrench(k, pose, kForce);
  REQUIRE(held);
  REQUIRE(across);
  CHECK(held->head<2>().norm() == Approx(kForce).epsilon(kMagnitudeTol));
  CHECK(across->head<2>().norm() == Approx(kForce).epsilon(kMagnitudeTol));
  CHECK(held->z() == 0.0);  // both are forces at p
  CHECK(across->z() == 0.0);
  const rrr::Statics sh = staticsOf(k, *held), sa = staticsOf(k, *across);
  REQUIRE(sh.parallel);
  REQUIRE(sh.concurrent);
  INFO("O = " << sh.centre.transpose() << ", held w = " << held->transpose() << ", τ = " << sh.s.tau.transpose());
  CHECK(sh.s.result == StaticsCase::Line);
  CHECK(sh.s.tau.allFinite());
  CHECK(sh.s.tau.norm() < kMaxFiniteTorque);
  CHECK(std::fabs(sh.work) < kWorkTol);
  // the held force's line passes through O
  CHECK(std::fabs(cross(sh.centre - pose.x.head<2>(), held->head<2>())) < 1e-12);
  INFO("across w = " << across->transpose() << ", work " << sa.work);
  CHECK(sa.s.result == StaticsCase::NotResistible);
  CHECK(std::fabs(sa.work) > 0.1);  // along the free twist: most of the wrench works on it
}

TEST_CASE("ui rrr control: the helpers' magnitude is the applied one, else 10 N") {
  CHECK(rrrHelperMagnitude(rrr::Vec3::Zero()) == kRrrHelperDefaultForce);
  CHECK(rrrHelperMagnitude(rrr::Vec3(3.0, 4.0, 7.0)) == 5.0);
  CHECK(rrrHelperMagnitude(rrr::Vec3(0.0, 0.0, -0.2)) == 0.2);
  CHECK(rrrHelperMagnitude(rrr::Vec3(NAN, 0.0, 0.0)) == kRrrHelperDefaultForce);
}

TEST_CASE("ui rrr control: a click near a slice curve gives its vertex exactly, theta3 kept") {
  const rrr::Design d;
  const rrr::Pose pose = rrr::solveInverse(d, RrrScenario{}.pose).pose[0];
  rrr::SliceSet js;
  rrr::computeJointSlice(d, pose.q.z(), js);
  REQUIRE(!js.curves.empty());
  const Rect r{Vec2(0, 0), Vec2(600, 600)};
  View2D v;
  v.fit(Box{Vec2(-kPi, -kPi), Vec2(kPi, kPi)}, r, 0.06);
  bool testedSerial = false, testedParallel = false;
  for (const rrr::SliceCurve& c : js.curves) {
    const bool serial = c.kind == LocusKind::Serial;
    if ((serial && testedSerial) || (!serial && testedParallel) || c.count < 3) continue;
    const Vec2 vertex = js.points[c.begin + c.count / 2];
    const Vec2 click = v.toScreen(vertex, r) + Vec2(2.0, -1.0);  // 2.2 px off
    const RrrSnappedSetpoint sp = snapRrrSetpoint(js, pose.q, v, r, click, kSnapPx);
    CHECK(sp.onCurve);
    CHECK(sp.q.z() == pose.q.z());
    // the nearest vertex: this one or a neighbour within the radius, each exactly on its curve
    const Vec2 got(rrr::wrapPi(sp.q.x()), rrr::wrapPi(sp.q.y()));
    bool isVertex = false;
    for (const Vec2& p : js.points) isVertex = isVertex || (p - got).norm() < 1e-12;
    CHECK(isVertex);
    CHECK((v.toScreen(got, r) - click).norm() <= kSnapPx);
    (serial ? testedSerial : testedParallel) = true;
  }
  CHECK(testedSerial);
  CHECK(testedParallel);
  // far from every curve (the corner of the square): the clicked point, unwrapped next to θ
  Vec2 corner = v.toScreen(Vec2(-kPi + 0.01, kPi - 0.01), r);
  const RrrSnappedSetpoint free = snapRrrSetpoint(js, pose.q, v, r, corner, 0.0);
  CHECK_FALSE(free.onCurve);
  CHECK(std::fabs(free.q.x() - pose.q.x()) <= kPi + 1e-12);
  CHECK(std::fabs(free.q.y() - pose.q.y()) <= kPi + 1e-12);
  CHECK(free.q.z() == pose.q.z());
}
