// Colours and line styles of the lab. The paper's meanings are kept — serial loci red,
// parallel loci blue, velocity ellipses purple, force ellipses green — in hues from the
// Okabe–Ito palette that colour-blind readers can tell apart, and every meaning also has
// its own line style (solid / dashed / dotted), so nothing relies on hue alone.
#pragma once

#include <imgui.h>

namespace fivebar::ui {

enum class ThemeKind { Dark, Light };

struct Palette {
  ImU32 background, canvas, grid, gridMajor, axis, text, textDim;
  ImU32 link, base, joint, jointOutline, ghost;
  ImU32 serial;     // red: det B = 0 (solid)
  ImU32 parallel;   // blue: det A = 0 (dashed)
  ImU32 velocity;   // purple: E_ẋ, E_q̇ (solid)
  ImU32 forceEll;   // green: E_f, E_τ (dashed)
  ImU32 workspace;  // fill of the reachable set
  ImU32 forceArrow, setpoint, trace, robot, highlight, warning, error, ok;
  ImU32 plotSetpoint, plotTheta, plotTau;  // Fig. 2b: θd green, θ red, τ
  float clear[3];
};

const Palette& palette(ThemeKind k);

enum class LineStyle { Solid, Dashed, Dotted };
constexpr LineStyle kSerialStyle = LineStyle::Solid;
constexpr LineStyle kParallelStyle = LineStyle::Dashed;
constexpr LineStyle kVelocityStyle = LineStyle::Solid;
constexpr LineStyle kForceStyle = LineStyle::Dashed;

// ImGui widget colours and sizes for the theme at a UI scale.
void applyImGuiStyle(ThemeKind k, float scale);

}  // namespace fivebar::ui
