// The four kinetostatic ellipses of Section II and III-A, from one SVD, eqs. (3)-(8):
//   J = U S Vᵀ (5),  Jᵀ = V S Uᵀ (6),  J_inv = J⁻¹ = V S⁻¹ Uᵀ,  J_invᵀ = U S⁻¹ Vᵀ.
//   E_xdot = J     {|q̇| = 1}: axes U, lengths s       (x-plane, drawn at P)
//   E_f    = J_invᵀ{|τ| = 1}: axes U, lengths 1/s     (x-plane, drawn at P)      eq. (8)
//   E_qdot = J_inv {|ẋ| = 1}: axes V, lengths 1/s     (joint plane, at ROBOT)
//   E_tau  = Jᵀ    {|f| = 1}: axes V, lengths s       (joint plane, at ROBOT)    eq. (4)
// So E_xdot and E_f are reciprocal (same axes, inverse lengths), as are E_tau and E_qdot;
// E_xdot and E_tau have equal lengths (both the singular values of J), E_f and E_qdot too.
// We factor whichever of J = −A⁻¹B, J_inv = −B⁻¹A is better conditioned to *form* (A or B
// farther from singular) and derive the other by inverting S, so at a singularity the
// zero semi-axis is exact and its reciprocal is flagged unbounded instead of being inf.
#pragma once

#include "fivebar/kinetostatics.hpp"
#include "fivebar/svd2.hpp"

namespace fivebar {

struct SemiAxis {
  double length = 0.0;    // ≥ 0, finite; 0 when degenerate, also 0 (meaningless) when unbounded
  Vec2 dir = Vec2(1, 0);  // unit direction, always finite
  bool unbounded = false; // the ellipse extends to infinity along dir: draw a full line
};

struct Ellipse {
  SemiAxis major;  // the longer semi-axis (an unbounded one is always major)
  SemiAxis minor;
  bool segment() const { return minor.length == 0.0 && !minor.unbounded && !major.unbounded; }
  bool unbounded() const { return major.unbounded; }
};

struct Ellipses {
  bool defined = false;  // false at "both" singularities (neither J nor J_inv) or bad input
  Svd2 svdJ;             // J = U diag(s) Vᵀ; s1 = 0 at a serial singularity; at a parallel
                         // one J's largest value is +∞: s0 is stored as 0 and jUnbounded = 1
  int jUnbounded = 0;    // how many singular values of J are +∞ (1 at a parallel singularity)
  Ellipse xdot;   // E_ẋ, m/s per unit q̇ (rad/s), centred at P
  Ellipse f;      // E_f, N per unit τ (N·m), centred at P
  Ellipse qdot;   // E_q̇, rad/s per unit ẋ (m/s), centred at ROBOT
  Ellipse tau;    // E_τ, N·m per unit f (N), centred at ROBOT
};

// No heap allocation.
void computeEllipses(const Kinetostatics& k, Ellipses& out);

}  // namespace fivebar
