// The 3-RRR's helper wrenches and setpoint snap (rrr_wrench_helpers.hpp).
#include "ui/rrr_wrench_helpers.hpp"

#include "fivebar/kinematics.hpp"
#include "ui/interaction.hpp"

#include <cmath>
#include <limits>

namespace fivebar::ui {

namespace {
// Below this, a direction (m/s, m) counts as none: round-off of unit-scale quantities.
constexpr double kDirectionEps = 1e-12;

// solveStatics for a unit wrench: only the pose's parallel data (twist, centre) is used.
rrr::Statics parallelData(const rrr::Kinetostatics& k) {
  rrr::Statics st;
  rrr::solveStatics(k, rrr::Vec3(1.0, 0.0, 0.0), st);
  return st;
}
}  // namespace

rrr::Vec3 wrenchAtOrigin(const rrr::Pose& pose, const Vec2& c, const Vec2& f) {
  return rrr::Vec3(f.x(), f.y(), cross(c - pose.x.head<2>(), f));
}

std::optional<rrr::Vec3> rrrWrenchAlongLeg(const rrr::Pose& pose, int leg, double magnitude) {
  if (leg < 1 || leg > 3 || !std::isfinite(magnitude)) return std::nullopt;
  const std::size_t i = static_cast<std::size_t>(leg - 1);
  const Vec2 bar = pose.b[i] - pose.c[i];
  if (!(bar.norm() > kDirectionEps)) return std::nullopt;
  return wrenchAtOrigin(pose, pose.c[i], magnitude * bar.normalized());
}

std::optional<rrr::Vec3> rrrResistedWrench(const rrr::Kinetostatics& k, const rrr::Pose& pose, double magnitude) {
  const rrr::Statics st = parallelData(k);
  if (!st.parallel || !std::isfinite(magnitude)) return std::nullopt;
  const Vec2 p = pose.x.head<2>();
  if (!st.concurrent) {  // ω = 0: the forces ⊥ v
    if (!(st.forceDir.norm() > kDirectionEps)) return std::nullopt;
    return rrr::Vec3(magnitude * st.forceDir.x(), magnitude * st.forceDir.y(), 0.0);
  }
  const Vec2 toCentre = st.centre - p;
  if (toCentre.norm() > kDirectionEps) return wrenchAtOrigin(pose, p, magnitude * toCentre.normalized());
  // p at O: any force at p passes through O; the one along distal bar 1
  return rrrWrenchAlongLeg(pose, 1, magnitude);
}

std::optional<rrr::Vec3> rrrAcrossWrench(const rrr::Kinetostatics& k, const rrr::Pose& pose, double magnitude) {
  const rrr::Statics st = parallelData(k);
  if (!st.parallel || !std::isfinite(magnitude)) return std::nullopt;
  const Vec2 v = st.twist.head<2>();
  if (v.norm() > kDirectionEps) return wrenchAtOrigin(pose, pose.x.head<2>(), magnitude * v.normalized());
  // p at O (a pure rotation about p): a moment, |m_z| = magnitude · L
  return rrr::Vec3(0.0, 0.0, std::copysign(magnitude * k.L, st.twist.z()));
}

double rrrHelperMagnitude(const rrr::Vec3& applied) {
  const double f = applied.head<2>().norm();
  if (f > 0.0 && std::isfinite(f)) return f;
  if (applied.z() != 0.0 && std::isfinite(applied.z())) return std::fabs(applied.z());
  return kRrrHelperDefaultForce;
}

RrrSnappedSetpoint snapRrrSetpoint(const rrr::SliceSet& joint, const rrr::Vec3& current, const View2D& v,
                                   const Rect& r, const Vec2& mouse, double radiusPx) {
  RrrSnappedSetpoint out;
  Vec2 w = v.toWorld(mouse, r);
  double best = std::numeric_limits<double>::infinity();
  for (const rrr::SliceCurve& c : joint.curves) {
    for (std::uint32_t i = c.begin; i < c.begin + c.count; ++i) {
      const double dist = (v.toScreen(joint.points[i], r) - mouse).norm();
      if (dist <= radiusPx && dist < best) {
        best = dist;
        w = joint.points[i];
        out.onCurve = true;
        out.kind = c.kind;
        out.leg = c.leg;
      }
    }
  }
  // The slice shows (−π, π]²: the setpoint is the same angles next to the robot's, so the
  // controller does not turn a leg a whole turn round.
  out.q = rrr::Vec3(unwrapNear(w.x(), current.x()), unwrapNear(w.y(), current.y()), current.z());
  return out;
}

}  // namespace fivebar::ui
