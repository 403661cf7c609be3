// Jacobians, ellipsoids and statics of the 3-RRR, and the units problem (issue 15).
// Paper Section II for N = 3:  A ẋ + B q̇ = 0 (2),  J = −A⁻¹B (3),  τ = −Jᵀ w (4),
// J_inv = −B⁻¹A (7),  w = −J_invᵀ τ (8), with ẋ = (ẋ, ẏ, φ̇) and the wrench w = (f_x, f_y, m_z)
// at the platform frame's origin p. ẋ mixes m/s with rad/s and w mixes N with N·m, so the
// SVD of J, its ellipsoids and any "distance to a singularity" depend on how the units are
// mixed. The standard answer (a): a characteristic length L (default the platform's
// circumradius) homogenises the task coordinates,
//   x_h = (x, y, L φ),  w_h = (f_x, f_y, m_z / L)  (so w_h · ẋ_h = w · ẋ, power is unchanged),
//   A_h = A · diag(1, 1, 1/L),  J_h = diag(1, 1, L) J = −A_h⁻¹ B,  J_inv,h = −B⁻¹ A_h,
// and every ellipsoid is taken in x_h / w_h (semi-axes in m/s and N per unit input).
// det A_h = det A / L: the singular set det A = 0 does not depend on L; σ(J_h) does
// (Π σ_i(J_h) = L |det J|, each σ_i non-decreasing in L). Answer (b), free of L: the
// translational ellipses at fixed orientation,
//   velocity  E_v = {(ẋ, ẏ) : |J_inv[:, 0:2] (ẋ, ẏ)| ≤ 1}          (m/s per rad/s, φ̇ = 0)
//   force     E_f = {(f_x, f_y) : |J[0:2, :]ᵀ (f_x, f_y)| ≤ 1}       (N per N·m, m_z = 0).
// Statics (eqs. 15, 16 generalised): equilibrium iff w = Aᵀλ, τ = Bᵀλ. At a parallel
// singularity (rank A = 2) the platform has an uncontrolled twist t = (v, ω) (A t = 0); a
// wrench is resisted iff it does no work on it, w · t = 0: if ω ≠ 0 the forces whose line
// passes through the instant centre O = p + perp(v)/ω, where the three distal bars meet;
// if ω = 0 the forces ⊥ v. The torques resisting it form the line τ0 + s d (τ0 nearest the
// origin, d = Bᵀk / |Bᵀk|, k ∈ ker Aᵀ), a plane if rank A = 1.
#pragma once

#include "fivebar/ellipses.hpp"
#include "fivebar/mechanism.hpp"
#include "fivebar/rrr/kinematics.hpp"

#include <optional>

namespace fivebar::rrr {

struct Kinetostatics {
  VelocityMatrices m;         // SI: A, B, det A, det B
  double L = 0.05;            // characteristic length used, m
  Vec3 x = Vec3::Zero();      // the pose (p, φ) it was computed at
  Mat3 Ah = Mat3::Zero();     // A diag(1, 1, 1/L): all columns in m
  double detAh = 0.0;         // det A / L
  KinetostaticsN<3> h;        // of (A_h, B): kind, proximities σmin/σmax (depend on L), J_h, J_inv,h
  std::optional<Mat3> J;      // SI, −A⁻¹B: rows ẋ, ẏ in m/rad, φ̇ in rad/rad
  std::optional<Mat3> Jinv;   // SI, −B⁻¹A: columns per m, m, rad
  Vec3 sigma = Vec3::Zero();  // singular values of J_h, decreasing, m/rad (0 stored for +∞)
  int sigmaUnbounded = 0;     // how many are +∞ (at a parallel singularity)
};

// L must be finite and > 0 (otherwise the platform's circumradius is used).
void computeKinetostatics(const Design& d, const Pose& pose, double L, Kinetostatics& out,
                          const SingularityTolerances& tol = {});

// The four ellipsoids in homogenised coordinates (mechanism.hpp's EllipsoidsN):
//   xdot (m/s per rad/s), f (N per N·m), qdot (rad/s per m/s), tau (N·m per N).
void computeEllipsoids(const Kinetostatics& k, EllipsoidsN<3>& out);

// One ellipsoid seen in the coordinate plane (i, j), normal axis n (the third one):
// its projection (shadow) on the plane, its section by the plane through the centre, and the
// third semi-axis as a number: the half-extent along the normal axis.
struct PlaneView {
  Ellipse projection;            // ellipses.hpp's Ellipse (unbounded flags as there)
  Ellipse section;
  double normalHalfExtent = 0.0;
  bool normalUnbounded = false;
};
PlaneView viewInPlane(const EllipsoidN<3>& e, int i, int j);

struct TranslationalEllipses {
  bool velocityDefined = false, forceDefined = false;  // need J_inv, J respectively
  Ellipse velocity;  // E_v, m/s per rad/s
  Ellipse force;     // E_f, N per N·m
};
void computeTranslationalEllipses(const Kinetostatics& k, TranslationalEllipses& out);

struct Statics {
  StaticsN<3> s;                 // τ (N·m), basis of the torque line / plane, result
  int rankA = 3;
  bool parallel = false;
  Vec3 twist = Vec3::Zero();     // parallel: the uncontrolled twist (v_x, v_y, ω), |t_h| = 1
  bool concurrent = false;       // ω ≠ 0: resisted forces pass through `centre`
  Vec2 centre = Vec2::Zero();    // instant centre O, m
  Vec2 forceDir = Vec2::Zero();  // ω = 0: resisted forces are ⊥ to v: this direction
  double work = 0.0;             // w · t / (|w_h|): 0 for a resistible wrench
};
// w = (f_x, f_y, m_z) at p, in N, N, N·m. Never NaN.
void solveStatics(const Kinetostatics& k, const Vec3& w, Statics& out, double resistTol = kResistTol);

}  // namespace fivebar::rrr
