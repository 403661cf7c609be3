// A setpoint click in the joint plane, turned into a setpoint: near a locus, the exact point
// of the clicked locus branch (θ1 rounded to a grid, θ2 solved on that branch by the core's
// closed form, locus_point.hpp); elsewhere the clicked point itself. Pure logic, unit tested.
#pragma once

#include "fivebar/locus_point.hpp"
#include "fivebar/loci.hpp"
#include "ui/view.hpp"

namespace fivebar::ui {

constexpr double kSetpointGridRad = 0.05;           // default θ1 rounding, rad
constexpr double kSetpointGridDeg = kPi / 180.0;    // 1° in degree mode
constexpr double kSnapMaxOffsetFactor = 3.0;        // the exact point may lie ≤ 3 snap radii away

struct SnappedSetpoint {
  Vec2 q = Vec2::Zero();  // (θ1d, θ2d), rad; θ2d unwrapped next to the click
  bool onLocus = false;
  LocusBranch branch;     // valid when onLocus
  bool rounded = false;   // θ1 was rounded to the grid
};

// `grid` > 0 rounds θ1 to multiples of it (0: no rounding, Alt-click). A locus is "clicked"
// when one of its joint-plane polylines passes within radiusPx of the pointer; the exact point
// on the rounded θ1 is used when it lies within kSnapMaxOffsetFactor × radiusPx of the pointer,
// else the one on the unrounded θ1, else the click is a free setpoint.
SnappedSetpoint snapSetpoint(const Design& d, const LociSet& loci, const View2D& v, const Rect& r,
                             const Vec2& mouse, double radiusPx, double grid);

// θ1 rounded to the nearest multiple of grid (grid ≤ 0 or not finite: unchanged).
double roundToGrid(double theta1, double grid);

}  // namespace fivebar::ui
