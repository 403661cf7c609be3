// Position kinematics of the five-bar, paper eq. (10):
//   C1 = (x − l1 cθ1)² + (y − l1 sθ1)² − l2² = 0
//   C2 = (x − l5 − l4 cθ2)² + (y − l4 sθ2)² − l3² = 0
// with inputs q = (θ1, θ2) and output x = P = (x, y).
//
// Branch labels (the scenario file and the command line use the same ones):
//   assembly mode  "+" when cross(B2−B1, P−B1) > 0 (P left of B1→B2), "−" when < 0:
//                  the two forward-kinematics solutions;
//   working mode i "+" when cross(Bi−Ai, P−Bi) > 0, "−" when < 0: elbow sign of leg i;
//                  the four inverse-kinematics solutions are the four (w1, w2) pairs.
// A label is Zero exactly on a singularity (parallel for assembly, serial for working).
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/types.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace fivebar {

// One complete configuration: inputs, output and the passive joints.
struct Pose {
  Vec2 q = Vec2::Zero();   // (θ1, θ2), rad
  Vec2 p = Vec2::Zero();   // P, m
  Vec2 b1 = Vec2::Zero();  // B1, m
  Vec2 b2 = Vec2::Zero();  // B2, m
};

struct Branch {
  Sign assembly = Sign::Plus;
  Sign working1 = Sign::Plus;
  Sign working2 = Sign::Plus;
};
bool operator==(const Branch& a, const Branch& b);
inline bool operator!=(const Branch& a, const Branch& b) { return !(a == b); }

// Why a kinematic problem has no real solution. `value` and `limit` carry the numbers
// for the message: e.g. |B1B2| = value > l2 + l3 = limit.
enum class Reach : std::uint8_t {
  Ok,
  TooFar,    // FK: |B1B2| > l2+l3;        IK: |P−Ai| > (l1+l2 | l4+l3)
  TooClose,  // FK: |B1B2| < |l2−l3|;      IK: |P−Ai| < (|l1−l2| | |l4−l3|)
  NotFinite,     // an input was NaN or infinite
  Indeterminate  // infinitely many solutions: IK with P = Ai and equal leg bars (θi free),
                 // FK with B1 = B2 and l2 = l3 (P anywhere on a circle); count is 0
};
struct ReachInfo {
  Reach why = Reach::Ok;
  int leg = 0;         // IK: which leg (1 or 2) fails; 0 for FK
  double value = 0.0;  // the distance that is out of range, m
  double limit = 0.0;  // the bound it violates, m
};
// Plain-words reason, e.g. "unreachable: |B1B2| = 0.452 m > l2 + l3 = 0.400 m".
std::string describe(const ReachInfo& r, bool forward);

// Relative slack for "exactly on the boundary": within it the two solutions are
// merged into one (label Zero) instead of reporting unreachable by rounding.
constexpr double kBoundaryTol = 1e-12;

// The joint positions fixed by q alone.
Vec2 jointB1(const Design& d, double theta1);
Vec2 jointB2(const Design& d, double theta2);

// Forward kinematics: all real solutions for q, solution k has assembly label
// (k == 0 ? Plus : Minus) unless count == 1 (on a parallel singularity: Zero).
struct ForwardSolutions {
  int count = 0;                 // 0, 1 or 2
  std::array<Pose, 2> pose{};    // valid [0, count)
  std::array<Sign, 2> assembly{};
  ReachInfo reach;               // why when count == 0
};
ForwardSolutions solveForward(const Design& d, const Vec2& q);

// Inverse kinematics: all real solutions for P, angles in [0, 2π).
// Solutions are ordered (w1, w2) = (+,+), (+,−), (−,+), (−,−); coincident ones
// (a leg exactly extended or folded) are listed once with label Zero.
struct InverseSolutions {
  int count = 0;                 // 0, 1, 2 or 4
  std::array<Pose, 4> pose{};
  std::array<Sign, 4> working1{};
  std::array<Sign, 4> working2{};
  ReachInfo reach;
};
InverseSolutions solveInverse(const Design& d, const Vec2& p);

// Labels of a pose, with a relative dead zone kLabelTol around zero (→ Zero).
constexpr double kLabelTol = 1e-12;
Branch branchOf(const Design& d, const Pose& pose);

// Loop-closure residual of eq. (10) in m: max(| |P−B1| − l2 |, | |P−B2| − l3 |).
double closureError(const Design& d, const Pose& pose);

// Angle a shifted by a multiple of 2π to lie nearest to `near`.
double unwrapNear(double a, double near);
// Angle in [0, 2π).
double wrapTwoPi(double a);

}  // namespace fivebar
