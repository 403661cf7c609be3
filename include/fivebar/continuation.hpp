// Continuation of the position kinematics (eq. 10) for dragging, paper Section III-A.
//   FK mode: new q, keep the assembly mode; the working modes may change (serial crossing,
//            det B changes sign), which is reported. The branch ends where the two FK
//            solutions merge and vanish: the parallel locus |B1B2| = l2 + l3 or |l2 − l3|.
//   IK mode: new P, keep both working modes; the assembly mode may change (parallel crossing,
//            det A changes sign), which is reported. The branch ends at the boundary of a
//            leg's annulus (|P − Ai| = li ± l_distal): the serial locus.
// IK mode through P = Ai with equal bars of leg i (Reach::Indeterminate, θi free) keeps the
// previous θi and goes on.
// A step is subdivided (≤ kMaxSubstep rad in FK, ≤ kMaxSubstepFrac·(l1+l2+l3+l4) m in IK) so a
// thin unreachable gap or two crossings in one mouse move are not jumped over.
// The kept label is never Zero in `branch`: exactly on a singularity the pose's own label
// is Zero (see `onSingularity`) but the tracked label stays, so stepping back returns
// to the same branch.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"

#include <cstdint>

namespace fivebar {

constexpr double kMaxSubstep = 0.02;       // rad, FK continuation substep
constexpr double kMaxSubstepFrac = 0.005;  // of the total bar length, IK continuation substep
constexpr int kDragBisections = 48;        // bisection steps of dragFarthest (≈ 4e-15 of the path)

enum class StepStatus : std::uint8_t {
  Ok,                  // moved, same branch, no label changed
  CrossedSingularity,  // moved; a non-kept label changed sign (see *Changed)
  Unreachable          // target has no solution on this branch: pose unchanged, see reach
};

struct KinematicStep {
  StepStatus status = StepStatus::Ok;
  Pose pose;             // the new pose (the previous one when Unreachable)
  Branch branch;         // tracked labels after the step (kept label(s) never Zero)
  Branch poseLabels;     // branchOf(pose): Zero where the pose lies exactly on a singularity
  bool onSingularity = false;  // some label of the pose is Zero
  bool assemblyChanged = false;  // IK mode: crossed the parallel locus
  bool working1Changed = false;  // FK mode: leg 1 crossed its serial locus
  bool working2Changed = false;  // FK mode: leg 2 crossed its serial locus
  ReachInfo reach;       // why, when Unreachable
};

// FK mode: from `prev` on `branch`, move the inputs to q (angles are unwrapped near prev.q).
void continueForward(const Design& d, const Pose& prev, const Branch& branch, const Vec2& q,
                     KinematicStep& out);
// IK mode: from `prev` on `branch`, move P to p; the new θi are unwrapped near prev.q.
void continueInverse(const Design& d, const Pose& prev, const Branch& branch, const Vec2& p,
                     KinematicStep& out);

enum class DragMode : std::uint8_t { Forward, Inverse };

struct DragResult {
  KinematicStep step;      // at the reached point (step.status never Unreachable unless
                           // even the start is, i.e. prev was not valid)
  bool reachedTarget = true;
  double fraction = 1.0;   // reached = start + fraction·(target − start), fraction ∈ [0, 1]
  Vec2 reached = Vec2::Zero();  // q (Forward) or P (Inverse) actually reached
  ReachInfo blocked;       // why the path cannot go on (when !reachedTarget)
  std::string why() const; // plain words for the status line, "" when reached
};

// The drag helper: go from prev straight toward target (q in Forward mode, P in Inverse
// mode) on `branch`; if the path leaves the branch, stop at the farthest reachable point
// before the first exit (bisection) and say why.
void dragFarthest(const Design& d, const Pose& prev, const Branch& branch, DragMode mode,
                  const Vec2& target, DragResult& out);

}  // namespace fivebar
