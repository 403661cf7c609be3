// Continuation of the 3-RRR's position kinematics (eq. 10 form) for drags, as the five-bar's
// continuation.hpp does (paper Section III-A):
//   Forward mode (a leg's input bar dragged): new q, the assembly mode is kept by
//     continuation: predictor x + J Δq, Newton corrector on the three equations, accepted
//     only if det A keeps its sign and the corrector stays near the prediction. An FK branch
//     ends where two assembly modes merge (det A = 0): the drag stops there. Working modes
//     may change (a leg crosses its serial singularity), which is reported.
//   Inverse mode (platform translated or rotated): new x, the working modes are kept (closed
//     form per leg); the branch ends where a leg cannot reach (its serial singularity, the
//     workspace boundary); det A may change sign (a parallel crossing), which is reported.
// Steps are subdivided (≤ kRrrMaxAngleStep rad of any angle, ≤ kRrrMaxMoveFrac · size of p)
// so a thin gap or two crossings in one pointer move are not jumped over; a drag that would
// leave the branch stops at the farthest reachable point before the first exit (bisection),
// so the robot never breaks.
#pragma once

#include "fivebar/continuation.hpp"
#include "fivebar/rrr/kinematics.hpp"

#include <string>

namespace fivebar::rrr {

constexpr double kRrrMaxAngleStep = 0.02;  // rad, per substep
constexpr double kRrrMaxMoveFrac = 0.005;  // of designSize, per substep
constexpr int kRrrDragBisections = 40;     // ≈ 1e-12 of one substep

enum class DragMode : std::uint8_t { Forward, Inverse };

struct Step {
  StepStatus status = StepStatus::Ok;
  Pose pose;                     // the new pose (the previous one when Unreachable)
  Working working{};             // Inverse: the kept modes; Forward: the pose's labels
  int assemblySign = 0;          // sign of det A (Forward: kept; 0 exactly on a singularity)
  bool parallelCrossed = false;  // Inverse: det A changed sign
  std::array<bool, 3> workingChanged{};  // Forward: leg i crossed its serial singularity
  bool branchEnded = false;      // Forward: the assembly mode ends (det A = 0) on the way
  ReachInfo reach;               // Inverse: the leg that cannot reach
  std::string why() const;       // plain words, "" when Ok / crossed
};

// One move (subdivided) from prev; Unreachable leaves the pose unchanged.
void continueForward(const Design& d, const Pose& prev, const Vec3& q, Step& out);
void continueInverse(const Design& d, const Pose& prev, const Working& w, const Vec3& x, Step& out);

struct DragResult {
  Step step;                // at the reached point
  bool reachedTarget = true;
  double fraction = 1.0;    // reached = start + fraction · (target − start)
  std::string why() const;  // "" when the target was reached
};

// Straight toward target (q in Forward mode, x in Inverse mode), stopping at the farthest
// reachable point on the branch.
void dragFarthest(const Design& d, const Pose& prev, const Working& w, DragMode mode,
                  const Vec3& target, DragResult& out);
// The three drags of the lab: translate the platform to p (φ kept), rotate it to φ (p kept),
// turn one input (1, 2 or 3) to θ in forward mode.
void dragTranslate(const Design& d, const Pose& prev, const Working& w, const Vec2& p, DragResult& out);
void dragRotate(const Design& d, const Pose& prev, const Working& w, double phi, DragResult& out);
void dragInput(const Design& d, const Pose& prev, int leg, double theta, DragResult& out);

}  // namespace fivebar::rrr
