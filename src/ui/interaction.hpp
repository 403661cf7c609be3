// Pointer logic of the plane panels that is not drawing: hit tests, the configuration a
// drag asks for, snapping a click to a singularity locus, wheel zoom. Pure functions,
// unit tested natively.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/loci.hpp"
#include "ui/view.hpp"

namespace fivebar::ui {

constexpr double kHandleRadiusPx = 14.0;  // grab distance of P, B1, B2, ROBOT (× UI scale)
constexpr double kSnapRadiusPx = 10.0;    // a setpoint click this close to a locus snaps onto it
constexpr double kWheelZoomStep = 1.15;   // zoom factor per wheel notch

// Distance from p to the segment [a, b].
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

// What the pointer grabs in the mechanism panel.
enum class MechanismHandle { None, P, Link1, Link4 };
// IK mode grabs P; FK mode grabs bar l1 (A1–B1) or bar l4 (A2–B2). Screen px throughout.
MechanismHandle hitMechanism(const Design& d, const Pose& pose, bool inverseMode, const View2D& v,
                             const Rect& r, const Vec2& mouse, double radiusPx);

// The inputs a link drag asks for: the grabbed bar points at the pointer; the angle is
// unwrapped next to the current one so a drag across ±π does not jump a turn.
Vec2 inputsForLinkDrag(const Design& d, const Pose& pose, MechanismHandle h, const Vec2& world);

// Snaps a joint-plane click to the nearest singular point on the vertical θ1 = click.x
// (exact, from the core's closed form) when a locus passes within radiusPx of the click.
// Returns false (and leaves out unchanged) when none is near.
bool snapToLocus(const Design& d, const LociSet& loci, const View2D& v, const Rect& r, const Vec2& mouse,
                 double radiusPx, Vec2& out, LocusKind& kind);

// Zoom factor for a wheel delta (notches, positive = in).
double wheelZoomFactor(double wheel);

}  // namespace fivebar::ui
