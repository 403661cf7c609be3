// The 3-RRR Control tab's helper wrenches and its setpoint click, as pure functions (unit
// tested natively: tests/unit/test_ui_rrr_control.cpp). The directions come from the core,
// never re-derived here:
//   along leg i   the force along the distal bar C_i → B_i with its line through C_i: at a
//                 serial singularity (leg i stretched, A_i, B_i, C_i aligned) the bars carry it
//                 to the base, τ = 0 (lesson rrr-a, property S2f);
//   resisted      at a parallel singularity, the free twist t = (v, ω) of the platform and its
//                 instant centre O come from rrr::solveStatics (rrr/kinetostatics.hpp, as lessons
//                 rrr-b / rrr-c use it): a force at p along p − O (its line passes through O)
//                 does no work on t and is resisted (w · t = 0); when ω = 0, the force ⊥ v;
//   across        a force at p along v, the velocity of p in the free twist: it does work on t,
//                 no finite torques balance it (property P1f); a pure moment when p is at O.
// Each helper keeps the magnitude given (N; N·m for a pure moment) and puts its wrench at the
// platform frame's origin p: w = (f_x, f_y, m_z), m_z = (c − p) × f for a force through c.
#pragma once

#include "fivebar/rrr/kinetostatics.hpp"
#include "fivebar/rrr/slices.hpp"
#include "ui/view.hpp"

#include <optional>

namespace fivebar::ui {

// The wrench at p of the force f whose line passes through c.
rrr::Vec3 wrenchAtOrigin(const rrr::Pose& pose, const Vec2& c, const Vec2& f);

// Along leg `leg` (1..3) through C_i, towards B_i; none when the bar has no length.
std::optional<rrr::Vec3> rrrWrenchAlongLeg(const rrr::Pose& pose, int leg, double magnitude);

// The resisted and the unresisted wrench at a parallel singularity of the kinetostatics k
// (none when k is not parallel: every wrench is resisted there, uniquely).
std::optional<rrr::Vec3> rrrResistedWrench(const rrr::Kinetostatics& k, const rrr::Pose& pose, double magnitude);
std::optional<rrr::Vec3> rrrAcrossWrench(const rrr::Kinetostatics& k, const rrr::Pose& pose, double magnitude);

// The magnitude a helper uses: the applied force's |f| (or |m_z| when it is a pure moment),
// else kRrrHelperDefaultForce.
constexpr double kRrrHelperDefaultForce = 10.0;  // N, the paper's
double rrrHelperMagnitude(const rrr::Vec3& applied);

// A click in the joint slice (θ1, θ2) at the robot's θ3: the nearest vertex of a slice curve
// when one lies within radiusPx of the pointer (the slice refines every vertex onto its zero:
// det A = 0, a leg stretched or folded, rrr/slices.hpp), else the clicked point; θ1, θ2
// unwrapped next to the robot's `current` θ, θ3 = current θ3 exactly.
struct RrrSnappedSetpoint {
  rrr::Vec3 q = rrr::Vec3::Zero();  // θd, rad
  bool onCurve = false;
  LocusKind kind = LocusKind::Serial;  // when onCurve
  int leg = 0;                         // serial: 1..3
};
RrrSnappedSetpoint snapRrrSetpoint(const rrr::SliceSet& joint, const rrr::Vec3& current, const View2D& v,
                                   const Rect& r, const Vec2& mouse, double radiusPx);

}  // namespace fivebar::ui
