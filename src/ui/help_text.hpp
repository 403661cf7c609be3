// Plain-words explanations shown as tooltips (paper Sections II and III-A).
#pragma once

namespace fivebar::ui::help {

inline constexpr const char* kXdot =
    "E_ẋ (purple, at P): the end-effector velocities ẋ = J q̇ produced by all unit input "
    "velocities |q̇| = 1. A short semi-axis means P is hard to move that way; at a serial "
    "singularity it shrinks to a segment (P cannot move across it), at a parallel one it is "
    "unbounded.";
inline constexpr const char* kF =
    "E_f (green, dashed, at P): the forces f = −J_invᵀ τ P can exert with all unit torques "
    "|τ| = 1. At a parallel singularity it shrinks to a segment along bars l2–l3: forces across "
    "it cannot be resisted with finite torques.";
inline constexpr const char* kQdot =
    "E_q̇ (purple, at ROBOT): the input velocities q̇ = J_inv ẋ needed for all unit end-effector "
    "velocities |ẋ| = 1. At a parallel singularity it shrinks to a segment tangent to the blue "
    "locus: only input motions along the locus are possible.";
inline constexpr const char* kTau =
    "E_τ (green, dashed, at ROBOT): the torques τ = −Jᵀ f that balance all unit external forces "
    "|f| = 1. At a serial singularity it shrinks to a segment: no force can load the actuators "
    "across it.";
inline constexpr const char* kSerial =
    "Serial (type I) singularity locus, red solid: det B = 0, one leg fully stretched or folded. "
    "In the mechanism plane it is the workspace boundary.";
inline constexpr const char* kParallel =
    "Parallel (type II) singularity locus, blue dashed: det A = 0, bars l2 and l3 aligned. "
    "In the joint plane it bounds the inputs for which the robot can be assembled.";
inline constexpr const char* kWorkspace =
    "Workspace (shaded): every point P can reach, the same for all four working modes.";
inline constexpr const char* kJointRegion =
    "Shaded: inputs (θ1, θ2) for which the robot can be assembled (forward kinematics has a solution).";
inline constexpr const char* kGhost = "Faint: the other solutions of the forward / inverse kinematics.";
inline constexpr const char* kForce = "Yellow arrow at P: the external force f applied in the Control tab.";
inline constexpr const char* kSetpoint = "Cross: the setpoint (θ1d, θ2d) of the PI-D controllers.";
inline constexpr const char* kTrace = "Orange trace: the path of the inputs during the control simulation.";
inline constexpr const char* kMap =
    "Proximity map (grey, brightest near a singularity in the dark theme, darkest in the light one): "
    "each cell shaded by the distance to the nearest singularity, the meter's measure — the smallest "
    "sine of the bar angles, 0 on a singularity, 1 for perpendicular bars — in bands of 0.1, for the "
    "current working modes (x, y) or assembly mode (θ1, θ2). Unshaded: not reachable.";
inline constexpr const char* kForcePreview =
    "Dashed yellow arrow: a force typed in the Control tab but not applied yet (Apply or Enter).";
inline constexpr const char* kRobot =
    "ROBOT: the current inputs (θ1, θ2). Drag it in forward mode; in the Control tab, click to set "
    "the setpoint.";

// The welcome card (first visit, and Help / H / ? at any time).
inline constexpr const char* kWelcomeWhat =
    "Five-Bar Lab simulates the five-bar parallel robot of Peidró et al. (ETFA 2019): its kinematics, "
    "the serial (red, solid) and parallel (blue, dashed) singularity loci, the velocity and force "
    "ellipses, and the PI-D control of the robot under external forces.";
inline constexpr const char* kWelcomeStart =
    "Start with the Lessons tab: each lesson reproduces one figure of the paper in one click and checks "
    "what to watch live.";
inline constexpr const char* kWelcomeGestures =
    "Pointer: drag P (inverse mode) or the bars l1, l4 (forward mode) in the mechanism panel, or ROBOT in "
    "the joint plane. In the Control tab a click in the joint plane sets the setpoint — near a locus, its "
    "exact singular point. Right- or middle-drag pans, the wheel zooms (two fingers on a touch screen); "
    "over the plots the wheel zooms in time.";
inline constexpr const char* kWelcomeKeys =
    "Keys: space start / pause, R reset, 1–6 the tabs, M forward / inverse, F fit the views, H or ? this "
    "help. Map shades both planes by the distance to the nearest singularity.";

struct Property {
  const char* name;
  const char* text;
};
inline constexpr Property kProperties[8] = {
    {"S1v", "Serial: some input velocities (along the zero axis of E_τ) do not move the end-effector."},
    {"S1f", "Serial: no external force loads the actuators across E_τ; e.g. with E_τ vertical, τ1 = 0."},
    {"S2v", "Serial: the end-effector cannot move across the segment E_ẋ (a lost direction of motion)."},
    {"S2f", "Serial: forces across E_ẋ are resisted with zero actuator torques."},
    {"P1v", "Parallel: P can move across the segment E_f even with both actuators locked."},
    {"P1f", "Parallel: forces across E_f cannot be resisted with finite torques; along it they can."},
    {"P2v", "Parallel: the inputs can only move along the blue locus (along the segment E_q̇)."},
    {"P2f", "Parallel: torques across E_q̇ transmit no force to the end-effector."},
};

}  // namespace fivebar::ui::help
