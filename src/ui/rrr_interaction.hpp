// Pointer logic of the 3-RRR in the mechanism panel that is not drawing: what the pointer
// grabs (the rotation handle, the platform, a leg's input bar), and the target a drag asks
// for. Pure functions, unit tested natively (tests/unit/test_ui_rrr.cpp).
#pragma once

#include "fivebar/rrr/kinematics.hpp"
#include "ui/view.hpp"

namespace fivebar::ui {

constexpr double kRrrHandleReach = 1.8;     // rotation handle at this × the platform circumradius from p
constexpr double kRrrMinHandleMetres = 0.01;  // … but at least this far (a tiny platform)
constexpr double kRrrWheelRadians = 0.03;   // rotation per wheel notch over the platform

enum class RrrHandle { None, Rotate, Platform, Input1, Input2, Input3 };

// The rotation handle's world position: along the platform's x axis, R(φ)(reach, 0) from p.
Vec2 rrrRotateHandle(const rrr::Design& d, const rrr::Pose& pose);
// Inside the platform triangle C1C2C3 (or within the grab radius of it or of p).
bool overPlatform(const rrr::Pose& pose, const View2D& v, const Rect& r, const Vec2& mouse, double radiusPx);
// The rotation handle first, then the platform, then (forward mode only) the bars A_iB_i.
RrrHandle hitRrr(const rrr::Design& d, const rrr::Pose& pose, bool forwardMode, const View2D& v, const Rect& r,
                 const Vec2& mouse, double radiusPx);
// The input θ_i a bar drag asks for: bar A_iB_i points at the pointer, unwrapped next to the
// current θ_i so a drag across ±π does not jump a turn.
double inputForBarDrag(const rrr::Design& d, const rrr::Pose& pose, int leg, const Vec2& world);
// The orientation a handle drag asks for: the handle's direction points at the pointer,
// unwrapped next to the current φ.
double rotationForHandleDrag(const rrr::Pose& pose, const Vec2& world);

}  // namespace fivebar::ui
