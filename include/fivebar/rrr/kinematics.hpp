// Position kinematics of the planar 3-RRR, in the form of the paper's eq. (10):
//   B_i = A_i + l1_i u(θ_i),   C_i = p + R(φ) c_i,
//   C_i(x, q) = |C_i − B_i|² − l2_i² = 0,   i = 1, 2, 3                          (10)
// and its velocity equation, eq. (2), A ẋ + B q̇ = 0 with (factor 2 included)
//   row i of A = ∂C_i/∂(x, y, φ) = 2 [ (C_i − B_i)ᵀ,  cross(R c_i, C_i − B_i) ]   (m, m, m²/rad)
//   B = ∂C/∂q = diag(−2 cross(B_i − A_i, C_i − B_i))                              (m²/rad)
// det A = 0: parallel (type II) singularity; det B = 0: serial (type I), a leg stretched or
// folded.
// Working mode of leg i: "+" when cross(B_i − A_i, C_i − B_i) > 0, "−" when < 0 (Zero on
// its serial singularity). Inverse kinematics: the 8 branches (w1, w2, w3).
// Forward kinematics: up to 6 assembly modes. For fixed φ, subtracting C_1 from C_2, C_3
// leaves a linear system M(φ) p = r(φ) (the K_i = B_i − R(φ)c_i are the circle centres of p);
// substituting p = adj(M) r / det M into C_1 gives
//   F(φ) = |adj(M) r − det(M) K_1|² − det(M)² l2_1²,
// a trigonometric polynomial of degree ≤ 6 in φ. Its coefficients are read exactly from 16
// samples (a DFT), turned into a polynomial of degree ≤ 12 in T = tan((φ − φ0)/2), whose roots
// (companion matrix eigenvalues) include every real solution; each root with a small
// imaginary part is a candidate, polished by Newton on all three equations (from up to three
// seeds for p), and the distinct real solutions are kept. Near-real complex pairs are kept as
// candidates, so two solutions about to merge (near a parallel singularity) are not lost.
#pragma once

#include "fivebar/kinematics.hpp"
#include "fivebar/rrr/design.hpp"

#include <array>
#include <string>

namespace fivebar::rrr {

using Working = std::array<Sign, 3>;  // (w1, w2, w3)

// One complete configuration: inputs, pose and the passive joints (world frame).
struct Pose {
  Vec3 q = Vec3::Zero();       // (θ1, θ2, θ3), rad
  Vec3 x = Vec3::Zero();       // (p_x, p_y, φ): m, m, rad
  std::array<Vec2, 3> b{};     // B_i, m
  std::array<Vec2, 3> c{};     // C_i, m
};

Mat2 rotation(double phi);
// Fills b and c from q and x.
Pose makePose(const Design& d, const Vec3& q, const Vec3& x);
// C(x, q) of eq. (10), m².
Vec3 constraints(const Design& d, const Vec3& q, const Vec3& x);
// max_i | |C_i − B_i| − l2_i |, m.
double closureError(const Design& d, const Pose& pose);

struct VelocityMatrices {
  Mat3 A = Mat3::Zero();  // ∂C/∂x: columns in m, m, m²/rad
  Mat3 B = Mat3::Zero();  // ∂C/∂q, diagonal, m²/rad
  double detA = 0.0;      // m⁴/rad
  double detB = 0.0;      // m⁶/rad³
};
VelocityMatrices computeVelocityMatrices(const Design& d, const Pose& pose);

// Labels with a relative dead zone kLabelTol (kinematics.hpp) around zero.
Working workingOf(const Design& d, const Pose& pose);

// Inverse kinematics, angles in (−π, π]. Ordered (w1, w2, w3) lexicographically with "+"
// first; a leg exactly stretched or folded (its two solutions coincide within kBoundaryTol)
// gives one solution labelled Zero, so count = 2^(number of legs not on the boundary).
constexpr int kMaxInverse = 8;
struct InverseSolutions {
  int count = 0;
  std::array<Pose, kMaxInverse> pose{};
  std::array<Working, kMaxInverse> working{};
  ReachInfo reach;  // why, when count == 0 (reach.leg = 1, 2, 3)
};
InverseSolutions solveInverse(const Design& d, const Vec3& x);
// One leg: B_i for working mode w (Plus or Minus); false (with why) when out of reach.
bool solveLeg(const Design& d, int leg, const Vec2& ci, Sign w, Vec2& bi, ReachInfo* why = nullptr);

// Forward kinematics: every assembly mode, sorted by φ ∈ (−π, π] ascending (then x, then y).
constexpr int kMaxForward = 6;
// Two solutions closer than this (|Δp| + platform radius·|Δφ|, relative to the robot's size)
// are one: they merge at a parallel singularity.
constexpr double kForwardMergeTol = 1e-7;
// Newton's acceptance: closure error ≤ kForwardClosureTol × the robot's size.
constexpr double kForwardClosureTol = 1e-12;
struct ForwardSolutions {
  int count = 0;
  std::array<Pose, kMaxForward> pose{};
  std::array<Working, kMaxForward> working{};
  std::array<double, kMaxForward> detA{};
  ReachInfo reach;  // why == NotFinite for a non-finite q; TooFar when nothing assembles
};
ForwardSolutions solveForward(const Design& d, const Vec3& q);

// Newton on the three equations of (10) in x with q fixed, from x0; true when the closure
// error falls below kForwardClosureTol × size within maxIter steps.
bool refineForward(const Design& d, const Vec3& q, Vec3& x, int maxIter = 30);

// A length scale of the design (the largest of |A_i|, l1_i + l2_i, |c_i|), m.
double designSize(const Design& d);

// Angle in (−π, π].
double wrapPi(double a);
// Plain words for an IK/FK failure, e.g. "leg 2 cannot reach: |C2 − A2| = 0.31 m > l1 + l2 = 0.26 m".
std::string describe(const ReachInfo& r);

}  // namespace fivebar::rrr
